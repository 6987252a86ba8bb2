//! The state flags shared by `trace`, `derive`, `check` and the stepper:
//! `--q --qd --qdd --deg --set --gravity --tip-force --tip-moment`.

use super::CliError;
use crate::dynamics::{JointKind, JointState, Robot};
use crate::robot::RobotModel;
use crate::symbolic::{ParseContext, Symbol, parse};
use crate::words::count;
use nalgebra::Vector3;

#[derive(clap::Args, Debug, Clone, Default, PartialEq)]
pub struct StateArgs {
    /// Joint positions q: n comma-separated numbers or expressions (`pi/4,-0.5`).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Joint velocities q̇.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub qd: Option<String>,
    /// Joint accelerations q̈.
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub qdd: Option<String>,
    /// Read revolute-joint values of --q, --qd and --qdd in degrees.
    #[arg(long)]
    pub deg: bool,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Gravity acceleration in frame {0}: X,Y,Z (default: the robot file's).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub gravity: Option<String>,
    /// Force the last link exerts on the environment, in the last frame (the notes' ^n f_n): X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_force: Option<String>,
    /// Moment the last link exerts on the environment, in the last frame (^n n_n): X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_moment: Option<String>,
}

/// A robot ready to run: its model (parameters overridden), the numeric arm, the state.
#[derive(Clone, Debug)]
pub struct Setup {
    pub model: RobotModel,
    pub robot: Robot<f64>,
    pub state: JointState<f64>,
}

/// The value at byte `start` of `whole` (all of `--q`'s list, say), which is `text`: a number
/// or an expression over pi and the parameters. A syntax error shows the whole list, with
/// the caret under the character at fault.
fn number_in(whole: &str, start: usize, text: &str, flag: &str, model: &RobotModel) -> Result<f64, CliError> {
    // A number typed for a numeric run is an f64 as written (1e-39, 17 digits): no exact rational needed.
    if let Ok(x) = text.trim().parse::<f64>()
        && x.is_finite()
        && text.trim().starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '+' || c == '.')
    {
        return Ok(x);
    }
    let names: Vec<String> = model.parameters.iter().map(|p| p.name.clone()).collect();
    let ctx = ParseContext { parameters: names.clone(), joints: vec![] };
    let before = whole[..start].chars().count() + (text.chars().count() - text.trim_start().chars().count());
    let expr = parse(text.trim(), &ctx).map_err(|mut e| {
        e.input = whole.to_string();
        e.at += before;
        let hint = e.hint.take().unwrap_or_else(|| {
            let names = if names.is_empty() { "none".into() } else { names.join(", ") };
            format!("each value is a number or an expression over pi and the parameters ({names}), such as pi/4")
        });
        CliError::new(format!("{flag}: {e}")).hint(hint)
    })?;
    let value = expr.eval(&|s| match s {
        Symbol::Param(p) => model.parameter(p),
        _ => None,
    });
    match value {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(CliError::new(format!("{flag}: `{}` is {v}, not a finite number", text.trim()))),
        Err(e) => Err(CliError::new(format!("{flag}: `{}`: {e}", text.trim()))),
    }
}

/// One value typed on the command line.
pub(crate) fn number(text: &str, flag: &str, model: &RobotModel) -> Result<f64, CliError> {
    number_in(text, 0, text, flag, model)
}

fn list(text: &str, flag: &str, expected: usize, model: &RobotModel) -> Result<Vec<f64>, CliError> {
    let (parts, _) = crate::report::display::top_level_commas(text);
    if parts.len() != expected {
        let what = if expected == 3 {
            "3 components (x,y,z)".to_string()
        } else {
            format!("{}, one per joint", count(expected, "value", "values"))
        };
        return Err(CliError::new(format!(
            "{flag} has {}, but it needs {what}",
            count(parts.len(), "value", "values")
        ))
        .hint(format!("for example {flag} {}", vec!["0"; expected].join(","))));
    }
    parts.iter().map(|&(start, part)| number_in(text, start, part, flag, model)).collect()
}

