//! Closed forms: τ from the symbolic recursion or from Lagrange's equations, the
//! textbook layout, the M/V/G split and the Christoffel form of V.

pub mod emit;
mod lagrange;
mod mvg;
mod textbook;

pub use lagrange::tau_lagrange;
pub use mvg::{Mvg, christoffel, coriolis, mass_matrix_rate, skew_defects, split};
pub use textbook::{factor_order, textbook};

use crate::dynamics::tau;
use crate::robot::RobotModel;
use crate::symbolic::{Expr, Rational, Symbol, Term, terms};
use std::collections::BTreeMap;

/// τ(q, q̇, q̈) with the parameters as symbols, by the Newton–Euler recursion.
pub fn tau_newton_euler(model: &RobotModel) -> Vec<Expr> {
    tau(&model.symbolic(), &model.symbolic_state())
}

/// `e` with every parameter replaced by its exact value (as written in the file or `--set`).
pub fn with_parameter_values(model: &RobotModel, e: &Expr) -> Expr {
    e.substitute(&|s| match s {
        Symbol::Param(p) => model.parameters.iter().find(|q| *q.name == **p).map(|q| q.exact.clone()),
        _ => None,
    })
}

/// The terms of one monomial (its factors other than functions of constants), collected.
struct Collected {
    factors: Vec<(Expr, i64)>,
    /// The exact sum of the coefficients of terms without functions of constants.
    exact: Option<Rational>,
    /// The sum of the others, evaluated.
    evaluated: f64,
    /// The largest contribution (for telling a cancellation from a value).
    size: f64,
}

/// `e` with every function of constants (cos(3/10), √2, π) replaced by its value in f64,
/// written as the exact decimal that value prints as, and like terms collected: for numbers
/// (`derive --numeric`), where cos(3/10) m₂ + m₂ becomes 1.955… m₂. A term whose exact and
/// evaluated parts cancel to within 10⁻¹² of their size is dropped (rounding, not dynamics).
/// Without functions of constants, `e` is returned as it is (exact).
pub fn evaluate_constants(e: &Expr) -> Expr {
    let is_constant = |base: &Expr| base.symbols().is_empty();
    let all = terms(e);
    if !all.iter().any(|t| t.factors.iter().any(|(b, _)| is_constant(b))) {
        return e.clone();
    }
    let mut collected: BTreeMap<Vec<(u64, i64)>, Collected> = BTreeMap::new();
    for t in all {
        let (constants, factors): (Vec<_>, Vec<_>) = t.factors.into_iter().partition(|(b, _)| is_constant(b));
        let key = Term { coefficient: Rational::ONE, factors: factors.clone() }.key();
        let slot = collected.entry(key).or_insert_with(|| Collected {
            factors,
            exact: Some(Rational::ZERO),
            evaluated: 0.0,
            size: 0.0,
        });
        if constants.is_empty() {
            slot.exact = slot.exact.take().map(|sum| &sum + &t.coefficient);
            slot.size = slot.size.max(t.coefficient.to_f64().abs());
            continue;
        }
        let mut value = t.coefficient.to_f64();
        for (base, power) in &constants {
            let x = base.eval(&|_| None).unwrap_or(f64::NAN);
            value *= x.powi(i32::try_from(*power).unwrap_or(i32::MAX));
        }
        slot.evaluated += value;
        slot.size = slot.size.max(value.abs());
    }
    let mut sum = Expr::zero();
    for Collected { factors, exact: exact_part, evaluated, size } in collected.into_values() {
        let Some(exact_part) = exact_part else { return Expr::undefined() };
        let coefficient = if evaluated == 0.0 {
            Expr::num(exact_part)
        } else {
            let total = exact_part.to_f64() + evaluated;
            if total.abs() <= 1e-12 * size {
                continue;
            }
            match Rational::from_f64(total) {
                Some(k) => Expr::num(k),
                None => return Expr::undefined(),
            }
        };
        sum += factors.iter().fold(coefficient, |product, (base, power)| product * base.powi(*power));
    }
    sum
}
