//! Robot files: the TOML format of SPEC §1 → validation → [`RobotModel`]; the bundled robots.

mod bundled;
mod error;
mod key_path;
mod load;
mod model;
mod raw;
mod read;

pub use bundled::{BUNDLED, DEFAULT};
pub use error::{Place, RobotError, Warning};
pub use load::{load, load_with};
pub use model::{Floats, LinkModel, Parameter, Reading, RobotModel, StateModel, TipModel, UnknownParameter};
pub use read::{MAX_FILE_BYTES, read_text};

use crate::i18n::FileMsg;

use std::path::Path;

/// A bundled robot's id or a path to a `.toml` file → the model.
///
/// # Errors
/// An unknown id (with the near one), an unreadable file, or the file's first problem.
pub fn resolve(name: &str) -> Result<RobotModel, RobotError> {
    resolve_with(name, Floats::Exact)
}

/// [`resolve`], with a file's floats read as `floats` says (bundled robots write theirs exactly).
///
/// # Errors
/// As [`resolve`].
pub fn resolve_with(name: &str, floats: Floats) -> Result<RobotModel, RobotError> {
    let path = Path::new(name);
    if !BUNDLED.iter().any(|(id, _)| *id == name) && (path.extension().is_some_and(|e| e == "toml") || path.exists()) {
        let text = read_text(path).map_err(|e| e.hint(&FileMsg::GiveRobot))?;
        let id = path.file_stem().map_or_else(|| name.to_string(), |s| s.to_string_lossy().into_owned());
        return load_with(&id, name, &text, floats);
    }
    bundled(name)
}

/// The bundled robot `name`, read from the program itself (never from a file).
///
/// # Errors
/// No bundled robot has that name (the near one and the list in the hint).
pub fn bundled(name: &str) -> Result<RobotModel, RobotError> {
    if let Some((id, text)) = BUNDLED.iter().find(|(id, _)| *id == name) {
        return load(id, &format!("robots/{id}.toml"), text);
    }
    let ids = BUNDLED.iter().map(|(id, _)| *id);
    let near = crate::suggest::nearest(name, ids.clone());
    let list = ids.collect::<Vec<_>>().join(", ");
    Err(RobotError::whole("", &FileMsg::NoSuchRobot { name }).hint(&FileMsg::BundledRobots { near, list: &list }))
}

/// The robot a homework sheet names: a bundled id, or a `.toml` file relative to the sheet's
/// folder. Nothing else is read, and an error never shows a line of the file (an autograder
/// may hand the message back to students).
///
/// # Errors
/// Anything but a bundled id or a `.toml` path, or the file's first problem (without its text).
pub fn resolve_from_sheet(name: &str, sheet: &Path) -> Result<RobotModel, RobotError> {
    if BUNDLED.iter().any(|(id, _)| *id == name) {
        return resolve(name);
    }
    let refused = |e: RobotError| RobotError { key: "robot".into(), ..e }.hint(&FileMsg::SheetRobot);
    if Path::new(name).extension().is_none_or(|e| e != "toml") {
        let name = crate::report::terminal_safe(name);
        return Err(refused(RobotError::whole("", &FileMsg::NotARobotName { name: &name })));
    }
    let path = sheet.parent().unwrap_or(Path::new("")).join(name);
    let text = read_text(&path).map_err(refused)?;
    let id = path.file_stem().map_or_else(|| name.to_string(), |s| s.to_string_lossy().into_owned());
    load(&id, &path.display().to_string(), &text).map_err(|e| match e.place {
        // The place, not the line: the file may be anything that happens to end in .toml.
        Some(p) => {
            let message = e.message.clone().map(|m| format!("{}:{}:{}: {m}", p.file, p.line, p.column));
            RobotError { place: None, message, ..e }
        }
        None => e,
    })
}
