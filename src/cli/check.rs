//! `nelab check ROBOT --tau N 'EXPR' | --quantity NAME 'EXPR' | --answers FILE`.

use super::{CliError, Failure, Status};
use crate::i18n::check::CheckMsg;
use crate::i18n::{Lang, Message};
use crate::robot::{BUNDLED, read_text, resolve, resolve_from_sheet};
use crate::symbolic::budget::{self, Limits};
use crate::teach::check::{
    CheckError, CheckOptions, Kind, Verdict, check_with, grade_sheet, read_assumptions, read_sheet, target,
};
use crate::workbench::apply_overrides;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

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
    /// Check a homework sheet (TOML: `[answers]` name = "expression"); explains every wrong step.
    #[arg(long, value_name = "FILE")]
    pub answers: Option<PathBuf>,
    /// With --answers: explain only the first wrong step (the root of the later ones).
    #[arg(long, requires = "answers")]
    pub first: bool,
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

/// The language of `check` and `verify` until every command takes `--lang`: the environment's.
pub(crate) fn language() -> Lang {
    Lang::detect(None)
}

fn status(kind: Kind) -> Status {
    match kind {
        Kind::Equal => Status::Done,
        Kind::Different => Status::Different,
        Kind::Undecided => Status::Undecided,
    }
}

/// An answer that cannot be read: the caret display, and the names to use if it gave none.
fn syntax(e: &CheckError, lang: Lang) -> Failure {
    // Only a syntax error without a hint of its own gets the list of names.
    let needs_names = matches!(e, CheckError::Syntax(p) if p.hint.is_none());
    let error = CliError::new(e.text(lang));
    if !needs_names {
        return error.into();
    }
    error.hint(CheckMsg::SyntaxNames.text(lang)).into()
}

/// The comparison's algebra within [`Limits::COMMAND`]; a stop says what was too large.
fn bounded<T>(lang: Lang, f: impl FnOnce() -> Result<T, Failure>) -> Result<T, Failure> {
    budget::within(Limits::COMMAND, f).unwrap_or_else(|stop| Err(too_large(lang, stop)))
}

fn too_large(lang: Lang, stop: budget::Stop) -> Failure {
    CliError::new(CheckMsg::TooLarge { stop: &stop.to_string() }.text(lang))
        .hint(CheckMsg::TooLargeHint.text(lang))
        .into()
}

/// A sheet's own robot: a bundled id, or a `.toml` file beside the sheet (a bare file name:
/// no folder, no `..`, not absolute). Nothing about any other file is read or told.
fn sheet_robot(name: &str, sheet: &Path, lang: Lang) -> Result<crate::robot::RobotModel, Failure> {
    let bundled = BUNDLED.iter().any(|(id, _)| *id == name);
    let beside = {
        let mut parts = Path::new(name).components();
        matches!((parts.next(), parts.next()), (Some(Component::Normal(_)), None))
            && !name.contains(['/', '\\'])
            && Path::new(name).extension().is_some_and(|e| e == "toml")
    };
    if !bundled && !beside {
        let name = crate::report::terminal_safe(name);
        return Err(CliError::new(CheckMsg::SheetRobotPlace { name: &name }.text(lang))
            .hint(CheckMsg::SheetRobotPlaceHint.text(lang))
            .into());
    }
    Ok(resolve_from_sheet(name, sheet)?)
}

pub(crate) fn run(args: &CheckArgs, out: &mut dyn Write) -> Result<Status, Failure> {
    let lang = language();
    let say = |m: CheckMsg<'_>| m.text(lang);
    let sheet = match &args.answers {
        Some(path) => {
            let text = read_text(path).map_err(|e| CliError::new(e.to_string()).hint(say(CheckMsg::GiveSheet)))?;
            Some(read_sheet(&path.display().to_string(), &text).map_err(CliError::new)?)
        }
        None => None,
    };
    let mut model = match (&sheet, &args.answers, args.robot.as_str()) {
        (Some(s), Some(path), "-") => {
            let robot = s
                .robot
                .as_deref()
                .ok_or_else(|| CliError::new(say(CheckMsg::SheetNoRobot)).hint(say(CheckMsg::SheetNoRobotHint)))?;
            sheet_robot(robot, path, lang)?
        }
        (Some(s), _, r) => match &s.robot {
            Some(named) if named != r => {
                let named = crate::report::terminal_safe(named);
                return Err(CliError::new(say(CheckMsg::SheetRobotMismatch { named: &named, given: r }))
                    .hint(say(CheckMsg::SheetRobotMismatchHint))
                    .into());
            }
            _ => resolve(r)?,
        },
        (None, _, r) => resolve(r)?,
    };
    apply_overrides(&mut model, &args.set)?;
    let assume = read_assumptions(&model, &args.assume.join(","), lang)
        .map_err(|e| CliError::new(e).hint(say(CheckMsg::AssumeHint)))?;
    let options = CheckOptions { numeric: args.numeric, assume, lang };
    let json = args.format == CheckFormat::Json;
    if let Some(sheet) = &sheet {
        // Each entry has its own budget: one too large is marked `!`, the others are graded.
        let graded = grade_sheet(&model, sheet, &options, args.hide_answer).map_err(|stop| too_large(lang, stop))?;
        if json {
            writeln!(out, "{}", serde_json::to_string_pretty(&graded).map_err(|e| CliError::new(e.to_string()))?)?;
        } else {
            out.write_all(graded.text(lang, args.first).as_bytes())?;
        }
        return sheet_status(&graded, lang);
    }
    let name = match (args.tau, &args.quantity) {
        (Some(i), _) => format!("tau{i}"),
        (None, Some(q)) => q.clone(),
        (None, None) => {
            return Err(CliError::new(say(CheckMsg::SayWhat)).hint(say(CheckMsg::SayWhatHint)).into());
        }
    };
    let Some(expr) = &args.expr else {
        return Err(CliError::new(say(CheckMsg::GiveExpression { name: &name }))
            .hint(say(CheckMsg::GiveExpressionHint))
            .into());
    };
    let t = target(&name).map_err(|e| CliError::new(e.text(lang)))?;
    let verdict: Verdict =
        bounded(lang, || check_with(&model, t, expr, &options, args.hide_answer).map_err(|e| syntax(&e, lang)))?;
    if json {
        writeln!(out, "{}", serde_json::to_string_pretty(&verdict).map_err(|e| CliError::new(e.to_string()))?)?;
    } else {
        out.write_all(verdict.text(lang).as_bytes())?;
    }
    Ok(status(verdict.verdict))
}

/// A sheet's exit (SPEC §2): 1 when an entry is wrong or could not be graded, 2 only when no
/// entry could be graded, else 3 when one is undecided, 0 when all are right.
fn sheet_status(graded: &crate::teach::check::Graded, lang: Lang) -> Result<Status, Failure> {
    if graded.graded() == 0 && graded.has_errors() {
        return Err(CliError::new(CheckMsg::NothingGraded.text(lang))
            .hint(CheckMsg::NothingGradedHint.text(lang))
            .into());
    }
    Ok(if graded.first_wrong.is_some() || graded.has_errors() {
        Status::Different
    } else if graded.undecided() {
        Status::Undecided
    } else {
        Status::Done
    })
}
