//! The angle-sum formulas in reverse, for people: k·A·c₁c₂ − k·A·s₁s₂ → k·A·c₁₂ and
//! k·A·s₁c₂ + k·A·c₁s₂ → k·A·s₁₂, repeated until nothing folds (so c₁₂₃ appears).
//! The folded sin/cos of a sum are presentation atoms: printers show them as c₁₂; the
//! canonical form never holds them.

use super::expr::{FxMap, Node};
use super::poly::Term;
use super::{Expr, Func, Rational, Symbol, arith, budget};

/// The angle of a sin/cos factor, when it is a sum of distinct joint angles with coefficient 1.
fn joint_angle(base: &Expr) -> Option<(Func, Expr, Vec<usize>)> {
    let Node::Func(func @ (Func::Sin | Func::Cos), angle) = base.node() else { return None };
    let joints = |m: &Expr| match m.node() {
        Node::Sym(Symbol::Q(i)) => Some(*i),
        _ => None,
    };
    let indices = match angle.node() {
        Node::Sym(Symbol::Q(i)) => vec![*i],
        Node::Add(c, terms) if c.is_zero() && terms.iter().all(|(_, k)| k.is_one()) => {
            terms.iter().map(|(m, _)| joints(m)).collect::<Option<Vec<_>>>()?
        }
        _ => return None,
    };
    Some((*func, angle.clone(), indices))
}

fn trig_atom(func: Func, angle: Expr) -> Expr {
    Expr::from_node(Node::Func(func, angle))
}

/// Folds angle sums in `terms` (see the module docs): in passes, each term folding with at
/// most one partner per pass, until a pass folds nothing — a pass is linear in the terms
/// (times the pairs of sin/cos factors in a term), and c₁₂₃ takes two passes.
pub fn fold_angles(mut terms: Vec<Term>) -> Vec<Term> {
    loop {
        // One pass looks at every term and each pair of its sin/cos factors.
        if !budget::charge(terms.iter().map(|t| 1 + (t.factors.len() * t.factors.len()) as u64).sum()) {
            return terms;
        }
        let index: FxMap<Vec<(u64, i64)>, usize> = terms.iter().enumerate().map(|(k, t)| (t.key(), k)).collect();
        let mut used = vec![false; terms.len()];
        let mut merged = Vec::new();
        for (k, term) in terms.iter().enumerate() {
            if used[k] {
                continue;
            }
            if let Some((p, folded)) = partner(&terms, &index, &used, k, term) {
                used[k] = true;
                used[p] = true;
                merged.push(folded);
            }
        }
        if merged.is_empty() {
            return terms;
        }
        let mut kept: Vec<Term> = terms.into_iter().zip(used).filter(|(_, u)| !u).map(|(t, _)| t).collect();
        kept.extend(merged);
        terms = kept;
    }
}

/// The first term (not yet used) that `term` folds with, and the folded term.
fn partner(
    terms: &[Term],
    index: &FxMap<Vec<(u64, i64)>, usize>,
    used: &[bool],
    k: usize,
    term: &Term,
) -> Option<(usize, Term)> {
    let trig: Vec<(usize, Func, Expr, Vec<usize>)> = term
        .factors
        .iter()
        .enumerate()
        .filter(|(_, (_, e))| *e == 1)
        .filter_map(|(j, (b, _))| joint_angle(b).map(|(f, a, idx)| (j, f, a, idx)))
        .collect();
    for (x, (jx, fx, ax, ix)) in trig.iter().enumerate() {
        for (jy, fy, ay, iy) in trig.iter().skip(x + 1) {
            if ix.iter().any(|i| iy.contains(i)) {
                continue;
            }
            // The partner term and its coefficient, and the folded function.
            let (partner, sign, folded) = match (fx, fy) {
                (Func::Cos, Func::Cos) => ([(Func::Sin, ax), (Func::Sin, ay)], Rational::MINUS_ONE, Func::Cos),
                (Func::Sin, Func::Sin) => ([(Func::Cos, ax), (Func::Cos, ay)], Rational::MINUS_ONE, Func::Cos),
                (Func::Sin, Func::Cos) => ([(Func::Cos, ax), (Func::Sin, ay)], Rational::ONE, Func::Sin),
                (Func::Cos, Func::Sin) => ([(Func::Sin, ax), (Func::Cos, ay)], Rational::ONE, Func::Sin),
                _ => continue,
            };
            let mut rest = term.clone();
            rest.times(&term.factors[*jx].0, -1);
            rest.times(&term.factors[*jy].0, -1);
            let mut other = rest.clone();
            for (f, a) in partner {
                other.times(&trig_atom(f, (*a).clone()), 1);
            }
            let Some(&p) = index.get(&other.key()) else { continue };
            if p == k || used[p] || &term.coefficient * &sign != terms[p].coefficient {
                continue;
            }
            // c c − s s is cos(x+y); s s − c c is −cos(x+y).
            let coefficient =
                if (*fx, *fy) == (Func::Sin, Func::Sin) { &terms[p].coefficient } else { &term.coefficient }.clone();
            let mut merged = Term { coefficient, factors: rest.factors };
            merged.times(&trig_atom(folded, arith::add(ax, ay)), 1);
            return Some((p, merged));
        }
    }
    None
}
