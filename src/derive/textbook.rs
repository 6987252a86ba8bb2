//! Textbook form: a closed-form torque laid out the way Craig writes Example 6.6 —
//!
//! τ₁ = m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂) + (m₁ + m₂) l₁² θ̈₁ + m₂ l₂² (θ̈₁ + θ̈₂) − m₂ l₁ l₂ s₂ θ̇₂² − …
//!
//! Angle sums are folded (c₁c₂ − s₁s₂ → c₁₂), sin² kept where it is shorter than 1 − cos²
//! and perfect squares folded ((θ̇₁ + θ̇₂)², (d₃ + pc₃z)²). Terms with the same static part
//! (masses, lengths, g, sin and cos) are grouped over their joint rates, (2θ̈₁ + θ̈₂); groups
//! with the same rates and the same sin/cos are merged and their static parts factored,
//! (m₁ + m₂) l₁². Acceleration terms come first, then velocity products, then gravity
//! (Craig's order). A layout longer than the terms written out one by one (in that order)
//! is not used: the terms are.

use crate::symbolic::{
    Expr, Form, Node, Rational, Symbol, Term, budget, factor, fold_angles, fold_sine_squares, fold_squares, term_form,
    terms, whole_content,
};
use std::collections::BTreeMap;

/// Display order inside a product: numbers, masses, joint variables, other parameters, g,
/// squared sums of lengths, sin/cos, q̇, q̈.
pub fn factor_order(e: &Expr) -> String {
    match e.node() {
        Node::Sym(Symbol::Param(p)) if &**p == "g" => "2g".into(),
        Node::Sym(Symbol::Param(p)) if p.starts_with('m') => format!("0{p}"),
        Node::Sym(Symbol::Param(p)) => format!("1{p}"),
        // A prismatic joint's d₃ first among the lengths: (d₃ + pc₃z).
        Node::Sym(Symbol::Q(i)) => format!("1!{i:03}"),
        Node::Func(..) => format!("3{e}"),
        Node::Sym(Symbol::Qd(i)) => format!("4{i:03}"),
        Node::Sym(Symbol::Qdd(i)) => format!("5{i:03}"),
        Node::Add(..) => match rate_kind(e) {
            Some(class) => format!("{}~{e}", 5 - class),
            None => format!("2~{e}"),
        },
        _ => format!("6{e}"),
    }
}

/// 0 for an acceleration (or a sum of them), 1 for a velocity (or a sum of them).
fn rate_kind(base: &Expr) -> Option<u8> {
    let of = |e: &Expr| match e.node() {
        Node::Sym(Symbol::Qdd(_)) => Some(0),
        Node::Sym(Symbol::Qd(_)) => Some(1),
        _ => None,
    };
    match base.node() {
        Node::Add(c, ts) if c.is_zero() => {
            let kinds: Option<Vec<u8>> = ts.iter().map(|(m, _)| of(m)).collect();
            kinds?.into_iter().min()
        }
        _ => of(base),
    }
}

fn is_rate(base: &Expr) -> bool {
    rate_kind(base).is_some()
}

fn is_trig(base: &Expr) -> bool {
    matches!(base.node(), Node::Func(..))
}

/// Craig's order of a term: accelerations (0), velocity products (1), the rest (2).
fn class(factors: &[(Expr, i64)]) -> u8 {
    factors.iter().filter_map(|(b, _)| rate_kind(b)).min().unwrap_or(2)
}

/// Divides every term by the sum's content ([`whole_content`]; negative when the first
/// term is).
fn primitive(mut ts: Vec<Term>) -> (Rational, Vec<Term>) {
    let negative = ts.first().is_some_and(|t| t.coefficient.is_negative());
    let k = whole_content(&ts);
    let k = if negative { -k } else { k };
    for t in &mut ts {
        if let Some(c) = t.coefficient.checked_div(&k) {
            t.coefficient = c;
        }
    }
    (k, ts)
}

/// Sorting class of a rate sum: its class (accelerations, velocities, none), its lowest
/// joint, its text.
fn rate_class(rates: &[Term]) -> (u8, usize, String) {
    let text = Form::sum(rates.iter().map(|t| term_form(t, &factor_order)).collect()).plain();
    let joint = rates.iter().flat_map(|t| &t.factors).flat_map(|(b, _)| b.symbols()).filter_map(|s| match s {
        Symbol::Qd(i) | Symbol::Qdd(i) => Some(i),
        _ => None,
    });
    (rates.iter().map(|t| class(&t.factors)).min().unwrap_or(2), joint.min().unwrap_or(0), text)
}

/// Factors as (base, exponent).
type Factors = Vec<(Expr, i64)>;
/// A term's factors as a lookup key.
type Key = Vec<(u64, i64)>;

/// A group: its rate terms and the static terms that multiply them.
type RatesAndStatics = (Vec<Term>, Vec<Term>);

/// The textbook form of a closed-form torque (or any expression).
pub fn textbook(e: &Expr) -> Form {
    if budget::exhausted() {
        return Form::Undefined;
    }
    let terms = fold_squares(fold_sine_squares(fold_angles(terms(e))));
    let grouped = grouped(&terms);
    let flat = flat(terms);
    if grouped.operation_count() <= flat.operation_count() { grouped } else { flat }
}

/// The terms one by one, in Craig's order.
fn flat(mut terms: Vec<Term>) -> Form {
    terms.sort_by_cached_key(|t| {
        let (rates, statics): (Factors, Factors) = t.factors.iter().cloned().partition(|(b, _)| is_rate(b));
        let text = |factors: Factors| term_form(&Term { coefficient: Rational::ONE, factors }, &factor_order).plain();
        (class(&t.factors), text(rates), text(statics))
    });
    Form::sum(terms.iter().map(|t| term_form(t, &factor_order)).collect())
}

