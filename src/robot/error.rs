//! Errors and warnings about a robot file, each with its place: file, line, column, key.

use crate::i18n::Lang;
use std::fmt;

/// Where in a file something is: 1-based line and column (in characters).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    /// The file's name as given (or a bundled robot's id).
    pub file: String,
    /// The line, from 1.
    pub line: usize,
    /// The column (character), from 1.
    pub column: usize,
    /// The text of that line, for the caret display.
    pub text: String,
}

impl Place {
    /// The place of byte `offset` in `source`.
    pub fn of(file: &str, source: &str, offset: usize) -> Place {
        let offset = offset.min(source.len());
        let before = &source[..source.floor_char_boundary(offset)];
        let line_start = before.rfind('\n').map_or(0, |k| k + 1);
        let line_end = source[line_start..].find('\n').map_or(source.len(), |k| line_start + k);
        let text = source[line_start..line_end].trim_end_matches('\r').to_string();
        // A place in a line's `\r\n` is its end.
        let column = before[line_start..].chars().count().min(text.chars().count()) + 1;
        Place { file: file.to_string(), line: before.matches('\n').count() + 1, column, text }
    }

    /// The line as quoted under a message, and the caret line below it. A line longer than
    /// [`QUOTED`] characters is quoted as `…` + the characters around the column + `…`.
    fn quoted(&self) -> (String, String) {
        let n = self.text.chars().count();
        let (text, column) = if n <= QUOTED {
            (self.text.clone(), self.column)
        } else {
            let start = self.column.saturating_sub(QUOTED / 2 + 1).min(n - QUOTED);
            let body: String = self.text.chars().skip(start).take(QUOTED).collect();
            let (lead, tail) = (if start > 0 { "…" } else { "" }, if start + QUOTED < n { "…" } else { "" });
            (format!("{lead}{body}{tail}"), self.column - start + usize::from(start > 0))
        };
        // Tabs where the line has tabs, so that the caret lines up however they expand.
        let mut chars = text.chars();
        let indent: String = (1..column).map(|_| if chars.next() == Some('\t') { '\t' } else { ' ' }).collect();
        (text, format!("{indent}^"))
    }
}

/// At most this many characters of a line are quoted under an error.
const QUOTED: usize = 100;

/// A robot file that cannot be used, and why, in both languages (`[pt, en]`, from
/// [`crate::i18n::FileMsg`]): `Display` is the English of the command line, [`RobotError::text`] the
/// stepper's language.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotError {
    /// `None` for errors about the whole file (it could not be read).
    pub place: Option<Place>,
    /// The key the error is about, as a path: `links[2].mass`.
    pub key: String,
    /// What is wrong, `[pt, en]`.
    pub message: [String; 2],
    /// What would be right, `[pt, en]`.
    pub hint: Option<[String; 2]>,
}

impl std::error::Error for RobotError {}

impl RobotError {
    /// An error at `place`, on `key`, with no hint yet.
    pub fn new(place: Place, key: impl Into<String>, message: impl Into<[String; 2]>) -> Self {
        RobotError { place: Some(place), key: key.into(), message: message.into(), hint: None }
    }

    /// An error about the whole file (no place in it).
    pub fn whole(key: impl Into<String>, message: impl Into<[String; 2]>) -> Self {
        RobotError { place: None, key: key.into(), message: message.into(), hint: None }
    }

    /// The same error with a hint.
    pub fn hint(mut self, hint: impl Into<[String; 2]>) -> Self {
        self.hint = Some(hint.into());
        self
    }

    /// The message alone, in `lang`.
    pub fn message(&self, lang: Lang) -> String {
        lang.pick(&self.message)
    }

    /// `robots/x.toml:12:5: links[2].mass: message`, the line with a caret, then the hint, in `lang`.
    pub fn text(&self, lang: Lang) -> String {
        let pick = |pair: &[String; 2]| lang.pick(pair);
        let key = if self.key.is_empty() { String::new() } else { format!("{}: ", self.key) };
        let mut out = match &self.place {
            Some(p) => {
                let gutter = " ".repeat(p.line.to_string().len());
                let (text, caret) = p.quoted();
                let message = pick(&self.message);
                format!(
                    "{}:{}:{}: {key}{message}\n{gutter} |\n{} | {text}\n{gutter} | {caret}",
                    p.file, p.line, p.column, p.line
                )
            }
            None => format!("{key}{}", pick(&self.message)),
        };
        if let Some(hint) = &self.hint {
            let word = crate::i18n::CliMsg::Hint.text(lang);
            out.push_str(&format!("\n  {word}: {}", pick(hint)));
        }
        out
    }
}

/// The error in the language the command line chose ([`Lang::detect`]).
impl fmt::Display for RobotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(Lang::detect(None)))
    }
}

/// Two texts joined pair by pair: `[a_pt + sep + b_pt, a_en + sep + b_en]`.
pub fn joined(a: &[String; 2], sep: &str, b: &[String; 2]) -> [String; 2] {
    [format!("{}{sep}{}", a[0], b[0]), format!("{}{sep}{}", a[1], b[1])]
}

/// Something suspicious that does not stop the robot from loading.
#[derive(Clone, Debug, PartialEq)]
pub struct Warning {
    /// The link it is about (1-based), if any.
    pub link: Option<usize>,
    /// What looks wrong, and why it may still be meant, `[pt, en]` (from [`crate::i18n::FileMsg`]).
    pub message: [String; 2],
}

impl Warning {
    /// `link 2: message`, in `lang`.
    pub fn text(&self, lang: Lang) -> String {
        let message = lang.pick(&self.message);
        match self.link {
            Some(link) => crate::i18n::FileMsg::OnLink { link, message: &message }.text(lang),
            None => message,
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(Lang::En))
    }
}
