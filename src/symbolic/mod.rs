//! Symbolic expressions.
mod expr;
mod parse;
mod print;
mod rational;

pub use expr::{Expr, Func, Node, Symbol, Unbound};
pub use parse::{MAX_EXPONENT, ParseContext, ParseError, parse};
pub use rational::Rational;
