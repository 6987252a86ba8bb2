//! `trace --format markdown`: a worked solution to hand out, one table per iteration. The
//! formulas and the values put in are math (`$…$`, as GitHub and Markdown previews render
//! it); the results are Unicode, readable anywhere.

use super::handout::block_title;
use super::latex::{Named, put_in};
use super::{
    Run, compact, compact_list, html_safe, markdown_text, state_units, tau_with_units, unit, vector_values, with_units,
};
use crate::i18n::Message;
use crate::i18n::document::DocMsg;
use crate::worked::{Spelling, latex_name, print};
use std::fmt::Write;

/// A named value on one line, in math: `\left[\left[a, b, c\right], …\right]` (no `\\`, which
/// Markdown would read as an escape).
fn inline(value: &Named) -> String {
    let row = |r: &[String]| format!(r"\left[{}\right]", r.join(", "));
    match value {
        Named::Matrix(rows) => row(&rows.iter().map(|r| row(r)).collect::<Vec<_>>()),
        Named::Vector(v) => row(v),
    }
}

/// The trace as Markdown.
pub fn markdown(run: &Run, lang: crate::i18n::Lang) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let words = |m: DocMsg| markdown_text(&m.text(lang));
    let _ = writeln!(out, "# {}\n", words(DocMsg::Heading { id: &model.id, name: &model.name.text(lang) }));
    let _ = writeln!(out, "- {}", words(DocMsg::Convention(robot.convention)));
    if !model.source.is_empty() {
        let _ = writeln!(out, "- {}: {}", words(DocMsg::Source), markdown_text(&model.source));
    }
    let parameters: Vec<String> =
        model.parameters.iter().map(|p| format!("{} = {}", html_safe(&p.name), p.value)).collect();
    let list = if parameters.is_empty() { words(DocMsg::NoParameters) } else { parameters.join(", ") };
    let _ = writeln!(out, "- {}: {list}", words(DocMsg::Parameters));
    let _ = writeln!(
        out,
        "- {}: q = {}, q̇ = {}, q̈ = {}",
        words(DocMsg::State),
        with_units(&state.q, state_units(robot, 0), compact),
        with_units(&state.qd, state_units(robot, 1), compact),
        with_units(&state.qdd, state_units(robot, 2), compact)
    );
    let _ = writeln!(out, "- {} ⁰g = {} m/s²", words(DocMsg::Gravity), compact_list(robot.gravity.as_slice()));
    let show = |x: &f64| compact(*x);
    let mut current = String::new();
    for step in &trace.steps {
        let this = words(block_title(step.phase, step.link));
        if this != current {
            let columns = DocMsg::Columns.text(lang).replace('|', " | ");
            let _ = writeln!(out, "\n## {this}\n\n| {columns} |\n|---|---|---|---|");
            current = this;
        }
        let values = vector_values(&step.value);
        let value = if values.len() == 1 { compact(values[0]) } else { compact_list(&values) };
        let w = crate::worked::worked(*robot, *state, *trace, step);
        let side = |t| print(t, Spelling::MARKDOWN, &mut |op| latex_name(op));
        let formula = format!("${} = {}$", side(&w.formula.lhs), side(&w.formula.rhs));
        let (rhs, where_) = put_in(&w, &show, false, Spelling::MARKDOWN);
        let mut with_values = if rhs.is_empty() { String::new() } else { format!("$= {rhs}$") };
        for (name, value) in &where_ {
            let _ = write!(with_values, "; ${name} = {}$", inline(value));
        }
        let _ = writeln!(
            out,
            "| {} | {formula} | {with_values} | {} = {value} {} |",
            step.equation.label(),
            step.notation(),
            unit(*robot, step).unicode
        );
    }
    let _ = writeln!(out, "\n## {}\n\nτ = {}", words(DocMsg::Result), tau_with_units(robot, &trace.tau, compact));
    out
}
