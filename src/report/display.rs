//! Displays that know their width. A line breaks only between the top-level terms of a sum
//! (before `+`, `−`) or between a vector's components, never inside a product, a fraction or
//! a bracket.
//!
//! LaTeX: a conservative model of the width of math at 11 pt (glyphs, operators, scripts,
//! fractions, matrices) against `\linewidth` of the documents nelab writes (article, 11pt:
//! 360 pt on A4 and letter); an `align*` block is laid out as a whole, its right-hand sides
//! continued on `&\quad + …` lines with the `=` aligned. Unicode: terminal columns.

use super::display_width;

/// `\linewidth` of `\documentclass[11pt]{article}` (A4 and letter): 360 pt.
pub const LINE_PT: f64 = 360.0;

/// The columns of terminal output.
pub const TERMINAL_COLUMNS: usize = 100;

/// `text` split at its commas outside brackets (`a,b,(c,d)` → `a`, `b`, `(c,d)`), each part
/// with its byte offset, and whether no bracket closed that was never opened.
pub fn top_level_commas(text: &str) -> (Vec<(usize, &str)>, bool) {
    let mut parts = Vec::new();
    let (mut depth, mut start, mut balanced) = (0i32, 0, true);
    for (k, c) in text.char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push((start, &text[start..k]));
                start = k + 1;
            }
            _ => {}
        }
        balanced &= depth >= 0;
    }
    parts.push((start, &text[start..]));
    (parts, balanced)
}

/// The width of `latex` (math mode, display style) in points at 11 pt, rounded up.
pub fn latex_width(latex: &str) -> f64 {
    let chars: Vec<char> = latex.chars().collect();
    Measure { chars: &chars, k: 0 }.run(1.0, false)
}

struct Measure<'a> {
    chars: &'a [char],
    k: usize,
}

