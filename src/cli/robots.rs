//! `nelab robots`: the bundled robots, one per line.

use super::Failure;
use crate::report::pad;
use crate::robot::{BUNDLED, resolve};
use std::io::Write;

pub(crate) fn run(out: &mut dyn Write) -> Result<(), Failure> {
    writeln!(out, "{}{}{}{}source", pad("id", 15), pad("name", 40), pad("joints", 8), pad("convention", 12))?;
    for (id, _) in BUNDLED {
        let model = resolve(id)?;
        writeln!(
            out,
            "{}{}{}{}{}",
            pad(id, 15),
            pad(&model.name, 40),
            pad(&model.joints(), 8),
            pad(&model.convention.to_string(), 12),
            model.source
        )?;
    }
    Ok(())
}
