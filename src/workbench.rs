//! A robot ready to run: model + parameter overrides + loads + joint state → the numeric arm,
//! its symbolic twin, the trace of the recursion and the frames' poses.
//!
//! [`Inputs`] is what a person typed (the state flags of `trace`, `derive`, `check` and the
//! stepper, as plain text: the command line parses its flags into it); [`Workbench::new`]
//! reads it against a robot model. Every "number typed by a person" (`--q` lists, `--set`,
//! `--gravity`, the stepper's editor, a lesson's front matter) is read by [`number`]: a
//! plain decimal as the f64 it writes, else an expression over `pi` and the parameters.
//! Where such a number must be exact (the symbolic arm, a parameter), it is the decimal as
//! written when that reads as the same double, else the double's shortest decimal
//! ([`Rational::from_float_text`], the one f64 → exact converter).

use crate::dynamics::kinematics::{self, Pose};
use crate::dynamics::{JointKind, JointState, Robot, Trace, trace};
use crate::i18n::{InputMsg, Lang};
use crate::report::display::top_level_commas;
use crate::robot::RobotModel;
use crate::symbolic::{EvalError, Expr, ParseContext, ParseError, Rational, Symbol, parse};
use nalgebra::Vector3;

/// The state flags as typed: each list a comma-separated text of numbers or expressions.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Joint positions q (`pi/4,-0.5`).
    pub q: Option<String>,
    /// Joint velocities q̇.
    pub qd: Option<String>,
    /// Joint accelerations q̈.
    pub qdd: Option<String>,
    /// Revolute-joint values of q, q̇, q̈ are in degrees.
    pub deg: bool,
    /// Parameter overrides `NAME=VALUE`, applied in turn.
    pub set: Vec<String>,
    /// Gravity acceleration in frame {0}: `X,Y,Z` (default: the robot file's).
    pub gravity: Option<String>,
    /// Force the last link exerts on the environment, in the last frame (^n f_n).
    pub tip_force: Option<String>,
    /// Moment the last link exerts on the environment, in the last frame (^n n_n).
    pub tip_moment: Option<String>,
}

/// A value typed by a person that is refused: the message (naming the flag or field) and a hint.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{message}{}", hint.as_ref().map(|h| format!("\n  hint: {h}")).unwrap_or_default())]
pub struct InputError {
    /// What is wrong, naming the flag or field.
    pub message: String,
    /// What would read, when there is something to suggest.
    pub hint: Option<String>,
}

impl InputError {
    fn new(message: impl Into<String>) -> InputError {
        InputError { message: message.into(), hint: None }
    }

    fn hint(mut self, hint: impl Into<String>) -> InputError {
        self.hint = Some(hint.into());
        self
    }
}

/// Why a typed number does not read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum NumberError {
    /// Not a number nor an expression over `pi` and the parameters (the parser's place and message).
    #[error("{0}")]
    Syntax(ParseError),
    /// It reads, but its value is undefined (a name without a value, a division by zero).
    #[error("`{text}`: {why}")]
    Undefined {
        /// What was typed.
        text: String,
        /// Why it has no value.
        why: EvalError,
    },
    /// It reads, but its value is ±∞ or NaN.
    #[error("`{text}` is {value}, not a finite number")]
    NotFinite {
        /// What was typed.
        text: String,
        /// Its value: ±∞ or NaN.
        value: f64,
    },
}

/// A number typed by a person: a plain decimal is the f64 it writes (`1e-39`, 17 digits, no
/// exact rational needed); anything else is an expression over `pi` and `model`'s parameters
/// (`pi/4`, `l1/2`), evaluated with their current values.
///
/// # Errors
/// A syntax error (with its character index in `text`, leading blanks ignored), an undefined
/// or infinite value.
pub fn number(text: &str, model: &RobotModel) -> Result<f64, NumberError> {
    let text = text.trim();
    if let Ok(x) = text.parse::<f64>()
        && x.is_finite()
        && text.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.')
    {
        return Ok(x);
    }
    let ctx = ParseContext { parameters: parameter_names(model), joints: vec![] };
    let expr = parse(text, &ctx).map_err(NumberError::Syntax)?;
    let value = expr
        .eval(&|s| match s {
            Symbol::Param(p) => model.parameter(p),
            _ => None,
        })
        .map_err(|why| NumberError::Undefined { text: text.to_string(), why })?;
    if value.is_finite() { Ok(value) } else { Err(NumberError::NotFinite { text: text.to_string(), value }) }
}

fn parameter_names(model: &RobotModel) -> Vec<String> {
    model.parameters.iter().map(|p| p.name.clone()).collect()
}

