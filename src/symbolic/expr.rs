//! The expression tree: numbers, π, symbols, sums, products, integer powers, sin, cos, sqrt.
//!
//! `Expr` is a cheap-to-clone handle (`Rc`) on an immutable node. Constructors fold
//! what is certain (number ∘ number, `0 + x`, `1·x`, `0·x`); the canonical form that
//! decides equality of polynomials is the symbolic engine's (see ARCHITECTURE.md).

use super::Rational;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};
use std::rc::Rc;

/// A named quantity an expression may depend on. Joint indices are 1-based, as in the notes.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum Symbol {
    /// A robot parameter from `[parameters]`, e.g. `l1`, `m2`, `g`.
    Param(Rc<str>),
    /// The joint variable q_i (θ_i for a revolute joint, d_i for a prismatic one).
    Q(usize),
    /// Its velocity q̇_i.
    Qd(usize),
    /// Its acceleration q̈_i.
    Qdd(usize),
}

impl Symbol {
    pub fn param(name: &str) -> Symbol {
        Symbol::Param(Rc::from(name))
    }
}

impl fmt::Display for Symbol {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Symbol::Param(name) => write!(f, "{name}"),
            Symbol::Q(i) => write!(f, "q{i}"),
            Symbol::Qd(i) => write!(f, "qd{i}"),
            Symbol::Qdd(i) => write!(f, "qdd{i}"),
        }
    }
}

/// A function of one argument.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum Func {
    Sin,
    Cos,
    Sqrt,
}

impl Func {
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Sqrt => "sqrt",
        }
    }

    fn apply(self, x: f64) -> f64 {
        match self {
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Sqrt => x.sqrt(),
        }
    }
}

/// One node of the tree.
#[derive(Clone, PartialEq, Debug)]
pub enum Node {
    Num(Rational),
    Pi,
    Sym(Symbol),
    /// Σ terms (at least two).
    Add(Vec<Expr>),
    /// Π factors (at least two).
    Mul(Vec<Expr>),
    /// baseⁿ with an integer n ∉ {0, 1}.
    Pow(Expr, i64),
    Call(Func, Expr),
}

/// A symbolic expression; clones share the node.
#[derive(Clone, PartialEq)]
pub struct Expr(Rc<Node>);

/// A symbol had no value where an expression was evaluated.
#[derive(Clone, PartialEq, Debug, thiserror::Error)]
#[error("`{0}` has no value here")]
pub struct Unbound(pub Symbol);

impl Expr {
    fn from_node(node: Node) -> Expr {
        Expr(Rc::new(node))
    }

    pub fn node(&self) -> &Node {
        &self.0
    }

    pub fn num(r: Rational) -> Expr {
        Expr::from_node(Node::Num(r))
    }

    pub fn int(n: i64) -> Expr {
        Expr::num(Rational::integer(i128::from(n)))
    }

    pub fn zero() -> Expr {
        Expr::num(Rational::ZERO)
    }

    pub fn one() -> Expr {
        Expr::num(Rational::ONE)
    }

    pub fn pi() -> Expr {
        Expr::from_node(Node::Pi)
    }

    pub fn sym(s: Symbol) -> Expr {
        Expr::from_node(Node::Sym(s))
    }

    pub fn param(name: &str) -> Expr {
        Expr::sym(Symbol::param(name))
    }

    pub fn as_num(&self) -> Option<Rational> {
        match self.node() {
            Node::Num(r) => Some(*r),
            _ => None,
        }
    }

    pub fn is_zero(&self) -> bool {
        self.as_num().is_some_and(Rational::is_zero)
    }

    pub fn is_one(&self) -> bool {
        self.as_num().is_some_and(Rational::is_one)
    }

    pub fn sin(&self) -> Expr {
        Expr::call(Func::Sin, self)
    }

    pub fn cos(&self) -> Expr {
        Expr::call(Func::Cos, self)
    }

    pub fn sqrt(&self) -> Expr {
        Expr::call(Func::Sqrt, self)
    }

