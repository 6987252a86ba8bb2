//! Printers: an expression becomes a [`Form`] (a tree laid out for people: terms sorted,
//! signs and fractions pulled out), and a `Form` prints as plain ASCII (SPEC §4, parses
//! back to the same expression), Unicode (θ̇₁, c₁₂, superscript powers) or LaTeX
//! (`\dot{\theta}_{1}`, `c_{12}`). Closed forms in textbook layout are `Form`s too.

mod code;
mod latex;
mod plain;
mod unicode;

pub use code::{Language, code};

use super::expr::Node;
use super::{Expr, Func, Rational, Symbol};
use crate::dynamics::JointKind;

/// An expression laid out for printing. Unlike `Expr` it is not canonical: a textbook
/// form such as m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂) keeps its factored sum.
#[derive(Clone, Debug, PartialEq)]
pub enum Form {
    /// A non-negative number (negatives are `Neg`).
    Num(Rational),
    Sym(Symbol),
    Pi,
    Call(Func, Box<Form>),
    /// Terms; a `Neg` term prints as `− …`.
    Sum(Vec<Form>),
    /// Factors; a negative power prints in the denominator.
    Product(Vec<Form>),
    Power(Box<Form>, i64),
    Neg(Box<Form>),
    Undefined,
}

impl Form {
    pub fn product(mut factors: Vec<Form>) -> Form {
        factors.retain(|f| *f != Form::Num(Rational::ONE));
        match factors.len() {
            0 => Form::Num(Rational::ONE),
            1 => factors.pop().unwrap_or(Form::Num(Rational::ONE)),
            _ => Form::Product(factors),
        }
    }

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
    pub fn scaled(k: Rational, m: Form) -> Form {
        let magnitude = if k.is_negative() { k.checked_neg().unwrap_or(k) } else { k };
        let mut factors = vec![Form::Num(magnitude)];
        match m {
            Form::Product(fs) => factors.extend(fs),
            Form::Num(r) if r.is_one() => {}
            other => factors.push(other),
        }
        let term = Form::product(factors);
        if k.is_negative() { term.negate() } else { term }
    }

    pub fn plain(&self) -> String {
        plain::print(self)
    }

    pub fn unicode(&self, joints: &[JointKind]) -> String {
        unicode::print(self, joints)
    }

    pub fn latex(&self, joints: &[JointKind]) -> String {
        latex::print(self, joints)
    }
}

/// The layout of a canonical expression: terms and factors in a stable order for people
/// (accelerations, then velocities, then the rest; by name within each).
pub fn form(e: &Expr) -> Form {
    match e.node() {
        Node::Num(r) if r.is_negative() => Form::Num(r.checked_neg().unwrap_or(*r)).negate(),
        Node::Num(r) => Form::Num(*r),
        Node::Sym(s) => Form::Sym(s.clone()),
        Node::Pi => Form::Pi,
        Node::Undefined => Form::Undefined,
        Node::Func(f, arg) => Form::Call(*f, Box::new(form(arg))),
        Node::Mul(factors) => {
            let mut fs: Vec<(Form, String)> = factors
                .iter()
                .map(|(b, e)| {
                    let base = form(b);
                    let key = sort_key(b);
                    (if *e == 1 { base } else { Form::Power(Box::new(base), *e) }, key)
                })
                .collect();
            fs.sort_by(|a, b| a.1.cmp(&b.1));
            Form::product(fs.into_iter().map(|(f, _)| f).collect())
        }
        Node::Add(c, terms) => {
            let mut ts: Vec<(Form, String)> = terms.iter().map(|(m, k)| (Form::scaled(*k, form(m)), sort_key(m))).collect();
            ts.sort_by(|a, b| a.1.cmp(&b.1));
            let mut out: Vec<Form> = ts.into_iter().map(|(f, _)| f).collect();
            if !c.is_zero() {
                out.push(Form::scaled(*c, Form::Num(Rational::ONE)));
            }
            Form::sum(out)
        }
    }
}

/// Orders factors and terms: q̈ before q̇ before q before parameters before functions.
fn sort_key(e: &Expr) -> String {
    let rank = |s: &Symbol| match s {
        Symbol::Qdd(i) => format!("0{i:03}"),
        Symbol::Qd(i) => format!("1{i:03}"),
        Symbol::Q(i) => format!("2{i:03}"),
        Symbol::Param(p) => format!("3{p}"),
    };
    match e.node() {
        Node::Sym(s) => rank(s),
        Node::Pi => "4pi".into(),
        Node::Func(f, arg) => format!("5{}{}", f.name(), sort_key(arg)),
        Node::Mul(factors) => {
            let mut keys: Vec<String> = factors.iter().map(|(b, e)| format!("{}^{e}", sort_key(b))).collect();
            keys.sort();
            keys.join("*")
        }
        Node::Add(..) => format!("6{}", plain::print(&form(e))),
        Node::Num(r) => format!("7{r}"),
        Node::Undefined => "8".into(),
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
