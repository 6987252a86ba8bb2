//! `nelab check ROBOT --tau N 'EXPR' | --quantity NAME 'EXPR' | --answers FILE`.

use super::{CliError, Failure, Status, bounded, state::apply_overrides};
use crate::robot::{read_text, resolve, resolve_from_sheet};
use crate::teach::check::{CheckError, check, grade_sheet, read_sheet, target};
use std::io::Write;
use std::path::PathBuf;

/// What `check` was asked for.
#[derive(clap::Args, Debug, Clone)]
pub struct CheckArgs {
    /// A bundled robot id or a path to a .toml file (a sheet may name it instead: give `-`).
    pub robot: String,
    /// Check τ_N (a force for a prismatic joint).
    #[arg(long, value_name = "N", conflicts_with_all = ["quantity", "answers"])]
    pub tau: Option<usize>,
    /// Check an intermediate quantity: w2, wd2, vd1, vcd1, F2, N2, f1, n0 (the number is the frame).
    #[arg(long, value_name = "NAME", conflicts_with = "answers")]
    pub quantity: Option<String>,
    /// Check a homework sheet (TOML: `[answers]` name = "expression"); reports the first wrong step.
    #[arg(long, value_name = "FILE")]
    pub answers: Option<PathBuf>,
    /// The student's expression, e.g. '[0, 0, qdd1+qdd2]' or 'm2 l1 l2 c2 qdd1 + …'.
    #[arg(allow_hyphen_values = true)]
    pub expr: Option<String>,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

/// An answer that cannot be read: the caret display, and the names to use if it gave none.
fn syntax(e: CheckError) -> Failure {
    let has_hint = matches!(&e, CheckError::Syntax(p) if p.hint.is_some());
    let error = CliError::new(e.to_string());
    if has_hint {
        return error.into();
    }
    error.hint("names: q1 qd1 qdd1 (θ1 θ̇1 θ̈1, d3 for a prismatic joint), c1 s12 …, the robot's parameters (`nelab show ROBOT`)").into()
}

pub(crate) fn run(args: &CheckArgs, out: &mut dyn Write) -> Result<Status, Failure> {
    let sheet = match &args.answers {
        Some(path) => {
            let text =
                read_text(path).map_err(|e| CliError::new(e).hint("give the sheet: a .toml file with [answers]"))?;
            Some(read_sheet(&path.display().to_string(), &text).map_err(CliError::new)?)
        }
        None => None,
    };
    let mut model = match (&sheet, &args.answers, args.robot.as_str()) {
        (Some(s), Some(path), "-") => {
            let robot = s.robot.as_deref().ok_or_else(|| {
                CliError::new("the sheet names no robot")
                    .hint("add robot = \"planar2r\" to the sheet, or give the robot")
            })?;
            resolve_from_sheet(robot, path)?
        }
        (_, _, r) => resolve(r)?,
    };
    apply_overrides(&mut model, &args.set)?;
    let too_large = "comparing the answer with the derived one";
    let hint = "the difference has too many terms to analyse: write the answer as a sum of fewer, simpler terms";
    let outcome = match (&sheet, args.tau, &args.quantity) {
        (Some(sheet), _, _) => bounded(too_large, hint, || grade_sheet(&model, sheet).map_err(syntax))?,
        (None, tau, quantity) => {
            let name = match (tau, quantity) {
                (Some(i), _) => format!("tau{i}"),
                (None, Some(q)) => q.clone(),
                (None, None) => {
                    return Err(CliError::new("say what to check: --tau N, --quantity NAME or --answers FILE")
                        .hint("nelab check planar2r --tau 2 'm2 l1 l2 c2 qdd1 + …'")
                        .into());
                }
            };
            let Some(expr) = &args.expr else {
                return Err(CliError::new(format!("give the expression to check for {name}"))
                    .hint("put it in quotes after the flag")
                    .into());
            };
            let t = target(&name).map_err(CliError::new)?;
            bounded(too_large, hint, || check(&model, t, expr).map_err(syntax))?
        }
    };
    out.write_all(outcome.report.as_bytes())?;
    Ok(if outcome.equal { Status::Done } else { Status::Different })
}
