//! The formula of a step with its numbers put in: `²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)` becomes
//! `= ²R₁([0, 0, 0.5] + (-0.3)·[0, 0, 1])`, with `²R₁` written out below.
//!
//! One function per family of equations (angular velocity, angular acceleration, linear
//! acceleration, centre-of-mass acceleration, Newton, Euler, force balance, moment balance,
//! joint torque, initialization), each covering the notes' revolute and prismatic forms and
//! Craig's. The operands are read from the [`Trace`] (earlier steps, `geometry`) and from the
//! model and state the recursion ran on; nothing here computes a dynamic quantity. Vectors
//! and scalars are substituted in place; rotation and inertia matrices are named in the
//! formula and written out as operands.
//!
//! Generic over the scalar: the symbolic trace renders the same way, its operands closed forms.

use super::format::{self, Notation, Show, sub, sup};
use crate::dynamics::{Convention, Craig, Equation, Init, JointState, Quantity, Robot, Scalar, Step, Trace};
use crate::i18n::{Lang, Msg};
use nalgebra::{Matrix3, Vector3};

/// What the recursion ran on and what it computed.
pub struct Sheet<'a, T> {
    pub robot: &'a Robot<T>,
    pub state: &'a JointState<T>,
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
pub struct Operand {
    pub name: String,
    pub value: Shown,
}

/// The formula with numbers: the right-hand side, and the operands it names.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Worked {
    /// `= …`, or empty when there is nothing to put in (ω₀ = 0).
    pub substituted: String,
    pub operands: Vec<Operand>,
}

const Z: &str = "[0, 0, 1]";

impl<T: Scalar + Show> Sheet<'_, T> {
    fn vector(&self, v: &Vector3<T>) -> String {
        format::vector(v, self.notation)
    }

    fn matrix(&self, m: &Matrix3<T>) -> Shown {
        Shown::Matrix(std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)].show(self.notation))))
    }

    /// The value of `quantity` expressed in `frame` (unique in a trace), as text.
    fn get(&self, quantity: Quantity, frame: usize) -> String {
        self.trace
            .steps
            .iter()
            .find(|s| s.quantity == quantity && s.frame == frame)
            .map_or_else(|| "?".into(), |s| format::value(&s.value, self.notation))
    }

    fn transform(&self, i: usize) -> Option<&(Matrix3<T>, Vector3<T>)> {
        i.checked_sub(1).and_then(|k| self.trace.geometry.get(k))
    }

    /// ^{i-1}P_i.
    fn p(&self, i: usize) -> String {
        self.transform(i).map_or_else(|| "?".into(), |(_, p)| self.vector(p))
    }

    /// ^iR_{i-1} = (^{i-1}R_i)ᵀ, written out.
    fn rotation_down(&self, i: usize) -> Operand {
        let name = format!("{} = ({})ᵀ", rot(i, i.saturating_sub(1)), rot(i.saturating_sub(1), i));
        Operand { name, value: self.transform(i).map_or(Shown::Text("?".into()), |(r, _)| self.matrix(&r.transpose())) }
    }

    /// ^{i-1}R_i, written out.
    fn rotation_up(&self, i: usize) -> Operand {
        let name = rot(i.saturating_sub(1), i);
        Operand { name, value: self.transform(i).map_or(Shown::Text("?".into()), |(r, _)| self.matrix(r)) }
    }

    fn joint_rate(&self, v: &[T], i: usize) -> String {
        i.checked_sub(1).and_then(|k| v.get(k)).map_or_else(|| "?".into(), |x| x.factor(self.notation))
    }

    fn link_data<R>(&self, i: usize, f: impl Fn(&crate::dynamics::Link<T>) -> R) -> Option<R> {
        i.checked_sub(1).and_then(|k| self.robot.links.get(k)).map(f)
    }
}

/// `²R₁`.
fn rot(up: usize, down: usize) -> String {
    format!("{}R{}", sup(up), sub(down))
}

fn worked(substituted: String, operands: Vec<Operand>) -> Worked {
    Worked { substituted, operands }
}

