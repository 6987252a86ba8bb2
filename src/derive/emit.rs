//! Code for machines, recorded from the recursion itself: τ(q, q̇, q̈) as a straight-line
//! program with zeros and ones folded away and every repeated operation computed once.
//!
//! The Newton–Euler recursion runs unchanged over `Tape`, a scalar whose values are
//! indices into a program being recorded on this thread. Each operation is simplified as
//! it is recorded:
//!
//! - constants combine (c₁ op c₂ is a constant, c₁·(c₂·x) is (c₁c₂)·x); x + 0, x − 0, x·1
//!   and x/1 are x; x·0 and x − x are 0; 0 − x is −x; −(−x) is x;
//! - signs travel outward: (−c)·x is −(c·x), (−a)·b is −(a·b), and a negation entering a
//!   sum or difference is absorbed by it (a + (−b) is a − b, a − (−b) is a + b);
//! - a term and its opposite cancel: a + (b − a) is b, (a + b) − a is b, a − (a − b) is b;
//! - sin and cos of a multiple of π/2, or of x plus one, are exact (sin(x + π/2) is cos x).
//!   A constant is k·π/2 when it is exactly the double nearest to it, which is what
//!   `pi/2`, `-pi/2`, `3*pi/2` in a robot file evaluate to; nothing is snapped;
//! - an operation already recorded with the same operands is not recorded again (value
//!   numbering; the operands of + and × in a fixed order): this is the
//!   common-subexpression elimination.
//!
//! Then only the operations the outputs reach are kept (dead-code elimination), which
//! removes whatever fed only components later multiplied by an exact zero.
//!
//! The robot's constants come from the model's expressions. With the parameters as
//! inputs each constant becomes the operations of its expression (`lc1 - l1` is one
//! subtraction); with the parameters folded it is its number. sin α and cos α (and those
//! of a prismatic joint's constant θ) are taken from the exact expressions, so `pi/2`
//! gives exactly 1 and 0, never the sine and cosine of 1.5707963267948966.
//!
//! Folding and reassociating constants changes the rounding, not the mathematics: the
//! program agrees with the numeric recursion to about 1e-15 relative. `x·0 = 0` assumes
//! finite values.

use crate::dynamics::{JointState, Robot, Scalar, Workspace, inverse_dynamics};
use crate::robot::{Parameter, RobotModel};
use crate::symbolic::{Expr, Func, Language, Node as ExprNode, Symbol, comment, identifier, parameter_identifiers};
use num_traits::{One, Zero};
use std::cell::RefCell;
use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;
use std::fmt::{self, Write};

/// A node's index in its program.
type Id = u32;

/// A value the program reads: a joint variable or a robot parameter (0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Input {
    Q(usize),
    Qd(usize),
    Qdd(usize),
    Parameter(usize),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Unary {
    Neg,
    Sin,
    Cos,
    Sqrt,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Binary {
    Add,
    Sub,
    Mul,
    Div,
}

/// One step of a straight-line program; operands precede the nodes that use them.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Node {
    Const(f64),
    Input(Input),
    Unary(Unary, Id),
    Binary(Binary, Id, Id),
}

/// A node as a hash key: a constant by its bits.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum Key {
    Const(u64),
    Input(Input),
    Unary(Unary, Id),
    Binary(Binary, Id, Id),
}

impl Node {
    fn key(self) -> Key {
        match self {
            Node::Const(c) => Key::Const(c.to_bits()),
            Node::Input(i) => Key::Input(i),
            Node::Unary(op, a) => Key::Unary(op, a),
            Node::Binary(op, a, b) => Key::Binary(op, a, b),
        }
    }

    /// The nodes this one reads.
    fn operands(self) -> impl Iterator<Item = Id> {
        let pair = match self {
            Node::Const(_) | Node::Input(_) => [None, None],
            Node::Unary(_, a) => [Some(a), None],
            Node::Binary(_, a, b) => [Some(a), Some(b)],
        };
        pair.into_iter().flatten()
    }

    /// The same node reading `map(operand)` instead of each operand.
    fn renumbered(self, map: &[Id]) -> Node {
        let m = |a: Id| map[a as usize];
        match self {
            Node::Unary(op, a) => Node::Unary(op, m(a)),
            Node::Binary(op, a, b) => Node::Binary(op, m(a), m(b)),
            other => other,
        }
    }
}

impl Unary {
    fn apply(self, x: f64) -> f64 {
        match self {
            Unary::Neg => -x,
            Unary::Sin => x.sin(),
            Unary::Cos => x.cos(),
            Unary::Sqrt => x.sqrt(),
        }
    }
}

impl Binary {
    fn apply(self, x: f64, y: f64) -> f64 {
        match self {
            Binary::Add => x + y,
            Binary::Sub => x - y,
            Binary::Mul => x * y,
            Binary::Div => x / y,
        }
    }

