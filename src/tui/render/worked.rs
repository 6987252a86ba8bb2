//! A [`Worked`] step as the stepper writes it: `²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)` becomes
//! `= ²R₁([0, 0, 0.5] + (-0.3)·[0, 0, 1])`, vectors and scalars in place, rotations and
//! inertias by name and written out as operands below ("where …").

use super::super::format::{self, Notation, Show};
use crate::dynamics::{Robot, Scalar, Trace};
use crate::i18n::{Lang, Msg};
use crate::worked::{Amount, Operand, Point, Spelling, Worked, print, unicode_name};
use nalgebra::Matrix3;

/// What the recursion ran on and how its values read.
pub struct Worksheet<'a, T> {
    pub robot: &'a Robot<T>,
    pub trace: &'a Trace<T>,
    /// How its values read (joints, closed forms laid out once).
    pub notation: &'a Notation,
    /// The language of the few words among the operands.
    pub lang: Lang,
}

/// An operand's value as text.
#[derive(Clone, Debug, PartialEq)]
pub enum Shown {
    Text(String),
    Matrix([[String; 3]; 3]),
}

/// A named operand of the substituted formula: `²R₁ = (¹R₂)ᵀ` and its matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedOperand {
    pub name: String,
    pub value: Shown,
}

/// The formula with its values: the right-hand side, and the operands it names.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct PutIn {
    /// `= …`, or empty when there is nothing to put in (ω₀ = 0).
    pub substituted: String,
    pub operands: Vec<NamedOperand>,
}

const Z: &str = "[0, 0, 1]";

impl<T: Scalar + Show> Worksheet<'_, T> {
    fn matrix(&self, m: &Matrix3<T>) -> Shown {
        Shown::Matrix(std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)].show(self.notation))))
    }

    /// An operand in place: a vector or a scalar's value, or a matrix's name.
    fn in_place(&self, w: &Worked<T>, op: &Operand) -> String {
        match (op, w.value(op)) {
            (Operand::Rotation { .. } | Operand::Inertia(_), _) => unicode_name(op),
            (Operand::Axis(_), _) => Z.into(),
            (Operand::JointRate { .. } | Operand::Mass(_), Some(Amount::Scalar(x))) => x.factor(self.notation),
            (_, Some(Amount::Scalar(x))) => x.show(self.notation),
            (_, Some(Amount::Vector(v))) => format::vector(v, self.notation),
            _ => "?".into(),
        }
    }

    /// The "where" entry of `op`, if it has one.
    fn named(&self, w: &Worked<T>, op: &Operand) -> Option<NamedOperand> {
        let name = unicode_name(op);
        let matrix = |value: Option<&Amount<T>>| match value {
            Some(Amount::Matrix(m)) => self.matrix(m),
            _ => Shown::Text("?".into()),
        };
        Some(match *op {
            Operand::Rotation { frame, of } if of == frame + 1 => match self.trace.geometry.get(frame) {
                Some(_) => NamedOperand { name, value: matrix(w.value(op)) },
                // Craig's {n+1}: the tip frame, parallel to {n}.
                None => {
                    NamedOperand { name, value: Shown::Text(Msg::TipFrame { tip: of, last: frame }.text(self.lang)) }
                }
            },
            Operand::Rotation { frame, of } => {
                let up = Operand::Rotation { frame: of, of: frame };
                let transpose = format!("({})ᵀ", unicode_name(&up));
                if w.operands.iter().any(|(o, _)| *o == up) {
                    NamedOperand { name, value: Shown::Text(transpose) }
                } else {
                    NamedOperand { name: format!("{name} = {transpose}"), value: matrix(w.value(op)) }
                }
            }
            Operand::Inertia(_) => NamedOperand { name, value: matrix(w.value(op)) },
            Operand::Position { frame, of: Point::Origin(b) } if frame == b + 1 => {
                // ^iP_{i-1} = −^iR_{i-1} ^{i-1}P_i.
                let down = unicode_name(&Operand::Rotation { frame, of: b });
                let forward = Operand::Position { frame: b, of: Point::Origin(frame) };
                let p =
                    self.trace.geometry.get(b).map_or_else(|| "?".into(), |(_, p)| format::vector(p, self.notation));
                let back = self.in_place(w, op);
                let text = format!("-{down} {} = -{down}·{p} = {back}", unicode_name(&forward));
                NamedOperand { name, value: Shown::Text(text) }
            }
            Operand::Gravity => {
                NamedOperand { name: "g".into(), value: Shown::Text(Msg::GravityOperand.text(self.lang)) }
            }
            _ => return None,
        })
    }

    /// `w` with its values put in.
    pub fn put_in(&self, w: &Worked<T>) -> PutIn {
        if !w.has_operands() {
            return PutIn::default();
        }
        let rhs = print(&w.formula.rhs, Spelling::UNICODE_VALUES, &mut |op| self.in_place(w, op));
        let operands = w.operands.iter().filter_map(|(op, _)| self.named(w, op)).collect();
        PutIn { substituted: format!("= {rhs}"), operands }
    }
}
