//! A loaded robot: every constant an expression over named parameters, so that it becomes
//! a `Robot<f64>` (parameters substituted) or a `Robot<Expr>` (parameters kept as symbols).

use super::error::Warning;
use crate::dynamics::{Convention, JointKind, JointState, Link, Robot, Scalar, Tip, link_transform};
use crate::i18n::FileMsg;
use crate::symbolic::{Expr, Rational, Symbol};
use nalgebra::{Matrix3, SymmetricEigen, Vector3};

/// A named parameter and its number.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// The parameter's name, as the file's expressions use it.
    pub name: String,
    /// Its value as a double.
    pub value: f64,
    /// The value as written, exactly (`0.30929618394737326`, `pi/2`): what closed forms use.
    pub exact: Expr,
    /// Byte offset in the file (keeps the file's order).
    pub(crate) offset: usize,
}

#[derive(Clone, Debug, PartialEq)]
/// One link of a robot file, its constants kept as expressions over the parameters.
pub struct LinkModel {
    /// The link's name in each language, if the file gives one.
    pub name: Option<crate::i18n::Texts>,
    /// Revolute or prismatic.
    pub joint: JointKind,
    /// θ's constant part.
    pub theta: Expr,
    /// d's constant part.
    pub d: Expr,
    /// a (aᵢ standard, aᵢ₋₁ modified).
    pub a: Expr,
    /// α (αᵢ standard, αᵢ₋₁ modified).
    pub alpha: Expr,
    /// mᵢ.
    pub mass: Expr,
    /// ^iP_ci.
    pub p_c: [Expr; 3],
    /// ^{ci}I_i, symmetric.
    pub inertia: [[Expr; 3]; 3],
    /// The joint's range (lo, hi), if the file gives one.
    pub qlim: Option<(f64, f64)>,
}

#[derive(Clone, Debug, PartialEq)]
/// A robot file's `[state]`: the state the stepper and `trace` start from.
pub struct StateModel {
    /// q, one expression per joint.
    pub q: Vec<Expr>,
    /// q̇.
    pub qd: Vec<Expr>,
    /// q̈.
    pub qdd: Vec<Expr>,
}

#[derive(Clone, Debug, PartialEq)]
/// A robot file's `[tip]` load, in frame {n}.
pub struct TipModel {
    /// f_tip.
    pub force: [Expr; 3],
    /// n_tip.
    pub moment: [Expr; 3],
    /// ⁿP_tip, where the load acts.
    pub position: [Expr; 3],
}

/// A robot as described by its file.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotModel {
    /// The bundled id (`planar2r`) or the file's stem.
    pub id: String,
    /// Where it came from, for messages.
    pub file: String,
    /// The robot's name in each language, as its file gives it.
    pub name: crate::i18n::Texts,
    /// One line about the arm, in each language.
    pub summary: crate::i18n::Texts,
    /// Where its data come from (a textbook, a datasheet).
    pub source: String,
    /// Standard or modified DH.
    pub convention: Convention,
    /// The file's `[parameters]`, in order.
    pub parameters: Vec<Parameter>,
    /// g in the base frame.
    pub gravity: [Expr; 3],
    /// Links 1 … n.
    pub links: Vec<LinkModel>,
    /// The file's `[state]`, if any.
    pub state: Option<StateModel>,
    /// The tip load (zero if the file gives none).
    pub tip: TipModel,
    /// The file's floats read as the exact values they mean, in the file's order (empty for a
    /// file read with [`Floats::Literal`]), for a notice.
    pub readings: Vec<Reading>,
}

/// How a robot file's floats are read.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Floats {
    /// A float that is, within two units in its last place, kπ/m (m ≤ 12, |k/m| ≤ 4) or a
    /// decimal of at most 10 significant digits is that exact value (`1.5707963267948966` is
    /// π/2, `0.43180000000000002` is 0.4318); any other is the decimal as written.
    #[default]
    Exact,
    /// Every float is the decimal as written.
    Literal,
}

