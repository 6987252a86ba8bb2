//! `trace --format table`: the board, one line per step, within 100 columns.

use super::{
    Run, compact, convention_words, fixed, fixed_list, pad, state_units, tau_with_units, unit, vector_values,
    with_units,
};
use crate::dynamics::{Equation, Phase, Quantity};
use std::fmt::Write;

/// The short citation for the table's narrow column: `(11)`, `§4.4`, `Craig ω̇`.
fn short_label(equation: Equation, quantity: Quantity) -> String {
    match equation {
        Equation::Craig(_) => format!("Craig {}", quantity.symbol()),
        other => other.label(),
    }
}

/// The whole trace as a table.
pub fn table(run: &Run) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let _ = writeln!(out, "{} — {}", super::terminal_safe(&model.id), super::terminal_safe(&model.name));
    let _ = writeln!(out, "{} joints {}, {}", robot.dof(), robot.joints(), convention_words(robot.convention));
    let _ = writeln!(out, "q   = {}", with_units(&state.q, state_units(robot, 0), compact));
    let _ = writeln!(out, "q̇   = {}", with_units(&state.qd, state_units(robot, 1), compact));
    let _ = writeln!(out, "q̈   = {}", with_units(&state.qdd, state_units(robot, 2), compact));
    let _ = writeln!(out, "g   = {} m/s²   (v̇₀ = −g)", fixed_list(robot.gravity.as_slice()));
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "{:>4}  {}{}{}{:>14}{:>14}{:>14}  unit",
        "step",
        pad("eq.", 10),
        pad("quantity", 10),
        pad("frame", 7),
        "x",
        "y",
        "z"
    );
    let _ = writeln!(out, "{}", "─".repeat(81));
    let mut heading = String::new();
    for (k, step) in trace.steps.iter().enumerate() {
        let this = match step.phase {
            Phase::Init => "initialization".to_string(),
            phase => format!("{} iteration, i = {}", phase, step.link),
        };
        if this != heading {
            let _ = writeln!(out, "{this}");
            heading = this;
        }
        let frame = if step.quantity == Quantity::Tau { String::new() } else { format!("{{{}}}", step.frame) };
        let values: String = match vector_values(&step.value).as_slice() {
            [x] => format!("{:>42}", fixed(*x)),
            xs => xs.iter().map(|x| format!("{:>14}", fixed(*x))).collect(),
        };
        let label = short_label(step.equation, step.quantity);
        let unit = unit(robot, step).unicode;
        let _ = writeln!(
            out,
            "{:>4}  {}{}{}{values}  {unit}",
            k + 1,
            pad(&label, 10),
            pad(&step.notation(), 10),
            pad(&frame, 7)
        );
    }
    let _ = writeln!(out, "{}", "─".repeat(81));
    let _ = writeln!(out, "τ = {}", tau_with_units(robot, &trace.tau, fixed));
    out
}
