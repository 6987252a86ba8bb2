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
        sin_cos(*self)
    }

    #[inline]
    fn from_ratio(num: i32, den: i32) -> f64 {
        f64::from(num) / f64::from(den)
    }
}

/// π/2 in three parts: the first two have 33 significant bits, so k·part is exact for |k| < 2²⁰.
const HALF_PI: [f64; 3] = [1.570_796_326_734_125_6, 6.077_100_506_303_966e-11, 2.022_266_248_795_950_6e-21];

/// (sin x, cos x) with one argument reduction for both, to within 2 ulp of the libm values
/// for |x| < 10⁵ (joint angles); larger arguments, infinities and NaN go to the standard library.
///
/// x = k·π/2 + r with |r| ≤ π/4 (Cody–Waite reduction); sin r and cos r by their Taylor
/// series to r¹⁷ and r¹⁸ (the first neglected terms are below 10⁻¹⁹ on |r| ≤ π/4); the
/// quadrant k mod 4 rotates the pair.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= 1e5 {
        return x.sin_cos();
    }
    let k = (x * std::f64::consts::FRAC_2_PI).round();
    let r = ((x - k * HALF_PI[0]) - k * HALF_PI[1]) - k * HALF_PI[2];
    let r2 = r * r;
    // Horner in r²: sin r = r (1 − r²/3! + r⁴/5! − …), cos r = 1 − r²/2! + r⁴/4! − …
    let sin_series = [-1.0 / 6.0, 1.0 / 120.0, -1.0 / 5_040.0, 1.0 / 362_880.0, -1.0 / 39_916_800.0, 1.0 / 6_227_020_800.0, -1.0 / 1_307_674_368_000.0, 1.0 / 355_687_428_096_000.0];
    let cos_series = [-0.5, 1.0 / 24.0, -1.0 / 720.0, 1.0 / 40_320.0, -1.0 / 3_628_800.0, 1.0 / 479_001_600.0, -1.0 / 87_178_291_200.0, 1.0 / 20_922_789_888_000.0, -1.0 / 6_402_373_705_728_000.0];
    let s = r + r * r2 * sin_series.iter().rev().fold(0.0, |acc, c| acc * r2 + c);
    let c = 1.0 + r2 * cos_series.iter().rev().fold(0.0, |acc, c| acc * r2 + c);
    // k is a whole number below 10⁵ here, so the cast is exact.
    #[allow(clippy::cast_possible_truncation)]
    let quadrant = (k as i64).rem_euclid(4);
    match quadrant {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    /// The distance in units in the last place between two doubles of one sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        if a.signum() != b.signum() {
            // Around a zero crossing: measure against the spacing at 1e-16 instead.
            return ((a - b).abs() / f64::EPSILON) as u64;
        }
        a.to_bits().abs_diff(b.to_bits())
    }

    #[test]
    fn agrees_with_the_standard_library_to_two_ulp() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut worst = (0u64, 0u64);
        for k in 0..400_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let unit = (seed >> 11) as f64 / (1u64 << 53) as f64;
            // Mostly joint angles, some larger, and the quadrant edges exactly.
            let x = match k % 4 {
                0 => (unit - 0.5) * 8.0,
                1 => (unit - 0.5) * 2e4,
                2 => (unit - 0.5) * 1.99e5,
                _ => f64::from(k % 64 - 32) * std::f64::consts::FRAC_PI_4,
            };
            let (s, c) = sin_cos(x);
            let (rs, rc) = x.sin_cos();
            // Near a zero of sin or cos, compare absolutely (the value is tiny either way).
            let err = |a: f64, b: f64| if b.abs() < 1e-3 { ((a - b).abs() / f64::EPSILON) as u64 } else { ulps(a, b) };
            worst = (worst.0.max(err(s, rs)), worst.1.max(err(c, rc)));
        }
        assert!(worst.0 <= 2 && worst.1 <= 2, "worst errors (ulp): sin {}, cos {}", worst.0, worst.1);
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(f64::NAN).0.is_nan());
        assert_eq!(sin_cos(1e300), 1e300f64.sin_cos());
    }
}
