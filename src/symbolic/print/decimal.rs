//! Numbers as people write them. An exact rational p/q is a decimal when it terminates
//! (q = 2ᵃ5ᵇ: decimal data and their products), rounded to N significant digits for people;
//! a fraction with a small denominator that is no multiple of 5 (m₂ l₂²/12, ⅓, ½) is a
//! formula's own number and stays one.
//!
//! Written against `Rational`'s arithmetic only (operators, `floor`, ordering), with one
//! look at its digits ([`floor_digits`]), so the representation of `Rational` may change.

use super::Form;
use crate::symbolic::Rational;

/// How the numbers of a form are written.
///
/// An integer stays an integer. A fraction whose denominator is at most `fractions_up_to`
/// and no multiple of 5 stays a fraction (tenths and fifths are decimal data: 0.2, not 1/5). Any other number is a decimal: exact when it terminates with at most
/// `digits` significant digits, else rounded half up to `digits` significant digits (the
/// integer digits are never rounded: 12346, not 1.235·10⁴). With `digits: None` only exact
/// decimals are written and the other numbers stay fractions: text that reads back exactly.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Numbers {
    /// Round to this many significant digits (`None`: exact).
    pub digits: Option<u32>,
    /// Keep fractions whose denominator is at most this (a formula's ½, ⅓), not multiples of 5.
    pub fractions_up_to: u32,
}

/// The most decimal places written (a longer decimal is not a number people write).
const MAX_PLACES: i64 = 38;

impl Numbers {
    /// Significant digits for people unless asked otherwise: 4, as the textbooks' tables print
    /// numeric dynamics (Armstrong, Khatib and Burdick's PUMA 560 has 3 to 4).
    pub const DIGITS: u32 = 4;
    /// The largest denominator kept as a fraction in a closed form with symbols: formulas make
    /// ½, ⅓, ¼, 1/12 (rods, centres of mass at mid-length); decimal data make 1/5, 1/10,
    /// 1/20, 1/8000….
    pub const FRACTIONS_UP_TO: u32 = 12;

    /// Exact text that reads back: terminating decimals, other fractions kept.
    pub fn exact(fractions_up_to: u32) -> Numbers {
        Numbers { digits: None, fractions_up_to }
    }

    /// For people: decimals rounded to `digits` significant digits.
    pub fn rounded(digits: u32, fractions_up_to: u32) -> Numbers {
        Numbers { digits: Some(digits), fractions_up_to }
    }

    /// The form of a non-negative number `r`; `rounded` is set when the text is not exact.
    pub(super) fn write(self, r: &Rational, rounded: &mut bool) -> Form {
        if r.is_integer() || r.is_negative() || small_denominator(r, self.fractions_up_to) {
            return Form::Num(r.clone());
        }
        if let Some(text) = exact(r)
            && self.digits.is_none_or(|n| significant(&text) <= n)
        {
            return Form::Decimal(text);
        }
        match self.digits.and_then(|n| round(r, n)) {
            Some(text) => {
                *rounded = true;
                Form::Decimal(text)
            }
            None => Form::Num(r.clone()),
        }
    }
}

/// Whether r's denominator is at most `bound` and no multiple of 5 (r·d is an integer for
/// such a d).
fn small_denominator(r: &Rational, bound: u32) -> bool {
    (1..=bound).filter(|d| d % 5 != 0).any(|d| (r * &Rational::integer(d.into())).is_integer())
}

/// The digits of ⌊r⌋ for r ≥ 0 (the one place that reads `Rational`'s parts).
fn floor_digits(r: &Rational) -> String {
    r.floor().numer().to_string()
}

/// 10ᵏ exactly.
fn ten_pow(k: i64) -> Option<Rational> {
    Rational::integer(10).checked_pow(k)
}

/// The exact decimal of r ≥ 0 when it terminates within [`MAX_PLACES`] places.
pub(super) fn exact(r: &Rational) -> Option<String> {
    let ten = Rational::integer(10);
    let mut scaled = r.clone();
    let mut places = 0;
    while !scaled.is_integer() {
        if places == MAX_PLACES {
            return None;
        }
        scaled = &scaled * &ten;
        places += 1;
    }
    let text = positional(&floor_digits(&scaled), places);
    // What is printed must read back as r itself.
    (Rational::from_decimal(&text).as_ref() == Some(r)).then_some(text)
}

/// r > 0 rounded half up to `digits` significant digits (or to an integer, if it has more
/// integer digits than that), as a decimal without trailing zeros.
pub(super) fn round(r: &Rational, digits: u32) -> Option<String> {
    let places = (i64::from(digits) - 1 - exponent(r)?).clamp(0, MAX_PLACES);
    let scaled = &(r * &ten_pow(places)?) + &Rational::HALF;
    Some(positional(&floor_digits(&scaled), places))
}

