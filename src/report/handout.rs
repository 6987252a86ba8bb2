//! The document model of a handout: the worked steps of a trace laid out as a lecturer
//! prints them. One block per iteration and link (the initialization once); in a block each
//! step is one row `(11) ¹ω₁ = formula = values put in = result`, continued on aligned lines
//! only where it does not fit; the rotations and inertias a block uses are said once, above
//! it, and never again in the document; vectors are columns; the arm's DH table and drawing
//! head the document, the state and parameters are said once.

use super::display::{Row, align, fits, latex_width, room};
use super::latex::{Named, escape, named_latex, put_in, result_column, small_column};
use crate::dynamics::{Convention, JointKind, Phase, Robot, Scalar, Step};
use crate::i18n::document::DocMsg;
use crate::i18n::{Lang, Message};
use crate::robot::RobotModel;
use crate::symbolic::Expr;
use crate::worked::{Spelling, Worked, latex_name, print};
use std::fmt::Write;

/// A message's text for LaTeX: its words escaped, its mathematics (`math`, already LaTeX, in
/// the order of the fields `build` is given) set in `$…$`.
pub fn latex_text<'a>(lang: Lang, math: &[&str], build: impl FnOnce(&[&'a str]) -> DocMsg<'a>) -> String {
    const MARKS: [&str; 4] = ["\u{e000}", "\u{e001}", "\u{e002}", "\u{e003}"];
    let mut text = escape(&build(&MARKS[..math.len().min(4)]).text(lang));
    for (mark, m) in MARKS.iter().zip(math) {
        text = text.replace(mark, &format!("${m}$"));
    }
    text
}

/// A word of the document, escaped for LaTeX (control characters of a name in it shown, not obeyed).
pub fn word(lang: Lang, msg: &DocMsg) -> String {
    crate::report::latex_text(&msg.text(lang))
}

/// The section heading of a step's block: the initialization, or an iteration at link i.
pub fn block_title(phase: Phase, link: usize) -> DocMsg<'static> {
    match phase {
        Phase::Init => DocMsg::Initialization,
        Phase::Forward => DocMsg::Forward { link },
        Phase::Backward => DocMsg::Backward { link },
    }
}

/// k·π/d for a small d, in LaTeX (`\pi/6`, `-3\pi/4`), when x is one.
pub fn pi_multiple(x: f64) -> Option<String> {
    if x == 0.0 {
        return None;
    }
    [1_i64, 2, 3, 4, 6, 8, 12].iter().find_map(|&d| {
        let k = (x * d as f64 / std::f64::consts::PI).round();
        ((x - k * std::f64::consts::PI / d as f64).abs() < 1e-12 && k != 0.0).then(|| {
            let k = k as i64;
            let sign = if k < 0 { "-" } else { "" };
            let top = match k.abs() {
                1 => r"\pi".to_string(),
                n => format!(r"{n}\pi"),
            };
            if d == 1 { format!("{sign}{top}") } else { format!("{sign}{top}/{d}") }
        })
    })
}

/// A constant of the file (`l1`, `pi/2`, `0.15`) in LaTeX: a number as a decimal (or a
/// multiple of π), an expression over the parameters as written.
pub fn constant(e: &Expr) -> String {
    if e.symbols().is_empty()
        && let Ok(x) = e.eval(&|_| None)
    {
        return pi_multiple(x).unwrap_or_else(|| number(x));
    }
    crate::symbolic::form(e).latex(&[])
}

/// A number in LaTeX, as [`compact`](super::compact) writes it: `1.96137 \cdot 10^{-4}` for
/// `1.96137e-4`.
pub fn number(x: f64) -> String {
    let s = super::compact(x);
    match s.split_once('e') {
        Some((mantissa, exponent)) => format!(r"{mantissa} \cdot 10^{{{}}}", exponent.trim_start_matches('+')),
        None => s,
    }
}

/// `var + c` (or `var`, `var - c`): a joint variable and its constant offset.
fn offset(var: &str, c: &Expr) -> String {
    if c.is_zero() {
        return var.to_string();
    }
    let c = constant(c);
    match c.strip_prefix('-') {
        Some(rest) => format!("{var} - {rest}"),
        None => format!("{var} + {c}"),
    }
}

