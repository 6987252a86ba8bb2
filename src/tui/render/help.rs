//! What opens over the panes: the keys (`?`), the robot picker (`r`), the editor (`e`) and
//! the list of lessons (`L`).

use super::super::app::{App, Editor};
use super::super::format;
use super::overlay_block;
use crate::i18n::tui::TuiMsg;
use crate::i18n::{HelpKey, Message, Msg};
use crate::report::pad;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Clear, Paragraph};

/// The keys' column of the help, in display columns.
const KEY_COLUMN: usize = 12;

/// A box of `width`×`height` centred in `area` (clipped to it).
fn centred(area: Rect, width: u16, height: u16) -> Rect {
    let (w, h) = (width.min(area.width), height.min(area.height));
    Rect::new(area.x + (area.width - w) / 2, area.y + (area.height - h) / 2, w, h)
}

fn lines_u16(n: usize) -> u16 {
    u16::try_from(n).unwrap_or(u16::MAX)
}

pub(super) fn render_help(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let key = theme.accent().add_modifier(Modifier::BOLD);
    let box_width = area.width.min(84);
    // The descriptions wrap under themselves, right of the keys' column.
    let room = usize::from(box_width.saturating_sub(2)).saturating_sub(KEY_COLUMN);
    let mut lines: Vec<Line> = Vec::new();
    let keys = HelpKey::ALL.into_iter().map(|h| (h.keys(app.lang), app.text(&Msg::HelpKey(h))));
    let table = ("<  >".to_string(), TuiMsg::HelpTableScroll.text(app.lang()));
    for (k, what) in keys.chain([table]) {
        let k = k.as_str();
        for (j, chunk) in super::step::wrap(&what, room, 0).into_iter().enumerate() {
            let lead = if j == 0 { format!(" {}", pad(k, KEY_COLUMN - 1)) } else { " ".repeat(KEY_COLUMN) };
            lines.push(Line::from(vec![Span::styled(lead, key), Span::raw(chunk)]));
        }
    }
    lines.push(Line::default());
    let gray = theme.dim();
    let inner = usize::from(box_width.saturating_sub(3));
    for note in [Msg::HelpNumbers, Msg::HelpNote] {
        lines.extend(
            super::step::wrap(&app.text(&note), inner, 0).into_iter().map(|l| Line::styled(format!(" {l}"), gray)),
        );
    }
    let more = lines.len() + 2 > usize::from(area.height);
    let box_area = centred(area, box_width, lines_u16(lines.len() + 2));
    let last = lines_u16(lines.len().saturating_sub(1));
    let mut block = overlay_block(&theme, app.text(&Msg::HelpTitle));
    if more {
        block = block.title_bottom(app.text(&Msg::HelpScrolls));
    }
    frame.render_widget(Clear, box_area);
    frame.render_widget(Paragraph::new(lines).block(block).scroll((app.scroll_overlay.min(last), 0)), box_area);
}

pub(super) fn render_picker(app: &App, selected: usize, error: Option<&str>, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let width = app.entries.iter().map(|e| crate::report::display_width(&e.source)).max().unwrap_or(8).clamp(8, 40);
    let mut lines: Vec<Line> = app
        .entries
        .iter()
        .enumerate()
        .map(|(k, e)| {
            let mark = if k == app.current { "●" } else { " " };
            let text = format!("{mark} {}{}", pad(&e.source, width + 2), e.label);
            if k == selected { Line::styled(text, theme.highlight()) } else { Line::from(text) }
        })
        .collect();
    if let Some(why) = error {
        lines.push(Line::default());
        lines.extend(why.lines().map(|l| Line::styled(l.to_string(), theme.fg(theme.error))));
    }
    let height = lines_u16(lines.len() + 2);
    let box_area = centred(area, 96, height);
    let rows = usize::from(box_area.height.saturating_sub(2)).max(1);
    let top = lines_u16(selected.saturating_sub(rows - 1));
    let block = overlay_block(&theme, app.text(&Msg::PickerTitle));
    frame.render_widget(Clear, box_area);
    frame.render_widget(Paragraph::new(lines).block(block).scroll((top, 0)), box_area);
}

/// A lesson's section as the list shows it: `§4.4` for a section of the notes, else its words.
fn section_label(section: &str) -> String {
    if section.starts_with(|c: char| c.is_ascii_digit()) { format!("§{section}") } else { section.to_string() }
}

