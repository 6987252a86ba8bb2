//! τ = M(q) q̈ + V(q, q̇) + G(q) (Craig's form), read off a closed-form τ, and V in
//! Christoffel form: Vᵢ = Σⱼₖ Γᵢⱼₖ q̇ⱼ q̇ₖ with Γᵢⱼₖ = ½(∂Mᵢⱼ/∂qₖ + ∂Mᵢₖ/∂qⱼ − ∂Mⱼₖ/∂qᵢ),
//! and the Coriolis matrix C(q, q̇) with V = C q̇ and Ṁ − 2C skew-symmetric.

use crate::symbolic::{Expr, Symbol};

/// The mass matrix, the velocity terms and the gravity terms of τ.
#[derive(Clone, Debug, PartialEq)]
pub struct Mvg {
    /// M(q): Mᵢⱼ = ∂τᵢ/∂q̈ⱼ, n × n.
    pub m: Vec<Vec<Expr>>,
    /// V(q, q̇): the centrifugal and Coriolis terms, quadratic in q̇.
    pub v: Vec<Expr>,
    /// G(q): the gravity terms, τ at q̇ = q̈ = 0.
    pub g: Vec<Expr>,
}

/// Splits τ (linear in q̈, quadratic in q̇): Mᵢⱼ = ∂τᵢ/∂q̈ⱼ, Gᵢ = τᵢ(q̇ = q̈ = 0), V the rest.
pub fn split(tau: &[Expr]) -> Mvg {
    let n = tau.len();
    let at_rest = |e: &Expr| e.substitute(&|s| matches!(s, Symbol::Qd(_) | Symbol::Qdd(_)).then(Expr::zero));
    let m: Vec<Vec<Expr>> = tau.iter().map(|t| (1..=n).map(|j| t.diff(&Symbol::Qdd(j))).collect()).collect();
    let g: Vec<Expr> = tau.iter().map(at_rest).collect();
    let v = tau
        .iter()
        .zip(&m)
        .zip(&g)
        .map(|((t, row), gi)| {
            let inertial =
                row.iter().enumerate().fold(Expr::zero(), |acc, (j, mij)| acc + mij.clone() * Expr::qdd(j + 1));
            t.clone() - inertial - gi.clone()
        })
        .collect();
    Mvg { m, v, g }
}

/// Γᵢⱼₖ (Christoffel symbols of the first kind), indexed `[i][j][k]` from 0.
pub fn christoffel(m: &[Vec<Expr>]) -> Vec<Vec<Vec<Expr>>> {
    let n = m.len();
    let half = Expr::ratio(1, 2);
    (0..n)
        .map(|i| {
            (0..n)
                .map(|j| {
                    (0..n)
                        .map(|k| {
                            let d = |a: usize, b: usize, c: usize| m[a][b].diff(&Symbol::Q(c + 1));
                            (d(i, j, k) + d(i, k, j) - d(j, k, i)) * half.clone()
                        })
                        .collect()
                })
                .collect()
        })
        .collect()
}

/// The Coriolis matrix of Spong's form, V = C(q, q̇) q̇: Cᵢⱼ = Σₖ Γᵢⱼₖ q̇ₖ (i the row of τ).
/// With this choice (and only with a choice of this kind) Ṁ − 2C is skew-symmetric.
pub fn coriolis(gamma: &[Vec<Vec<Expr>>]) -> Vec<Vec<Expr>> {
    gamma
        .iter()
        .map(|row| {
            row.iter()
                .map(|gij| gij.iter().enumerate().fold(Expr::zero(), |acc, (k, g)| acc + g.clone() * Expr::qd(k + 1)))
                .collect()
        })
        .collect()
}

/// Ṁ = dM/dt along the motion: Ṁᵢⱼ = Σₖ ∂Mᵢⱼ/∂qₖ q̇ₖ.
pub fn mass_matrix_rate(m: &[Vec<Expr>]) -> Vec<Vec<Expr>> {
    let n = m.len();
    m.iter()
        .map(|row| {
            row.iter()
                .map(|mij| (1..=n).fold(Expr::zero(), |acc, k| acc + mij.diff(&Symbol::Q(k)) * Expr::qd(k)))
                .collect()
        })
        .collect()
}

/// The entries (i, j), i ≤ j, where Ṁ − 2C fails to be skew-symmetric, i.e. where
/// (Ṁ − 2C)ᵢⱼ + (Ṁ − 2C)ⱼᵢ is not exactly 0; empty when it is skew (Spong's property 2,
/// the passivity of the arm). Exact: the entries are canonical expressions.
pub fn skew_defects(m: &[Vec<Expr>], c: &[Vec<Expr>]) -> Vec<(usize, usize)> {
    let m_dot = mass_matrix_rate(m);
    let n = m.len();
    let two = Expr::int(2);
    let entry = |i: usize, j: usize| m_dot[i][j].clone() - two.clone() * c[i][j].clone();
    (0..n).flat_map(|i| (i..n).map(move |j| (i, j))).filter(|&(i, j)| !(entry(i, j) + entry(j, i)).is_zero()).collect()
}
