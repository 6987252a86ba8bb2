//! Markdown as a terminal shows it: headings, emphasis, lists, quotes, code blocks and tables,
//! each paragraph wrapped to the screen's width (display columns, as `unicode-width` counts
//! them), with ANSI styles unless colour is off. The lessons are read this way on a TTY.

use pulldown_cmark::{Alignment, Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use unicode_width::UnicodeWidthStr;

/// How a run of text is set.
#[derive(Clone, Copy, Default, PartialEq, Eq, Debug)]
struct Style {
    bold: bool,
    italic: bool,
    code: bool,
}

impl Style {
    fn ansi(self) -> String {
        let mut codes = Vec::new();
        if self.bold {
            codes.push("1");
        }
        if self.italic {
            codes.push("3");
        }
        if self.code {
            codes.push("36");
        }
        if codes.is_empty() { String::new() } else { format!("\x1b[{}m", codes.join(";")) }
    }
}

/// A word: pieces of text in their styles, with no space inside.
type Word = Vec<(String, Style)>;

fn word_width(word: &Word) -> usize {
    word.iter().map(|(t, _)| t.width()).sum()
}

/// Sets `word` with or without its styles.
fn set(word: &Word, colour: bool) -> String {
    word.iter()
        .map(|(t, s)| if colour && *s != Style::default() { format!("{}{t}\x1b[0m", s.ansi()) } else { t.clone() })
        .collect()
}

/// Greedy line filling: the words in lines of at most `width` columns (a longer word stands alone).
fn fill(words: &[Word], width: usize) -> Vec<Vec<&Word>> {
    let mut lines: Vec<Vec<&Word>> = Vec::new();
    let mut used = 0;
    for w in words {
        let n = word_width(w);
        match lines.last_mut() {
            Some(line) if !line.is_empty() && used + 1 + n <= width => {
                line.push(w);
                used += 1 + n;
            }
            _ => {
                lines.push(vec![w]);
                used = n;
            }
        }
    }
    lines
}

/// One table being read: rows of cells, each cell its words.
#[derive(Default)]
struct Table {
    alignments: Vec<Alignment>,
    rows: Vec<Vec<Vec<Word>>>,
}

/// The renderer's state while it reads the events.
struct Renderer {
    width: usize,
    colour: bool,
    out: Vec<String>,
    /// The paragraph (or heading, item, cell) being gathered.
    words: Vec<Word>,
    /// Whether the next text joins the last word (no space between).
    glued: bool,
    style: Style,
    /// Prefixes of the enclosing blocks: list indentation, quote bars.
    prefixes: Vec<String>,
    /// The marker of the item just opened (`• `, `3. `), set on its first line.
    marker: Option<String>,
    /// Ordered lists' next numbers (None: a bullet list).
    lists: Vec<Option<u64>>,
    heading: Option<HeadingLevel>,
    code: Option<String>,
    table: Option<Table>,
}

impl Renderer {
    fn text(&mut self, text: &str) {
        let style = self.style;
        let mut first = true;
        for piece in text.split(char::is_whitespace) {
            if !first {
                self.glued = false;
            }
            first = false;
            if piece.is_empty() {
                continue;
            }
            match self.words.last_mut() {
                Some(word) if self.glued => word.push((piece.to_string(), style)),
                _ => self.words.push(vec![(piece.to_string(), style)]),
            }
            self.glued = true;
        }
    }

    fn space(&mut self) {
        self.glued = false;
    }

    fn blank(&mut self) {
        if self.out.last().is_some_and(|l| !l.trim().is_empty()) {
            let bars: String = self.prefixes.iter().filter(|p| p.contains('│')).cloned().collect();
            self.out.push(bars.trim_end().to_string());
        }
    }

    fn indent(&self) -> String {
        self.prefixes.concat()
    }

    /// Writes the gathered words as wrapped lines under the current prefixes.
    fn flush(&mut self) {
        if self.words.is_empty() {
            return;
        }
        let words = std::mem::take(&mut self.words);
        let indent = self.indent();
        // An item's first line shows its marker where its continuation lines are indented.
        let first = match self.marker.take() {
            Some(m) => format!("{}{m}", self.prefixes[..self.prefixes.len().saturating_sub(1)].concat()),
            None => indent.clone(),
        };
        let room = self.width.saturating_sub(indent.width()).max(12);
        for (k, line) in fill(&words, room).into_iter().enumerate() {
            let text: Vec<String> = line.iter().map(|w| set(w, self.colour)).collect();
            let start = if k == 0 { &first } else { &indent };
            self.out.push(format!("{start}{}", text.join(" ")));
        }
        self.glued = false;
    }

    fn heading(&mut self, level: HeadingLevel) {
        let words = std::mem::take(&mut self.words);
        let title: Vec<String> = words.iter().map(|w| w.iter().map(|(t, _)| t.as_str()).collect()).collect();
        let title = title.join(" ");
        self.blank();
        let shown = if self.colour { format!("\x1b[1m{title}\x1b[0m") } else { title.clone() };
        self.out.push(shown);
        let rule = match level {
            HeadingLevel::H1 => Some('═'),
            HeadingLevel::H2 => Some('─'),
            _ => None,
        };
        if let Some(c) = rule {
            self.out.push(c.to_string().repeat(title.width().min(self.width)));
        }
        self.out.push(String::new());
    }

    fn code_block(&mut self, code: &str) {
        let indent = format!("{}    ", self.indent());
        for line in code.trim_end_matches('\n').lines() {
            let shown = if self.colour { format!("\x1b[36m{line}\x1b[0m") } else { line.to_string() };
            self.out.push(format!("{indent}{shown}"));
        }
        self.out.push(String::new());
    }

    fn table(&mut self, table: &Table) {
        let columns = table.rows.iter().map(Vec::len).max().unwrap_or(0);
        if columns == 0 {
            return;
        }
        let natural: Vec<usize> = (0..columns)
            .map(|c| {
                let cells = table.rows.iter().filter_map(|r| r.get(c));
                cells
                    .map(|words| words.iter().map(word_width).sum::<usize>() + words.len().saturating_sub(1))
                    .max()
                    .unwrap_or(1)
            })
            .collect();
        let widths = fit_columns(&natural, self.width.saturating_sub(self.indent().width() + 3 * columns + 1));
        let indent = self.indent();
        let rule = |left: &str, mid: &str, right: &str| {
            let bars: Vec<String> = widths.iter().map(|w| "─".repeat(w + 2)).collect();
            format!("{indent}{left}{}{right}", bars.join(mid))
        };
        self.out.push(rule("┌", "┬", "┐"));
        for (r, row) in table.rows.iter().enumerate() {
            let cells: Vec<Vec<String>> = (0..columns)
                .map(|c| {
                    let words = row.get(c).map_or(&[][..], Vec::as_slice);
                    let lines = fill(words, widths[c]);
                    lines
                        .iter()
                        .map(|l| l.iter().map(|w| set(w, self.colour && r > 0)).collect::<Vec<_>>().join(" "))
                        .collect()
                })
                .collect();
            let height = cells.iter().map(Vec::len).max().unwrap_or(1).max(1);
            for k in 0..height {
                let parts: Vec<String> = (0..columns)
                    .map(|c| {
                        let text = cells[c].get(k).cloned().unwrap_or_default();
                        let plain_width = strip_ansi(&text).width();
                        let gap = widths[c].saturating_sub(plain_width);
                        let (before, after) = match table.alignments.get(c) {
                            Some(Alignment::Right) => (gap, 0),
                            Some(Alignment::Center) => (gap / 2, gap - gap / 2),
                            _ => (0, gap),
                        };
                        let text = if r == 0 && self.colour { format!("\x1b[1m{text}\x1b[0m") } else { text };
                        format!(" {}{text}{} ", " ".repeat(before), " ".repeat(after))
                    })
                    .collect();
                self.out.push(format!("{indent}│{}│", parts.join("│")));
            }
            if r == 0 {
                self.out.push(rule("├", "┼", "┤"));
            }
        }
        self.out.push(rule("└", "┴", "┘"));
        self.out.push(String::new());
    }

    fn start(&mut self, tag: Tag) {
        match tag {
            Tag::Paragraph => {}
            Tag::Heading { level, .. } => self.heading = Some(level),
            Tag::BlockQuote(_) => {
                self.flush();
                self.prefixes.push("│ ".into());
            }
            Tag::CodeBlock(_) => {
                self.flush();
                self.code = Some(String::new());
            }
            Tag::List(first) => {
                self.flush();
                if self.lists.is_empty() {
                    self.blank();
                }
                self.lists.push(first);
            }
            Tag::Item => {
                self.flush();
                let marker = match self.lists.last_mut() {
                    Some(Some(n)) => {
                        *n += 1;
                        format!("{}. ", *n - 1)
                    }
                    _ => "• ".into(),
                };
                self.prefixes.push(" ".repeat(marker.width()));
                self.marker = Some(marker);
            }
            Tag::Emphasis => self.style.italic = true,
            Tag::Strong => self.style.bold = true,
            Tag::Table(alignments) => {
                self.flush();
                self.table = Some(Table { alignments, rows: Vec::new() });
            }
            Tag::TableHead | Tag::TableRow => {
                if let Some(t) = self.table.as_mut() {
                    t.rows.push(Vec::new());
                }
            }
            _ => {}
        }
    }

    fn end(&mut self, tag: TagEnd) {
        match tag {
            TagEnd::Paragraph => {
                self.flush();
                if self.lists.is_empty() {
                    self.out.push(String::new());
                }
            }
            TagEnd::Heading(level) => {
                self.heading(level);
                self.heading = None;
            }
            TagEnd::BlockQuote(_) => {
                self.flush();
                self.prefixes.pop();
                self.out.push(String::new());
            }
            TagEnd::CodeBlock => {
                let code = self.code.take().unwrap_or_default();
                self.code_block(&code);
            }
            TagEnd::List(_) => {
                self.flush();
                self.lists.pop();
                if self.lists.is_empty() {
                    self.out.push(String::new());
                }
            }
            TagEnd::Item => {
                self.flush();
                self.prefixes.pop();
            }
            TagEnd::Emphasis => self.style.italic = false,
            TagEnd::Strong => self.style.bold = false,
            TagEnd::TableCell => {
                let words = std::mem::take(&mut self.words);
                if let Some(row) = self.table.as_mut().and_then(|t| t.rows.last_mut()) {
                    row.push(words);
                }
                self.glued = false;
            }
            TagEnd::Table => {
                if let Some(table) = self.table.take() {
                    self.table(&table);
                }
            }
            _ => {}
        }
    }
}

/// Column widths that fit in `room`: the natural ones if they do, else the widest columns
/// narrowed first (never below 8 columns), their cells wrapping.
fn fit_columns(natural: &[usize], room: usize) -> Vec<usize> {
    let mut widths = natural.to_vec();
    while widths.iter().sum::<usize>() > room {
        let Some((k, &w)) = widths.iter().enumerate().max_by_key(|(_, w)| **w) else { break };
        if w <= 8 {
            break;
        }
        widths[k] = w - 1;
    }
    widths
}

/// `text` without its ANSI escape sequences (`ESC [ … m`).
fn strip_ansi(text: &str) -> String {
    let mut out = String::new();
    let mut chars = text.chars();
    while let Some(c) = chars.next() {
        if c == '\x1b' {
            for d in chars.by_ref() {
                if d == 'm' {
                    break;
                }
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// `markdown` set for a terminal `width` columns wide, with ANSI styles when `colour`.
/// Paragraphs, list items and table cells wrap between words; code blocks keep their lines.
#[must_use]
pub fn render(markdown: &str, width: usize, colour: bool) -> String {
    let mut r = Renderer {
        width: width.max(20),
        colour,
        out: Vec::new(),
        words: Vec::new(),
        glued: false,
        style: Style::default(),
        prefixes: Vec::new(),
        marker: None,
        lists: Vec::new(),
        heading: None,
        code: None,
        table: None,
    };
    for event in Parser::new_ext(markdown, Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH) {
        match event {
            Event::Start(tag) => r.start(tag),
            Event::End(tag) => r.end(tag),
            Event::Text(text) => match r.code.as_mut() {
                Some(code) => code.push_str(&text),
                None => r.text(&text),
            },
            Event::Code(code) => {
                let outer = r.style;
                r.style.code = true;
                r.text(&code);
                r.style = outer;
            }
            Event::SoftBreak => r.space(),
            Event::HardBreak => r.flush(),
            Event::Rule => {
                r.flush();
                r.out.push("─".repeat(r.width.min(72)));
                r.out.push(String::new());
            }
            Event::Html(html) | Event::InlineHtml(html) => r.text(&html),
            _ => {}
        }
    }
    r.flush();
    while r.out.last().is_some_and(String::is_empty) {
        r.out.pop();
    }
    let mut text = r.out.join("\n");
    text.push('\n');
    text
}

/// The display width of a rendered line (ANSI styles take no column).
#[must_use]
pub fn shown_width(line: &str) -> usize {
    strip_ansi(line).width()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paragraphs_wrap_between_words_within_the_width() {
        let text = "The forward iterations walk the robot **from the base to the gripper**, i = 1, 2, …, n.";
        let shown = render(text, 30, false);
        assert!(shown.lines().all(|l| l.width() <= 30), "{shown}");
        assert!(shown.contains("from the base to the"), "bold text is kept in words: {shown}");
        assert_eq!(shown.split_whitespace().collect::<Vec<_>>().join(" "), text.replace("**", ""));
    }

    #[test]
    fn emphasis_is_styled_only_with_colour() {
        let coloured = render("a **bold** and *italic* `code`", 80, true);
        assert!(coloured.contains("\x1b[1mbold\x1b[0m") && coloured.contains("\x1b[3mitalic\x1b[0m"), "{coloured:?}");
        assert!(coloured.contains("\x1b[36mcode\x1b[0m"));
        assert!(!render("a **bold**", 80, false).contains('\x1b'));
        assert_eq!(shown_width("\x1b[1mbold\x1b[0m"), 4);
    }

    #[test]
    fn headings_lists_and_code_blocks_read_as_such() {
        let md = "# Title\n\nSome text.\n\n- first item that is long enough to wrap around\n- second\n\n1. one\n2. two\n\n```\nⁱωᵢ = ⁱRᵢ₋₁ (ⁱ⁻¹ωᵢ₋₁ + θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁)     (11)\n```\n";
        let shown = render(md, 24, false);
        let lines: Vec<&str> = shown.lines().collect();
        assert_eq!(lines[0], "Title");
        assert_eq!(lines[1], "═════");
        assert!(lines.contains(&"• first item that is"), "{shown}");
        assert!(lines.contains(&"  long enough to wrap"), "continuation lines align with the text: {shown}");
        assert!(lines.contains(&"1. one") && lines.contains(&"2. two"), "{shown}");
        assert!(lines.contains(&"    ⁱωᵢ = ⁱRᵢ₋₁ (ⁱ⁻¹ωᵢ₋₁ + θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁)     (11)"), "code is kept whole: {shown}");
        assert!(!shown.contains("```") && !shown.contains("# "), "{shown}");
    }

    #[test]
    fn tables_are_aligned_and_fit() {
        let md = "| term | name | what it is |\n|---|---|---|\n| ᴬR_B ᴮV̇_Q | relative | the acceleration an observer riding on {B} measures |\n| 2 ᴬΩ_B × ᴬR_B ᴮV_Q | Coriolis | relative motion |\n";
        let shown = render(md, 50, false);
        let widths: Vec<usize> = shown.lines().map(UnicodeWidthStr::width).collect();
        assert!(widths.iter().all(|w| *w == widths[0] && *w <= 50), "{shown}");
        assert!(shown.contains("│ term") && shown.contains("Coriolis"), "{shown}");
        assert!(shown.contains("observer"), "a long cell wraps and keeps its words: {shown}");
    }
}
