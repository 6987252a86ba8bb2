//! The plot view (key `t`), a component: its state ([`PlotView`]), keys ([`key_action`]) and
//! update ([`update_plot`]); `render/plot.rs` draws it. τᵢ(t) and its parts M q̈, V, G along a
//! quintic move from the pose the view was opened at to the goal pose q* (set in the editor),
//! for the selected joint, with a cursor. Moving the cursor puts the stepper's state at that
//! instant, so the recursion is stepped there.

use crate::batch::{Sample, profile};
use crate::dynamics::{JointKind, Quintic};
use crate::i18n::Msg;
use crate::tui::app::{Action, App};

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

/// The goal q* when none was set: 45° further on every revolute joint, 0.1 on every prismatic
/// one, within the joint's `qlim` (back the other way when q is at the top of its range).
pub fn default_goal(app: &App) -> Vec<f64> {
    let links = &app.model().links;
    let step = |kind| if kind == JointKind::Revolute { std::f64::consts::FRAC_PI_4 } else { 0.1 };
    app.state()
        .q
        .iter()
        .zip(app.robot().joint_kinds())
        .enumerate()
        .map(|(k, (&q, kind))| {
            let Some((lo, hi)) = links.get(k).and_then(|l| l.qlim) else { return q + step(kind) };
            let up = (q + step(kind)).clamp(lo, hi);
            if up > q { up } else { (q - step(kind)).clamp(lo, hi) }
        })
        .collect()
}

impl PlotView {
    /// The move from the current pose to the goal, sampled on the arm as the stepper runs it.
    pub fn open(app: &App) -> Option<PlotView> {
        PlotView::from_start(app, app.state().q.clone())
    }

    /// The move from `start` to the goal.
    pub fn from_start(app: &App, start: Vec<f64>) -> Option<PlotView> {
        let goal = app.goal().map_or_else(|| default_goal(app), <[f64]>::to_vec);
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
