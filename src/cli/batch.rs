//! `nelab batch ROBOT [FILE|-]`: τ for every row of a trajectory file (CSV or JSON lines).

use super::trajectory::RowFormat;
use super::{CliError, Failure, StateArgs};
use crate::batch::{BatchError, BatchOptions, Columns, batch};
use crate::i18n::{FileMsg, Lang};
use crate::robot::resolve;
use std::io::{BufRead, BufReader, IsTerminal, Write};
use std::time::{Duration, Instant};

/// The flags that change the arm but not the state: `--set`, `--gravity`, `--tip-*`.
#[derive(clap::Args, Debug, Clone, Default, PartialEq)]
pub struct ArmArgs {
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Gravity acceleration in frame {0}: X,Y,Z (default: the robot file's).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub gravity: Option<String>,
    /// Force the last link exerts on the environment, in the last frame (^n f_n): X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_force: Option<String>,
    /// Moment the last link exerts on the environment, in the last frame (^n n_n): X,Y,Z.
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub tip_moment: Option<String>,
}

impl ArmArgs {
    /// The same flags as the state flags of `trace`, with no state.
    pub fn state_args(&self) -> StateArgs {
        StateArgs {
            set: self.set.clone(),
            gravity: self.gravity.clone(),
            tip_force: self.tip_force.clone(),
            tip_moment: self.tip_moment.clone(),
            ..StateArgs::default()
        }
    }
}

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct BatchArgs {
    /// A bundled robot id or a path to a .toml file.
    pub robot: String,
    /// The rows (`nelab trajectory`'s output); `-` or nothing reads standard input.
    #[arg(value_name = "FILE")]
    pub file: Option<String>,
    /// The input's format (default: detected, JSON lines when the first line starts with `{`).
    #[arg(long, value_enum)]
    pub input_format: Option<RowFormat>,
    /// The output's format (default: the input's).
    #[arg(long, value_enum)]
    pub format: Option<RowFormat>,
    /// Also the parts of τ = M q̈ + V + G: columns Mqdd1…, V1…, G1….
    #[arg(long, conflicts_with = "all")]
    pub split: bool,
    /// Also every trace quantity of every link (the fields of `trace --format json`; CSV `w2_x`, …).
    #[arg(long)]
    pub all: bool,
    /// Threads (default: every core; 1 for a single one; at most 4 per core).
    #[arg(long, default_value_t = 0)]
    pub jobs: usize,
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub arm: ArmArgs,
}

/// A file to read rows from, or standard input; directories and devices are refused.
///
/// # Errors
/// The file cannot be opened, or it is not a regular file or a pipe.
pub(crate) fn open_input(file: Option<&str>) -> Result<Box<dyn BufRead + Send>, CliError> {
    let path = match file {
        None | Some("-") => return Ok(Box::new(BufReader::with_capacity(1 << 16, std::io::stdin()))),
        Some(path) => path,
    };
    let lang = Lang::detect(None);
    let cannot = |e: std::io::Error| CliError::new(FileMsg::CannotRead { name: path, why: &e.to_string() }.text(lang));
    let meta = std::fs::metadata(path).map_err(cannot)?;
    #[cfg(unix)]
    let pipe = std::os::unix::fs::FileTypeExt::is_fifo(&meta.file_type());
    #[cfg(not(unix))]
    let pipe = false;
    if !(meta.is_file() || pipe) {
        return Err(CliError::new(FileMsg::RowsNotRegular { name: path }.text(lang))
            .hint(FileMsg::RowsNotRegularHint.text(lang)));
    }
    let file = std::fs::File::open(path).map_err(cannot)?;
    Ok(Box::new(BufReader::with_capacity(1 << 16, file)))
}

/// `file:line:col: message` for a bad row.
pub(crate) fn row_error(file: Option<&str>, e: &crate::batch::rows::RowError) -> CliError {
    let name = file.filter(|f| *f != "-").unwrap_or("<stdin>");
    let error = CliError::new(format!("{name}:{}:{}: {}", e.line, e.column, e.message));
    match &e.hint {
        Some(h) => error.hint(h.clone()),
        None => error,
    }
}

pub(crate) fn run(args: &BatchArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let max = crate::batch::max_jobs();
    if args.jobs > max {
        use crate::i18n::Message;
        use crate::i18n::limits::{LimitWhat, LimitsMsg, lang};
        let lang = lang();
        let what = LimitWhat::Threads;
        return Err(CliError::new(LimitsMsg::TooMany { flag: "--jobs", given: args.jobs, max, what }.text(lang))
            .hint(LimitsMsg::TooManyHint { flag: "--jobs", max }.text(lang))
            .into());
    }
    let bench = args.arm.state_args().workbench(resolve(&args.robot)?)?;
    let input = open_input(args.file.as_deref())?;
    let columns = match (args.split, args.all) {
        (_, true) => Columns::All,
        (true, false) => Columns::Split,
        (false, false) => Columns::Tau,
    };
    let options = BatchOptions {
        columns,
        input: args.input_format.map(Into::into),
        output: args.format.map(Into::into),
        jobs: args.jobs,
    };
    let start = Instant::now();
    let tty = std::io::stderr().is_terminal();
    let mut shown = false;
    let mut progress = |rows: usize| {
        if tty && start.elapsed() > Duration::from_secs(1) {
            eprint!("\r{rows} rows");
            shown = true;
        }
    };
    let mut writer = std::io::BufWriter::with_capacity(1 << 16, out);
    let result = batch(bench.robot(), input, &mut writer, &options, &mut progress);
    if shown {
        eprint!("\r\x1b[K");
    }
    match result {
        Ok(_) => Ok(writer.flush()?),
        Err(BatchError::Io(e)) => Err(Failure::Io(e)),
        Err(BatchError::Row(e)) => {
            writer.flush()?;
            Err(row_error(args.file.as_deref(), &e).into())
        }
    }
}
