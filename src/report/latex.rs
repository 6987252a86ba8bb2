//! `trace --format latex`: a complete LaTeX document (amsmath) with every step.

use super::display::{Row, align, fits, latex_width, room};
use super::handout::{Item, arm, block, block_title, groups, number, parameters, pi_multiple, word};
use super::{Run, state_units, tau_units, unit, vector_values};
use crate::dynamics::{JointKind, JointState, Robot, Scalar};
use crate::i18n::Lang;
use crate::i18n::document::DocMsg;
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

/// `a`, or a small column (a result in a handout's row).
pub fn result_column(values: &[String]) -> String {
    match values {
        [x] => x.clone(),
        xs => small_column(xs),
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
    let vector = |v: &[String; 3]| if spelling.columns { small_column(v) } else { transposed_row(v) };
    let rhs = print(&w.formula.rhs, spelling, &mut |op| {
        let name = latex_name(op);
        let keep = |entry: (String, Named), where_: &mut Vec<(String, Named)>| {
            if !where_.contains(&entry) {
                where_.push(entry);
            }
        };
        match (op, w.value(op)) {
            (Operand::Axis(_), _) => vector(&["0".into(), "0".into(), "1".into()]),
            (_, Some(Amount::Matrix(m))) => {
                keep((name.clone(), Named::Matrix(rows(m, show))), &mut where_);
                name
            }
            (_, Some(Amount::Scalar(x))) => factor(&show(x)),
            (Operand::Gravity, Some(Amount::Vector(v))) => vector(&[show(&v[0]), show(&v[1]), show(&v[2])]),
            (_, Some(Amount::Vector(v))) => {
                let components = [show(&v[0]), show(&v[1]), show(&v[2])];
                if named {
                    keep((name.clone(), Named::Vector(components)), &mut where_);
                    name
                } else {
                    vector(&components)
                }
            }
            (_, None) => name,
        }
    });
    (rhs, where_)
}

/// A value standing as a factor of a product: in parentheses only when precedence needs them
/// (a sum of terms, or a leading minus sign), `\dot{\theta}_{1}` and `0.5` bare.
pub fn factor(x: &str) -> String {
    if x.starts_with('-') || super::display::terms(x).len() > 1 { format!(r"\left({x}\right)") } else { x.to_string() }
}

/// A vector put into a formula: a small column.
pub fn small_column(v: &[String]) -> String {
    format!(r"\left[\begin{{smallmatrix}} {} \end{{smallmatrix}}\right]", v.join(r" \\ "))
}

/// `\left[x, y, z\right]^{T}`: a column on one line.
fn transposed_row(v: &[String; 3]) -> String {
    format!(r"\left[{}, {}, {}\right]^{{T}}", v[0], v[1], v[2])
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

/// The one LaTeX document nelab writes: article, 11 pt, a 16 × 24 cm text block that fits
/// A4 and letter alike (the width `display` lays out for), babel in `lang` (Portuguese
/// hyphenation), amsmath and TikZ, displays that may break across pages; `heading` is LaTeX
/// already escaped.
pub fn document(lang: Lang, heading: &str, body: &str) -> String {
    let babel = match lang {
        Lang::Pt => "brazil",
        Lang::En | Lang::Xx => "english",
    };
    let mut out = String::new();
    let _ = writeln!(out, r"\documentclass[11pt,a4paper]{{article}}");
    let _ = writeln!(out, r"\usepackage[utf8]{{inputenc}}");
    let _ = writeln!(out, r"\usepackage[{babel}]{{babel}}");
    let _ = writeln!(out, r"\usepackage[textwidth=16cm,textheight=24cm,centering]{{geometry}}");
    let _ = writeln!(out, r"\usepackage{{amsmath}}");
    let _ = writeln!(out, r"\usepackage{{tikz}}");
    let _ = writeln!(out, r"\allowdisplaybreaks");
    let _ = writeln!(out, r"\setlength{{\parindent}}{{0pt}}");
    // Compact headings and displays: a handout, not a book.
    let _ = writeln!(
        out,
        r"\makeatletter\renewcommand\subsection{{\@startsection{{subsection}}{{2}}{{0pt}}{{-2ex plus -0.5ex}}{{0.8ex}}{{\normalfont\large\bfseries}}}}\makeatother"
    );
    let _ = writeln!(
        out,
        r"\AtBeginDocument{{\setlength{{\abovedisplayskip}}{{5pt plus 2pt}}\setlength{{\belowdisplayskip}}{{5pt plus 2pt}}\setlength{{\jot}}{{2pt}}}}"
    );
    let _ = writeln!(out, r"\begin{{document}}");
    let _ = writeln!(out, r"\section*{{\raggedright {heading}}}");
    out.push_str(body);
    let _ = writeln!(out, r"\end{{document}}");
    out
}

/// A joint state's vector as a column: π multiples as fractions of π at revolute joints, the
/// unit after the column when the joints share it, else after each entry.
pub fn state_column(values: &[f64], units: &[&str], joints: &[JointKind]) -> String {
    let entry = |k: usize, x: f64| {
        let revolute = joints.get(k) == Some(&JointKind::Revolute);
        if revolute && units[k] == "rad" { pi_multiple(x).unwrap_or_else(|| number(x)) } else { number(x) }
    };
    let latex_unit = |u: &str| format!(r"\mathrm{{{}}}", u.replace('²', "^2"));
    let shared = units.iter().all(|u| *u == units[0]);
    let entries: Vec<String> = values
        .iter()
        .enumerate()
        .map(|(k, x)| if shared { entry(k, *x) } else { format!(r"{}\,{}", entry(k, *x), latex_unit(units[k])) })
        .collect();
    let unit = if shared && !units.is_empty() { format!(r"\;{}", latex_unit(units[0])) } else { String::new() };
    format!("{}{unit}", column(&entries))
}

/// The state and gravity of a document, said once: `State: q = […], q̇ = […], q̈ = […], ⁰g = […]`,
/// each a column with its units (π multiples as written at revolute joints).
pub fn state_line(robot: &Robot<f64>, state: &JointState<f64>, lang: Lang) -> String {
    let joints = robot.joint_kinds();
    let units = |order| state_units(robot, order);
    let g: Vec<String> = robot.gravity.iter().map(|x| number(*x)).collect();
    format!(
        "{}: \\[ q = {},\\quad \\dot q = {},\\quad \\ddot q = {},\\quad {{}}^{{0}}g = {}\\;\\mathrm{{m/s^2}} \\]\n",
        word(lang, &DocMsg::State),
        state_column(&state.q, &units(0), &joints),
        state_column(&state.qd, &units(1), &joints),
        state_column(&state.qdd, &units(2), &joints),
        column(&g)
    )
}

/// The trace as a LaTeX handout (see [`handout`](super::handout)).
pub fn latex(run: &Run, lang: Lang) -> String {
    let Run { model, robot, state, trace } = run;
    let mut out = String::new();
    let _ = writeln!(out, "{}\\par\\smallskip", word(lang, &DocMsg::Convention(robot.convention)));
    out.push_str(&arm(model, robot, &state.q, lang, &DocMsg::Drawing { links: robot.dof() }));
    let tau: Vec<String> =
        trace.tau.iter().zip(tau_units(robot)).map(|(x, u)| format!(r"{}\,{}", number(*x), u.latex)).collect();
    out.push_str(&state_line(robot, state, lang));
    let _ = writeln!(out, "{}\\par", parameters(model, lang));
    let show = |x: &f64| number(*x);
    let mut said = Vec::new();
    for (phase, link, range) in groups(&trace.steps) {
        let _ = writeln!(out, r"\subsection*{{{}}}", word(lang, &block_title(phase, link)));
        let items: Vec<Item<f64>> = trace.steps[range]
            .iter()
            .map(|step| Item {
                worked: crate::worked::worked(*robot, *state, *trace, step),
                label: step.equation.label(),
                values: vector_values(&step.value).into_iter().map(number).collect(),
                unit: unit(*robot, step).latex,
            })
            .collect();
        out.push_str(&block(&items, &show, &mut said, lang));
    }
    let _ = writeln!(out, r"\subsection*{{{}}}", word(lang, &DocMsg::Result));
    let _ = writeln!(out, r"\[ \tau = {} \]", column(&tau));
    document(lang, &word(lang, &DocMsg::Heading { id: &model.id, name: &model.name.text(lang) }), &out)
}
