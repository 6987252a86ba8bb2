//! `nelab show ROBOT`: the DH table, the inertial parameters and the warnings.

use super::Failure;
use crate::dynamics::Convention;
use crate::i18n::{Lang, ReportMsg};
use crate::report::pad;
use crate::robot::{RobotModel, resolve};
use crate::symbolic::Expr;
use crate::workbench::apply_overrides;
use std::io::Write;

/// An expression, with its number when it is not already one: `l1 (= 1)`.
fn with_value(model: &RobotModel, e: &Expr) -> String {
    let lang = Lang::detect(None);
    if e.as_num().is_some() {
        crate::report::fixed(model.evaluate(e)).trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        let v = crate::report::fixed(model.evaluate(e));
        let v = v.trim_end_matches('0').trim_end_matches('.');
        // A deeply nested value (tan(tan(…))) is small as a graph but huge written out.
        let size = e.tree_size();
        if size > 2000 { ReportMsg::LongExpression { size, value: v }.text(lang) } else { format!("{e} (= {v})") }
    }
}

fn triple(model: &RobotModel, v: &[Expr; 3]) -> String {
    format!("[{}]", v.iter().map(|e| with_value(model, e)).collect::<Vec<_>>().join(", "))
}

pub(crate) fn run(name: &str, set: &[String], sink: &mut dyn Write) -> Result<(), Failure> {
    let mut model = resolve(name)?;
    apply_overrides(&mut model, set)?;
    // Names, sources and warnings come from the file: shown, never obeyed by the terminal.
    let mut text: Vec<u8> = Vec::new();
    let out = &mut text;
    let lang = Lang::detect(None);
    let say = |m: ReportMsg| m.text(lang);
    writeln!(out, "{} — {}", model.id, model.name.text(lang))?;
    if !model.summary.is_empty() {
        writeln!(out, "{}", model.summary.text(lang))?;
    }
    if !model.source.is_empty() {
        writeln!(out, "{}: {}", say(ReportMsg::Source), model.source)?;
    }
    writeln!(out, "{}", say(ReportMsg::ConventionLine(model.convention)))?;
    writeln!(out, "{}", say(ReportMsg::GravityLine { g: &triple(&model, &model.gravity) }))?;
    writeln!(out, "\n{}", say(ReportMsg::Parameters))?;
    if model.parameters.is_empty() {
        writeln!(out, "  {}", say(ReportMsg::None))?;
    }
    for p in &model.parameters {
        writeln!(out, "  {} = {}", p.name, p.value)?;
    }
    let (a_head, alpha_head) = match model.convention {
        Convention::Standard => ("a_i", "α_i"),
        Convention::Modified => ("a_{i-1}", "α_{i-1}"),
    };
    writeln!(out, "\n{}", say(ReportMsg::DhTable))?;
    writeln!(
        out,
        "  {}{}{}{}{}{}{}",
        pad("i", 4),
        pad(&say(ReportMsg::Joint), 11),
        pad("θ_i", 22),
        pad("d_i", 22),
        pad(a_head, 22),
        pad(alpha_head, 22),
        say(ReportMsg::Range)
    )?;
    for (k, l) in model.links.iter().enumerate() {
        let i = k + 1;
        let variable = |constant: &Expr| {
            if constant.is_zero() { format!("q{i}") } else { format!("q{i} + {}", with_value(&model, constant)) }
        };
        let (theta, d) = match l.joint {
            crate::dynamics::JointKind::Revolute => (variable(&l.theta), with_value(&model, &l.d)),
            crate::dynamics::JointKind::Prismatic => (with_value(&model, &l.theta), variable(&l.d)),
        };
        let range = l.qlim.map_or_else(|| "—".to_string(), |(lo, hi)| format!("[{lo:.4}, {hi:.4}]"));
        writeln!(
            out,
            "  {}{}{}{}{}{}{range}",
            pad(&i.to_string(), 4),
            pad(&say(ReportMsg::JointKind(l.joint)), 11),
            pad(&theta, 22),
            pad(&d, 22),
            pad(&with_value(&model, &l.a), 22),
            pad(&with_value(&model, &l.alpha), 22)
        )?;
    }
    writeln!(out, "\n{}", say(ReportMsg::InertialData))?;
    for (k, l) in model.links.iter().enumerate() {
        let name = l.name.as_ref().map(|n| format!(" ({})", n.text(lang))).unwrap_or_default();
        writeln!(out, "  {}", say(ReportMsg::Link { i: k + 1, name: &name, mass: &with_value(&model, &l.mass) }))?;
        writeln!(out, "    ^iP_ci = {}", triple(&model, &l.p_c))?;
        let rows: Vec<String> = l.inertia.iter().map(|row| triple(&model, row)).collect();
        writeln!(out, "    ^ciI_i = [{}]", rows.join(", "))?;
    }
    if let Some(s) = &model.state {
        let list =
            |v: &[Expr]| format!("[{}]", v.iter().map(std::string::ToString::to_string).collect::<Vec<_>>().join(", "));
        let (q, qd, qdd) = (list(&s.q), list(&s.qd), list(&s.qdd));
        writeln!(out, "\n{}", say(ReportMsg::DefaultState { q: &q, qd: &qd, qdd: &qdd }))?;
    }
    let [force, moment, at] = [&model.tip.force, &model.tip.moment, &model.tip.position].map(|v| triple(&model, v));
    writeln!(out, "{}", say(ReportMsg::TipLoad { force: &force, moment: &moment, at: &at }))?;
    let warnings = model.warnings();
    writeln!(out, "\n{}", say(ReportMsg::Warnings))?;
    if warnings.is_empty() {
        writeln!(out, "  {}", say(ReportMsg::None))?;
    }
    for w in warnings {
        writeln!(out, "  {}", say(ReportMsg::Warning { text: &w.text(lang) }))?;
    }
    sink.write_all(crate::report::terminal_safe(&String::from_utf8_lossy(&text)).as_bytes())?;
    Ok(())
}
