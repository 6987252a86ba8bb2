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

use nelab::dynamics::JointKind;
use nelab::i18n::Lang;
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
                    problems.push(format!(
                        "place is {}:{}, expected {}:{}",
                        place.line, place.column, self.line, self.column
                    ));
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
        if let Some(hint) = &self.hint
            && !error.hint.as_ref().is_some_and(|h| h[1].contains(hint.as_str()))
        {
            problems.push(format!("the hint should contain {hint:?}"));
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
    assert!(files.len() >= 45, "only {} invalid fixtures", files.len());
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

/// Loads `tests/fixtures/valid/<name>`, failing with the error's full text.
fn valid(name: &str) -> RobotModel {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/valid").join(name);
    let source = std::fs::read_to_string(&path).expect("readable fixture");
    load(name.trim_end_matches(".toml"), &display_name(&path), &source).unwrap_or_else(|e| panic!("{e}"))
}

/// Float data with 17 significant digits, subnormal or huge, reads back as the float written
/// (Rust's own reading of each literal is the independent side).
#[test]
fn float_data_reads_back_as_written() {
    let model = valid("float_data_of_17_digits.toml");
    assert_eq!(model.parameter("l1"), Some(1.2345678901234567e-30));
    let robot = model.numeric();
    let link = &robot.links[0];
    assert_eq!((*link.a(), *link.mass()), (1.2345678901234567e-30, 1.4761890547323838));
    let inertia = [link.inertia()[(0, 0)], link.inertia()[(1, 1)], link.inertia()[(2, 2)]];
    assert_eq!(inertia, [3.1e-23, 4.2996342683971547e-23, 5e-23]);
    assert_eq!(robot.tip.force.as_slice(), [f64::MAX, 5e-324, 0.0]);
    assert_eq!(robot.gravity[1], -9.80665);
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + b.abs())
}

#[test]
fn every_valid_fixture_loads() {
    let files = fixtures("valid");
    assert!(files.len() >= 3);
    for path in files {
        let source = std::fs::read_to_string(&path).expect("readable fixture");
        if let Err(e) = load("valid", &display_name(&path), &source) {
            panic!("{e}");
        }
    }
}

#[test]
fn comments_expressions_products_of_inertia_and_a_prismatic_first_joint() {
    let model = valid("comments_everywhere.toml");
    assert_eq!((model.dof(), model.joints().as_str()), (2, "PR"));
    assert_eq!(model.summary, nelab::i18n::Texts::same("indented keys are fine in TOML"));
    let names: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["g", "L", "m", "h"], "the file's order");
    assert_eq!(model.parameter("L"), Some(1.5));
    assert!(close(model.parameter("h").unwrap(), 0.5f64.sqrt()));
    let robot = model.numeric();
    assert_eq!(robot.gravity.as_slice(), [0.0, 0.0, -9.81]);
    assert!(close(*robot.links[1].a(), 1.0), "a = 2*L/3");
    assert!(close(*robot.links[1].mass(), 1.0), "mass = m h^2");
    assert!(close(*robot.links[0].theta(), -std::f64::consts::FRAC_PI_2));
    let inertia = robot.links[1].inertia();
    assert_eq!([inertia[(0, 1)], inertia[(1, 0)], inertia[(0, 2)], inertia[(1, 2)]], [-0.05, -0.05, 0.01, -0.02]);
    assert_eq!(model.links[0].qlim, Some((0.0, 1.5)), "a range over a parameter");
    let state = model.default_state();
    assert!(close(state.q[1], std::f64::consts::FRAC_PI_3));
    assert!(model.warnings().iter().all(|w| !w.message[1].contains("triangle")), "{:?}", model.warnings());
}

