//! The terminal, set up and always given back: raw mode, the alternate screen and mouse
//! reporting are turned off on quit, on an error, on a panic (the hook ratatui installs, plus
//! ours for the mouse) and on SIGINT, SIGTERM, SIGHUP or SIGQUIT sent from outside (the
//! process then exits with 128 + the signal's number, as a shell expects).

use ratatui::crossterm::event::{DisableMouseCapture, EnableMouseCapture};
use ratatui::crossterm::execute;
use signal_hook::consts::{SIGHUP, SIGINT, SIGQUIT, SIGTERM};
use signal_hook::iterator::Signals;
use std::io;

/// Set when the stepper should panic after its first frame (`NELAB_TEST_PANIC=1`): the only
/// way a test can check, end to end, that a panic gives the terminal back.
pub const TEST_PANIC: &str = "NELAB_TEST_PANIC";

/// Raw mode, alternate screen and mouse reporting off; the cursor shown.
pub fn restore() {
    let _ = execute!(io::stdout(), DisableMouseCapture);
    ratatui::restore();
}

/// Enters the stepper's terminal: panic hook, signal handler, raw mode, alternate screen, mouse.
///
/// # Errors
/// The terminal cannot be set up (it is given back first).
pub fn enter() -> io::Result<ratatui::DefaultTerminal> {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let _ = execute!(io::stdout(), DisableMouseCapture);
        previous(info);
    }));
    restore_on_signals()?;
    let terminal = ratatui::try_init().and_then(|t| execute!(io::stdout(), EnableMouseCapture).map(|()| t));
    if terminal.is_err() {
        restore();
    }
    terminal
}

/// A thread that waits for a terminating signal, gives the terminal back and exits 128 + signal.
fn restore_on_signals() -> io::Result<()> {
    let mut signals = Signals::new([SIGINT, SIGTERM, SIGHUP, SIGQUIT])?;
    std::thread::Builder::new().name("signals".into()).spawn(move || {
        if let Some(signal) = signals.forever().next() {
            restore();
            std::process::exit(128 + signal);
        }
    })?;
    Ok(())
}