    fn symbol(self) -> char {
        match self {
            Binary::Add => '+',
            Binary::Sub => '-',
            Binary::Mul => '*',
            Binary::Div => '/',
        }
    }
}

impl Input {
    fn value(self, q: &[f64], qd: &[f64], qdd: &[f64], parameters: &[f64]) -> f64 {
        match self {
            Input::Q(k) => q[k],
            Input::Qd(k) => qd[k],
            Input::Qdd(k) => qdd[k],
            Input::Parameter(k) => parameters[k],
        }
    }
}

const ZERO: Id = 0;
const ONE: Id = 1;

/// The program being recorded: its nodes, and each node's index by its key.
struct Builder {
    nodes: Vec<Node>,
    numbers: HashMap<Key, Id>,
}

impl Builder {
    /// An empty program holding the constants 0 (node [`ZERO`]) and 1 (node [`ONE`]).
    fn new() -> Builder {
        let mut b = Builder { nodes: Vec::new(), numbers: HashMap::new() };
        b.constant(0.0);
        b.constant(1.0);
        b
    }

    /// The index of `node`, recorded if it is new.
    fn intern(&mut self, node: Node) -> Id {
        let key = node.key();
        if let Some(&id) = self.numbers.get(&key) {
            return id;
        }
        let id = Id::try_from(self.nodes.len()).expect("a program has fewer than 2³² nodes");
        self.nodes.push(node);
        self.numbers.insert(key, id);
        id
    }

    /// The constant `c` (−0 is 0, so that every zero is node [`ZERO`]).
    fn constant(&mut self, c: f64) -> Id {
        self.intern(Node::Const(c + 0.0))
    }

    fn input(&mut self, i: Input) -> Id {
        self.intern(Node::Input(i))
    }

    fn number(&self, a: Id) -> Option<f64> {
        match self.nodes[a as usize] {
            Node::Const(c) => Some(c),
            _ => None,
        }
    }

    /// x when `a` is −x.
    fn negated(&self, a: Id) -> Option<Id> {
        match self.nodes[a as usize] {
            Node::Unary(Unary::Neg, x) => Some(x),
            _ => None,
        }
    }

    /// (c, x) when `a` is the product c·x of a constant and a non-constant.
    fn scaled(&self, a: Id) -> Option<(f64, Id)> {
        match self.nodes[a as usize] {
            Node::Binary(Binary::Mul, x, y) => match (self.number(x), self.number(y)) {
                (Some(c), None) => Some((c, y)),
                (None, Some(c)) => Some((c, x)),
                _ => None,
            },
            _ => None,
        }
    }

    /// a op b for a commutative op, operands in a fixed order.
    fn commutative(&mut self, op: Binary, a: Id, b: Id) -> Id {
        self.intern(Node::Binary(op, a.min(b), a.max(b)))
    }