/// The value at byte `start` of `whole` (all of `--q`'s list, say), which is `text`, for
/// `flag`. A syntax error shows the whole list, with the caret under the character at fault.
fn number_in(whole: &str, start: usize, text: &str, flag: &str, model: &RobotModel) -> Result<f64, InputError> {
    number(text, model).map_err(|e| match e {
        NumberError::Syntax(mut e) => {
            e.input = whole.to_string();
            e.at += whole[..start].chars().count() + (text.chars().count() - text.trim_start().chars().count());
            let hint = e.hint.take().unwrap_or_else(|| {
                let lang = Lang::detect(None);
                let names = parameter_names(model);
                let names = if names.is_empty() { InputMsg::NoNames.text(lang) } else { names.join(", ") };
                InputMsg::ValueRule { names: &names }.text(lang)
            });
            InputError::new(format!("{flag}: {e}")).hint(hint)
        }
        other => InputError::new(format!("{flag}: {other}")),
    })
}

/// One value for `flag` (`--time 2`).
///
/// # Errors
/// As [`number`], the message naming `flag`.
pub fn flag_number(text: &str, flag: &str, model: &RobotModel) -> Result<f64, InputError> {
    number_in(text, 0, text, flag, model)
}

fn list(text: &str, flag: &str, expected: usize, model: &RobotModel) -> Result<Vec<f64>, InputError> {
    let (parts, _) = top_level_commas(text);
    if parts.len() != expected {
        let lang = Lang::detect(None);
        let values = vec!["0"; expected].join(",");
        return Err(InputError::new(InputMsg::Count { flag, found: parts.len(), expected }.text(lang))
            .hint(InputMsg::ForExample { flag, values: &values }.text(lang)));
    }
    parts.iter().map(|&(start, part)| number_in(text, start, part, flag, model)).collect()
}

/// One value per joint from a flag such as `--q` or `--from`; revolute ones from degrees with `deg`.
///
/// # Errors
/// A wrong count or a value that is not a finite number (the caret under it).
pub fn joint_values(text: &str, flag: &str, model: &RobotModel, deg: bool) -> Result<Vec<f64>, InputError> {
    let mut values = list(text, flag, model.dof(), model)?;
    if deg {
        for (v, kind) in values.iter_mut().zip(model.joint_kinds()) {
            if kind == JointKind::Revolute {
                *v = v.to_radians();
            }
        }
    }
    Ok(values)
}

/// `NAME=VALUE` overrides (`--set`), each in turn, then the physical checks again.
///
/// # Errors
/// A malformed pair, an unknown name, or a value that makes the robot unphysical.
pub fn apply_overrides(model: &mut RobotModel, set: &[String]) -> Result<(), InputError> {
    let lang = Lang::detect(None);
    for pair in set {
        let Some((name, written)) = pair.split_once('=') else {
            return Err(InputError::new(InputMsg::NotAPair { pair }.text(lang)).hint(InputMsg::PairExample.text(lang)));
        };
        let name = name.trim();
        if model.parameter(name).is_none() {
            return Err(unknown_parameter(model, name));
        }
        let value = flag_number(written, &format!("--set {name}"), model)?;
        model.set_parameter_as_written(name, value, written).map_err(|e| InputError::new(format!("--set: {e}")))?;
    }
    let given = || InputMsg::CheckSet { given: &set.join(", ") }.text(lang);
    model.check_physics().map_err(|(link, message)| {
        InputError::new(InputMsg::PhysicsWithSet { link, why: &lang.pick(&message) }.text(lang)).hint(given())
    })?;
    match not_finite(model) {
        Some(key) => Err(InputError::new(InputMsg::NotFiniteWithSet { key: &key }.text(lang)).hint(given())),
        None => Ok(()),
    }
}

/// `--set NAME=…` for a name the robot does not have: the near one, and all of them.
fn unknown_parameter(model: &RobotModel, name: &str) -> InputError {
    let names: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
    let lang = Lang::detect(None);
    let near = crate::suggest::nearest(name, names.iter().copied());
    let all = if names.is_empty() { InputMsg::NoNames.text(lang) } else { names.join(", ") };
    InputError::new(InputMsg::NoParameter { robot: &model.id, name }.text(lang))
        .hint(InputMsg::Parameters { near, all: &all }.text(lang))
}

