//! τ = M(q) q̈ + V(q, q̇) + G(q) (Craig's form), read off a closed-form τ, and V in
//! Christoffel form: Vᵢ = Σⱼₖ Γᵢⱼₖ q̇ⱼ q̇ₖ with Γᵢⱼₖ = ½(∂Mᵢⱼ/∂qₖ + ∂Mᵢₖ/∂qⱼ − ∂Mⱼₖ/∂qᵢ).

use crate::symbolic::{Expr, Symbol};

/// The mass matrix, the velocity terms and the gravity terms of τ.
#[derive(Clone, Debug, PartialEq)]
pub struct Mvg {
    pub m: Vec<Vec<Expr>>,
    pub v: Vec<Expr>,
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
