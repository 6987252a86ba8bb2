//! The interactive stepper: `nelab [ROBOT] [STATE]`.
//!
//! Walks the trace of the recursion one step at a time, as on a board: the arm, the current
//! step (equation, formula, the numbers put in, the result) and the table of every quantity
//! filling in.
//!
//! The shape is ratatui's demo2 app: a plain-data [`App`] (`app.rs`); every input becomes an
//! [`Action`] (`keys.rs` maps events); [`update`] is the only mutation; [`render()`] is pure, one
//! `render_*` helper per region (`render/`); the loop is `while running { draw; handle event }`.
//! The trace is computed when the robot or the state changes, never per frame.
//!
//! Symbolic mode (`s`, arms of up to 3 links) shows the same recursion run on `Expr`: the
//! `Trace<Expr>` is computed once per robot and gravity setting (it depends on neither the
//! state nor the parameters' values) and kept beside the numeric one, with the textbook text
//! of every expression laid out once ([`format::Notation`]). Everything that shows a value
//! goes through [`format::Show`] and is generic over the scalar, so both traces render through
//! the same table and step code.
//!
//! Lessons (`L`, `lesson.rs`): a lesson's steps name places in the trace; opening one puts its
//! text beside the step pane and takes the stepper there, robot and state included.

pub mod app;
pub mod format;
pub mod keys;
pub mod lesson;
pub mod render;
pub mod substitute;
pub mod terminal;

pub use app::{Action, App, Mode, update};
pub use render::render;

use crate::cli::StateArgs;
use crossterm::event;
use ratatui::layout::Rect;
use std::io::{self, IsTerminal};
use std::process::ExitCode;

/// `nelab [ROBOT…] [--lang pt|en] [STATE]`: loads the first robot, checks for a terminal, runs the stepper.
/// Exit status 0 on quit; 2 on bad input or without a terminal (messages on stderr).
pub fn main(robots: &[String], lang: Option<&str>, args: &StateArgs) -> ExitCode {
    let app = match App::new(robots, args) {
        Ok(app) => app.with_language(lang),
        Err(e) => {
            crate::report::print_error(&e);
            return ExitCode::from(2);
        }
    };
    if !(io::stdin().is_terminal() && io::stdout().is_terminal()) {
        crate::report::print_error(&format!(
            "the stepper needs a terminal (stdin and stdout are not both a TTY)\n  hint: for the same steps as text, run `nelab trace {}` (add --format json for scripts)",
            app.model.id
        ));
        return ExitCode::from(2);
    }
    match run(app) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            crate::report::print_error(&format!("the terminal failed: {e}"));
            ExitCode::from(2)
        }
    }
}

/// Runs the stepper in the terminal until the user quits; the terminal always comes back
/// (see `terminal.rs`). Ctrl-C arrives as a key in raw mode and quits like `q`.
///
/// # Errors
/// The terminal cannot be set up, drawn on or read from.
pub fn run(mut app: App) -> io::Result<()> {
    let mut terminal = terminal::enter()?;
    let result = event_loop(&mut terminal, &mut app);
    terminal::restore();
    result
}

fn event_loop(terminal: &mut ratatui::DefaultTerminal, app: &mut App) -> io::Result<()> {
    let test_panic = std::env::var_os(terminal::TEST_PANIC).is_some_and(|v| v == "1");
    while app.running {
        terminal.draw(|frame| render(app, frame))?;
        assert!(!test_panic, "{} is set: the stepper panics after its first frame", terminal::TEST_PANIC);
        let event = event::read()?;
        let size = terminal.size()?;
        if let Some(action) = keys::action(app, &event, Rect::new(0, 0, size.width, size.height)) {
            update(app, action);
        }
    }
    Ok(())
}
