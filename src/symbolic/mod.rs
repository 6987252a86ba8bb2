//! Symbolic expressions, our own: exact rationals, canonical sums and products, trig,
//! the parser of SPEC §4, printers (plain, Unicode, LaTeX, code), evaluation, calculus.
//!
//! `Expr` implements the dynamics core's `Scalar`, so the same Newton–Euler recursion
//! that computes numbers computes closed forms.

mod arith;
pub mod budget;
mod calculus;
mod expr;
mod factor;
mod fold;
mod input;
mod parse;
mod poly;
mod print;
mod rational;
mod scalar;
mod squares;
mod trig;
mod zero_test;

pub use calculus::Env;
pub use expr::{EvalError, Expr, Func, Node, Symbol};
pub use factor::{FactorOrder, factor, term_form, whole_content};
pub use fold::fold_angles;
pub use parse::{MAX_EXPONENT, ParseContext, ParseError, parse, parse_list, run_together};
pub use poly::{Term, terms};
pub use print::{Form, Language, Numbers, comment, form, identifier, parameter_identifiers};
pub use rational::{MAX_DECIMAL_DIGITS, Rational};
pub use squares::{fold_sine_squares, fold_squares};
pub use zero_test::{Zero, zero_test};
