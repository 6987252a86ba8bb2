//! The step pane: phase, i and equation; the formula as in the notes; the same formula with
//! the numbers put in; the result; and the matrices the formula names.
//!
//! In symbolic mode the closed form comes right under the formula, named and whole
//! (`²ω̇₂ = [0, 0, θ̈₁ + θ̈₂]`, wrapped, the pane scrolls), then what was put in: closed forms
//! are long, and the result is what the mode is for.

use super::super::app::{App, Mode};
use super::super::format::{self, Notation, Show};
use super::super::substitute::{Operand, Sheet, Shown, substitute};
use super::block;
use crate::dynamics::{Convention, Craig, Equation, Phase, Quantity, Step};
use crate::i18n::{Lang, Load, Msg};
use crate::report::display_width;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

pub(super) fn render_step(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let title = app.text(&Msg::StepTitle { k: app.cursor + 1, n: app.trace.steps.len() });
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
        other => other.label(),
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
    let at_joint = |load: Load| match (step.phase, convention) {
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
        (_, Quantity::f) => at_joint(Load::Force),
        (_, Quantity::n) => at_joint(Load::Moment),
        (_, Quantity::Tau) => match step.equation {
            Equation::Notes(23) | Equation::Craig(Craig::TauPrismatic) => Msg::TauForce { i },
            _ => Msg::TauTorque { i },
        },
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
    pub result: Vec<Line<'static>>,
    pub operands: Vec<Line<'static>>,
}

/// The pane's lines for a pane `width` columns wide.
pub fn step_lines(app: &App, width: u16) -> Vec<Line<'static>> {
    fit(step_sections(app, width), u16::MAX)
}

