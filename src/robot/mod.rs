//! Robot files: the TOML format of SPEC §1 → validation → [`RobotModel`]; the bundled robots.

mod bundled;
mod error;
mod load;
mod model;
mod raw;

pub use bundled::{BUNDLED, DEFAULT};
pub use error::{Place, RobotError, Warning};
pub use load::load;
pub use model::{LinkModel, Parameter, RobotModel, StateModel, TipModel};

use std::path::Path;

/// A bundled robot's id or a path to a `.toml` file → the model.
///
/// # Errors
/// An unknown id (with the near one), an unreadable file, or the file's first problem.
pub fn resolve(name: &str) -> Result<RobotModel, RobotError> {
    if let Some((id, text)) = BUNDLED.iter().find(|(id, _)| *id == name) {
        return load(id, &format!("robots/{id}.toml"), text);
    }
    let path = Path::new(name);
    if path.extension().is_some_and(|e| e == "toml") || path.exists() {
        let text = std::fs::read_to_string(path).map_err(|e| RobotError {
            place: None,
            key: String::new(),
            message: format!("cannot read {name}: {e}"),
            hint: Some("give a bundled robot id (see `nelab robots`) or the path of a .toml file".into()),
        })?;
        let id = path.file_stem().map_or_else(|| name.to_string(), |s| s.to_string_lossy().into_owned());
        return load(&id, name, &text);
    }
    let ids = BUNDLED.iter().map(|(id, _)| *id);
    let near = crate::suggest::nearest(name, ids.clone()).map(|n| format!("did you mean `{n}`? ")).unwrap_or_default();
    Err(RobotError {
        place: None,
        key: String::new(),
        message: format!("no bundled robot `{name}` and no such file"),
        hint: Some(format!("{near}bundled robots: {}", ids.collect::<Vec<_>>().join(", "))),
    })
}
