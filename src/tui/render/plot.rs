//! The plot view (key `t`): τᵢ(t) and its parts M q̈, V, G along a quintic move from the pose
//! the view was opened at to the goal pose q* (set in the editor), for the selected joint,
//! with a cursor. Moving the cursor puts the stepper's state at that instant, so the
//! recursion is stepped there.

use crate::batch::{Sample, profile};
use crate::dynamics::{JointKind, Quintic};
use crate::i18n::Msg;
use crate::tui::app::{Action, App};
use crate::tui::format;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition};

/// Samples along the move; the duration T.
pub const SAMPLES: usize = 101;
/// See [`SAMPLES`]: T in seconds.
pub const DURATION: f64 = 2.0;

/// The open plot view: the move, its samples, the cursor's sample and the joint shown.
#[derive(Clone, Debug, PartialEq)]
pub struct PlotView {
    /// The move q(t): a quintic from the start pose to the goal q*.
    pub path: Quintic,
    /// τ(t) along the move, [`SAMPLES`] of them.
    pub samples: Vec<Sample>,
    /// The cursor's sample: the state the stepper shows.
    pub cursor: usize,
    /// 0-based.
    pub joint: usize,
}

/// The goal q* when none was set: 45° further on every revolute joint, 0.1 on every prismatic one.
pub fn default_goal(app: &App) -> Vec<f64> {
    let step = |kind| if kind == JointKind::Revolute { std::f64::consts::FRAC_PI_4 } else { 0.1 };
    app.state().q.iter().zip(app.robot().joint_kinds()).map(|(q, k)| q + step(k)).collect()
}

impl PlotView {
    /// The move from the current pose to the goal, sampled on the arm as the stepper runs it.
    pub fn open(app: &App) -> Option<PlotView> {
        PlotView::from_start(app, app.state().q.clone())
    }

    /// The move from `start` to the goal.
    pub fn from_start(app: &App, start: Vec<f64>) -> Option<PlotView> {
        let goal = app.goal.clone().unwrap_or_else(|| default_goal(app));
        let path = Quintic::new(start, goal, DURATION).ok()?;
        let samples = profile(app.robot(), &path, SAMPLES);
        Some(PlotView { path, samples, cursor: 0, joint: 0 })
    }

    /// The time t of the cursor's sample, in seconds.
    pub fn time(&self) -> f64 {
        self.path.time(self.cursor, self.samples.len())
    }
}

/// The plot view's keys: ← → (h l) the cursor, < > ten samples, ↑ ↓ (k j) the joint; PgUp PgDn
/// Home End still step the recursion.
pub fn key_action(code: ratatui::crossterm::event::KeyCode) -> Option<Action> {
    use ratatui::crossterm::event::KeyCode;
    Some(match code {
        KeyCode::Right | KeyCode::Char('l') => Action::PlotCursor(1),
        KeyCode::Left | KeyCode::Char('h') => Action::PlotCursor(-1),
        KeyCode::Char('>') => Action::PlotCursor(10),
        KeyCode::Char('<') => Action::PlotCursor(-10),
        KeyCode::Down | KeyCode::Char('j') => Action::PlotJoint(1),
        KeyCode::Up | KeyCode::Char('k') => Action::PlotJoint(-1),
        KeyCode::Char('t') | KeyCode::Esc => Action::Plot,
        _ => return None,
    })
}

