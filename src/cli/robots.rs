//! `nelab robots`: the bundled robots, one per line.

use super::Failure;
use crate::i18n::{Lang, ReportMsg};
use crate::report::{display_width, pad};
use crate::robot::{BUNDLED, resolve};
use std::io::Write;

pub(crate) fn run(out: &mut dyn Write) -> Result<(), Failure> {
    let lang = Lang::detect(None);
    let models = BUNDLED.iter().map(|(id, _)| resolve(id)).collect::<Result<Vec<_>, _>>()?;
    let names: Vec<String> = models.iter().map(|m| m.name.text(lang)).collect();
    // The name column fits the longest name (at least 40 columns).
    let width = names.iter().map(|n| display_width(n) + 2).fold(40, usize::max);
    let head = |m: ReportMsg, width| pad(&m.text(lang), width);
    writeln!(
        out,
        "{}{}{}{}{}",
        head(ReportMsg::Id, 15),
        head(ReportMsg::Name, width),
        head(ReportMsg::JointsColumn, 8),
        head(ReportMsg::ConventionColumn, 12),
        ReportMsg::Source.text(lang)
    )?;
    for ((id, _), (model, name)) in BUNDLED.iter().zip(models.iter().zip(&names)) {
        writeln!(
            out,
            "{}{}{}{}{}",
            pad(id, 15),
            pad(name, width),
            pad(&model.joints(), 8),
            pad(&ReportMsg::ConventionWord(model.convention).text(lang), 12),
            model.source
        )?;
    }
    Ok(())
}