/// The sections joined. When the result would fall below a pane of `height` lines, the blank
/// lines go first, then the description, then the numbers put in: the equation and the result
/// stay in sight (80×24 included).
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
    }
    lines.extend(s.result);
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
        result: Vec::new(),
        operands: Vec::new(),
    };
    let Some(step) = app.step() else {
        s.heading.push(Line::from(app.text(&Msg::NoSteps)));
        return s;
    };
    let n = app.dof();
    s.heading.push(Line::styled(heading(step, app.lang), theme.base().add_modifier(Modifier::BOLD)));
    let about = describe(step, app.robot.convention, app.lang);
    s.about.extend(wrap(&about, usize::from(width).max(20), 0).into_iter().map(|l| Line::styled(l, theme.dim())));
    let formula = step.equation.formula_unicode(step.link, n);
    let indent = formula.find(" = ").map_or(2, |k| display_width(&formula[..k]) + 1);
    let width = usize::from(width).max(20);
    s.formula.extend(wrap_formula(&formula, width, indent + 2).into_iter().map(Line::from));
    if app.hidden() {
        let text = format!("{}{}", " ".repeat(indent), app.text(&Msg::QuizHidden));
        s.result.extend(wrap(&text, width, indent + 2).into_iter().map(|l| Line::styled(l, theme.current())));
        return s;
    }
    let styles = Styles { result: theme.fg(theme.result).add_modifier(Modifier::BOLD), dim: theme.dim() };
    match (app.mode, &app.symbolic) {
        (Mode::Symbolic, Some(sym)) => {
            let sheet = Sheet {
                robot: &sym.robot,
                state: &sym.state,
                trace: &sym.trace,
                notation: &sym.notation,
                lang: app.lang,
            };
            worked_lines(&sheet, app.cursor, indent, width, true, app.lang, styles, &mut s);
        }
        _ => {
            let plain = Notation::default();
            let sheet =
                Sheet { robot: &app.robot, state: &app.state, trace: &app.trace, notation: &plain, lang: app.lang };
            worked_lines(&sheet, app.cursor, indent, width, false, app.lang, styles, &mut s);
        }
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
#[allow(clippy::too_many_arguments)]
fn worked_lines<T: crate::dynamics::Scalar + Show>(
    sheet: &Sheet<T>,
    k: usize,
    indent: usize,
    width: usize,
    closed_form: bool,
    lang: Lang,
    styles: Styles,
    s: &mut Sections,
) {
    let Some(step) = sheet.trace.steps.get(k) else { return };
    let worked = substitute(sheet, k).unwrap_or_default();
    let pad = " ".repeat(indent);
    let value = format::value(&step.value, sheet.notation);
    let style = styles.result;
    if closed_form {
        let result = format!("{} = {value}", step.notation());
        s.result.extend(wrap_formula(&result, width, indent + 2).into_iter().map(|l| Line::styled(l, style)));
        if let Some(put_in) = worked.substituted.strip_prefix("= ") {
            s.operands.push(Line::default());
            let text = format!("{}{put_in}", Msg::From.text(lang));
            s.operands.extend(wrap_formula(&text, width, 8).into_iter().map(Line::from));
        }
    } else {
        if !worked.substituted.is_empty() {
            let text = format!("{pad}{}", worked.substituted);
            s.put_in.extend(wrap_formula(&text, width, indent + 2).into_iter().map(Line::from));
        }
        let unit = crate::report::unit(sheet.robot, step).unicode;
        let result = format!("{pad}= {value} {unit}");
        s.result.extend(wrap_formula(&result, width, indent + 2).into_iter().map(|l| Line::styled(l, style)));
    }
    let lead = Msg::Where.text(lang);
    let blank = " ".repeat(display_width(&lead));
    for (j, op) in worked.operands.iter().enumerate() {
        operand_lines(if j == 0 { &lead } else { &blank }, op, width, styles.dim, &mut s.operands);
    }
}

fn operand_lines(lead: &str, op: &Operand, width: usize, dim: Style, lines: &mut Vec<Line<'static>>) {
    match &op.value {
        Shown::Text(t) => {
            let text = format!("{lead}{} = {t}", op.name);
            lines.extend(wrap(&text, width, 8).into_iter().map(|l| Line::styled(l, dim)));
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

/// [`wrap`] for a formula: a line that must break breaks inside as few parentheses as it can
/// and there, before an operator (`+`, `−`, `×`, `=`) or after a comma when that keeps at
/// least half the line, so that continuation lines start with an operator or a component, as
/// written by hand.
pub fn wrap_formula(text: &str, width: usize, hang: usize) -> Vec<String> {
    let width = width.max(8);
    let hang = hang.min(width / 2);
    let body = text.trim_start_matches(' ');
    let lead = text.len() - body.len();
    let words: Vec<&str> = body.split(' ').collect();
    // The parentheses open before each word.
    let mut depth = Vec::with_capacity(words.len());
    let mut open = 0usize;
    for w in &words {
        depth.push(open);
        open = (open + w.matches('(').count()).saturating_sub(w.matches(')').count());
    }
    // Before an operator, or after a comma (between a vector's components).
    let is_break = |k: usize| matches!(words[k], "+" | "−" | "-" | "×" | "=") || words[k - 1].ends_with(',');
    let span = |indent: usize, a: usize, b: usize| {
        indent + words[a..b].iter().map(|w| display_width(w)).sum::<usize>() + (b - a).saturating_sub(1)
    };
    let mut lines = Vec::new();
    let (mut start, mut indent) = (0, lead);
    for k in 1..words.len() {
        if span(indent, start, k + 1) > width {
            // Of the places that keep half the line and of the plain break here: the outermost,
            // then a break before an operator or after a comma, then the last.
            let places = (start + 1..k).filter(|&j| is_break(j) && span(indent, start, j) * 2 >= width);
            let cut = places.chain([k]).min_by_key(|&j| (depth[j], !is_break(j), std::cmp::Reverse(j))).unwrap_or(k);
            lines.push(format!("{}{}", " ".repeat(indent), words[start..cut].join(" ")));
            (start, indent) = (cut, hang);
        }
    }
    lines.push(format!("{}{}", " ".repeat(indent), words[start..].join(" ")));
    lines
}

#[cfg(test)]
mod tests {
    use super::{wrap, wrap_formula};

    #[test]
    fn formulas_break_before_an_operator() {
        assert_eq!(wrap_formula("a = b + c + d", 9, 4), vec!["a = b + c", "    + d"]);
        assert_eq!(wrap_formula("τ = m l g c + m", 12, 4), vec!["τ = m l g c", "    + m"]);
        assert_eq!(wrap_formula("x = aaaa bbbb cccc", 10, 2), vec!["x = aaaa", "  bbbb", "  cccc"]);
        assert_eq!(wrap_formula("x = a (b + c) d + e", 14, 2), vec!["x = a (b + c)", "  d + e"]);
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