/// Step `k` of the trace with its numbers put in, or `None` past the end.
pub fn substitute<T: Scalar + Show>(sheet: &Sheet<T>, k: usize) -> Option<Worked> {
    let step = sheet.trace.steps.get(k)?;
    let w = match step.equation {
        Equation::Init(init) => initialization(sheet, init),
        Equation::Notes(11 | 14) | Equation::Craig(Craig::OmegaRevolute | Craig::OmegaPrismatic) => {
            angular_velocity(sheet, step)
        }
        Equation::Notes(12 | 15) | Equation::Craig(Craig::OmegaDotRevolute | Craig::OmegaDotPrismatic) => {
            angular_acceleration(sheet, step)
        }
        Equation::Notes(13 | 16) | Equation::Craig(Craig::VDotRevolute | Craig::VDotPrismatic) => {
            linear_acceleration(sheet, step)
        }
        Equation::Notes(17) | Equation::Craig(Craig::VcDot) => centre_of_mass(sheet, step),
        Equation::Notes(18) | Equation::Craig(Craig::Force) => newton(sheet, step),
        Equation::Notes(19) | Equation::Craig(Craig::Moment) => euler(sheet, step),
        Equation::Notes(20) | Equation::Craig(Craig::ForceBalance) => force_balance(sheet, step),
        Equation::Notes(21) | Equation::Craig(Craig::MomentBalance) => moment_balance(sheet, step),
        Equation::Notes(22 | 23) | Equation::Craig(Craig::TauRevolute | Craig::TauPrismatic) => torque(sheet, step),
        Equation::Notes(_) => Worked::default(),
    };
    Some(w)
}

/// §4.4: ω₀ = ω̇₀ = 0, v̇₀ = −g, and the load at the tip.
fn initialization<T: Scalar + Show>(s: &Sheet<T>, init: Init) -> Worked {
    let tip = &s.robot.tip;
    match init {
        Init::Omega | Init::OmegaDot => Worked::default(),
        Init::VDot => worked(
            format!("= -{}", s.vector(&s.robot.gravity)),
            vec![Operand { name: "g".into(), value: Shown::Text(Msg::GravityOperand.text(s.lang)) }],
        ),
        Init::TipForce => worked(format!("= {}", s.vector(&tip.force)), vec![]),
        Init::TipMoment => match s.robot.convention {
            Convention::Standard => worked(
                format!("= {} + {} × {}", s.vector(&tip.moment), s.vector(&tip.position), s.vector(&tip.force)),
                vec![],
            ),
            // Craig applies the tip position in the moment balance of link n.
            Convention::Modified => worked(format!("= {}", s.vector(&tip.moment)), vec![]),
        },
    }
}

/// (11), (14), Craig's outward ω.
fn angular_velocity<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let r = rot(i, i.saturating_sub(1));
    let w = s.get(Quantity::Omega, i.saturating_sub(1));
    let qd = s.joint_rate(&s.state.qd, i);
    let text = match step.equation {
        Equation::Notes(11) => format!("= {r}({w} + {qd}·{Z})"),
        Equation::Craig(Craig::OmegaRevolute) => format!("= {r}·{w} + {qd}·{Z}"),
        _ => format!("= {r}·{w}"),
    };
    worked(text, vec![s.rotation_down(i)])
}

/// (12), (15), Craig's outward ω̇.
fn angular_acceleration<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let r = rot(i, i.saturating_sub(1));
    let (w, wd) = (s.get(Quantity::Omega, i.saturating_sub(1)), s.get(Quantity::OmegaDot, i.saturating_sub(1)));
    let (qd, qdd) = (s.joint_rate(&s.state.qd, i), s.joint_rate(&s.state.qdd, i));
    let text = match step.equation {
        Equation::Notes(12) => format!("= {r}({wd} + {qdd}·{Z} + {w} × {qd}·{Z})"),
        Equation::Craig(Craig::OmegaDotRevolute) => format!("= {r}·{wd} + {r}·{w} × {qd}·{Z} + {qdd}·{Z}"),
        _ => format!("= {r}·{wd}"),
    };
    worked(text, vec![s.rotation_down(i)])
}

/// (13), (16), Craig's outward v̇.
fn linear_acceleration<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let r = rot(i, i.saturating_sub(1));
    let p = s.p(i);
    let (qd, qdd) = (s.joint_rate(&s.state.qd, i), s.joint_rate(&s.state.qdd, i));
    let operands = vec![s.rotation_down(i)];
    match step.equation {
        Equation::Notes(eq) => {
            let vd = s.get(Quantity::VDot, i.saturating_sub(1));
            let (w, wd) = (s.get(Quantity::Omega, i), s.get(Quantity::OmegaDot, i));
            let mut text = format!("= {r}·{vd} + {wd} × {r}·{p} + {w} × ({w} × {r}·{p})");
            if eq == 16 {
                text += &format!(" + 2·{w} × {r}·{qd}·{Z} + {r}·{qdd}·{Z}");
            }
            worked(text, operands)
        }
        _ => {
            let prev = i.saturating_sub(1);
            let (w, wd, vd) =
                (s.get(Quantity::Omega, prev), s.get(Quantity::OmegaDot, prev), s.get(Quantity::VDot, prev));
            let mut text = format!("= {r}({wd} × {p} + {w} × ({w} × {p}) + {vd})");
            if step.equation == Equation::Craig(Craig::VDotPrismatic) {
                text += &format!(" + 2·{} × {qd}·{Z} + {qdd}·{Z}", s.get(Quantity::Omega, i));
            }
            worked(text, operands)
        }
    }
}

