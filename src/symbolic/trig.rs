//! sin and cos in canonical form: one angle per call.
//!
//! sin(Σ θₖ) is expanded by sin(a + b) = sa cb + ca sb and cos(a + b) = ca cb − sa sb;
//! sin(nθ) by the same rule; sin(−θ) = −sin θ, cos(−θ) = cos θ; multiples of π/6 and π/4
//! are exact (sin(π/2) = 1, not 6e-17). What is left is an atom sin(m) or cos(m) of a
//! monomial m with coefficient 1 (or a positive fraction, as in sin(θ/2)).

use super::expr::Node;
use super::{Expr, Func, Rational, arith};

/// The largest multiple n in sin(nθ) that is expanded.
pub(crate) const MAX_MULTIPLE: i128 = 64;

/// One piece of an angle: k·m (m a monomial), a rational number of radians, or k·π.
enum Piece {
    Term(Expr, Rational),
    Radians(Rational),
    Pi(Rational),
}

fn pieces(angle: &Expr) -> Vec<Piece> {
    let mut out = Vec::new();
    match angle.node() {
        Node::Num(r) if !r.is_zero() => out.push(Piece::Radians(r.clone())),
        Node::Num(_) => {}
        Node::Add(c, terms) => {
            if !c.is_zero() {
                out.push(Piece::Radians(c.clone()));
            }
            for (m, k) in terms {
                match m.node() {
                    Node::Pi => out.push(Piece::Pi(k.clone())),
                    _ => out.push(Piece::Term(m.clone(), k.clone())),
                }
            }
        }
        Node::Pi => out.push(Piece::Pi(Rational::ONE)),
        _ => out.push(Piece::Term(angle.clone(), Rational::ONE)),
    }
    out
}

/// (sin, cos) of an angle.
pub fn sin_cos(angle: &Expr) -> (Expr, Expr) {
    if angle.is_undefined() {
        return (angle.clone(), angle.clone());
    }
    let mut sin = Expr::zero();
    let mut cos = Expr::one();
    for piece in pieces(angle) {
        let (s, c) = piece_sin_cos(&piece);
        // sin(a + b) = sa cb + ca sb; cos(a + b) = ca cb − sa sb.
        let new_sin = arith::add(&arith::mul(&sin, &c), &arith::mul(&cos, &s));
        let new_cos = arith::add(&arith::mul(&cos, &c), &arith::scale(&arith::mul(&sin, &s), &Rational::MINUS_ONE));
        (sin, cos) = (new_sin, new_cos);
    }
    (sin, cos)
}

pub fn sin(angle: &Expr) -> Expr {
    sin_cos(angle).0
}

pub fn cos(angle: &Expr) -> Expr {
    sin_cos(angle).1
}

fn atom(func: Func, angle: Expr) -> Expr {
    Expr::from_node(Node::Func(func, angle))
}

fn piece_sin_cos(piece: &Piece) -> (Expr, Expr) {
    match piece {
        Piece::Pi(k) => pi_multiple(k),
        Piece::Radians(r) => {
            let magnitude = Expr::num(r.abs());
            let (s, c) = (atom(Func::Sin, magnitude.clone()), atom(Func::Cos, magnitude));
            (if r.is_negative() { arith::scale(&s, &Rational::MINUS_ONE) } else { s }, c)
        }
        Piece::Term(m, k) => term_sin_cos(m, k),
    }
}

/// sin and cos of k·m: parity, then multiple angles for an integer k.
fn term_sin_cos(m: &Expr, k: &Rational) -> (Expr, Expr) {
    if k.is_negative() {
        let (s, c) = term_sin_cos(m, &-k);
        return (arith::scale(&s, &Rational::MINUS_ONE), c);
    }
    if k.is_one() {
        return (atom(Func::Sin, m.clone()), atom(Func::Cos, m.clone()));
    }
    let Some((n, _)) = k.small().filter(|&(n, d)| d == 1 && n <= MAX_MULTIPLE) else {
        let angle = arith::scale(m, k);
        return (atom(Func::Sin, angle.clone()), atom(Func::Cos, angle));
    };
    let (s1, c1) = (atom(Func::Sin, m.clone()), atom(Func::Cos, m.clone()));
    let (mut s, mut c) = (s1.clone(), c1.clone());
    for _ in 1..n {
        let next_s = arith::add(&arith::mul(&s, &c1), &arith::mul(&c, &s1));
        let next_c = arith::add(&arith::mul(&c, &c1), &arith::scale(&arith::mul(&s, &s1), &Rational::MINUS_ONE));
        (s, c) = (next_s, next_c);
    }
    (s, c)
}

/// sin and cos of k·π: exact at multiples of π/6 and π/4, else atoms of an angle in (0, π/2).
fn pi_multiple(k: &Rational) -> (Expr, Expr) {
    // Reduce k to [0, 2), then to a quarter turn q ∈ {0, 1, 2, 3} and a rest in [0, 1/2).
    let two = Rational::integer(2);
    let k = k - &(&(k * &Rational::HALF).floor() * &two);
    let quarter = (&k * &two).floor();
    let rest = &k - &(&quarter * &Rational::HALF);
    let (s, c) = first_quadrant(&rest);
    let minus = |e: &Expr| arith::scale(e, &Rational::MINUS_ONE);
    // sin(x + qπ/2), cos(x + qπ/2) by quarter turns.
    match quarter.small() {
        Some((0, _)) => (s, c),
        Some((1, _)) => (c, minus(&s)),
        Some((2, _)) => (minus(&s), minus(&c)),
        _ => (minus(&c), s),
    }
}

/// sin and cos of r·π for r ∈ [0, 1/2).
fn first_quadrant(r: &Rational) -> (Expr, Expr) {
    let half = Expr::ratio(1, 2);
    let root = |n: i64| arith::mul(&Expr::int(n).sqrt(), &half);
    match r.small() {
        Some((0, _)) => (Expr::zero(), Expr::one()),
        Some((1, 6)) => (half.clone(), root(3)),
        Some((1, 4)) => (root(2), root(2)),
        Some((1, 3)) => (root(3), half),
        _ => {
            let angle = arith::scale(&Expr::pi(), r);
            (atom(Func::Sin, angle.clone()), atom(Func::Cos, angle))
        }
    }
}
