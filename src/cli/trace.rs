//! `nelab trace ROBOT [STATE]`: every quantity of every iteration, numerically.

use super::{Failure, StateArgs, TraceFormat};
use crate::dynamics::trace;
use crate::report::{Run, json, latex, markdown, table};
use crate::robot::resolve;
use std::io::Write;

pub(crate) fn run(name: &str, args: &StateArgs, format: TraceFormat, out: &mut dyn Write) -> Result<(), Failure> {
    let setup = args.setup(resolve(name)?)?;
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
