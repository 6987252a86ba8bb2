//! The rows a batch reads: one joint state per line, as CSV with a header
//! (`t,q1..qn,qd1..qdn,qdd1..qddn`, `t` optional, columns in any order) or as JSON lines
//! (`{"t": 0.1, "q": […], "qd": […], "qdd": […]}`, `t` optional).
//!
//! Every value must be a finite number; a row that is not one is an error naming its line
//! and column. Blank lines carry no row and are passed over; nothing else is.

use crate::dynamics::JointState;
use std::fmt;

/// How the rows are written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated values with a header line.
    Csv,
    /// One JSON object per line.
    JsonLines,
}

impl Format {
    /// JSON lines when the first non-blank line starts with `{`, else CSV.
    pub fn detect(first_line: &str) -> Format {
        if first_line.trim_start().starts_with('{') { Format::JsonLines } else { Format::Csv }
    }
}

/// One input row: its time, if the input has a `t` column, and the joint state.
#[derive(Clone, Debug, PartialEq)]
pub struct InputRow {
    /// The row's time, when the input has a `t` column or field.
    pub t: Option<f64>,
    /// q, q̇, q̈ of the row.
    pub state: JointState<f64>,
}

/// A row that cannot be read: where (1-based line and character column) and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RowError {
    /// The input's line, from 1.
    pub line: usize,
    /// The column (character) on that line, from 1.
    pub column: usize,
    /// What is wrong.
    pub message: String,
    /// What would be right, if there is something to say.
    pub hint: Option<String>,
}

impl RowError {
    /// An error at `line`:`column`, without a hint.
    pub fn new(line: usize, column: usize, message: impl Into<String>) -> RowError {
        RowError { line, column, message: message.into(), hint: None }
    }

    /// The same error with what would be right.
    pub fn hint(mut self, hint: impl Into<String>) -> RowError {
        self.hint = Some(hint.into());
        self
    }
}

impl fmt::Display for RowError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}, column {}: {}", self.line, self.column, self.message)?;
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

/// Which of q, q̇, q̈ (or t) a CSV column holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Time,
    Q(usize),
    Qd(usize),
    Qdd(usize),
}

/// The state columns of an n-joint arm, in the order trajectory writes them.
pub fn state_columns(n: usize) -> Vec<String> {
    let names = |prefix: &'static str| (1..=n).map(move |i| format!("{prefix}{i}"));
    names("q").chain(names("qd")).chain(names("qdd")).collect()
}

fn slot_of(name: &str, n: usize) -> Option<Slot> {
    if name == "t" {
        return Some(Slot::Time);
    }
    let (prefix, index) = name.find(|c: char| c.is_ascii_digit()).map(|k| name.split_at(k))?;
    let i: usize = index.parse().ok().filter(|i| (1..=n).contains(i))?;
    match prefix {
        "q" => Some(Slot::Q(i - 1)),
        "qd" => Some(Slot::Qd(i - 1)),
        "qdd" => Some(Slot::Qdd(i - 1)),
        _ => None,
    }
}

/// A CSV header read: which slot each column fills.
#[derive(Clone, Debug, PartialEq)]
pub struct CsvLayout {
    slots: Vec<Slot>,
    names: Vec<String>,
    n: usize,
}

impl CsvLayout {
    /// Reads the header (line `line`) of an n-joint arm's rows.
    ///
    /// # Errors
    /// An unknown or repeated column, or a missing q, qd or qdd column.
    pub fn new(header: &str, line: usize, n: usize) -> Result<CsvLayout, RowError> {
        let expected = || format!("the header is t (optional) and {}", state_columns(n).join(","));
        let mut slots = Vec::new();
        let mut names = Vec::new();
        for (column, name) in fields(header) {
            let name = name.trim();
            let slot = slot_of(name, n).ok_or_else(|| {
                RowError::new(line, column, format!("unknown column `{name}` for a {n}-joint arm")).hint(expected())
            })?;
            if slots.contains(&slot) {
                return Err(RowError::new(line, column, format!("column `{name}` appears twice")).hint(expected()));
            }
            slots.push(slot);
            names.push(name.to_string());
        }
        let missing = state_columns(n).into_iter().find(|c| !names.contains(c));
        if let Some(name) = missing {
            return Err(RowError::new(line, 1, format!("the header has no column `{name}`")).hint(expected()));
        }
        Ok(CsvLayout { slots, names, n })
    }

    /// Whether the rows carry a time column.
    pub fn has_time(&self) -> bool {
        self.slots.contains(&Slot::Time)
    }

