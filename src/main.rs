//! The `nelab` binary: parse the command line, dispatch, map errors to exit codes
//! (0 done, 1 a `check` found a difference, 2 bad usage or bad input).

use clap::Parser;
use nelab::cli::{Cli, Command, run};
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    let command = match cli.command {
        Some(command) => command,
        None => {
            // The stepper lands with its own issue; until then `nelab [ROBOT]` prints the trace table.
            let robot = cli.robot.clone().unwrap_or_else(|| nelab::robot::DEFAULT.to_string());
            Command::Trace { robot, state: cli.state.clone(), format: nelab::cli::TraceFormat::Table }
        }
    };
    let mut stdout = std::io::stdout().lock();
    match run(&command, &mut stdout) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
