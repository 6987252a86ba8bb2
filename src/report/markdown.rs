//! `trace --format markdown`: a worked solution to hand out, one table per iteration.

use super::substitute::{Operands, named_inline, substitute};
use super::{
    Run, compact, compact_list, convention_words, html_safe, state_units, tau_with_units, unit, vector_values,
    with_units,
};
use crate::dynamics::Phase;
use crate::dynamics::latex_to_unicode;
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
    let _ = writeln!(out, "# Newton–Euler: {} — {}\n", html_safe(&model.id), html_safe(&model.name));
    let _ = writeln!(out, "- convention: {}", convention_words(robot.convention));
    if !model.source.is_empty() {
        let _ = writeln!(out, "- source: {}", html_safe(&model.source));
    }
    let parameters: Vec<String> = model.parameters.iter().map(|p| format!("{} = {}", p.name, p.value)).collect();
    let _ =
        writeln!(out, "- parameters: {}", if parameters.is_empty() { "none".into() } else { parameters.join(", ") });
    let _ = writeln!(
        out,
        "- q = {}, q̇ = {}, q̈ = {}",
        with_units(&state.q, state_units(robot, 0), compact),
        with_units(&state.qd, state_units(robot, 1), compact),
        with_units(&state.qdd, state_units(robot, 2), compact)
    );
    let _ = writeln!(out, "- gravity g = {} m/s² in {{0}}, so v̇₀ = −g", compact_list(robot.gravity.as_slice()));
    let show = |x: &f64| compact(*x);
    let operands = Operands { robot, state, trace, show: &show };
    let mut current = String::new();
    for step in &trace.steps {
        let this = heading(step.phase, step.link);
        if this != current {
            let _ = writeln!(out, "\n## {this}\n\n| eq. | formula | with the values | result |\n|---|---|---|---|");
            current = this;
        }
        let values = vector_values(&step.value);
        let value = if values.len() == 1 { compact(values[0]) } else { compact_list(&values) };
        let formula = step.equation.formula_unicode(step.link, robot.dof());
        let worked = substitute(&operands, step);
        let mut with_values =
            if worked.rhs.is_empty() { String::new() } else { format!("= {}", latex_to_unicode(&worked.rhs)) };
        for (name, value) in &worked.where_ {
            let _ = write!(with_values, "; {} = {}", latex_to_unicode(name), named_inline(value));
        }
        let _ = writeln!(
            out,
            "| {} | {} | {with_values} | {} = {value} {} |",
            step.equation.label(),
            formula,
            step.notation(),
            unit(*robot, step).unicode
        );
    }
    let _ = writeln!(out, "\n## Result\n\nτ = {}", tau_with_units(robot, &trace.tau, compact));
    out
}