impl Measure<'_> {
    /// Sums until the end or a closing `}` at this level (consumed).
    fn run(&mut self, scale: f64, text: bool) -> f64 {
        let mut width = 0.0;
        while let Some(&c) = self.chars.get(self.k) {
            self.k += 1;
            width += match c {
                '}' => return width,
                '{' => self.run(scale, text),
                '\\' => self.command(scale, text),
                '_' | '^' => self.script(scale, text),
                _ => glyph(c, text) * scale,
            };
        }
        width
    }

    /// The argument after a command or a script mark: a group or one character.
    fn argument(&mut self, scale: f64, text: bool) -> f64 {
        while self.chars.get(self.k) == Some(&' ') {
            self.k += 1;
        }
        match self.chars.get(self.k) {
            Some('{') => {
                self.k += 1;
                self.run(scale, text)
            }
            Some('\\') => {
                self.k += 1;
                self.command(scale, text)
            }
            Some(&c) => {
                self.k += 1;
                glyph(c, text) * scale
            }
            None => 0.0,
        }
    }

    fn script(&mut self, scale: f64, text: bool) -> f64 {
        self.argument(scale * 0.75, text)
    }

    fn name(&mut self) -> String {
        let start = self.k;
        while self.chars.get(self.k).is_some_and(char::is_ascii_alphabetic) {
            self.k += 1;
        }
        if self.k == start && self.k < self.chars.len() {
            self.k += 1;
        }
        self.chars[start..self.k].iter().collect()
    }

    /// The raw text of a group `{…}` (for environment names).
    fn raw_group(&mut self) -> String {
        if self.chars.get(self.k) != Some(&'{') {
            return String::new();
        }
        let start = self.k + 1;
        while self.chars.get(self.k).is_some_and(|c| *c != '}') {
            self.k += 1;
        }
        let name = self.chars[start..self.k.min(self.chars.len())].iter().collect();
        self.k += 1;
        name
    }

    fn command(&mut self, scale: f64, text: bool) -> f64 {
        let name = self.name();
        let s = scale;
        match name.as_str() {
            "frac" | "dfrac" => {
                let top = self.argument(scale, text);
                let bottom = self.argument(scale, text);
                top.max(bottom) + 2.5 * s
            }
            "tfrac" => {
                let top = self.argument(scale * 0.75, text);
                let bottom = self.argument(scale * 0.75, text);
                top.max(bottom) + 2.5 * s
            }
            "dot" | "ddot" | "hat" | "bar" | "vec" | "tilde" | "mathbf" | "boldsymbol" => self.argument(scale, text),
            "mathrm" | "text" | "textrm" | "mathit" | "operatorname" => self.argument(scale, true),
            "sqrt" => self.argument(scale, text) + 9.0 * s,
            "left" | "right" | "bigl" | "bigr" | "Bigl" | "Bigr" => {
                // The delimiter: conservative for tall contents (fractions, matrices).
                self.argument(0.0, text);
                6.5 * s
            }
            "begin" => {
                let env = self.raw_group();
                self.matrix(&env, scale)
            }
            "end" => {
                self.raw_group();
                0.0
            }
            "," => 1.9 * s,
            ":" | ">" => 2.5 * s,
            ";" => 3.1 * s,
            "!" => -1.9 * s,
            " " => 3.7 * s,
            "quad" => 11.0 * s,
            "qquad" => 22.0 * s,
            "times" | "cdot" | "pm" | "mp" => 13.5 * s,
            "to" | "rightarrow" | "leq" | "geq" | "neq" | "approx" | "equiv" => 17.0 * s,
            "sin" | "cos" | "tan" | "exp" | "log" | "ln" => 16.0 * s,
            "sum" | "prod" | "int" => 16.0 * s,
            "allowbreak" | "displaybreak" | "nonumber" | "notag" => 0.0,
            "\\" | "&" | "%" | "$" | "#" | "_" | "{" | "}" => 6.0 * s,
            "S" | "textbackslash" | "textasciitilde" | "textasciicircum" => 6.0 * s,
            "infty" => 11.0 * s,
            _ => 8.0 * s,
        }
    }

    /// `\begin{bmatrix} a & b \\ c & d \end{bmatrix}`: the widest cell of each column, the
    /// column gaps and the brackets (the `\begin{…}` is read).
    fn matrix(&mut self, env: &str, scale: f64) -> f64 {
        // A `smallmatrix` is set in script size, without brackets of its own.
        let scale = if env == "smallmatrix" { scale * 0.75 } else { scale };
        let mut columns: Vec<f64> = Vec::new();
        let mut column = 0;
        let mut cell = 0.0;
        while let Some(&c) = self.chars.get(self.k) {
            self.k += 1;
            let w = match c {
                '&' => {
                    set_max(&mut columns, column, cell);
                    (column, cell) = (column + 1, 0.0);
                    continue;
                }
                '{' => self.run(scale, false),
                '_' | '^' => self.script(scale, false),
                '\\' if self.chars.get(self.k) == Some(&'\\') => {
                    self.k += 1;
                    set_max(&mut columns, column, cell);
                    (column, cell) = (0, 0.0);
                    continue;
                }
                '\\' => {
                    let start = self.k;
                    if self.name() == "end" {
                        self.raw_group();
                        break;
                    }
                    self.k = start;
                    self.command(scale, false)
                }
                c => glyph(c, false) * scale,
            };
            cell += w;
        }
        set_max(&mut columns, column, cell);
        let gaps = columns.len().saturating_sub(1) as f64 * 10.0;
        let brackets = if env.ends_with("matrix") && env != "matrix" && env != "smallmatrix" { 12.0 } else { 0.0 };
        (columns.iter().sum::<f64>() + gaps) * scale + brackets * scale
    }
}

fn set_max(columns: &mut Vec<f64>, column: usize, w: f64) {
    if columns.len() <= column {
        columns.resize(column + 1, 0.0);
    }
    columns[column] = columns[column].max(w);
}

/// One character's width at 11 pt (math italic, or roman in text), with the spaces TeX puts
/// around binary operators and relations.
fn glyph(c: char, text: bool) -> f64 {
    match c {
        ' ' if text => 3.7,
        ' ' => 0.0,
        '+' | '-' | '−' | '×' => 13.5,
        '=' | '<' | '>' => 15.0,
        ',' | ';' if !text => 5.0,
        '.' | ',' | ';' | ':' | '\'' | '!' | '|' => 3.1,
        '(' | ')' | '[' | ']' => 4.5,
        '0'..='9' => 5.5,
        'm' | 'w' | 'M' | 'W' | 'N' | 'H' | 'K' | 'Q' | 'D' | 'G' | 'O' | 'U' => 10.5,
        'A'..='Z' => 8.6,
        'i' | 'j' | 'l' | 't' | 'f' | 'r' => {
            if text {
                3.9
            } else {
                5.0
            }
        }
        'a'..='z' => 6.0,
        '/' => 5.5,
        '&' => 0.0,
        _ => 8.0,
    }
}

