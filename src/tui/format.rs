//! Values as the stepper shows them. Numbers: four significant digits, no `-0`, no round-off
//! noise. Closed forms (`Expr`): the textbook layout in Unicode, `m₂ l₁ l₂ c₂ θ̈₁ + …`.
//!
//! Every cell and every substituted operand goes through [`Show`], so the numeric trace and
//! the symbolic one render through the same table and step code. A closed form needs to know
//! the joints (θ₁ or d₃) and is slow to lay out, so [`Notation`] carries the joints and the
//! text of every expression of a symbolic trace, laid out once when the trace is computed.

use crate::derive::textbook;
use crate::dynamics::{JointKind, Value};
use crate::report::truncate;
use crate::symbolic::Expr;
use nalgebra::Vector3;
use std::collections::HashMap;

/// What a value needs to read as on the board: the joints' kinds (θ₁ or d₃) and the
/// textbook text of the expressions already laid out. Numbers need nothing of it.
#[derive(Clone, Debug, Default)]
pub struct Notation {
    /// Joint i's kind, for θᵢ or dᵢ.
    pub joints: Vec<JointKind>,
    texts: HashMap<Expr, String>,
}

impl Notation {
    /// The notation of an arm with these joints, nothing laid out yet.
    pub fn new(joints: Vec<JointKind>) -> Notation {
        Notation { joints, texts: HashMap::new() }
    }

    /// Lays `e` out once; [`Notation::text`] then reads it back.
    pub fn learn(&mut self, e: &Expr) {
        let joints = &self.joints;
        self.texts.entry(e.clone()).or_insert_with(|| textbook(e).unicode(joints));
    }

    /// The textbook text of `e` (laid out now if it was not learnt).
    pub fn text(&self, e: &Expr) -> String {
        self.texts.get(e).cloned().unwrap_or_else(|| textbook(e).unicode(&self.joints))
    }

    /// How many expressions are laid out.
    pub fn len(&self) -> usize {
        self.texts.len()
    }

    /// No expression is laid out.
    pub fn is_empty(&self) -> bool {
        self.texts.is_empty()
    }
}

/// How a step's value reads on screen.
pub trait Show {
    /// The value as text: a number, a vector `[a, b, c]` or a closed form.
    fn show(&self, notation: &Notation) -> String;

    /// As a factor in a product: negative values and sums in parentheses, `(-0.3)·[0, 0, 1]`.
    fn factor(&self, notation: &Notation) -> String {
        let s = self.show(notation);
        if s.starts_with(['-', '−']) || s.contains(' ') { format!("({s})") } else { s }
    }
}

impl Show for f64 {
    fn show(&self, _: &Notation) -> String {
        number(*self)
    }
}

impl Show for Expr {
    fn show(&self, notation: &Notation) -> String {
        notation.text(self)
    }
}

/// Below this magnitude a number is round-off (cos(π/2) = 6e-17) and shows as `0`.
pub const ZERO: f64 = 1e-9;

/// Four significant digits: `0.5236`, `-9.81`, `12.35`, `1235`, `1.2e-5`, `3.5e5`, `0`.
pub fn number(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    let a = x.abs();
    if a < ZERO {
        return "0".into();
    }
    if !(1e-4..1e5).contains(&a) {
        let s = format!("{x:.3e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        return format!("{}e{exponent}", trim_zeros(mantissa));
    }
    // log10 of a number in [1e-4, 1e5) lies in [-4, 5): the cast cannot overflow.
    #[expect(clippy::cast_possible_truncation, clippy::cast_sign_loss, reason = "log10 a is in [-4, 5), then clamped")]
    let decimals = (3 - a.log10().floor() as i32).clamp(0, 7) as usize;
    let s = trim_zeros(&format!("{x:.decimals$}"));
    if s == "-0" { "0".into() } else { s }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s.to_string() }
}

/// `[x, y, z]`.
pub fn vector<T: Show + nalgebra::Scalar>(v: &Vector3<T>, n: &Notation) -> String {
    format!("[{}, {}, {}]", v[0].show(n), v[1].show(n), v[2].show(n))
}

/// `[a, b, …]` of plain numbers (the joint state in the status line).
pub fn list(values: &[f64]) -> String {
    format!("[{}]", values.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", "))
}

/// A step's value: a vector `[x, y, z]` or a scalar.
pub fn value<T: Show + nalgebra::Scalar>(v: &Value<T>, n: &Notation) -> String {
    match v {
        Value::Vector(v) => vector(v, n),
        Value::Scalar(x) => x.show(n),
    }
}

/// The cell of the quantity table for a step's value: the text of [`value`], cut to `width`.
pub fn cell<T: Show + nalgebra::Scalar>(v: &Value<T>, n: &Notation, width: usize) -> String {
    truncate(&value(v, n), width)
}

/// `⁰`, `¹²`: a number as a superscript.
pub fn sup(n: usize) -> String {
    crate::scripts::raised(&n.to_string())
}

/// `₀`, `₁₂`: a number as a subscript.
pub fn sub(n: usize) -> String {
    crate::scripts::lowered(&n.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits() {
        for (x, s) in [
            (0.0, "0"),
            (-0.0, "0"),
            (6e-17, "0"),
            (std::f64::consts::FRAC_PI_6, "0.5236"),
            (-9.81, "-9.81"),
            (12.3456, "12.35"),
            (1234.6, "1235"),
            (99999.0, "99999"),
            (123_456.0, "1.235e5"),
            (-0.000_012_34, "-1.234e-5"),
            (0.5, "0.5"),
            (9.9996, "10"),
            (-0.000_04, "-4e-5"),
            (f64::NAN, "NaN"),
        ] {
            assert_eq!(number(x), s, "{x}");
        }
        let plain = Notation::default();
        assert_eq!((-0.3f64).factor(&plain), "(-0.3)");
        assert_eq!(0.2f64.factor(&plain), "0.2");
    }

    #[test]
    fn closed_forms_read_as_on_the_board() {
        let n = Notation::new(vec![JointKind::Revolute, JointKind::Prismatic]);
        let sum = Expr::qd(1) + Expr::qd(2);
        assert_eq!(sum.show(&n), "θ̇₁ + d\u{307}₂");
        assert_eq!(sum.factor(&n), "(θ̇₁ + d\u{307}₂)");
        assert_eq!(Expr::qd(1).factor(&n), "θ̇₁");
        assert_eq!((-Expr::qd(1)).factor(&n), "(−θ̇₁)");
    }
}
