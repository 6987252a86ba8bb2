//! `nelab plot ROBOT --from Q --to Q … -o FILE.svg|.png`: τᵢ(t) along a quintic move, with
//! the M q̈ / V / G parts, for a handout.

use super::batch::ArmArgs;
use super::trajectory::{MAX_PLOT_STEPS, MoveArgs};
use super::{CliError, Failure};
use crate::batch::profile;
use crate::i18n::Message;
use crate::i18n::limits::{LimitWhat, LimitsMsg, lang};
use crate::i18n::{Lang, ReportMsg};
use crate::plot::draw;
use crate::report::terminal_safe;
use std::io::Write;
use std::path::{Path, PathBuf};

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct PlotArgs {
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub motion: MoveArgs,
    /// The figure: a .svg or .png file (a regular file, new or existing; never a FIFO or a device).
    #[arg(short, long, value_name = "FILE")]
    pub output: PathBuf,
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub arm: ArmArgs,
}

pub(crate) fn run(args: &PlotArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let (model, path) = args.motion.path(&args.arm.set, MAX_PLOT_STEPS, LimitWhat::FigureSamples)?;
    regular_output(&args.output)?;
    let bench = args.arm.state_args().workbench(model)?;
    let samples = profile(bench.robot(), &path, args.motion.steps);
    let lang = Lang::detect(None);
    let (robot, seconds) = (bench.model().name.text(lang), path.duration().to_string());
    let title = ReportMsg::PlotTitle { robot: &robot, seconds: &seconds }.text(lang);
    let file = terminal_safe(&args.output.display().to_string());
    draw(&samples, &bench.robot().joint_kinds(), &title, &args.output).map_err(|e| {
        let why = e.text(lang);
        CliError::new(ReportMsg::CannotDraw { file: &file, why: &why }.text(lang)).hint(ReportMsg::DrawHint.text(lang))
    })?;
    let wrote = ReportMsg::Wrote { file: &file, samples: samples.len(), joints: bench.robot().dof() };
    writeln!(out, "{}", wrote.text(lang))?;
    Ok(())
}

/// `-o` names a regular file or nothing yet: a FIFO would block the writer forever, a device
/// or a folder is no figure.
fn regular_output(path: &Path) -> Result<(), CliError> {
    match std::fs::metadata(path) {
        Ok(meta) if !meta.is_file() => {
            let lang = lang();
            let shown = terminal_safe(&path.display().to_string());
            Err(CliError::new(LimitsMsg::NotRegularOutput { path: &shown }.text(lang))
                .hint(LimitsMsg::NotRegularOutputHint.text(lang)))
        }
        _ => Ok(()),
    }
}
