//! Answers as students write them, turned into the plain syntax before parsing: nelab's own
//! Unicode (`m₂ l₂² (θ̈₁ + θ̈₂)`, `q̇1`) and LaTeX (`m_2 l_2^{2} \cos\theta_2 \ddot{\theta}_1`,
//! `\frac{a}{b}`, `\left( \right)`, `\cdot`, `\sin^2\theta_2`, `bmatrix` vectors).
//!
//! Every output character remembers the input character it came from, so that a syntax
//! error's caret still points into what the student typed.

/// Plain text and, for each of its characters (and its end), the index of the input
/// character it came from.
pub(crate) struct Plain {
    pub text: String,
    pub origin: Vec<usize>,
}

impl Plain {
    /// The input index of output character `k` (the end maps to the input's end).
    pub fn input_index(&self, k: usize) -> usize {
        // The last entry is the input's end; no caret goes past it (unclosed `{` groups give
        // inserted characters places beyond the input).
        let end = self.origin.last().copied().unwrap_or(0);
        self.origin.get(k).copied().unwrap_or(end).min(end)
    }
}

/// The plain spelling of `input` (unchanged when it is plain already).
pub(crate) fn to_plain(input: &str) -> Plain {
    let chars: Vec<char> = input.chars().collect();
    let mut w = Writer { chars: &chars, out: String::new(), origin: Vec::new(), latex: input.contains(['\\', '{']) };
    let end = w.run(0, None);
    w.origin.push(if end >= chars.len() { chars.len() } else { end });
    Plain { text: w.out, origin: w.origin }
}

struct Writer<'a> {
    chars: &'a [char],
    out: String,
    origin: Vec<usize>,
    latex: bool,
}

/// ¹²³ → 1 2 3, ⁻ → − (the raised characters an exponent is written with).
fn superscript(c: char) -> Option<char> {
    crate::scripts::from_superscript(c).filter(|p| p.is_ascii_digit() || *p == '-')
}

const DOT: char = '\u{307}';
const DDOT: char = '\u{308}';

