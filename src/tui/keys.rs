//! Terminal events → [`Action`]s. The mapping depends only on what is open (an overlay,
//! view mode, a lesson) and, for the mouse wheel, on which pane lies under the pointer.

use super::app::{Action, App, Overlay, Scroll};
use super::camera::Preset;
use super::render::regions;
use ratatui::crossterm::event::{Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseEvent, MouseEventKind};
use ratatui::layout::{Position, Rect};

/// Degrees one key press turns the view.
pub const TURN: f64 = 15.0;

/// The action for a terminal event on a screen of size `area`, if any.
pub fn action(app: &App, event: &Event, area: Rect) -> Option<Action> {
    match event {
        Event::Key(key) if key.kind != KeyEventKind::Release => key_action(app, key),
        Event::Mouse(mouse) => mouse_action(app, *mouse, area),
        Event::Resize(..) => Some(Action::Resize),
        _ => None,
    }
}

/// The action for a key press.
pub fn key_action(app: &App, key: &KeyEvent) -> Option<Action> {
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    if ctrl && matches!(key.code, KeyCode::Char('c' | 'C')) {
        return Some(Action::Quit);
    }
    if ctrl && matches!(key.code, KeyCode::Char('z' | 'Z')) {
        return Some(Action::Suspend);
    }
    match &app.overlay {
        Overlay::Help => return help_key(key),
        Overlay::Picker { .. } => return picker_key(key),
        Overlay::Editor(_) => return editor_key(key, ctrl),
        Overlay::Lessons { .. } => return lessons_key(key),
        Overlay::Pose { .. } => return pose_key(key),
        Overlay::None => {}
    }
    if app.view_mode
        && let Some(a) = view_key(key)
    {
        return Some(a);
    }
    if app.plot.is_some()
        && let Some(a) = super::plot::key_action(key.code)
    {
        return Some(a);
    }
    if app.lesson.is_some()
        && let Some(a) = lesson_key(key)
    {
        return Some(a);
    }
    let action = match key.code {
        KeyCode::Right | KeyCode::Char('l') => Action::Next,
        KeyCode::Left | KeyCode::Char('h') => Action::Previous,
        KeyCode::PageDown => Action::NextLink,
        KeyCode::PageUp => Action::PreviousLink,
        KeyCode::Home => Action::First,
        KeyCode::End => Action::Last,
        KeyCode::Down | KeyCode::Char('j') => Action::Scroll(Scroll::Step, 1),
        KeyCode::Up | KeyCode::Char('k') => Action::Scroll(Scroll::Step, -1),
        KeyCode::Char('>') => Action::Scroll(Scroll::Table, 1),
        KeyCode::Char('<') => Action::Scroll(Scroll::Table, -1),
        KeyCode::Char('?') => Action::Help,
        KeyCode::Char('r') => Action::Picker,
        KeyCode::Char('e') => Action::Edit,
        KeyCode::Char('s') => Action::ToggleMode,
        KeyCode::Char('L') => Action::Lessons,
        KeyCode::Char('g') => Action::ToggleGravity,
        KeyCode::Char('v') => Action::ToggleViewMode,
        KeyCode::Char('t') => Action::Plot,
        KeyCode::Char(c @ '0'..='3') => Action::Preset(preset(c)),
        KeyCode::Char('a') => Action::ToggleArmOnly,
        KeyCode::Char('c') => Action::CycleTheme,
        KeyCode::Char('m') => Action::Pose,
        KeyCode::Char(' ') => Action::TogglePlay,
        KeyCode::Char('+' | '=') => Action::Faster,
        KeyCode::Char('-') => Action::Slower,
        KeyCode::Char('x') => Action::PrintCommand,
        KeyCode::Char('f') => Action::ToggleQuiz,
        // Esc closes what is open (a lesson, the arm view, auto-play) and never quits.
        KeyCode::Esc => Action::Close,
        KeyCode::Char('q') => Action::Quit,
        _ => return None,
    };
    Some(action)
}

fn preset(c: char) -> Preset {
    match c {
        '1' => Preset::XY,
        '2' => Preset::XZ,
        '3' => Preset::YZ,
        _ => Preset::Oblique,
    }
}

/// View mode: arrows (and h j k l) turn, 0–3 pick a preset, v / Esc / Enter leave.
fn view_key(key: &KeyEvent) -> Option<Action> {
    let turn = |azimuth, elevation| Some(Action::Turn { azimuth, elevation });
    match key.code {
        KeyCode::Left | KeyCode::Char('h') => turn(-TURN, 0.0),
        KeyCode::Right | KeyCode::Char('l') => turn(TURN, 0.0),
        KeyCode::Up | KeyCode::Char('k') => turn(0.0, TURN),
        KeyCode::Down | KeyCode::Char('j') => turn(0.0, -TURN),
        KeyCode::Char('v') | KeyCode::Esc | KeyCode::Enter => Some(Action::ToggleViewMode),
        _ => None,
    }
}

