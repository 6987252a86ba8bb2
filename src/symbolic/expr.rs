//! The expression type: exact, canonical and shared.
//!
//! Every `Expr` is hash-consed: equal nodes are one node, so equality and hashing are
//! O(1) (by id) and a 6-link arm's expressions share their common parts. Every
//! constructor returns the canonical form of its result:
//!
//! - a sum is `c₀ + Σ cₖ·mₖ` with rational cₖ ≠ 0 and distinct monomials mₖ;
//! - a monomial is `Π bⱼ^eⱼ` with distinct non-numeric bases and integer eⱼ ≠ 0;
//! - products of sums are expanded, so two spellings of one polynomial are one node;
//! - sin and cos take a single angle (sums are expanded by the angle-sum formulas,
//!   multiples of π/2 are exact, parity is applied), and no monomial holds sin²:
//!   sin²x is rewritten 1 − cos²x, so polynomials in sin and cos are canonical too;
//! - a division by zero (or the root of a negative number, or what is left of a run whose
//!   work budget ran out) is `Undefined`, never a wrong number; rationals never overflow.
//!
//! Order inside sums and products is by node id (fast, not meaningful); printers sort
//! for people.

use super::Rational;
use std::cell::RefCell;
use std::collections::HashMap;
use std::fmt;
use std::hash::{BuildHasherDefault, Hash, Hasher};
use std::rc::{Rc, Weak};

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
    /// The parameter `name`.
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
    /// sin.
    Sin,
    /// cos.
    Cos,
    /// √ (the principal root).
    Sqrt,
}

impl Func {
    /// `sin`, `cos`, `sqrt`: the name the parser reads.
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Sqrt => "sqrt",
        }
    }

    pub(crate) fn apply(self, x: f64) -> f64 {
        match self {
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Sqrt => x.sqrt(),
        }
    }
}

/// One node, in canonical form (see the module docs).
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Node {
    /// An exact rational number.
    Num(Rational),
    /// A symbol: a parameter or a joint variable.
    Sym(Symbol),
    /// π.
    Pi,
    /// f(x).
    Func(Func, Expr),
    /// constant + Σ coefficient·monomial, monomials distinct and sorted by id.
    Add(Rational, Vec<(Expr, Rational)>),
    /// Π base^exponent, bases distinct and sorted by id.
    Mul(Vec<(Expr, i64)>),
    /// The exact result cannot be had: a division by zero, sqrt of a negative, a stopped run.
    Undefined,
}

struct Inner {
    id: u64,
    node: Node,
}

/// A canonical, shared expression; clones are cheap (a reference count).
#[derive(Clone)]
pub struct Expr(Rc<Inner>);

impl PartialEq for Expr {
    fn eq(&self, o: &Expr) -> bool {
        self.0.id == o.0.id
    }
}

impl Eq for Expr {}

impl Hash for Expr {
    fn hash<H: Hasher>(&self, h: &mut H) {
        h.write_u64(self.0.id);
    }
}

/// A small multiplicative hasher (ids and short nodes; no need for SipHash's defences).
#[derive(Default)]
pub(crate) struct FxHasher(u64);

impl Hasher for FxHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.write_u64(u64::from(*b));
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_u8(&mut self, x: u8) {
        self.write_u64(u64::from(x));
    }
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }
    fn write_i64(&mut self, x: i64) {
        self.write_u64(x.cast_unsigned());
    }
    fn write_i128(&mut self, x: i128) {
        self.write_u64(x as u64);
        self.write_u64((x >> 64) as u64);
    }
}

pub(crate) type FxBuild = BuildHasherDefault<FxHasher>;
pub(crate) type FxMap<K, V> = HashMap<K, V, FxBuild>;

/// The table of live nodes: hash → nodes with that hash (weakly held, swept now and then).
#[derive(Default)]
struct Interner {
    buckets: FxMap<u64, Vec<Weak<Inner>>>,
    next_id: u64,
    entries: usize,
    next_sweep: usize,
}

thread_local! {
    static TABLE: RefCell<Interner> = RefCell::new(Interner { next_sweep: 4096, ..Interner::default() });
}