/// The first constant of the robot that is not a finite number with the current
/// parameters (`links[2].a` of `1/(l1 - 1)` at l1 = 1), as a key.
fn not_finite(model: &RobotModel) -> Option<String> {
    let bad = |e: &Expr| !model.evaluate(e).is_finite();
    for (k, l) in model.links.iter().enumerate() {
        let named = [("theta", &l.theta), ("d", &l.d), ("a", &l.a), ("alpha", &l.alpha), ("mass", &l.mass)];
        let vectors = l.p_c.iter().map(|e| ("com", e)).chain(l.inertia.iter().flatten().map(|e| ("inertia", e)));
        if let Some((name, _)) = named.into_iter().chain(vectors).find(|(_, e)| bad(e)) {
            return Some(format!("links[{}].{name}", k + 1));
        }
    }
    let tip = &model.tip;
    let vectors = [
        ("gravity", &model.gravity),
        ("tip.force", &tip.force),
        ("tip.moment", &tip.moment),
        ("tip.position", &tip.position),
    ];
    vectors.into_iter().find(|(_, v)| v.iter().any(bad)).map(|(key, _)| key.into())
}

/// A vector typed in place of the robot file's (`--gravity 0,0,-9.81`): its value, and the
/// same exactly (each component as written when that reads as the same double).
#[derive(Clone, Debug, PartialEq)]
pub struct Load {
    /// The vector as doubles.
    pub value: Vector3<f64>,
    /// The same exactly: each component as written when that reads as the same double.
    pub exact: Vector3<Expr>,
}

impl Load {
    /// An `X,Y,Z` flag.
    ///
    /// # Errors
    /// Not three values, or one that does not read.
    fn read(text: &str, flag: &str, model: &RobotModel) -> Result<Load, InputError> {
        let v = list(text, flag, 3, model)?;
        let (parts, _) = top_level_commas(text);
        let exact = |k: usize| {
            let written = parts.get(k).map_or("", |p| p.1);
            Rational::from_float_text(v[k], written).map_or_else(Expr::undefined, Expr::num)
        };
        Ok(Load { value: Vector3::new(v[0], v[1], v[2]), exact: Vector3::new(exact(0), exact(1), exact(2)) })
    }
}

/// The loads typed in place of the robot file's: gravity and the tip's force and moment.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Loads {
    /// `--gravity`: g in frame {0}.
    pub gravity: Option<Load>,
    /// `--tip-force`: the force the last link exerts on the environment, in the last frame.
    pub tip_force: Option<Load>,
    /// `--tip-moment`: the moment the last link exerts on the environment, in the last frame.
    pub tip_moment: Option<Load>,
}

/// A robot with its overrides in a joint state, and what the recursion makes of it: the
/// numeric arm as run, its trace and the poses of frames {0} … {n}, kept current by every
/// change (never computed per look).
#[derive(Clone, Debug)]
pub struct Workbench {
    model: RobotModel,
    loads: Loads,
    gravity_on: bool,
    state: JointState<f64>,
    robot: Robot<f64>,
    trace: Trace<f64>,
    poses: Vec<Pose<f64>>,
}

impl Workbench {
    /// `model` with `inputs` applied: `set` first, then the loads and the state (the model's
    /// default where a list is not given).
    ///
    /// # Errors
    /// A malformed value, an unknown parameter, a wrong count, a physically invalid override.
    pub fn new(mut model: RobotModel, inputs: &Inputs) -> Result<Workbench, InputError> {
        apply_overrides(&mut model, &inputs.set)?;
        let read = |text: &Option<String>, flag| text.as_deref().map(|t| Load::read(t, flag, &model)).transpose();
        let loads = Loads {
            gravity: read(&inputs.gravity, "--gravity")?,
            tip_force: read(&inputs.tip_force, "--tip-force")?,
            tip_moment: read(&inputs.tip_moment, "--tip-moment")?,
        };
        let mut state = model.default_state();
        for (flag, text, slot) in [
            ("--q", &inputs.q, &mut state.q),
            ("--qd", &inputs.qd, &mut state.qd),
            ("--qdd", &inputs.qdd, &mut state.qdd),
        ] {
            if let Some(text) = text {
                *slot = joint_values(text, flag, &model, inputs.deg)?;
            }
        }
        Ok(Workbench::with_loads(model, loads, state))
    }

    /// `model` as its file gives it, in `state`.
    pub fn at(model: RobotModel, state: JointState<f64>) -> Workbench {
        Workbench::with_loads(model, Loads::default(), state)
    }

    fn with_loads(model: RobotModel, loads: Loads, state: JointState<f64>) -> Workbench {
        let mut bench = Workbench {
            robot: model.numeric(),
            model,
            loads,
            gravity_on: true,
            state,
            trace: Trace::with_capacity(0),
            poses: Vec::new(),
        };
        bench.recompute();
        bench
    }

