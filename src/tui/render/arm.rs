//! The arm: links, joints and frame axes from the forward kinematics, projected orthographically
//! along the view direction; the current link highlighted; in the backward iterations the force
//! f and moment n at the joint as arrows (length ∝ magnitude, the longest of the trace 0.3 of
//! the arm's reach; a moment also as a curved arrow about its axis, so that one pointing at the
//! viewer still shows), with their numbers in a legend.
//!
//! Links are drawn two dots thick. The arm-only view (`a`, for a projector) draws in half-block
//! cells (a dot is half a cell) with links three dots thick, frame axes and arrows two, the
//! joints' numbers in a 3×5-dot font and the axes of the current step's frame named x, y, z.

use super::super::app::{App, frame_pose};
use super::super::camera::View;
use super::super::format;
use super::super::theme::Theme;
use super::block;
use super::step::heading;
use crate::dynamics::{Convention, Phase, Quantity, Step, Value};
use crate::i18n::Msg;
use crate::report::display_width;
use nalgebra::Vector3;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier};
use ratatui::symbols::Marker;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;
use ratatui::widgets::canvas::{Canvas, Line as Segment, Points};

/// What a segment is, for its thickness.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Link,
    Axis,
    Arrow,
}

/// The digits 0–9 in a 3×5-dot font, rows from the top, bit 2 the left column.
const DIGITS: [[u8; 5]; 10] = [
    [7, 5, 5, 5, 7],
    [2, 6, 2, 2, 7],
    [7, 1, 7, 4, 7],
    [7, 1, 7, 1, 7],
    [5, 5, 7, 1, 1],
    [7, 4, 7, 1, 7],
    [7, 4, 7, 5, 7],
    [7, 1, 2, 2, 2],
    [7, 5, 7, 5, 7],
    [7, 5, 7, 1, 7],
];

/// The longest arrow, as a fraction of the arm's reach.
const ARROW: f64 = 0.3;
/// Frame axes, as a fraction of the reach.
const AXIS: f64 = 0.1;
/// The largest moment's curved arrow: its radius, as a fraction of the reach.
const ARC: f64 = 0.12;

/// What is drawn, already projected: segments and labels in screen units (right, up).
#[derive(Default)]
struct Scene {
    segments: Vec<(f64, f64, f64, f64, Color, Kind)>,
    /// (x, y, text, colour, cells to the right of the point).
    labels: Vec<(f64, f64, String, Color, u16)>,
    /// Joints: (x, y, number, colour), drawn large in the arm-only view.
    joints: Vec<(f64, f64, usize, Color)>,
    /// Axis ends: (x, y, letter, colour), named in the arm-only view.
    axis_ends: Vec<(f64, f64, &'static str, Color)>,
    /// Points that must be in sight (the arm and its axes).
    extent: Vec<(f64, f64)>,
}

impl Scene {
    fn segment(&mut self, a: (f64, f64), b: (f64, f64), color: Color, frame: bool) {
        let kind = if frame { Kind::Link } else { Kind::Arrow };
        self.segment_of(a, b, color, frame, kind);
    }

    fn segment_of(&mut self, a: (f64, f64), b: (f64, f64), color: Color, frame: bool, kind: Kind) {
        if [a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
            self.segments.push((a.0, a.1, b.0, b.1, color, kind));
            if frame {
                self.extent.extend([a, b]);
            }
        }
    }

    /// A curved arrow about `axis` (unit, in {0}) through `at`: three quarters of a circle
    /// turning by the right-hand rule, head at the end; seen edge-on it is a line.
    fn arc(&mut self, view: View, at: &Vector3<f64>, axis: &Vector3<f64>, radius: f64, color: Color) {
        let helper = if axis.x.abs() < 0.9 { Vector3::x() } else { Vector3::y() };
        let e1 = axis.cross(&helper).normalize();
        let e2 = axis.cross(&e1);
        let point = |t: f64| view.project(&(at + (e1 * t.cos() + e2 * t.sin()) * radius));
        let steps = 24;
        let end = 1.5 * std::f64::consts::PI;
        let mut last = point(0.0);
        for k in 1..=steps {
            let next = point(end * f64::from(k) / f64::from(steps));
            self.segment(last, next, color, false);
            last = next;
        }
        let before = point(end - 0.35);
        self.arrow(before, last, color, false, 0.5 * radius);
    }