fn vector(text: &str, flag: &str, model: &RobotModel) -> Result<Vector3<f64>, CliError> {
    let v = list(text, flag, 3, model)?;
    Ok(Vector3::new(v[0], v[1], v[2]))
}

impl StateArgs {
    /// Applies `--set` to the model, then builds the arm and the state.
    ///
    /// # Errors
    /// A malformed flag, an unknown parameter, a wrong count, a physically invalid override.
    pub fn setup(&self, mut model: RobotModel) -> Result<Setup, CliError> {
        apply_overrides(&mut model, &self.set)?;
        let mut robot = model.numeric();
        if let Some(g) = &self.gravity {
            robot.gravity = vector(g, "--gravity", &model)?;
        }
        if let Some(f) = &self.tip_force {
            robot.tip.force = vector(f, "--tip-force", &model)?;
        }
        if let Some(m) = &self.tip_moment {
            robot.tip.moment = vector(m, "--tip-moment", &model)?;
        }
        let mut state = model.default_state();
        for (flag, text, slot) in
            [("--q", &self.q, &mut state.q), ("--qd", &self.qd, &mut state.qd), ("--qdd", &self.qdd, &mut state.qdd)]
        {
            if let Some(text) = text {
                *slot = joint_values(text, flag, &model, self.deg)?;
            }
        }
        Ok(Setup { model, robot, state })
    }
}

/// One value per joint from a flag such as `--q` or `--from`; revolute ones from degrees with `deg`.
///
/// # Errors
/// A wrong count or a value that is not a finite number (the caret under it).
pub(crate) fn joint_values(text: &str, flag: &str, model: &RobotModel, deg: bool) -> Result<Vec<f64>, CliError> {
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

/// `--set NAME=VALUE`, each in turn, then the physical checks again.
///
/// # Errors
/// A malformed pair, an unknown name, or a value that makes the robot unphysical.
pub fn apply_overrides(model: &mut RobotModel, set: &[String]) -> Result<(), CliError> {
    for pair in set {
        let Some((name, written)) = pair.split_once('=') else {
            return Err(CliError::new(format!("--set {pair}: expected NAME=VALUE")).hint("for example --set m2=1.5"));
        };
        let name = name.trim();
        if model.parameter(name).is_none() {
            return Err(unknown_parameter(model, name));
        }
        let value = number(written, &format!("--set {name}"), model)?;
        model.set_parameter_as_written(name, value, written).map_err(|e| CliError::new(format!("--set: {e}")))?;
    }
    let given = || format!("check the values given with --set ({})", set.join(", "));
    model
        .check_physics()
        .map_err(|(link, message)| CliError::new(format!("with --set, link {link}: {}", message[1])).hint(given()))?;
    match not_finite(model) {
        Some(key) => Err(CliError::new(format!("with --set, {key} is not a finite number")).hint(given())),
        None => Ok(()),
    }
}

/// `--set NAME=…` for a name the robot does not have: the near one, and all of them.
fn unknown_parameter(model: &RobotModel, name: &str) -> CliError {
    let names: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
    let near = crate::suggest::nearest(name, names.iter().copied()).map(|n| format!("did you mean `{n}`? "));
    let all = if names.is_empty() { "none".to_string() } else { names.join(", ") };
    CliError::new(format!("--set: `{}` has no parameter `{name}`", model.id))
        .hint(format!("{}its parameters: {all}", near.unwrap_or_default()))
}

/// The first constant of the robot that is not a finite number with the current
/// parameters (`links[2].a` of `1/(l1 - 1)` at l1 = 1), as a key.
fn not_finite(model: &RobotModel) -> Option<String> {
    let bad = |e: &crate::symbolic::Expr| !model.evaluate(e).is_finite();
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
