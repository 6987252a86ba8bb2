//! Exact rational numbers p/q with checked arithmetic.
//!
//! Invariant: `den > 0` and `gcd(num, den) = 1`, so equal values are equal structs;
//! `num ≠ i128::MIN`, so every value can be negated (−2¹²⁷ counts as an overflow).
//! Every operation is checked: an overflow is `None`, never a wrong answer.

use std::cmp::Ordering;
use std::fmt;

/// An exact fraction `num / den` in lowest terms with a positive denominator.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Rational {
    num: i128,
    den: i128,
}

/// gcd(|a|, |b|), computed on magnitudes so that no negation can overflow. It exceeds
/// i128::MAX only for gcd(2¹²⁷, 0) and gcd(2¹²⁷, 2¹²⁷), which no caller asks for:
/// denominators are positive and never `i128::MIN`.
fn gcd(a: i128, b: i128) -> i128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        (a, b) = (b, a % b);
    }
    i128::try_from(a).unwrap_or(i128::MAX)
}

impl Rational {
    pub const ZERO: Rational = Rational { num: 0, den: 1 };
    pub const ONE: Rational = Rational { num: 1, den: 1 };
    pub const MINUS_ONE: Rational = Rational { num: -1, den: 1 };

    /// `num / den` in lowest terms; `None` when `den = 0` or on overflow.
    pub fn new(num: i128, den: i128) -> Option<Rational> {
        if den == 0 || num == i128::MIN || den == i128::MIN {
            return None;
        }
        let g = gcd(num, den);
        let (mut num, mut den) = (num / g, den / g);
        if den < 0 {
            num = num.checked_neg()?;
            den = den.checked_neg()?;
        }
        Some(Rational { num, den })
    }

    pub fn integer(n: i128) -> Rational {
        Rational { num: n, den: 1 }
    }

    pub fn numer(self) -> i128 {
        self.num
    }

    pub fn denom(self) -> i128 {
        self.den
    }

    pub fn is_zero(self) -> bool {
        self.num == 0
    }

    pub fn is_one(self) -> bool {
        self.num == 1 && self.den == 1
    }

    pub fn is_integer(self) -> bool {
        self.den == 1
    }

    pub fn is_negative(self) -> bool {
        self.num < 0
    }

    /// The exact value of a decimal literal such as `0.4318` or `1e-3`.
    pub fn from_decimal(text: &str) -> Option<Rational> {
        let (mantissa, exponent) = match text.find(['e', 'E']) {
            Some(k) => (&text[..k], text[k + 1..].parse::<i32>().ok()?),
            None => (text, 0),
        };
        let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let digits = format!("{int_part}{frac_part}");
        let num: i128 = digits.parse().ok()?;
        let scale = exponent.checked_sub(i32::try_from(frac_part.len()).ok()?)?;
        let ten_pow = 10i128.checked_pow(scale.unsigned_abs())?;
        if scale >= 0 { Rational::new(num.checked_mul(ten_pow)?, 1) } else { Rational::new(num, ten_pow) }
    }

    pub fn checked_add(self, o: Rational) -> Option<Rational> {
        let g = gcd(self.den, o.den);
        let left = self.num.checked_mul(o.den / g)?;
        let right = o.num.checked_mul(self.den / g)?;
        Rational::new(left.checked_add(right)?, self.den.checked_mul(o.den / g)?)
    }

    pub fn checked_sub(self, o: Rational) -> Option<Rational> {
        self.checked_add(o.checked_neg()?)
    }

    pub fn checked_mul(self, o: Rational) -> Option<Rational> {
        let g1 = gcd(self.num, o.den).max(1);
        let g2 = gcd(o.num, self.den).max(1);
        Rational::new((self.num / g1).checked_mul(o.num / g2)?, (self.den / g2).checked_mul(o.den / g1)?)
    }

    pub fn checked_div(self, o: Rational) -> Option<Rational> {
        self.checked_mul(o.checked_recip()?)
    }

    pub fn checked_neg(self) -> Option<Rational> {
        Some(Rational { num: self.num.checked_neg()?, den: self.den })
    }

    pub fn checked_recip(self) -> Option<Rational> {
        Rational::new(self.den, self.num)
    }

    /// `selfⁿ` for any integer `n` (a negative power of zero is `None`).
    pub fn checked_pow(self, n: i64) -> Option<Rational> {
        let e = u32::try_from(n.unsigned_abs()).ok()?;
        let r = Rational::new(self.num.checked_pow(e)?, self.den.checked_pow(e)?)?;
        if n < 0 { r.checked_recip() } else { Some(r) }
    }

    pub fn to_f64(self) -> f64 {
        // i128 → f64 rounds once per part; exact for every literal a robot file holds.
        #[allow(clippy::cast_precision_loss)]
        let value = self.num as f64 / self.den as f64;
        value
    }
}

impl Ord for Rational {
    fn cmp(&self, o: &Rational) -> Ordering {
        // Compare a/b with c/d through i128 products when they fit, else through f64.
        match (self.num.checked_mul(o.den), o.num.checked_mul(self.den)) {
            (Some(l), Some(r)) => l.cmp(&r),
            _ => self.to_f64().total_cmp(&o.to_f64()),
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, o: &Rational) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.den == 1 { write!(f, "{}", self.num) } else { write!(f, "{}/{}", self.num, self.den) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i128, d: i128) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn decimals_are_exact() {
        assert_eq!(Rational::from_decimal("0.4318"), Some(r(4318, 10000)));
        assert_eq!(Rational::from_decimal("1e-3"), Some(r(1, 1000)));
        assert_eq!(Rational::from_decimal("2.5E2"), Some(r(250, 1)));
        assert_eq!(Rational::from_decimal("1e400"), None);
    }

    #[test]
    fn arithmetic_is_reduced_and_checked() {
        assert_eq!(r(1, 3).checked_add(r(1, 6)), Some(r(1, 2)));
        assert_eq!(r(2, 3).checked_mul(r(3, 4)), Some(r(1, 2)));
        assert_eq!(r(2, 1).checked_pow(-2), Some(r(1, 4)));
        assert_eq!(Rational::ZERO.checked_pow(-1), None);
        assert_eq!(r(2, 1).checked_pow(200), None);
        assert_eq!(Rational::integer(i128::MAX).checked_add(Rational::ONE), None);
        assert!(r(1, 3) < r(1, 2));
    }
}