fn intern(node: Node) -> Expr {
    // Hashing and comparing a node reads all its operands: work for the budget (the next
    // operation sees a stop).
    let operands = match &node {
        Node::Add(_, terms) => terms.len(),
        Node::Mul(factors) => factors.len(),
        _ => 0,
    };
    super::budget::charge(operands as u64);
    let mut hasher = FxHasher::default();
    node.hash(&mut hasher);
    let hash = hasher.finish();
    TABLE.with(|table| {
        let mut t = table.borrow_mut();
        if let Some(bucket) = t.buckets.get(&hash) {
            for weak in bucket {
                if let Some(rc) = weak.upgrade()
                    && rc.node == node
                {
                    return Expr(rc);
                }
            }
        }
        // A new node is memory (a few hundred bytes with its place in the table): 16 units.
        super::budget::charge(16);
        let id = t.next_id;
        t.next_id += 1;
        let rc = Rc::new(Inner { id, node });
        t.buckets.entry(hash).or_default().push(Rc::downgrade(&rc));
        t.entries += 1;
        if t.entries > t.next_sweep {
            t.buckets.retain(|_, bucket| {
                bucket.retain(|w| w.strong_count() > 0);
                !bucket.is_empty()
            });
            t.entries = t.buckets.values().map(Vec::len).sum();
            t.next_sweep = 2 * t.entries + 4096;
        }
        Expr(rc)
    })
}

/// A symbol had no value where an expression was evaluated.
#[derive(Clone, PartialEq, Debug, thiserror::Error)]
pub enum EvalError {
    #[error("`{0}` has no value here")]
    /// A symbol the environment gives no value.
    Unbound(Symbol),
    #[error(
        "the expression is undefined (a division by zero, a square root of a negative number, or a number too large to work out)"
    )]
    /// The expression is undefined (a division by zero, a stopped run).
    Undefined,
}

impl Expr {
    /// The node this expression is.
    pub fn node(&self) -> &Node {
        &self.0.node
    }

    /// The node's identity in this thread's table (equal expressions, equal ids).
    pub fn id(&self) -> u64 {
        self.0.id
    }

    /// The number `r`.
    pub fn num(r: Rational) -> Expr {
        intern(Node::Num(r))
    }

    /// The integer `n`.
    pub fn int(n: i64) -> Expr {
        Expr::num(Rational::integer(n.into()))
    }

    /// num/den, exactly.
    pub fn ratio(num: i64, den: i64) -> Expr {
        Rational::new(num.into(), den.into()).map_or_else(Expr::undefined, Expr::num)
    }

    /// 0.
    pub fn zero() -> Expr {
        Expr::num(Rational::ZERO)
    }

    /// 1.
    pub fn one() -> Expr {
        Expr::num(Rational::ONE)
    }

    /// π.
    pub fn pi() -> Expr {
        intern(Node::Pi)
    }

    /// The undefined value (what a division by zero gives).
    pub fn undefined() -> Expr {
        intern(Node::Undefined)
    }

    /// The symbol `s`.
    pub fn sym(s: Symbol) -> Expr {
        intern(Node::Sym(s))
    }

    /// The parameter `name`.
    pub fn param(name: &str) -> Expr {
        Expr::sym(Symbol::param(name))
    }

    /// qᵢ (θᵢ or dᵢ).
    pub fn q(i: usize) -> Expr {
        Expr::sym(Symbol::Q(i))
    }

    /// q̇ᵢ.
    pub fn qd(i: usize) -> Expr {
        Expr::sym(Symbol::Qd(i))
    }

    /// q̈ᵢ.
    pub fn qdd(i: usize) -> Expr {
        Expr::sym(Symbol::Qdd(i))
    }

    pub(crate) fn from_node(node: Node) -> Expr {
        intern(node)
    }

    /// The number, if this is one.
    pub fn as_num(&self) -> Option<&Rational> {
        match self.node() {
            Node::Num(r) => Some(r),
            _ => None,
        }
    }

    /// Is this exactly 0?
    pub fn is_zero(&self) -> bool {
        self.as_num().is_some_and(Rational::is_zero)
    }

    /// Is this exactly 1?
    pub fn is_one(&self) -> bool {
        self.as_num().is_some_and(Rational::is_one)
    }

    /// Is this the undefined value?
    pub fn is_undefined(&self) -> bool {
        matches!(self.node(), Node::Undefined)
    }

    /// The value, with `env` giving each symbol's; each shared node is evaluated once, so
    /// the work is linear in the graph (`tan(tan(…(q1)))` has a node per level, not 2ⁿ).
    ///
    /// # Errors
    /// The first symbol `env` has no value for, or an undefined expression.
    pub fn eval(&self, env: &dyn Fn(&Symbol) -> Option<f64>) -> Result<f64, EvalError> {
        let mut memo = FxMap::default();
        self.eval_memo(env, &mut memo)
    }