#[test]
fn a_huge_line_or_key_is_quoted_around_the_error_not_whole() {
    let header = "name = \"x\"\nconvention = \"standard\"\n[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = 1\nalpha = 0\nmass = 1\n";
    let long_state = format!("{header}[state]\nq = [{}true]\n", "0, ".repeat(100_000));
    let long_key = format!("{header}{} = 1\n", "b".repeat(500_000));
    for (source, column, under) in [(long_state, 300_006, 't'), (long_key, 1, 'b')] {
        let error = load("long", "long.toml", &source).expect_err("broken");
        let shown = error.to_string();
        assert!(shown.len() < 1_000, "{} bytes of error", shown.len());
        let place = error.place.as_ref().expect("a place");
        assert_eq!(place.column, column, "{shown}");
        // The caret stands under the character the column names, in the quoted window.
        let lines: Vec<&str> = shown.lines().collect();
        let caret = lines[3].chars().count() - 1;
        assert_eq!(lines[2].chars().nth(caret), Some(under), "{shown}");
    }
}

#[test]
fn a_broken_triangle_inequality_loads_with_a_warning_that_names_the_link() {
    let model = valid("triangle_warning.toml");
    assert_eq!(model.dof(), 1);
    let warnings: Vec<String> = model.warnings().iter().map(ToString::to_string).collect();
    let triangle: Vec<&String> = warnings.iter().filter(|w| w.contains("triangle inequality")).collect();
    assert_eq!(triangle.len(), 1, "{warnings:?}");
    assert!(triangle[0].starts_with("link 1: principal moments 0.1000, 0.2000, 1.0000"), "{}", triangle[0]);
    assert!(triangle[0].contains("1.0000 > 0.1000 + 0.2000"), "{}", triangle[0]);
}

#[test]
fn literal_strings_dotted_keys_and_a_tip_load() {
    let model = valid("literal_strings_and_tip.toml");
    assert_eq!((model.dof(), model.joints().as_str()), (2, "RR"));
    assert!(model.parameters.is_empty());
    let robot = model.numeric();
    assert_eq!(robot.tip.force.as_slice(), [1.0, -2.0, 0.75]);
    assert_eq!(robot.tip.moment.as_slice(), [0.0, 0.0, 0.125]);
    assert_eq!(robot.tip.position.as_slice(), [0.1, 0.0, 0.0]);
    assert_eq!(robot.links[0].inertia()[(2, 2)], 0.005, "dotted keys inertia.zz = …");
    let (lo, hi) = model.links[0].qlim.expect("a range");
    assert!(close(lo, -std::f64::consts::PI) && close(hi, std::f64::consts::PI));
    let warnings: Vec<String> = model.warnings().iter().map(ToString::to_string).collect();
    assert!(warnings.iter().any(|w| w.contains("gravity is zero")), "{warnings:?}");
}

// ---------------------------------------------------------------------------------------
// No input panics.

/// Checks what any load must satisfy: no panic (the caller gets here), a place that lies
/// within the file, a message that displays; a model that loads can be used.
fn loads_or_errors_within(source: &str) -> Result<(), TestCaseError> {
    match load("fuzz", "fuzz.toml", source) {
        Ok(model) => {
            let _ = (model.numeric(), model.default_state(), model.warnings(), model.joints());
        }
        Err(error) => {
            let shown = error.to_string();
            prop_assert!(shown.contains(&error.message(Lang::En)));
            prop_assert!(error.text(Lang::Pt).contains(&error.message(Lang::Pt)));
            if let Some(place) = &error.place {
                let lines = source.matches('\n').count() + 1;
                prop_assert!((1..=lines).contains(&place.line), "line {} of {lines}: {shown}", place.line);
                let text = source.split('\n').nth(place.line - 1).unwrap_or("").trim_end_matches('\r');
                prop_assert_eq!(&place.text, text);
                prop_assert!(place.column >= 1 && place.column <= text.chars().count() + 1, "{}", shown);
            }
        }
    }
    Ok(())
}

