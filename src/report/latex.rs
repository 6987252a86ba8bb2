//! `trace --format latex`: a complete LaTeX document (amsmath) with every step.

use super::display::{Row, align, fits, latex_width, room};
use super::substitute::{Named, Operands, named_latex, substitute, substitute_named};
use super::{Run, compact, convention_words, state_units, tau_units, unit, vector_values};
use crate::dynamics::{Phase, Scalar, Step};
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

/// `a`, or a column `\begin{bmatrix} a \\ b \\ c \end{bmatrix}`.
pub fn column(values: &[String]) -> String {
    match values {
        [x] => x.clone(),
        xs => format!(r"\begin{{bmatrix}} {} \end{{bmatrix}}", xs.join(r" \\ ")),
    }
}

/// `x` without one pair of `\left(`…`\right)` around all of it.
fn unwrapped(x: &str) -> &str {
    let Some(inner) = x.strip_prefix(r"\left(").and_then(|r| r.strip_suffix(r"\right)")) else { return x };
    let mut depth = 0i32;
    for (k, _) in inner.match_indices('\\') {
        if inner[k..].starts_with(r"\left") {
            depth += 1;
        } else if inner[k..].starts_with(r"\right") {
            depth -= 1;
            if depth < 0 {
                return x;
            }
        }
    }
    inner
}

/// `lead name = v`, with `v` a column when it fits in `room`, else one row per component
/// `lead (name)_x = …` (each broken between its terms, continued after `hang`). A result
/// (`lead` empty) reads `= v` when whole.
fn value_rows(lead: &str, name: &str, values: &[String], suffix: &str, room: f64, hang: &'static str) -> Vec<Row> {
    let shown = if lead.is_empty() { "" } else { name };
    let whole = format!("{lead}{shown} = {}{suffix}", column(values));
    if values.len() == 1 || latex_width(&whole) <= room {
        let rhs = if values.len() == 1 { format!("{lead}{shown} = {}{suffix}", unwrapped(&values[0])) } else { whole };
        return vec![Row { hang, ..Row::new("", rhs) }];
    }
    ["x", "y", "z"]
        .iter()
        .zip(values)
        .map(|(axis, v)| Row {
            hang,
            ..Row::new("", format!(r"{lead}\left({name}\right)_{{{axis}}} = {}{suffix}", unwrapped(v)))
        })
        .collect()
}

/// One worked step as an `align*` display: the formula (its left-hand side after `tag`), the
/// same formula with the values put in — vectors in place when the line can be broken to
/// fit, else kept by name and written out below with the matrices ("where …") — and the
/// result, `values` with `unit`.
pub fn worked<T: Scalar>(ops: &Operands<T>, step: &Step<T>, tag: &str, values: &[String], unit: &str) -> String {
    let formula = step.equation.formula_latex(step.link, ops.robot.dof());
    let (lhs, rhs) = formula.split_once(" = ").unwrap_or((&formula, ""));
    let head = Row::new(format!("{tag}{lhs}"), format!("= {rhs}"));
    let room = room(latex_width(&head.lhs));
    let inline = substitute(ops, step);
    let worked = if inline.rhs.is_empty() || fits(&format!("= {}", inline.rhs), room) {
        inline
    } else {
        substitute_named(ops, step)
    };
    let mut rows = vec![head];
    if !worked.rhs.is_empty() {
        rows.push(Row::new("", format!("= {}", worked.rhs)));
    }
    let lead = r"\qquad\text{where }";
    for (name, value) in &worked.where_ {
        match value {
            Named::Vector(v) => rows.extend(value_rows(lead, name, v, "", room, r"\qquad\qquad")),
            Named::Matrix(_) => rows.push(Row::new("", format!("{lead}{name} = {}", named_latex(value)))),
        }
    }
    let suffix = if unit.is_empty() { String::new() } else { format!(r"\;{unit}") };
    rows.extend(value_rows("", lhs, values, &suffix, room, r"\qquad"));
    format!("\\begin{{align*}}\n{}\\end{{align*}}\n", align(&rows))
}

/// A step's citation beside its formula (`\text{(11)}\quad`), or, when it is long (Craig's
/// names), as a line of text before the display.
pub fn tag(label: &str, out: &mut String) -> String {
    let text = format!(r"\text{{{}}}\quad ", escape(label));
    if latex_width(&text) <= 40.0 {
        text
    } else {
        let _ = writeln!(out, "\\noindent {}", escape(label));
        String::new()
    }
}

/// The trace as a LaTeX document.
pub fn latex(run: &Run) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let _ = writeln!(out, r"\documentclass[11pt]{{article}}");
    let _ = writeln!(out, r"\usepackage[utf8]{{inputenc}}");
    let _ = writeln!(out, r"\usepackage{{amsmath}}");
    let _ = writeln!(out, r"\allowdisplaybreaks");
    let _ = writeln!(out, r"\begin{{document}}");
    let _ =
        writeln!(out, r"\section*{{\raggedright Newton--Euler: {} --- {}}}", escape(&model.id), escape(&model.name));
    let _ = writeln!(out, r"{{\raggedright Convention: {}.\\", escape(convention_words(robot.convention)));
    let vector = |v: &[f64]| format!("({})", v.iter().map(|x| compact(*x)).collect::<Vec<_>>().join(r",\allowbreak "));
    let with_units = |v: &[f64], order: usize| {
        let parts: Vec<String> = v
            .iter()
            .zip(state_units(robot, order))
            .map(|(x, u)| format!(r"{}\,\mathrm{{{}}}", compact(*x), u.replace('²', "^2")))
            .collect();
        format!("({})", parts.join(r",\allowbreak "))
    };
    let _ = writeln!(
        out,
        r"$q = {}$, $\dot q = {}$, $\ddot q = {}$, $g = {}\,\mathrm{{m/s^2}}$.",
        with_units(&state.q, 0),
        with_units(&state.qd, 1),
        with_units(&state.qdd, 2),
        vector(robot.gravity.as_slice())
    );
    let _ = writeln!(out, r"\par}}");
    let show = |x: &f64| compact(*x);
    let operands = Operands { robot, state, trace, show: &show };
    let mut section = None;
    for step in &trace.steps {
        let this = (step.phase, if step.phase == Phase::Init { 0 } else { step.link });
        if section != Some(this) {
            let title = match step.phase {
                Phase::Init => "Initialization".to_string(),
                Phase::Forward => format!("Forward iteration, $i = {}$", step.link),
                Phase::Backward => format!("Backward iteration, $i = {}$", step.link),
            };
            let _ = writeln!(out, r"\subsection*{{{title}}}");
            section = Some(this);
        }
        let values: Vec<String> = vector_values(&step.value).into_iter().map(compact).collect();
        let tag = tag(&step.equation.label(), &mut out);
        out.push_str(&worked(&operands, step, &tag, &values, unit(*robot, step).latex));
    }
    let tau: Vec<String> =
        trace.tau.iter().zip(tau_units(robot)).map(|(x, u)| format!(r"{}\,{}", compact(*x), u.latex)).collect();
    let _ = writeln!(out, r"\subsection*{{Result}}");
    let _ = writeln!(out, r"{{\raggedright $\tau = ({})$\par}}", tau.join(r",\allowbreak "));
    let _ = writeln!(out, r"\end{{document}}");
    out
}
