//! The step pane: phase, i and equation; the formula as in the notes; the same formula with
//! the numbers put in; the result; and the matrices the formula names.
//!
//! In symbolic mode the closed form comes right under the formula, named and whole
//! (`²ω̇₂ = [0, 0, θ̈₁ + θ̈₂]`, wrapped, the pane scrolls), then what was put in: closed forms
//! are long, and the result is what the mode is for.

use super::super::app::{App, Mode};
use super::super::format::{self, Notation, Show};
use super::block;
use super::worked::{NamedOperand, Shown, Worksheet};
use crate::dynamics::{Convention, Equation, Law, Phase, Quantity, Step};
use crate::i18n::{Lang, LoadKind, Msg};
use crate::report::display_width;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

pub(super) fn render_step(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let title = app.text(&Msg::StepTitle { k: app.cursor + 1, n: app.trace().steps.len() });
    let mut b = block(&theme, title, false);
    let inner = b.inner(area);
    let lines = fit(step_sections(app, inner.width), inner.height);
    let last = u16::try_from(lines.len().saturating_sub(1)).unwrap_or(u16::MAX);
    let scroll = app.scroll_step.min(last).min(super::full_page(lines.len(), inner.height));
    let below = lines.len().saturating_sub(usize::from(scroll) + usize::from(inner.height));
    if below > 0 {
        b = b.title_bottom(Line::styled(app.text(&Msg::MoreBelow { lines: below, key: "↓" }), theme.accent()));
    } else if scroll > 0 {
        b = b.title_bottom(Line::styled(app.text(&Msg::MoreAbove { key: "↑" }), theme.accent()));
    }
    frame.render_widget(Paragraph::new(lines).block(b).scroll((scroll, 0)), area);
}

/// `forward · i = 2 · eq. (11)`, in the stepper's language.
pub fn heading<T>(step: &Step<T>, lang: Lang) -> String {
    let eq = match step.equation {
        Equation::Notes(_) => format!("eq. {}", step.equation.label()),
        Equation::Craig(c) => format!("Craig: {}", Msg::Craig(c).text(lang)),
        other @ Equation::Init(_) => other.label(),
    };
    let phase = Msg::Phase(step.phase).text(lang);
    match step.phase {
        Phase::Init => format!("{phase} · {eq}"),
        _ => format!("{phase} · i = {} · {eq}", step.link),
    }
}

/// What a step computes, in words: `angular velocity of link 2, in frame {2}`.
pub fn describe<T>(step: &Step<T>, convention: Convention, lang: Lang) -> String {
    let (i, k) = (step.link, step.frame);
    let at_joint = |load: LoadKind| match (step.phase, convention) {
        (Phase::Init, Convention::Standard) => Msg::HandLoad { load, k },
        (Phase::Init, Convention::Modified) => Msg::HandLoadCraig { load, k },
        _ if i <= 1 => Msg::BaseLoad { load, k },
        _ => Msg::JointLoad { load, i, k },
    };
    let msg = match (step.phase, step.quantity) {
        (Phase::Init, Quantity::Omega) => Msg::BaseStill,
        (Phase::Init, Quantity::OmegaDot) => Msg::BaseNoAngular,
        (Phase::Init, Quantity::VDot) => Msg::BaseGravity,
        (_, Quantity::Omega) => Msg::Omega { i, k },
        (_, Quantity::OmegaDot) => Msg::OmegaDot { i, k },
        (_, Quantity::VDot) => Msg::VDot { k },
        (_, Quantity::VcDot) => Msg::VcDot { i, k },
        (_, Quantity::F) => Msg::Inertial { i, k },
        (_, Quantity::N) => Msg::EulerMoment { i, k },
        (_, Quantity::f) => at_joint(LoadKind::Force),
        (_, Quantity::n) => at_joint(LoadKind::Moment),
        (_, Quantity::Tau) if step.equation.law() == Some(Law::TauPrismatic) => Msg::TauForce { i },
        (_, Quantity::Tau) => Msg::TauTorque { i },
    };
    msg.text(lang)
}

