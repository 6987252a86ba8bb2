//! Drawing, as a pure function of the [`App`]: [`render`] lays out the screen and calls one
//! `render_*` helper per region.
//!
//! ```text
//! ┌ arm (or lesson) ┐┌ step ────────────────────────────┐
//! │  canvas         ││ phase · i · equation             │
//! │  f, n legend    ││ formula, numbers put in, result  │
//! └─────────────────┘└──────────────────────────────────┘
//! ┌ quantities: ω ω̇ v̇ v̇c F N f n τ × frames ────────────┐
//! └────────────────────────────────────────────────────┘
//!  robot · convention · mode · gravity          step k/N
//!  q q̇ q̈
//!  keys (or the last action's notice)
//! ```
//! The arm is left out below [`ARM_WIDTH`] columns; an open lesson takes the arm's place
//! (below [`ARM_WIDTH`], the table's: the step pane stays whole either way); below
//! [`MIN_WIDTH`]×[`MIN_HEIGHT`] the screen says how large a terminal it needs.

mod arm;
mod help;
mod lesson;
pub mod plot;
mod status;
mod step;
mod table;

pub use lesson::lesson_lines;
pub use step::step_lines;
pub use table::{Grid, grid};

use super::app::{App, Overlay};
use ratatui::Frame;
use ratatui::layout::{Alignment, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Wrap};

/// The smallest screen the stepper draws on.
pub const MIN_WIDTH: u16 = 60;
pub const MIN_HEIGHT: u16 = 16;
/// From this width on, the arm is drawn beside the step.
pub const ARM_WIDTH: u16 = 90;
/// The table: a header, nine quantities, two borders.
pub const TABLE_HEIGHT: u16 = 12;

/// Where each region goes on a screen of size `area`; `None` when it is too small.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Regions {
    pub arm: Option<Rect>,
    /// The step pane.
    pub right: Rect,
    /// The lesson pane, when a lesson is open.
    pub lesson: Option<Rect>,
    /// The quantity table (a lesson takes its place on a narrow screen).
    pub table: Option<Rect>,
    pub status: Rect,
}

/// The layout of `app` on a screen of size `area`, shared by [`render`] and the mouse mapping.
pub fn regions(app: &App, area: Rect) -> Option<Regions> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return None;
    }
    let (x, y, w, h) = (area.x, area.y, area.width, area.height);
    let status_h = status::height(app, w);
    // The step pane has the first claim on height: the table takes at most half of what is left.
    let table_h = TABLE_HEIGHT.min((h.saturating_sub(status_h) / 2).max(4));
    let top_h = h.saturating_sub(status_h + table_h);
    let status = Rect::new(x, y + h - status_h, w, status_h);
    let table = Rect::new(x, y + top_h, w, table_h);
    let lesson = app.lesson.is_some();
    let (left, right) = if w >= ARM_WIDTH {
        let arm_w = w * 2 / 5;
        (Some(Rect::new(x, y, arm_w, top_h)), Rect::new(x + arm_w, y, w - arm_w, top_h))
    } else {
        (None, Rect::new(x, y, w, top_h))
    };
    let (arm, lesson, table) = match (left, lesson) {
        (left, false) => (left, None, Some(table)),
        (Some(left), true) => (None, Some(left), Some(table)),
        (None, true) => (None, Some(table), None),
    };
    Some(Regions { arm, right, lesson, table, status })
}

/// Draws the whole screen.
pub fn render(app: &App, frame: &mut Frame) {
    let area = frame.area();
    let Some(r) = regions(app, area) else {
        render_too_small(frame, area);
        return;
    };
    if let Some(arm) = r.arm {
        arm::render_arm(app, frame, arm);
    }
    if let Some(l) = r.lesson {
        lesson::render_lesson(app, frame, l);
    }
    step::render_step(app, frame, r.right);
    if let Some(t) = r.table {
        table::render_table(app, frame, t);
    }
    if app.plot.is_some() {
        // The plot takes the table's place, so the arm and the step stay in view as it moves.
        plot::render_plot(app, frame, r.table.or(r.lesson).or(r.arm).unwrap_or(r.right));
    }
    status::render_status(app, frame, r.status);
    match &app.overlay {
        Overlay::None => {}
        Overlay::Help => help::render_help(app, frame, area),
        Overlay::Picker { selected, error } => help::render_picker(app, *selected, error.as_deref(), frame, area),
        Overlay::Editor(editor) => help::render_editor(app, editor, frame, r.arm.or(r.lesson).unwrap_or(r.right)),
        Overlay::Lessons { selected } => help::render_lessons(app, *selected, frame, area),
    }
}

/// What a too small screen shows instead of a cramped stepper.
fn render_too_small(frame: &mut Frame, area: Rect) {
    let text = vec![
        Line::styled("nelab needs a larger terminal", Style::new().add_modifier(Modifier::BOLD)),
        Line::from(format!("at least {MIN_WIDTH}×{MIN_HEIGHT}, this one is {}×{}", area.width, area.height)),
        Line::styled("(the arm appears from 90 columns; q quits)", Style::new().fg(Color::DarkGray)),
    ];
    let lines = u16::try_from(text.len()).unwrap_or(u16::MAX);
    let top = area.height.saturating_sub(lines) / 2;
    let inner = Rect::new(area.x, area.y + top, area.width, area.height - top);
    frame.render_widget(Paragraph::new(text).alignment(Alignment::Center).wrap(Wrap { trim: true }), inner);
}

/// The farthest a pane of `height` rows showing `lines` lines scrolls: its last page, full.
pub(crate) fn full_page(lines: usize, height: u16) -> u16 {
    u16::try_from(lines.saturating_sub(usize::from(height))).unwrap_or(u16::MAX)
}

/// A bordered block whose title is highlighted when `active`.
pub(crate) fn block(title: String, active: bool) -> Block<'static> {
    let style = if active { Style::new().fg(Color::Yellow) } else { Style::new() };
    Block::bordered().title(title).border_style(style)
}
