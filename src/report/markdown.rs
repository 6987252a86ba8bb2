//! `trace --format markdown`: a worked solution to hand out, one table per iteration.

use super::{Run, convention_words, fixed, fixed_list, vector_values};
use crate::dynamics::Phase;
use std::fmt::Write;

fn heading(phase: Phase, link: usize) -> String {
    match phase {
        Phase::Init => "Initialization".into(),
        Phase::Forward => format!("Forward iteration, i = {link}"),
        Phase::Backward => format!("Backward iteration, i = {link}"),
    }
}

/// The trace as Markdown.
pub fn markdown(run: &Run) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let _ = writeln!(out, "# Newton–Euler: {} — {}\n", model.id, model.name);
    let _ = writeln!(out, "- convention: {}", convention_words(robot.convention));
    if !model.source.is_empty() {
        let _ = writeln!(out, "- source: {}", model.source);
    }
    let parameters: Vec<String> = model.parameters.iter().map(|p| format!("{} = {}", p.name, p.value)).collect();
    let _ =
        writeln!(out, "- parameters: {}", if parameters.is_empty() { "none".into() } else { parameters.join(", ") });
    let _ =
        writeln!(out, "- q = {}, q̇ = {}, q̈ = {}", fixed_list(&state.q), fixed_list(&state.qd), fixed_list(&state.qdd));
    let _ = writeln!(out, "- gravity g = {} in {{0}}, so v̇₀ = −g", fixed_list(robot.gravity.as_slice()));
    let mut current = String::new();
    for step in &trace.steps {
        let this = heading(step.phase, step.link);
        if this != current {
            let _ = writeln!(out, "\n## {this}\n\n| eq. | formula | value |\n|---|---|---|");
            current = this;
        }
        let values = vector_values(&step.value);
        let value = if values.len() == 1 { fixed(values[0]) } else { fixed_list(&values) };
        let formula = step.equation.formula_unicode(step.link, robot.dof());
        let _ = writeln!(out, "| {} | {} | {} = {value} |", step.equation.label(), formula, step.notation());
    }
    let _ = writeln!(out, "\n## Result\n\nτ = {}", fixed_list(&trace.tau));
    out
}
