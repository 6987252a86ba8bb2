//! Printers: an expression becomes a [`Form`] (a tree laid out for people: terms sorted,
//! signs and fractions pulled out), and a `Form` prints as plain ASCII (SPEC §4, parses
//! back to the same expression), Unicode (θ̇₁, c₁₂, superscript powers) or LaTeX
//! (`\dot{\theta}_{1}`, `c_{12}`). Closed forms in textbook layout are `Form`s too.

mod decimal;
mod identifier;
mod latex;
mod plain;
mod unicode;

pub use decimal::Numbers;
pub use identifier::{Language, comment, identifier, parameter_identifiers};

use super::expr::{FxMap, Node};
use super::{Expr, Func, Rational, Symbol, budget};
use crate::dynamics::JointKind;

/// An expression laid out for printing. Unlike `Expr` it is not canonical: a textbook
/// form such as m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂) keeps its factored sum.
#[derive(Clone, Debug, PartialEq)]
pub enum Form {
    /// A non-negative number (negatives are `Neg`).
    Num(Rational),
    /// A symbol: qᵢ, q̇ᵢ, q̈ᵢ or a parameter (mᵢ, lᵢ, g, …).
    Sym(Symbol),
    /// π.
    Pi,
    /// f(x): sin, cos, √, ….
    Call(Func, Box<Form>),
    /// Terms; a `Neg` term prints as `− …`.
    Sum(Vec<Form>),
    /// Factors; a negative power prints in the denominator.
    Product(Vec<Form>),
    /// xᵏ, k an integer.
    Power(Box<Form>, i64),
    /// −x.
    Neg(Box<Form>),
    /// A non-negative number written as a decimal, e.g. `2.23`: exact, or rounded for
    /// people ([`Numbers`]).
    Decimal(String),
    /// No value (a division by zero), or what is left once the layout budget runs out.
    Undefined,
}

impl Form {
    /// The product of `factors`, 1s dropped: 1 for none, the factor itself for one.
    pub fn product(mut factors: Vec<Form>) -> Form {
        factors.retain(|f| *f != Form::Num(Rational::ONE));
        match factors.len() {
            0 => Form::Num(Rational::ONE),
            1 => factors.pop().unwrap_or(Form::Num(Rational::ONE)),
            _ => Form::Product(factors),
        }
    }

    /// The sum of `terms`: 0 for none, the term itself for one.
    pub fn sum(mut terms: Vec<Form>) -> Form {
        match terms.len() {
            0 => Form::Num(Rational::ZERO),
            1 => terms.pop().unwrap_or(Form::Num(Rational::ZERO)),
            _ => Form::Sum(terms),
        }
    }

    /// −self, folding a double negation.
    pub fn negate(self) -> Form {
        match self {
            Form::Neg(inner) => *inner,
            Form::Num(r) if r.is_zero() => Form::Num(r),
            other => Form::Neg(Box::new(other)),
        }
    }

    /// k·m as a term: the coefficient's sign outside, its magnitude as the first factor.
    pub fn scaled(k: &Rational, m: Form) -> Form {
        let mut factors = vec![Form::Num(k.abs())];
        match m {
            Form::Product(fs) => factors.extend(fs),
            Form::Num(r) if r.is_one() => {}
            other => factors.push(other),
        }
        let term = Form::product(factors);
        if k.is_negative() { term.negate() } else { term }
    }

    /// The same form with its numbers written as `numbers` says (see [`Numbers`]), and
    /// whether any of them was rounded.
    pub fn with_numbers(self, numbers: Numbers) -> (Form, bool) {
        let mut rounded = false;
        let form = self.numbers_in(numbers, &mut rounded);
        (form, rounded)
    }

