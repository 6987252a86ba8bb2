//! `nelab trace ROBOT [STATE]`: every quantity of every iteration, numerically.

use super::{Failure, StateArgs, TraceFormat};
use crate::dynamics::trace;
use crate::report::{Run, json, latex, markdown, table};
use crate::robot::resolve;
use std::io::Write;

pub(crate) fn run(name: &str, args: &StateArgs, format: TraceFormat, out: &mut dyn Write) -> Result<(), Failure> {
    let setup = args.setup(resolve(name)?)?;
    // Outside a joint's range is allowed (the recursion does not care) but flagged.
    let lang = crate::i18n::Lang::detect(None);
    for (k, q, (lo, hi)) in setup.model.outside_limits(&setup.state.q) {
        let [value, lo, hi] = [q, lo, hi].map(|x| x.to_string());
        let msg = crate::i18n::Msg::JointOutside { joint: k + 1, value: &value, lo: &lo, hi: &hi };
        eprintln!("warning: {}", msg.text(lang));
    }
    let result = trace(&setup.robot, &setup.state);
    let run = Run { model: &setup.model, robot: &setup.robot, state: &setup.state, trace: &result };
    let text = match format {
        TraceFormat::Table => table(&run),
        TraceFormat::Json => json(&run) + "\n",
        TraceFormat::Markdown => markdown(&run),
        TraceFormat::Latex => latex(&run),
    };
    out.write_all(text.as_bytes())?;
    Ok(())
}