    /// An arrow with one head (a force) or two (a moment), heads drawn on the screen plane.
    fn arrow(&mut self, from: (f64, f64), to: (f64, f64), color: Color, double: bool, size: f64) {
        self.segment(from, to, color, false);
        let (dx, dy) = (to.0 - from.0, to.1 - from.1);
        let len = dx.hypot(dy);
        if len < 1e-9 {
            return;
        }
        let h = size.min(0.4 * len);
        let (ux, uy) = (dx / len, dy / len);
        let mut tip = to;
        for _ in 0..if double { 2 } else { 1 } {
            for angle in [0.45f64, -0.45] {
                let (s, c) = angle.sin_cos();
                let (bx, by) = (ux * c - uy * s, ux * s + uy * c);
                self.segment(tip, (tip.0 - h * bx, tip.1 - h * by), color, false);
            }
            tip = (tip.0 - 0.6 * h * ux, tip.1 - 0.6 * h * uy);
        }
    }
}

/// The magnitude of a vector value (0 for a scalar).
fn norm(v: &Value<f64>) -> f64 {
    match v {
        Value::Vector(v) => v.norm(),
        Value::Scalar(_) => 0.0,
    }
}

fn vector(v: &Value<f64>) -> Vector3<f64> {
    match v {
        Value::Vector(v) => *v,
        Value::Scalar(_) => Vector3::zeros(),
    }
}

/// The latest f and n at or before the cursor, when the cursor is in the backward iterations.
fn loads(app: &App) -> Option<(&Step<f64>, &Step<f64>)> {
    let step = app.step()?;
    if step.phase != Phase::Backward {
        return None;
    }
    let f = app.trace().latest(Quantity::f, app.cursor)?;
    let n = app.trace().latest(Quantity::n, app.cursor)?;
    Some((f, n))
}

/// The largest |f| and |n| of the trace: the arrows' common scale.
fn scale(app: &App, quantity: Quantity) -> f64 {
    app.trace().steps.iter().filter(|s| s.quantity == quantity).map(|s| norm(&s.value)).fold(0.0, f64::max)
}

fn reach(app: &App) -> f64 {
    let base = app.poses().first().map_or_else(Vector3::zeros, |p| p.origin);
    let r = app.poses().iter().map(|p| (p.origin - base).norm()).fold(0.0, f64::max);
    if r.is_finite() && r > 1e-6 { r } else { 1.0 }
}

fn scene(app: &App, theme: &Theme) -> Scene {
    let (link_color, current_color) = (theme.link, theme.accent);
    let mut scene = Scene::default();
    let view = app.view;
    let project = |p: &Vector3<f64>| view.project(p);
    let reach = reach(app);
    let current = app.step().map(|s| (s.link, s.frame, s.phase));
    let poses = app.poses();
    let n = app.dof();

    // Frame axes and numbers.
    for (j, pose) in poses.iter().enumerate() {
        let o = project(&pose.origin);
        for (axis, color) in theme.axes.iter().enumerate() {
            let end = project(&(pose.origin + pose.rotation.column(axis) * (AXIS * reach)));
            scene.segment_of(o, end, *color, true, Kind::Axis);
            if current.is_some_and(|c| c.1 == j) {
                scene.axis_ends.push((end.0, end.1, ["x", "y", "z"][axis], *color));
            }
        }
        let label_color = if current.is_some_and(|c| c.1 == j) { current_color } else { theme.dim };
        if !app.arm_only {
            scene.labels.push((o.0, o.1, format!("{j}"), label_color, 1));
        }
    }

    // Links: o_{i-1} → (d along z_{i-1}, standard; a along x_{i-1}, modified) → o_i.
    let link_of_segment = |i: usize| match app.robot().convention {
        Convention::Standard => i,
        Convention::Modified => i - 1,
    };
    for i in 1..poses.len() {
        let (prev, here) = (&poses[i - 1], &poses[i]);
        let Some((_, p)) = app.trace().geometry.get(i - 1) else { continue };
        let bend = match app.robot().convention {
            Convention::Standard => Vector3::new(0.0, 0.0, p.z),
            Convention::Modified => Vector3::new(p.x, 0.0, 0.0),
        };
        let elbow = prev.origin + prev.rotation * bend;
        let link = link_of_segment(i);
        let color = match current {
            Some((l, _, phase)) if l == link && l > 0 && phase != Phase::Init => current_color,
            _ if link == 0 => theme.dim,
            _ => link_color,
        };
        scene.segment(project(&prev.origin), project(&elbow), color, true);
        scene.segment(project(&elbow), project(&here.origin), color, true);
    }
    if app.robot().convention == Convention::Modified
        && let Some(last) = poses.last()
    {
        let tip = last.origin + last.rotation * app.robot().tip.position;
        let color = if current.is_some_and(|c| c.0 == n && c.2 != Phase::Init) { current_color } else { link_color };
        scene.segment(project(&last.origin), project(&tip), color, true);
    }

    // Joints: on z_{i-1} at o_{i-1} (standard), at o_i (modified).
    for i in 1..=n {
        let at = match app.robot().convention {
            Convention::Standard => poses.get(i - 1),
            Convention::Modified => poses.get(i),
        };
        if let Some(pose) = at {
            let (x, y) = project(&pose.origin);
            let color =
                if current.is_some_and(|c| c.0 == i && c.2 != Phase::Init) { current_color } else { link_color };
            scene.labels.push((x, y, "●".into(), color, 0));
            scene.joints.push((x, y, i, color));
        }
    }

    // f and n at the joint, in the backward iterations. Every arrow of the trace is kept in
    // sight, so the drawing does not rescale from step to step.
    let shown = loads(app);
    let (top_f, top_n) = (scale(app, Quantity::f), scale(app, Quantity::n));
    for step in &app.trace().steps {
        let (color, double, top) = match step.quantity {
            Quantity::f => (theme.force, false, top_f),
            Quantity::n => (theme.moment, true, top_n),
            _ => continue,
        };
        let Some((origin, rotation)) = frame_pose(app, step.frame) else { continue };
        if step.phase != Phase::Backward || top <= format::ZERO || norm(&step.value) <= format::ZERO {
            continue;
        }
        let v = rotation * vector(&step.value);
        let tip = origin + v * (ARROW * reach / top);
        let radius = ARC * reach * (norm(&step.value) / top).sqrt().max(0.3);
        let (o, t) = (project(&origin), project(&tip));
        scene.extent.extend([t, (o.0 - radius, o.1 - radius), (o.0 + radius, o.1 + radius)]);
        if shown.is_some_and(|(f, n)| std::ptr::eq(f, step) || std::ptr::eq(n, step)) {
            let head = if app.arm_only { 0.1 } else { 0.06 };
            scene.arrow(o, t, color, double, head * reach);
            if double {
                scene.arc(view, &origin, &v.normalize(), radius, color);
            }
        }
    }
    scene
}

/// Bounds around the scene with the arrows' room, and equal units across and up (a terminal
/// cell is about twice as tall as it is wide).
fn bounds(scene: &Scene, reach: f64, area: Rect) -> ([f64; 2], [f64; 2]) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in &scene.extent {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite()) {
        (x0, x1, y0, y1) = (-1.0, 1.0, -1.0, 1.0);
    }
    let margin = 0.05 * reach;
    let (cx, cy) = (f64::midpoint(x0, x1), f64::midpoint(y0, y1));
    let (w, h) = (f64::from(area.width.max(1)), f64::from(area.height.max(1)));
    let unit = ((x1 - x0 + 2.0 * margin) / w).max((y1 - y0 + 2.0 * margin) / (2.0 * h)).max(1e-9);
    let (hx, hy) = (unit * w / 2.0, unit * h);
    ([cx - hx, cx + hx], [cy - hy, cy + hy])
}