/// The step pane in parts, so that a low pane can leave some out: heading, description,
/// formula, the numbers put in, the result, the operands.
pub struct Sections {
    pub heading: Vec<Line<'static>>,
    pub about: Vec<Line<'static>>,
    pub formula: Vec<Line<'static>>,
    pub put_in: Vec<Line<'static>>,
    /// The numbers put in as they read below the result (`from  = …`).
    pub put_in_below: Vec<Line<'static>>,
    pub result: Vec<Line<'static>>,
    pub operands: Vec<Line<'static>>,
}

/// The pane's lines for a pane `width` columns wide.
pub fn step_lines(app: &App, width: u16) -> Vec<Line<'static>> {
    fit(step_sections(app, width), u16::MAX)
}

/// The sections joined. When the result would fall below a pane of `height` lines, the blank
/// lines go first, then the description, then the numbers put in move below the result
/// (with the operands, where the pane scrolls): the equation and the result stay in sight
/// (80×24 included).
fn fit(s: Sections, height: u16) -> Vec<Line<'static>> {
    let room = usize::from(height);
    let upto = |about: bool, blanks: bool, put_in: bool| {
        s.heading.len()
            + if about { s.about.len() } else { 0 }
            + usize::from(blanks)
            + s.formula.len()
            + if put_in { s.put_in.len() } else { 0 }
            + s.result.len()
    };
    let (about, blanks, put_in) =
        [(true, true, true), (true, false, true), (false, false, true), (false, false, false)]
            .into_iter()
            .find(|&(a, b, p)| upto(a, b, p) <= room)
            .unwrap_or((false, false, false));
    let mut lines = s.heading;
    if about {
        lines.extend(s.about);
    }
    if blanks {
        lines.push(Line::default());
    }
    lines.extend(s.formula);
    if put_in {
        lines.extend(s.put_in);
        lines.extend(s.result);
    } else {
        lines.extend(s.result);
        if !s.put_in_below.is_empty() {
            lines.push(Line::default());
            lines.extend(s.put_in_below);
        }
    }
    if !s.operands.is_empty() {
        if blanks {
            lines.push(Line::default());
        }
        lines.extend(s.operands);
    }
    lines
}

/// The step pane's sections for a pane `width` columns wide.
pub fn step_sections(app: &App, width: u16) -> Sections {
    let theme = app.colors();
    let mut s = Sections {
        heading: Vec::new(),
        about: Vec::new(),
        formula: Vec::new(),
        put_in: Vec::new(),
        put_in_below: Vec::new(),
        result: Vec::new(),
        operands: Vec::new(),
    };
    let Some(step) = app.step() else {
        s.heading.push(Line::from(app.text(&Msg::NoSteps)));
        return s;
    };
    s.heading.push(Line::styled(heading(step, app.lang), theme.base().add_modifier(Modifier::BOLD)));
    let about = describe(step, app.robot().convention, app.lang);
    s.about.extend(wrap(&about, usize::from(width).max(20), 0).into_iter().map(|l| Line::styled(l, theme.dim())));
    let formula = crate::worked::formula_of(step).unicode();
    let indent = formula.find(" = ").map_or(2, |k| display_width(&formula[..k]) + 1);
    let width = usize::from(width).max(20);
    s.formula.extend(wrap_formula(&formula, width, indent + 2).into_iter().map(Line::from));
    if app.hidden() {
        let text = format!("{}{}", " ".repeat(indent), app.text(&Msg::QuizHidden));
        s.result.extend(wrap(&text, width, indent + 2).into_iter().map(|l| Line::styled(l, theme.current())));
        return s;
    }
    let styles = Styles { result: theme.fg(theme.result).add_modifier(Modifier::BOLD), dim: theme.dim() };
    if let (Mode::Symbolic, Some(sym)) = (app.mode, &app.symbolic) {
        let sheet = Worksheet { robot: &sym.robot, trace: &sym.trace, notation: &sym.notation, lang: app.lang };
        worked_lines(&sheet, &sym.state, app.cursor, indent, width, true, styles, &mut s);
    } else {
        let plain = Notation::default();
        let sheet = Worksheet { robot: app.robot(), trace: app.trace(), notation: &plain, lang: app.lang };
        worked_lines(&sheet, app.state(), app.cursor, indent, width, false, styles, &mut s);
    }
    s
}

