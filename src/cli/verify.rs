//! `nelab verify ROBOT FILE`: a student's own program's results against the recursion's. Per
//! group of states that differ alike: the first differing quantity, its equation of the notes
//! with nelab's values of the operands, expected, given and their difference, and the slip
//! (a mistaken recursion, or the neighbouring frame) that gives the values given.

use super::batch::{ArmArgs, open_input, row_error};
use super::check::language;
use super::{CliError, Failure, Status};
use crate::dynamics::{Phase, Robot, Trace, trace};
use crate::i18n::verify::VerifyMsg;
use crate::i18n::{Lang, Message};
use crate::robot::resolve;
use crate::teach::verify::{DumpVerdict, read_answers, verify};
use crate::worked::{Amount, unicode_name, worked};
use std::io::{Read, Write};

/// The largest answer file read (a class's dump is kilobytes).
const MAX_BYTES: u64 = 64 << 20;

#[expect(missing_docs, reason = "clap reads doc comments as help text: this one's help is its fields'")]
#[derive(clap::Args, Debug, Clone, PartialEq)]
pub struct VerifyArgs {
    /// A bundled robot id or a path to a .toml file.
    pub robot: String,
    /// What the student's program wrote: CSV with a header (q1…, qd1…, qdd1…, then tau1 or
    /// tau_1…, w2_x, f0_x …, named as in the notes), its columns separated by commas,
    /// semicolons, tabs or spaces; or JSON (the fields of `trace --format json`, one document
    /// per state); `-` reads standard input.
    pub file: String,
    /// Relative tolerance.
    #[arg(long, default_value_t = 1e-6)]
    pub tol: f64,
    /// Significant digits of the values shown.
    #[arg(long, default_value_t = 6)]
    pub digits: usize,
    #[expect(missing_docs, reason = "clap reads doc comments as help text: a flattened group has none of its own")]
    #[command(flatten)]
    pub arm: ArmArgs,
}

/// `x` with `digits` significant digits, the decimal point in every language.
fn number(x: f64, digits: usize) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let text = format!("{:.*e}", digits.saturating_sub(1), x);
    let Some((_, exponent)) = text.split_once('e') else { return text };
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if !(-4..15).contains(&exponent) {
        return text;
    }
    let decimals = usize::try_from(i32::try_from(digits).unwrap_or(17) - 1 - exponent).unwrap_or(0);
    let fixed = format!("{x:.decimals$}");
    if fixed.contains('.') { fixed.trim_end_matches('0').trim_end_matches('.').to_string() } else { fixed }
}

fn list(values: impl IntoIterator<Item = Option<f64>>, digits: usize) -> String {
    let parts: Vec<String> = values.into_iter().map(|x| x.map_or("·".into(), |x| number(x, digits))).collect();
    format!("[{}]", parts.join(", "))
}

fn amount(a: &Amount<f64>, digits: usize) -> String {
    match a {
        Amount::Scalar(x) => number(*x, digits),
        Amount::Vector(v) => list(v.iter().copied().map(Some), digits),
        Amount::Matrix(m) => {
            let rows: Vec<String> = m.row_iter().map(|r| list(r.iter().copied().map(Some), digits)).collect();
            format!("[{}]", rows.join(", "))
        }
    }
}

/// `1–3, 5`: state numbers (from 1) as ranges.
fn ranges(states: &[usize]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut k = 0;
    while k < states.len() {
        let mut end = k;
        while end + 1 < states.len() && states[end + 1] == states[end] + 1 {
            end += 1;
        }
        parts.push(if end == k { format!("{}", states[k]) } else { format!("{}–{}", states[k], states[end]) });
        k = end + 1;
    }
    parts.join(", ")
}

/// The equation of the differing step with nelab's values of its operands, at `verdict`'s state.
fn equation(robot: &Robot<f64>, verdict: &DumpVerdict, lang: Lang, digits: usize) -> Vec<String> {
    let Some(d) = &verdict.difference else { return Vec::new() };
    let right: Trace<f64> = trace(robot, &verdict.state);
    let Some(step) = right
        .steps
        .iter()
        .find(|s| s.phase != Phase::Init && s.link == d.field.link && s.quantity.json_key() == d.field.key)
    else {
        return Vec::new();
    };
    let w = worked(robot, &verdict.state, &right, step);
    let operands: Vec<String> = w
        .operands
        .iter()
        .filter_map(|(op, value)| Some(format!("{} = {}", unicode_name(op), amount(value.as_ref()?, digits))))
        .collect();
    let mut lines = vec![w.unicode()];
    if !operands.is_empty() {
        lines.push(VerifyMsg::With { operands: &operands.join(", ") }.text(lang));
    }
    lines
}