    fn add(&mut self, a: Id, b: Id) -> Id {
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => return self.constant(x + y),
            (Some(0.0), None) => return b,
            (None, Some(0.0)) => return a,
            (Some(x), None) if x < 0.0 => return self.sub_constant(b, -x),
            (None, Some(y)) if y < 0.0 => return self.sub_constant(a, -y),
            _ => {}
        }
        if let Some(x) = self.minuend_of(b, a).or_else(|| self.minuend_of(a, b)) {
            return x;
        }
        match (self.negated(a), self.negated(b)) {
            (_, Some(y)) => self.sub(a, y),
            (Some(x), None) => self.sub(b, x),
            (None, None) => self.commutative(Binary::Add, a, b),
        }
    }

    /// x − c for a non-constant x.
    fn sub_constant(&mut self, x: Id, c: f64) -> Id {
        let k = self.constant(c);
        self.sub(x, k)
    }

    /// x + c for a non-constant x.
    fn add_constant(&mut self, x: Id, c: f64) -> Id {
        let k = self.constant(c);
        self.add(x, k)
    }

    /// x when `a` is x − `b`.
    fn minuend_of(&self, a: Id, b: Id) -> Option<Id> {
        match self.nodes[a as usize] {
            Node::Binary(Binary::Sub, x, y) if y == b => Some(x),
            _ => None,
        }
    }

    /// The other operand when `a` is `b` + y or y + `b`.
    fn other_term(&self, a: Id, b: Id) -> Option<Id> {
        match self.nodes[a as usize] {
            Node::Binary(Binary::Add, x, y) if x == b => Some(y),
            Node::Binary(Binary::Add, x, y) if y == b => Some(x),
            _ => None,
        }
    }

    /// a − b when one side cancels part of the other: (b + y) − b = y, a − (a − y) = y,
    /// a − (a + y) = −y, (b − y) − b = −y.
    fn cancelled_difference(&mut self, a: Id, b: Id) -> Option<Id> {
        if let Some(y) = self.other_term(a, b) {
            return Some(y);
        }
        match (self.nodes[a as usize], self.nodes[b as usize]) {
            (_, Node::Binary(Binary::Sub, x, y)) if x == a => Some(y),
            (Node::Binary(Binary::Sub, x, y), _) if x == b => Some(self.neg(y)),
            _ => self.other_term(b, a).map(|y| self.neg(y)),
        }
    }

    fn sub(&mut self, a: Id, b: Id) -> Id {
        if a == b {
            return ZERO;
        }
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => return self.constant(x - y),
            (Some(0.0), None) => return self.neg(b),
            (None, Some(0.0)) => return a,
            (Some(x), None) if x < 0.0 => {
                let sum = self.add_constant(b, -x);
                return self.neg(sum);
            }
            (None, Some(y)) if y < 0.0 => return self.add_constant(a, -y),
            _ => {}
        }
        if let Some(d) = self.cancelled_difference(a, b) {
            return d;
        }
        match (self.negated(a), self.negated(b)) {
            (_, Some(y)) => self.add(a, y),
            (Some(x), None) => {
                let sum = self.add(x, b);
                self.neg(sum)
            }
            (None, None) => self.intern(Node::Binary(Binary::Sub, a, b)),
        }
    }

    fn mul(&mut self, a: Id, b: Id) -> Id {
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => self.constant(x * y),
            (Some(c), None) => self.scale(c, b),
            (None, Some(c)) => self.scale(c, a),
            (None, None) => match (self.negated(a), self.negated(b)) {
                (Some(x), Some(y)) => self.mul(x, y),
                (Some(x), None) => {
                    let product = self.mul(x, b);
                    self.neg(product)
                }
                (None, Some(y)) => {
                    let product = self.mul(a, y);
                    self.neg(product)
                }
                (None, None) => self.commutative(Binary::Mul, a, b),
            },
        }
    }

    /// c·x for a constant c and a non-constant x; a negative c is a negation of |c|·x, so
    /// that the sign can be absorbed later.
    fn scale(&mut self, c: f64, x: Id) -> Id {
        if c == 0.0 {
            return ZERO;
        }
        if c == 1.0 {
            return x;
        }
        if c < 0.0 {
            let product = self.scale(-c, x);
            return self.neg(product);
        }
        if let Some(y) = self.negated(x) {
            let product = self.scale(c, y);
            return self.neg(product);
        }
        if let Some((d, y)) = self.scaled(x) {
            return self.scale(c * d, y);
        }
        let k = self.constant(c);
        self.commutative(Binary::Mul, k, x)
    }

    fn div(&mut self, a: Id, b: Id) -> Id {
        match (self.number(a), self.number(b)) {
            (Some(x), Some(y)) => self.constant(x / y),
            (Some(0.0), None) => ZERO,
            (None, Some(1.0)) => a,
            _ => self.intern(Node::Binary(Binary::Div, a, b)),
        }
    }

    fn neg(&mut self, a: Id) -> Id {
        if let Some(c) = self.number(a) {
            return self.constant(-c);
        }
        if let Some(x) = self.negated(a) {
            return x;
        }
        match self.nodes[a as usize] {
            Node::Binary(Binary::Sub, x, y) => self.sub(y, x),
            _ => self.intern(Node::Unary(Unary::Neg, a)),
        }
    }

    fn sqrt(&mut self, a: Id) -> Id {
        match self.number(a) {
            Some(c) => self.constant(c.sqrt()),
            None => self.intern(Node::Unary(Unary::Sqrt, a)),
        }
    }

    /// (sin a, cos a): exact for a multiple of π/2, rotated for x + k·π/2.
    fn sin_cos(&mut self, a: Id) -> (Id, Id) {
        if let Some(c) = self.number(a) {
            let (s, c) = match quarter_turns(c) {
                Some(k) => [(0.0, 1.0), (1.0, 0.0), (0.0, -1.0), (-1.0, 0.0)][k.rem_euclid(4) as usize],
                None => c.sin_cos(),
            };
            return (self.constant(s), self.constant(c));
        }
        if let Some((x, k)) = self.quarter_turn_offset(a) {
            let (s, c) = self.sin_cos(x);
            let (ns, nc) = (self.neg(s), self.neg(c));
            return [(s, c), (c, ns), (ns, nc), (nc, s)][k.rem_euclid(4) as usize];
        }
        (self.intern(Node::Unary(Unary::Sin, a)), self.intern(Node::Unary(Unary::Cos, a)))
    }

    /// (x, k) when `a` is x + k·π/2 or x − k·π/2 (then −k).
    fn quarter_turn_offset(&self, a: Id) -> Option<(Id, i64)> {
        let turns = |c: Id| self.number(c).and_then(quarter_turns);
        match self.nodes[a as usize] {
            Node::Binary(Binary::Add, x, y) => turns(x).map(|k| (y, k)).or_else(|| turns(y).map(|k| (x, k))),
            Node::Binary(Binary::Sub, x, y) => turns(y).map(|k| (x, -k)),
            _ => None,
        }
    }
}

