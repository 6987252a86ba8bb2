//! Robot files as users write them: broken ones must say where and what would be right,
//! unusual valid ones must load, and no input at all may panic.
//!
//! Each file in `tests/fixtures/invalid/` carries its expected message in its leading
//! comments:
//!
//! ```text
//! # expect: 7:1: links[1].mas: unknown key `mas`    ← the first line of the error, after `file:`
//! # hint: did you mean `mass`                        ← a fragment of the hint (optional)
//! # char: $                                          ← the character under the caret (optional)
//! ```

use nelab::robot::{BUNDLED, RobotError, RobotModel, load};
use nelab::symbolic::{ParseContext, parse};
use proptest::prelude::*;
use std::path::{Path, PathBuf};

/// What a broken fixture must report, read from its leading `# key: value` comments.
#[derive(Debug, Default)]
struct Expectation {
    /// `line:column: key: message…`, a prefix of the error's first line after `file:`.
    located: String,
    line: usize,
    column: usize,
    hint: Option<String>,
    /// The character the caret must point at.
    at_char: Option<char>,
}

impl Expectation {
    /// Reads the `# expect:`, `# hint:` and `# char:` comments at the top of `source`.
    fn of(source: &str) -> Result<Expectation, String> {
        let mut e = Expectation::default();
        for line in source.lines().take_while(|l| l.starts_with('#')) {
            let Some((key, value)) = line.trim_start_matches('#').split_once(':') else { continue };
            let value = value.trim().to_string();
            match key.trim() {
                "expect" => e.located = value,
                "hint" => e.hint = Some(value),
                "char" => e.at_char = value.chars().next(),
                _ => {}
            }
        }
        let mut parts = e.located.splitn(3, ':');
        let mut number = || parts.next().and_then(|p| p.trim().parse::<usize>().ok());
        match (number(), number()) {
            (Some(line), Some(column)) => (e.line, e.column) = (line, column),
            _ => return Err(format!("no `# expect: LINE:COLUMN: …` comment (found {:?})", e.located)),
        }
        Ok(e)
    }

    /// Everything wrong with `error` as the report of a file named `file` holding `source`.
    fn problems(&self, file: &str, source: &str, error: &RobotError) -> Vec<String> {
        let shown = error.to_string();
        let first = shown.lines().next().unwrap_or("");
        let mut problems = Vec::new();
        if !first.starts_with(&format!("{file}:{}", self.located)) {
            problems.push(format!("first line should start with `{file}:{}`", self.located));
        }
        match &error.place {
            None => problems.push("the error has no place".into()),
            Some(place) => {
                if (place.line, place.column) != (self.line, self.column) {
                    problems.push(format!("place is {}:{}, expected {}:{}", place.line, place.column, self.line, self.column));
                }
                if source.lines().nth(place.line - 1).map(|l| l.trim_end_matches('\r')) != Some(place.text.as_str()) {
                    problems.push(format!("the quoted line {:?} is not line {} of the file", place.text, place.line));
                }
                let caret = shown.lines().nth(3).unwrap_or("");
                let gutter = place.line.to_string().len() + 3;
                if caret.chars().count() != gutter + place.column || !caret.ends_with('^') {
                    problems.push(format!("the caret line {caret:?} does not point at column {}", place.column));
                }
            }
        }
        if let Some(want) = self.at_char {
            let found = source.lines().nth(self.line - 1).and_then(|l| l.chars().nth(self.column - 1));
            if found != Some(want) {
                problems.push(format!("the caret is on {found:?}, expected {want:?}"));
            }
        }
        if let Some(hint) = &self.hint {
            if !error.hint.as_deref().is_some_and(|h| h.contains(hint.as_str())) {
                problems.push(format!("the hint should contain {hint:?}"));
            }
        }
        problems
    }
}

fn fixtures(folder: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures").join(folder);
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    files
}

/// `tests/fixtures/<folder>/<name>`, the name used in messages.
fn display_name(path: &Path) -> String {
    path.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap_or(path).display().to_string()
}

#[test]
fn every_broken_file_says_where_and_what_would_be_right() {
    let files = fixtures("invalid");
    assert!(files.len() >= 25, "only {} invalid fixtures", files.len());
    let mut report = Vec::new();
    for path in &files {
        let file = display_name(path);
        let source = std::fs::read_to_string(path).expect("readable fixture");
        let expectation = match Expectation::of(&source) {
            Ok(e) => e,
            Err(e) => {
                report.push(format!("{file}: {e}"));
                continue;
            }
        };
        let stem = path.file_stem().unwrap_or_default().to_string_lossy();
        match load(&stem, &file, &source) {
            Ok(_) => report.push(format!("{file}: loaded, but it should fail with `{}`", expectation.located)),
            Err(error) => {
                let problems = expectation.problems(&file, &source, &error);
                if !problems.is_empty() {
                    report.push(format!("{file}:\n  - {}\n{error}", problems.join("\n  - ")));
                }
            }
        }
    }
    assert!(report.is_empty(), "{} of {} fixtures are wrong:\n\n{}", report.len(), files.len(), report.join("\n\n"));
}
