//! Exact rational numbers p/q of any size, with a fast path for small ones.
//!
//! A value is two `i128` (no allocation) while its numerator and denominator fit, else a
//! shared [`BigRational`]. Invariant: lowest terms, positive denominator, and the small form
//! whenever it fits (numerator ≠ i128::MIN, so every small value negates to a small one):
//! equal values are equal representations, as hash-consing needs.
//!
//! Big numbers come from num-bigint/num-rational: the rust-num crates, pure Rust, MIT/Apache
//! like nelab (nalgebra already builds num-rational). dashu and malachite multiply faster only at
//! thousands of digits, which the work budget forbids anyway (and malachite is LGPL).
//!
//! Big arithmetic draws on the [`budget`](super::budget) by size (a product of n-limb
//! numbers and its reduction cost about n² word steps), so huge numbers end a bounded run
//! rather than the memory; a power whose result would not fit in what is left is refused.

use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Pow, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::hash::{Hash, Hasher};
use std::ops::{Add, Mul, Neg, Sub};
use std::sync::Arc;

/// An exact fraction in lowest terms with a positive denominator.
#[derive(Clone, Debug)]
pub struct Rational(Repr);

#[derive(Clone, Debug)]
enum Repr {
    /// `num / den`, both fitting (see the module docs).
    Small(i128, i128),
    /// Too large for `Small`.
    Big(Arc<BigRational>),
}

/// The most digits (and the largest decimal exponent, ±) of a decimal literal; every finite
/// f64 needs at most 17 digits and an exponent of 340.
pub const MAX_DECIMAL_DIGITS: usize = 1000;

/// The most bits of a power's numerator or denominator, even where no budget bounds the work.
const MAX_POWER_BITS: u64 = 1 << 22;

/// gcd(|a|, |b|) on magnitudes, so that no negation can overflow; in u64 (a hardware
/// division) as soon as both fit.
fn gcd(a: i128, b: i128) -> u128 {
    let (mut a, mut b) = (a.unsigned_abs(), b.unsigned_abs());
    while b != 0 {
        if let (Ok(mut x), Ok(mut y)) = (u64::try_from(a), u64::try_from(b)) {
            while y != 0 {
                (x, y) = (y, x % y);
            }
            return u128::from(x);
        }
        (a, b) = (b, a % b);
    }
    a
}

/// Budget units for big arithmetic on operands of `limbs` 64-bit words in all: an
/// allocation and a few passes per word, and a gcd of about n² word steps (measured: 50 to
/// 100 ns a unit from 3 to 1000 words).
fn units(limbs: u64) -> u64 {
    1 + 8 * limbs + limbs.saturating_mul(limbs) / 4
}

fn limbs(x: &BigInt) -> u64 {
    x.bits().div_ceil(64)
}

impl Rational {
    /// 0.
    pub const ZERO: Rational = Rational(Repr::Small(0, 1));
    /// 1.
    pub const ONE: Rational = Rational(Repr::Small(1, 1));
    /// −1.
    pub const MINUS_ONE: Rational = Rational(Repr::Small(-1, 1));
    /// ½.
    pub const HALF: Rational = Rational(Repr::Small(1, 2));

