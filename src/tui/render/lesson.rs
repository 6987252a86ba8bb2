//! The lesson pane: the lesson's title and section, the text of the step it has taken the
//! stepper to, then (scrolling) the lesson's body and its exercises, each with the
//! `nelab check` command that grades it.

use super::super::app::App;
use super::super::lesson;
use super::block;
use super::step::{wrap, wrap_formula};
use crate::dynamics::{Phase, StepId};
use crate::i18n::{Lang, Msg};
use crate::report::display_width;
use crate::teach::lesson::{Lesson, LessonStep};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

/// The lesson's language (its own words follow it, as its text does).
fn lang_of(l: &Lesson) -> Lang {
    Lang::from_locale(&l.lang)
}

pub(super) fn render_lesson(app: &App, frame: &mut Frame, area: Rect) {
    let Some((l, open)) = app.open_lesson() else { return };
    let theme = app.colors();
    let title = Msg::LessonTitle { section: &l.section, title: &l.title }.text(lang_of(l));
    let mut b = block(&theme, title, true);
    let inner = b.inner(area);
    let lines = lesson_lines(app, inner.width);
    let last = u16::try_from(lines.len().saturating_sub(1)).unwrap_or(u16::MAX);
    let scroll = open.scroll.min(last).min(super::full_page(lines.len(), inner.height));
    let below = lines.len().saturating_sub(usize::from(scroll) + usize::from(inner.height));
    if below > 0 {
        b = b.title_bottom(Line::styled(app.text(&Msg::MoreBelow { lines: below, key: "J" }), theme.accent()));
    } else if scroll > 0 {
        b = b.title_bottom(Line::styled(app.text(&Msg::MoreAbove { key: "K" }), theme.accent()));
    }
    frame.render_widget(Paragraph::new(lines).block(b).scroll((scroll, 0)), area);
}

/// The pane's lines for a pane `width` columns wide (empty when no lesson is open).
pub fn lesson_lines(app: &App, width: u16) -> Vec<Line<'static>> {
    let Some((l, open)) = app.open_lesson() else { return Vec::new() };
    let width = usize::from(width).max(20);
    let lang = lang_of(l);
    let theme = app.colors();
    let bold = theme.base().add_modifier(Modifier::BOLD);
    let gray = theme.dim();
    let mut lines = Vec::new();
    match l.steps.get(open.step) {
        Some(step) => {
            let what = Msg::LessonStep.text(lang);
            let head = format!("{what} {}/{} · {}", open.step + 1, l.steps.len(), place(app, l, step, lang));
            lines.extend(wrap(&head, width, 2).into_iter().map(|t| Line::styled(t, theme.current())));
            lines.extend(wrap(step.text.trim(), width, 0).into_iter().map(Line::from));
            if !on_step(app, l, step) {
                lines.extend(wrap(&Msg::LessonMoved.text(lang), width, 1).into_iter().map(|t| Line::styled(t, gray)));
            }
        }
        None => lines.push(Line::styled(Msg::LessonNoStepsPane.text(lang), gray)),
    }
    lines.push(Line::default());
    lines.extend(markdown(&l.body, width, theme.fg(theme.code), gray));
    if !l.exercises.is_empty() {
        lines.push(Line::default());
        lines.push(Line::styled(Msg::Exercises.text(lang), bold));
        for e in &l.exercises {
            let prompt = format!("({}) {}", e.id, e.prompt.trim());
            lines.extend(wrap(&prompt, width, 2).into_iter().map(Line::from));
            let robot = e.robot.as_deref().unwrap_or(&l.robot);
            let command = format!("  nelab check {robot} --quantity {} '…'", e.quantity);
            lines.push(Line::styled(command, theme.fg(theme.code)));
        }
    }
    lines
}

/// `²ω₂ (forward, i = 2)`: where the step takes the stepper (the status bar names the robot).
fn place(app: &App, l: &Lesson, step: &LessonStep, lang: Lang) -> String {
    let robot = step.robot.as_deref().unwrap_or(&l.robot);
    let id = lesson::target(step);
    let StepId { phase, link, quantity } = id;
    let notation = app
        .trace()
        .position(id)
        .filter(|_| same_robot(app, robot))
        .and_then(|k| app.trace().steps.get(k))
        .map_or_else(|| quantity.symbol().to_string(), crate::dynamics::Step::notation);
    let word = Msg::Phase(phase).text(lang);
    match phase {
        Phase::Init => format!("{notation} ({word})"),
        Phase::Forward | Phase::Backward => format!("{notation} ({word}, i = {link})"),
    }
}

fn same_robot(app: &App, robot: &str) -> bool {
    app.entries.get(app.current).is_some_and(|e| e.source == robot)
}