impl Writer<'_> {
    fn emit(&mut self, text: &str, at: usize) {
        for c in text.chars() {
            self.out.push(c);
            self.origin.push(at);
        }
    }

    fn skip_spaces(&self, mut k: usize) -> usize {
        while self.chars.get(k).is_some_and(|c| c.is_whitespace()) {
            k += 1;
        }
        k
    }

    /// A `\command`'s name (letters) or its one symbol, and the index after it.
    fn command(&self, k: usize) -> (String, usize) {
        let start = k + 1;
        let mut end = start;
        while self.chars.get(end).is_some_and(char::is_ascii_alphabetic) {
            end += 1;
        }
        if end == start && start < self.chars.len() {
            end = start + 1;
        }
        (self.chars[start.min(self.chars.len())..end.min(self.chars.len())].iter().collect(), end)
    }

    /// Writes from `k` until `close` (not consumed) or the end; returns where it stopped.
    fn run(&mut self, mut k: usize, close: Option<char>) -> usize {
        while k < self.chars.len() {
            let c = self.chars[k];
            if Some(c) == close {
                return k;
            }
            k = self.one(k);
        }
        k
    }

    /// Writes one piece starting at `k`; returns the index after it.
    fn one(&mut self, k: usize) -> usize {
        let c = self.chars[k];
        if superscript(c).is_some() {
            // A run of superscripts is one exponent: x²³ → x^(23).
            let mut end = k;
            let mut digits = String::new();
            while let Some(s) = self.chars.get(end).and_then(|c| superscript(*c)) {
                digits.push(s);
                end += 1;
            }
            self.emit(&format!("^({digits})"), k);
            return end;
        }
        if (c == 'q' || c == 'Q') && matches!(self.chars.get(k + 1), Some(&DOT | &DDOT)) {
            let rate = if self.chars[k + 1] == DOT { "qd" } else { "qdd" };
            self.emit(rate, k);
            return k + 2;
        }
        if !self.latex {
            self.emit(&c.to_string(), k);
            return k + 1;
        }
        match c {
            '\\' => self.latex_command(k),
            '{' => {
                self.emit("(", k);
                let end = self.run(k + 1, Some('}'));
                self.emit(")", end);
                end + 1
            }
            '}' => {
                self.emit(")", k);
                k + 1
            }
            '_' => self.subscript(k + 1),
            '^' => {
                self.emit("^", k);
                k + 1
            }
            '&' => k + 1,
            c => {
                self.emit(&c.to_string(), k);
                k + 1
            }
        }
    }

    /// `_{c3z}` or `_2` glued to the name before it.
    fn subscript(&mut self, k: usize) -> usize {
        match self.chars.get(k) {
            Some('{') => {
                let mut end = k + 1;
                while end < self.chars.len() && self.chars[end] != '}' {
                    if !self.chars[end].is_whitespace() {
                        self.emit(&self.chars[end].to_string(), end);
                    }
                    end += 1;
                }
                end + 1
            }
            Some(c) => {
                self.emit(&c.to_string(), k);
                k + 1
            }
            None => k,
        }
    }

    /// A group `{…}` or a single atom after a command, written into a fresh buffer.
    fn argument(&mut self, k: usize) -> (String, Vec<usize>, usize) {
        let k = self.skip_spaces(k);
        let saved = (std::mem::take(&mut self.out), std::mem::take(&mut self.origin));
        let end = match self.chars.get(k) {
            Some('{') => self.run(k + 1, Some('}')) + 1,
            Some('\\') => {
                let mut end = self.latex_command(k);
                while self.chars.get(end) == Some(&'_') {
                    end = self.subscript(end + 1);
                }
                end
            }
            Some(_) => {
                // A name (letters then digits) or a number, with its subscript.
                let mut end = k;
                let is_number = self.chars[k].is_ascii_digit();
                while self
                    .chars
                    .get(end)
                    .is_some_and(|c| if is_number { c.is_ascii_digit() || *c == '.' } else { c.is_alphabetic() })
                {
                    self.emit(&self.chars[end].to_string(), end);
                    end += 1;
                }
                while !is_number && self.chars.get(end).is_some_and(char::is_ascii_digit) {
                    self.emit(&self.chars[end].to_string(), end);
                    end += 1;
                }
                if end == k {
                    end = self.one(k);
                }
                while self.chars.get(end) == Some(&'_') {
                    end = self.subscript(end + 1);
                }
                end
            }
            None => k,
        };
        let text = std::mem::replace(&mut self.out, saved.0);
        let origin = std::mem::replace(&mut self.origin, saved.1);
        (text, origin, end)
    }

    fn emit_buffer(&mut self, text: &str, origin: &[usize]) {
        self.out.push_str(text);
        self.origin.extend_from_slice(origin);
    }

    /// `^{2}` or `^2` after a function name, as an exponent (text, origins), if any.
    fn power(&mut self, k: usize) -> (Option<(String, Vec<usize>)>, usize) {
        let j = self.skip_spaces(k);
        if self.chars.get(j) != Some(&'^') {
            return (None, k);
        }
        let (text, origin, end) = self.argument(j + 1);
        (Some((text, origin)), end)
    }

    fn latex_command(&mut self, k: usize) -> usize {
        let (name, end) = self.command(k);
        if let Some(text) = replacement(&name) {
            self.emit(text, k);
            return end;
        }
        match name.as_str() {
            "left" | "right" | "big" | "Big" | "bigl" | "bigr" | "Bigl" | "Bigr" => {
                if self.chars.get(end) == Some(&'.') { end + 1 } else { end }
            }
            "frac" | "dfrac" | "tfrac" => {
                let (a, oa, after_a) = self.argument(end);
                let (b, ob, after_b) = self.argument(after_a);
                self.emit("((", k);
                self.emit_buffer(&a, &oa);
                self.emit(")/(", after_a);
                self.emit_buffer(&b, &ob);
                self.emit("))", after_b.saturating_sub(1));
                after_b
            }
            "sqrt" => {
                let (a, oa, after) = self.argument(end);
                self.emit("sqrt(", k);
                self.emit_buffer(&a, &oa);
                self.emit(")", after.saturating_sub(1));
                after
            }
            "sin" | "cos" | "tan" => self.function(&name, k, end),
            "dot" | "ddot" => {
                let (base, _, after) = self.argument(end);
                let (base, digits) = split_index(&base);
                let mark = if name == "dot" { DOT } else { DDOT };
                let text = match base.as_str() {
                    "q" => format!("q{}{digits}", if name == "dot" { "d" } else { "dd" }),
                    b => format!("{b}{mark}{digits}"),
                };
                self.emit(&text, k);
                // `\dot\theta_1`: the subscript after the dotted atom.
                let mut after = after;
                while self.chars.get(after) == Some(&'_') {
                    after = self.subscript(after + 1);
                }
                after
            }
            "begin" | "end" => {
                let (env, _, after) = self.argument(end);
                if env.contains("matrix") {
                    self.emit(if name == "begin" { "[" } else { "]" }, k);
                }
                after
            }
            "mathrm" | "text" | "operatorname" | "mathit" | "mathbf" => {
                let (a, oa, after) = self.argument(end);
                self.emit_buffer(&a, &oa);
                after
            }
            other => {
                // An unknown command: its name, so that the parser names it with a caret.
                self.emit(other, k);
                end
            }
        }
    }

    /// `\sin^2\theta_2`, `\cos(q_1 + q_2)`, `\sin{x}` → `sin(…)^(2)`.
    fn function(&mut self, name: &str, k: usize, end: usize) -> usize {
        let (power, after_power) = self.power(end);
        let j = self.skip_spaces(after_power);
        let (arg, origin, after) = if self.chars.get(j) == Some(&'(') || self.is_left_paren(j) {
            let open = if self.chars.get(j) == Some(&'(') { j } else { self.command(j).1 };
            let saved = (std::mem::take(&mut self.out), std::mem::take(&mut self.origin));
            let mut depth = 0usize;
            let mut m = open + 1;
            while m < self.chars.len() {
                match self.chars[m] {
                    '(' => depth += 1,
                    ')' if depth == 0 => break,
                    ')' => depth -= 1,
                    _ => {}
                }
                m = self.one(m);
            }
            let text = std::mem::replace(&mut self.out, saved.0);
            let origin = std::mem::replace(&mut self.origin, saved.1);
            (text, origin, (m + 1).min(self.chars.len()))
        } else {
            self.argument(after_power)
        };
        self.emit(&format!(" {name}("), k);
        self.emit_buffer(&arg, &origin);
        self.emit(")", after.saturating_sub(1));
        if let Some((p, op)) = power {
            self.emit("^(", end);
            self.emit_buffer(&p, &op);
            self.emit(")", end);
        }
        after
    }

    fn is_left_paren(&self, j: usize) -> bool {
        self.chars.get(j) == Some(&'\\') && {
            let (name, after) = self.command(j);
            name == "left" && self.chars.get(after) == Some(&'(')
        }
    }
}

/// The plain text of a command that stands for one symbol.
fn replacement(name: &str) -> Option<&'static str> {
    Some(match name {
        "cdot" | "times" | "ast" => "*",
        "," | ";" | ":" | "!" | " " | "quad" | "qquad" => " ",
        "\\" | "cr" => ",",
        "{" => "(",
        "}" => ")",
        "pi" => " pi ",
        "theta" | "vartheta" => "θ",
        _ => return None,
    })
}

/// `θ1` → (`θ`, `1`): a name and its trailing index digits.
fn split_index(s: &str) -> (String, String) {
    let s = s.trim();
    let cut = s.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    (s[..cut].to_string(), s[cut..].to_string())
}
