//! Is an expression identically zero? Exactly, where the canonical form can tell.
//!
//! d = 0 ⇔ d · D = 0 for D = Π sⱼ^{kⱼ} the factors that d divides by (D ≠ 0 wherever d is
//! defined), and d(q) = 0 ⇔ d(k q) = 0 for a rescaling of a joint variable, which turns
//! half angles sin(q₂/2) into whole ones. After both, a form built only from numbers, π,
//! parameters, q, q̇, q̈, sin qⱼ and cos qⱼ (with sin² already rewritten 1 − cos²) is a
//! canonical polynomial: it is zero exactly when it is the zero node.

use super::expr::{FxMap, Node};
use super::{Expr, Func, Rational, Symbol};
use std::collections::HashSet;

/// What the exact test found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Zero {
    /// Identically zero.
    Yes,
    /// Not zero: a canonical polynomial with a nonzero term.
    No,
    /// The form holds pieces the canonical form does not decide (√, other angles).
    Unknown,
}

/// Whether `d` is identically zero (see the module docs).
pub fn zero_test(d: &Expr) -> Zero {
    if d.is_zero() {
        return Zero::Yes;
    }
    let d = cleared(&whole_angles(d));
    if d.is_zero() {
        Zero::Yes
    } else if is_polynomial(&d) {
        Zero::No
    } else {
        Zero::Unknown
    }
}

/// The factors (sums, sin, cos, symbols) that some monomial of `e` divides by, with their largest power.
fn denominators(e: &Expr) -> Vec<(Expr, i64)> {
    let mut found: Vec<(Expr, i64)> = Vec::new();
    let mut note = |m: &Expr| {
        if let Node::Mul(factors) = m.node() {
            for (base, k) in factors {
                if *k < 0 {
                    match found.iter_mut().find(|(b, _)| b == base) {
                        Some(entry) => entry.1 = entry.1.max(-k),
                        None => found.push((base.clone(), -k)),
                    }
                }
            }
        }
    };
    match e.node() {
        Node::Add(_, terms) => terms.iter().for_each(|(m, _)| note(m)),
        _ => note(e),
    }
    found
}

/// `e` times every factor it divides by, until no monomial divides by one (at most 8 rounds).
fn cleared(e: &Expr) -> Expr {
    let mut e = e.clone();
    for _ in 0..8 {
        let found = denominators(&e);
        if found.is_empty() || e.is_undefined() {
            break;
        }
        let d = Expr::from_node(Node::Mul(sorted(found)));
        e *= d;
    }
    e
}

fn sorted(mut factors: Vec<(Expr, i64)>) -> Vec<(Expr, i64)> {
    factors.sort_by_key(|(b, _)| b.id());
    factors
}

/// Every node of `e` once (the graph is shared).
fn nodes(e: &Expr) -> Vec<Expr> {
    let mut seen = HashSet::new();
    let mut stack = vec![e.clone()];
    let mut out = Vec::new();
    while let Some(x) = stack.pop() {
        if !seen.insert(x.id()) {
            continue;
        }
        match x.node() {
            Node::Add(_, terms) => stack.extend(terms.iter().map(|(m, _)| m.clone())),
            Node::Mul(factors) => stack.extend(factors.iter().map(|(b, _)| b.clone())),
            Node::Func(_, arg) => stack.push(arg.clone()),
            _ => {}
        }
        out.push(x);
    }
    out
}

/// Numbers, π, symbols, sin qⱼ, cos qⱼ, sums and products with nonnegative powers only.
fn is_polynomial(e: &Expr) -> bool {
    nodes(e).iter().all(|x| match x.node() {
        Node::Num(_) | Node::Sym(_) | Node::Pi | Node::Add(..) => true,
        Node::Mul(factors) => factors.iter().all(|(_, k)| *k > 0),
        Node::Func(Func::Sin | Func::Cos, arg) => matches!(arg.node(), Node::Sym(Symbol::Q(_))),
        Node::Func(..) | Node::Undefined => false,
    })
}

/// q_j → k_j q_j, with k_j the common denominator of q_j's coefficients in the angles of sin
/// and cos, so that every angle is a whole combination of joint variables.
fn whole_angles(e: &Expr) -> Expr {
    let mut scale: FxMap<usize, i128> = FxMap::default();
    for x in nodes(e) {
        let Node::Func(Func::Sin | Func::Cos, arg) = x.node() else { continue };
        let Node::Add(_, terms) = arg.node() else { continue };
        for (m, k) in terms {
            if let Node::Sym(Symbol::Q(j)) = m.node() {
                // A huge denominator is past the limit below.
                let d = k.small().map_or(i128::MAX, |(_, d)| d);
                let entry = scale.entry(*j).or_insert(1);
                *entry = lcm(*entry, d);
            }
        }
    }
    scale.retain(|_, k| *k > 1 && *k <= 1_000);
    if scale.is_empty() {
        return e.clone();
    }
    e.substitute(&|s| match s {
        Symbol::Q(j) => scale.get(j).map(|k| Expr::num(Rational::integer(*k)) * Expr::q(*j)),
        _ => None,
    })
}

fn lcm(a: i128, b: i128) -> i128 {
    let (mut x, mut y) = (a, b);
    while y != 0 {
        (x, y) = (y, x % y);
    }
    (a / x).saturating_mul(b)
}
