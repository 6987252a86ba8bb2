//! One model of a worked step, for every view: the formula of the step's equation as a tree
//! ([`tree`]), each of its operands with its value, and the result.
//!
//! [`worked`] reads the operands from the [`Trace`] (earlier steps, `geometry`), the model
//! and the state the recursion ran on; nothing here computes a dynamic quantity. Generic over
//! the scalar: numbers (`f64`) and closed forms (`Expr`) alike. The stepper, the Markdown and
//! LaTeX reports and `derive --form trace` render the one [`Worked`] value, each in its own
//! spelling ([`print`](mod@print)).

pub mod print;
pub mod tree;

pub use print::{Spelling, latex_name, print, unicode_name};
pub use tree::{Formula, Operand, Point, Rate, Tree, formula};

use crate::dynamics::{Convention, JointState, Robot, Scalar, Step, Trace, Value};
use nalgebra::{Matrix3, Vector3};

/// An operand's value.
#[derive(Clone, Debug, PartialEq)]
pub enum Amount<T> {
    /// A scalar: mᵢ, τᵢ, a joint rate.
    Scalar(T),
    /// A 3-vector: ω, v̇, P, g, ….
    Vector(Vector3<T>),
    /// A 3×3 matrix: a rotation R or an inertia I.
    Matrix(Matrix3<T>),
}

/// A step worked out: its formula, each operand of the right-hand side with its value (in
/// order of appearance, each once; `None` for one the trace does not have), and the result.
#[derive(Clone, Debug, PartialEq)]
pub struct Worked<'a, T> {
    /// The step of the trace worked out.
    pub step: &'a Step<T>,
    /// Its formula, `lhs = rhs`.
    pub formula: Formula,
    /// The right-hand side's operands with their values, in order of appearance.
    pub operands: Vec<(Operand, Option<Amount<T>>)>,
}

impl<T> Worked<'_, T> {
    /// The value of `op` (an operand of the formula).
    pub fn value(&self, op: &Operand) -> Option<&Amount<T>> {
        self.operands.iter().find(|(o, _)| o == op).and_then(|(_, v)| v.as_ref())
    }

    /// The formula in LaTeX: `{}^{2}\omega_{2} = …`.
    pub fn latex(&self) -> String {
        format!("{} = {}", self.lhs_latex(), print(&self.formula.rhs, Spelling::LATEX, &mut |op| latex_name(op)))
    }

    /// The left-hand side in LaTeX.
    pub fn lhs_latex(&self) -> String {
        print(&self.formula.lhs, Spelling::LATEX, &mut |op| latex_name(op))
    }

    /// The formula in Unicode: `²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)`.
    pub fn unicode(&self) -> String {
        let side = |t: &Tree| print(t, Spelling::UNICODE, &mut |op| unicode_name(op));
        format!("{} = {}", side(&self.formula.lhs), side(&self.formula.rhs))
    }

    /// Whether there is anything to put in (`⁰ω₀ = 0` has nothing).
    pub fn has_operands(&self) -> bool {
        !self.operands.is_empty()
    }
}

/// `step` of `trace` worked out (see the module docs).
pub fn worked<'a, T: Scalar>(
    robot: &Robot<T>,
    state: &JointState<T>,
    trace: &Trace<T>,
    step: &'a Step<T>,
) -> Worked<'a, T> {
    let formula = formula(step.equation, step.link, step.frame);
    let operands = formula.rhs.operands().into_iter().map(|op| (op, amount(robot, state, trace, &op))).collect();
    Worked { step, formula, operands }
}

/// The formula of `step` alone (no values), for its text.
pub fn formula_of<T>(step: &Step<T>) -> Worked<'_, T> {
    Worked { step, formula: formula(step.equation, step.link, step.frame), operands: Vec::new() }
}

/// The value of one operand, from the trace, the model or the state.
fn amount<T: Scalar>(robot: &Robot<T>, state: &JointState<T>, trace: &Trace<T>, op: &Operand) -> Option<Amount<T>> {
    let link = |i: usize| i.checked_sub(1).and_then(|k| robot.links.get(k));
    let vector = |v: &Vector3<T>| Some(Amount::Vector(v.clone()));
    // {n+1} of Craig's form: parallel to {n}, at the tip.
    let tip_frame = |a: usize| robot.convention == Convention::Modified && a == robot.dof();
    match *op {
        Operand::Vector { quantity, frame } => {
            trace.steps.iter().find(|s| s.quantity == quantity && s.frame == frame).map(|s| match &s.value {
                Value::Vector(v) => Amount::Vector(v.clone()),
                Value::Scalar(x) => Amount::Scalar(x.clone()),
            })
        }
        Operand::Tau(i) => trace.tau.get(i.checked_sub(1)?).map(|x| Amount::Scalar(x.clone())),
        Operand::Rotation { frame, of } if of == frame + 1 => match trace.geometry.get(frame) {
            Some((r, _)) => Some(Amount::Matrix(r.clone())),
            None if tip_frame(frame) => Some(Amount::Matrix(Matrix3::identity())),
            None => None,
        },
        Operand::Rotation { frame, of } if frame == of + 1 => {
            trace.geometry.get(of).map(|(r, _)| Amount::Matrix(r.transpose()))
        }
        Operand::Rotation { .. } => None,
        Operand::Position { frame, of } => match of {
            Point::Com(i) => link(i).and_then(|l| vector(l.p_c())),
            Point::Tip => vector(&robot.tip.position),
            Point::Origin(b) if b == frame + 1 => match trace.geometry.get(frame) {
                Some((_, p)) => vector(p),
                None if tip_frame(frame) => vector(&robot.tip.position),
                None => None,
            },
            // ^aP_{a-1} = −^aR_{a-1} ^{a-1}P_a: where joint a sits in frame {a}.
            Point::Origin(b) if frame == b + 1 => {
                trace.geometry.get(b).and_then(|(r, p)| vector(&-(r.transpose() * p)))
            }
            Point::Origin(_) => None,
        },
        Operand::Inertia(i) => link(i).map(|l| Amount::Matrix(l.inertia().clone())),
        Operand::Mass(i) => link(i).map(|l| Amount::Scalar(l.mass().clone())),
        Operand::JointRate { rate, joint, .. } => {
            let values = if rate == Rate::Velocity { &state.qd } else { &state.qdd };
            values.get(joint.checked_sub(1)?).map(|x| Amount::Scalar(x.clone()))
        }
        Operand::Axis(_) => vector(&Vector3::new(T::zero(), T::zero(), T::one())),
        Operand::Gravity => vector(&robot.gravity),
        Operand::TipForce => vector(&robot.tip.force),
        Operand::TipMoment => vector(&robot.tip.moment),
    }
}