/// k when `c` is the double nearest k·π/2 (|k| ≤ 64): how `pi/2`, `-pi/2`, `3*pi/2` of a
/// robot file evaluate. Only exact equality counts; nothing is snapped.
#[allow(clippy::cast_possible_truncation, clippy::float_cmp)]
fn quarter_turns(c: f64) -> Option<i64> {
    let k = (c / FRAC_PI_2).round();
    (k.abs() <= 64.0 && k * FRAC_PI_2 == c).then_some(k as i64)
}

thread_local! {
    /// The program [`Tape`] values refer to, on this thread.
    static TAPE: RefCell<Builder> = RefCell::new(Builder::new());
}

/// Runs `f` on this thread's program.
fn with_tape<R>(f: impl FnOnce(&mut Builder) -> R) -> R {
    TAPE.with(|t| f(&mut t.borrow_mut()))
}

/// The nodes `f` records on a fresh program, and the nodes of the values it returns.
fn record(f: impl FnOnce() -> Vec<Tape>) -> (Vec<Node>, Vec<Id>) {
    TAPE.with(|t| t.replace(Builder::new()));
    let outputs = f().into_iter().map(|t| t.0).collect();
    let builder = TAPE.with(|t| t.replace(Builder::new()));
    (builder.nodes, outputs)
}

/// A recording scalar: a value of the program being recorded on this thread.
///
/// Arithmetic on it records an operation (folded and value-numbered, see the module
/// docs) and returns its node. Values are only meaningful inside the recording that made them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Tape(Id);

impl Tape {
    fn number(c: f64) -> Tape {
        Tape(with_tape(|t| t.constant(c)))
    }

    fn input(i: Input) -> Tape {
        Tape(with_tape(|t| t.input(i)))
    }

    fn div(self, rhs: Tape) -> Tape {
        Tape(with_tape(|t| t.div(self.0, rhs.0)))
    }

    fn sqrt(self) -> Tape {
        Tape(with_tape(|t| t.sqrt(self.0)))
    }

    /// self^n by repeated squaring; a negative n divides.
    fn powi(self, n: i64) -> Tape {
        let mut result = Tape::one();
        let mut base = self;
        let mut e = n.unsigned_abs();
        while e > 0 {
            if e & 1 == 1 {
                result *= base;
            }
            base *= base;
            e >>= 1;
        }
        if n < 0 { Tape::one().div(result) } else { result }
    }
}

/// Implements an operator and its assigning form through a `Builder` method.
macro_rules! operator {
    ($op:ident, $method:ident, $assign:ident, $assign_method:ident) => {
        impl std::ops::$op for Tape {
            type Output = Tape;
            fn $method(self, rhs: Tape) -> Tape {
                Tape(with_tape(|t| t.$method(self.0, rhs.0)))
            }
        }

        impl std::ops::$assign for Tape {
            fn $assign_method(&mut self, rhs: Tape) {
                *self = std::ops::$op::$method(*self, rhs);
            }
        }
    };
}

operator!(Add, add, AddAssign, add_assign);
operator!(Sub, sub, SubAssign, sub_assign);
operator!(Mul, mul, MulAssign, mul_assign);

impl std::ops::Neg for Tape {
    type Output = Tape;
    fn neg(self) -> Tape {
        Tape(with_tape(|t| t.neg(self.0)))
    }
}

impl Zero for Tape {
    fn zero() -> Tape {
        Tape(ZERO)
    }
    fn is_zero(&self) -> bool {
        self.0 == ZERO
    }
}

impl One for Tape {
    fn one() -> Tape {
        Tape(ONE)
    }
}

impl Scalar for Tape {
    fn sin_cos(&self) -> (Tape, Tape) {
        let (s, c) = with_tape(|t| t.sin_cos(self.0));
        (Tape(s), Tape(c))
    }

    fn from_ratio(num: i32, den: i32) -> Tape {
        Tape::number(f64::from(num) / f64::from(den))
    }
}

/// A robot constant as a tape value: its number, or the operations of its expression.
fn constant(model: &RobotModel, numeric_parameters: bool, e: &Expr) -> Tape {
    if numeric_parameters { Tape::number(model.evaluate(e)) } else { expression(e, &model.parameters) }
}

/// The operations of `e`, with `parameters` as inputs (in their order); each shared node once.
fn expression(e: &Expr, parameters: &[Parameter]) -> Tape {
    expression_memo(e, parameters, &mut HashMap::new())
}

