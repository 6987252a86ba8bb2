//! The command line of SPEC §2: clap definitions and dispatch. One file per subcommand.

mod batch;
mod check;
mod completions;
mod derive;
mod exercise;
mod lesson;
mod plot;
mod robots;
mod sheet;
mod show;
mod state;
pub mod terminal_markdown;
mod trace;
mod trajectory;
mod verify;
mod words;

pub use batch::{ArmArgs, BatchArgs};
pub use check::CheckArgs;
pub use derive::{DeriveArgs, DeriveForm, DeriveFormat, Method};
pub use exercise::{ExerciseArgs, ExerciseFormat};
pub use plot::PlotArgs;
pub use state::StateArgs;
pub use trajectory::{MoveArgs, RowFormat, TrajectoryArgs};
pub use verify::VerifyArgs;
pub use words::{command, error as parse_error, ids as catalogue_ids, lang_flag};

use crate::i18n::{CliMsg, Lang};
use crate::symbolic::budget::{self, Limits};
use clap::{Parser, Subcommand};
use std::fmt;

/// nelab — Newton–Euler lab: step through the recursive Newton–Euler iterations of a robot arm.
#[derive(Parser, Debug)]
#[command(name = "nelab", version, about, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a subcommand's help is its variant's")]
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Bundled robot ids (see `nelab robots`) or paths to .toml files: the stepper opens the
    /// first; all of them join its robot picker (`r`).
    #[arg(value_name = "ROBOT")]
    pub robots: Vec<String>,
    /// The language of everything a person reads, pt or en (default: LC_ALL, LC_MESSAGES, LANG, else en).
    #[arg(long, global = true, value_name = "LANG", value_parser = lang_values())]
    pub lang: Option<String>,
    /// The stepper's colours, for a projector (`c` cycles them; NO_COLOR is honoured).
    #[arg(long, value_enum, default_value_t = crate::tui::ThemeName::Dark)]
    pub theme: crate::tui::ThemeName,
    /// Seconds per step of the stepper's auto-play (Space), 0.25–10.
    #[arg(long, value_name = "SECONDS", default_value_t = crate::tui::app::PLAY_SECONDS)]
    pub play_seconds: f64,
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub state: StateArgs,
}

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its variants'")]
#[derive(Subcommand, Debug)]
pub enum Command {
    /// List the bundled robots: id, name, joints, convention, source.
    Robots,
    /// Show a robot: DH table, inertial parameters, warnings.
    Show {
        /// A bundled robot id or a path to a .toml file.
        robot: String,
        /// Override a parameter: NAME=VALUE (repeatable).
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
    },
    /// Every quantity of every iteration, numerically.
    Trace {
        /// A bundled robot id or a path to a .toml file.
        robot: String,
        #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
        #[command(flatten)]
        state: StateArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TraceFormat::Table)]
        format: TraceFormat,
    },
    /// Closed-form quantities, symbolically: τ, M/V/G, or every step.
    Derive(DeriveArgs),
    /// Is a student's expression equal to the derived one? (exit 0 equal, 1 different, 2 bad input, 3 undecided)
    Check(CheckArgs),
    /// A lesson of the course, as text (no ID: the list).
    Lesson {
        /// The lesson's id (see `nelab lesson`).
        id: Option<String>,
    },
    /// A new arm and state with its answer key, for homework that cannot be copied.
    Exercise(ExerciseArgs),
    /// A homework sheet to fill in: every key `check - --answers` accepts, in recursion order.
    Sheet {
        /// A bundled robot id or a path to a .toml file.
        robot: String,
    },
    /// A quintic rest-to-rest trajectory: rows t, q, q̇, q̈ (CSV or JSON lines).
    Trajectory(TrajectoryArgs),
    /// τ for every row of a trajectory file (CSV or JSON lines), streaming and in parallel.
    Batch(BatchArgs),
    /// A student's own program's results against nelab's: the first differing quantity per
    /// state, its equation and the misconception it matches (exit 0 all match, 1 a difference).
    Verify(VerifyArgs),
    /// τᵢ(t) along a quintic move with its M q̈ / V / G parts, as an SVG or PNG figure.
    Plot(PlotArgs),
    /// A shell completion script: `nelab completions bash > ~/.local/share/bash-completion/completions/nelab`.
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// The manual pages (roff): `nelab man > nelab.1; man -l nelab.1`, `nelab man trace`, or
    /// every page with `--dir DIR` (nelab.1, nelab-trace.1, …).
    Man {
        /// A subcommand's page (`trace` gives nelab-trace(1)); none: nelab(1).
        command: Option<String>,
        /// Write every page into this folder instead.
        #[arg(long, value_name = "DIR", conflicts_with = "command")]
        dir: Option<std::path::PathBuf>,
    },
}

