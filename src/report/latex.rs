//! `trace --format latex`: a complete LaTeX document (amsmath) with every step.

use super::substitute::{Operands, bmatrix, substitute};
use super::{Run, compact, convention_words, state_units, tau_units, unit, vector_values};
use crate::dynamics::Phase;
use std::fmt::Write;

/// The LaTeX for one non-ASCII symbol of our labels, in math mode.
fn math_symbol(c: char) -> Option<&'static str> {
    Some(match c {
        'ω' => r"\omega",
        'τ' => r"\tau",
        'θ' => r"\theta",
        'ᵀ' => r"^{T}",
        '×' => r"\times",
        '→' => r"\to",
        _ => return None,
    })
}

/// Escapes text (not mathematics) for LaTeX; symbols such as ω̇ become `$\dot{\omega}$`.
pub fn escape(text: &str) -> String {
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::new();
    let mut k = 0;
    while k < chars.len() {
        let c = chars[k];
        let accent = match chars.get(k + 1) {
            Some('\u{307}') => Some(r"\dot"),
            Some('\u{308}') => Some(r"\ddot"),
            Some('\u{302}') => Some(r"\hat"),
            _ => None,
        };
        let base = math_symbol(c).map(str::to_string).unwrap_or_else(|| c.to_string());
        if let Some(accent) = accent {
            let _ = write!(out, "${accent}{{{base}}}$");
            k += 2;
            continue;
        }
        match c {
            '\\' => out.push_str(r"\textbackslash{}"),
            '&' | '%' | '$' | '#' | '_' | '{' | '}' => {
                out.push('\\');
                out.push(c);
            }
            '~' => out.push_str(r"\textasciitilde{}"),
            '^' => out.push_str(r"\textasciicircum{}"),
            '–' => out.push_str("--"),
            '—' => out.push_str("---"),
            '§' => out.push_str(r"\S{}"),
            c if math_symbol(c).is_some() => {
                let _ = write!(out, "${base}$");
            }
            c => out.push(c),
        }
        k += 1;
    }
    out
}

fn column(values: &[f64]) -> String {
    let numbers: Vec<String> = values.iter().map(|x| compact(*x)).collect();
    match numbers.as_slice() {
        [x] => x.clone(),
        xs => format!(r"\begin{{bmatrix}} {} \end{{bmatrix}}", xs.join(r" \\ ")),
    }
}

/// The trace as a LaTeX document.
pub fn latex(run: &Run) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let _ = writeln!(out, r"\documentclass{{article}}");
    let _ = writeln!(out, r"\usepackage[utf8]{{inputenc}}");
    let _ = writeln!(out, r"\usepackage{{amsmath}}");
    let _ = writeln!(out, r"\begin{{document}}");
    let _ = writeln!(out, r"\section*{{Newton--Euler: {} --- {}}}", escape(&model.id), escape(&model.name));
    let _ = writeln!(out, r"Convention: {}.\\", escape(convention_words(robot.convention)));
    let vector = |v: &[f64]| format!("({})", v.iter().map(|x| compact(*x)).collect::<Vec<_>>().join(", "));
    let with_units = |v: &[f64], order: usize| {
        let parts: Vec<String> = v
            .iter()
            .zip(state_units(robot, order))
            .map(|(x, u)| format!(r"{}\,\mathrm{{{}}}", compact(*x), u.replace('²', "^2")))
            .collect();
        format!("({})", parts.join(", "))
    };
    let _ = writeln!(
        out,
        r"$q = {}$, $\dot q = {}$, $\ddot q = {}$, $g = {}\,\mathrm{{m/s^2}}$.",
        with_units(&state.q, 0),
        with_units(&state.qd, 1),
        with_units(&state.qdd, 2),
        vector(robot.gravity.as_slice())
    );
    let show = |x: &f64| compact(*x);
    let operands = Operands { robot, state, trace, show: &show };
    let mut phase = None;
    let mut link = usize::MAX;
    for step in &trace.steps {
        if phase != Some(step.phase) || (step.phase != Phase::Init && link != step.link) {
            if phase.is_some() {
                let _ = writeln!(out, r"\end{{align*}}");
            }
            let title = match step.phase {
                Phase::Init => "Initialization".to_string(),
                Phase::Forward => format!("Forward iteration, $i = {}$", step.link),
                Phase::Backward => format!("Backward iteration, $i = {}$", step.link),
            };
            let _ = writeln!(out, r"\subsection*{{{title}}}");
            let _ = writeln!(out, r"\begin{{align*}}");
            phase = Some(step.phase);
            link = step.link;
        }
        let formula = step.equation.formula_latex(step.link, robot.dof());
        let (lhs, rhs) = formula.split_once(" = ").unwrap_or((&formula, ""));
        let value = column(&vector_values(&step.value));
        let tag = escape(&step.equation.label());
        let worked = substitute(&operands, step);
        let _ = writeln!(out, r"{lhs} &= {rhs} && \text{{{tag}}} \\");
        if !worked.rhs.is_empty() {
            let _ = writeln!(out, r"&= {} \\", worked.rhs);
        }
        for (name, rows) in &worked.where_ {
            let _ = writeln!(out, r"&\qquad\text{{where }} {name} = {} \\", bmatrix(rows));
        }
        let _ = writeln!(out, r"&= {value}\;{} \\", unit(*robot, step).latex);
    }
    if phase.is_some() {
        let _ = writeln!(out, r"\end{{align*}}");
    }
    let tau: Vec<String> =
        trace.tau.iter().zip(tau_units(robot)).map(|(x, u)| format!(r"{}\,{}", compact(*x), u.latex)).collect();
    let _ = writeln!(out, r"\subsection*{{Result}}");
    let _ = writeln!(out, r"\[ \tau = ({}) \]", tau.join(", "));
    let _ = writeln!(out, r"\end{{document}}");
    out
}