/// A lesson is open: n p (] [) its steps, J K scroll its pane, Esc closes it (L too).
fn lesson_key(key: &KeyEvent) -> Option<Action> {
    Some(match key.code {
        KeyCode::Char('n' | ']') => Action::LessonNext,
        KeyCode::Char('p' | '[') => Action::LessonPrevious,
        KeyCode::Char('J') => Action::Scroll(Scroll::Lesson, 1),
        KeyCode::Char('K') => Action::Scroll(Scroll::Lesson, -1),
        KeyCode::Esc => Action::Close,
        _ => return None,
    })
}

fn lessons_key(key: &KeyEvent) -> Option<Action> {
    Some(match key.code {
        KeyCode::Up | KeyCode::Char('k') => Action::Up,
        KeyCode::Down | KeyCode::Char('j') => Action::Down,
        KeyCode::Home => Action::First,
        KeyCode::End => Action::Last,
        KeyCode::Enter => Action::Confirm,
        KeyCode::Esc | KeyCode::Char('q' | 'L') => Action::Close,
        _ => return None,
    })
}

/// The sliders: ↑↓ choose, ←/→ move (Shift: fine), Home/End the range's ends, m/Esc close.
fn pose_key(key: &KeyEvent) -> Option<Action> {
    let fine = key.modifiers.contains(KeyModifiers::SHIFT);
    Some(match key.code {
        KeyCode::Up | KeyCode::Char('k') | KeyCode::BackTab => Action::Up,
        KeyCode::Down | KeyCode::Char('j') | KeyCode::Tab => Action::Down,
        KeyCode::Left => Action::Slide { direction: -1, fine },
        KeyCode::Right => Action::Slide { direction: 1, fine },
        KeyCode::Char('h') => Action::Slide { direction: -1, fine: false },
        KeyCode::Char('l') => Action::Slide { direction: 1, fine: false },
        KeyCode::Char('H') => Action::Slide { direction: -1, fine: true },
        KeyCode::Char('L') => Action::Slide { direction: 1, fine: true },
        KeyCode::Home => Action::First,
        KeyCode::End => Action::Last,
        KeyCode::Char(' ') => Action::TogglePlay,
        KeyCode::Char('m') | KeyCode::Esc | KeyCode::Enter => Action::Close,
        KeyCode::Char('q') => Action::Quit,
        _ => return None,
    })
}

fn help_key(key: &KeyEvent) -> Option<Action> {
    Some(match key.code {
        KeyCode::Char('?' | 'q') | KeyCode::Esc | KeyCode::Enter => Action::Close,
        KeyCode::Up | KeyCode::Char('k') => Action::Up,
        KeyCode::Down | KeyCode::Char('j') => Action::Down,
        _ => return None,
    })
}

fn picker_key(key: &KeyEvent) -> Option<Action> {
    Some(match key.code {
        KeyCode::Up | KeyCode::Char('k') => Action::Up,
        KeyCode::Down | KeyCode::Char('j') => Action::Down,
        KeyCode::Home => Action::First,
        KeyCode::End => Action::Last,
        KeyCode::Enter => Action::Confirm,
        KeyCode::Esc | KeyCode::Char('q' | 'r') => Action::Close,
        _ => return None,
    })
}

fn editor_key(key: &KeyEvent, ctrl: bool) -> Option<Action> {
    Some(match key.code {
        KeyCode::Char('u') if ctrl => Action::ClearInput,
        KeyCode::Char(c) if !ctrl => Action::Input(c),
        KeyCode::Backspace => Action::Backspace,
        KeyCode::Enter => Action::Confirm,
        KeyCode::Up | KeyCode::BackTab => Action::Up,
        KeyCode::Down | KeyCode::Tab => Action::Down,
        KeyCode::Esc => Action::Close,
        _ => return None,
    })
}

/// The wheel scrolls the pane under the pointer (an open overlay takes it wherever it is).
fn mouse_action(app: &App, mouse: MouseEvent, area: Rect) -> Option<Action> {
    let delta = match mouse.kind {
        MouseEventKind::ScrollDown | MouseEventKind::ScrollRight => 1,
        MouseEventKind::ScrollUp | MouseEventKind::ScrollLeft => -1,
        _ => return None,
    };
    if app.overlay != Overlay::None {
        return Some(Action::Scroll(Scroll::Overlay, delta));
    }
    let at = Position::new(mouse.column, mouse.row);
    let r = regions(app, area)?;
    if r.table.is_some_and(|t| t.contains(at)) {
        Some(Action::Scroll(Scroll::Table, delta))
    } else if r.lesson.is_some_and(|l| l.contains(at)) {
        Some(Action::Scroll(Scroll::Lesson, delta))
    } else if r.right.contains(at) {
        Some(Action::Scroll(Scroll::Step, delta))
    } else {
        None
    }
}
