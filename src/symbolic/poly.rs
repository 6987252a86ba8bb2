//! An expression as a list of terms k·Π bⱼ^eⱼ — the working shape of the presentation
//! passes (angle folding, factoring), which build forms that are not canonical.

use super::expr::Node;
use super::{Expr, Rational};

/// One term: a coefficient and its factors (bases sorted by id, exponents ≠ 0).
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The term's number.
    pub coefficient: Rational,
    /// Its factors and their powers, in canonical order.
    pub factors: Vec<(Expr, i64)>,
}

impl Term {
    /// The power of `base` in this term (0 if it has none).
    pub fn exponent_of(&self, base: &Expr) -> i64 {
        self.factors.iter().find(|(b, _)| b == base).map_or(0, |(_, e)| *e)
    }

    /// The factors as a lookup key, ignoring the coefficient.
    pub fn key(&self) -> Vec<(u64, i64)> {
        let mut key: Vec<(u64, i64)> = self.factors.iter().map(|(b, e)| (b.id(), *e)).collect();
        key.sort_unstable();
        key
    }

    /// Multiplies in base^e.
    pub fn times(&mut self, base: &Expr, e: i64) {
        match self.factors.iter_mut().find(|(b, _)| b == base) {
            Some(slot) => slot.1 += e,
            None => self.factors.push((base.clone(), e)),
        }
        self.factors.retain(|(_, e)| *e != 0);
        self.factors.sort_by_key(|(b, _)| b.id());
    }
}

/// The terms of a canonical expression (a constant is a term without factors).
pub fn terms(e: &Expr) -> Vec<Term> {
    let monomial = |m: &Expr, k: Rational| -> Term {
        let factors = match m.node() {
            Node::Mul(fs) => fs.clone(),
            _ => vec![(m.clone(), 1)],
        };
        Term { coefficient: k, factors }
    };
    match e.node() {
        Node::Num(r) if r.is_zero() => vec![],
        Node::Num(r) => vec![Term { coefficient: r.clone(), factors: vec![] }],
        Node::Add(c, ts) => {
            let mut out: Vec<Term> = ts.iter().map(|(m, k)| monomial(m, k.clone())).collect();
            if !c.is_zero() {
                out.push(Term { coefficient: c.clone(), factors: vec![] });
            }
            out
        }
        _ => vec![monomial(e, Rational::ONE)],
    }
}