    fn numbers_in(self, numbers: Numbers, rounded: &mut bool) -> Form {
        let mut map = |fs: Vec<Form>| fs.into_iter().map(|f| f.numbers_in(numbers, rounded)).collect();
        match self {
            Form::Num(r) => numbers.write(&r, rounded),
            Form::Sum(ts) => Form::Sum(map(ts)),
            Form::Product(fs) => Form::Product(map(fs)),
            Form::Power(b, n) => Form::Power(Box::new(b.numbers_in(numbers, rounded)), n),
            Form::Neg(x) => Form::Neg(Box::new(x.numbers_in(numbers, rounded))),
            Form::Call(f, x) => Form::Call(f, Box::new(x.numbers_in(numbers, rounded))),
            other => other,
        }
    }

    /// The same value with every top-level term wider than `max` (as `width` measures it)
    /// multiplied out over its widest bracketed sum, k (a + b) → k a + k b, until each term
    /// fits or has no sum left to open: a printer may then break between terms only.
    pub fn fit(self, max: f64, width: &dyn Fn(&Form) -> f64) -> Form {
        let terms = match self {
            Form::Sum(ts) => ts,
            other => vec![other],
        };
        let mut out = Vec::with_capacity(terms.len());
        for t in terms {
            if width(&t) <= max {
                out.push(t);
                continue;
            }
            match t.clone().distributed(width) {
                Some(parts) => out.extend(parts.into_iter().map(|p| p.fit(max, width)).flat_map(Form::into_terms)),
                None => out.push(t),
            }
        }
        Form::sum(out)
    }

    fn into_terms(self) -> Vec<Form> {
        match self {
            Form::Sum(ts) => ts,
            other => vec![other],
        }
    }

    /// A term k·(a + b + …) as k a + k b + … (the widest sum factor opened; a sign kept), or
    /// `None` when it has no sum factor.
    fn distributed(self, width: &dyn Fn(&Form) -> f64) -> Option<Vec<Form>> {
        match self {
            Form::Neg(inner) => inner.distributed(width).map(|ts| ts.into_iter().map(Form::negate).collect()),
            Form::Sum(ts) => Some(ts),
            Form::Product(fs) => {
                let (k, _) = fs
                    .iter()
                    .enumerate()
                    .filter(|(_, f)| matches!(f, Form::Sum(_)))
                    .map(|(k, f)| (k, width(f)))
                    .max_by(|a, b| a.1.total_cmp(&b.1))?;
                let mut rest = fs;
                let Form::Sum(terms) = rest.remove(k) else { return None };
                Some(
                    terms
                        .into_iter()
                        .map(|t| {
                            let (negative, t) = match t {
                                Form::Neg(inner) => (true, *inner),
                                t => (false, t),
                            };
                            let mut factors = rest.clone();
                            match t {
                                Form::Product(more) => factors.splice(k..k, more).for_each(drop),
                                t => factors.insert(k.min(factors.len()), t),
                            }
                            let term = Form::product(merge_powers(merge_numbers(factors)));
                            if negative { term.negate() } else { term }
                        })
                        .collect(),
                )
            }
            _ => None,
        }
    }

    /// As plain ASCII text.
    pub fn plain(&self) -> String {
        plain::print(self)
    }

    /// As Unicode, qᵢ written θᵢ or dᵢ by joint i's kind.
    pub fn unicode(&self, joints: &[JointKind]) -> String {
        unicode::print(self, joints)
    }

    /// As LaTeX math, qᵢ written θᵢ or dᵢ by joint i's kind.
    pub fn latex(&self, joints: &[JointKind]) -> String {
        latex::print(self, joints)
    }
}

/// A product's numbers multiplied into one leading coefficient, and its decimals (already
/// written for people) right after it: `0.0012 s₂₃ s₄ θ̈₂`, never `s₂₃ s₄ 0.0012 θ̈₂`.
fn merge_numbers(factors: Vec<Form>) -> Vec<Form> {
    let (numbers, rest): (Vec<Form>, Vec<Form>) =
        factors.into_iter().partition(|f| matches!(f, Form::Num(_) | Form::Decimal(_)));
    let (decimals, numbers): (Vec<Form>, Vec<Form>) = numbers.into_iter().partition(|f| matches!(f, Form::Decimal(_)));
    let product = numbers.iter().fold(Rational::ONE, |acc, f| match f {
        Form::Num(r) => &acc * r,
        _ => acc,
    });
    std::iter::once(Form::Num(product)).chain(decimals).chain(rest).collect()
}