/// The result's style and the operands'.
#[derive(Clone, Copy)]
struct Styles {
    result: Style,
    dim: Style,
}

/// The substituted formula, the result, and the named operands (generic: the symbolic trace
/// renders through the same lines). `closed_form`: the result first, named (see the module docs).
#[expect(clippy::too_many_arguments, reason = "one private caller: the sheet, state, step, layout and styles")]
fn worked_lines<T: crate::dynamics::Scalar + Show>(
    sheet: &Worksheet<T>,
    state: &crate::dynamics::JointState<T>,
    k: usize,
    indent: usize,
    width: usize,
    closed_form: bool,
    styles: Styles,
    s: &mut Sections,
) {
    let Some(step) = sheet.trace.steps.get(k) else { return };
    let lang = sheet.lang;
    let worked = sheet.put_in(&crate::worked::worked(sheet.robot, state, sheet.trace, step));
    let pad = " ".repeat(indent);
    let value = format::value(&step.value, sheet.notation);
    let style = styles.result;
    if closed_form {
        let lead = format!("{} = ", step.notation());
        s.result.extend(value_lines(&lead, &value, "", width).into_iter().map(|l| Line::styled(l, style)));
        if let Some(put_in) = worked.substituted.strip_prefix("= ") {
            s.operands.push(Line::default());
            let text = format!("{}{put_in}", Msg::From.text(lang));
            s.operands.extend(wrap_formula(&text, width, 8).into_iter().map(Line::from));
        }
    } else {
        if !worked.substituted.is_empty() {
            let text = format!("{pad}{}", worked.substituted);
            s.put_in.extend(wrap_formula(&text, width, indent + 2).into_iter().map(Line::from));
            if let Some(put_in) = worked.substituted.strip_prefix("= ") {
                let text = format!("{}{put_in}", Msg::From.text(lang));
                s.put_in_below.extend(wrap_formula(&text, width, 8).into_iter().map(Line::from));
            }
        }
        let unit = crate::report::unit(sheet.robot, step).unicode;
        let lead = format!("{pad}= ");
        s.result
            .extend(value_lines(&lead, &value, &format!(" {unit}"), width).into_iter().map(|l| Line::styled(l, style)));
    }
    let lead = Msg::Where.text(lang);
    let blank = " ".repeat(display_width(&lead));
    for (j, op) in worked.operands.iter().enumerate() {
        operand_lines(if j == 0 { &lead } else { &blank }, op, width, styles.dim, &mut s.operands);
    }
}

fn operand_lines(lead: &str, op: &NamedOperand, width: usize, dim: Style, lines: &mut Vec<Line<'static>>) {
    match &op.value {
        Shown::Text(t) => {
            let text = format!("{lead}{} = {t}", op.name);
            lines.extend(wrap_formula(&text, width, 8).into_iter().map(|l| Line::styled(l, dim)));
        }
        Shown::Matrix(m) => {
            let widths: Vec<usize> =
                (0..3).map(|c| (0..3).map(|r| display_width(&m[r][c])).max().unwrap_or(1)).collect();
            let head = format!("{lead}{} = ", op.name);
            let blank = " ".repeat(display_width(&head));
            for (r, (open, close)) in [("⎡", "⎤"), ("⎢", "⎥"), ("⎣", "⎦")].into_iter().enumerate() {
                let cells: Vec<String> =
                    (0..3).map(|c| format!("{}{}", " ".repeat(widths[c] - display_width(&m[r][c])), m[r][c])).collect();
                let prefix = if r == 0 { head.clone() } else { blank.clone() };
                lines.push(Line::from(vec![
                    Span::styled(prefix, dim),
                    Span::styled(format!("{open} {} {close}", cells.join("  ")), dim),
                ]));
            }
        }
    }
}