/// The DH table as a `tabular`: i, θᵢ, dᵢ, aᵢ, αᵢ and the joint's kind (standard DH), or
/// Craig's i, αᵢ₋₁, aᵢ₋₁, dᵢ, θᵢ (modified); the joint variable in its column.
pub fn dh_table(model: &RobotModel, lang: Lang) -> String {
    let modified = model.convention == Convention::Modified;
    let mut out = String::new();
    let _ = writeln!(out, "\\begin{{tabular}}{{c|cccc|l}}");
    let heads = if modified {
        [r"$\alpha_{i-1}$", r"$a_{i-1}$", r"$d_i$", r"$\theta_i$"]
    } else {
        [r"$\theta_i$", r"$d_i$", r"$a_i$", r"$\alpha_i$"]
    };
    let _ = writeln!(out, "$i$ & {} & {} \\\\ \\hline", heads.join(" & "), word(lang, &DocMsg::JointColumn));
    for (k, link) in model.links.iter().enumerate() {
        let i = k + 1;
        let (theta, d) = match link.joint {
            JointKind::Revolute => (offset(&format!(r"\theta_{{{i}}}"), &link.theta), constant(&link.d)),
            JointKind::Prismatic => (constant(&link.theta), offset(&format!("d_{{{i}}}"), &link.d)),
        };
        let (a, alpha) = (constant(&link.a), constant(&link.alpha));
        let cells = if modified { [alpha, a, d, theta] } else { [theta, d, a, alpha] };
        let cells: Vec<String> = cells.iter().map(|c| format!("${c}$")).collect();
        let _ = writeln!(out, "{i} & {} & {} \\\\", cells.join(" & "), word(lang, &DocMsg::Joint(link.joint)));
    }
    let _ = writeln!(out, "\\end{{tabular}}");
    out
}

/// The document's head: the DH table beside the drawing of the arm at `q`, with its caption.
pub fn arm(model: &RobotModel, robot: &Robot<f64>, q: &[f64], lang: Lang, caption: &DocMsg) -> String {
    let mut out = String::new();
    // Side by side at their natural widths (the table's grows with its entries).
    let _ = writeln!(out, "\\begin{{center}}\\begin{{tabular}}{{@{{}}c@{{\\hspace{{1.5em}}}}c@{{}}}}");
    let _ = writeln!(out, "\\begin{{tabular}}[c]{{@{{}}c@{{}}}}{}\\\\[4pt]", word(lang, &DocMsg::DhTable));
    out.push_str(&dh_table(model, lang));
    let _ = writeln!(out, "\\end{{tabular}} &");
    let _ = writeln!(out, "\\begin{{tabular}}[c]{{@{{}}c@{{}}}}");
    out.push_str(&super::drawing::tikz(robot, q));
    let _ = writeln!(out, "\\\\[2pt]\\parbox{{6.5cm}}{{\\centering\\footnotesize {}}}", word(lang, caption));
    let _ = writeln!(out, "\\end{{tabular}}");
    let _ = writeln!(out, "\\end{{tabular}}\\end{{center}}");
    out
}

/// The parameters, said once: `l_{1} = 1, m_{1} = 2, …` (a sentence).
pub fn parameters(model: &RobotModel, lang: Lang) -> String {
    let values: Vec<String> = model
        .parameters
        .iter()
        .map(|p| format!("${} = {}$", constant(&Expr::param(&p.name)), super::compact(p.value)))
        .collect();
    let list = if values.is_empty() { word(lang, &DocMsg::NoParameters) } else { values.join(", ") };
    format!("{}: {list}.", word(lang, &DocMsg::Parameters))
}

/// A worked step, ready to lay out: its formula with its operands' values, its citation,
/// its result's entries (as the document writes numbers) and unit.
pub struct Item<'a, T> {
    /// The step worked out.
    pub worked: Worked<'a, T>,
    /// `(11)`, `§4.4`, `Craig: …`.
    pub label: String,
    /// The result's entries.
    pub values: Vec<String>,
    /// The result's unit in LaTeX (may be empty).
    pub unit: &'static str,
}

/// Steps grouped in document order: one group per initialization, or iteration and link.
pub fn groups<T>(steps: &[Step<T>]) -> Vec<(Phase, usize, std::ops::Range<usize>)> {
    let mut out: Vec<(Phase, usize, std::ops::Range<usize>)> = Vec::new();
    for (k, step) in steps.iter().enumerate() {
        let link = if step.phase == Phase::Init { 0 } else { step.link };
        match out.last_mut() {
            Some((phase, l, range)) if *phase == step.phase && *l == link => range.end = k + 1,
            _ => out.push((step.phase, link, k..k + 1)),
        }
    }
    out
}

/// A citation short enough to stand beside its formula (`\text{(11)}\quad`), else none (the
/// caller sets it as a line of its own).
fn short_tag(label: &str) -> Option<String> {
    let text = format!(r"\text{{{}}}\quad ", escape(label));
    (latex_width(&text) <= 40.0).then_some(text)
}

/// A vector too wide for a column, component by component: `(name)_x = …` (each broken
/// between its terms, continued after `hang`).
fn components(name: &str, values: &[String], suffix: &str, hang: &'static str) -> Vec<Row> {
    ["x", "y", "z"]
        .iter()
        .zip(values)
        .map(|(axis, v)| Row { hang, ..Row::new("", format!(r"\qquad\left({name}\right)_{{{axis}}} = {v}{suffix}")) })
        .collect()
}