/// A float of the file read as the exact value it means.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Reading {
    /// Its key (`links[1].alpha`).
    pub key: String,
    /// The number as written.
    pub written: String,
    /// The value it was read as (`π/2`, `0.4318`).
    pub exact: String,
}

impl RobotModel {
    /// The number of joints n.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// `RRP`, …
    pub fn joints(&self) -> String {
        self.links.iter().map(|l| l.joint.letter()).collect()
    }

    /// Each joint's kind, from the base.
    pub fn joint_kinds(&self) -> Vec<JointKind> {
        self.links.iter().map(|l| l.joint).collect()
    }

    /// The value of parameter `name`, if the robot has it.
    pub fn parameter(&self, name: &str) -> Option<f64> {
        self.parameters.iter().find(|p| p.name == name).map(|p| p.value)
    }

    /// The value of a constant of the file, with the parameters' numbers.
    pub fn evaluate(&self, e: &Expr) -> f64 {
        // Loading checked that constants name only parameters, so every symbol has a value.
        e.eval(&|s| match s {
            Symbol::Param(p) => self.parameter(p),
            _ => None,
        })
        .unwrap_or(f64::NAN)
    }

    /// The robot with every constant of the file turned into a scalar by `constant` —
    /// the one way a `Robot<T>` is built from a file. sin and cos of α (and of a prismatic
    /// joint's θ) come from the exact expressions, so cos(π/2) is 0, not 6e-17.
    pub fn robot<T: Scalar>(&self, constant: &dyn Fn(&Expr) -> T) -> Robot<T> {
        let vector = |v: &[Expr; 3]| Vector3::new(constant(&v[0]), constant(&v[1]), constant(&v[2]));
        let links = self
            .links
            .iter()
            .map(|l| {
                let dh = [&l.theta, &l.d, &l.a, &l.alpha].map(constant);
                let inertia = Matrix3::from_fn(|r, c| constant(&l.inertia[r][c]));
                let exact = |angle: &Expr| (constant(&angle.sin()), constant(&angle.cos()));
                Link::new(l.joint, dh, constant(&l.mass), vector(&l.p_c), inertia)
                    .with_exact_trig(exact(&l.alpha), exact(&l.theta))
            })
            .collect();
        let tip = Tip {
            force: vector(&self.tip.force),
            moment: vector(&self.tip.moment),
            position: vector(&self.tip.position),
        };
        Robot { convention: self.convention, gravity: vector(&self.gravity), links, tip }
    }

    /// The robot with every parameter replaced by its number.
    pub fn numeric(&self) -> Robot<f64> {
        self.robot(&|e| self.evaluate(e))
    }

    /// The arm made of the first `k` links alone (no tip load), e.g. a SCARA's first three joints.
    pub fn first_links(&self, k: usize) -> RobotModel {
        let k = k.clamp(1, self.dof());
        let zero = || [Expr::zero(), Expr::zero(), Expr::zero()];
        let cut = |v: &[Expr]| v[..k].to_vec();
        RobotModel {
            id: format!("{}[1..{k}]", self.id),
            name: self.name.first_links(k),
            links: self.links[..k].to_vec(),
            state: self.state.as_ref().map(|s| StateModel { q: cut(&s.q), qd: cut(&s.qd), qdd: cut(&s.qdd) }),
            tip: TipModel { force: zero(), moment: zero(), position: zero() },
            ..self.clone()
        }
    }

    /// The robot with its parameters kept as symbols (`pi/2` stays exact, so cos α is 0).
    pub fn symbolic(&self) -> Robot<Expr> {
        self.robot(&Clone::clone)
    }

    /// The joint state as symbols: q_i, q̇_i, q̈_i.
    pub fn symbolic_state(&self) -> JointState<Expr> {
        let n = self.dof();
        JointState {
            q: (1..=n).map(Expr::q).collect(),
            qd: (1..=n).map(Expr::qd).collect(),
            qdd: (1..=n).map(Expr::qdd).collect(),
        }
    }