/// Breaks `text` at spaces into lines of at most `width` columns, keeping its leading
/// spaces; continuation lines are indented by `hang` columns. A word wider than the pane is
/// left whole (ratatui clips the line).
pub fn wrap(text: &str, width: usize, hang: usize) -> Vec<String> {
    let width = width.max(8);
    let hang = hang.min(width / 2);
    let body = text.trim_start_matches(' ');
    let lead = text.len() - body.len();
    let mut lines = Vec::new();
    let (mut line, mut used, mut fresh) = (" ".repeat(lead), lead, true);
    for word in body.split(' ') {
        let w = display_width(word);
        if !fresh && used + 1 + w > width {
            lines.push(std::mem::replace(&mut line, " ".repeat(hang)));
            (used, fresh) = (hang, true);
        }
        if !fresh {
            line.push(' ');
            used += 1;
        }
        line.push_str(word);
        used += w;
        fresh = false;
    }
    lines.push(line);
    lines
}

/// `lead value suffix` in lines of at most `width` columns: whole when it fits; a vector
/// `[a, b, c]` that does not goes one component per line (`[a,` / ` b,` / ` c]`), each
/// component broken only between its terms.
pub fn value_lines(lead: &str, value: &str, suffix: &str, width: usize) -> Vec<String> {
    let whole = format!("{lead}{value}{suffix}");
    let components = vector_components(value);
    if display_width(&whole) <= width || components.len() < 2 {
        return wrap_formula(&whole, width, display_width(lead));
    }
    let indent = display_width(lead) + 1;
    let last = components.len() - 1;
    let mut lines = Vec::new();
    for (k, c) in components.iter().enumerate() {
        let close = if k == last { format!("]{suffix}") } else { ",".into() };
        // The component is broken on its own (the bracket opened before it is not its own).
        let mut part = wrap_formula(&format!("{}{c}{close}", " ".repeat(indent)), width, indent + 2);
        if k == 0 {
            part[0] = format!("{lead}[{}", part[0].trim_start_matches(' '));
        }
        lines.extend(part);
    }
    lines
}

/// The components of a vector written `[a, b, c]` (its commas at the top level), or none.
fn vector_components(value: &str) -> Vec<&str> {
    let Some(inner) = value.strip_prefix('[').and_then(|v| v.strip_suffix(']')) else { return Vec::new() };
    match crate::report::display::top_level_commas(inner) {
        (parts, true) => parts.into_iter().map(|(_, p)| p.trim()).collect(),
        (_, false) => Vec::new(),
    }
}

/// The words of a formula (split at single spaces) and, for each, the brackets open before
/// it and the vectors (`[…]` with a comma of their own, by their opening's byte offset)
/// around it; and each vector's width in columns.
struct Words<'a> {
    words: Vec<&'a str>,
    depth: Vec<usize>,
    vectors: Vec<Vec<usize>>,
    /// The vector a word's final comma separates components of.
    comma_of: Vec<Option<usize>>,
    width: std::collections::HashMap<usize, usize>,
}