/// Splits a formula's right-hand side (LaTeX or Unicode) into its top-level terms: before
/// each ` + ` or ` - `/` − ` outside braces, `\left…\right` and environments. Each term after
/// the first keeps its operator.
pub fn terms(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut depth = 0i32;
    let mut start = 0;
    let bytes = text.as_bytes();
    let mut k = 0;
    while k < text.len() {
        let rest = &text[k..];
        if rest.starts_with(r"\left") || rest.starts_with(r"\begin") {
            depth += 1;
        } else if rest.starts_with(r"\right") || rest.starts_with(r"\end") {
            depth -= 1;
        } else if rest.starts_with(r"\{") || rest.starts_with(r"\}") || rest.starts_with(r"\\") {
            k += 2;
            continue;
        }
        match bytes[k] {
            b'{' | b'(' | b'[' => depth += 1,
            b'}' | b')' | b']' => depth -= 1,
            _ => {}
        }
        if depth == 0 && k > start && [" + ", " - ", " − "].iter().any(|op| rest.starts_with(op)) {
            out.push(text[start..k].to_string());
            start = k + 1;
        }
        k += rest.chars().next().map_or(1, char::len_utf8);
    }
    out.push(text[start..].to_string());
    out
}

/// Packs `terms` into lines: the first at most `first` wide, the others at most `rest`
/// (`width` measures a term, `gap` the space between two). A term wider than a line gets a
/// line of its own; the first line is left empty when the first term fits only on a later one.
pub fn pack(terms: &[String], first: f64, rest: f64, gap: f64, width: &dyn Fn(&str) -> f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    let mut used = 0.0;
    for t in terms {
        let w = width(t);
        if lines.is_empty() && line.is_empty() && w > first && w <= rest {
            lines.push(String::new());
        }
        let room = if lines.is_empty() { first } else { rest };
        if !line.is_empty() && used + gap + w > room {
            lines.push(std::mem::take(&mut line));
            used = 0.0;
        }
        if !line.is_empty() {
            line.push(' ');
            used += gap;
        }
        line.push_str(t);
        used += w;
    }
    lines.push(line);
    lines
}

/// `lead rhs` broken to `columns` display columns between its top-level terms; continuation
/// lines are indented `hang` columns past the end of `lead` (at most half the width).
pub fn unicode_lines(lead: &str, rhs: &str, columns: usize, hang: usize) -> Vec<String> {
    let indent = (display_width(lead) + hang).min(columns / 2);
    let room = columns.saturating_sub(indent) as f64;
    let width = |t: &str| display_width(t) as f64;
    let lines = pack(&terms(rhs), room, room, 1.0, &width);
    lines
        .into_iter()
        .enumerate()
        .map(|(k, l)| if k == 0 { format!("{lead}{l}") } else { format!("{}{l}", " ".repeat(indent)) })
        .collect()
}

/// One row of an `align*` block: its left-hand side (may be empty), right-hand side (what
/// follows `&`, e.g. `= …` or `\qquad\text{where } …`) and the space its continuation
/// lines start with (`\quad`, …).
#[derive(Clone, Debug)]
pub struct Row {
    /// The left-hand side (LaTeX), may be empty.
    pub lhs: String,
    /// The right-hand side: what follows `&`.
    pub rhs: String,
    /// The space continuation lines start with (`\quad`, …).
    pub hang: &'static str,
}

impl Row {
    /// `lhs & rhs`, its continuation lines hung by `\quad`.
    pub fn new(lhs: impl Into<String>, rhs: impl Into<String>) -> Row {
        Row { lhs: lhs.into(), rhs: rhs.into(), hang: r"\quad" }
    }
}

/// The room a right-hand side has in a block whose widest left-hand side is `lhs` wide.
pub fn room(lhs: f64) -> f64 {
    // A little slack for the model's misses.
    LINE_PT - lhs - 6.0
}