fn describe(robot: &Robot<f64>, verdict: &DumpVerdict, k: usize, lang: Lang, digits: usize) -> String {
    let s = &verdict.state;
    let numbers = |v: &[f64]| list(v.iter().copied().map(Some), digits);
    let (q, qd, qdd) = (numbers(&s.q), numbers(&s.qd), numbers(&s.qdd));
    let mut text = VerifyMsg::State { k: k + 1, line: verdict.line, q: &q, qd: &qd, qdd: &qdd }.text(lang) + "\n";
    let Some(d) = &verdict.difference else {
        text += &format!("  {}\n", VerifyMsg::Matches { compared: verdict.compared }.text(lang));
        return text;
    };
    let name = d.field.name(robot.convention);
    let differs =
        VerifyMsg::Differs { notation: &d.notation, name: &name, equation: &d.equation, matched: verdict.compared - 1 };
    text += &format!("  {}\n", differs.text(lang));
    for line in equation(robot, verdict, lang, digits) {
        text += &format!("    {line}\n");
    }
    let difference = d.expected.iter().zip(&d.given).map(|(e, g)| g.map(|g| g - e));
    let expected = list(d.expected.iter().copied().map(Some), digits);
    let (given, difference) = (list(d.given.iter().copied(), digits), list(difference, digits));
    for m in [
        VerifyMsg::Expected { value: &expected },
        VerifyMsg::Given { value: &given },
        VerifyMsg::Difference { value: &difference },
    ] {
        text += &format!("    {}\n", m.text(lang));
    }
    if let Some(other) = d.written_in {
        let frame = crate::dynamics::spelling::frame_of(d.field.key, d.field.link, robot.convention);
        text += &format!("    {}\n", VerifyMsg::Frame { notation: &d.notation, other, frame }.text(lang));
    }
    for mistake in &d.mistakes {
        text += &format!("    {}\n", VerifyMsg::Slip { mistake: *mistake }.text(lang));
    }
    text
}

/// States that read alike: the same field differs with the same slips, or all match.
fn alike(a: &DumpVerdict, b: &DumpVerdict) -> bool {
    match (&a.difference, &b.difference) {
        (None, None) => a.compared == b.compared,
        (Some(x), Some(y)) => x.field == y.field && x.mistakes == y.mistakes && x.written_in == y.written_in,
        _ => false,
    }
}

pub(crate) fn run(args: &VerifyArgs, out: &mut dyn Write) -> Result<Status, Failure> {
    let lang = language();
    if !(args.tol.is_finite() && args.tol > 0.0) {
        let tol = args.tol.to_string();
        return Err(CliError::new(VerifyMsg::Tol { tol: &tol }.text(lang)).hint(VerifyMsg::TolHint.text(lang)).into());
    }
    if !(1..=17).contains(&args.digits) {
        return Err(CliError::new(VerifyMsg::Digits.text(lang)).into());
    }
    let bench = args.arm.state_args().workbench(resolve(&args.robot)?)?;
    let file = crate::report::terminal_safe(&args.file);
    let mut text = String::new();
    let input = open_input(Some(&args.file))?;
    input
        .take(MAX_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| CliError::new(VerifyMsg::CannotRead { file: &file, error: &e.to_string() }.text(lang)))?;
    if text.len() as u64 > MAX_BYTES {
        return Err(CliError::new(VerifyMsg::TooLarge { file: &file, mib: MAX_BYTES >> 20 }.text(lang)).into());
    }
    let robot = bench.robot();
    let answers =
        read_answers(&text, robot.dof(), robot.convention, lang).map_err(|e| row_error(Some(&args.file), &e))?;
    let verdicts = verify(robot, &answers, args.tol);
    // One report per group of states that read alike, at its first state.
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (k, v) in verdicts.iter().enumerate() {
        match groups.iter_mut().find(|g| alike(&verdicts[g[0]], v)) {
            Some(g) => g.push(k),
            None => groups.push(vec![k]),
        }
    }
    for group in &groups {
        out.write_all(describe(robot, &verdicts[group[0]], group[0], lang, args.digits).as_bytes())?;
        if group.len() > 1 {
            let states: Vec<usize> = group.iter().map(|k| k + 1).collect();
            writeln!(out, "  {}", VerifyMsg::Same { states: &ranges(&states) }.text(lang))?;
        }
    }
    let differ = verdicts.iter().filter(|v| v.difference.is_some()).count();
    let tol = format!("{:e}", args.tol);
    let summary = VerifyMsg::Summary { matching: verdicts.len() - differ, states: verdicts.len(), tol: &tol };
    writeln!(out, "{}", summary.text(lang))?;
    Ok(if differ == 0 { Status::Done } else { Status::Different })
}