/// `--lang`'s values: `pt`, `en`, and the tests' pseudo-locale `xx`, hidden.
fn lang_values() -> clap::builder::PossibleValuesParser {
    use clap::builder::PossibleValue;
    crate::i18n::Lang::CODES.map(|code| PossibleValue::new(code).hide(code == "xx")).into()
}

/// `nelab WORD …` where WORD is no bundled robot and no file but is close to a subcommand's
/// name (`nelab trcae planar2r`): the error that asks "did you mean `nelab trace`?".
#[must_use]
pub fn mistyped_subcommand(word: &str) -> Option<CliError> {
    use clap::CommandFactory;
    let is_robot = crate::robot::BUNDLED.iter().any(|(id, _)| *id == word) || std::path::Path::new(word).exists();
    let ids = crate::robot::BUNDLED.iter().map(|(id, _)| *id);
    if is_robot || crate::suggest::nearest(word, ids).is_some() {
        return None; // a robot, or a typo of one: the robot's own message says what was meant
    }
    let command = Cli::command();
    let names: Vec<&str> = command.get_subcommands().map(clap::Command::get_name).collect();
    let near = crate::suggest::nearest(word, names.iter().copied())?;
    let lang = Lang::detect(None);
    Some(
        CliError::new(CliMsg::NoCommand { word }.text(lang))
            .hint(CliMsg::MistypedCommand { near, names: &names.join(", ") }.text(lang)),
    )
}

/// The language of a command's documents: the global `--lang`, else the locale ([`crate::i18n::Lang::detect`]).
pub(crate) fn document_lang() -> crate::i18n::Lang {
    crate::i18n::Lang::detect(None)
}

/// How a command ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// Exit 0.
    Done,
    /// Exit 1: `check` found the expressions different, or `verify` an answer.
    Different,
    /// Exit 3: `check` could not decide exactly, and the random states agree.
    Undecided,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
/// How `trace` writes a trace.
pub enum TraceFormat {
    /// Aligned text, at most 100 columns.
    Table,
    /// JSON (SPEC §2).
    Json,
    /// A worked solution in Markdown.
    Markdown,
    /// A worked solution as a LaTeX document.
    Latex,
}

/// A failure the user can act on: the message, and what would be right.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError {
    /// What went wrong.
    pub message: String,
    /// What would be right, if there is something to say.
    pub hint: Option<String>,
}

impl CliError {
    /// An error saying `message`, without a hint.
    pub fn new(message: impl std::fmt::Display) -> Self {
        CliError { message: message.to_string(), hint: None }
    }

    /// The same error with a hint.
    pub fn hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)?;
        if let Some(h) = &self.hint {
            write!(f, "\n  {}: {h}", CliMsg::Hint.text(Lang::detect(None)))?;
        }
        Ok(())
    }
}

impl From<crate::robot::RobotError> for CliError {
    fn from(e: crate::robot::RobotError) -> Self {
        CliError::new(e.text(Lang::detect(None)))
    }
}

