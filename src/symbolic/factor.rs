//! Greedy factoring for people: pull out the common part of a sum (rational content and
//! shared factors), then split on the factor most terms share, recursively — a
//! multivariate Horner scheme that turns l₁²m₁θ̈₁ + l₁²m₂θ̈₁ into l₁²(m₁ + m₂)θ̈₁.

use super::poly::Term;
use super::print::{Form, form};
use super::{Expr, Rational, budget};

/// How factors are ordered inside a product (and which factor wins a tie): lowest key first.
pub type FactorOrder<'a> = &'a dyn Fn(&Expr) -> String;

/// The largest multiple of the gcd that a sum of numeric coefficients has pulled out:
/// 0.0585 (θ̈₂ + 2θ̈₃), but 0.0004321 θ̈₂ + 0.001244 θ̈₃ as it is.
const SMALL_MULTIPLE: i128 = 12;

/// The part of the coefficients' gcd that reads well outside a sum: the gcd when they are
/// all integers or all small multiples of it (1/2, 1/3 → 1/6), else 1 (decimal data).
pub fn whole_content(terms: &[Term]) -> Rational {
    let g = terms.iter().fold(Rational::ZERO, |g, t| g.gcd(&t.coefficient));
    let small = |t: &Term| {
        t.coefficient.checked_div(&g).and_then(|m| m.small()).is_some_and(|(n, d)| d == 1 && n.abs() <= SMALL_MULTIPLE)
    };
    let whole = terms.iter().all(|t| t.coefficient.is_integer()) || terms.iter().all(small);
    if whole && !g.is_zero() { g } else { Rational::ONE }
}

/// The rational content ([`whole_content`]), negative when every coefficient is.
fn content(terms: &[Term]) -> Rational {
    let positive = whole_content(terms);
    if terms.iter().all(|t| t.coefficient.is_negative()) { -positive } else { positive }
}

/// Factors with positive exponent common to every term, with their smallest exponent.
fn common_factors(terms: &[Term]) -> Vec<(Expr, i64)> {
    let Some(first) = terms.first() else { return vec![] };
    first
        .factors
        .iter()
        .filter(|(_, e)| *e > 0)
        .filter_map(|(b, _)| {
            let least = terms.iter().map(|t| t.exponent_of(b)).min()?;
            (least > 0).then(|| (b.clone(), least))
        })
        .collect()
}

fn power(base: &Expr, e: i64) -> Form {
    if e == 1 { form(base) } else { Form::Power(Box::new(form(base)), e) }
}

/// The factors of a product in display order.
fn ordered(factors: &[(Expr, i64)], order: FactorOrder) -> Vec<Form> {
    let mut sorted: Vec<&(Expr, i64)> = factors.iter().collect();
    sorted.sort_by_cached_key(|(b, _)| order(b));
    sorted.into_iter().map(|(b, e)| power(b, *e)).collect()
}

/// One term as a form: sign, coefficient, factors in display order.
pub fn term_form(t: &Term, order: FactorOrder) -> Form {
    Form::scaled(&t.coefficient, Form::product(ordered(&t.factors, order)))
}

/// The terms of a sum, factored (see the module docs).
pub fn factor(terms: &[Term], order: FactorOrder) -> Form {
    match terms {
        [] => Form::Num(Rational::ZERO),
        [t] => term_form(t, order),
        _ => factor_sum(terms, order),
    }
}

fn factor_sum(terms: &[Term], order: FactorOrder) -> Form {
    if !budget::charge(terms.iter().map(|t| 1 + t.factors.len() as u64).sum()) {
        return Form::Undefined;
    }
    let k = content(terms);
    let common = common_factors(terms);
    if !k.is_one() || !common.is_empty() {
        let inner: Vec<Term> = terms
            .iter()
            .map(|t| {
                let mut t = t.clone();
                if let Some(c) = t.coefficient.checked_div(&k) {
                    t.coefficient = c;
                }
                for (b, e) in &common {
                    t.times(b, -e);
                }
                t
            })
            .collect();
        // The remaining sum first, as in (m₁ + m₂) l₁².
        let mut factors = vec![factor_sum(&inner, order)];
        factors.extend(ordered(&common, order));
        return Form::scaled(&k, Form::product(factors));
    }
    // The factor most terms share (ties: the first in display order).
    let mut candidates: Vec<(usize, String, Expr)> = Vec::new();
    for t in terms {
        for (b, e) in &t.factors {
            if *e > 0 && !candidates.iter().any(|(_, _, c)| c == b) {
                let count = terms.iter().filter(|u| u.exponent_of(b) > 0).count();
                candidates.push((count, order(b), b.clone()));
            }
        }
    }
    candidates.sort_by(|a, b| b.0.cmp(&a.0).then_with(|| a.1.cmp(&b.1)));
    match candidates.first() {
        Some((count, _, base)) if *count >= 2 => {
            let (with, without): (Vec<Term>, Vec<Term>) = terms.iter().cloned().partition(|t| t.exponent_of(base) > 0);
            let mut parts = vec![factor(&with, order)];
            match factor(&without, order) {
                Form::Sum(rest) => parts.extend(rest),
                Form::Num(r) if r.is_zero() => {}
                rest => parts.push(rest),
            }
            // A number leads, as a textbook writes M₁₁ = 1.554 + 1.926 c₂² + ….
            if let Some(at) = parts
                .iter()
                .position(|p| matches!(p, Form::Num(_)) || matches!(p, Form::Neg(x) if matches!(**x, Form::Num(_))))
            {
                let number = parts.remove(at);
                parts.insert(0, number);
            }
            Form::sum(parts)
        }
        _ => {
            // Nothing shared: the terms in display order, (d₃ + pc₃z).
            let mut sorted: Vec<&Term> = terms.iter().collect();
            sorted.sort_by_cached_key(|t| {
                let mut keys: Vec<String> = t.factors.iter().map(|(b, _)| order(b)).collect();
                keys.sort();
                keys
            });
            Form::sum(sorted.into_iter().map(|t| term_form(t, order)).collect())
        }
    }
}

impl Form {
    /// Operations as written: each +, −, ×, ÷, power and function call counts one
    /// (a leading minus counts one; a minus that joins two terms is the subtraction).
    pub fn operation_count(&self) -> usize {
        match self {
            Form::Num(_) | Form::Decimal(_) | Form::Sym(_) | Form::Pi | Form::Undefined => 0,
            Form::Call(_, x) => 1 + x.operation_count(),
            Form::Power(x, _) => 1 + x.operation_count(),
            Form::Neg(x) => 1 + x.operation_count(),
            Form::Sum(terms) => {
                terms.len() - 1
                    + terms
                        .iter()
                        .enumerate()
                        .map(|(k, t)| match t {
                            Form::Neg(x) if k > 0 => x.operation_count(),
                            t => t.operation_count(),
                        })
                        .sum::<usize>()
            }
            Form::Product(fs) => {
                let mut count = fs.len() - 1;
                for f in fs {
                    count += match f {
                        // A coefficient p/q is a multiplication and a division.
                        Form::Num(r) if !r.is_integer() => 1,
                        f => f.operation_count(),
                    };
                }
                count
            }
        }
    }
}
