//! The status bar: robot, convention, mode, gravity and where the stepper stands; the joint
//! state; the keys (or what the last action did).

use super::super::app::{App, Mode};
use super::super::format::{self, Notation};
use crate::report::display_width;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

/// The keys line on a narrow screen.
pub const SHORT_KEYS: &str = "←/→ step  e edit  r robot  L lessons  ? help  q quit";

/// The keys line of the status bar.
pub const KEYS: &str =
    "←/→ step  PgUp/PgDn link  e edit  r robot  s symbolic  g gravity  v view  L lessons  ? help  q quit";

/// The keys line while a lesson is open (narrow, then wide).
pub const LESSON_KEYS: &str = "n/p lesson step  J/K scroll it  ←/→ step  L/Esc close lesson  ? help  q quit";
pub const WIDE_LESSON_KEYS: &str =
    "n/p (or ]/[) lesson step  J/K scroll lesson  ←/→ step  s symbolic  e edit  L/Esc close lesson  ? help  q quit";

pub(super) fn render_status(app: &App, frame: &mut Frame, area: Rect) {
    let bold = Style::new().add_modifier(Modifier::BOLD);
    let dim = Style::new().fg(Color::DarkGray);
    let gravity = if app.gravity_on {
        let g = match (app.mode, &app.symbolic) {
            (Mode::Symbolic, Some(s)) => format::vector(&s.robot.gravity, &s.notation),
            _ => format::vector(&app.robot.gravity, &Notation::default()),
        };
        format!("gravity on {g}")
    } else {
        "gravity OFF (v̇₀ = 0)".into()
    };
    let view = if app.view_mode { " · VIEW: ←→↑↓ turn, v done" } else { "" };
    let info = format!(
        " · {} · {} DH · {} · {gravity}{view}",
        app.robot.joints(),
        app.robot.convention.word(),
        app.mode.word()
    );
    let place = format!("step {}/{} ", app.cursor + 1, app.trace.steps.len());
    let used = display_width(&app.model.id) + display_width(&info) + 1;
    let mut first = vec![Span::styled(format!(" {}", app.model.id), bold.fg(Color::Cyan)), Span::raw(info)];
    // Where the stepper stands goes right-aligned, when there is room (the step pane's title has it too).
    if let Some(fill) = usize::from(area.width).checked_sub(used + display_width(&place)) {
        first.extend([Span::raw(" ".repeat(fill)), Span::styled(place, dim)]);
    }
    let first = Line::from(first);
    let mut lines = vec![first];
    lines.extend(state_lines(app, area.width).into_iter().map(Line::from));
    let (wide, narrow) = if app.lesson.is_some() { (WIDE_LESSON_KEYS, LESSON_KEYS) } else { (KEYS, SHORT_KEYS) };
    lines.push(match &app.notice {
        Some(n) => Line::styled(format!(" {n}"), Style::new().fg(Color::Yellow)),
        None if display_width(wide) < usize::from(area.width) => Line::styled(format!(" {wide}"), dim),
        None => Line::styled(format!(" {narrow}"), dim),
    });
    frame.render_widget(Paragraph::new(lines), area);
}

/// `q […]  q̇ […]  q̈ […]`, on one line or, when that is too wide, on as many as it needs.
fn state_lines(app: &App, width: u16) -> Vec<String> {
    let parts = [
        format!("q {}", format::list(&app.state.q)),
        format!("q̇ {}", format::list(&app.state.qd)),
        format!("q̈ {}", format::list(&app.state.qdd)),
    ];
    let mut lines: Vec<String> = Vec::new();
    for part in parts {
        match lines.last_mut() {
            Some(line) if display_width(line) + 2 + display_width(&part) <= usize::from(width) => {
                line.push_str("  ");
                line.push_str(&part);
            }
            _ => lines.push(format!(" {part}")),
        }
    }
    lines
}

/// Lines the status bar takes on a screen `width` columns wide.
pub fn height(app: &App, width: u16) -> u16 {
    u16::try_from(state_lines(app, width).len() + 2).unwrap_or(3)
}
