//! `nelab check ROBOT --tau N 'EXPR' | --quantity NAME 'EXPR' | --answers FILE`.

use super::{CliError, Failure, Status, bounded};
use crate::robot::{read_text, resolve, resolve_from_sheet};
use crate::teach::check::{
    CheckError, CheckOptions, Kind, Verdict, check_with, grade_sheet, read_assumptions, read_sheet, target,
};
use crate::workbench::apply_overrides;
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
    /// Decide at the robot's parameter values: numbers written for parameters are then equal.
    #[arg(long)]
    pub numeric: bool,
    /// Relations put into both sides before comparing, e.g. lc2=l2/2,I2=m2*l2^2/12.
    #[arg(long, value_name = "NAME=EXPR,…")]
    pub assume: Vec<String>,
    /// Say what is wrong (which part, which term) without printing the right answer.
    #[arg(long)]
    pub hide_answer: bool,
    /// text (default) or json: the structured verdict, for autograders.
    #[arg(long, value_enum, default_value = "text")]
    pub format: CheckFormat,
}

/// How `check` writes its verdict.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum CheckFormat {
    Text,
    Json,
}

fn status(kind: Kind) -> Status {
    match kind {
        Kind::Equal => Status::Done,
        Kind::Different => Status::Different,
        Kind::Undecided => Status::Undecided,
    }
}

/// An answer that cannot be read: the caret display, and the names to use if it gave none.
fn syntax(e: &CheckError) -> Failure {
    // Only a syntax error without a hint of its own gets the list of names.
    let needs_names = matches!(e, CheckError::Syntax(p) if p.hint.is_none());
    let error = CliError::new(e.to_string());
    if !needs_names {
        return error.into();
    }
    error.hint("names: q1 qd1 qdd1 (θ1 θ̇1 θ̈1, d3 for a prismatic joint), c1 s12 …, the robot's parameters (`nelab show ROBOT`)").into()
}

/// What the work budget's refusal says (the algebra of the comparison is bounded: `cli::bounded`).
const TOO_LARGE: &str = "comparing the answer with the derived one";
const TOO_LARGE_HINT: &str =
    "the difference has too many terms to analyse: write the answer as a sum of fewer, simpler terms";

pub(crate) fn run(args: &CheckArgs, out: &mut dyn Write) -> Result<Status, Failure> {
    let sheet = match &args.answers {
        Some(path) => {
            let text = read_text(path)
                .map_err(|e| CliError::new(e.to_string()).hint("give the sheet: a .toml file with [answers]"))?;
            Some(read_sheet(&path.display().to_string(), &text).map_err(CliError::new)?)
        }
        None => None,
    };
    let mut model = match (&sheet, &args.answers, args.robot.as_str()) {
        // A sheet's own robot is a bundled id or a .toml file beside the sheet.
        (Some(s), Some(path), "-") => {
            let robot = s.robot.as_deref().ok_or_else(|| {
                CliError::new("the sheet names no robot")
                    .hint("add robot = \"planar2r\" to the sheet, or give the robot")
            })?;
            resolve_from_sheet(robot, path)?
        }
        (Some(s), _, r) => match &s.robot {
            Some(named) if named != r => {
                return Err(CliError::new(format!("the sheet is for `{named}`, but the command line says `{r}`"))
                    .hint("give `-` to use the sheet's robot, or fix the sheet's robot = …")
                    .into());
            }
            _ => resolve(r)?,
        },
        (None, _, r) => resolve(r)?,
    };
    apply_overrides(&mut model, &args.set)?;
    let assume = read_assumptions(&model, &args.assume.join(","))
        .map_err(|e| CliError::new(e).hint("for example --assume lc2=l2/2,I2=m2*l2^2/12"))?;
    let options = CheckOptions { numeric: args.numeric, assume };
    let json = args.format == CheckFormat::Json;
    if let Some(sheet) = &sheet {
        let graded = bounded(TOO_LARGE, TOO_LARGE_HINT, || Ok(grade_sheet(&model, sheet, &options, args.hide_answer)))?;
        if json {
            writeln!(out, "{}", serde_json::to_string_pretty(&graded).map_err(|e| CliError::new(e.to_string()))?)?;
        } else {
            out.write_all(graded.text().as_bytes())?;
        }
        if graded.has_errors() {
            return Err(sheet_errors());
        }
        return Ok(if graded.first_wrong.is_some() {
            Status::Different
        } else if graded.undecided() {
            Status::Undecided
        } else {
            Status::Done
        });
    }
    let name = match (args.tau, &args.quantity) {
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
    let verdict: Verdict = bounded(TOO_LARGE, TOO_LARGE_HINT, || {
        check_with(&model, t, expr, &options, args.hide_answer).map_err(|e| syntax(&e))
    })?;
    if json {
        writeln!(out, "{}", serde_json::to_string_pretty(&verdict).map_err(|e| CliError::new(e.to_string()))?)?;
    } else {
        out.write_all(verdict.text().as_bytes())?;
    }
    Ok(status(verdict.verdict))
}

/// A sheet with entries that could not be graded: exit 2 after the report.
fn sheet_errors() -> Failure {
    CliError::new("some answers could not be graded (marked ! above)")
        .hint("fix those entries; every other entry was graded")
        .into()
}