fn expression_memo(e: &Expr, parameters: &[Parameter], memo: &mut HashMap<u64, Tape>) -> Tape {
    if let Some(done) = memo.get(&e.id()) {
        return *done;
    }
    let mut sub = |x: &Expr| expression_memo(x, parameters, memo);
    let value = match e.node() {
        ExprNode::Num(r) => Tape::number(r.to_f64()),
        ExprNode::Pi => Tape::number(std::f64::consts::PI),
        ExprNode::Sym(s) => symbol(s, parameters),
        ExprNode::Add(c, terms) => {
            terms.iter().fold(Tape::number(c.to_f64()), |sum, (m, k)| sum + Tape::number(k.to_f64()) * sub(m))
        }
        ExprNode::Mul(factors) => factors.iter().fold(Tape::one(), |product, (b, n)| product * sub(b).powi(*n)),
        ExprNode::Func(Func::Sin, x) => sub(x).sin_cos().0,
        ExprNode::Func(Func::Cos, x) => sub(x).sin_cos().1,
        ExprNode::Func(Func::Sqrt, x) => sub(x).sqrt(),
        ExprNode::Undefined => Tape::number(f64::NAN),
    };
    memo.insert(e.id(), value);
    value
}

/// A symbol of a robot constant as an input (joint symbols never occur there; they are
/// mapped anyway).
fn symbol(s: &Symbol, parameters: &[Parameter]) -> Tape {
    match s {
        Symbol::Param(name) => match parameters.iter().position(|p| *p.name == **name) {
            Some(k) => Tape::input(Input::Parameter(k)),
            None => Tape::number(f64::NAN),
        },
        Symbol::Q(i) => Tape::input(Input::Q(i - 1)),
        Symbol::Qd(i) => Tape::input(Input::Qd(i - 1)),
        Symbol::Qdd(i) => Tape::input(Input::Qdd(i - 1)),
    }
}

/// The model as a `Robot<Tape>` (constants as `constant` records them).
fn tape_robot(model: &RobotModel, numeric_parameters: bool) -> Robot<Tape> {
    model.robot(&|e: &Expr| constant(model, numeric_parameters, e))
}

/// The joint state as inputs q_k, q̇_k, q̈_k.
fn tape_state(n: usize) -> JointState<Tape> {
    let inputs = |f: fn(usize) -> Input| (0..n).map(|k| Tape::input(f(k))).collect();
    JointState { q: inputs(Input::Q), qd: inputs(Input::Qd), qdd: inputs(Input::Qdd) }
}

/// τ(q, q̇, q̈) of `model` as a program, recorded from the Newton–Euler recursion.
///
/// With `numeric_parameters` the parameters' values are folded in as constants and the
/// program takes only q, q̇, q̈; otherwise it also takes the parameters, in the file's order.
///
/// ```
/// let model = nelab::robot::resolve("planar2r").expect("a bundled robot");
/// let program = nelab::derive::emit::record_tau(&model, true);
/// let (q, qd, qdd) = ([0.3, -0.2], [0.5, 0.1], [0.0, 1.0]);
/// let tau = program.eval(&q, &qd, &qdd, &[]);
/// assert_eq!(tau.len(), 2);
/// assert!(program.to_c("tau_planar2r").starts_with("/* Generated by nelab"));
/// ```
pub fn record_tau(model: &RobotModel, numeric_parameters: bool) -> Program {
    let n = model.dof();
    let (nodes, outputs) = record(|| {
        let robot = tape_robot(model, numeric_parameters);
        let mut ws = Workspace::new(n);
        inverse_dynamics(&robot, &tape_state(n), &mut ws, &mut ()).to_vec()
    });
    let parameters =
        if numeric_parameters { Vec::new() } else { model.parameters.iter().map(|p| p.name.clone()).collect() };
    let (nodes, outputs) = live(&nodes, &outputs);
    Program { robot: model.id.clone(), dof: n, parameters, nodes, outputs }
}

/// The nodes the outputs reach, renumbered in their order, and the outputs' new indices.
fn live(nodes: &[Node], outputs: &[Id]) -> (Vec<Node>, Vec<Id>) {
    let mut reached = vec![false; nodes.len()];
    outputs.iter().for_each(|&o| reached[o as usize] = true);
    for (k, node) in nodes.iter().enumerate().rev() {
        if reached[k] {
            node.operands().for_each(|a| reached[a as usize] = true);
        }
    }
    let mut map = vec![Id::MAX; nodes.len()];
    let mut kept = Vec::new();
    for (k, node) in nodes.iter().enumerate().filter(|(k, _)| reached[*k]) {
        map[k] = Id::try_from(kept.len()).expect("fewer nodes than recorded");
        kept.push(node.renumbered(&map));
    }
    (kept, outputs.iter().map(|&o| map[o as usize]).collect())
}

/// How many operations of each kind a program performs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OperationCount {
    pub adds: usize,
    pub subs: usize,
    pub muls: usize,
    pub divs: usize,
    pub negs: usize,
    pub sins: usize,
    pub coss: usize,
    pub sqrts: usize,
}

impl OperationCount {
    /// Every operation, negations and functions included.
    pub fn total(&self) -> usize {
        self.flops() + self.negs + self.sins + self.coss + self.sqrts
    }

    /// The floating-point arithmetic: additions, subtractions, multiplications, divisions.
    pub fn flops(&self) -> usize {
        self.adds + self.subs + self.muls + self.divs
    }
}

