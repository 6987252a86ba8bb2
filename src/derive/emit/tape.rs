//! `Tape`, the recording scalar: arithmetic on it records an operation on this thread's
//! program. Robot constants and any expression become operations here.

use super::builder::{Builder, Id, Input, Node, ONE, ZERO};
use crate::dynamics::{JointState, Robot, Scalar};
use crate::robot::{Parameter, RobotModel};
use crate::symbolic::{Expr, Func, Node as ExprNode, Symbol};
use num_traits::{One, Zero};
use std::cell::RefCell;
use std::collections::HashMap;

thread_local! {
    /// The program [`Tape`] values refer to, on this thread.
    static TAPE: RefCell<Builder> = RefCell::new(Builder::new());
}

/// Runs `f` on this thread's program.
fn with_tape<R>(f: impl FnOnce(&mut Builder) -> R) -> R {
    TAPE.with(|t| f(&mut t.borrow_mut()))
}

/// The nodes `f` records on a fresh program, and the nodes of the values it returns.
pub(super) fn record(f: impl FnOnce() -> Vec<Tape>) -> (Vec<Node>, Vec<Id>) {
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
pub(super) struct Tape(pub(super) Id);

impl Tape {
    pub(super) fn number(c: f64) -> Tape {
        Tape(with_tape(|t| t.constant(c)))
    }

    pub(super) fn input(i: Input) -> Tape {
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
pub(super) fn constant(model: &RobotModel, numeric_parameters: bool, e: &Expr) -> Tape {
    if numeric_parameters {
        Tape::number(model.evaluate(e))
    } else {
        expression_memo(e, &model.parameters, &mut HashMap::new())
    }
}

/// The operations of each of `outputs`, with `parameters` as inputs (in their order); each
/// shared node once.
pub(super) fn expression(outputs: &[Expr], parameters: &[Parameter]) -> Vec<Tape> {
    let mut memo = HashMap::new();
    outputs.iter().map(|e| expression_memo(e, parameters, &mut memo)).collect()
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
pub(super) fn tape_robot(model: &RobotModel, numeric_parameters: bool) -> Robot<Tape> {
    model.robot(&|e: &Expr| constant(model, numeric_parameters, e))
}

/// The joint state as inputs q_k, q̇_k, q̈_k.
pub(super) fn tape_state(n: usize) -> JointState<Tape> {
    let inputs = |f: fn(usize) -> Input| (0..n).map(|k| Tape::input(f(k))).collect();
    JointState { q: inputs(Input::Q), qd: inputs(Input::Qd), qdd: inputs(Input::Qdd) }
}