fn view_name(app: &App) -> String {
    match app.view.preset() {
        Some(p) => app.text(&Msg::ViewName { preset: p.name() }),
        None => app.text(&Msg::ViewAngles {
            azimuth: &format!("{:.0}", app.view.azimuth),
            elevation: &format!("{:.0}", app.view.elevation),
        }),
    }
}

/// The legend under the drawing: f and n with their numbers, or what the colours mean.
fn legend(app: &App, theme: &Theme, width: u16) -> Vec<Line<'static>> {
    let dim = theme.dim();
    match loads(app) {
        Some((f, n)) => {
            let line = |s: &Step<f64>, color: Color, what: &str| {
                let value =
                    format!("{what} {} = {}", s.notation(), format::value(&s.value, &format::Notation::default()));
                let size = format!("  |{what}| {}", format::number(norm(&s.value)));
                let fits = display_width(&value) + display_width(&size) <= usize::from(width);
                let mut spans = vec![Span::styled(value, theme.fg(color).add_modifier(Modifier::BOLD))];
                if fits {
                    spans.push(Span::styled(size, dim));
                }
                Line::from(spans)
            };
            let (top_f, top_n) = (format::number(scale(app, Quantity::f)), format::number(scale(app, Quantity::n)));
            let mut lines = vec![line(f, theme.force, "f"), line(n, theme.moment, "n")];
            // The narrow arm (80 columns) keeps its height for the drawing.
            if width >= 30 {
                lines.push(Line::styled(app.text(&Msg::LongestArrow { f: &top_f, n: &top_n }), dim));
            }
            lines
        }
        None => vec![Line::from(vec![
            Span::styled("x", theme.fg(theme.axes[0])),
            Span::styled(" y", theme.fg(theme.axes[1])),
            Span::styled(" z", theme.fg(theme.axes[2])),
            Span::styled(app.text(&Msg::Axes), dim),
            Span::styled(app.text(&Msg::CurrentLink), theme.current()),
        ])],
    }
}