/// The curves: name, colour, value of joint k at a sample.
type Curve = (&'static str, Color, fn(&Sample, usize) -> f64);
const CURVES: [Curve; 4] = [
    ("τ", Color::White, |s, k| s.tau[k]),
    ("M q̈", Color::Cyan, |s, k| s.parts.m_qdd[k]),
    ("V", Color::Yellow, |s, k| s.parts.v[k]),
    ("G", Color::Green, |s, k| s.parts.g[k]),
];

/// Draws the open plot view in `area`.
pub fn render_plot(app: &App, frame: &mut Frame, area: Rect) {
    let Some(view) = &app.plot else { return };
    let k = view.joint.min(app.dof().saturating_sub(1));
    let points: Vec<Vec<(f64, f64)>> =
        CURVES.iter().map(|c| view.samples.iter().map(|s| (s.t, (c.2)(s, k))).collect()).collect();
    let (lo, hi) = points.iter().flatten().fold((0.0f64, 0.0f64), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
    let pad = ((hi - lo) * 0.05).max(1e-9);
    let (lo, hi) = (lo - pad, hi + pad);
    let t = view.time();
    let cursor = [(t, lo), (t, hi)];
    let mut datasets: Vec<Dataset> = CURVES
        .iter()
        .zip(&points)
        .map(|(c, p)| {
            Dataset::default()
                .name(c.0)
                .marker(Marker::Braille)
                .graph_type(GraphType::Line)
                .style(Style::new().fg(c.1))
                .data(p)
        })
        .collect();
    datasets.push(
        Dataset::default()
            .marker(Marker::Braille)
            .graph_type(GraphType::Line)
            .style(Style::new().fg(Color::Red))
            .data(&cursor),
    );
    let kind = app.robot().links.get(k).map_or(JointKind::Revolute, crate::dynamics::Link::joint);
    let unit = if kind == JointKind::Revolute { "N·m" } else { "N" };
    let sample = &view.samples[view.cursor.min(view.samples.len() - 1)];
    // The values at the cursor, each in its curve's colour: the title is also the legend.
    let name = if area.width >= 110 { format!("{} · ", app.text(&Msg::PlotTitle)) } else { String::new() };
    let mut title = vec![
        Span::styled(format!(" {name}{} {} ", app.text(&Msg::PlotJoint), k + 1), Style::new().fg(Color::Yellow)),
        Span::raw(format!("t = {} s:", format::number(t))),
    ];
    for c in &CURVES {
        title.push(Span::styled(format!(" {}={}", c.0, format::number((c.2)(sample, k))), Style::new().fg(c.1)));
    }
    title.push(Span::raw(format!(" {unit} ")));
    let title = Line::from(title);
    let label = |x: f64| Span::raw(format::number(x));
    let chart = Chart::new(datasets)
        .block(
            super::block(&app.colors(), String::new(), true)
                .title(title)
                .title_bottom(Line::from(format!(" {} ", app.text(&Msg::PlotKeys)))),
        )
        .legend_position(Some(LegendPosition::TopRight))
        .x_axis(
            Axis::default()
                .title(app.text(&Msg::PlotTime))
                .bounds([0.0, view.path.duration()])
                .labels([label(0.0), label(view.path.duration())]),
        )
        .y_axis(Axis::default().title(unit).bounds([lo, hi]).labels([label(lo), label(hi)]));
    frame.render_widget(ratatui::widgets::Clear, area);
    frame.render_widget(chart, area);
}

/// Applies a plot action: open / close the view, move its cursor (the stepper's state goes
/// to that instant), change its joint.
pub fn update_plot(app: &mut App, action: &Action) {
    match action {
        Action::Plot if app.plot.is_some() => app.plot = None,
        Action::Plot => {
            app.plot = PlotView::open(app);
            app.notice = Some(app.text(&Msg::PlotOpened));
        }
        Action::PlotCursor(d) => {
            let Some(view) = &mut app.plot else { return };
            let last = view.samples.len().saturating_sub(1);
            view.cursor = view.cursor.saturating_add_signed(*d as isize).min(last);
            let state = view.path.at(view.time());
            app.set_state(state);
        }
        Action::PlotJoint(d) => {
            let n = app.dof();
            if let Some(view) = &mut app.plot {
                view.joint = view.joint.saturating_add_signed(*d as isize).min(n.saturating_sub(1));
            }
        }
        _ => {}
    }
}