    /// `num / den` in lowest terms; `None` when `den = 0`.
    pub fn new(num: i128, den: i128) -> Option<Rational> {
        if den == 0 {
            return None;
        }
        if num == i128::MIN || den == i128::MIN {
            return Rational::from_integers(BigInt::from(num), BigInt::from(den));
        }
        // |num|, |den| < 2¹²⁷, so the gcd and the quotients fit in i128.
        #[expect(
            clippy::cast_possible_wrap,
            reason = "the small form never holds i128::MIN (`new` sends it to the big form), so every gcd here is below 2¹²⁷"
        )]
        let g = gcd(num, den) as i128;
        let (num, den) = (num / g, den / g);
        Some(if den < 0 { Rational(Repr::Small(-num, -den)) } else { Rational(Repr::Small(num, den)) })
    }

    /// `num / den` in lowest terms; `None` when `den = 0`.
    pub fn from_integers(num: BigInt, den: BigInt) -> Option<Rational> {
        (!den.is_zero()).then(|| Rational::from_big(BigRational::new(num, den)))
    }

    /// A reduced big fraction, in its small form where it fits.
    fn from_big(r: BigRational) -> Rational {
        match (r.numer().to_i128(), r.denom().to_i128()) {
            (Some(num), Some(den)) if num != i128::MIN => Rational(Repr::Small(num, den)),
            _ => Rational(Repr::Big(Arc::new(r))),
        }
    }

    fn big(&self) -> BigRational {
        match &self.0 {
            Repr::Small(num, den) => BigRational::new_raw(BigInt::from(*num), BigInt::from(*den)),
            Repr::Big(r) => BigRational::clone(r),
        }
    }

    /// The size of numerator and denominator in 64-bit words.
    fn limbs(&self) -> u64 {
        match &self.0 {
            Repr::Small(..) => 4,
            Repr::Big(r) => limbs(r.numer()) + limbs(r.denom()),
        }
    }

    /// `f(self, o)` on big numbers, paid for by size.
    fn big_op(&self, o: &Rational, f: impl FnOnce(BigRational, BigRational) -> BigRational) -> Rational {
        super::budget::charge(units(self.limbs() + o.limbs()));
        Rational::from_big(f(self.big(), o.big()))
    }

    /// The integer `n`.
    pub fn integer(n: i128) -> Rational {
        if n == i128::MIN {
            Rational::from_big(BigRational::from_integer(n.into()))
        } else {
            Rational(Repr::Small(n, 1))
        }
    }

    /// The numerator p of p/q (q > 0, gcd 1).
    pub fn numer(&self) -> BigInt {
        match &self.0 {
            Repr::Small(num, _) => BigInt::from(*num),
            Repr::Big(r) => r.numer().clone(),
        }
    }

    /// The denominator q > 0.
    pub fn denom(&self) -> BigInt {
        match &self.0 {
            Repr::Small(_, den) => BigInt::from(*den),
            Repr::Big(r) => r.denom().clone(),
        }
    }

    /// Numerator and denominator when both are small (no allocation).
    pub fn small(&self) -> Option<(i128, i128)> {
        match self.0 {
            Repr::Small(num, den) => Some((num, den)),
            Repr::Big(_) => None,
        }
    }

    /// Is this 0?
    pub fn is_zero(&self) -> bool {
        matches!(self.0, Repr::Small(0, _))
    }

    /// Is this 1?
    pub fn is_one(&self) -> bool {
        matches!(self.0, Repr::Small(1, 1))
    }

    /// Is the denominator 1?
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Repr::Small(_, den) => *den == 1,
            Repr::Big(r) => r.is_integer(),
        }
    }

    /// Is this below 0?
    pub fn is_negative(&self) -> bool {
        match &self.0 {
            Repr::Small(num, _) => *num < 0,
            Repr::Big(r) => r.is_negative(),
        }
    }

    /// |self|.
    pub fn abs(&self) -> Rational {
        if self.is_negative() { -self } else { self.clone() }
    }

    /// ⌊self⌋.
    pub fn floor(&self) -> Rational {
        match &self.0 {
            Repr::Small(num, den) => Rational(Repr::Small(num.div_euclid(*den), 1)),
            Repr::Big(r) => Rational::from_big(r.floor()),
        }
    }

    /// √self when it is rational (both parts squares), else `None`.
    pub fn sqrt(&self) -> Option<Rational> {
        if self.is_negative() {
            return None;
        }
        super::budget::charge(units(self.limbs()));
        let root = |n: BigInt| {
            let s = n.sqrt();
            (&s * &s == n).then_some(s)
        };
        Rational::from_integers(root(self.numer())?, root(self.denom())?)
    }

    /// gcd(a, c) / lcm(b, d) for a/b and c/d: the largest rational that divides both into
    /// integers (non-negative; gcd(x, 0) = |x|).
    pub fn gcd(&self, o: &Rational) -> Rational {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &o.0) {
            #[expect(
                clippy::cast_possible_wrap,
                reason = "the small form never holds i128::MIN (`new` sends it to the big form), so every gcd here is below 2¹²⁷"
            )]
            let (num, g) = (gcd(*a, *c) as i128, gcd(*b, *d) as i128);
            if let Some(den) = (b / g).checked_mul(*d) {
                return Rational::new(num, den).unwrap_or(Rational::ZERO);
            }
        }
        super::budget::charge(units(self.limbs() + o.limbs()));
        let (x, y) = (self.big(), o.big());
        Rational::from_big(BigRational::new(x.numer().gcd(y.numer()), x.denom().lcm(y.denom())))
    }

    /// The exact value of a decimal literal such as `0.4318` or `1e-3` (`None` if malformed,
    /// or beyond [`MAX_DECIMAL_DIGITS`] digits or powers of ten).
    pub fn from_decimal(text: &str) -> Option<Rational> {
        let (mantissa, exponent) = match text.find(['e', 'E']) {
            Some(k) => (&text[..k], text[k + 1..].parse::<i32>().ok()?),
            None => (text, 0),
        };
        let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
        let digits = format!("{int_part}{frac_part}");
        let scale = i64::from(exponent) - i64::try_from(frac_part.len()).ok()?;
        let max = MAX_DECIMAL_DIGITS as u64;
        if digits.len() > MAX_DECIMAL_DIGITS || scale.unsigned_abs() > max {
            return None;
        }
        let num: BigInt = digits.parse().ok()?;
        #[expect(clippy::cast_possible_truncation, reason = "|scale| ≤ MAX_DECIMAL_DIGITS, checked above")]
        let ten_pow = BigInt::from(10).pow(scale.unsigned_abs() as u32);
        if scale >= 0 {
            Rational::from_integers(num * ten_pow, BigInt::one())
        } else {
            Rational::from_integers(num, ten_pow)
        }
    }

    /// The exact value of a float, as the shortest decimal that reads back as it (0.1 → 1/10:
    /// the number as typed); `None` only for an infinity or NaN.
    pub fn from_f64(x: f64) -> Option<Rational> {
        if x.is_finite() { Rational::from_decimal(&format!("{x:e}")) } else { None }
    }

    /// The exact value of float `x` as `written`, when that is a decimal that reads as `x`
    /// (`0.30929618394737326`, which a student copies), else as [`Rational::from_f64`].
    pub fn from_float_text(x: f64, written: &str) -> Option<Rational> {
        let as_written = Rational::from_decimal(written.trim().trim_start_matches('+'));
        as_written.filter(|r| r.to_f64() == x && x.is_finite()).or_else(|| Rational::from_f64(x))
    }

    /// `self / o`; `None` when `o = 0`.
    pub fn checked_div(&self, o: &Rational) -> Option<Rational> {
        Some(self * &o.checked_recip()?)
    }

    /// `1 / self`; `None` for zero.
    pub fn checked_recip(&self) -> Option<Rational> {
        match &self.0 {
            Repr::Small(0, _) => None,
            Repr::Small(num, den) => Rational::new(*den, *num),
            Repr::Big(r) => Some(Rational::from_big(r.recip())),
        }
    }

    /// `selfⁿ` for any integer `n`; `None` for a negative power of zero, or a result too
    /// large for what the run has left (or beyond 2²² bits).
    pub fn checked_pow(&self, n: i64) -> Option<Rational> {
        if n < 0 {
            return self.checked_recip()?.checked_pow(n.checked_neg()?);
        }
        let e = n.unsigned_abs();
        if let (Repr::Small(num, den), Ok(e32)) = (&self.0, u32::try_from(e)) {
            // A power of a reduced fraction is reduced.
            if let (Some(p), Some(q)) = (num.checked_pow(e32), den.checked_pow(e32))
                && p != i128::MIN
            {
                return Some(Rational(Repr::Small(p, q)));
            }
        }
        let r = self.big();
        let bits = e.saturating_mul(r.numer().bits().max(r.denom().bits()));
        if bits > MAX_POWER_BITS || !super::budget::charge(units(2 * bits.div_ceil(64))) {
            return None;
        }
        let (num, den) = r.into_raw();
        Some(Rational::from_big(BigRational::new_raw(num.pow(e), den.pow(e))))
    }

    /// The nearest f64 (correctly rounded: `1e-30` is the float `1e-30`).
    pub fn to_f64(&self) -> f64 {
        const EXACT: u128 = 1 << f64::MANTISSA_DIGITS;
        match &self.0 {
            // Both parts exact as floats: one division, rounded once.
            #[expect(clippy::cast_precision_loss, reason = "both at most 2⁵³ (EXACT), so exact as doubles")]
            Repr::Small(num, den) if num.unsigned_abs() <= EXACT && den.unsigned_abs() <= EXACT => {
                *num as f64 / *den as f64
            }
            _ => self.big().to_f64().unwrap_or(f64::NAN),
        }
    }
}

