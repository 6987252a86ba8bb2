//! The `nelab` binary: parse the command line, dispatch, map errors to exit codes
//! (0 done, 1 a `check` found a difference, 2 bad usage or bad input).

use clap::FromArgMatches;
use nelab::cli::{Cli, Status, run};
use nelab::i18n::Lang;
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    // The language first, so that the parser's own words (help, errors) are in it too.
    let (flag, args) = nelab::cli::lang_flag(&args);
    let lang = Lang::choose_once(flag.as_deref());
    let parsed = nelab::cli::command(lang).try_get_matches_from(&args).and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            let text = nelab::cli::parse_error(&e, lang);
            let (code, written) = if e.use_stderr() {
                (2, std::io::stderr().write_all(text.as_bytes()))
            } else {
                (0, std::io::stdout().write_all(text.as_bytes()))
            };
            drop(written);
            return ExitCode::from(code);
        }
    };
    // `nelab [ROBOT] [STATE]`: the interactive stepper.
    let Some(command) = cli.command else {
        if let Some(e) = cli.robots.first().and_then(|word| nelab::cli::mistyped_subcommand(word)) {
            nelab::report::print_error(&e);
            return ExitCode::from(2);
        }
        let options =
            nelab::tui::Options { lang: flag.as_deref(), theme: cli.theme, play_seconds: Some(cli.play_seconds) };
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
