//! A trace as text: a table for the terminal, JSON for scripts, Markdown and LaTeX worked
//! solutions. Every renderer reads a [`Trace`]; none recomputes dynamics.

pub mod display;
pub mod drawing;
mod escape;
pub mod exercise;
pub mod handout;
mod json;
pub mod latex;
mod markdown;
mod table;

pub use escape::{html_safe, latex_text, markdown_text, print_error, terminal_safe};
pub use json::{json, positive_zeros};
pub use latex::latex;
pub use markdown::markdown;
pub use table::table;

use crate::dynamics::{Convention, JointKind, JointState, Quantity, Robot, Step, Trace, Unit, Value};
use crate::robot::RobotModel;
use nalgebra::Vector3;

/// One numeric run of the recursion and what it ran on.
pub struct Run<'a> {
    /// The arm as its file describes it.
    pub model: &'a RobotModel,
    /// The arm with numbers: its links' DH parameters, masses and inertias, and gravity.
    pub robot: &'a Robot<f64>,
    /// q, q̇, q̈.
    pub state: &'a JointState<f64>,
    /// Every step of the recursion, and τ.
    pub trace: &'a Trace<f64>,
}

/// The unit of a step's value; τᵢ's depends on joint i's kind.
pub fn unit<T, U>(robot: &Robot<T>, step: &Step<U>) -> Unit {
    step.quantity.unit(joint_kind(robot, step.link))
}

/// Joint i's kind (1-based; the base's "joint" 0 counts as revolute: only τ asks, and it has i ≥ 1).
fn joint_kind<T>(robot: &Robot<T>, i: usize) -> JointKind {
    i.checked_sub(1).and_then(|k| robot.links.get(k)).map_or(JointKind::Revolute, crate::dynamics::Link::joint)
}

/// The units of τ₁ … τₙ: N·m at revolute joints, N at prismatic ones.
pub fn tau_units<T>(robot: &Robot<T>) -> Vec<Unit> {
    (1..=robot.links.len()).map(|i| Quantity::Tau.unit(joint_kind(robot, i))).collect()
}

/// The units of q, q̇ or q̈ (`order` 0, 1, 2) joint by joint: rad, rad/s, rad/s² at revolute
/// joints, m, m/s, m/s² at prismatic ones.
pub fn state_units<T>(robot: &Robot<T>, order: usize) -> Vec<&'static str> {
    let (angle, length) = [("rad", "m"), ("rad/s", "m/s"), ("rad/s²", "m/s²")][order.min(2)];
    robot.links.iter().map(|l| if l.joint() == JointKind::Revolute { angle } else { length }).collect()
}

/// `[a N·m, b N·m, c N]`: values, each with its unit.
pub fn with_units<'u>(
    values: &[f64],
    units: impl IntoIterator<Item = &'u str>,
    number: impl Fn(f64) -> String,
) -> String {
    let parts: Vec<String> = values.iter().zip(units).map(|(x, u)| format!("{} {u}", number(*x))).collect();
    format!("[{}]", parts.join(", "))
}

/// τ with each joint's unit: `[a N·m, b N·m, c N]`.
pub fn tau_with_units<T>(robot: &Robot<T>, tau: &[f64], number: impl Fn(f64) -> String) -> String {
    with_units(tau, tau_units(robot).iter().map(|u| u.unicode), number)
}

/// A number for people: six decimals, no `-0.000000`; below 10⁻³ (and above round-off, 10⁻⁹)
/// six significant digits, `1.23457e-6`, so that a small robot's values do not read as zeros.
pub fn fixed(x: f64) -> String {
    if (1e-9..1e-3).contains(&x.abs()) {
        return format!("{x:.5e}");
    }
    let s = format!("{x:.6}");
    if s.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        s.trim_start_matches('-').to_string()
    } else {
        s
    }
}

/// A number for worked solutions: at most six decimals, trailing zeros dropped (`9.81`, `0.866025`).
pub fn compact(x: f64) -> String {
    let s = fixed(x);
    let (mantissa, exponent) = s.split_once('e').map_or((s.as_str(), String::new()), |(m, e)| (m, format!("e{e}")));
    let mantissa = if mantissa.contains('.') { mantissa.trim_end_matches('0').trim_end_matches('.') } else { mantissa };
    format!("{mantissa}{exponent}")
}

/// `[a, b, c]` with [`compact`] numbers.
pub fn compact_list(values: &[f64]) -> String {
    format!("[{}]", values.iter().map(|x| compact(*x)).collect::<Vec<_>>().join(", "))
}

/// `[a, b, c]` with [`fixed`] numbers.
pub fn fixed_list(values: &[f64]) -> String {
    format!("[{}]", values.iter().map(|x| fixed(*x)).collect::<Vec<_>>().join(", "))
}

/// A value's entries: a vector's three, or a scalar alone.
pub fn vector_values(v: &Value<f64>) -> Vec<f64> {
    match v {
        Value::Vector(v) => v.iter().copied().collect(),
        Value::Scalar(x) => vec![*x],
    }
}

/// (x, y, z) of a vector.
pub fn vec3(v: &Vector3<f64>) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// "standard DH (the notes)" / "modified DH (Craig)".
pub fn convention_words(c: Convention) -> &'static str {
    match c {
        Convention::Standard => "standard DH (the notes, eqs 11–23)",
        Convention::Modified => "modified DH (Craig's iterative Newton–Euler)",
    }
}

/// The columns a terminal gives `s` (combining marks take none, wide characters two), as
/// ratatui counts them.
pub fn display_width(s: &str) -> usize {
    unicode_width::UnicodeWidthStr::width(s)
}

/// `s` padded with spaces to `width` display columns, and at least one space after it.
pub fn pad(s: &str, width: usize) -> String {
    format!("{s}{}", " ".repeat(width.saturating_sub(display_width(s)).max(1)))
}

/// `text` cut to at most `width` display columns, ending in `…` when it was cut.
pub fn truncate(text: &str, width: usize) -> String {
    if display_width(text) <= width {
        return text.to_string();
    }
    let room = width.saturating_sub(1);
    let mut out = String::new();
    let mut used = 0;
    for c in text.chars() {
        let w = display_width(c.encode_utf8(&mut [0; 4]));
        if used + w > room {
            break;
        }
        out.push(c);
        used += w;
    }
    let kept = out.trim_end().len();
    out.truncate(kept);
    if width > 0 {
        out.push('…');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::truncate;

    #[test]
    fn truncation_keeps_accents_and_ends_in_an_ellipsis() {
        assert_eq!(truncate("[0, 0, θ̇₁ + θ̇₂]", 40), "[0, 0, θ̇₁ + θ̇₂]");
        assert_eq!(truncate("[0, 0, θ̇₁ + θ̇₂]", 9), "[0, 0, θ̇…");
        assert_eq!(truncate("[0, 0, θ̇₁ + θ̇₂]", 8), "[0, 0,…");
        assert_eq!(truncate("abc", 0), "");
    }
}
