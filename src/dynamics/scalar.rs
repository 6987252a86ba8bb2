//! The number system the recursion runs on: `f64` for speed, `Expr` for closed forms.
//!
//! The trait asks only for a commutative ring with `sin` and `cos` — nothing that
//! orders or compares approximately — so an exact symbolic type can honestly implement it.

use nalgebra::{ClosedAddAssign, ClosedMulAssign, ClosedSubAssign};
use num_traits::{One, Zero};
use std::fmt::Debug;
use std::ops::Neg;

/// A ring with sine and cosine, usable as a nalgebra matrix entry.
pub trait Scalar:
    Clone
    + PartialEq
    + Debug
    + 'static
    + Zero
    + One
    + ClosedAddAssign
    + ClosedSubAssign
    + ClosedMulAssign
    + Neg<Output = Self>
{
    /// (sin x, cos x).
    fn sin_cos(&self) -> (Self, Self);

    /// The exact ratio `num/den` as a scalar (the `2` of `2 ω × ḋ Ẑ`, the `½` of `½ q̇ᵀMq̇`).
    fn from_ratio(num: i32, den: i32) -> Self;

    /// The integer `n` as a scalar.
    fn from_i32(n: i32) -> Self {
        Self::from_ratio(n, 1)
    }
}

impl Scalar for f64 {
    #[inline]
    fn sin_cos(&self) -> (f64, f64) {
        f64::sin_cos(*self)
    }

    #[inline]
    fn from_ratio(num: i32, den: i32) -> f64 {
        f64::from(num) / f64::from(den)
    }
}