/// One block: the matrices it uses that were not said before (`said` keeps their names), then
/// every step as one `align*` row, continued only where it does not fit.
pub fn block<T: Scalar>(items: &[Item<T>], show: &dyn Fn(&T) -> String, said: &mut Vec<String>, lang: Lang) -> String {
    let lhs_of = |item: &Item<T>| {
        let tag = short_tag(&item.label).unwrap_or_default();
        format!("{tag}{}", item.worked.lhs_latex())
    };
    let room = room(items.iter().map(|i| latex_width(&lhs_of(i))).fold(0.0, f64::max));
    let mut given: Vec<(String, Named)> = Vec::new();
    let mut rows: Vec<Row> = Vec::new();
    for item in items {
        if short_tag(&item.label).is_none() {
            rows.push(Row::new("", format!(r"\text{{\small {}}}", escape(&item.label))));
        }
        let w = &item.worked;
        let rhs = print(&w.formula.rhs, Spelling::LATEX, &mut |op| latex_name(op));
        let inline = put_in(w, show, false, Spelling::LATEX);
        let (put, where_) = if inline.0.is_empty() || fits(&format!("= {}", inline.0), room) {
            inline
        } else {
            put_in(w, show, true, Spelling::LATEX)
        };
        let mut pieces = vec![format!("= {rhs}")];
        if !put.is_empty() && put != rhs {
            pieces.push(format!("= {put}"));
        }
        let mut vectors = Vec::new();
        for (name, value) in where_ {
            match value {
                Named::Matrix(_) => {
                    if !said.contains(&name) && !given.iter().any(|(n, _)| *n == name) {
                        given.push((name, value));
                    }
                }
                // A result of an earlier step was said where it was computed.
                Named::Vector(_) if said.contains(&name) => {}
                Named::Vector(v) => vectors.push((name, v)),
            }
        }
        let lhs = w.lhs_latex();
        let suffix = if item.unit.is_empty() { String::new() } else { format!(r"\;{}", item.unit) };
        let result = format!("= {}{suffix}", result_column(&item.values));
        let whole = item.values.len() == 1 || latex_width(&result) <= room;
        if whole {
            pieces.push(result);
        }
        let mut line = String::new();
        let mut first = true;
        for piece in pieces {
            let joined = if line.is_empty() { piece.clone() } else { format!("{line} {piece}") };
            if line.is_empty() || latex_width(&joined) <= room {
                line = joined;
            } else {
                rows.push(Row::new(if first { lhs_of(item) } else { String::new() }, std::mem::take(&mut line)));
                first = false;
                line = piece;
            }
        }
        rows.push(Row::new(if first { lhs_of(item) } else { String::new() }, line));
        if !whole {
            rows.extend(components(&lhs, &item.values, &suffix, r"\qquad"));
        }
        // The values kept by name, as many to a row as fit; one too wide, component by component.
        let lead = format!(r"\qquad\text{{{} }}", word(lang, &DocMsg::Where));
        let mut line = String::new();
        for (name, v) in vectors {
            let entry = format!("{name} = {}", small_column(&v));
            let start = if line.is_empty() && rows.last().is_none_or(|r| !r.rhs.starts_with(&lead)) {
                lead.clone()
            } else {
                r"\qquad ".to_string()
            };
            if latex_width(&format!("{start}{entry}")) > room {
                if !line.is_empty() {
                    rows.push(Row { hang: r"\qquad\qquad", ..Row::new("", std::mem::take(&mut line)) });
                }
                let mut parts = components(&name, &v, "", r"\qquad\qquad");
                if let Some(first) = parts.first_mut() {
                    first.rhs = format!("{start}{}", first.rhs);
                }
                rows.extend(parts);
                continue;
            }
            let joined = if line.is_empty() { format!("{start}{entry}") } else { format!(r"{line},\quad {entry}") };
            if line.is_empty() || latex_width(&joined) <= room {
                line = joined;
            } else {
                rows.push(Row { hang: r"\qquad\qquad", ..Row::new("", std::mem::take(&mut line)) });
                line = format!(r"\qquad {entry}");
            }
        }
        if !line.is_empty() {
            rows.push(Row { hang: r"\qquad\qquad", ..Row::new("", line) });
        }
        said.push(lhs);
    }
    let mut out = String::new();
    if !given.is_empty() {
        let shown: Vec<String> =
            given.iter().map(|(name, value)| format!("${name} = {}$", named_latex(value))).collect();
        let _ = writeln!(out, "{}: {}\\par", word(lang, &DocMsg::Given), shown.join(",\n"));
        said.extend(given.into_iter().map(|(name, _)| name));
    }
    let _ = write!(out, "\\begin{{align*}}\n{}\\end{{align*}}\n", align(&rows));
    out
}
