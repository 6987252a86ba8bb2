//! The `nelab` binary: parse the command line, dispatch, map errors to exit codes
//! (0 done, 1 a `check` found a difference, 2 bad usage or bad input).

use clap::Parser;
use nelab::cli::{Cli, Status, run};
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
    // `nelab [ROBOT] [STATE]`: the interactive stepper.
    let Some(command) = cli.command else {
        if let Some(e) = cli.robots.first().and_then(|word| nelab::cli::mistyped_subcommand(word)) {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
        let options =
            nelab::tui::Options { lang: cli.lang.as_deref(), theme: cli.theme, play_seconds: Some(cli.play_seconds) };
        return nelab::tui::main(&cli.robots, options, &cli.state.inputs());
    };
    let mut stdout = std::io::stdout().lock();
    match run(&command, &mut stdout) {
        Ok(Status::Done) => ExitCode::SUCCESS,
        Ok(Status::Different) => ExitCode::from(1),
        Ok(Status::Undecided) => ExitCode::from(3),
        Err(e) => {
            nelab::report::print_error(&e);
            ExitCode::from(2)
        }
    }
}