/// Dots a segment of `kind` is thick: (main view, arm-only view).
fn thickness(kind: Kind, arm_only: bool) -> u8 {
    match (kind, arm_only) {
        (Kind::Link, false) => 2,
        (Kind::Link, true) => 3,
        (Kind::Axis | Kind::Arrow, false) => 1,
        (Kind::Axis | Kind::Arrow, true) => 2,
    }
}

/// The segment and its parallels one dot apart, `dots` in all, centred on it (`dot`: a dot's
/// size across and up, in canvas units).
fn thick(seg: (f64, f64, f64, f64), dots: u8, dot: (f64, f64)) -> impl Iterator<Item = (f64, f64, f64, f64)> {
    let (x1, y1, x2, y2) = seg;
    // The normal, in dots, then back in canvas units.
    let (dx, dy) = ((x2 - x1) / dot.0, (y2 - y1) / dot.1);
    let len = dx.hypot(dy);
    let (nx, ny) = if len > 1e-9 { (-dy / len * dot.0, dx / len * dot.1) } else { (0.0, 0.0) };
    (0..dots).map(move |j| {
        let k = f64::from(j) - f64::from(dots - 1) / 2.0;
        (x1 + k * nx, y1 + k * ny, x2 + k * nx, y2 + k * ny)
    })
}