/// The rows of an `align*` block with every right-hand side broken to fit beside the widest
/// left-hand side: continuation rows `&\quad + …`. `\\` ends each row.
pub fn align(rows: &[Row]) -> String {
    let lhs = rows.iter().map(|r| latex_width(&r.lhs)).fold(0.0, f64::max);
    let room = room(lhs);
    let mut out = String::new();
    for row in rows {
        for (k, line) in fit_rhs(&row.rhs, room, row.hang).into_iter().enumerate() {
            if k == 0 {
                out.push_str(&format!("{} &{line} \\\\\n", row.lhs));
            } else {
                out.push_str(&format!("&{} {line} \\\\\n", row.hang));
            }
        }
    }
    out
}

/// A right-hand side (`= a + b + …`, or anything else) as lines of at most `room` points,
/// the first keeping its lead (`=`, `\qquad\text{where } X =`), the others after `hang`.
pub fn fit_rhs(rhs: &str, room: f64, hang: &str) -> Vec<String> {
    if latex_width(rhs) <= room {
        return vec![rhs.to_string()];
    }
    let (lead, body) = split_lead(rhs);
    let lead_w = latex_width(lead);
    let mut lines = pack(&terms(body), room - lead_w, room - latex_width(hang), 0.0, &latex_width);
    // Never a lead (`=`) alone on its line: a first term too wide for beside it stays there.
    if lines.len() > 1 && lines[0].trim().is_empty() {
        lines.remove(0);
    }
    lines.into_iter().enumerate().map(|(k, l)| if k == 0 { format!("{lead}{l}") } else { l }).collect()
}

/// Whether every line of `rhs`, broken by [`fit_rhs`] (continued after `\quad`), fits in `room`.
pub fn fits(rhs: &str, room: f64) -> bool {
    fit_rhs(rhs, room, r"\quad")
        .iter()
        .enumerate()
        .all(|(k, l)| latex_width(l) + if k == 0 { 0.0 } else { 11.0 } <= room)
}

/// The lead of a right-hand side: everything up to and including its first top-level `= `.
fn split_lead(rhs: &str) -> (&str, &str) {
    let mut depth = 0i32;
    for (k, c) in rhs.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            '=' if depth == 0 => {
                let end = k + 1 + usize::from(rhs[k + 1..].starts_with(' '));
                return (&rhs[..end], &rhs[end..]);
            }
            _ => {}
        }
    }
    ("", rhs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terms_split_only_at_the_top_level() {
        assert_eq!(terms(r"a + b \left(c + d\right) - e"), vec!["a", r"+ b \left(c + d\right)", "- e"]);
        assert_eq!(terms(r"\frac{a + b}{c} + {}^{1}R_{0}"), vec![r"\frac{a + b}{c}", r"+ {}^{1}R_{0}"]);
        assert_eq!(terms("−a + (b − c) d − e"), vec!["−a", "+ (b − c) d", "− e"]);
        assert_eq!(terms("[a + b, c]"), vec!["[a + b, c]"]);
    }

    #[test]
    fn widths_grow_with_the_text_and_scripts_are_smaller() {
        let a = latex_width("m_{1}");
        assert!(a > latex_width("m") && a < latex_width("m1"), "{a}");
        let frac = latex_width(r"\frac{abc}{d}");
        assert!(frac < latex_width("abcd") && frac > latex_width("abc"));
        let m = latex_width(r"\begin{bmatrix} 0.5 & 1 \\ 22 & 3 \end{bmatrix}");
        // Columns 0.5|22 and 1|3, one gap, two brackets.
        assert!((m - (13.6 + 5.5 + 10.0 + 12.0)).abs() < 1.0, "{m}");
    }

    #[test]
    fn long_sums_break_between_terms() {
        let rhs = format!("= {}", vec!["m_{1} l_{1}^{2} c_{2}"; 20].join(" + "));
        let lines = fit_rhs(&rhs, 300.0, r"\quad");
        assert!(lines.len() > 2, "{lines:?}");
        assert!(lines[0].starts_with("= m_{1}") && lines[1].starts_with("+ m_{1}"), "{lines:?}");
        assert!(fits(&rhs, 300.0));
        assert_eq!(lines.join(" "), rhs);
        assert_eq!(unicode_lines("τ₁ = ", "a + b + c", 12, 0), vec!["τ₁ = a + b", "     + c"]);
        assert_eq!(unicode_lines("x = ", "aa + bb", 10, 1), vec!["x = aa", "     + bb"]);
    }
}