impl fmt::Display for OperationCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} operations: {} +, {} −, {} ×", self.total(), self.adds, self.subs, self.muls)?;
        let rest = [(self.divs, "/"), (self.negs, "neg"), (self.sins, "sin"), (self.coss, "cos"), (self.sqrts, "sqrt")];
        for (count, name) in rest.into_iter().filter(|(count, _)| *count > 0) {
            write!(f, ", {count} {name}")?;
        }
        Ok(())
    }
}

/// A straight-line program computing τ_1 … τ_n from q, q̇, q̈ (and the parameters, unless
/// folded in): only live operations, each distinct one once.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// The robot's id, for the header of emitted code.
    robot: String,
    dof: usize,
    parameters: Vec<String>,
    nodes: Vec<Node>,
    outputs: Vec<Id>,
}

impl Program {
    /// The number of joints n (and of outputs).
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The parameters the program takes after q, q̇, q̈, in order (empty when folded in).
    pub fn parameters(&self) -> &[String] {
        &self.parameters
    }

    /// The operations, by kind.
    pub fn operation_count(&self) -> OperationCount {
        let mut count = OperationCount::default();
        for node in &self.nodes {
            let slot = match node {
                Node::Const(_) | Node::Input(_) => continue,
                Node::Binary(Binary::Add, ..) => &mut count.adds,
                Node::Binary(Binary::Sub, ..) => &mut count.subs,
                Node::Binary(Binary::Mul, ..) => &mut count.muls,
                Node::Binary(Binary::Div, ..) => &mut count.divs,
                Node::Unary(Unary::Neg, _) => &mut count.negs,
                Node::Unary(Unary::Sin, _) => &mut count.sins,
                Node::Unary(Unary::Cos, _) => &mut count.coss,
                Node::Unary(Unary::Sqrt, _) => &mut count.sqrts,
            };
            *slot += 1;
        }
        count
    }

    /// τ at (q, q̇, q̈) with `parameters` (in the order of [`Program::parameters`]; ignored
    /// when folded in), by interpreting the program.
    ///
    /// # Panics
    /// When q, q̇, q̈ have fewer than n entries or `parameters` fewer than the program takes.
    pub fn eval(&self, q: &[f64], qd: &[f64], qdd: &[f64], parameters: &[f64]) -> Vec<f64> {
        let mut values: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let v = match *node {
                Node::Const(c) => c,
                Node::Input(i) => i.value(q, qd, qdd, parameters),
                Node::Unary(op, a) => op.apply(values[a as usize]),
                Node::Binary(op, a, b) => op.apply(values[a as usize], values[b as usize]),
            };
            values.push(v);
        }
        self.outputs.iter().map(|&o| values[o as usize]).collect()
    }

    /// A Rust function `name(q: &[f64; n], qd: &[f64; n], qdd: &[f64; n], p: f64, …) -> [f64; n]`.
    pub fn to_rust(&self, name: &str) -> String {
        self.to_code(name, Language::Rust)
    }

    /// A C function `void name(const double q[n], …, double p, …, double out[n])`.
    pub fn to_c(&self, name: &str) -> String {
        self.to_code(name, Language::C)
    }

    /// A Python function `def name(q, qd, qdd, p, …)` returning the list of τ.
    pub fn to_python(&self, name: &str) -> String {
        self.to_code(name, Language::Python)
    }

    /// The function `name` in `language`: one temporary per operation, then τ.
    pub fn to_code(&self, name: &str, language: Language) -> String {
        let parameters = parameter_identifiers(&self.parameters, language);
        let listing = Listing { program: self, language, names: self.temporaries(&parameters), parameters };
        listing.function(name)
    }

    /// Each operation's temporary: `s1`, `c1` for sin q₁, cos q₁, else `x0`, `x1`, …;
    /// prefixed with `_` as often as needed to differ from every parameter's name.
    fn temporaries(&self, parameters: &[String]) -> Vec<Option<String>> {
        let mut next = 0;
        let mut fresh = || {
            next += 1;
            format!("x{}", next - 1)
        };
        let mut names: Vec<Option<String>> = self
            .nodes
            .iter()
            .map(|node| match *node {
                Node::Const(_) | Node::Input(_) => None,
                Node::Unary(op @ (Unary::Sin | Unary::Cos), a) => Some(match self.nodes[a as usize] {
                    Node::Input(Input::Q(k)) => format!("{}{}", if op == Unary::Sin { 's' } else { 'c' }, k + 1),
                    _ => fresh(),
                }),
                _ => Some(fresh()),
            })
            .collect();
        while names.iter().flatten().any(|n| parameters.contains(n)) {
            names.iter_mut().flatten().for_each(|n| n.insert(0, '_'));
        }
        names
    }
}

/// A program being written out in one language.
struct Listing<'a> {
    program: &'a Program,
    language: Language,
    /// Each node's temporary (operations only).
    names: Vec<Option<String>>,
    /// The parameters' identifiers in this language.
    parameters: Vec<String>,
}

