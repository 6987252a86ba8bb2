//! `nelab sheet ROBOT`: the homework template, a TOML sheet for `nelab check - --answers`.

use super::Failure;
use crate::robot::resolve;
use std::io::Write;

pub(crate) fn run(robot: &str, lang: crate::i18n::Lang, out: &mut dyn Write) -> Result<(), Failure> {
    let model = resolve(robot)?;
    out.write_all(crate::teach::exercise::sheet(&model, robot, lang).as_bytes())?;
    Ok(())
}