    fn eval_memo(&self, env: &dyn Fn(&Symbol) -> Option<f64>, memo: &mut FxMap<u64, f64>) -> Result<f64, EvalError> {
        if let Some(x) = memo.get(&self.id()) {
            return Ok(*x);
        }
        let value = match self.node() {
            Node::Num(r) => r.to_f64(),
            Node::Pi => std::f64::consts::PI,
            Node::Sym(s) => env(s).ok_or_else(|| EvalError::Unbound(s.clone()))?,
            Node::Add(c, terms) => {
                let mut sum = c.to_f64();
                for (m, k) in terms {
                    sum += k.to_f64() * m.eval_memo(env, memo)?;
                }
                sum
            }
            Node::Mul(factors) => {
                let mut product = 1.0;
                for (b, e) in factors {
                    let x = b.eval_memo(env, memo)?;
                    product *= match i32::try_from(*e) {
                        Ok(n) => x.powi(n),
                        // |x|^e with the sign of an odd power (e as f64 may round to an even number).
                        #[expect(
                            clippy::cast_precision_loss,
                            reason = "beyond i32, |x|^e is 0, 1 or ∞ for every double x, whatever e rounds to"
                        )]
                        Err(_) => x.abs().powf(*e as f64) * if x < 0.0 && e % 2 != 0 { -1.0 } else { 1.0 },
                    };
                }
                product
            }
            Node::Func(f, arg) => f.apply(arg.eval_memo(env, memo)?),
            Node::Undefined => return Err(EvalError::Undefined),
        };
        memo.insert(self.id(), value);
        Ok(value)
    }

    /// Every symbol the expression depends on, each once, in order of first appearance.
    pub fn symbols(&self) -> Vec<Symbol> {
        let mut found = Vec::new();
        self.visit(&mut |e| {
            if let Node::Sym(s) = e.node()
                && !found.contains(s)
            {
                found.push(s.clone());
            }
        });
        found
    }

    /// Calls `f` once on every distinct node, children first.
    pub fn visit(&self, f: &mut dyn FnMut(&Expr)) {
        let mut seen = std::collections::HashSet::with_hasher(FxBuild::default());
        self.visit_once(f, &mut seen);
    }

    fn visit_once(&self, f: &mut dyn FnMut(&Expr), seen: &mut std::collections::HashSet<u64, FxBuild>) {
        if !seen.insert(self.id()) {
            return;
        }
        for child in self.children() {
            child.visit_once(f, seen);
        }
        f(self);
    }

    /// The node's operands.
    fn children(&self) -> Vec<&Expr> {
        match self.node() {
            Node::Add(_, terms) => terms.iter().map(|(m, _)| m).collect(),
            Node::Mul(factors) => factors.iter().map(|(b, _)| b).collect(),
            Node::Func(_, arg) => vec![arg],
            _ => vec![],
        }
    }

    /// Whether `s` occurs in the expression.
    pub fn contains(&self, s: &Symbol) -> bool {
        fn search(e: &Expr, s: &Symbol, seen: &mut std::collections::HashSet<u64, FxBuild>) -> bool {
            if let Node::Sym(x) = e.node() {
                return x == s;
            }
            seen.insert(e.id()) && e.children().into_iter().any(|c| search(c, s, seen))
        }
        search(self, s, &mut std::collections::HashSet::with_hasher(FxBuild::default()))
    }

    /// The number of operations (+, −, ×, ÷, ^, function calls) as written out flat
    /// (saturating: a deep shared graph can stand for more than fits).
    pub fn operation_count(&self) -> usize {
        let mut count: FxMap<u64, usize> = FxMap::default();
        self.visit(&mut |e| {
            let of = |x: &Expr| count.get(&x.id()).copied().unwrap_or(0);
            let n = match e.node() {
                Node::Num(_) | Node::Sym(_) | Node::Pi | Node::Undefined => 0,
                Node::Func(_, arg) => of(arg).saturating_add(1),
                Node::Add(c, terms) => {
                    let joins = terms.len() - usize::from(c.is_zero());
                    terms.iter().fold(joins, |n, (m, k)| {
                        n.saturating_add(of(m)).saturating_add(usize::from(!k.is_one() && *k != Rational::MINUS_ONE))
                    })
                }
                Node::Mul(factors) => factors
                    .iter()
                    .fold(factors.len() - 1, |n, (b, e)| n.saturating_add(of(b)).saturating_add(usize::from(*e != 1))),
            };
            count.insert(e.id(), n);
        });
        count.get(&self.id()).copied().unwrap_or(0)
    }

    /// The number of nodes as written out flat, a tree (saturating): what printing costs.
    pub fn tree_size(&self) -> u64 {
        let mut size: FxMap<u64, u64> = FxMap::default();
        self.visit(&mut |e| {
            let n = e.children().iter().fold(1u64, |n, c| n.saturating_add(size.get(&c.id()).copied().unwrap_or(1)));
            size.insert(e.id(), n);
        });
        size.get(&self.id()).copied().unwrap_or(1)
    }
}

impl fmt::Debug for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Expr({self})")
    }
}
