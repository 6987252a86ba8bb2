//! `nelab plot ROBOT --from Q --to Q … -o FILE.svg|.png`: τᵢ(t) along a quintic move, with
//! the M q̈ / V / G parts, for a handout.

use super::batch::ArmArgs;
use super::trajectory::MoveArgs;
use super::{CliError, Failure};
use crate::batch::profile;
use crate::plot::draw;
use std::io::Write;
use std::path::PathBuf;

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct PlotArgs {
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub motion: MoveArgs,
    /// The figure: a .svg or .png file.
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub arm: ArmArgs,
}

pub(crate) fn run(args: &PlotArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let (model, path) = args.motion.path(&args.arm.set)?;
    let bench = args.arm.state_args().workbench(model)?;
    let samples = profile(bench.robot(), &path, args.motion.steps);
    let title = format!("{}: τ(t) = M q̈ + V + G along a quintic move of {} s", bench.model().name, path.duration());
    draw(&samples, &bench.robot().joint_kinds(), &title, &args.output).map_err(|e| {
        CliError::new(format!("cannot draw {}: {}", args.output.display(), e.0)).hint("give -o tau.svg or -o tau.png")
    })?;
    writeln!(out, "wrote {} ({} samples, {} joints)", args.output.display(), samples.len(), bench.robot().dof())?;
    Ok(())
}