impl PartialEq for Rational {
    fn eq(&self, o: &Rational) -> bool {
        // Canonical forms: equal values are equal parts.
        match (&self.0, &o.0) {
            (Repr::Small(a, b), Repr::Small(c, d)) => a == c && b == d,
            (Repr::Big(x), Repr::Big(y)) => x.numer() == y.numer() && x.denom() == y.denom(),
            _ => false,
        }
    }
}

impl Eq for Rational {}

impl Hash for Rational {
    fn hash<H: Hasher>(&self, h: &mut H) {
        match &self.0 {
            Repr::Small(num, den) => {
                h.write_i128(*num);
                h.write_i128(*den);
            }
            Repr::Big(r) => {
                r.numer().hash(h);
                r.denom().hash(h);
            }
        }
    }
}

impl Add for &Rational {
    type Output = Rational;
    fn add(self, o: &Rational) -> Rational {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &o.0) {
            #[expect(
                clippy::cast_possible_wrap,
                reason = "the small form never holds i128::MIN (`new` sends it to the big form), so every gcd here is below 2¹²⁷"
            )]
            let g = gcd(*b, *d) as i128;
            let sum = (|| {
                let left = a.checked_mul(d / g)?;
                let right = c.checked_mul(b / g)?;
                Rational::new(left.checked_add(right)?, b.checked_mul(d / g)?)
            })();
            if let Some(sum) = sum {
                return sum;
            }
        }
        self.big_op(o, |x, y| x + y)
    }
}

