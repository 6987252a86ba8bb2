//! `nelab trajectory ROBOT --from Q --to Q --time T [--steps N]`: a quintic rest-to-rest move
//! as rows `t,q1..qn,qd1..qdn,qdd1..qddn` (CSV) or JSON lines, the input of `nelab batch`.

use super::{CliError, Failure};
use crate::batch::rows::{Format, state_columns};
use crate::dynamics::Quintic;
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
    /// Number of samples from t = 0 to t = T, both ends included (at least 2).
    #[arg(long, value_name = "N", default_value_t = 101)]
    pub steps: usize,
    /// Read revolute-joint values of --from and --to in degrees.
    #[arg(long)]
    pub deg: bool,
}

impl MoveArgs {
    /// The model with the parameters of `set` (`--set NAME=VALUE`) and the quintic move.
    ///
    /// # Errors
    /// The robot does not load, or a flag is malformed.
    pub fn path(&self, set: &[String]) -> Result<(RobotModel, Quintic), CliError> {
        let mut model = resolve(&self.robot)?;
        apply_overrides(&mut model, set)?;
        let from = joint_values(&self.from, "--from", &model, self.deg)?;
        let to = joint_values(&self.to, "--to", &model, self.deg)?;
        let time = flag_number(&self.time, "--time", &model)?;
        if self.steps < 2 {
            return Err(CliError::new(format!("--steps {} is too few: the two ends need 2", self.steps))
                .hint("for example --steps 101"));
        }
        let path = Quintic::new(from, to, time)
            .map_err(|e| CliError::new(format!("--time: {e}")).hint("for example --time 2"))?;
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
    let (model, path) = args.motion.path(&args.set)?;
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