/// One edit of a text: delete, duplicate or replace a range of characters or of lines.
#[derive(Clone, Debug)]
enum Edit {
    DeleteChars(usize, usize),
    DuplicateChars(usize, usize),
    ReplaceChars(usize, usize, &'static str),
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLines(usize, usize),
}

/// Snippets that matter to TOML and to the loader.
const SNIPPETS: &[&str] = &[
    "",
    "\"",
    "'",
    "[",
    "]",
    "[[links]]\n",
    "{",
    "}",
    "=",
    ",",
    "#",
    "\n",
    "\t",
    "\r\n",
    "0",
    "-1",
    "1e999",
    "nan",
    "\"pi/0\"",
    "\"q1\"",
    "\"2^99\"",
    "true",
    "é",
    "θ̇₁",
    "mass = -1\n",
    "xy = 5",
    "[state]\nq = [1]\n",
    "inf",
    "\"\"\"",
    "\\u00e9",
    "links = []\n",
];

fn edit() -> impl Strategy<Value = Edit> {
    let at = 0..4000usize;
    let len = 0..40usize;
    prop_oneof![
        (at.clone(), len.clone()).prop_map(|(a, n)| Edit::DeleteChars(a, n)),
        (at.clone(), len.clone()).prop_map(|(a, n)| Edit::DuplicateChars(a, n)),
        (at.clone(), len, prop::sample::select(SNIPPETS)).prop_map(|(a, n, s)| Edit::ReplaceChars(a, n, s)),
        at.clone().prop_map(Edit::DeleteLine),
        at.clone().prop_map(Edit::DuplicateLine),
        (at.clone(), at).prop_map(|(a, b)| Edit::SwapLines(a, b)),
    ]
}

/// Applies `edit` to `text`; positions wrap around, so every edit lands somewhere.
fn apply(text: &str, edit: &Edit) -> String {
    let chars: Vec<char> = text.chars().collect();
    let range = |a: usize, n: usize| {
        let start = a % (chars.len() + 1);
        (start, (start + n).min(chars.len()))
    };
    let joined = |parts: &[&[char]]| parts.iter().flat_map(|p| p.iter()).collect::<String>();
    let mut lines: Vec<&str> = text.split_inclusive('\n').collect();
    let line = |a: usize| a % lines.len().max(1);
    match *edit {
        Edit::DeleteChars(a, n) => {
            let (s, e) = range(a, n);
            joined(&[&chars[..s], &chars[e..]])
        }
        Edit::DuplicateChars(a, n) => {
            let (s, e) = range(a, n);
            joined(&[&chars[..e], &chars[s..]])
        }
        Edit::ReplaceChars(a, n, snippet) => {
            let (s, e) = range(a, n);
            let snippet: Vec<char> = snippet.chars().collect();
            joined(&[&chars[..s], &snippet, &chars[e..]])
        }
        _ if lines.is_empty() => String::new(),
        Edit::DeleteLine(a) => {
            lines.remove(line(a));
            lines.concat()
        }
        Edit::DuplicateLine(a) => {
            let k = line(a);
            lines.insert(k, lines[k]);
            lines.concat()
        }
        Edit::SwapLines(a, b) => {
            let (a, b) = (line(a), line(b));
            lines.swap(a, b);
            lines.concat()
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn any_text_loads_or_errors_without_panicking(source in any::<String>()) {
        loads_or_errors_within(&source)?;
    }

    #[test]
    fn toml_like_text_loads_or_errors_without_panicking(
        source in "([a-z\\[\\]{}=,.\"' #0-9+*/^()-]{0,30}\n){0,12}"
    ) {
        loads_or_errors_within(&source)?;
    }

    #[test]
    fn mutated_bundled_robots_load_or_error_within_the_file(
        robot in 0..BUNDLED.len(),
        edits in prop::collection::vec(edit(), 1..4),
    ) {
        let text = edits.iter().fold(BUNDLED[robot].1.to_string(), |text, e| apply(&text, e));
        loads_or_errors_within(&text)?;
    }

    #[test]
    fn any_expression_parses_or_points_within_the_input(
        input in prop_oneof![any::<String>(), "[0-9a-z+*/^() .eθ̇₁−·-]{0,40}"]
    ) {
        let ctx = ParseContext {
            parameters: vec!["l1".into(), "m2".into(), "g".into()],
            joints: vec![JointKind::Revolute, JointKind::Prismatic],
        };
        if let Err(e) = parse(&input, &ctx) {
            prop_assert!(e.at <= input.chars().count(), "at {} in {:?}", e.at, input);
            let _ = e.to_string();
        }
    }
}