/// Equal factors of a product as one power, where the first stands: c₂ s₂ c₂ → c₂² s₂.
fn merge_powers(factors: Vec<Form>) -> Vec<Form> {
    let mut out: Vec<(Form, i64)> = Vec::with_capacity(factors.len());
    for f in factors {
        let (base, n) = match f {
            Form::Power(b, n) => (*b, n),
            f => (f, 1),
        };
        let numeric = matches!(base, Form::Num(_) | Form::Decimal(_));
        match out.iter_mut().find(|(b, _)| !numeric && *b == base) {
            Some(slot) => slot.1 += n,
            None => out.push((base, n)),
        }
    }
    out.into_iter()
        .filter(|(_, n)| *n != 0)
        .map(|(b, n)| if n == 1 { b } else { Form::Power(Box::new(b), n) })
        .collect()
}

/// Writes a sum in print order: `minus` before a negative first term, ` minus ` or ` + `
/// between terms. `term` writes a term; `negated` writes what follows a minus sign.
pub(crate) fn write_sum(
    out: &mut String,
    terms: &[Form],
    minus: &str,
    term: &dyn Fn(&mut String, &Form),
    negated: &dyn Fn(&mut String, &Form),
) {
    for (k, t) in print_order(terms).into_iter().enumerate() {
        match (k, t) {
            (0, Form::Neg(inner)) => {
                out.push_str(minus);
                negated(out, inner);
            }
            (0, t) => term(out, t),
            (_, Form::Neg(inner)) => {
                out.push_str(&format!(" {minus} "));
                negated(out, inner);
            }
            (_, t) => {
                out.push_str(" + ");
                term(out, t);
            }
        }
    }
}

/// A sum's terms in print order: the first term that is not negative leads (a − b, not −b + a).
pub(crate) fn print_order(terms: &[Form]) -> Vec<&Form> {
    let lead = terms.iter().position(|t| !matches!(t, Form::Neg(_))).unwrap_or(0);
    std::iter::once(&terms[lead]).chain(terms.iter().enumerate().filter(|(k, _)| *k != lead).map(|(_, t)| t)).collect()
}

/// The layout of a canonical expression: terms and factors in a stable order for people
/// (accelerations, then velocities, then the rest; by name within each).
///
/// A `Form` is a tree, so a deeply shared graph lays out to something large: each node laid
/// out draws on the [`budget`](crate::symbolic::budget) (once it runs out the rest is
/// `Undefined`); the sort keys are computed once per shared node.
pub fn form(e: &Expr) -> Form {
    Layout::default().form(e)
}

/// The longest sort key kept, in bytes.
const MAX_KEY: usize = 240;

/// Sort keys already computed, by node id.
#[derive(Default)]
struct Layout {
    keys: FxMap<u64, std::rc::Rc<str>>,
}

impl Layout {
    fn form(&mut self, e: &Expr) -> Form {
        // A laid-out node is memory until it is printed: eight units.
        if !budget::charge(8) {
            return Form::Undefined;
        }
        match e.node() {
            Node::Num(r) if r.is_negative() => Form::Num(-r).negate(),
            Node::Num(r) => Form::Num(r.clone()),
            Node::Sym(s) => Form::Sym(s.clone()),
            Node::Pi => Form::Pi,
            Node::Undefined => Form::Undefined,
            Node::Func(f, arg) => Form::Call(*f, Box::new(self.form(arg))),
            Node::Mul(factors) => {
                let mut fs: Vec<(Form, std::rc::Rc<str>)> = factors
                    .iter()
                    .map(|(b, e)| {
                        let base = self.form(b);
                        let key = self.sort_key(b);
                        (if *e == 1 { base } else { Form::Power(Box::new(base), *e) }, key)
                    })
                    .collect();
                fs.sort_by(|a, b| a.1.cmp(&b.1));
                Form::product(fs.into_iter().map(|(f, _)| f).collect())
            }
            Node::Add(c, terms) => {
                let mut ts: Vec<(Form, std::rc::Rc<str>)> =
                    terms.iter().map(|(m, k)| (Form::scaled(k, self.form(m)), self.sort_key(m))).collect();
                ts.sort_by(|a, b| a.1.cmp(&b.1));
                let mut out: Vec<Form> = ts.into_iter().map(|(f, _)| f).collect();
                if !c.is_zero() {
                    out.push(Form::scaled(c, Form::Num(Rational::ONE)));
                }
                Form::sum(out)
            }
        }
    }