/// Every robot a lesson runs on, in the order its steps take them: `planar2r → stanford`.
fn lesson_robots(lesson: &crate::teach::lesson::Lesson) -> String {
    let mut robots: Vec<&str> = vec![lesson.robot.as_str()];
    for step in &lesson.steps {
        let r = step.robot.as_deref().unwrap_or(&lesson.robot);
        if !robots.contains(&r) {
            robots.push(r);
        }
    }
    robots.join(" → ")
}

pub(super) fn render_lessons(app: &App, selected: usize, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let id_width = app.lessons.iter().map(|l| l.id.len()).max().unwrap_or(4).clamp(4, 24);
    let section_width = app
        .lessons
        .iter()
        .map(|l| crate::report::display_width(&section_label(&l.section)))
        .max()
        .unwrap_or(2)
        .clamp(2, 16);
    let open = app.lesson.map(|l| l.index);
    let lines: Vec<Line> = app
        .lessons
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let mark = if Some(k) == open { "●" } else { " " };
            let robots = TuiMsg::LessonRobots { robots: &lesson_robots(l), steps: l.steps.len() }.text(app.lang());
            let text = format!(
                "{mark} {}{}{} ({robots})",
                pad(&l.id, id_width + 1),
                pad(&section_label(&l.section), section_width + 1),
                l.title,
            );
            if k == selected { Line::styled(text, theme.highlight()) } else { Line::from(text) }
        })
        .collect();
    let width = lines.iter().map(Line::width).max().unwrap_or(40) + 4;
    let box_area = centred(area, u16::try_from(width.max(50)).unwrap_or(u16::MAX), lines_u16(lines.len() + 2));
    let rows = usize::from(box_area.height.saturating_sub(2)).max(1);
    let top = lines_u16(selected.saturating_sub(rows - 1));
    let block = overlay_block(&theme, app.text(&Msg::LessonsTitle));
    frame.render_widget(Clear, box_area);
    frame.render_widget(Paragraph::new(lines).block(block).scroll((top, 0)), box_area);
}

/// The end of `text` that fits in `room` columns, led by `…` when the start is cut (the
/// place being typed at stays in sight).
fn tail(text: &str, room: usize) -> String {
    if crate::report::display_width(text) <= room {
        return text.to_string();
    }
    let mut used = 1;
    let mut start = text.len();
    for (at, c) in text.char_indices().rev() {
        used += crate::report::display_width(c.encode_utf8(&mut [0; 4]));
        if used > room {
            break;
        }
        start = at;
    }
    format!("…{}", &text[start..])
}

pub(super) fn render_editor(app: &App, editor: &Editor, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let fields = app.fields();
    let names: Vec<String> = fields.iter().map(|&f| app.field_name(f)).collect();
    let width = names.iter().map(|n| crate::report::display_width(n)).max().unwrap_or(2);
    let text_width = usize::from(area.width.saturating_sub(4));
    let mut lines = vec![Line::styled(app.text(&Msg::EditorHint), theme.dim())];
    let mut at = 0;
    for (k, (&field, name)) in fields.iter().zip(&names).enumerate() {
        let value = format::number(app.field_value(field));
        if k == editor.selected {
            at = lines.len();
            lines.push(Line::from(vec![
                Span::styled(format!("▸ {}", pad(name, width + 1)), theme.accent()),
                Span::raw(format!("{} ", pad(&value, 9))),
                Span::styled(
                    format!("← {}▏", tail(&editor.input, text_width.saturating_sub(width + 16))),
                    theme.highlight(),
                ),
            ]));
            if let Some(why) = &editor.error {
                let red = theme.fg(theme.error);
                lines.push(Line::styled(app.text(&Msg::Refused), red.add_modifier(Modifier::BOLD)));
                for l in why.lines() {
                    lines.extend(
                        super::step::wrap(&format!("  {l}"), text_width, 4).into_iter().map(|l| Line::styled(l, red)),
                    );
                }
            }
        } else {
            lines.push(Line::from(format!("  {}{value}", pad(name, width + 1))));
        }
    }
    let rows = usize::from(area.height.saturating_sub(4)).max(1);
    let error_lines = editor.error.as_ref().map_or(0, |e| e.lines().count() + 1);
    let top = lines_u16((at + error_lines + 1).saturating_sub(rows).min(at));
    let mut shown: Vec<Line> = lines.into_iter().skip(usize::from(top)).take(rows).collect();
    shown.push(Line::styled(
        format!("τ = {}", format::list(&app.trace().tau)),
        theme.fg(theme.result).add_modifier(Modifier::BOLD),
    ));
    let block = overlay_block(&theme, app.text(&Msg::EditorTitle));
    frame.render_widget(Clear, area);
    frame.render_widget(Paragraph::new(shown).block(block), area);
}
