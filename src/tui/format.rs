//! Numbers as the stepper shows them: four significant digits, no `-0`, no round-off noise.
//!
//! Every cell and every substituted operand goes through [`Show`], so a trace of another
//! scalar (the symbolic `Expr`, once it implements the dynamics `Scalar`) is shown by
//! implementing `Show` for it — `impl Show for Expr { fn show(&self) -> String { self.to_string() } }`
//! — and nothing else in the stepper changes.

use crate::dynamics::Value;
use nalgebra::Vector3;

/// How a step's value reads on screen.
pub trait Show {
    fn show(&self) -> String;

    /// As a factor in a product: negative numbers and sums in parentheses, `(-0.3)·[0, 0, 1]`.
    fn factor(&self) -> String {
        let s = self.show();
        if s.starts_with('-') || s.contains(' ') { format!("({s})") } else { s }
    }
}

impl Show for f64 {
    fn show(&self) -> String {
        number(*self)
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
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
    let decimals = (3 - a.log10().floor() as i32).clamp(0, 7) as usize;
    let s = trim_zeros(&format!("{x:.decimals$}"));
    if s == "-0" { "0".into() } else { s }
}

fn trim_zeros(s: &str) -> String {
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s.to_string() }
}

/// `[x, y, z]`.
pub fn vector<T: Show + nalgebra::Scalar>(v: &Vector3<T>) -> String {
    format!("[{}, {}, {}]", v[0].show(), v[1].show(), v[2].show())
}

/// `[a, b, …]` of plain numbers (the joint state in the status line).
pub fn list(values: &[f64]) -> String {
    format!("[{}]", values.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", "))
}

/// A step's value: a vector `[x, y, z]` or a scalar.
pub fn value<T: Show + nalgebra::Scalar>(v: &Value<T>) -> String {
    match v {
        Value::Vector(v) => vector(v),
        Value::Scalar(x) => x.show(),
    }
}

/// The cell of the quantity table for a step's value (the same text as [`value`]).
pub fn cell<T: Show + nalgebra::Scalar>(v: &Value<T>) -> String {
    value(v)
}

/// `⁰`, `¹²`: a number as a superscript.
pub fn sup(n: usize) -> String {
    crate::dynamics::latex_to_unicode(&format!("^{{{n}}}"))
}

/// `₀`, `₁₂`: a number as a subscript.
pub fn sub(n: usize) -> String {
    crate::dynamics::latex_to_unicode(&format!("_{{{n}}}"))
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
        assert_eq!((-0.3f64).factor(), "(-0.3)");
        assert_eq!(0.2f64.factor(), "0.2");
    }
}
