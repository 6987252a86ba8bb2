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
pub mod camera;
pub mod format;
pub mod keys;
pub mod lesson;
pub mod plot;
pub mod render;
pub mod terminal;
pub mod theme;

pub use app::{Action, App, Mode, update};
pub use render::render;
pub use theme::ThemeName;

use crate::i18n::{Lang, Msg};
use crate::workbench::Inputs;
use ratatui::crossterm::event;
use ratatui::layout::Rect;
use std::io::{self, IsTerminal, Write};
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// How the stepper starts: `--lang`, `--theme`, `--play-seconds`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Options<'a> {
    /// `--lang`: `pt` or `en` (default: from the environment).
    pub lang: Option<&'a str>,
    /// `--theme`: the colour theme.
    pub theme: ThemeName,
    /// Auto-play's interval in seconds (default [`app::PLAY_SECONDS`]).
    pub play_seconds: Option<f64>,
}

/// `nelab [ROBOT…] [--lang pt|en] [--theme T] [--play-seconds S] [STATE]`: loads the first
/// robot, checks for a terminal, runs the stepper; on exit writes the commands `x` printed to
/// stdout. Exit status 0 on quit; 2 on bad input or without a terminal (messages on stderr).
pub fn main(robots: &[String], options: Options, inputs: &Inputs) -> ExitCode {
    let lang = Lang::detect(options.lang);
    let mut app = match App::new(robots, inputs) {
        Ok(app) => app.with_lang(lang),
        Err(e) => {
            crate::report::print_error(&e);
            return ExitCode::from(2);
        }
    };
    app.theme = options.theme;
    if let Some(s) = options.play_seconds {
        if !(app::PLAY_FASTEST..=app::PLAY_SLOWEST).contains(&s) {
            crate::report::print_error(&format!(
                "--play-seconds {s} is out of range\n  hint: between {} and {} seconds a step",
                app::PLAY_FASTEST,
                app::PLAY_SLOWEST
            ));
            return ExitCode::from(2);
        }
        app.play_seconds = s;
    }
    if !(io::stdin().is_terminal() && io::stdout().is_terminal()) {
        crate::report::print_error(&Msg::NoTerminal { robot: &app.model().id }.text(lang));
        return ExitCode::from(2);
    }
    let mut commands = Vec::new();
    let result = run_collecting(app, &mut commands);
    let mut stdout = io::stdout();
    for c in &commands {
        // A closed or full stdout loses the command, never the terminal or the exit status.
        let _ = writeln!(stdout, "{c}");
    }
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            crate::report::print_error(&Msg::TerminalFailed { why: &e.to_string() }.text(lang));
            ExitCode::from(2)
        }
    }
}

/// [`run`], keeping the commands `x` printed (they go to stdout once the screen is restored).
fn run_collecting(app: App, commands: &mut Vec<String>) -> io::Result<()> {
    let mut app = app;
    let result = run_app(&mut app);
    commands.append(&mut app.commands);
    result
}

/// Runs the stepper in the terminal until the user quits.
///
/// # Errors
/// The terminal cannot be set up, drawn on or read from.
pub fn run(mut app: App) -> io::Result<()> {
    run_app(&mut app)
}

/// The event loop between the terminal's set-up and its restore: the terminal always comes
/// back, on quit, on an error, on a panic or a signal (see `terminal.rs`). Ctrl-C arrives as a
/// key in raw mode and quits like `q`.
///
/// # Errors
/// The terminal cannot be set up, drawn on or read from.
fn run_app(app: &mut App) -> io::Result<()> {
    let mut terminal = terminal::enter()?;
    let result = event_loop(&mut terminal, app);
    terminal::restore();
    result
}

/// While waiting for a key, how often the loop looks whether it was stopped and continued.
const RESUME_CHECK: Duration = Duration::from_millis(200);

/// At most this many events already waiting are applied before the next frame (a paste
/// arrives as one key event per character: one frame for all of them, not one each).
const EVENTS_PER_FRAME: usize = 4096;

/// Draw, wait for an event (while auto-play runs, at most until its next tick), update every
/// event already waiting, draw again. After a stop (Ctrl-Z) and `fg` the screen is drawn whole.
fn event_loop(terminal: &mut ratatui::DefaultTerminal, app: &mut App) -> io::Result<()> {
    let test_panic = std::env::var_os(terminal::TEST_PANIC).is_some_and(|v| v == "1");
    let mut next_tick = Instant::now();
    while app.running {
        if terminal::take_resumed() {
            terminal.clear()?;
        }
        terminal.draw(|frame| render(app, frame))?;
        assert!(!test_panic, "{} is set: the stepper panics after its first frame", terminal::TEST_PANIC);
        let interval = Duration::from_secs_f64(app.play_seconds);
        if app.playing {
            // Never further than one interval ahead (it may have shortened), never behind.
            let now = Instant::now();
            next_tick = next_tick.clamp(now, now + interval);
        } else {
            next_tick = Instant::now() + interval;
        }
        let Some(event) = wait(app.playing.then_some(next_tick))? else {
            if app.playing && Instant::now() >= next_tick {
                next_tick += interval;
                update(app, Action::Tick);
            }
            continue;
        };
        let size = terminal.size()?;
        let area = Rect::new(0, 0, size.width, size.height);
        handle(app, &event, area);
        for _ in 1..EVENTS_PER_FRAME {
            if !app.running || !event::poll(Duration::ZERO)? {
                break;
            }
            handle(app, &event::read()?, area);
        }
    }
    Ok(())
}

/// The next event, or `None` at `deadline` or when the stepper was continued after a stop.
fn wait(deadline: Option<Instant>) -> io::Result<Option<event::Event>> {
    loop {
        let left = deadline.map_or(RESUME_CHECK, |d| d.saturating_duration_since(Instant::now()).min(RESUME_CHECK));
        if event::poll(left)? {
            return event::read().map(Some);
        }
        if terminal::resumed() || deadline.is_some_and(|d| Instant::now() >= d) {
            return Ok(None);
        }
    }
}

/// One event applied: Ctrl-Z stops the stepper, anything else goes through [`update`].
fn handle(app: &mut App, event: &event::Event, area: Rect) {
    match keys::action(app, event, area) {
        Some(Action::Suspend) => terminal::suspend(),
        Some(action) => update(app, action),
        None => {}
    }
}
