//! The command line of SPEC §2: clap definitions and dispatch. One file per subcommand.

mod derive;
mod robots;
mod show;
mod state;
mod trace;

pub use derive::{DeriveArgs, DeriveForm, DeriveFormat, Method};
pub use state::{Setup, StateArgs};

use clap::{Parser, Subcommand};
use std::fmt;

/// nelab — Newton–Euler lab: step through the recursive Newton–Euler iterations of a robot arm.
#[derive(Parser, Debug)]
#[command(name = "nelab", version, about, args_conflicts_with_subcommands = true)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// A bundled robot id (see `nelab robots`) or a path to a .toml file; opens the stepper.
    pub robot: Option<String>,
    #[command(flatten)]
    pub state: StateArgs,
}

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
        #[command(flatten)]
        state: StateArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TraceFormat::Table)]
        format: TraceFormat,
    },
    /// Closed-form quantities, symbolically: τ, M/V/G, or every step.
    Derive(DeriveArgs),
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceFormat {
    Table,
    Json,
    Markdown,
    Latex,
}

/// A failure the user can act on: the message, and what would be right.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError {
    pub message: String,
    pub hint: Option<String>,
}

impl CliError {
    pub fn new(message: impl Into<String>) -> Self {
        CliError { message: message.into(), hint: None }
    }

    pub fn hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.message)?;
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

impl From<crate::robot::RobotError> for CliError {
    fn from(e: crate::robot::RobotError) -> Self {
        CliError::new(e.to_string())
    }
}

/// Runs a subcommand, writing its output to `out`.
///
/// # Errors
/// Bad input, as a [`CliError`] (exit status 2).
pub fn run(command: &Command, out: &mut dyn std::io::Write) -> Result<(), CliError> {
    let result = match command {
        Command::Robots => robots::run(out),
        Command::Show { robot, set } => show::run(robot, set, out),
        Command::Trace { robot, state, format } => trace::run(robot, state, *format, out),
        Command::Derive(args) => derive::run(args, out),
    };
    match result {
        Ok(()) => Ok(()),
        // A reader that stops early (`nelab trace puma560 | head`) is not an error.
        Err(Failure::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(Failure::Io(e)) => Err(CliError::new(format!("cannot write the output: {e}"))),
        Err(Failure::Input(e)) => Err(e),
    }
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
