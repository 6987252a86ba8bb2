//! `nelab exercise [--seed N] [--joints RRP]`: a new arm and state with its answer key.

use super::{CliError, Failure, document_lang};
use crate::dynamics::{Convention, JointKind};
use crate::report::exercise::Exercise;
use crate::robot::load;
use crate::teach::exercise::{answer_key, generate};
use std::io::Write;

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone)]
pub struct ExerciseArgs {
    /// The exercise's number: the same seed gives the same exercise (default: from the clock).
    #[arg(long)]
    pub seed: Option<u64>,
    /// The joints, base to tip: R (revolute) and P (prismatic), 1 to 6 of them.
    #[arg(long, default_value = "RR")]
    pub joints: String,
    /// Frames: standard (the notes) or modified (Craig).
    #[arg(long, default_value = "standard", value_parser = ["standard", "modified"])]
    pub convention: String,
    /// Leave out the answer key (the sheet for the students).
    #[arg(long)]
    pub no_key: bool,
    /// The robot file (toml), or a problem sheet to print (latex) or read (markdown).
    #[arg(long, value_enum, default_value_t = ExerciseFormat::Toml)]
    pub format: ExerciseFormat,
}

#[expect(missing_docs, reason = "clap reads doc comments as help text: the variants' docs are the help")]
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExerciseFormat {
    /// The robot file, with the key in comments.
    Toml,
    /// A problem sheet as a LaTeX document, the key after a page break.
    Latex,
    /// The problem sheet in Markdown.
    Markdown,
}

pub(crate) fn run(args: &ExerciseArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let joints: Vec<JointKind> = args
        .joints
        .chars()
        .map(|c| match c.to_ascii_uppercase() {
            'R' => Ok(JointKind::Revolute),
            'P' => Ok(JointKind::Prismatic),
            other => Err(CliError::new(format!("--joints {}: `{other}` is not a joint", args.joints))
                .hint("use R (revolute) and P (prismatic), e.g. --joints RRP")),
        })
        .collect::<Result<_, _>>()?;
    if joints.is_empty() || joints.len() > 6 {
        return Err(CliError::new(format!("--joints {}: give 1 to 6 joints", args.joints))
            .hint("e.g. --joints RRP")
            .into());
    }
    let seed = args.seed.unwrap_or_else(|| {
        std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(1, |d| d.as_secs() % 100_000)
    });
    let convention = if args.convention == "modified" { Convention::Modified } else { Convention::Standard };
    let text = generate(seed, &joints, convention);
    let model = load(&format!("exercise-{seed}"), "exercise.toml", &text)?;
    let sheet = Exercise { model: &model, seed, key: !args.no_key, lang: document_lang() };
    match args.format {
        ExerciseFormat::Latex => return Ok(out.write_all(crate::report::exercise::latex(&sheet).as_bytes())?),
        ExerciseFormat::Markdown => return Ok(out.write_all(crate::report::exercise::markdown(&sheet).as_bytes())?),
        ExerciseFormat::Toml => {}
    }
    writeln!(
        out,
        "# nelab exercise --seed {seed} --joints {}; save as exercise.toml, then `nelab exercise.toml`",
        args.joints
    )?;
    out.write_all(text.as_bytes())?;
    if !args.no_key {
        out.write_all(answer_key(&model).as_bytes())?;
    }
    Ok(())
}