impl<'a> Words<'a> {
    fn new(text: &'a str) -> Words<'a> {
        let mut is_vector = std::collections::HashSet::new();
        let mut width = std::collections::HashMap::new();
        let mut stack: Vec<(usize, char)> = Vec::new();
        for (k, c) in text.char_indices() {
            match c {
                '(' | '[' => stack.push((k, c)),
                ')' | ']' => {
                    if let Some((open, '[')) = stack.pop() {
                        width.insert(open, display_width(&text[open..=k]));
                    }
                }
                ',' => {
                    if let Some(&(open, '[')) = stack.last() {
                        is_vector.insert(open);
                    }
                }
                _ => {}
            }
        }
        let words: Vec<&str> = text.split(' ').collect();
        let (mut depth, mut vectors, mut comma_of) = (Vec::new(), Vec::new(), Vec::new());
        let mut open: Vec<Option<usize>> = Vec::new();
        let mut offset = 0;
        for word in &words {
            depth.push(open.len());
            vectors.push(open.iter().flatten().copied().collect());
            let mut comma = None;
            for (k, c) in word.char_indices() {
                match c {
                    '(' => open.push(None),
                    '[' => open.push(Some(offset + k).filter(|o| is_vector.contains(o))),
                    ')' | ']' => {
                        open.pop();
                    }
                    ',' => comma = open.last().copied().flatten(),
                    _ => {}
                }
            }
            comma_of.push(if word.ends_with(',') { comma } else { None });
            offset += word.len() + 1;
        }
        Words { words, depth, vectors, comma_of, width }
    }
}

/// [`wrap`] for a formula: a line breaks only before a term of a sum (`+`, `−`) or an `=`,
/// never inside a vector or a product; of the places that keep half the line, the outermost,
/// then the last. A vector too wide for a line goes one component per line (its components
/// broken between their terms). Only a stretch with no term to break before breaks before a
/// cross product's `×`; a product with neither is left whole (the pane clips it).
pub fn wrap_formula(text: &str, width: usize, hang: usize) -> Vec<String> {
    let width = width.max(8);
    let hang = hang.min(width / 2);
    let body = text.trim_start_matches(' ');
    let lead = text.len() - body.len();
    let w = Words::new(body);
    let mut open_up: std::collections::HashSet<usize> = std::collections::HashSet::new();
    loop {
        let lines = layout(&w, &open_up, lead, width, hang);
        // The widest vector not yet opened up that an overlong line runs through.
        let widest = lines
            .iter()
            .filter(|(_, _, cols)| *cols > width)
            .flat_map(|&(a, b, _)| (a..b).flat_map(|k| w.vectors[k].iter().copied()))
            .filter(|v| !open_up.contains(v) && w.width.get(v).is_some_and(|&c| c + hang > width))
            .max_by_key(|v| w.width.get(v).copied().unwrap_or(0));
        match widest {
            Some(v) => {
                open_up.insert(v);
            }
            None => {
                return lines
                    .into_iter()
                    .enumerate()
                    .map(|(n, (a, b, _))| {
                        format!("{}{}", " ".repeat(if n == 0 { lead } else { hang }), w.words[a..b].join(" "))
                    })
                    .collect();
            }
        }
    }
}

/// The lines of a formula as word ranges with their widths, the vectors in `open_up` one
/// component per line.
fn layout(
    w: &Words,
    open_up: &std::collections::HashSet<usize>,
    lead: usize,
    width: usize,
    hang: usize,
) -> Vec<(usize, usize, usize)> {
    let words = &w.words;
    let closed = |k: usize| w.vectors[k].iter().any(|v| !open_up.contains(v));
    let is_break = |k: usize| matches!(words[k], "+" | "−" | "-" | "=") && !closed(k);
    let forced = |k: usize| w.comma_of[k - 1].is_some_and(|v| open_up.contains(&v));
    let span = |indent: usize, a: usize, b: usize| {
        indent + words[a..b].iter().map(|x| display_width(x)).sum::<usize>() + (b - a).saturating_sub(1)
    };
    let mut lines = Vec::new();
    let (mut start, mut indent) = (0, lead);
    for k in 1..words.len() {
        if forced(k) {
            lines.push((start, k, span(indent, start, k)));
            (start, indent) = (k, hang);
            continue;
        }
        if span(indent, start, k + 1) > width {
            // Short of half the line, only before a term (not after a left-hand side).
            let places: Vec<usize> = (start + 1..=k).filter(|&j| is_break(j)).collect();
            let half: Vec<usize> = places.iter().copied().filter(|&j| span(indent, start, j) * 2 >= width).collect();
            let terms: Vec<usize> = places.iter().copied().filter(|&j| words[j] != "=").collect();
            // With no term to break before, a cross product's `×` rather than a clipped line.
            let crosses: Vec<usize> = (start + 2..=k).filter(|&j| words[j] == "×" && !closed(j)).collect();
            let choose = if !half.is_empty() {
                &half
            } else if !terms.is_empty() {
                &terms
            } else {
                &crosses
            };
            let Some(cut) = choose.iter().copied().min_by_key(|&j| (w.depth[j], std::cmp::Reverse(j))) else {
                continue;
            };
            lines.push((start, cut, span(indent, start, cut)));
            (start, indent) = (cut, hang);
        }
    }
    lines.push((start, words.len(), span(indent, start, words.len())));
    lines
}

#[cfg(test)]
mod tests {
    use super::{value_lines, wrap, wrap_formula};

