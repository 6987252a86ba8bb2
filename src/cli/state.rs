//! The state flags shared by `trace`, `derive`, `check` and the stepper:
//! `--q --qd --qdd --deg --set --gravity --tip-force --tip-moment`.

use super::CliError;
use crate::dynamics::{JointKind, JointState, Robot};
use crate::robot::RobotModel;
use crate::symbolic::{ParseContext, Symbol, parse};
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
    /// Read revolute-joint values (q, q̇, q̈) in degrees.
    #[arg(long)]
    pub deg: bool,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Gravity acceleration in frame {0}: X,Y,Z (default: the robot file's).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub gravity: Option<String>,
    /// Force the last link exerts on the environment, in frame {n}: X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_force: Option<String>,
    /// Moment the last link exerts on the environment, in frame {n}: X,Y,Z.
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

/// Splits `a,b,(c,d)` at the commas outside parentheses.
fn split_list(text: &str) -> Vec<&str> {
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i32, 0);
    for (k, c) in text.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(&text[start..k]);
                start = k + 1;
            }
            _ => {}
        }
    }
    parts.push(&text[start..]);
    parts
}

/// One value typed on the command line: a number or an expression over pi and the parameters.
fn number(text: &str, flag: &str, model: &RobotModel) -> Result<f64, CliError> {
    let names = model.parameters.iter().map(|p| p.name.clone()).collect();
    let ctx = ParseContext { parameters: names, joints: vec![] };
    let expr = parse(text.trim(), &ctx).map_err(|e| CliError::new(format!("{flag}: {e}")))?;
    let value = expr.eval(&|s| match s {
        Symbol::Param(p) => model.parameter(p),
        _ => None,
    });
    value.map_err(|e| CliError::new(format!("{flag}: {e}")))
}

fn list(text: &str, flag: &str, expected: usize, model: &RobotModel) -> Result<Vec<f64>, CliError> {
    let parts = split_list(text);
    if parts.len() != expected {
        let what = if expected == 3 {
            "3 components (x,y,z)".to_string()
        } else {
            format!("{expected} values, one per joint")
        };
        return Err(CliError::new(format!("{flag} has {} values, but it needs {what}", parts.len()))
            .hint(format!("for example {flag} {}", vec!["0"; expected].join(","))));
    }
    parts.iter().map(|p| number(p, flag, model)).collect()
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
        let n = model.dof();
        let mut state = model.default_state();
        for (flag, text, slot) in
            [("--q", &self.q, &mut state.q), ("--qd", &self.qd, &mut state.qd), ("--qdd", &self.qdd, &mut state.qdd)]
        {
            if let Some(text) = text {
                *slot = list(text, flag, n, &model)?;
                if self.deg {
                    for (v, kind) in slot.iter_mut().zip(model.joint_kinds()) {
                        if kind == JointKind::Revolute {
                            *v = v.to_radians();
                        }
                    }
                }
            }
        }
        Ok(Setup { model, robot, state })
    }
}

/// `--set NAME=VALUE`, each in turn, then the physical checks again.
///
/// # Errors
/// A malformed pair, an unknown name, or a value that makes the robot unphysical.
pub fn apply_overrides(model: &mut RobotModel, set: &[String]) -> Result<(), CliError> {
    for pair in set {
        let Some((name, value)) = pair.split_once('=') else {
            return Err(CliError::new(format!("--set {pair}: expected NAME=VALUE")).hint("for example --set m2=1.5"));
        };
        let value = number(value, &format!("--set {name}"), model)?;
        model.set_parameter(name.trim(), value).map_err(|e| CliError::new(format!("--set: {e}")))?;
    }
    model.check_physics().map_err(|(link, message)| CliError::new(format!("with --set, link {link}: {message}")))
}