/// The decimal exponent e of r > 0: 10ᵉ ≤ r < 10ᵉ⁺¹ (estimated in floating point, then
/// settled exactly).
fn exponent(r: &Rational) -> Option<i64> {
    if r.is_negative() || r.is_zero() {
        return None;
    }
    let estimate = r.to_f64().log10().floor();
    #[expect(clippy::cast_possible_truncation, reason = "clamped to ±60 first")]
    let mut e = if estimate.is_finite() { estimate.clamp(-60.0, 60.0) as i64 } else { 0 };
    for _ in 0..130 {
        if *r < ten_pow(e)? {
            e -= 1;
        } else if *r >= ten_pow(e + 1)? {
            e += 1;
        } else {
            return Some(e);
        }
    }
    None
}

/// m·10⁻ᵖ written out (m as its digits): `positional("1554", 3)` = `1.554`,
/// `positional("5", 3)` = `0.005`, trailing zeros of the fraction dropped.
fn positional(m: &str, places: i64) -> String {
    let places = usize::try_from(places).unwrap_or(0);
    let digits = format!("{m:0>width$}", width = places + 1);
    let (whole, fraction) = digits.split_at(digits.len() - places);
    let fraction = fraction.trim_end_matches('0');
    if fraction.is_empty() { whole.to_string() } else { format!("{whole}.{fraction}") }
}

/// The significant digits of a decimal's text: `0.0125` has 3, `120.5` has 4.
fn significant(text: &str) -> u32 {
    let digits: String = text.chars().filter(char::is_ascii_digit).collect();
    let count = digits.trim_start_matches('0').len();
    u32::try_from(count).unwrap_or(u32::MAX)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i128, d: i128) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn terminating_fractions_are_exact_decimals_that_read_back() {
        assert_eq!(exact(&r(12428185949, 8000000000)).as_deref(), Some("1.553523243625"));
        assert_eq!(exact(&r(1, 20000)).as_deref(), Some("0.00005"));
        assert_eq!(exact(&r(5, 2)).as_deref(), Some("2.5"));
        assert_eq!(exact(&r(1, 3)), None);
        assert_eq!(exact(&r(1, 30)), None);
        // 2⁻¹⁰⁰ terminates, but after more places than are written.
        assert_eq!(exact(&Rational::integer(2).checked_pow(-100).unwrap()), None);
    }

    #[test]
    fn rounding_keeps_significant_digits_and_integer_digits() {
        assert_eq!(round(&r(12428185949, 8000000000), 4).as_deref(), Some("1.554"));
        assert_eq!(round(&r(1, 3), 4).as_deref(), Some("0.3333"));
        assert_eq!(round(&r(2, 3), 2).as_deref(), Some("0.67"));
        assert_eq!(round(&r(1827, 31250000), 4).as_deref(), Some("0.00005846"));
        assert_eq!(round(&r(12345678, 1000), 4).as_deref(), Some("12346"));
        // Rounding up a carry: 9.99996 → 10, trailing zeros dropped.
        assert_eq!(round(&r(999996, 100000), 4).as_deref(), Some("10"));
        assert_eq!(round(&r(1, 10), 4).as_deref(), Some("0.1"));
    }

    #[test]
    fn small_denominators_stay_fractions() {
        let numbers = Numbers::rounded(4, 12);
        let mut rounded = false;
        assert_eq!(numbers.write(&r(1, 12), &mut rounded), Form::Num(r(1, 12)));
        assert_eq!(numbers.write(&r(7, 3), &mut rounded), Form::Num(r(7, 3)));
        assert!(!rounded);
        assert_eq!(numbers.write(&r(1, 20), &mut rounded), Form::Decimal("0.05".into()));
        assert_eq!(numbers.write(&r(1, 5), &mut rounded), Form::Decimal("0.2".into()));
        assert_eq!(numbers.write(&r(3, 10), &mut rounded), Form::Decimal("0.3".into()));
        assert!(!rounded, "0.05 is exact");
        assert_eq!(numbers.write(&r(1, 30), &mut rounded), Form::Decimal("0.03333".into()));
        assert!(rounded);
        let mut rounded = false;
        assert_eq!(Numbers::exact(1).write(&r(1, 30), &mut rounded), Form::Num(r(1, 30)));
        assert_eq!(Numbers::exact(1).write(&r(1, 4), &mut rounded), Form::Decimal("0.25".into()));
        assert!(!rounded);
    }
}
