//! `nelab verify ROBOT FILE`: a student's own program's results against the recursion's, the
//! first differing quantity per state with its equation and the misconception it matches.

use super::batch::{ArmArgs, open_input, row_error};
use super::{CliError, Failure, Status};
use crate::robot::resolve;
use crate::teach::verify::{DumpVerdict, read_answers, verify};
use std::io::{Read, Write};

/// The largest answer file read (a class's dump is kilobytes).
const MAX_BYTES: u64 = 64 << 20;

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct VerifyArgs {
    /// A bundled robot id or a path to a .toml file.
    pub robot: String,
    /// What the student's program wrote: CSV (q1…, qd1…, qdd1…, then tau1…, w2_x, …) or JSON
    /// (the fields of `trace --format json`, one document per state); `-` reads standard input.
    pub file: String,
    /// Relative tolerance.
    #[arg(long, default_value_t = 1e-6)]
    pub tol: f64,
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub arm: ArmArgs,
}

fn list(values: impl IntoIterator<Item = Option<f64>>) -> String {
    let parts: Vec<String> = values.into_iter().map(|x| x.map_or("·".into(), |x| format!("{x:?}"))).collect();
    format!("[{}]", parts.join(", "))
}

fn describe(verdict: &DumpVerdict, k: usize) -> String {
    let s = &verdict.state;
    let numbers = |v: &[f64]| list(v.iter().copied().map(Some));
    let mut text = format!(
        "state {} (line {}): q = {}, qd = {}, qdd = {}\n",
        k + 1,
        verdict.line,
        numbers(&s.q),
        numbers(&s.qd),
        numbers(&s.qdd)
    );
    let Some(d) = &verdict.difference else {
        text += &format!("  ok: the {} quantities given match\n", verdict.compared);
        return text;
    };
    let matched = verdict.compared - 1;
    text += &format!(
        "  differs at {} ({}, equation {}){}\n    expected {}\n    given    {}\n",
        d.notation,
        d.field.name(),
        d.equation,
        if matched > 0 { format!(", after {matched} that match") } else { String::new() },
        list(d.expected.iter().copied().map(Some)),
        list(d.given.iter().copied()),
    );
    for m in &d.mistakes {
        let lesson = m.erratum().map(|e| format!(" (`nelab lesson errata`, §{e})")).unwrap_or_default();
        text += &format!("    this is what the recursion gives with {}{lesson}\n", m.describe());
    }
    text
}

pub(crate) fn run(args: &VerifyArgs, out: &mut dyn Write) -> Result<Status, Failure> {
    if !(args.tol.is_finite() && args.tol > 0.0) {
        return Err(CliError::new(format!("--tol {} must be a positive number", args.tol))
            .hint("for example --tol 1e-6")
            .into());
    }
    let bench = args.arm.state_args().workbench(resolve(&args.robot)?)?;
    let mut text = String::new();
    let input = open_input(Some(&args.file))?;
    input
        .take(MAX_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| CliError::new(format!("cannot read {}: {e}", args.file)))?;
    if text.len() as u64 > MAX_BYTES {
        return Err(CliError::new(format!("{} is larger than {} MiB", args.file, MAX_BYTES >> 20)).into());
    }
    let answers = read_answers(&text, bench.robot().dof()).map_err(|e| row_error(Some(&args.file), &e))?;
    let verdicts = verify(bench.robot(), &answers, args.tol);
    for (k, v) in verdicts.iter().enumerate() {
        out.write_all(describe(v, k).as_bytes())?;
    }
    let differ = verdicts.iter().filter(|v| v.difference.is_some()).count();
    writeln!(
        out,
        "{} of {} states match (relative tolerance {:e})",
        verdicts.len() - differ,
        verdicts.len(),
        args.tol
    )?;
    Ok(if differ == 0 { Status::Done } else { Status::Different })
}