    /// Parameter values and a numeric state as an evaluation environment.
    pub fn env(&self, state: &JointState<f64>) -> crate::symbolic::Env {
        crate::symbolic::Env {
            parameters: self.parameters.iter().map(|p| (p.name.clone(), p.value)).collect(),
            q: state.q.clone(),
            qd: state.qd.clone(),
            qdd: state.qdd.clone(),
        }
    }

    /// The file's `[state]`, else the arm at rest at q = 0.
    pub fn default_state(&self) -> JointState<f64> {
        match &self.state {
            Some(s) => {
                let numbers = |v: &[Expr]| v.iter().map(|e| self.evaluate(e)).collect();
                JointState { q: numbers(&s.q), qd: numbers(&s.qd), qdd: numbers(&s.qdd) }
            }
            None => JointState::zeros(self.dof()),
        }
    }

    /// Sets parameter `name` to `value` (exactly, its shortest decimal).
    ///
    /// # Errors
    /// An unknown name, with the known ones and a near one.
    pub fn set_parameter(&mut self, name: &str, value: f64) -> Result<(), UnknownParameter> {
        self.set_parameter_as_written(name, value, "")
    }

    /// Sets parameter `name` to `value`, exactly as `written` where that is a decimal that
    /// reads as `value` (else its shortest decimal).
    ///
    /// # Errors
    /// An unknown name, with the known ones and a near one.
    pub fn set_parameter_as_written(&mut self, name: &str, value: f64, written: &str) -> Result<(), UnknownParameter> {
        if let Some(p) = self.parameters.iter_mut().find(|p| p.name == name) {
            p.value = value;
            p.exact = Rational::from_float_text(value, written).map_or_else(Expr::undefined, Expr::num);
            Ok(())
        } else {
            let known: Vec<String> = self.parameters.iter().map(|p| p.name.clone()).collect();
            let near = crate::suggest::nearest(name, known.iter().map(String::as_str)).map(str::to_string);
            Err(UnknownParameter { robot: self.id.clone(), name: name.to_string(), near, known })
        }
    }

    /// Physical errors: a negative mass, an inertia that is not positive semidefinite.
    ///
    /// # Errors
    /// `(link i, [pt, en] message)` for the first such link.
    pub fn check_physics(&self) -> Result<(), (usize, [String; 2])> {
        let robot = self.numeric();
        for (k, link) in robot.links.iter().enumerate() {
            if !link.mass().is_finite() || *link.mass() < 0.0 {
                return Err((k + 1, FileMsg::NegativeMass { mass: &link.mass().to_string() }.both()));
            }
            let inertia = link.inertia();
            if inertia.iter().any(|x| !x.is_finite()) {
                return Err((k + 1, FileMsg::InertiaNotFinite.both()));
            }
            let eigen = SymmetricEigen::new(*inertia).eigenvalues;
            let scale = inertia.abs().max().max(1e-300);
            if eigen.iter().any(|&e| e < -1e-12 * scale) {
                let moments = format!("{:.4}, {:.4}, {:.4}", eigen[0], eigen[1], eigen[2]);
                return Err((k + 1, FileMsg::NotSemidefinite { moments: &moments }.both()));
            }
        }
        Ok(())
    }

