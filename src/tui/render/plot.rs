//! The plot view's drawing (its state, keys and update are the component `tui/plot.rs`):
//! τᵢ(t) and its parts M q̈, V, G for the selected joint, the cursor's instant in red, the
//! values at the cursor in the title, five labels up the y axis.

use crate::dynamics::JointKind;
use crate::i18n::Msg;
use crate::tui::app::App;
use crate::tui::format;
use crate::tui::plot::PlotView;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition};

/// Labels up the y axis, evenly spaced from its lowest to its highest value.
const Y_LABELS: usize = 5;

use crate::batch::Sample;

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
    let Some(view): Option<&PlotView> = app.plot() else { return };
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
        .y_axis(Axis::default().title(unit).bounds([lo, hi]).labels(y_labels(lo, hi).into_iter().map(label)));
    frame.render_widget(ratatui::widgets::Clear, area);
    frame.render_widget(chart, area);
}

/// [`Y_LABELS`] values from `lo` to `hi`, evenly spaced (the chart puts them evenly up the axis).
fn y_labels(lo: f64, hi: f64) -> Vec<f64> {
    let last = (Y_LABELS - 1) as f64;
    (0..Y_LABELS).map(|k| lo + (hi - lo) * k as f64 / last).collect()
}