impl Sub for &Rational {
    type Output = Rational;
    fn sub(self, o: &Rational) -> Rational {
        self + &-o
    }
}

impl Mul for &Rational {
    type Output = Rational;
    fn mul(self, o: &Rational) -> Rational {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &o.0) {
            #[expect(
                clippy::cast_possible_wrap,
                reason = "the small form never holds i128::MIN (`new` sends it to the big form), so every gcd here is below 2¹²⁷"
            )]
            let (g1, g2) = ((gcd(*a, *d) as i128).max(1), (gcd(*c, *b) as i128).max(1));
            if let (Some(num), Some(den)) = ((a / g1).checked_mul(c / g2), (b / g2).checked_mul(d / g1)) {
                return Rational::new(num, den).unwrap_or(Rational::ZERO);
            }
        }
        self.big_op(o, |x, y| x * y)
    }
}

impl Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        match &self.0 {
            Repr::Small(num, den) => Rational(Repr::Small(-num, *den)),
            Repr::Big(r) => Rational::from_big(-BigRational::clone(r)),
        }
    }
}

/// The same operators on values, through references.
macro_rules! by_value {
    ($($trait:ident $method:ident),*) => {$(
        impl $trait for Rational {
            type Output = Rational;
            fn $method(self, o: Rational) -> Rational {
                (&self).$method(&o)
            }
        }
        impl $trait<&Rational> for Rational {
            type Output = Rational;
            fn $method(self, o: &Rational) -> Rational {
                (&self).$method(o)
            }
        }
    )*};
}

by_value!(Add add, Sub sub, Mul mul);

impl Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        -&self
    }
}

impl Ord for Rational {
    fn cmp(&self, o: &Rational) -> Ordering {
        if let (Repr::Small(a, b), Repr::Small(c, d)) = (&self.0, &o.0)
            && let (Some(l), Some(r)) = (a.checked_mul(*d), c.checked_mul(*b))
        {
            return l.cmp(&r);
        }
        self.big().cmp(&o.big())
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, o: &Rational) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Repr::Small(num, 1) => write!(f, "{num}"),
            Repr::Small(num, den) => write!(f, "{num}/{den}"),
            Repr::Big(r) if r.is_integer() => write!(f, "{}", r.numer()),
            Repr::Big(r) => write!(f, "{}/{}", r.numer(), r.denom()),
        }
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
        let tiny = Rational::from_decimal("4.2996342683971547e-23").unwrap();
        assert_eq!(tiny.denom(), BigInt::from(10).pow(39u32));
        assert_eq!(Rational::from_decimal("1e1001"), None);
    }

    #[test]
    fn arithmetic_is_reduced_and_grows_past_i128() {
        assert_eq!(&r(1, 3) + &r(1, 6), r(1, 2));
        assert_eq!(&r(2, 3) * &r(3, 4), r(1, 2));
        assert_eq!(r(2, 1).checked_pow(-2), Some(r(1, 4)));
        assert_eq!(Rational::ZERO.checked_pow(-1), None);
        let big = Rational::integer(i128::MAX) + Rational::ONE;
        assert_eq!(big.numer(), BigInt::from(2).pow(127u32));
        assert_eq!(big - Rational::ONE, Rational::integer(i128::MAX));
        assert!(r(1, 3) < r(1, 2));
        assert_eq!(Rational::integer(i128::MIN).small(), None);
        assert_eq!(-Rational::integer(i128::MIN), r(2, 1).checked_pow(127).unwrap());
    }
}