/// (17), Craig's v̇c.
fn centre_of_mass<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let pc = s.link_data(i, |l| s.vector(&l.p_c())).unwrap_or_else(|| "?".into());
    let (w, wd, vd) = (s.get(Quantity::Omega, i), s.get(Quantity::OmegaDot, i), s.get(Quantity::VDot, i));
    let text = match step.equation {
        Equation::Notes(_) => format!("= {vd} + {wd} × {pc} + {w} × ({w} × {pc})"),
        _ => format!("= {wd} × {pc} + {w} × ({w} × {pc}) + {vd}"),
    };
    worked(text, vec![])
}

/// (18): F = m v̇c.
fn newton<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let m = s.link_data(i, |l| l.mass().factor(s.notation)).unwrap_or_else(|| "?".into());
    worked(format!("= {m}·{}", s.get(Quantity::VcDot, i)), vec![])
}

/// (19): N = I ω̇ + ω × I ω.
fn euler<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let name = crate::dynamics::latex_to_unicode(&format!("^{{c{i}}}I_{{{i}}}"));
    let (w, wd) = (s.get(Quantity::Omega, i), s.get(Quantity::OmegaDot, i));
    let inertia = s.link_data(i, |l| s.matrix(&l.inertia())).unwrap_or(Shown::Text("?".into()));
    worked(format!("= {name}·{wd} + {w} × {name}·{w}"), vec![Operand { name, value: inertia }])
}

/// Craig: ^iR_{i+1} and ^iP_{i+1} of the next link, or the tip frame {n+1} (parallel to {n}).
fn next_frame<T: Scalar + Show>(s: &Sheet<T>, i: usize) -> (Operand, String) {
    let name = rot(i, i + 1);
    match s.trace.geometry.get(i) {
        Some((r, p)) => (Operand { name, value: s.matrix(r) }, s.vector(p)),
        None => (
            Operand { name, value: Shown::Text(Msg::TipFrame { tip: i + 1, last: i }.text(s.lang)) },
            s.vector(&s.robot.tip.position),
        ),
    }
}

/// (20), Craig's inward f.
fn force_balance<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let force = s.get(Quantity::F, i);
    match step.equation {
        Equation::Notes(_) => {
            let r = rot(i.saturating_sub(1), i);
            worked(format!("= {r}({force} + {})", s.get(Quantity::f, i)), vec![s.rotation_up(i)])
        }
        _ => {
            let (r, _) = next_frame(s, i);
            let text = format!("= {}·{} + {force}", r.name, s.get(Quantity::f, i + 1));
            worked(text, vec![r])
        }
    }
}

/// (21), Craig's inward n.
fn moment_balance<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let i = step.link;
    let pc = s.link_data(i, |l| s.vector(&l.p_c())).unwrap_or_else(|| "?".into());
    let moment = s.get(Quantity::N, i);
    match step.equation {
        Equation::Notes(_) => {
            let prev = i.saturating_sub(1);
            let (up, down) = (rot(prev, i), rot(i, prev));
            let (f_prev, f_i, n_i) = (s.get(Quantity::f, prev), s.get(Quantity::f, i), s.get(Quantity::n, i));
            // ^iP_{i-1} = −^iR_{i-1} ^{i-1}P_i: where joint i sits in frame {i}.
            let back = s.transform(i).map_or_else(|| "?".into(), |(r, p)| s.vector(&-(r.transpose() * p)));
            let p_back = format!("{}P{}", sup(i), sub(prev));
            let text = format!("= {up}[{moment} + {n_i} + ({pc} - {back}) × {down}·{f_prev} - {pc} × {f_i}]");
            let operands = vec![
                s.rotation_up(i),
                Operand {
                    name: p_back,
                    value: Shown::Text(format!("-{down} {}P{} = -{down}·{} = {back}", sup(prev), sub(i), s.p(i))),
                },
                Operand { name: down, value: Shown::Text(format!("({up})ᵀ")) },
            ];
            worked(text, operands)
        }
        _ => {
            let (r, p_next) = next_frame(s, i);
            let (f_next, n_next) = (s.get(Quantity::f, i + 1), s.get(Quantity::n, i + 1));
            let force = s.get(Quantity::F, i);
            let text = format!("= {moment} + {}·{n_next} + {pc} × {force} + {p_next} × {}·{f_next}", r.name, r.name);
            worked(text, vec![r])
        }
    }
}

/// (22), (23), Craig's τ: the joint axis component of n (revolute) or f (prismatic).
fn torque<T: Scalar + Show>(s: &Sheet<T>, step: &Step<T>) -> Worked {
    let quantity = match step.equation {
        Equation::Notes(23) | Equation::Craig(Craig::TauPrismatic) => Quantity::f,
        _ => Quantity::n,
    };
    worked(format!("= {}ᵀ·{Z}", s.get(quantity, step.frame)), vec![])
}
