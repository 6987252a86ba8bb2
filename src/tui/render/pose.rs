//! The sliders (`m`), as on a teach pendant: one row per q, q̇, q̈ of every joint, the value
//! on a bar spanning its range (q: the joint's `qlim`), the selected row marked; a value
//! outside `qlim` (typed in the editor or given on the command line) is flagged. The arm, the
//! table and τ below follow every move.

use super::super::app::{App, Field};
use super::super::format;
use super::overlay_block;
use crate::i18n::Msg;
use crate::report::{display_width, pad};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

/// The bar of a value in `[lo, hi]`, `width` cells: `━━━━●────`; `◀`/`▶` when outside.
pub fn bar(value: f64, (lo, hi): (f64, f64), width: usize) -> String {
    let width = width.max(3);
    if value < lo {
        return format!("◀{}", "─".repeat(width - 1));
    }
    if value > hi {
        return format!("{}▶", "━".repeat(width - 1));
    }
    let t = if hi > lo { (value - lo) / (hi - lo) } else { 0.5 };
    let at = ((t * (width - 1) as f64).round() as usize).min(width - 1);
    format!("{}●{}", "━".repeat(at), "─".repeat(width - 1 - at))
}

pub(super) fn render_pose(app: &App, selected: usize, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let fields: Vec<Field> = app.fields().into_iter().take(3 * app.dof()).collect();
    let names: Vec<String> = fields.iter().map(|&f| app.field_name(f)).collect();
    let name_w = names.iter().map(|n| display_width(n)).max().unwrap_or(2) + 1;
    let inner_w = usize::from(area.width.saturating_sub(2));
    let value_w = 9;
    let bar_w = inner_w.saturating_sub(2 + name_w + value_w + 2).clamp(3, 40);
    let mut lines = vec![Line::styled(app.text(&Msg::PoseHint), theme.dim())];
    let outside = app.outside_limits();
    for (k, (&field, name)) in fields.iter().zip(&names).enumerate() {
        let range = app.slider_range(field);
        let value = app.field_value(field);
        let si = match field {
            Field::Q(j) => app.state().q.get(j).copied(),
            Field::Qd(j) => app.state().qd.get(j).copied(),
            Field::Qdd(j) => app.state().qdd.get(j).copied(),
            Field::Parameter(_) | Field::Goal(_) => None,
        }
        .unwrap_or(f64::NAN);
        let mark = if k == selected { "▸ " } else { "  " };
        let style = if k == selected { theme.current() } else { theme.fg(theme.text) };
        let mut spans = vec![
            Span::styled(format!("{mark}{}", pad(name, name_w)), style),
            Span::styled(bar(si, range, bar_w), if k == selected { theme.fg(theme.link) } else { theme.dim() }),
            Span::styled(format!("  {}", format::number(value)), style),
        ];
        if matches!(field, Field::Q(_)) && outside.iter().any(|(n, ..)| n == name) {
            let text = format!("  ⚠ {}", app.text(&Msg::PoseOutside));
            spans.push(Span::styled(text, theme.fg(theme.error).add_modifier(Modifier::BOLD)));
        }
        lines.push(Line::from(spans));
    }
    let selected_range = fields.get(selected).map(|&f| app.slider_range(f));
    if let Some((lo, hi)) = selected_range {
        lines.push(Line::styled(format!("  [{}, {}]", format::number(lo), format::number(hi)), theme.dim()));
    }
    // The selected row stays in sight; τ stays at the bottom.
    let rows = usize::from(area.height.saturating_sub(3)).max(1);
    let top = (selected + 2).saturating_sub(rows);
    let mut shown: Vec<Line> = lines.into_iter().skip(top).take(rows).collect();
    shown.push(Line::styled(
        format!("τ = {}", format::list(&app.trace().tau)),
        theme.fg(theme.result).add_modifier(Modifier::BOLD),
    ));
    frame.render_widget(Clear, area);
    frame.render_widget(Paragraph::new(shown).block(overlay_block(&theme, app.text(&Msg::PoseTitle))), area);
}
