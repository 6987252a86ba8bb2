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
use crate::symbolic::{Expr, Rational, Symbol};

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

/// The exact rational a float prints as (0.1 → 1/10).
pub fn exact(x: f64) -> Option<Expr> {
    Rational::from_f64(x).map(Expr::num)
}