    /// Orders factors and terms: q̈ before q̇ before q before parameters before functions.
    fn sort_key(&mut self, e: &Expr) -> std::rc::Rc<str> {
        if let Some(key) = self.keys.get(&e.id()) {
            return key.clone();
        }
        let rank = |s: &Symbol| match s {
            Symbol::Qdd(i) => format!("0{i:03}"),
            Symbol::Qd(i) => format!("1{i:03}"),
            Symbol::Q(i) => format!("2{i:03}"),
            Symbol::Param(p) => format!("3{p}"),
        };
        let key = match e.node() {
            Node::Sym(s) => rank(s),
            Node::Pi => "4pi".into(),
            Node::Func(f, arg) => format!("5{}{}", f.name(), self.sort_key(arg)),
            Node::Mul(factors) => {
                let mut keys: Vec<String> = factors.iter().map(|(b, e)| format!("{}^{e}", self.sort_key(b))).collect();
                keys.sort();
                keys.join("*")
            }
            Node::Add(..) => {
                let laid_out = self.form(e);
                format!("6{}", plain::print(&laid_out))
            }
            Node::Num(r) => format!("7{r}"),
            Node::Undefined => "8".into(),
        };
        // A key is text as long as the subtree: each byte is work; what is kept is its start
        // (enough to order what people compare, and memory stays linear in the graph).
        budget::charge(key.len() as u64 / 16);
        let mut key = key;
        if key.len() > MAX_KEY {
            let mut end = MAX_KEY;
            while !key.is_char_boundary(end) {
                end -= 1;
            }
            key.truncate(end);
        }
        let key: std::rc::Rc<str> = key.into();
        self.keys.insert(e.id(), key.clone());
        key
    }
}

impl std::fmt::Display for Expr {
    /// The plain syntax of SPEC §4.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&plain::print(&form(self)))
    }
}

impl Expr {
    /// Unicode, as on the board: θ̇₁, c₁₂ (Craig's abbreviations), m₂ l₁², π.
    pub fn unicode(&self, joints: &[JointKind]) -> String {
        form(self).unicode(joints)
    }

    /// LaTeX (math mode): `\dot{\theta}_{1}`, `c_{12}`, `\frac{…}{…}`.
    pub fn latex(&self, joints: &[JointKind]) -> String {
        form(self).latex(joints)
    }
}

/// Craig's abbreviation for sin or cos of a sum of joint angles: `Some("12")` for q1 + q2.
pub(crate) fn abbreviation(func: Func, arg: &Form, joints: &[JointKind]) -> Option<String> {
    if func == Func::Sqrt {
        return None;
    }
    let angle = |f: &Form| match f {
        Form::Sym(Symbol::Q(i)) if joints.get(i - 1) != Some(&JointKind::Prismatic) && *i < 10 => Some(i.to_string()),
        _ => None,
    };
    match arg {
        Form::Sum(terms) => terms.iter().map(angle).collect::<Option<Vec<_>>>().map(|v| v.concat()),
        other => angle(other),
    }
}

/// Splits a parameter name into its base letter and the rest, for subscripts: l1 → (l, 1), lc1 → (l, c1).
pub(crate) fn split_name(name: &str) -> (&str, &str) {
    let first = name.chars().next().map_or(0, char::len_utf8);
    let (base, rest) = name.split_at(first);
    if rest.is_empty() || !rest.chars().any(|c| c.is_ascii_digit()) { (name, "") } else { (base, rest) }
}
