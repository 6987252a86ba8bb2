//! The invariants of ARCHITECTURE.md that a reader can check in the source, checked here so
//! they hold by test rather than by discipline (rust-analyzer's `xtask/src/tidy.rs` is the
//! model): the engine never imports a user interface, `dynamics` knows no `Expr`, lints are
//! silenced only with a reason, and the codemap names what exists.

use std::fs;
use std::path::{Path, PathBuf};

/// The library's engine: everything but the command line (`cli`) and the stepper (`tui`).
const ENGINE: [&str; 14] = [
    "batch",
    "derive",
    "dynamics",
    "i18n.rs",
    "lib.rs",
    "plot.rs",
    "report",
    "robot",
    "scripts.rs",
    "suggest.rs",
    "symbolic",
    "teach",
    "words.rs",
    "workbench.rs",
];

/// The user-interface crates the engine must not name.
const UI_CRATES: [&str; 3] = ["clap", "ratatui", "crossterm"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.rs` file under `path` (or `path` itself), sorted.
fn rust_files(path: &Path) -> Vec<PathBuf> {
    if path.is_file() {
        return vec![path.to_path_buf()];
    }
    let Ok(entries) = fs::read_dir(path) else { return Vec::new() };
    let mut files: Vec<PathBuf> = entries
        .flatten()
        .flat_map(|e| {
            let p = e.path();
            if p.is_dir() {
                rust_files(&p)
            } else if p.extension().is_some_and(|x| x == "rs") {
                vec![p]
            } else {
                Vec::new()
            }
        })
        .collect();
    files.sort();
    files
}

/// The code of a file without its comments (`//` to the end of the line), so that a doc
/// comment may name what the code must not use.
fn code_lines(file: &Path) -> Vec<(usize, String)> {
    let text = fs::read_to_string(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
    text.lines().enumerate().map(|(k, line)| (k + 1, line.split("//").next().unwrap_or("").to_string())).collect()
}

/// Does `line` use `name` as a path segment (`name::`, `use name`, `name as`)?
fn names_crate(line: &str, name: &str) -> bool {
    let mut rest = line;
    while let Some(at) = rest.find(name) {
        let before = rest[..at].chars().next_back();
        let after = &rest[at + name.len()..];
        let starts_word = before.is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        if starts_word && (after.starts_with("::") || after.starts_with(';') || after.starts_with(" as ")) {
            return true;
        }
        rest = after;
    }
    false
}

/// Does `line` name the identifier `word` (not as a part of a longer one)?
fn names_word(line: &str, word: &str) -> bool {
    line.match_indices(word).any(|(at, _)| {
        let before = line[..at].chars().next_back();
        let after = line[at + word.len()..].chars().next();
        let boundary = |c: Option<char>| c.is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        boundary(before) && boundary(after)
    })
}

fn engine_files() -> Vec<PathBuf> {
    let files: Vec<PathBuf> = ENGINE.iter().flat_map(|m| rust_files(&root().join("src").join(m))).collect();
    assert!(files.len() > 40, "the engine's files were found ({} of them)", files.len());
    files
}

#[test]
fn the_engine_never_imports_a_user_interface() {
    let found = offending_lines(&engine_files(), |line| UI_CRATES.iter().any(|name| names_crate(line, name)));
    assert!(found.is_empty(), "the engine must not import clap, ratatui or crossterm:\n{}", found.join("\n"));
}

/// `file:line` of every code line of `files` that `offends`.
fn offending_lines(files: &[PathBuf], offends: impl Fn(&str) -> bool) -> Vec<String> {
    files
        .iter()
        .flat_map(|file| {
            code_lines(file)
                .into_iter()
                .filter(|(_, line)| offends(line))
                .map(move |(k, _)| format!("{}:{k}", file.display()))
        })
        .collect()
}

#[test]
fn the_stepper_never_imports_the_command_line() {
    let files = rust_files(&root().join("src/tui"));
    assert!(files.len() >= 10, "src/tui was found");
    let found = offending_lines(&files, |line| line.contains("crate::cli") || line.contains("super::cli"));
    assert!(found.is_empty(), "tui takes workbench::Inputs, never the command line's types:\n{}", found.join("\n"));
}

#[test]
fn dynamics_never_names_expr() {
    let files = rust_files(&root().join("src/dynamics"));
    assert!(files.len() >= 8, "src/dynamics was found");
    let found = offending_lines(&files, |line| names_word(line, "Expr") || names_crate(line, "symbolic"));
    assert!(found.is_empty(), "dynamics is generic over the scalar and knows no Expr:\n{}", found.join("\n"));
}

/// Lints are silenced with `#[expect(lint, reason = "…")]`, which also fails when the lint
/// no longer fires; `#[allow]` only where an expectation cannot hold (a module shared by test
/// crates that use different parts of it), and then with its reason too. Generated code
/// (`benches/generated/`) is nelab's output, not its source.
#[test]
fn lints_are_silenced_only_with_a_reason() {
    let (mut found, mut read) = (Vec::new(), 0);
    for dir in ["src", "tests", "benches", "examples"] {
        for file in rust_files(&root().join(dir)).into_iter().filter(|f| !f.to_string_lossy().contains("/generated/")) {
            read += 1;
            let lines = code_lines(&file);
            for (k, (line_no, line)) in lines.iter().enumerate() {
                let attribute = line.trim_start();
                let silences =
                    ["#[allow(", "#![allow(", "#[expect(", "#![expect("].iter().any(|a| attribute.starts_with(a));
                // The whole attribute, which rustfmt may break over lines: up to the line with `)]`.
                let end = lines[k..].iter().position(|(_, l)| l.contains(")]")).map_or(lines.len(), |e| k + e + 1);
                let whole: String = lines[k..end].iter().map(|(_, l)| l.as_str()).collect();
                // Generated code is written as text: `writeln!(out, "#[allow(…)]")` is not an attribute.
                if silences && !whole.contains("reason = ") {
                    found.push(format!("{}:{line_no}: {}", file.display(), attribute.trim_end()));
                }
            }
        }
    }
    assert!(read > 100, "the sources were found ({read} files)");
    assert!(found.is_empty(), "silence a lint with #[expect(lint, reason = \"…\")]:\n{}", found.join("\n"));
}

/// The paths ARCHITECTURE.md's codemap names, such as `src/robot/load.rs` or `src/tui/`.
fn codemap_paths(text: &str) -> Vec<String> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .filter(|s| {
            ["src/", "tests/", "benches/", "examples/", "lessons/", "robots/", "fuzz/", "snapshots/"]
                .iter()
                .any(|top| s.starts_with(top))
        })
        .filter(|s| !s.contains(['*', '{', ' ', ':']))
        .map(str::to_string)
        .collect()
}

#[test]
fn the_codemap_names_what_exists_and_every_module() {
    let text = fs::read_to_string(root().join("ARCHITECTURE.md")).expect("ARCHITECTURE.md");
    let named = codemap_paths(&text);
    assert!(named.len() > 30, "the codemap's paths were found ({})", named.len());
    let missing: Vec<&String> = named.iter().filter(|p| !root().join(p).exists()).collect();
    assert!(missing.is_empty(), "ARCHITECTURE.md names paths that do not exist: {missing:?}");

    let mut unnamed = Vec::new();
    for entry in fs::read_dir(root().join("src")).expect("src").flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let path = if entry.path().is_dir() { format!("src/{name}/") } else { format!("src/{name}") };
        if !text.contains(path.trim_end_matches('/')) {
            unnamed.push(path);
        }
    }
    assert!(unnamed.is_empty(), "ARCHITECTURE.md's codemap does not name: {unnamed:?}");
}
