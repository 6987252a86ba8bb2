//! Canonical arithmetic: sums merge like terms, products expand, powers of sums expand,
//! and the reductions sin²x → 1 − cos²x and (√x)² → x keep monomials canonical.

use super::expr::{FxMap, Node};
use super::{Expr, Func, Rational, budget, trig};
use std::borrow::Cow;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// A sum's parts: constant and (monomial, coefficient) terms sorted by monomial id.
fn parts(e: &Expr) -> (Rational, Cow<'_, [(Expr, Rational)]>) {
    match e.node() {
        Node::Num(r) => (r.clone(), Cow::Borrowed(&[])),
        Node::Add(c, terms) => (c.clone(), Cow::Borrowed(terms)),
        _ => (Rational::ZERO, Cow::Owned(vec![(e.clone(), Rational::ONE)])),
    }
}

/// Builds a sum from its canonical parts (terms sorted, no zero coefficient).
fn from_parts(constant: Rational, terms: Vec<(Expr, Rational)>) -> Expr {
    match terms.len() {
        0 => Expr::num(constant),
        1 if constant.is_zero() && terms[0].1.is_one() => terms[0].0.clone(),
        _ => Expr::from_node(Node::Add(constant, terms)),
    }
}

/// Accumulates terms, then emits the canonical sum.
#[derive(Default)]
struct SumBuilder {
    constant: Option<Rational>,
    terms: FxMap<Expr, Rational>,
    undefined: bool,
}

impl SumBuilder {
    fn add_constant(&mut self, c: &Rational) {
        self.constant = Some(self.constant.as_ref().map_or_else(|| c.clone(), |current| current + c));
    }

    fn add_term(&mut self, monomial: Expr, k: &Rational) {
        let slot = self.terms.entry(monomial).or_insert(Rational::ZERO);
        *slot = &*slot + k;
    }

    /// Adds `k · e` for any expression e.
    fn add_scaled(&mut self, e: &Expr, k: &Rational) {
        if e.is_undefined() {
            self.undefined = true;
            return;
        }
        let (c, terms) = parts(e);
        self.add_constant(&(&c * k));
        for (m, coefficient) in terms.iter() {
            self.add_term(m.clone(), &(coefficient * k));
        }
    }

    fn build(self) -> Expr {
        if self.undefined {
            return Expr::undefined();
        }
        let mut terms: Vec<(Expr, Rational)> = self.terms.into_iter().filter(|(_, k)| !k.is_zero()).collect();
        terms.sort_unstable_by_key(|(m, _)| m.id());
        from_parts(self.constant.unwrap_or(Rational::ZERO), terms)
    }
}

/// a + b.
pub fn add(a: &Expr, b: &Expr) -> Expr {
    if a.is_undefined() || b.is_undefined() {
        return Expr::undefined();
    }
    if a.is_zero() {
        return b.clone();
    }
    if b.is_zero() {
        return a.clone();
    }
    let ((ca, ta), (cb, tb)) = (parts(a), parts(b));
    if !budget::charge((ta.len() + tb.len()) as u64) {
        return Expr::undefined();
    }
    let constant = &ca + &cb;
    let mut terms = Vec::with_capacity(ta.len() + tb.len());
    let (mut i, mut j) = (0, 0);
    while i < ta.len() || j < tb.len() {
        let take_a = j >= tb.len() || (i < ta.len() && ta[i].0.id() < tb[j].0.id());
        let take_b = i >= ta.len() || (j < tb.len() && tb[j].0.id() < ta[i].0.id());
        if take_a {
            terms.push(ta[i].clone());
            i += 1;
        } else if take_b {
            terms.push(tb[j].clone());
            j += 1;
        } else {
            let k = &ta[i].1 + &tb[j].1;
            if !k.is_zero() {
                terms.push((ta[i].0.clone(), k));
            }
            i += 1;
            j += 1;
        }
    }
    from_parts(constant, terms)
}

/// k · e for a rational k.
pub fn scale(e: &Expr, k: &Rational) -> Expr {
    if k.is_zero() && !e.is_undefined() {
        return Expr::zero();
    }
    if k.is_one() {
        return e.clone();
    }
    match e.node() {
        Node::Undefined => e.clone(),
        Node::Num(r) => Expr::num(r * k),
        Node::Add(c, terms) => {
            if !budget::charge(terms.len() as u64) {
                return Expr::undefined();
            }
            let scaled = terms.iter().map(|(m, coefficient)| (m.clone(), coefficient * k)).collect();
            from_parts(c * k, scaled)
        }
        _ => from_parts(Rational::ZERO, vec![(e.clone(), k.clone())]),
    }
}