    /// Suspicious but usable data: principal moments that break the triangle inequality,
    /// a centre of mass far from its link (farther from the joint-to-joint segment than
    /// the segment's length and a tenth of the arm's reach).
    pub fn warnings(&self) -> Vec<Warning> {
        let robot = self.numeric();
        let segments: Vec<Vec<Vector3<f64>>> = (0..self.dof()).map(|k| self.link_segment(&robot, k)).collect();
        let length = |points: &[Vector3<f64>]| points.iter().map(nalgebra::Matrix::norm).fold(0.0, f64::max);
        let reach: f64 = segments.iter().map(|s| length(s)).sum();
        let mut warnings = Vec::new();
        for (k, link) in robot.links.iter().enumerate() {
            let mut moments: Vec<f64> = SymmetricEigen::new(*link.inertia()).eigenvalues.iter().copied().collect();
            moments.sort_by(f64::total_cmp);
            if moments[2] > (moments[0] + moments[1]) * (1.0 + 1e-9) + 1e-15 {
                warnings.push(Warning {
                    link: Some(k + 1),
                    message: FileMsg::Triangle { moments: [moments[0], moments[1], moments[2]] }.both(),
                });
            }
            let segment = &segments[k];
            let distance = segment.iter().map(|end| distance_to_segment(link.p_c(), end)).fold(f64::INFINITY, f64::min);
            let allowed = length(segment).max(0.1 * reach);
            if distance > allowed {
                warnings.push(Warning {
                    link: Some(k + 1),
                    message: FileMsg::FarCentre { distance, apart: length(segment), reach }.both(),
                });
            }
        }
        if robot.gravity.norm() == 0.0 {
            warnings.push(Warning { link: None, message: FileMsg::NoGravity.both() });
        }
        warnings
    }

    /// The joints whose q lies outside their `qlim`: (index from 0, q, (lowest, highest)).
    pub fn outside_limits(&self, q: &[f64]) -> Vec<(usize, f64, (f64, f64))> {
        self.links
            .iter()
            .zip(q)
            .enumerate()
            .filter_map(|(k, (link, &q))| link.qlim.filter(|&(lo, hi)| !(lo..=hi).contains(&q)).map(|r| (k, q, r)))
            .collect()
    }

    /// Where link k+1's other joint lies in its own frame, at the ends of its range: the
    /// link is the segment from the origin to each of these points.
    fn link_segment(&self, robot: &Robot<f64>, k: usize) -> Vec<Vector3<f64>> {
        let ends = |j: usize| -> Vec<f64> {
            match (robot.links[j].joint(), self.links[j].qlim) {
                (JointKind::Prismatic, Some((lo, hi))) => vec![lo, hi],
                _ => vec![0.0],
            }
        };
        match robot.convention {
            // Joint i sits at ^iP_{i-1} = −^iR_{i-1} ^{i-1}P_i.
            Convention::Standard => ends(k)
                .into_iter()
                .map(|q| {
                    let (r, p) = link_transform(robot.convention, &robot.links[k], &q);
                    -(r.transpose() * p)
                })
                .collect(),
            // Joint i+1 sits at ^iP_{i+1}; the last link reaches to the tip.
            Convention::Modified if k + 1 < robot.dof() => {
                ends(k + 1).into_iter().map(|q| link_transform(robot.convention, &robot.links[k + 1], &q).1).collect()
            }
            Convention::Modified => vec![robot.tip.position],
        }
    }
}

/// The distance from `point` to the segment from the origin to `end`.
fn distance_to_segment(point: &Vector3<f64>, end: &Vector3<f64>) -> f64 {
    let length2 = end.norm_squared();
    let t = if length2 > 0.0 { (point.dot(end) / length2).clamp(0.0, 1.0) } else { 0.0 };
    (point - end * t).norm()
}

/// `--set name=…` (or the stepper's editor) names no parameter of the robot.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("`{robot}` has no parameter `{name}`; {}its parameters: {}", near_hint(near.as_deref()), known_list(known))]
pub struct UnknownParameter {
    /// The robot's id.
    pub robot: String,
    /// The name asked for.
    pub name: String,
    /// The known name nearest to it, if one is near.
    pub near: Option<String>,
    /// The robot's parameters.
    pub known: Vec<String>,
}

fn near_hint(near: Option<&str>) -> String {
    near.map(|n| format!("did you mean `{n}`? ")).unwrap_or_default()
}

fn known_list(known: &[String]) -> String {
    if known.is_empty() { "none".into() } else { known.join(", ") }
}
