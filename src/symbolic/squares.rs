//! Squares for people, two canonical rewrites in reverse:
//!
//! - k·W·cᵉ − k·W·cᵉ⁻² → −k·W·cᵉ⁻²·s² (sin² where it is shorter than 1 − cos², as Paul
//!   and Spong write −d₃ s₂² θ̇₁²);
//! - a·W·x² + c·W·x·y + b·W·y² → k·W·(p x ± q y)² when a = k p², b = k q² and c = ±2k p q,
//!   x and y both rates or both lengths: (θ̇₁ + θ̇₂)², (d₃ + pc₃z)².
//!
//! Each folds a few terms into one, so a form only gets shorter. Like the folded angles,
//! the sines squared and the squared sums are presentation factors: the canonical form
//! never holds them. One pass each, linear in the terms (times the pairs of squares that
//! share a cofactor).

use super::expr::{FxMap, Node};
use super::poly::Term;
use super::{Expr, Func, Rational, Symbol, arith, budget};

type Key = Vec<(u64, i64)>;

/// Work for one look at every factor of every term.
fn charge(terms: &[Term]) -> bool {
    budget::charge(terms.iter().map(|t| 1 + t.factors.len() as u64).sum())
}

fn index(terms: &[Term]) -> FxMap<Key, usize> {
    terms.iter().enumerate().map(|(k, t)| (t.key(), k)).collect()
}

/// The terms not used, then the folded ones.
fn rebuild(terms: Vec<Term>, used: &[bool], folded: Vec<Term>) -> Vec<Term> {
    let mut kept: Vec<Term> = terms.into_iter().zip(used).filter(|(_, u)| !**u).map(|(t, _)| t).collect();
    kept.extend(folded);
    kept
}

/// k·W·cᵉ − k·W·cᵉ⁻² → −k·W·cᵉ⁻²·s² (e ≥ 2), each term folded at most once.
pub fn fold_sine_squares(terms: Vec<Term>) -> Vec<Term> {
    if !charge(&terms) {
        return terms;
    }
    let index = index(&terms);
    let mut used = vec![false; terms.len()];
    let mut folded = Vec::new();
    for (k, t) in terms.iter().enumerate() {
        for (base, e) in &t.factors {
            let Node::Func(Func::Cos, angle) = base.node() else { continue };
            if used[k] || *e < 2 {
                continue;
            }
            let mut rest = t.clone();
            rest.times(base, -2);
            let Some(&p) = index.get(&rest.key()) else { continue };
            if p == k || used[p] || terms[p].coefficient != -&t.coefficient {
                continue;
            }
            used[k] = true;
            used[p] = true;
            rest.coefficient = -&t.coefficient;
            rest.times(&Expr::from_node(Node::Func(Func::Sin, angle.clone())), 2);
            folded.push(rest);
        }
    }
    rebuild(terms, &used, folded)
}

/// What a squared sum may hold: rates with rates (0), lengths and joint variables with
/// lengths (1).
fn kind(base: &Expr) -> Option<u8> {
    match base.node() {
        Node::Sym(Symbol::Qd(_)) => Some(0),
        Node::Sym(Symbol::Param(_) | Symbol::Q(_)) => Some(1),
        _ => None,
    }
}

/// a x² + c x y + b y² as k (p x ± q y)², when it is one.
fn binomial(a: &Rational, b: &Rational, c: &Rational, x: &Expr, y: &Expr) -> Option<(Rational, Expr)> {
    if a.is_negative() != b.is_negative() {
        return None;
    }
    let k = a.gcd(b);
    let k = if a.is_negative() { -k } else { k };
    let p = a.checked_div(&k)?.sqrt()?;
    let q = b.checked_div(&k)?.sqrt()?;
    let two_kpq = &(&k * &p) * &(&q * &Rational::integer(2));
    let q = if *c == two_kpq {
        q
    } else if *c == -&two_kpq {
        -q
    } else {
        return None;
    };
    Some((k, arith::add(&arith::scale(x, &p), &arith::scale(y, &q))))
}

/// The terms W·x² (x a rate or a length), by W.
struct Squares {
    groups: Vec<(Term, Vec<(usize, Expr)>)>,
}

impl Squares {
    fn of(terms: &[Term]) -> Squares {
        let mut at: FxMap<Key, usize> = FxMap::default();
        let mut groups: Vec<(Term, Vec<(usize, Expr)>)> = Vec::new();
        for (k, t) in terms.iter().enumerate() {
            for (x, e) in &t.factors {
                if *e < 2 || kind(x).is_none() {
                    continue;
                }
                let mut rest = t.clone();
                rest.times(x, -2);
                rest.coefficient = Rational::ONE;
                let g = *at.entry(rest.key()).or_insert_with(|| {
                    groups.push((rest, Vec::new()));
                    groups.len() - 1
                });
                groups[g].1.push((k, x.clone()));
            }
        }
        Squares { groups }
    }
}

/// a·W·x² + c·W·x·y + b·W·y² → k·W·(p x ± q y)² (see the module docs), each term folded at
/// most once.
pub fn fold_squares(terms: Vec<Term>) -> Vec<Term> {
    if !charge(&terms) {
        return terms;
    }
    let index = index(&terms);
    let mut used = vec![false; terms.len()];
    let mut folded = Vec::new();
    for (w, squares) in Squares::of(&terms).groups {
        if squares.len() < 2 || !budget::charge((squares.len() * squares.len()) as u64) {
            continue;
        }
        for (n, (i, x)) in squares.iter().enumerate() {
            for (j, y) in &squares[n + 1..] {
                if i == j || used[*i] || used[*j] || kind(x) != kind(y) {
                    continue;
                }
                let mut cross = w.clone();
                cross.times(x, 1);
                cross.times(y, 1);
                let Some(&p) = index.get(&cross.key()) else { continue };
                if used[p] {
                    continue;
                }
                let (a, b, c) = (&terms[*i].coefficient, &terms[*j].coefficient, &terms[p].coefficient);
                let Some((k, sum)) = binomial(a, b, c, x, y) else { continue };
                used[*i] = true;
                used[*j] = true;
                used[p] = true;
                let mut square = w.clone();
                square.coefficient = k;
                square.times(&sum, 2);
                folded.push(square);
            }
        }
    }
    rebuild(terms, &used, folded)
}