/// A monomial's factors: (base, exponent) sorted by base id.
fn factors(m: &Expr) -> Cow<'_, [(Expr, i64)]> {
    match m.node() {
        Node::Mul(fs) => Cow::Borrowed(fs),
        _ => Cow::Owned(vec![(m.clone(), 1)]),
    }
}

/// Builds a monomial from merged factors, applying sin²x → 1 − cos²x, (√x)² → x and
/// expanding positive powers of sums. The result may be a sum.
fn monomial(merged: Vec<(Expr, i64)>) -> Expr {
    let mut kept = Vec::with_capacity(merged.len());
    let mut extras: Vec<Expr> = Vec::new();
    for (base, e) in merged {
        match base.node() {
            Node::Func(Func::Sin, x) if e >= 2 => {
                if e % 2 == 1 {
                    kept.push((base.clone(), 1));
                }
                let cos2 = pow(&trig::cos(x), 2);
                extras.push(pow(&add(&Expr::one(), &scale(&cos2, &Rational::MINUS_ONE)), e / 2));
            }
            Node::Func(Func::Sqrt, x) if e.abs() >= 2 => {
                if e % 2 != 0 {
                    kept.push((base.clone(), e.signum()));
                }
                extras.push(pow(x, e / 2));
            }
            Node::Add(..) if e > 0 => extras.push(pow(&base, e)),
            _ => kept.push((base, e)),
        }
    }
    let core = match kept.len() {
        0 => Expr::one(),
        1 if kept[0].1 == 1 => kept.pop().map_or_else(Expr::one, |(b, _)| b),
        _ => Expr::from_node(Node::Mul(kept)),
    };
    extras.iter().fold(core, |acc, x| mul(&acc, x))
}

/// The product of two monomials (non-numeric, non-sum expressions).
fn monomial_mul(a: &Expr, b: &Expr) -> Expr {
    if budget::exhausted() {
        return Expr::undefined();
    }
    let (fa, fb) = (factors(a), factors(b));
    if !budget::charge((fa.len() + fb.len()) as u64) {
        return Expr::undefined();
    }
    let mut merged = Vec::with_capacity(fa.len() + fb.len());
    let (mut i, mut j) = (0, 0);
    while i < fa.len() || j < fb.len() {
        let take_a = j >= fb.len() || (i < fa.len() && fa[i].0.id() < fb[j].0.id());
        let take_b = i >= fa.len() || (j < fb.len() && fb[j].0.id() < fa[i].0.id());
        if take_a {
            merged.push(fa[i].clone());
            i += 1;
        } else if take_b {
            merged.push(fb[j].clone());
            j += 1;
        } else {
            // An exponent beyond i64 is an overflow like any other: `Undefined` (and so is
            // i64::MIN, which cannot be negated: every exponent has a reciprocal).
            let Some(e) = fa[i].1.checked_add(fb[j].1).filter(|e| *e != i64::MIN) else { return Expr::undefined() };
            if e != 0 {
                merged.push((fa[i].0.clone(), e));
            }
            i += 1;
            j += 1;
        }
    }
    let needs_reduction = merged.iter().any(|(b, e)| match b.node() {
        Node::Func(Func::Sin, _) => *e >= 2,
        Node::Func(Func::Sqrt, _) => e.abs() >= 2,
        Node::Add(..) => *e > 0,
        _ => false,
    });
    if !needs_reduction {
        return match merged.len() {
            0 => Expr::one(),
            1 if merged[0].1 == 1 => merged[0].0.clone(),
            _ => Expr::from_node(Node::Mul(merged)),
        };
    }
    monomial(merged)
}

/// a · b, expanded.
pub fn mul(a: &Expr, b: &Expr) -> Expr {
    if a.is_undefined() || b.is_undefined() || budget::exhausted() {
        return Expr::undefined();
    }
    if let Some(k) = a.as_num() {
        return scale(b, k);
    }
    if let Some(k) = b.as_num() {
        return scale(a, k);
    }
    let ((ca, ta), (cb, tb)) = (parts(a), parts(b));
    if ca.is_zero() && cb.is_zero() && ta.len() == 1 && tb.len() == 1 {
        return scale(&monomial_mul(&ta[0].0, &tb[0].0), &(&ta[0].1 * &tb[0].1));
    }
    // Every product of a term of a by a term of b, and each term alone.
    if !budget::charge(((ta.len() + 1) * (tb.len() + 1)) as u64) {
        return Expr::undefined();
    }
    let mut sum = SumBuilder::default();
    sum.add_constant(&(&ca * &cb));
    for (m, k) in tb.iter() {
        sum.add_scaled(m, &(k * &ca));
    }
    for (m, k) in ta.iter() {
        // A stopped run ends here, not after |a|·|b| products that each return Undefined.
        if budget::exhausted() {
            return Expr::undefined();
        }
        sum.add_scaled(m, &(k * &cb));
        for (n, l) in tb.iter() {
            sum.add_scaled(&monomial_mul(m, n), &(k * l));
        }
    }
    sum.build()
}

