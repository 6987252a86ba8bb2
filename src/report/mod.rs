//! A trace as text: a table for the terminal, JSON for scripts, Markdown and LaTeX worked
//! solutions. Every renderer reads a [`Trace`]; none recomputes dynamics.

mod escape;
mod json;
pub mod latex;
mod markdown;
pub mod substitute;
mod table;

pub use escape::{html_safe, print_error, terminal_safe};

pub use json::json;
pub use latex::latex;
pub use markdown::markdown;
pub use table::table;

use crate::dynamics::{Convention, JointState, Robot, Trace, Value};
use crate::robot::RobotModel;
use nalgebra::Vector3;

/// One numeric run of the recursion and what it ran on.
pub struct Run<'a> {
    pub model: &'a RobotModel,
    pub robot: &'a Robot<f64>,
    pub state: &'a JointState<f64>,
    pub trace: &'a Trace<f64>,
}

/// A number for people: six decimals, no `-0.000000`.
pub fn fixed(x: f64) -> String {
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
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

/// `[a, b, c]` with [`compact`] numbers.
pub fn compact_list(values: &[f64]) -> String {
    format!("[{}]", values.iter().map(|x| compact(*x)).collect::<Vec<_>>().join(", "))
}

/// `[a, b, c]` with [`fixed`] numbers.
pub fn fixed_list(values: &[f64]) -> String {
    format!("[{}]", values.iter().map(|x| fixed(*x)).collect::<Vec<_>>().join(", "))
}

pub fn vector_values(v: &Value<f64>) -> Vec<f64> {
    match v {
        Value::Vector(v) => v.iter().copied().collect(),
        Value::Scalar(x) => vec![*x],
    }
}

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

/// The number of characters a terminal shows (combining marks take no column).
pub fn display_width(s: &str) -> usize {
    s.chars().filter(|c| !('\u{300}'..='\u{36f}').contains(c)).count()
}

/// `s` padded with spaces to `width` display columns, and at least one space after it.
pub fn pad(s: &str, width: usize) -> String {
    format!("{s}{}", " ".repeat(width.saturating_sub(display_width(s)).max(1)))
}
