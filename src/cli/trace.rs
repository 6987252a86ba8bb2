//! `nelab trace ROBOT [STATE]`: every quantity of every iteration, numerically.

use super::{Failure, StateArgs, TraceFormat};
use crate::report::{Run, json, latex, markdown, table};
use crate::robot::resolve;
use std::io::Write;

pub(crate) fn run(
    name: &str,
    args: &StateArgs,
    format: TraceFormat,
    lang: crate::i18n::Lang,
    out: &mut dyn Write,
) -> Result<(), Failure> {
    let bench = args.workbench(resolve(name)?)?;
    // Outside a joint's range is allowed (the recursion does not care) but flagged.
    for (k, q, (lo, hi)) in bench.model().outside_limits(&bench.state().q) {
        let [value, lo, hi] = [q, lo, hi].map(|x| x.to_string());
        let msg = crate::i18n::Msg::JointOutside { joint: k + 1, value: &value, lo: &lo, hi: &hi };
        eprintln!("{}: {}", crate::i18n::CliMsg::Warning.text(lang), msg.text(lang));
    }
    let run = Run { model: bench.model(), robot: bench.robot(), state: bench.state(), trace: bench.trace() };
    let text = match format {
        TraceFormat::Table => table(&run, lang),
        TraceFormat::Json => json(&run) + "\n",
        TraceFormat::Markdown => markdown(&run, lang),
        TraceFormat::Latex => latex(&run, lang),
    };
    out.write_all(text.as_bytes())?;
    Ok(())
}
