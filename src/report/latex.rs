//! `trace --format latex`: a complete LaTeX document (amsmath) with every step.

use super::display::{Row, align, fits, latex_width, room};
use super::{Run, compact, convention_words, state_units, tau_units, unit, vector_values};
use crate::dynamics::{Phase, Scalar};
use crate::worked::{Amount, Operand, Spelling, Worked, latex_name, print};
use nalgebra::Matrix3;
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
        let base = math_symbol(c).map_or_else(|| c.to_string(), str::to_string);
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

/// A 3×3 matrix's entries as text, row by row.
pub type Rows = [[String; 3]; 3];

/// The value of an operand kept by name and written out below ("where …").
#[derive(Clone, Debug, PartialEq)]
pub enum Named {
    /// A 3×3 matrix (a rotation R or an inertia I), row by row.
    Matrix(Rows),
    /// A 3-vector's entries.
    Vector([String; 3]),
}

/// A worked step's right-hand side with its values put in (LaTeX), and the operands it keeps
/// by name: rotations and inertias always, vectors too when `named` (a formula too wide with
/// every value in place). The right-hand side is empty when there is nothing to put in.
pub fn put_in<T: Scalar>(
    w: &Worked<T>,
    show: &dyn Fn(&T) -> String,
    named: bool,
    spelling: Spelling,
) -> (String, Vec<(String, Named)>) {
    if !w.has_operands() {
        return (String::new(), Vec::new());
    }
    let mut where_: Vec<(String, Named)> = Vec::new();
    let rhs = print(&w.formula.rhs, spelling, &mut |op| {
        let name = latex_name(op);
        let keep = |entry: (String, Named), where_: &mut Vec<(String, Named)>| {
            if !where_.contains(&entry) {
                where_.push(entry);
            }
        };
        match (op, w.value(op)) {
            (Operand::Axis(_), _) => r"\left[0, 0, 1\right]".into(),
            (_, Some(Amount::Matrix(m))) => {
                keep((name.clone(), Named::Matrix(rows(m, show))), &mut where_);
                name
            }
            (Operand::JointRate { .. }, Some(Amount::Scalar(x))) => format!(r"\left({}\right)", show(x)),
            (_, Some(Amount::Scalar(x))) => show(x),
            (Operand::Gravity, Some(Amount::Vector(v))) => row(&[show(&v[0]), show(&v[1]), show(&v[2])]),
            (_, Some(Amount::Vector(v))) => {
                let components = [show(&v[0]), show(&v[1]), show(&v[2])];
                if named {
                    keep((name.clone(), Named::Vector(components)), &mut where_);
                    name
                } else {
                    row(&components)
                }
            }
            (_, None) => name,
        }
    });
    (rhs, where_)
}

/// `\left[x, y, z\right]`.
fn row(v: &[String; 3]) -> String {
    format!(r"\left[{}, {}, {}\right]", v[0], v[1], v[2])
}

/// A matrix's entries as text.
pub fn rows<T: Scalar>(m: &Matrix3<T>, show: &dyn Fn(&T) -> String) -> Rows {
    std::array::from_fn(|r| std::array::from_fn(|c| show(&m[(r, c)])))
}

/// A named value in LaTeX: a matrix by rows, a vector as a column.
pub fn named_latex(value: &Named) -> String {
    let lines: Vec<String> = match value {
        Named::Matrix(rows) => rows.iter().map(|r| r.join(" & ")).collect(),
        Named::Vector(v) => v.to_vec(),
    };
    format!(r"\begin{{bmatrix}} {} \end{{bmatrix}}", lines.join(r" \\ "))
}

/// One worked step as an `align*` display: the formula (its left-hand side after `tag`), the
/// same formula with the values put in — vectors in place when the line can be broken to
/// fit, else kept by name and written out below with the matrices ("where …") — and the
/// result, `values` (as `show` writes them) with `unit`.
pub fn worked<T: Scalar>(
    w: &Worked<T>,
    show: &dyn Fn(&T) -> String,
    tag: &str,
    values: &[String],
    unit: &str,
) -> String {
    let lhs = w.lhs_latex();
    let rhs = print(&w.formula.rhs, Spelling::LATEX, &mut |op| latex_name(op));
    let head = Row::new(format!("{tag}{lhs}"), format!("= {rhs}"));
    let room = room(latex_width(&head.lhs));
    let inline = put_in(w, show, false, Spelling::LATEX);
    let (put, where_) = if inline.0.is_empty() || fits(&format!("= {}", inline.0), room) {
        inline
    } else {
        put_in(w, show, true, Spelling::LATEX)
    };
    let mut rows = vec![head];
    // Every operand kept by name reads as the formula again: say it once.
    if !put.is_empty() && put != rhs {
        rows.push(Row::new("", format!("= {put}")));
    }
    let lead = r"\qquad\text{where }";
    for (name, value) in &where_ {
        match value {
            Named::Vector(v) => rows.extend(value_rows(lead, name, v, "", room, r"\qquad\qquad")),
            Named::Matrix(_) => rows.push(Row::new("", format!("{lead}{name} = {}", named_latex(value)))),
        }
    }
    let suffix = if unit.is_empty() { String::new() } else { format!(r"\;{unit}") };
    rows.extend(value_rows("", &lhs, values, &suffix, room, r"\qquad"));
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

/// The one LaTeX document nelab writes: article, 11 pt (the width `display` lays out for),
/// amsmath, displays that may break across pages; `heading` is LaTeX already escaped.
pub fn document(heading: &str, body: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, r"\documentclass[11pt]{{article}}");
    let _ = writeln!(out, r"\usepackage[utf8]{{inputenc}}");
    let _ = writeln!(out, r"\usepackage{{amsmath}}");
    let _ = writeln!(out, r"\allowdisplaybreaks");
    let _ = writeln!(out, r"\begin{{document}}");
    let _ = writeln!(out, r"\section*{{\raggedright {heading}}}");
    out.push_str(body);
    let _ = writeln!(out, r"\end{{document}}");
    out
}

/// The trace as a LaTeX document.
pub fn latex(run: &Run) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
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
        let w = crate::worked::worked(robot, state, trace, step);
        out.push_str(&worked(&w, &show, &tag, &values, unit(*robot, step).latex));
    }
    let tau: Vec<String> =
        trace.tau.iter().zip(tau_units(robot)).map(|(x, u)| format!(r"{}\,{}", compact(*x), u.latex)).collect();
    let _ = writeln!(out, r"\subsection*{{Result}}");
    let _ = writeln!(out, r"{{\raggedright $\tau = ({})$\par}}", tau.join(r",\allowbreak "));
    document(&format!("Newton--Euler: {} --- {}", super::latex_text(&model.id), super::latex_text(&model.name.to_string())), &out)
}