/// aⁿ for an integer n (a negative power of a sum stays a factor, the sum made monic).
pub fn pow(a: &Expr, n: i64) -> Expr {
    if budget::exhausted() {
        return Expr::undefined();
    }
    match (n, a.node()) {
        (_, Node::Undefined) | (i64::MIN, _) => Expr::undefined(),
        (0, _) => Expr::one(),
        (1, _) => a.clone(),
        (_, Node::Num(r)) => r.checked_pow(n).map_or_else(Expr::undefined, Expr::num),
        (_, Node::Add(c, terms)) if c.is_zero() && terms.len() == 1 => {
            let (m, k) = &terms[0];
            k.checked_pow(n).map_or_else(Expr::undefined, |kn| scale(&pow(m, n), &kn))
        }
        (_, Node::Add(..)) if n > 0 => {
            let mut result = Expr::one();
            let mut square = a.clone();
            let mut e = n;
            while e > 0 {
                if e & 1 == 1 {
                    result = mul(&result, &square);
                }
                e >>= 1;
                if e > 0 {
                    square = mul(&square, &square);
                }
            }
            result
        }
        (_, Node::Add(_, terms)) => {
            // (k·s)ⁿ = kⁿ·sⁿ with s monic in its first term, so each sum has one spelling.
            let lead = &terms[0].1;
            let monic = scale(a, &lead.checked_recip().unwrap_or(Rational::ONE));
            lead.checked_pow(n)
                .map_or_else(Expr::undefined, |kn| scale(&Expr::from_node(Node::Mul(vec![(monic, n)])), &kn))
        }
        _ => {
            let merged: Option<Vec<(Expr, i64)>> = factors(a)
                .iter()
                .map(|(b, e)| Some((b.clone(), e.checked_mul(n).filter(|e| *e != i64::MIN)?)))
                .collect();
            merged.map_or_else(Expr::undefined, monomial)
        }
    }
}

/// a / b (a division by zero is `Undefined`).
pub fn div(a: &Expr, b: &Expr) -> Expr {
    if b.is_zero() {
        return Expr::undefined();
    }
    mul(a, &pow(b, -1))
}

impl Expr {
    /// selfⁿ, expanded.
    pub fn powi(&self, n: i64) -> Expr {
        pow(self, n)
    }

    /// sin(self), canonical (angle sums expanded, exact at multiples of π/6, π/4).
    pub fn sin(&self) -> Expr {
        trig::sin(self)
    }

    /// cos(self), canonical.
    pub fn cos(&self) -> Expr {
        trig::cos(self)
    }

    /// √x: exact for a rational square, `Undefined` for a negative number.
    pub fn sqrt(&self) -> Expr {
        match self.as_num() {
            Some(r) if r.is_negative() => Expr::undefined(),
            Some(r) => r.sqrt().map_or_else(|| Expr::from_node(Node::Func(Func::Sqrt, self.clone())), Expr::num),
            None if self.is_undefined() => self.clone(),
            None => Expr::from_node(Node::Func(Func::Sqrt, self.clone())),
        }
    }
}

impl Add for Expr {
    type Output = Expr;
    fn add(self, o: Expr) -> Expr {
        add(&self, &o)
    }
}

impl Sub for Expr {
    type Output = Expr;
    fn sub(self, o: Expr) -> Expr {
        add(&self, &scale(&o, &Rational::MINUS_ONE))
    }
}

impl Mul for Expr {
    type Output = Expr;
    fn mul(self, o: Expr) -> Expr {
        mul(&self, &o)
    }
}

impl Div for Expr {
    type Output = Expr;
    fn div(self, o: Expr) -> Expr {
        div(&self, &o)
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        scale(&self, &Rational::MINUS_ONE)
    }
}

impl AddAssign for Expr {
    fn add_assign(&mut self, o: Expr) {
        *self = add(self, &o);
    }
}

impl SubAssign for Expr {
    fn sub_assign(&mut self, o: Expr) {
        *self = add(self, &scale(&o, &Rational::MINUS_ONE));
    }
}

impl MulAssign for Expr {
    fn mul_assign(&mut self, o: Expr) {
        *self = mul(self, &o);
    }
}
