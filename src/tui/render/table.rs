//! The table of every quantity: rows ω, ω̇, v̇, v̇c, F, N, f, n, τ; one column per frame
//! {0} … {n} (Craig's tip frame {n+1} too). A value sits in the column of the frame it is
//! expressed in; τᵢ sits where it is read from, under ⁱ⁻¹nᵢ₋₁ (the notes; Craig: under ⁱnᵢ),
//! and is written `τᵢ = …`, so reading down a column never pairs the wrong n with τ. Cells fill
//! in as the stepper advances (in the quiz, the current one shows `?` until revealed); the current
//! one is highlighted. Columns scroll sideways to keep the current cell in sight. In symbolic
//! mode a cell holds the closed form, cut with `…` so that every frame's column fits (the step
//! pane shows the current one whole).

use super::super::app::{App, Mode};
use super::super::format::{self, Notation, Show};
use super::super::theme::Theme;
use super::block;
use crate::dynamics::{Quantity, Step, Trace};
use crate::i18n::tui::TuiMsg;
use crate::i18n::{Message, Msg};
use crate::report::{display_width, pad};
use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

/// Which step fills each cell: `cells[row][column]`, rows in the order of [`Quantity::ALL`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    /// How many columns: one per frame a step is expressed in, {0} up to the highest.
    pub columns: usize,
    /// `cells[row][column]`: the index of the step in the trace's steps, if any.
    pub cells: Vec<Vec<Option<usize>>>,
}

/// The column of a step: the frame it is expressed in (for τᵢ, the frame of the n it is read from).
pub fn column<T>(step: &Step<T>) -> usize {
    step.frame
}

/// A cell's text: the value, `τᵢ = value` for a torque (its column is not its joint's number).
fn cell_text<T: Show + nalgebra::Scalar>(step: &Step<T>, notation: &Notation, cap: usize) -> String {
    if step.quantity == Quantity::Tau {
        let label = format!("τ{} = ", format::sub(step.link));
        let value = format::cell(&step.value, notation, cap.saturating_sub(display_width(&label)));
        format!("{label}{value}")
    } else {
        format::cell(&step.value, notation, cap)
    }
}

fn row(q: Quantity) -> usize {
    Quantity::ALL.iter().position(|&x| x == q).unwrap_or(0)
}

/// Places every step of the trace in the table.
pub fn grid<T>(trace: &Trace<T>) -> Grid {
    let columns = trace.steps.iter().map(|s| column(s) + 1).max().unwrap_or(1);
    let mut cells = vec![vec![None; columns]; Quantity::ALL.len()];
    for (k, s) in trace.steps.iter().enumerate() {
        cells[row(s.quantity)][column(s)] = Some(k);
    }
    Grid { columns, cells }
}

/// Row labels take this many columns.
const LABEL: usize = 4;
/// Between two columns.
const GAP: usize = 2;
/// A closed-form cell is never cut narrower than this.
const MIN_CELL: usize = 12;

pub(super) fn render_table(app: &App, frame: &mut Frame, area: Rect) {
    let theme = app.colors();
    let b = block(&theme, app.text(&Msg::Quantities), false);
    let inner = b.inner(area);
    let view = TableView {
        cursor: app.cursor,
        scroll: app.scroll_table,
        width: inner.width,
        height: inner.height,
        hidden: app.hidden(),
        theme,
    };
    let (lines, shown) = match (app.mode, &app.symbolic) {
        (Mode::Symbolic, Some(s)) => {
            // Every column gets an equal share of the width.
            let columns = grid(&s.trace).columns.max(1);
            let share = usize::from(inner.width).saturating_sub(LABEL) / columns;
            let cap = share.saturating_sub(GAP).max(MIN_CELL);
            table_lines(&s.trace, &s.notation, cap, &view)
        }
        _ => table_lines(app.trace(), &Notation::default(), usize::MAX, &view),
    };
    let title = match shown {
        Some((a, b, last)) => TuiMsg::QuantitiesScrolled { a, b, last }.text(app.lang()),
        None => app.text(&Msg::Quantities),
    };
    frame.render_widget(Paragraph::new(lines).block(block(&theme, title, false)), area);
}