/// Runs a subcommand, writing its output to `out`.
///
/// # Errors
/// Bad input, as a [`CliError`] (exit status 2).
pub fn run(command: &Command, out: &mut dyn std::io::Write) -> Result<Status, CliError> {
    let done = |r: Result<(), Failure>| r.map(|()| Status::Done);
    let result = match command {
        Command::Robots => done(robots::run(out)),
        Command::Show { robot, set } => done(show::run(robot, set, out)),
        Command::Trace { robot, state, format } => done(trace::run(robot, state, *format, document_lang(), out)),
        Command::Derive(args) => done(derive::run(args, out)),
        Command::Check(args) => check::run(args, out),
        Command::Lesson { id } => done(lesson::run(id.as_deref(), None, out)),
        Command::Exercise(args) => done(exercise::run(args, out)),
        Command::Sheet { robot } => done(sheet::run(robot, document_lang(), out)),
        Command::Trajectory(args) => done(trajectory::run(args, out)),
        Command::Batch(args) => done(batch::run(args, out)),
        Command::Verify(args) => verify::run(args, out),
        Command::Plot(args) => done(plot::run(args, out)),
        Command::Completions { shell } => done(completions::completions(*shell, out)),
        Command::Man { command, dir } => done(completions::man(command.as_deref(), dir.as_deref(), out)),
    };
    match result {
        Ok(status) => Ok(status),
        // A reader that stops early (`nelab trace puma560 | head`) is not an error.
        Err(Failure::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(Status::Done),
        Err(Failure::Io(e)) => Err(CliError::new(CliMsg::CannotWrite { why: &e.to_string() }.text(Lang::detect(None)))),
        Err(Failure::Input(e)) => Err(e),
    }
}

/// Runs a command's symbolic work within [`Limits::COMMAND`] (20 million units of work, the
/// same on any machine); when they run out, the error says what was too large (`what`) and
/// what to do instead (`hint`). The clock guard, far above, says the machine was too slow.
pub(crate) fn bounded<T>(what: &str, hint: &str, f: impl FnOnce() -> Result<T, Failure>) -> Result<T, Failure> {
    use crate::i18n::Message;
    use crate::i18n::limits::{LimitsMsg, lang};
    let lang = lang();
    budget::within(Limits::COMMAND, f).unwrap_or_else(|stop| {
        let error = match stop {
            budget::Stop::Work(units) => CliError::new(LimitsMsg::TooLarge { what, units }.text(lang)).hint(hint),
            budget::Stop::Time(guard) => {
                CliError::new(LimitsMsg::TooSlow { what, seconds: guard.as_secs_f64() }.text(lang))
                    .hint(LimitsMsg::TooSlowHint.text(lang))
            }
        };
        Err(error.into())
    })
}

/// Says on stderr which floats of the robot file were read as the exact values they mean
/// (`notice: links[1].alpha = 1.5707963267948966 read as π/2`) and how to keep them as written.
pub(crate) fn notice_readings(model: &crate::robot::RobotModel) {
    use crate::i18n::Message;
    use crate::i18n::limits::{LimitsMsg, lang};
    if model.readings.is_empty() {
        return;
    }
    let lang = lang();
    let mut text = String::new();
    for r in &model.readings {
        let notice = LimitsMsg::ReadAs { key: &r.key, written: &r.written, exact: &r.exact };
        text += &format!("{}\n", notice.text(lang));
    }
    text += &format!("  {}\n", LimitsMsg::KeepLiteral.text(lang));
    let _ = std::io::Write::write_all(&mut std::io::stderr(), crate::report::terminal_safe(&text).as_bytes());
}

/// Either bad input or a broken output stream.
pub(crate) enum Failure {
    Input(CliError),
    Io(std::io::Error),
}

impl From<CliError> for Failure {
    fn from(e: CliError) -> Self {
        Failure::Input(e)
    }
}

impl From<crate::workbench::InputError> for CliError {
    fn from(e: crate::workbench::InputError) -> Self {
        CliError { message: e.message, hint: e.hint }
    }
}

impl From<crate::workbench::InputError> for Failure {
    fn from(e: crate::workbench::InputError) -> Self {
        Failure::Input(e.into())
    }
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        Failure::Io(e)
    }
}

impl From<crate::robot::RobotError> for Failure {
    fn from(e: crate::robot::RobotError) -> Self {
        Failure::Input(e.into())
    }
}
