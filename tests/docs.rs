//! Every command the README and the guides quote runs: each `sh` code block of README.md,
//! README.pt-BR.md, docs/*.md and docs/pt/*.md is run in order, one empty folder per document
//! (with the repository's `examples/` copied in), with this build's `nelab` first on the PATH.
//! A `nelab …` line must end with exit 0, or with the status its comment states (`# exit 1: …`);
//! a line that opens the stepper must say it needs a terminal (exit 2: there is none here).
//! `cargo …` lines (the set-up) are not run; any other line must be one of the few shell
//! commands the guides use to make a file (`cat > … <<'EOF'`, `mkdir -p`, `python3 examples/…`).

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The documents a newcomer reads.
fn documents() -> Vec<PathBuf> {
    let mut docs = vec![root().join("README.md"), root().join("README.pt-BR.md")];
    for dir in ["docs", "docs/pt"] {
        let mut here: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
            .unwrap_or_else(|e| panic!("{dir}: {e}"))
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.extension().is_some_and(|x| x == "md"))
            .collect();
        here.sort();
        docs.extend(here);
    }
    docs
}

/// The lines of every fenced `sh` block, in order.
fn sh_lines(text: &str) -> Vec<String> {
    let mut lines = Vec::new();
    let mut inside = false;
    for line in text.lines() {
        let fence = line.trim_start().starts_with("```");
        if fence {
            inside = !inside && line.trim_start().trim_start_matches('`').trim() == "sh";
            continue;
        }
        if inside {
            lines.push(line.to_string());
        }
    }
    lines
}

/// A shell line's command and its comment: from the first ` #` outside single quotes.
fn split_comment(line: &str) -> (&str, &str) {
    let mut quoted = false;
    let mut previous = ' ';
    for (k, c) in line.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '#' if !quoted && previous.is_whitespace() => return (&line[..k], &line[k..]),
            _ => {}
        }
        previous = c;
    }
    (line, "")
}

/// The exit status a line's comment states (`# exit 1: …`), else 0.
fn expected_status(line: &str) -> i32 {
    let (_, comment) = split_comment(line);
    comment
        .split("exit ")
        .nth(1)
        .and_then(|rest| rest.chars().next())
        .and_then(|c| c.to_digit(10))
        .map_or(0, |d| i32::try_from(d).unwrap_or(0))
}

fn opens_the_stepper(line: &str) -> bool {
    let first = line.split_whitespace().nth(1).unwrap_or("");
    !common::SUBCOMMANDS.contains(&first) && !first.starts_with("--help") && !first.starts_with("--version")
}

/// The document's `sh` blocks as one script that stops at the first command whose status
/// is not the one expected, naming it; and how many `nelab` lines it checks.
fn script(doc: &Path, lines: &[String]) -> (String, usize) {
    let mut out = String::from("fail() { echo \"$1\" >&2; exit 99; }\n");
    let mut heredoc: Option<String> = None;
    let mut count = 0;
    for line in lines {
        if let Some(end) = &heredoc {
            out += line;
            out.push('\n');
            if line.trim() == end {
                heredoc = None;
            }
            continue;
        }
        let (command, _) = split_comment(line);
        let command = command.trim();
        if command.is_empty() || command.starts_with('#') || command.starts_with("cargo ") {
            continue;
        }
        let quoted = command.replace('\'', r"'\''");
        if command.starts_with("nelab ") {
            count += 1;
            if opens_the_stepper(command) {
                out += &format!(
                    "({command}) 2>stepper.err </dev/null; s=$?; [ $s -eq 2 ] && grep -q terminal stepper.err || fail 'exit '$s' (the stepper wants a terminal, exit 2): {quoted}'\n"
                );
            } else {
                let want = expected_status(line);
                out += &format!(
                    "({command}) >/dev/null 2>cmd.err </dev/null; s=$?; [ $s -eq {want} ] || {{ cat cmd.err >&2; fail 'exit '$s', not {want}: {quoted}'; }}\n"
                );
            }
            continue;
        }
        let known = ["cat > ", "mkdir -p ", "python3 examples/"];
        assert!(
            known.iter().any(|k| command.starts_with(k)),
            "{}: `{command}` is neither a nelab command nor one of the file-making commands this test runs",
            doc.display()
        );
        if let Some((_, end)) = command.split_once("<<") {
            heredoc = Some(end.trim().trim_matches('\'').to_string());
        }
        out += command;
        out += " || fail 'failed: ";
        out += &quoted;
        out += "'\n";
    }
    assert!(heredoc.is_none(), "{}: a here-document is not closed", doc.display());
    (out, count)
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read_dir").flatten() {
        let path = entry.path();
        if path.is_file() {
            std::fs::copy(&path, to.join(entry.file_name())).expect("copy");
        }
    }
}

#[test]
fn every_command_quoted_in_the_readme_and_guides_runs() {
    let python = common::tool("python3");
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_nelab"));
    let path = format!(
        "{}:{}",
        bin.parent().expect("the binary's folder").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut total = 0;
    for doc in documents() {
        let text = std::fs::read_to_string(&doc).unwrap_or_else(|e| panic!("{}: {e}", doc.display()));
        let (script, count) = script(&doc, &sh_lines(&text));
        if !python && script.contains("python3 ") {
            continue;
        }
        let name = doc.strip_prefix(root()).unwrap_or(&doc).display().to_string().replace('/', "_");
        let dir = std::env::temp_dir().join(format!("nelab-docs-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        copy_dir(&root().join("examples"), &dir.join("examples"));
        std::fs::write(dir.join("docs.sh"), &script).expect("write the script");
        let out = Command::new("sh")
            .arg("docs.sh")
            .current_dir(&dir)
            .env("PATH", &path)
            .env("HOME", &dir)
            .env("NO_COLOR", "1")
            .env_remove("PAGER")
            .output()
            .expect("sh runs");
        assert!(
            out.status.success(),
            "{}: a quoted command does not run as written (the script: {}):\n{}",
            doc.display(),
            dir.join("docs.sh").display(),
            String::from_utf8_lossy(&out.stderr)
        );
        let _ = std::fs::remove_dir_all(&dir);
        total += count;
    }
    assert!(total >= 60, "the README and the guides quote {total} nelab commands; expected at least 60");
}

/// The README is the short page: what nelab is, the two set-up commands exactly, how to
/// install, a quick start per reader, and links to every guide (which exist).
#[test]
fn the_readme_is_the_short_page_that_links_the_guides() {
    for (readme, max) in [("README.md", 90), ("README.pt-BR.md", 90)] {
        let text = std::fs::read_to_string(root().join(readme)).expect("readme");
        assert!(text.lines().count() <= max, "{readme}: a short page (at most {max} lines)");
        for line in
            ["cargo run --release ", "cargo test --release ", "cargo install --path .", "cargo run --release --"]
        {
            assert!(text.contains(line), "{readme}: says `{line}`");
        }
        let links: Vec<&str> = text.split("](").skip(1).filter_map(|s| s.split(')').next()).collect();
        for link in &links {
            assert!(root().join(link).exists(), "{readme}: the link {link} leads nowhere");
        }
    }
    let readme = std::fs::read_to_string(root().join("README.md")).expect("README.md");
    for guide in [
        "docs/lecturer.md",
        "docs/student.md",
        "docs/reference.md",
        "docs/pt/lecturer.md",
        "docs/pt/student.md",
        "README.pt-BR.md",
    ] {
        assert!(readme.contains(&format!("]({guide})")), "README.md links {guide}");
    }
}
