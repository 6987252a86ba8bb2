//! The plain printer: ASCII in the syntax of SPEC §4, so that `parse(print(e)) == e` in value.
//!
//! A product prints as sign, coefficient, factors, then `/` and the denominator:
//! `-pi/2`, `2*m2*l1*l2*cos(q2)`, `m2*l2^2/3`; a sum writes `a - b` for a negative term.

use super::{Expr, Node, Rational};
use std::fmt;

/// A product split into its parts: coefficient, numerator factors, denominator factors (base, power > 0).
struct Parts<'a> {
    coefficient: Rational,
    numerator: Vec<(&'a Expr, i64)>,
    denominator: Vec<(&'a Expr, i64)>,
}

fn parts(e: &Expr) -> Parts<'_> {
    let factors: &[Expr] = match e.node() {
        Node::Mul(xs) => xs,
        _ => std::slice::from_ref(e),
    };
    let mut p = Parts { coefficient: Rational::ONE, numerator: Vec::new(), denominator: Vec::new() };
    for f in factors {
        match f.node() {
            Node::Num(r) => p.coefficient = p.coefficient.checked_mul(*r).unwrap_or(p.coefficient),
            Node::Pow(base, n) if *n < 0 => p.denominator.push((base, -n)),
            Node::Pow(base, n) => p.numerator.push((base, *n)),
            _ => p.numerator.push((f, 1)),
        }
    }
    p
}

/// Whether `e` prints with a leading minus (so a sum can write `a - b`).
fn is_negative(e: &Expr) -> bool {
    parts(e).coefficient.is_negative()
}

fn write_power(f: &mut fmt::Formatter<'_>, base: &Expr, n: i64) -> fmt::Result {
    let atomic = matches!(base.node(), Node::Sym(_) | Node::Pi | Node::Call(..))
        || base.as_num().is_some_and(|r| r.is_integer() && !r.is_negative());
    if atomic {
        write!(f, "{base}")?
    } else {
        write!(f, "({base})")?
    }
    if n != 1 {
        write!(f, "^{n}")?;
    }
    Ok(())
}

/// Writes a product without its sign.
fn write_magnitude(f: &mut fmt::Formatter<'_>, p: &Parts<'_>) -> fmt::Result {
    let c = p.coefficient;
    let (num, den) = (c.numer().unsigned_abs(), c.denom());
    let mut first = true;
    if num != 1 || p.numerator.is_empty() {
        write!(f, "{num}")?;
        first = false;
    }
    for (base, n) in &p.numerator {
        if !first {
            write!(f, "*")?;
        }
        write_power(f, base, *n)?;
        first = false;
    }
    let den_items = usize::from(den != 1) + p.denominator.len();
    if den_items == 0 {
        return Ok(());
    }
    write!(f, "/")?;
    if den_items > 1 {
        write!(f, "(")?;
    }
    let mut first = true;
    if den != 1 {
        write!(f, "{den}")?;
        first = false;
    }
    for (base, n) in &p.denominator {
        if !first {
            write!(f, "*")?;
        }
        write_power(f, base, *n)?;
        first = false;
    }
    if den_items > 1 {
        write!(f, ")")?;
    }
    Ok(())
}

fn write_term(f: &mut fmt::Formatter<'_>, e: &Expr, leading: bool) -> fmt::Result {
    let p = parts(e);
    let negative = p.coefficient.is_negative();
    match (leading, negative) {
        (true, true) => write!(f, "-")?,
        (false, true) => write!(f, " - ")?,
        (false, false) => write!(f, " + ")?,
        (true, false) => {}
    }
    write_magnitude(f, &p)
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.node() {
            Node::Add(terms) => {
                // A negative first term is fine (`-a + b`), but prefer a positive one first.
                let first = terms.iter().position(|t| !is_negative(t)).unwrap_or(0);
                write_term(f, &terms[first], true)?;
                for (k, t) in terms.iter().enumerate() {
                    if k != first {
                        write_term(f, t, false)?;
                    }
                }
                Ok(())
            }
            Node::Num(_) | Node::Mul(_) | Node::Pow(..) => write_term(f, self, true),
            Node::Pi => write!(f, "pi"),
            Node::Sym(s) => write!(f, "{s}"),
            Node::Call(func, arg) => write!(f, "{}({arg})", func.name()),
        }
    }
}