    /// The robot model, parameters overridden.
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The loads typed in place of the file's.
    pub fn loads(&self) -> &Loads {
        &self.loads
    }

    /// The numeric arm as the recursion runs it (gravity zero when it is off).
    pub fn robot(&self) -> &Robot<f64> {
        &self.robot
    }

    /// q, q̇, q̈.
    pub fn state(&self) -> &JointState<f64> {
        &self.state
    }

    /// The recursion's every step for [`Workbench::robot`] in [`Workbench::state`].
    pub fn trace(&self) -> &Trace<f64> {
        &self.trace
    }

    /// Frames {0} … {n} in the base frame.
    pub fn poses(&self) -> &[Pose<f64>] {
        &self.poses
    }

    /// Gravity is on (the stepper's `g` turns it off).
    pub fn gravity_on(&self) -> bool {
        self.gravity_on
    }

    /// The gravity the arm has when gravity is on (the file's, or the typed one).
    pub fn gravity(&self) -> Vector3<f64> {
        self.loads.gravity.as_ref().map_or_else(|| self.model.numeric().gravity, |g| g.value)
    }

    /// The arm with its parameters as symbols and the typed loads exact (gravity zero when it is off).
    pub fn symbolic_robot(&self) -> Robot<Expr> {
        let mut robot = self.model.symbolic();
        if let Some(g) = &self.loads.gravity {
            robot.gravity = g.exact.clone();
        }
        if let Some(f) = &self.loads.tip_force {
            robot.tip.force = f.exact.clone();
        }
        if let Some(m) = &self.loads.tip_moment {
            robot.tip.moment = m.exact.clone();
        }
        if !self.gravity_on {
            robot.gravity = Vector3::zeros();
        }
        robot
    }

    /// Gravity on or off (the trace is run again).
    pub fn set_gravity_on(&mut self, on: bool) {
        self.gravity_on = on;
        self.recompute();
    }

    /// The arm in `state` (the trace is run again).
    pub fn set_state(&mut self, state: JointState<f64>) {
        self.state = state;
        self.recompute();
    }

    /// Changes the state in place, then runs the trace again.
    pub fn edit_state(&mut self, edit: impl FnOnce(&mut JointState<f64>)) {
        edit(&mut self.state);
        self.recompute();
    }

    /// Replaces the model (a parameter changed and checked by the caller), then runs the trace again.
    pub fn set_model(&mut self, model: RobotModel) {
        self.model = model;
        self.recompute();
    }

    /// Runs the recursion and the forward kinematics for the current model, loads and state.
    fn recompute(&mut self) {
        let mut robot = self.model.numeric();
        if let Some(g) = &self.loads.gravity {
            robot.gravity = g.value;
        }
        if let Some(f) = &self.loads.tip_force {
            robot.tip.force = f.value;
        }
        if let Some(m) = &self.loads.tip_moment {
            robot.tip.moment = m.value;
        }
        if !self.gravity_on {
            robot.gravity = Vector3::zeros();
        }
        self.trace = trace(&robot, &self.state);
        self.poses = kinematics::frames(&robot, &self.state.q);
        self.robot = robot;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::resolve;

    fn planar() -> RobotModel {
        resolve("planar2r").expect("bundled")
    }

    #[test]
    fn typed_numbers_are_decimals_or_expressions() {
        let m = planar();
        assert_eq!(number(" 1e-39 ", &m), Ok(1e-39));
        assert_eq!(number("pi/4", &m), Ok(std::f64::consts::FRAC_PI_4));
        assert_eq!(number("l1/2", &m), Ok(m.parameter("l1").unwrap() / 2.0));
        assert!(matches!(number("1/0", &m), Err(NumberError::Syntax(_) | NumberError::Undefined { .. })));
        assert!(matches!(number("pi/", &m), Err(NumberError::Syntax(e)) if e.at == 3));
    }

    #[test]
    fn a_typed_load_is_exact_as_written() {
        let inputs = Inputs { gravity: Some("0, 0.30929618394737326, -9.81".into()), ..Inputs::default() };
        let bench = Workbench::new(planar(), &inputs).expect("reads");
        let g = &bench.symbolic_robot().gravity;
        assert_eq!(g[1], Expr::num(Rational::from_decimal("0.30929618394737326").unwrap()));
        assert_eq!(g[2], Expr::num(Rational::new(-981, 100).unwrap()));
        assert_eq!(bench.robot().gravity, Vector3::new(0.0, 0.30929618394737326, -9.81));
    }
}
