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
//! From [`ARM_WIDTH`] columns the arm takes 2/5 of the width, from [`SMALL_ARM_WIDTH`] a
//! narrower strip, below it none; an open lesson takes the arm's place (on a narrow screen
//! the table's: the step pane stays whole either way). The table gets at most 2/5 of the
//! height left by the status bar and keeps the current row in sight. `a` gives the arm the
//! whole screen above the status bar. Below [`MIN_WIDTH`]×[`MIN_HEIGHT`] the screen says how
//! large a terminal it needs. Every colour comes from the app's [`Theme`].

mod arm;
mod help;
mod lesson;
mod plot;
mod pose;
mod status;
mod step;
mod table;
mod worked;

pub use lesson::lesson_lines;
pub use step::step_lines;
pub use table::{Grid, grid};

use super::app::{App, Overlay};
use super::theme::Theme;
use crate::i18n::Msg;
use ratatui::Frame;
use ratatui::layout::{Alignment, Rect};
use ratatui::style::Modifier;
use ratatui::text::Line;
use ratatui::widgets::{Block, Paragraph, Wrap};

/// The smallest screen the stepper draws on.
pub const MIN_WIDTH: u16 = 60;
/// See [`MIN_WIDTH`].
pub const MIN_HEIGHT: u16 = 16;
/// From this width on, the arm takes 2/5 of the width beside the step.
pub const ARM_WIDTH: u16 = 90;
/// From this width on, a narrower arm ([`SMALL_ARM`] columns) is drawn beside the step.
pub const SMALL_ARM_WIDTH: u16 = 80;
/// The narrower arm's width, in columns (see [`SMALL_ARM_WIDTH`]).
pub const SMALL_ARM: u16 = 26;
/// The table: a header, nine quantities, two borders.
pub const TABLE_HEIGHT: u16 = 12;

/// Where each region goes on a screen of size `area`; `None` when it is too small.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Regions {
    /// The arm view, when there is room for it.
    pub arm: Option<Rect>,
    /// The step pane.
    pub right: Rect,
    /// The lesson pane, when a lesson is open.
    pub lesson: Option<Rect>,
    /// The quantity table (a lesson takes its place on a narrow screen).
    pub table: Option<Rect>,
    /// The status bar, the last line.
    pub status: Rect,
}

/// The layout of `app` on a screen of size `area`, shared by [`render`] and the mouse mapping.
pub fn regions(app: &App, area: Rect) -> Option<Regions> {
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        return None;
    }
    let (x, y, w, h) = (area.x, area.y, area.width, area.height);
    let status_h = status::height(app, w).min(h / 2);
    let status = Rect::new(x, y + h - status_h, w, status_h);
    if app.arm_only {
        let arm = Rect::new(x, y, w, h - status_h);
        return Some(Regions { arm: Some(arm), right: Rect::new(x, y, 0, 0), lesson: None, table: None, status });
    }
    // The step pane has the first claim on height: the table takes at most half of what is left.
    let table_h = TABLE_HEIGHT.min((h.saturating_sub(status_h) / 2).max(4));
    let top_h = h.saturating_sub(status_h + table_h);
    let table = Rect::new(x, y + top_h, w, table_h);
    let lesson = app.lesson.is_some();
    let arm_w = match w {
        w if w >= ARM_WIDTH => Some(w * 2 / 5),
        // A lesson needs more than the narrow strip: it takes the table's place instead.
        w if w >= SMALL_ARM_WIDTH && !lesson => Some(SMALL_ARM),
        _ => None,
    };
    let (left, right) = match arm_w {
        Some(arm_w) => (Some(Rect::new(x, y, arm_w, top_h)), Rect::new(x + arm_w, y, w - arm_w, top_h)),
        None => (None, Rect::new(x, y, w, top_h)),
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
    let theme = app.colors();
    frame.render_widget(Block::new().style(theme.base()), area);
    let Some(r) = regions(app, area) else {
        render_too_small(app, frame, area);
        return;
    };
    if let Some(arm) = r.arm {
        arm::render_arm(app, frame, arm);
    }
    if let Some(l) = r.lesson {
        lesson::render_lesson(app, frame, l);
    }
    if r.right.width > 0 {
        step::render_step(app, frame, r.right);
    }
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
        Overlay::Editor(editor) => {
            // Over the arm (or the lesson) when that is wide enough to type in, else over the step.
            let left = r.arm.or(r.lesson).filter(|l| l.width >= 40);
            let place = left.unwrap_or(if r.right.width > 0 { r.right } else { area });
            help::render_editor(app, editor, frame, place);
        }
        Overlay::Lessons { selected } => help::render_lessons(app, *selected, frame, area),
        Overlay::Pose { selected } => {
            let place = if r.right.width > 0 { r.right } else { r.arm.unwrap_or(area) };
            pose::render_pose(app, *selected, frame, place);
        }
    }
}

/// What a too small screen shows instead of a cramped stepper.
fn render_too_small(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let (width, height) = (area.width, area.height);
    let text = vec![
        Line::styled(app.text(&Msg::TooSmall), theme.base().add_modifier(Modifier::BOLD)),
        Line::from(app.text(&Msg::AtLeast { w: MIN_WIDTH, h: MIN_HEIGHT, width, height })),
        Line::styled(app.text(&Msg::ArmFrom { columns: SMALL_ARM_WIDTH }), theme.dim()),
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
pub(crate) fn block(theme: &Theme, title: String, active: bool) -> Block<'static> {
    let style = if active { theme.accent() } else { theme.dim() };
    Block::bordered().title(title).border_style(style).title_style(theme.fg(theme.text))
}

/// An overlay's box: cleared, in the theme's colours, its border in the accent colour.
pub(crate) fn overlay_block(theme: &Theme, title: String) -> Block<'static> {
    Block::bordered().title(title).border_style(theme.accent()).style(theme.base())
}
