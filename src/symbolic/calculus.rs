//! Substitution, partial derivatives and the time derivative along q → q̇ → q̈.

use super::expr::{FxMap, Node};
use super::{Expr, Func, Rational, Symbol, arith, budget, trig};
use std::collections::HashMap;

/// Values for evaluation: parameters by name, and the joint state.
#[derive(Clone, Debug, Default)]
pub struct Env {
    /// Each parameter's value, by name.
    pub parameters: HashMap<String, f64>,
    /// q.
    pub q: Vec<f64>,
    /// q̇.
    pub qd: Vec<f64>,
    /// q̈.
    pub qdd: Vec<f64>,
}

impl Env {
    /// The value of a symbol, if this environment has one.
    pub fn get(&self, s: &Symbol) -> Option<f64> {
        match s {
            Symbol::Param(p) => self.parameters.get(&**p).copied(),
            Symbol::Q(i) => self.q.get(i.wrapping_sub(1)).copied(),
            Symbol::Qd(i) => self.qd.get(i.wrapping_sub(1)).copied(),
            Symbol::Qdd(i) => self.qdd.get(i.wrapping_sub(1)).copied(),
        }
    }
}

impl Expr {
    /// The value in `env`.
    ///
    /// # Errors
    /// A symbol `env` has no value for, or an undefined expression.
    pub fn eval_in(&self, env: &Env) -> Result<f64, super::EvalError> {
        self.eval(&|s| env.get(s))
    }

    /// The expression with symbols replaced where `f` gives a replacement.
    pub fn substitute(&self, f: &dyn Fn(&Symbol) -> Option<Expr>) -> Expr {
        let mut memo = FxMap::default();
        substitute(self, f, &mut memo)
    }

    /// ∂self/∂s.
    pub fn diff(&self, s: &Symbol) -> Expr {
        let mut memo = FxMap::default();
        diff(self, s, &mut memo)
    }

    /// d/dt along the joint motion: Σᵢ ∂/∂qᵢ · q̇ᵢ + ∂/∂q̇ᵢ · q̈ᵢ. `None` if q̈ occurs (its
    /// derivative, the jerk, has no symbol).
    pub fn time_derivative(&self) -> Option<Expr> {
        let symbols = self.symbols();
        if symbols.iter().any(|s| matches!(s, Symbol::Qdd(_))) {
            return None;
        }
        let mut total = Expr::zero();
        for s in &symbols {
            let rate = match s {
                Symbol::Q(i) => Expr::qd(*i),
                Symbol::Qd(i) => Expr::qdd(*i),
                _ => continue,
            };
            total = arith::add(&total, &arith::mul(&self.diff(s), &rate));
        }
        Some(total)
    }
}

fn substitute(e: &Expr, f: &dyn Fn(&Symbol) -> Option<Expr>, memo: &mut FxMap<u64, Expr>) -> Expr {
    if let Some(done) = memo.get(&e.id()) {
        return done.clone();
    }
    if budget::exhausted() {
        return Expr::undefined();
    }
    let result = match e.node() {
        Node::Sym(s) => f(s).unwrap_or_else(|| e.clone()),
        Node::Num(_) | Node::Pi | Node::Undefined => e.clone(),
        Node::Func(func, arg) => {
            let arg = substitute(arg, f, memo);
            apply(*func, &arg)
        }
        Node::Add(c, terms) => terms
            .iter()
            .fold(Expr::num(c.clone()), |acc, (m, k)| arith::add(&acc, &arith::scale(&substitute(m, f, memo), k))),
        Node::Mul(factors) => {
            factors.iter().fold(Expr::one(), |acc, (b, n)| arith::mul(&acc, &arith::pow(&substitute(b, f, memo), *n)))
        }
    };
    memo.insert(e.id(), result.clone());
    result
}

pub(crate) fn apply(func: Func, arg: &Expr) -> Expr {
    match func {
        Func::Sin => trig::sin(arg),
        Func::Cos => trig::cos(arg),
        Func::Sqrt => arg.sqrt(),
    }
}

fn diff(e: &Expr, s: &Symbol, memo: &mut FxMap<u64, Expr>) -> Expr {
    if let Some(done) = memo.get(&e.id()) {
        return done.clone();
    }
    if budget::exhausted() {
        return Expr::undefined();
    }
    let result = match e.node() {
        Node::Undefined => e.clone(),
        Node::Num(_) | Node::Pi => Expr::zero(),
        Node::Sym(x) => {
            if x == s {
                Expr::one()
            } else {
                Expr::zero()
            }
        }
        Node::Func(func, u) => {
            let du = diff(u, s, memo);
            let outer = match func {
                Func::Sin => trig::cos(u),
                Func::Cos => arith::scale(&trig::sin(u), &Rational::MINUS_ONE),
                // d√u = du / (2√u)
                Func::Sqrt => arith::scale(&arith::pow(e, -1), &Rational::HALF),
            };
            arith::mul(&outer, &du)
        }
        Node::Add(_, terms) => {
            terms.iter().fold(Expr::zero(), |acc, (m, k)| arith::add(&acc, &arith::scale(&diff(m, s, memo), k)))
        }
        Node::Mul(factors) => {
            let mut total = Expr::zero();
            for (j, (b, n)) in factors.iter().enumerate() {
                let db = diff(b, s, memo);
                if db.is_zero() {
                    continue;
                }
                let mut term =
                    arith::mul(&arith::scale(&arith::pow(b, n - 1), &Rational::integer(i128::from(*n))), &db);
                for (k, (other, m)) in factors.iter().enumerate() {
                    if k != j {
                        term = arith::mul(&term, &arith::pow(other, *m));
                    }
                }
                total = arith::add(&total, &term);
            }
            total
        }
    };
    memo.insert(e.id(), result.clone());
    result
}