/// Where the table stands and how it looks: the current step, the sideways scroll, the box,
/// whether the current cell is hidden (quiz), the colours.
#[derive(Clone, Copy, Debug)]
pub struct TableView {
    pub cursor: usize,
    pub scroll: i32,
    pub width: u16,
    pub height: u16,
    pub hidden: bool,
    pub theme: Theme,
}

/// The table's lines in a `width`×`height` box, each cell at most `cap` columns, and — when
/// not every column fits — the first and last shown and the last there is.
pub fn table_lines<T: Show + nalgebra::Scalar>(
    trace: &Trace<T>,
    notation: &Notation,
    cap: usize,
    view: &TableView,
) -> (Vec<Line<'static>>, Option<(usize, usize, usize)>) {
    let TableView { cursor, scroll, width, height, hidden, theme } = *view;
    let g = grid(trace);
    let mut texts: Vec<String> = trace.steps.iter().map(|s| cell_text(s, notation, cap)).collect();
    if hidden && let Some(t) = texts.get_mut(cursor) {
        *t = "?".into();
    }
    let widths: Vec<usize> = (0..g.columns)
        .map(|c| {
            let cells = g.cells.iter().filter_map(|r| r[c]).map(|k| display_width(&texts[k]));
            cells.chain([display_width(&format!("{{{c}}}"))]).max().unwrap_or(1) + GAP
        })
        .collect();
    let current = trace.steps.get(cursor);
    let (cur_row, cur_col) = current.map_or((0, 0), |s| (row(s.quantity), column(s)));
    let room = usize::from(width).saturating_sub(LABEL);
    // The first column: as far left as keeps the current one in sight, then the user's scroll.
    let mut first = 0;
    while first < cur_col && widths[first..=cur_col].iter().sum::<usize>() > room {
        first += 1;
    }
    let last_col = g.columns.saturating_sub(1);
    first = first.saturating_add_signed(scroll as isize).min(last_col);
    let mut end = first;
    let mut used = 0;
    while end < g.columns && (end == first || used + widths[end] <= room) {
        used += widths[end];
        end += 1;
    }
    let shown = (first > 0 || end < g.columns).then(|| (first, end - 1, last_col));

    let dim = theme.dim();
    let mut header = vec![Span::raw(" ".repeat(LABEL))];
    header.extend((first..end).map(|c| Span::styled(pad(&format!("{{{c}}}"), widths[c]), dim)));
    // Rows scroll when the box is too low for all nine.
    let rows = usize::from(height).saturating_sub(1).max(1);
    let top = cur_row.saturating_sub(rows - 1).min(Quantity::ALL.len().saturating_sub(rows));
    let mut lines = vec![Line::from(header)];
    for (r, q) in Quantity::ALL.iter().enumerate().skip(top).take(rows) {
        let label_style = if r == cur_row { theme.current() } else { dim };
        let mut spans = vec![Span::styled(pad(q.symbol(), LABEL), label_style)];
        for (cell, width) in g.cells[r][first..end].iter().zip(&widths[first..end]) {
            let (text, style) = match *cell {
                Some(k) if k == cursor => (texts[k].clone(), theme.highlight()),
                Some(k) if k < cursor => (texts[k].clone(), theme.fg(theme.text)),
                Some(_) => (String::new(), Style::new()),
                None => ("·".into(), dim),
            };
            let gap = width.saturating_sub(display_width(&text));
            spans.push(Span::styled(text, style));
            spans.push(Span::raw(" ".repeat(gap)));
        }
        lines.push(Line::from(spans));
    }
    (lines, shown)
}
