//! `nelab trajectory ROBOT --from Q --to Q --time T [--steps N]`: a quintic rest-to-rest move
//! as rows `t,q1..qn,qd1..qdn,qdd1..qddn` (CSV) or JSON lines, the input of `nelab batch`.

use super::{CliError, Failure};
use crate::batch::rows::{Format, state_columns};
use crate::dynamics::{Quintic, TrajectoryError};
use crate::i18n::Message;
use crate::i18n::limits::{LimitWhat, LimitsMsg, lang};
use crate::robot::{RobotModel, resolve};
use crate::workbench::{apply_overrides, flag_number, joint_values};
use std::io::Write;

/// The move both `trajectory` and `plot` take.
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct MoveArgs {
    /// A bundled robot id or a path to a .toml file.
    pub robot: String,
    /// Start pose q(0): n comma-separated numbers or expressions (`0,pi/4`).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub from: String,
    /// End pose q(T).
    #[arg(long, value_name = "LIST", allow_hyphen_values = true)]
    pub to: String,
    /// Duration T in seconds (a number or an expression).
    #[arg(long, value_name = "T", default_value = "1")]
    pub time: String,
    /// Number of samples from t = 0 to t = T, both ends included: at least 2, at most
    /// 1000000 for trajectory (rows) and 10000 for plot (points of a curve).
    #[arg(long, value_name = "N", default_value_t = 101)]
    pub steps: usize,
    /// Read revolute-joint values of --from and --to in degrees.
    #[arg(long)]
    pub deg: bool,
}

/// The most rows `trajectory` writes (some 400 MB of CSV for six joints).
pub const MAX_TRAJECTORY_STEPS: usize = 1_000_000;
/// The most samples `plot` draws (a figure shows no more; its SVG stays a few MB).
pub const MAX_PLOT_STEPS: usize = 10_000;

/// `--steps` within `max`, or an error saying the bound (`what` it protects).
fn check_steps(steps: usize, max: usize, what: LimitWhat) -> Result<(), CliError> {
    if steps < 2 {
        return Err(
            CliError::new(format!("--steps {steps} is too few: the two ends need 2")).hint("for example --steps 101")
        );
    }
    if steps > max {
        let lang = lang();
        return Err(CliError::new(LimitsMsg::TooMany { flag: "--steps", given: steps, max, what }.text(lang))
            .hint(LimitsMsg::TooManyHint { flag: "--steps", max }.text(lang)));
    }
    Ok(())
}

/// Why a move cannot be made, as the catalogue says it.
fn move_error(e: &TrajectoryError) -> CliError {
    let lang = lang();
    let (message, hint) = match e {
        TrajectoryError::Lengths { from, to } => (LimitsMsg::MoveLengths { from: *from, to: *to }, None),
        TrajectoryError::Duration(value) => (LimitsMsg::MoveDuration { value: *value }, None),
        TrajectoryError::NotFinite => (LimitsMsg::MoveNotFinite, None),
        TrajectoryError::Overflows => (LimitsMsg::MoveOverflows, Some(LimitsMsg::MoveOverflowsHint)),
    };
    let error = CliError::new(message.text(lang));
    match hint {
        Some(h) => error.hint(h.text(lang)),
        None => error.hint("for example --time 2"),
    }
}

impl MoveArgs {
    /// The model with the parameters of `set` (`--set NAME=VALUE`) and the quintic move, of
    /// at most `max_steps` samples (`MAX_TRAJECTORY_STEPS`, `MAX_PLOT_STEPS`: `what`).
    ///
    /// # Errors
    /// The robot does not load, a flag is malformed, or `--steps` is out of its bounds.
    pub fn path(&self, set: &[String], max_steps: usize, what: LimitWhat) -> Result<(RobotModel, Quintic), CliError> {
        let mut model = resolve(&self.robot)?;
        apply_overrides(&mut model, set)?;
        let from = joint_values(&self.from, "--from", &model, self.deg)?;
        let to = joint_values(&self.to, "--to", &model, self.deg)?;
        let time = flag_number(&self.time, "--time", &model)?;
        check_steps(self.steps, max_steps, what)?;
        let path = Quintic::new(from, to, time).map_err(|e| move_error(&e))?;
        Ok((model, path))
    }
}

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct TrajectoryArgs {
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub motion: MoveArgs,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = RowFormat::Csv)]
    pub format: RowFormat,
}

/// CSV or JSON lines, on the command line.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum RowFormat {
    /// CSV, one row per instant.
    Csv,
    /// JSON lines, one object per instant.
    Json,
}

impl From<RowFormat> for Format {
    fn from(f: RowFormat) -> Format {
        match f {
            RowFormat::Csv => Format::Csv,
            RowFormat::Json => Format::JsonLines,
        }
    }
}

pub(crate) fn run(args: &TrajectoryArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let (model, path) = args.motion.path(&args.set, MAX_TRAJECTORY_STEPS, LimitWhat::TrajectoryRows)?;
    let mut out = std::io::BufWriter::new(out);
    if args.format == RowFormat::Csv {
        writeln!(out, "t,{}", state_columns(model.dof()).join(","))?;
    }
    for (t, s) in path.samples(args.motion.steps) {
        match args.format {
            RowFormat::Csv => {
                write!(out, "{t:?}")?;
                for x in s.q.iter().chain(&s.qd).chain(&s.qdd) {
                    write!(out, ",{x:?}")?;
                }
                writeln!(out)?;
            }
            RowFormat::Json => {
                let row = serde_json::json!({"t": t, "q": s.q, "qd": s.qd, "qdd": s.qdd});
                writeln!(out, "{row}")?;
            }
        }
    }
    out.flush()?;
    Ok(())
}
