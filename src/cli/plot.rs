//! `nelab plot ROBOT --from Q --to Q … -o FILE.svg|.png`: τᵢ(t) along a quintic move, with
//! the M q̈ / V / G parts, for a handout.

use super::batch::ArmArgs;
use super::trajectory::MoveArgs;
use super::{CliError, Failure};
use crate::batch::profile;
use crate::i18n::{Lang, ReportMsg};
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
    let lang = Lang::detect(None);
    let (robot, seconds) = (bench.model().name.text(lang), path.duration().to_string());
    let title = ReportMsg::PlotTitle { robot: &robot, seconds: &seconds }.text(lang);
    let file = args.output.display().to_string();
    draw(&samples, &bench.robot().joint_kinds(), &title, &args.output).map_err(|e| {
        let why = e.text(lang);
        CliError::new(ReportMsg::CannotDraw { file: &file, why: &why }.text(lang)).hint(ReportMsg::DrawHint.text(lang))
    })?;
    let wrote = ReportMsg::Wrote { file: &file, samples: samples.len(), joints: bench.robot().dof() };
    writeln!(out, "{}", wrote.text(lang))?;
    Ok(())
}
