//! The status bar: robot, convention, mode, gravity and where the stepper stands; the joint
//! state; every value that differs from the robot file; joints outside their `qlim`; the
//! keys (or what the last action did, wrapped).

use super::super::app::{App, Mode, Overlay};
use super::super::format::{self, Notation};
use super::step::wrap;
use crate::i18n::Msg;
use crate::report::display_width;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

/// The notice takes at most this many lines.
const NOTICE_LINES: usize = 3;

pub(super) fn render_status(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let gravity = if app.gravity_on() {
        let g = match (app.mode, &app.symbolic) {
            (Mode::Symbolic, Some(s)) => format::vector(&s.robot.gravity, &s.notation),
            _ => format::vector(&app.robot().gravity, &Notation::default()),
        };
        app.text(&Msg::GravityOn { g: &g })
    } else {
        app.text(&Msg::GravityOff)
    };
    let view = if app.view_mode { app.text(&Msg::ViewMode) } else { String::new() };
    let info = format!(
        " · {} · {} · {} · {gravity}{view}",
        app.robot().joints(),
        app.text(&Msg::Dh(app.robot().convention)),
        app.mode.text(app.lang)
    );
    let mut place = String::new();
    if app.playing {
        place.push_str(&app.text(&Msg::Playing { seconds: &format::number(app.play_seconds) }));
        place.push_str("  ");
    }
    if app.quiz {
        place.push_str(&app.text(&Msg::QuizOn));
        place.push_str("  ");
    }
    place.push_str(&app.text(&Msg::StepOf { k: app.cursor + 1, n: app.trace().steps.len() }));
    let used = 1 + display_width(&app.model().id) + display_width(&info);
    let mut first = vec![
        Span::styled(format!(" {}", app.model().id), theme.fg(theme.code).add_modifier(Modifier::BOLD)),
        Span::raw(info),
    ];
    // Where the stepper stands goes right-aligned, after at least two blanks, when there is
    // room (the step pane's title has it too).
    if let Some(fill) = usize::from(area.width).checked_sub(used + display_width(&place)).filter(|&f| f >= 2) {
        first.extend([Span::raw(" ".repeat(fill)), Span::styled(place, theme.dim())]);
    }
    let mut lines = vec![Line::from(first)];
    lines.extend(state_lines(app, area.width).into_iter().map(Line::from));
    lines.extend(change_lines(app, area.width).into_iter().map(|l| Line::styled(l, theme.accent())));
    lines.extend(limit_lines(app).into_iter().map(|l| Line::styled(l, theme.fg(theme.error))));
    match &app.notice {
        Some(_) => {
            lines.extend(notice_lines(app, area.width).into_iter().map(|l| Line::styled(l, theme.accent())));
        }
        None => lines.push(Line::styled(format!(" {}", keys(app, area.width)), theme.dim())),
    }
    frame.render_widget(Paragraph::new(lines), area);
}

/// The keys line that fits: the open mode's, wide or narrow.
fn keys(app: &App, width: u16) -> String {
    let (wide, narrow) = if matches!(app.overlay, Overlay::Pose { .. }) {
        (Msg::PoseKeys, Msg::PoseKeys)
    } else if app.arm_only {
        (Msg::ArmKeys, Msg::ArmKeys)
    } else if app.lesson.is_some() {
        (Msg::WideLessonKeys, Msg::LessonKeys)
    } else {
        (Msg::Keys, Msg::ShortKeys)
    };
    let wide = app.text(&wide);
    if display_width(&wide) < usize::from(width) { wide } else { app.text(&narrow) }
}

/// Items packed into lines of at most `width` columns, two blanks apart, each line led by a blank.
fn pack(items: impl IntoIterator<Item = String>, width: u16) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for part in items {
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

/// `q […]  q̇ […]  q̈ […]`, on one line or, when that is too wide, on as many as it needs.
fn state_lines(app: &App, width: u16) -> Vec<String> {
    pack(
        [
            format!("q {}", format::list(&app.state().q)),
            format!("q̇ {}", format::list(&app.state().qd)),
            format!("q̈ {}", format::list(&app.state().qdd)),
        ],
        width,
    )
}

/// `changed: l1 = 1.2  g⃗ = [0, 0, 0]`: every parameter and flag that differs from the file.
fn change_lines(app: &App, width: u16) -> Vec<String> {
    let changes = app.changes();
    if changes.is_empty() {
        return Vec::new();
    }
    let list = changes.join("  ");
    wrap(&app.text(&Msg::Changed { list: &list }), usize::from(width).saturating_sub(1), 2)
        .into_iter()
        .map(|l| format!(" {l}"))
        .collect()
}

/// `⚠ q₃ = -1 outside qlim [0.3048, 1.27]`, one per joint.
fn limit_lines(app: &App) -> Vec<String> {
    app.outside_limits()
        .into_iter()
        .map(|(joint, q, (lo, hi))| {
            let [value, lo, hi] = [q, lo, hi].map(format::number);
            format!(" {}", app.text(&Msg::OutsideLimits { joint: &joint, value: &value, lo: &lo, hi: &hi }))
        })
        .collect()
}

/// The notice, wrapped to at most [`NOTICE_LINES`] lines; the command `x` printed is never
/// cut, but broken between its flags, each line but the last ending in ` \` so that the lines
/// copied together run as one command.
fn notice_lines(app: &App, width: u16) -> Vec<String> {
    let Some(n) = &app.notice else { return Vec::new() };
    let width = usize::from(width).saturating_sub(1);
    if let Some(command) = app.commands.last().filter(|c| n.ends_with(c.as_str())) {
        return command_lines(&n[..n.len() - command.len()], command, width);
    }
    let mut lines: Vec<String> = n.lines().flat_map(|l| wrap(l, width, 2)).map(|l| format!(" {l}")).collect();
    lines.truncate(NOTICE_LINES);
    lines
}

/// `lead` and `command` in lines of at most `width` columns, broken only before a flag (` --`),
/// continued with ` \`; a flag too wide for a line has one of its own (the terminal clips it).
fn command_lines(lead: &str, command: &str, width: usize) -> Vec<String> {
    let mut parts = command.split(" --");
    let mut line = format!(" {lead}{}", parts.next().unwrap_or_default());
    let mut lines = Vec::new();
    for part in parts {
        let part = format!("--{part}");
        if display_width(&line) + 1 + display_width(&part) + 2 > width {
            lines.push(format!("{line} \\"));
            line = format!("   {part}");
        } else {
            line.push(' ');
            line.push_str(&part);
        }
    }
    lines.push(line);
    lines
}

/// Lines the status bar takes on a screen `width` columns wide.
pub fn height(app: &App, width: u16) -> u16 {
    let notice = if app.notice.is_some() { notice_lines(app, width).len() } else { 1 };
    let lines = 1 + state_lines(app, width).len() + change_lines(app, width).len() + limit_lines(app).len() + notice;
    u16::try_from(lines).unwrap_or(3)
}
