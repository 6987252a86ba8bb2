//! The terminal, set up and always given back: raw mode, the alternate screen and mouse
//! reporting off and the cursor shown on quit, on an error, on a panic (the hook ratatui
//! installs, plus ours for the mouse and the cursor) and on SIGINT, SIGTERM, SIGHUP or SIGQUIT
//! sent from outside (the process then exits with 128 + the signal's number, as a shell
//! expects).
//!
//! Ctrl-Z (a key in raw mode, [`suspend`]) and SIGTSTP from outside stop the stepper as a shell
//! job: the terminal is given back first, so the shell's prompt is readable; on SIGCONT (`fg`)
//! the stepper's terminal is set up again and [`take_resumed`] tells the event loop to redraw
//! the whole screen.

use ratatui::crossterm::cursor::{Hide, Show};
use ratatui::crossterm::event::{DisableMouseCapture, EnableMouseCapture};
use ratatui::crossterm::execute;
use ratatui::crossterm::terminal::{EnterAlternateScreen, enable_raw_mode};
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM, SIGTSTP};
use signal_hook::iterator::Signals;
use std::io;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set when the stepper should panic after its first frame (`NELAB_TEST_PANIC=1`): the only
/// way a test can check, end to end, that a panic gives the terminal back.
pub const TEST_PANIC: &str = "NELAB_TEST_PANIC";

/// The stepper came back from a stop (SIGCONT after SIGTSTP): the screen must be drawn whole.
static RESUMED: AtomicBool = AtomicBool::new(false);

/// Raw mode, alternate screen and mouse reporting off; the cursor shown.
pub fn restore() {
    let _ = execute!(io::stdout(), DisableMouseCapture, Show);
    ratatui::restore();
}

/// Enters the stepper's terminal: panic hook, signal handler, raw mode, alternate screen, mouse.
///
/// # Errors
/// The terminal cannot be set up (it is given back first).
pub fn enter() -> io::Result<ratatui::DefaultTerminal> {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let _ = execute!(io::stdout(), DisableMouseCapture, Show);
        previous(info);
    }));
    restore_on_signals()?;
    let terminal = ratatui::try_init().and_then(|t| execute!(io::stdout(), EnableMouseCapture).map(|()| t));
    if terminal.is_err() {
        restore();
    }
    terminal
}

/// Ctrl-Z: stops the stepper as SIGTSTP from outside does (the signal thread gives the
/// terminal back, stops, and sets it up again on `fg`); returns once that is done, so nothing
/// is drawn over the shell's screen meanwhile.
pub fn suspend() {
    if signal_hook::low_level::raise(SIGTSTP).is_ok() {
        while !resumed() {
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
    }
}

/// Whether the stepper was stopped and continued since the last call: the screen it had is
/// gone, so the next frame must be drawn whole (`Terminal::clear`).
pub fn take_resumed() -> bool {
    RESUMED.swap(false, Ordering::AcqRel)
}

/// Whether a resume waits for [`take_resumed`] (the event loop stops waiting for keys then).
pub fn resumed() -> bool {
    RESUMED.load(Ordering::Acquire)
}

/// The stepper's terminal again after a stop: raw mode, alternate screen, mouse, cursor hidden.
fn resume() {
    let _ = enable_raw_mode();
    let _ = execute!(io::stdout(), EnterAlternateScreen, EnableMouseCapture, Hide);
    RESUMED.store(true, Ordering::Release);
}

/// A thread that waits for signals: SIGTSTP gives the terminal back, stops the process and
/// sets the terminal up again when it continues; a terminating one gives the terminal back and
/// exits 128 + signal.
fn restore_on_signals() -> io::Result<()> {
    let mut signals = Signals::new([SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGTSTP])?;
    std::thread::Builder::new().name("signals".into()).spawn(move || {
        for signal in signals.forever() {
            restore();
            if signal != SIGTSTP {
                std::process::exit(128 + signal);
            }
            // The default action of SIGTSTP: stop here until SIGCONT (`fg`).
            let _ = signal_hook::low_level::emulate_default_handler(SIGTSTP);
            resume();
        }
    })?;
    Ok(())
}