impl Listing<'_> {
    /// A number as a literal that reads back to the same double; negative ones in parentheses.
    fn literal(&self, c: f64) -> String {
        let text = match (c.is_finite(), self.language) {
            (true, _) => format!("{c:?}"),
            (false, Language::Rust) if c.is_nan() => "f64::NAN".into(),
            (false, Language::Rust) => format!("{}f64::INFINITY", if c < 0.0 { "-" } else { "" }),
            (false, Language::C) if c.is_nan() => "NAN".into(),
            (false, Language::C) => format!("{}INFINITY", if c < 0.0 { "-" } else { "" }),
            (false, Language::Python) if c.is_nan() => "math.nan".into(),
            (false, Language::Python) => format!("{}math.inf", if c < 0.0 { "-" } else { "" }),
        };
        if c < 0.0 { format!("({text})") } else { text }
    }

    /// Node `a` where it is read: a literal, an input or a temporary.
    fn operand(&self, a: Id) -> String {
        match self.program.nodes[a as usize] {
            Node::Const(c) => self.literal(c),
            Node::Input(Input::Q(k)) => format!("q[{k}]"),
            Node::Input(Input::Qd(k)) => format!("qd[{k}]"),
            Node::Input(Input::Qdd(k)) => format!("qdd[{k}]"),
            Node::Input(Input::Parameter(k)) => self.parameters[k].clone(),
            Node::Unary(..) | Node::Binary(..) => self.names[a as usize].clone().unwrap_or_default(),
        }
    }

    /// The right-hand side of an operation's temporary.
    fn operation(&self, node: Node) -> String {
        match node {
            Node::Binary(op, a, b) => format!("{} {} {}", self.operand(a), op.symbol(), self.operand(b)),
            Node::Unary(Unary::Neg, a) => format!("-{}", self.operand(a)),
            Node::Unary(op, a) => {
                let f = match op {
                    Unary::Sin => "sin",
                    Unary::Cos => "cos",
                    _ => "sqrt",
                };
                let x = self.operand(a);
                match self.language {
                    Language::Rust => format!("{x}.{f}()"),
                    Language::C => format!("{f}({x})"),
                    Language::Python => format!("math.{f}({x})"),
                }
            }
            Node::Const(_) | Node::Input(_) => String::new(),
        }
    }

    /// (temporary, right-hand side) of every operation, in order.
    fn assignments(&self) -> impl Iterator<Item = (String, String)> + '_ {
        self.program
            .nodes
            .iter()
            .zip(&self.names)
            .filter_map(|(node, name)| name.as_ref().map(|name| (name.clone(), self.operation(*node))))
    }

    /// The arguments τ does not depend on (q, qd, qdd or a parameter), in signature order.
    fn unused_arguments(&self) -> Vec<String> {
        let p = self.program;
        let read = |used: fn(Input) -> bool| p.nodes.iter().any(|n| matches!(*n, Node::Input(i) if used(i)));
        let joints = [
            ("q", read(|i| matches!(i, Input::Q(_)))),
            ("qd", read(|i| matches!(i, Input::Qd(_)))),
            ("qdd", read(|i| matches!(i, Input::Qdd(_)))),
        ];
        let mut unused: Vec<String> = joints.iter().filter(|(_, r)| !r).map(|(name, _)| (*name).to_string()).collect();
        let parameter_read = |k: usize| p.nodes.contains(&Node::Input(Input::Parameter(k)));
        unused.extend(
            self.parameters.iter().enumerate().filter(|(k, _)| !parameter_read(*k)).map(|(_, name)| name.clone()),
        );
        unused
    }

    fn function(&self, name: &str) -> String {
        let name = identifier(name, self.language);
        let p = self.program;
        let n = p.dof;
        let results: Vec<String> = p.outputs.iter().map(|&o| self.operand(o)).collect();
        let about = comment(&format!("τ of `{}` from the Newton–Euler recursion; {}", p.robot, p.operation_count()));
        let mut out = String::new();
        match self.language {
            Language::Rust => {
                let params: String = self.parameters.iter().map(|x| format!(", {x}: f64")).collect();
                let _ = writeln!(out, "/// Generated by nelab: {about}.");
                let _ = writeln!(out, "#[allow(unused_variables, unused_parens, non_snake_case, clippy::all)]");
                let _ = writeln!(
                    out,
                    "pub fn {name}(q: &[f64; {n}], qd: &[f64; {n}], qdd: &[f64; {n}]{params}) -> [f64; {n}] {{"
                );
                for (v, e) in self.assignments() {
                    let _ = writeln!(out, "    let {v} = {e};");
                }
                let _ = writeln!(out, "    [{}]\n}}", results.join(", "));
            }
            Language::C => {
                let params: String = self.parameters.iter().map(|x| format!(", double {x}")).collect();
                let _ = writeln!(out, "/* Generated by nelab: {about}. */\n#include <math.h>");
                let _ = writeln!(
                    out,
                    "void {name}(const double q[{n}], const double qd[{n}], const double qdd[{n}]{params}, double out[{n}]) {{"
                );
                for unused in self.unused_arguments() {
                    let _ = writeln!(out, "    (void){unused};");
                }
                for (v, e) in self.assignments() {
                    let _ = writeln!(out, "    const double {v} = {e};");
                }
                for (k, r) in results.iter().enumerate() {
                    let _ = writeln!(out, "    out[{k}] = {r};");
                }
                let _ = writeln!(out, "}}");
            }
            Language::Python => {
                let params: String = self.parameters.iter().map(|x| format!(", {x}")).collect();
                let _ = writeln!(out, "# Generated by nelab: {about}.\nimport math\n");
                let _ = writeln!(out, "def {name}(q, qd, qdd{params}):");
                for (v, e) in self.assignments() {
                    let _ = writeln!(out, "    {v} = {e}");
                }
                let _ = writeln!(out, "    return [{}]", results.join(", "));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Runs `f` on a fresh builder with inputs x = q₀, y = q̇₀.
    fn on_fresh(f: impl FnOnce(&mut Builder, Id, Id)) {
        let mut b = Builder::new();
        let (x, y) = (b.input(Input::Q(0)), b.input(Input::Qd(0)));
        f(&mut b, x, y);
    }

    #[test]
    fn identities_fold_away() {
        on_fresh(|b, x, _| {
            let (two, three) = (b.constant(2.0), b.constant(3.0));
            assert_eq!(b.add(x, ZERO), x);
            assert_eq!(b.sub(x, ZERO), x);
            assert_eq!(b.mul(ONE, x), x);
            assert_eq!(b.mul(x, ZERO), ZERO);
            assert_eq!(b.sub(x, x), ZERO);
            let minus_x = b.neg(x);
            assert_eq!(b.neg(minus_x), x);
            assert_eq!(b.sub(ZERO, x), minus_x);
            let six = b.mul(two, three);
            assert_eq!(b.number(six), Some(6.0));
            let two_x = b.mul(two, x);
            let six_x = b.mul(three, two_x);
            assert_eq!(b.scaled(six_x), Some((6.0, x)));
        });
    }

    #[test]
    fn negations_are_absorbed() {
        on_fresh(|b, x, y| {
            let minus_y = b.neg(y);
            assert_eq!(b.add(x, minus_y), b.sub(x, y));
            assert_eq!(b.sub(x, minus_y), b.add(x, y));
            let minus_x = b.neg(x);
            assert_eq!(b.mul(minus_x, minus_y), b.mul(x, y));
            let two = b.constant(2.0);
            let two_x = b.mul(two, x);
            let minus_two = b.constant(-2.0);
            let minus_two_x = b.mul(minus_two, x);
            assert_eq!(b.negated(minus_two_x), Some(two_x));
            assert_eq!(b.add(y, minus_two_x), b.sub(y, two_x));
            let minus_one = b.constant(-1.0);
            assert_eq!(b.add(y, minus_one), b.sub_constant(y, 1.0));
        });
    }

    #[test]
    fn opposite_terms_cancel() {
        on_fresh(|b, x, y| {
            let (sum, difference) = (b.add(x, y), b.sub(y, x));
            assert_eq!(b.add(x, difference), y);
            assert_eq!(b.sub(sum, x), y);
            assert_eq!(b.sub(y, difference), x);
            assert_eq!(b.sub(x, sum), b.neg(y));
            assert_eq!(b.sub(difference, y), b.neg(x));
        });
    }

    #[test]
    fn repeated_operations_are_recorded_once() {
        on_fresh(|b, x, y| {
            let before = b.nodes.len();
            let (xy, yx) = (b.mul(x, y), b.mul(y, x));
            let (s, t) = (b.add(xy, x), b.add(x, yx));
            assert_eq!((xy, s), (yx, t));
            assert_eq!(b.nodes.len(), before + 2);
        });
    }

    #[test]
    fn quarter_turns_are_exact() {
        on_fresh(|b, x, _| {
            let minus_half_pi = b.constant(-FRAC_PI_2);
            let (s, c) = b.sin_cos(minus_half_pi);
            assert_eq!((b.number(s), b.number(c)), (Some(-1.0), Some(0.0)));
            let half_pi = b.constant(FRAC_PI_2);
            let shifted = b.add(x, half_pi);
            let (sin_x, cos_x) = b.sin_cos(x);
            assert_eq!(b.sin_cos(shifted), (cos_x, b.neg(sin_x)));
        });
    }

    #[test]
    fn dead_operations_are_dropped() {
        let nodes =
            [Node::Const(0.0), Node::Input(Input::Q(0)), Node::Unary(Unary::Sin, 1), Node::Unary(Unary::Cos, 1)];
        let (kept, outputs) = live(&nodes, &[3]);
        assert_eq!(kept, [Node::Input(Input::Q(0)), Node::Unary(Unary::Cos, 0)]);
        assert_eq!(outputs, [1]);
    }
}