    #[test]
    fn a_vector_that_does_not_fit_goes_one_component_per_line() {
        assert_eq!(value_lines("= ", "[1, 2, 3]", " N", 20), vec!["= [1, 2, 3] N"]);
        assert_eq!(value_lines("v = ", "[a + b, c, d]", " N", 12), vec!["v = [a + b,", "     c,", "     d] N"]);
        assert_eq!(
            value_lines("v = ", "[a + bb + c, d, e]", "", 14),
            vec!["v = [a + bb", "       + c,", "     d,", "     e]"]
        );
    }

    #[test]
    fn formulas_break_before_an_operator() {
        assert_eq!(wrap_formula("a = b + c + d", 9, 4), vec!["a = b + c", "    + d"]);
        assert_eq!(wrap_formula("τ = m l g c + m", 12, 4), vec!["τ = m l g c", "    + m"]);
        // Never inside a product or a vector: a product wider than the line stays whole.
        assert_eq!(wrap_formula("x = aaaa bbbb cccc", 10, 2), vec!["x = aaaa bbbb cccc"]);
        assert_eq!(wrap_formula("x = a (b + c) d + e", 14, 2), vec!["x = a (b", "  + c) d + e"]);
        assert_eq!(wrap_formula("x = [a + b, c] + [d, e]", 12, 2), vec!["x = [a + b, c]", "  + [d, e]"]);
        // A product with no sum to break in: at its cross, the last resort before clipping.
        assert_eq!(wrap_formula("x = R [0, 0, 0.5] × [1, 2, 3]", 20, 2), vec!["x = R [0, 0, 0.5]", "  × [1, 2, 3]"]);
        assert_eq!(wrap_formula("x = a b c d", 6, 2), vec!["x = a b c d"]);
        // A vector wider than the line: one component per line.
        assert_eq!(
            wrap_formula("= [0, 0, aaaa + bbbb + cccc]ᵀ·[0, 0, 1]", 20, 2),
            vec!["= [0,", "  0,", "  aaaa + bbbb", "  + cccc]ᵀ·[0, 0, 1]"]
        );
        assert_eq!(wrap_formula("x = R(a (b + c) − d e f)", 18, 2), vec!["x = R(a (b + c)", "  − d e f)"]);
        assert_eq!(wrap_formula("x = aaaa + (b + c) d", 16, 2), vec!["x = aaaa", "  + (b + c) d"]);
        assert_eq!(wrap_formula("short", 40, 4), vec!["short"]);
    }

    #[test]
    fn wraps_with_a_hanging_indent() {
        assert_eq!(wrap("a = b + c + d", 9, 4), vec!["a = b + c", "    + d"]);
        assert_eq!(wrap("short", 40, 4), vec!["short"]);
        assert_eq!(wrap("   = x + y", 8, 5), vec!["   = x +", "    y"]);
    }
}