/// The dots of `number` in the 3×5 font, its lower left corner at `at` (`dot`: a dot's size).
fn digits(number: usize, at: (f64, f64), dot: (f64, f64)) -> Vec<(f64, f64)> {
    let mut points = Vec::new();
    for (d, c) in number.to_string().chars().enumerate() {
        let Some(glyph) = c.to_digit(10).and_then(|k| DIGITS.get(k as usize)) else { continue };
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..3u8 {
                if bits & (4 >> col) != 0 {
                    let x = at.0 + (4.0 * d as f64 + f64::from(col)) * dot.0;
                    let y = at.1 + (4.0 - row as f64) * dot.1;
                    points.push((x, y));
                }
            }
        }
    }
    points
}

pub(super) fn render_arm(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let mut title = app.text(&Msg::ArmTitle { view: &view_name(app) });
    if app.arm_only
        && let Some(step) = app.step()
    {
        title = format!("{title}· {} · {} ", step.notation(), heading(step, app.lang));
    }
    let b = block(&theme, title, app.view_mode);
    let inner = b.inner(area);
    frame.render_widget(b, area);
    let legend = legend(app, &theme, inner.width);
    let legend_h = u16::try_from(legend.len()).unwrap_or(0).min(inner.height / 2);
    let canvas_area = Rect { height: inner.height - legend_h, ..inner };
    let legend_area = Rect { y: inner.y + canvas_area.height, height: legend_h, ..inner };
    let scene = scene(app, &theme);
    let (xb, yb) = bounds(&scene, reach(app), canvas_area);
    let (cols, rows) = (f64::from(canvas_area.width.max(1)), f64::from(canvas_area.height.max(1)));
    let cell = (xb[1] - xb[0]) / cols;
    let (marker, per_cell) = if app.arm_only { (Marker::HalfBlock, (1.0, 2.0)) } else { (Marker::Braille, (2.0, 4.0)) };
    let dot = ((xb[1] - xb[0]) / (cols * per_cell.0), (yb[1] - yb[0]) / (rows * per_cell.1));
    let canvas =
        Canvas::default().background_color(theme.background).marker(marker).x_bounds(xb).y_bounds(yb).paint(|ctx| {
            for &(x1, y1, x2, y2, color, kind) in &scene.segments {
                for (a, b, c, d) in thick((x1, y1, x2, y2), thickness(kind, app.arm_only), dot) {
                    ctx.draw(&Segment::new(a, b, c, d, color));
                }
            }
            if app.arm_only {
                // On a layer of their own, so a link under a digit does not blur it; each of the
                // font's dots drawn 2×2 where there is room.
                ctx.layer();
                let scale: u8 = if canvas_area.width >= 60 { 2 } else { 1 };
                for &(x, y, number, color) in &scene.joints {
                    let at = (x + 5.0 * dot.0, y + 2.0 * dot.1);
                    let mut coords = Vec::new();
                    for (px, py) in digits(number, (0.0, 0.0), dot) {
                        for (sx, sy) in (0..scale).flat_map(|a| (0..scale).map(move |b| (a, b))) {
                            let (sx, sy) = (f64::from(sx) * dot.0, f64::from(sy) * dot.1);
                            coords.push((at.0 + px * f64::from(scale) + sx, at.1 + py * f64::from(scale) + sy));
                        }
                    }
                    ctx.draw(&Points { coords: &coords, color });
                }
            }
            ctx.layer();
            for (x, y, text, color, right) in &scene.labels {
                let x = x + f64::from(*right) * cell;
                ctx.print(x, *y, Span::styled(text.clone(), theme.fg(*color).add_modifier(Modifier::BOLD)));
            }
            if app.arm_only {
                for (x, y, letter, color) in &scene.axis_ends {
                    ctx.print(*x, *y, Span::styled(*letter, theme.fg(*color).add_modifier(Modifier::BOLD)));
                }
            }
        });
    frame.render_widget(canvas, canvas_area);
    frame.render_widget(Paragraph::new(legend), legend_area);
}