/// Whether the stepper stands on the step the lesson step names.
fn on_step(app: &App, l: &Lesson, step: &LessonStep) -> bool {
    let robot = step.robot.as_deref().unwrap_or(&l.robot);
    same_robot(app, robot) && app.trace().position(lesson::target(step)) == Some(app.cursor)
}

/// A lesson's Markdown, lightly: headings bold, paragraphs joined and wrapped, list items and
/// table rows with a hanging indent, quotes behind a bar, code as it is (a line too wide for
/// the pane wrapped like a formula), `**` dropped.
fn markdown(body: &str, width: usize, cyan: Style, gray: Style) -> Vec<Line<'static>> {
    let mut out = Vec::new();
    let mut paragraph: Vec<&str> = Vec::new();
    let mut code = false;
    for raw in body.lines() {
        let line = raw.trim_end();
        let trimmed = line.trim_start();
        if trimmed.starts_with("```") {
            flush(&mut paragraph, width, &mut out);
            code = !code;
            continue;
        }
        if code || (paragraph.is_empty() && line.starts_with("    ") && !trimmed.is_empty()) {
            out.extend(code_lines(line, width).into_iter().map(|t| Line::styled(t, cyan)));
            continue;
        }
        if trimmed.is_empty() {
            flush(&mut paragraph, width, &mut out);
            if out.last().is_some_and(|l: &Line| l.width() > 0) {
                out.push(Line::default());
            }
        } else if let Some(heading) = trimmed.strip_prefix('#') {
            flush(&mut paragraph, width, &mut out);
            let heading = heading.trim_start_matches('#').trim().replace("**", "");
            let style = Style::new().add_modifier(Modifier::BOLD);
            out.extend(wrap(&heading, width, 0).into_iter().map(|t| Line::styled(t, style)));
        } else if let Some(row) = trimmed.strip_prefix('|') {
            flush(&mut paragraph, width, &mut out);
            // A table row: cells between bars; the |---| line under the header is left out.
            if !row.chars().all(|c| matches!(c, '|' | '-' | ':' | ' ')) {
                let cells: Vec<&str> = row.trim_end_matches('|').split('|').map(str::trim).collect();
                let text = cells.join(" │ ").replace("**", "");
                out.extend(wrap(&text, width, 2).into_iter().map(Line::from));
            }
        } else if let Some(quote) = trimmed.strip_prefix('>') {
            flush(&mut paragraph, width, &mut out);
            let text = quote.trim().replace("**", "");
            out.extend(
                wrap(&text, width.saturating_sub(2), 0).into_iter().map(|t| Line::styled(format!("▎ {t}"), gray)),
            );
        } else if (trimmed.starts_with(['-', '*']) && trimmed[1..].starts_with(' '))
            || (trimmed.starts_with(|c: char| c.is_ascii_digit()) && trimmed.contains(". "))
        {
            // A list item starts a paragraph of its own.
            flush(&mut paragraph, width, &mut out);
            paragraph.push(trimmed);
        } else {
            paragraph.push(trimmed);
        }
    }
    flush(&mut paragraph, width, &mut out);
    while out.last().is_some_and(|l| l.width() == 0) {
        out.pop();
    }
    out
}

/// The paragraph gathered so far, joined and wrapped (a list item with a hanging indent).
fn flush(paragraph: &mut Vec<&str>, width: usize, out: &mut Vec<Line<'static>>) {
    if paragraph.is_empty() {
        return;
    }
    let text = paragraph.join(" ").replace("**", "");
    let hang = if text.starts_with("- ") || text.starts_with("* ") { 2 } else { 0 };
    out.extend(wrap(&text, width, hang).into_iter().map(Line::from));
    paragraph.clear();
}

/// A code line as it is when it fits; else its runs of spaces (the alignment of equation
/// numbers) shortened and the line wrapped like a formula.
fn code_lines(line: &str, width: usize) -> Vec<String> {
    let line = format!("  {line}");
    if display_width(&line) <= width {
        return vec![line];
    }
    let words: Vec<&str> = line.split(' ').filter(|w| !w.is_empty()).collect();
    wrap_formula(&format!("  {}", words.join(" ")), width, 6)
}

#[cfg(test)]
mod tests {
    use super::markdown;
    use ratatui::style::Style;

    fn text(body: &str, width: usize) -> Vec<String> {
        markdown(body, width, Style::new(), Style::new())
            .iter()
            .map(|l| l.spans.iter().map(|s| s.content.as_ref()).collect())
            .collect()
    }

    #[test]
    fn markdown_reads_as_text() {
        let body =
            "# Forward\n\nThe **angular** velocity\nadds up.\n\n- one item\n- two\n\n```\nnelab trace planar2r\n```\n";
        assert_eq!(
            text(body, 40),
            vec![
                "Forward",
                "",
                "The angular velocity adds up.",
                "",
                "- one item",
                "- two",
                "",
                "  nelab trace planar2r"
            ]
        );
    }
}
