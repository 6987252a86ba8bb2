//! `trace --format table`: the board, one line per step, within 100 columns.

use super::{Run, compact, fixed, fixed_list, pad, state_units, tau_with_units, unit, vector_values, with_units};
use crate::dynamics::{Equation, Quantity};
use crate::i18n::{Lang, ReportMsg};
use std::fmt::Write;

/// The short citation for the table's narrow column: `(11)`, `§4.4`, `Craig ω̇`.
fn short_label(equation: Equation, quantity: Quantity) -> String {
    match equation {
        Equation::Craig(_) => format!("Craig {}", quantity.symbol()),
        other => other.label(),
    }
}

/// `text` right-aligned in `width` columns.
fn pad_left(text: &str, width: usize) -> String {
    format!("{}{text}", " ".repeat(width.saturating_sub(super::display_width(text))))
}

/// The whole trace as a table, its words in `lang`.
pub fn table(run: &Run, lang: Lang) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let _ = writeln!(out, "{} — {}", super::terminal_safe(&model.id), super::terminal_safe(&model.name.text(lang)));
    let joints = ReportMsg::Joints { n: robot.dof(), kinds: &robot.joints(), convention: robot.convention };
    let _ = writeln!(out, "{}", joints.text(lang));
    let _ = writeln!(out, "q   = {}", with_units(&state.q, state_units(robot, 0), compact));
    let _ = writeln!(out, "q̇   = {}", with_units(&state.qd, state_units(robot, 1), compact));
    let _ = writeln!(out, "q̈   = {}", with_units(&state.qdd, state_units(robot, 2), compact));
    let _ = writeln!(out, "g   = {} m/s²   (v̇₀ = −g)", fixed_list(robot.gravity.as_slice()));
    let _ = writeln!(out);
    // The step column fits its heading (at least 4 columns).
    let step_word = ReportMsg::Step.text(lang);
    let step_width = super::display_width(&step_word).max(4);
    let _ = writeln!(
        out,
        "{}  {}{}{}{:>14}{:>14}{:>14}  {}",
        pad_left(&step_word, step_width),
        pad(&ReportMsg::Equation.text(lang), 10),
        pad(&ReportMsg::Quantity.text(lang), 10),
        pad(&ReportMsg::Frame.text(lang), 7),
        "x",
        "y",
        "z",
        ReportMsg::Unit.text(lang)
    );
    let _ = writeln!(out, "{}", "─".repeat(81));
    let mut heading = String::new();
    for (k, step) in trace.steps.iter().enumerate() {
        let this = ReportMsg::Iteration { phase: step.phase, link: step.link }.text(lang);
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
            "{}  {}{}{}{values}  {unit}",
            pad_left(&(k + 1).to_string(), step_width),
            pad(&label, 10),
            pad(&step.notation(), 10),
            pad(&frame, 7)
        );
    }
    let _ = writeln!(out, "{}", "─".repeat(81));
    let _ = writeln!(out, "τ = {}", tau_with_units(robot, &trace.tau, fixed));
    out
}