    /// The common case of [`CsvLayout::row`], at the start of `text`: plain numbers (spaces,
    /// tabs and `\r` around them) separated by commas, the line ending in `\n` or the text.
    /// Fills `state`; gives the time and the bytes read (with the `\n`), or `None` when the
    /// line is anything else, for [`CsvLayout::row`] to read or refuse.
    pub fn read_plain(&self, text: &[u8], state: &mut JointState<f64>) -> Option<(Option<f64>, usize)> {
        let last = self.slots.len().checked_sub(1)?;
        let mut at = 0;
        let mut t = None;
        for (k, slot) in self.slots.iter().enumerate() {
            at += blanks(&text[at..]);
            let (value, used) = fast_float2::parse_partial::<f64, _>(&text[at..]).ok()?;
            if !value.is_finite() {
                return None;
            }
            at += used;
            at += blanks(&text[at..]);
            match (text.get(at), k == last) {
                (Some(b','), false) | (Some(b'\n'), true) => at += 1,
                (None, true) => {}
                _ => return None,
            }
            match *slot {
                Slot::Time => t = Some(value),
                Slot::Q(i) => state.q[i] = value,
                Slot::Qd(i) => state.qd[i] = value,
                Slot::Qdd(i) => state.qdd[i] = value,
            }
        }
        Some((t, at))
    }

    /// One data line.
    ///
    /// # Errors
    /// Too few or too many fields, or a field that is not a finite number.
    pub fn row(&self, text: &str, line: usize) -> Result<InputRow, RowError> {
        let mut state = JointState::zeros(self.n);
        let mut t = None;
        let mut count = 0;
        // The fast path splits and parses; columns are counted only for an error's message.
        let column = |k: usize| fields(text).nth(k).map_or(text.chars().count() + 1, |(c, _)| c);
        for (k, field) in text.split(',').enumerate() {
            let Some(slot) = self.slots.get(k) else {
                let message = format!("{} fields, but the header names {}", text.split(',').count(), self.slots.len());
                return Err(RowError::new(line, column(k), message));
            };
            let value = match field.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => number(field, line, column(k), &self.names[k])?,
            };
            match *slot {
                Slot::Time => t = Some(value),
                Slot::Q(i) => state.q[i] = value,
                Slot::Qd(i) => state.qd[i] = value,
                Slot::Qdd(i) => state.qdd[i] = value,
            }
            count += 1;
        }
        if count < self.slots.len() {
            let message = format!(
                "{count} fields, but the header names {} (`{}` is missing)",
                self.slots.len(),
                self.names[count]
            );
            return Err(RowError::new(line, text.chars().count() + 1, message));
        }
        Ok(InputRow { t, state })
    }
}

/// How many spaces, tabs and `\r` `text` starts with (whitespace a field's `trim` drops).
fn blanks(text: &[u8]) -> usize {
    text.iter().take_while(|b| matches!(b, b' ' | b'\t' | b'\r')).count()
}

/// The comma-separated fields of a line with their 1-based character columns.
pub fn fields(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let mut column = 1;
    text.split(',').map(move |field| {
        let at = column + field.chars().take_while(|c| c.is_whitespace()).count();
        column += field.chars().count() + 1;
        (at, field)
    })
}

/// A field as a finite number.
///
/// # Errors
/// Not a number, or NaN or infinite.
pub fn number(field: &str, line: usize, column: usize, name: &str) -> Result<f64, RowError> {
    let text = field.trim();
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(RowError::new(line, column, format!("`{name}` is `{text}`, not a finite number"))
            .hint("NaN and infinities are refused: they would poison every τ after them")),
        Err(_) => Err(RowError::new(line, column, format!("`{name}` is `{text}`, not a number"))
            .hint("write numbers like 0.5, -1e-3")),
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct JsonRow {
    t: Option<f64>,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

/// serde_json's message without its own ` at line 1 column 7` (the row error says where).
pub fn without_place(message: &str) -> &str {
    message.rfind(" at line ").map_or(message, |k| &message[..k])
}

/// One JSON line of an n-joint arm.
///
/// # Errors
/// Malformed JSON, a missing or unknown field, a list of the wrong length.
pub fn json_row(text: &str, line: usize, n: usize) -> Result<InputRow, RowError> {
    let row: JsonRow = serde_json::from_str(text).map_err(|e| {
        RowError::new(line, e.column().max(1), without_place(&e.to_string()))
            .hint(r#"each line is an object like {"t": 0, "q": [..], "qd": [..], "qdd": [..]}"#)
    })?;
    for (name, values) in [("q", &row.q), ("qd", &row.qd), ("qdd", &row.qdd)] {
        if values.len() != n {
            let column = text.find(&format!("\"{name}\"")).map_or(1, |k| text[..k].chars().count() + 1);
            return Err(RowError::new(
                line,
                column,
                format!("`{name}` has {} values, the arm has {n} joints", values.len()),
            ));
        }
    }
    Ok(InputRow { t: row.t, state: JointState { q: row.q, qd: row.qd, qdd: row.qdd } })
}