    fn call(func: Func, arg: &Expr) -> Expr {
        match (func, arg.as_num()) {
            (Func::Sin, Some(r)) if r.is_zero() => Expr::zero(),
            (Func::Cos, Some(r)) if r.is_zero() => Expr::one(),
            (Func::Sqrt, Some(r)) if r.is_zero() || r.is_one() => arg.clone(),
            _ => Expr::from_node(Node::Call(func, arg.clone())),
        }
    }

    /// `selfⁿ` for an integer n.
    pub fn powi(&self, n: i64) -> Expr {
        match (n, self.as_num()) {
            (0, _) => Expr::one(),
            (1, _) => self.clone(),
            (_, Some(r)) => match r.checked_pow(n) {
                Some(v) => Expr::num(v),
                None => Expr::from_node(Node::Pow(self.clone(), n)),
            },
            _ => Expr::from_node(Node::Pow(self.clone(), n)),
        }
    }

    /// The value, with `env` giving each symbol's.
    ///
    /// # Errors
    /// [`Unbound`] names the first symbol `env` has no value for.
    pub fn eval(&self, env: &dyn Fn(&Symbol) -> Option<f64>) -> Result<f64, Unbound> {
        Ok(match self.node() {
            Node::Num(r) => r.to_f64(),
            Node::Pi => std::f64::consts::PI,
            Node::Sym(s) => env(s).ok_or_else(|| Unbound(s.clone()))?,
            Node::Add(terms) => terms.iter().map(|t| t.eval(env)).sum::<Result<f64, _>>()?,
            Node::Mul(factors) => factors.iter().map(|t| t.eval(env)).product::<Result<f64, _>>()?,
            Node::Pow(base, n) => base.eval(env)?.powi(i32::try_from(*n).unwrap_or(i32::MAX)),
            Node::Call(func, arg) => func.apply(arg.eval(env)?),
        })
    }

    /// Every symbol the expression depends on, each once, in order of first appearance.
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut found = Vec::new();
        self.collect_symbols(&mut found);
        found
    }

    fn collect_symbols(&self, found: &mut Vec<Symbol>) {
        match self.node() {
            Node::Sym(s) if !found.contains(s) => found.push(s.clone()),
            Node::Add(xs) | Node::Mul(xs) => xs.iter().for_each(|x| x.collect_symbols(found)),
            Node::Pow(x, _) | Node::Call(_, x) => x.collect_symbols(found),
            _ => {}
        }
    }

    fn terms(&self) -> &[Expr] {
        match self.node() {
            Node::Add(xs) => xs,
            _ => std::slice::from_ref(self),
        }
    }

    fn factors(&self) -> &[Expr] {
        match self.node() {
            Node::Mul(xs) => xs,
            _ => std::slice::from_ref(self),
        }
    }
}

impl Add for Expr {
    type Output = Expr;
    fn add(self, o: Expr) -> Expr {
        if let (Some(a), Some(b)) = (self.as_num(), o.as_num())
            && let Some(sum) = a.checked_add(b)
        {
            return Expr::num(sum);
        }
        if self.is_zero() {
            return o;
        }
        if o.is_zero() {
            return self;
        }
        let terms: Vec<Expr> = self.terms().iter().chain(o.terms()).cloned().collect();
        Expr::from_node(Node::Add(terms))
    }
}

impl Mul for Expr {
    type Output = Expr;
    fn mul(self, o: Expr) -> Expr {
        if let (Some(a), Some(b)) = (self.as_num(), o.as_num())
            && let Some(product) = a.checked_mul(b)
        {
            return Expr::num(product);
        }
        if self.is_zero() || o.is_zero() {
            return Expr::zero();
        }
        if self.is_one() {
            return o;
        }
        if o.is_one() {
            return self;
        }
        let factors: Vec<Expr> = self.factors().iter().chain(o.factors()).cloned().collect();
        Expr::from_node(Node::Mul(factors))
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::num(Rational::MINUS_ONE) * self
    }
}

impl Sub for Expr {
    type Output = Expr;
    fn sub(self, o: Expr) -> Expr {
        self + -o
    }
}

impl Div for Expr {
    type Output = Expr;
    fn div(self, o: Expr) -> Expr {
        self * o.powi(-1)
    }
}

impl fmt::Debug for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Expr({self})")
    }
}