/// Grouped over the joint rates and factored (see the module docs).
fn grouped(terms: &[Term]) -> Form {
    // Group terms by their class and static part: key → (static factors, rate terms).
    let mut by_static: BTreeMap<(u8, Key), (Factors, Vec<Term>)> = BTreeMap::new();
    for t in terms {
        let (rates, statics): (Factors, Factors) = t.factors.iter().cloned().partition(|(b, _)| is_rate(b));
        let key = (class(&rates), Term { coefficient: Rational::ONE, factors: statics.clone() }.key());
        let entry = by_static.entry(key).or_insert_with(|| (statics, Vec::new()));
        entry.1.push(Term { coefficient: t.coefficient.clone(), factors: rates });
    }
    // Merge groups with the same rate sum — and for gravity the same sin/cos, as Craig
    // keeps (m₁ + m₂) l₁ g c₁ + m₂ l₂ g c₁₂ apart: (rate class, rate text, sin/cos key) →
    // (rate terms, static terms).
    let mut merged: BTreeMap<(u8, usize, String, Key), RatesAndStatics> = BTreeMap::new();
    for (_, (statics, rates)) in by_static {
        let (k, mut rates) = primitive(rates);
        rates.sort_by_cached_key(|t| rate_class(std::slice::from_ref(t)));
        let (class, joint, text) = rate_class(&rates);
        let trig = if class < 2 {
            Key::new()
        } else {
            Term { coefficient: Rational::ONE, factors: statics.iter().filter(|(b, _)| is_trig(b)).cloned().collect() }
                .key()
        };
        let entry = merged.entry((class, joint, text, trig)).or_insert_with(|| (rates, Vec::new()));
        entry.1.push(Term { coefficient: k, factors: statics });
    }
    let groups: Vec<Form> = merged
        .into_values()
        .map(|(rates, statics)| {
            let rate_form = Form::sum(rates.iter().map(|t| term_form(t, &factor_order)).collect());
            attach(deep_merge(factor(&statics, &factor_order)), rate_form)
        })
        .collect();
    Form::sum(groups)
}

/// [`merge_shared_sums`] at every level of a form.
fn deep_merge(f: Form) -> Form {
    let f = match f {
        Form::Sum(ts) => Form::Sum(ts.into_iter().map(deep_merge).collect()),
        Form::Product(fs) => Form::Product(fs.into_iter().map(deep_merge).collect()),
        Form::Neg(x) => Form::Neg(Box::new(deep_merge(*x))),
        other => other,
    };
    merge_shared_sums(f)
}

/// static × rates: the sign in front (−m₂ l₁ l₂ s₂ θ̇₂²), numbers first, rates last.
fn attach(statics: Form, rates: Form) -> Form {
    let unpack = |f: Form| -> (bool, Vec<Form>) {
        match f {
            Form::Neg(inner) => match *inner {
                Form::Product(fs) => (true, fs),
                other => (true, vec![other]),
            },
            Form::Product(fs) => (false, fs),
            other => (false, vec![other]),
        }
    };
    let ((neg_s, fs), (neg_r, fr)) = (unpack(statics), unpack(rates));
    let is_number = |f: &Form| matches!(f, Form::Num(_) | Form::Decimal(_));
    let mut factors: Vec<Form> = fs.iter().chain(&fr).filter(|f| is_number(f)).cloned().collect();
    factors.extend(fs.into_iter().chain(fr).filter(|f| !is_number(f)));
    let product = Form::product(factors);
    if neg_s == neg_r { product } else { product.negate() }
}

/// A sum whose terms share a parenthesized factor S: A·S + B·S → (A + B)·S, repeatedly.
pub fn merge_shared_sums(f: Form) -> Form {
    let Form::Sum(terms) = f else { return f };
    // Each pass compares every factor with every term's.
    if !budget::charge((terms.len() * terms.len()) as u64) {
        return Form::Sum(terms);
    }
    let factors_of = |t: &Form| -> (bool, Vec<Form>) {
        match t {
            Form::Neg(inner) => match &**inner {
                Form::Product(fs) => (true, fs.clone()),
                other => (true, vec![other.clone()]),
            },
            Form::Product(fs) => (false, fs.clone()),
            other => (false, vec![other.clone()]),
        }
    };
    let split: Vec<(bool, Vec<Form>)> = terms.iter().map(factors_of).collect();
    // The first sum factor that two or more terms share.
    let shared = split
        .iter()
        .flat_map(|(_, fs)| fs.iter().filter(|f| matches!(f, Form::Sum(_))))
        .find(|candidate| split.iter().filter(|(_, fs)| fs.contains(candidate)).count() >= 2);
    let Some(shared) = shared.cloned() else { return Form::Sum(terms) };
    let mut inner = Vec::new();
    let mut rest = Vec::new();
    let mut position = None;
    for (k, (negative, mut fs)) in split.into_iter().enumerate() {
        if let Some(at) = fs.iter().position(|f| *f == shared) {
            fs.remove(at);
            position.get_or_insert(k);
            let term = Form::product(fs);
            inner.push(if negative { term.negate() } else { term });
        } else {
            let term = Form::product(fs);
            rest.push((k, if negative { term.negate() } else { term }));
        }
    }
    let combined = Form::product(vec![merge_shared_sums(Form::sum(inner)), shared]);
    let at = position.unwrap_or(0);
    let mut out: Vec<Form> = rest.iter().filter(|(k, _)| *k < at).map(|(_, t)| t.clone()).collect();
    out.push(combined);
    out.extend(rest.into_iter().filter(|(k, _)| *k > at).map(|(_, t)| t));
    merge_shared_sums(Form::sum(out))
}
