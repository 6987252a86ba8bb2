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
use crate::report::display_width;
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

pub(super) fn render_step(app: &App, frame: &mut Frame, area: Rect) {
    let title = format!(" Step {}/{} ", app.cursor + 1, app.trace.steps.len());
    let mut b = block(title, false);
    let inner = b.inner(area);
    let lines = step_lines(app, inner.width);
    let last = u16::try_from(lines.len().saturating_sub(1)).unwrap_or(u16::MAX);
    let scroll = app.scroll_step.min(last).min(super::full_page(lines.len(), inner.height));
    let below = lines.len().saturating_sub(usize::from(scroll) + usize::from(inner.height));
    if below > 0 {
        b = b.title_bottom(Line::styled(format!(" ↓ {below} more (↓ or wheel) "), Style::new().fg(Color::Yellow)));
    } else if scroll > 0 {
        b = b.title_bottom(Line::styled(" ↑ more ", Style::new().fg(Color::Yellow)));
    }
    frame.render_widget(Paragraph::new(lines).block(b).scroll((scroll, 0)), area);
}

/// `forward · i = 2 · eq. (11)`.
pub fn heading<T>(step: &Step<T>) -> String {
    let eq = match step.equation {
        Equation::Notes(_) => format!("eq. {}", step.equation.label()),
        other => other.label(),
    };
    match step.phase {
        Phase::Init => format!("initialization · {eq}"),
        phase => format!("{} · i = {} · {eq}", phase.word(), step.link),
    }
}

/// What a step computes, in words: `angular velocity of link 2, in frame {2}`.
pub fn describe<T>(step: &Step<T>, convention: Convention) -> String {
    let (i, k) = (step.link, step.frame);
    let at_joint = |what: &str| match (step.phase, convention) {
        (Phase::Init, Convention::Standard) => {
            format!("{what} the hand exerts on the environment, about the origin of {{{k}}}, in {{{k}}}")
        }
        (Phase::Init, Convention::Modified) => {
            format!("{what} the hand exerts on the environment, in {{{k}}} (parallel to {{{}}}, at the tip)", k - 1)
        }
        _ if i <= 1 => format!("{what} the base exerts on link 1 at joint 1, in frame {{{k}}}"),
        _ => format!("{what} link {} exerts on link {i} at joint {i}, in frame {{{k}}}", i - 1),
    };
    match (step.phase, step.quantity) {
        (Phase::Init, Quantity::Omega) => "the base does not rotate".into(),
        (Phase::Init, Quantity::OmegaDot) => "nor does it accelerate angularly".into(),
        (Phase::Init, Quantity::VDot) => {
            "the base accelerates upward by g: gravity enters every link through v̇ (g toggles it)".into()
        }
        (_, Quantity::Omega) => format!("angular velocity of link {i}, in frame {{{k}}}"),
        (_, Quantity::OmegaDot) => format!("angular acceleration of link {i}, in frame {{{k}}}"),
        (_, Quantity::VDot) => format!("linear acceleration of the origin of frame {{{k}}}"),
        (_, Quantity::VcDot) => format!("linear acceleration of link {i}'s centre of mass, in frame {{{k}}}"),
        (_, Quantity::F) => format!("inertial force of link {i} (Newton), in frame {{{k}}}"),
        (_, Quantity::N) => format!("inertial moment of link {i} about its centre of mass (Euler), in frame {{{k}}}"),
        (_, Quantity::f) => at_joint("the force"),
        (_, Quantity::n) => at_joint("the moment"),
        (_, Quantity::Tau) => match step.equation {
            Equation::Notes(23) | Equation::Craig(Craig::TauPrismatic) => {
                format!("force of joint {i}: the component of f along the joint axis")
            }
            _ => format!("torque of joint {i}: the component of n along the joint axis"),
        },
    }
}

/// The pane's lines for a pane `width` columns wide.
pub fn step_lines(app: &App, width: u16) -> Vec<Line<'static>> {
    let Some(step) = app.step() else { return vec![Line::from("no steps")] };
    let n = app.dof();
    let mut lines = vec![Line::styled(heading(step), Style::new().add_modifier(Modifier::BOLD))];
    let about = describe(step, app.robot.convention);
    let gray = Style::new().fg(Color::Gray);
    lines.extend(wrap(&about, usize::from(width).max(20), 0).into_iter().map(|l| Line::styled(l, gray)));
    lines.push(Line::default());
    let formula = step.equation.formula_unicode(step.link, n);
    let indent = formula.find(" = ").map_or(2, |k| display_width(&formula[..k]) + 1);
    let width = usize::from(width).max(20);
    lines.extend(wrap_formula(&formula, width, indent + 2).into_iter().map(Line::from));
    match (app.mode, &app.symbolic) {
        (Mode::Symbolic, Some(s)) => {
            let sheet = Sheet { robot: &s.robot, state: &s.state, trace: &s.trace, notation: &s.notation };
            worked_lines(&sheet, app.cursor, indent, width, true, &mut lines);
        }
        _ => {
            let plain = Notation::default();
            let sheet = Sheet { robot: &app.robot, state: &app.state, trace: &app.trace, notation: &plain };
            worked_lines(&sheet, app.cursor, indent, width, false, &mut lines);
        }
    }
    lines
}

/// The substituted formula, the result, and the named operands (generic: the symbolic trace
/// renders through the same lines). `closed_form`: the result first, named (see the module docs).
fn worked_lines<T: crate::dynamics::Scalar + Show>(
    sheet: &Sheet<T>,
    k: usize,
    indent: usize,
    width: usize,
    closed_form: bool,
    lines: &mut Vec<Line<'static>>,
) {
    let Some(step) = sheet.trace.steps.get(k) else { return };
    let worked = substitute(sheet, k).unwrap_or_default();
    let pad = " ".repeat(indent);
    let value = format::value(&step.value, sheet.notation);
    let style = Style::new().fg(Color::Green).add_modifier(Modifier::BOLD);
    if closed_form {
        let result = format!("{} = {value}", step.notation());
        lines.extend(wrap_formula(&result, width, indent + 2).into_iter().map(|l| Line::styled(l, style)));
        if let Some(put_in) = worked.substituted.strip_prefix("= ") {
            lines.push(Line::default());
            let text = format!("from  {put_in}");
            lines.extend(wrap_formula(&text, width, 8).into_iter().map(Line::from));
        }
    } else {
        if !worked.substituted.is_empty() {
            let text = format!("{pad}{}", worked.substituted);
            lines.extend(wrap_formula(&text, width, indent + 2).into_iter().map(Line::from));
        }
        let result = format!("{pad}= {value}");
        lines.extend(wrap_formula(&result, width, indent + 2).into_iter().map(|l| Line::styled(l, style)));
    }
    lines.push(Line::default());
    for (j, op) in worked.operands.iter().enumerate() {
        let lead = if j == 0 { "where " } else { "      " };
        operand_lines(lead, op, width, lines);
    }
}

fn operand_lines(lead: &str, op: &Operand, width: usize, lines: &mut Vec<Line<'static>>) {
    let dim = Style::new().fg(Color::Gray);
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
