//! The command line as terminal users expect it: completion scripts for every shell that
//! offer the subcommands, the bundled robot ids and the lesson ids; manual pages that `man`
//! renders; and a mistyped subcommand answered with the one that was meant.

mod common;

use nelab::robot::BUNDLED;
use std::process::{Command, Output, Stdio};

fn nelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).stdin(Stdio::null()).output().expect("the binary runs")
}

fn stdout(args: &[&str]) -> String {
    let out = nelab(args);
    assert!(out.status.success(), "nelab {args:?} failed: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("text")
}

fn lesson_ids() -> Vec<String> {
    nelab::teach::lesson::lessons().expect("the bundled lessons load").into_iter().map(|l| l.id).collect()
}

#[test]
fn completion_scripts_offer_subcommands_robots_and_lessons_in_every_shell() {
    let lessons = lesson_ids();
    assert!(lessons.len() >= 10, "the lessons were found: {lessons:?}");
    for shell in ["bash", "zsh", "fish", "powershell", "elvish"] {
        let script = stdout(&["completions", shell]);
        for word in ["trace", "derive", "check", "tip-force", "format"] {
            assert!(script.contains(word), "{shell} completion lacks {word}");
        }
        for (id, _) in BUNDLED {
            assert!(script.contains(id), "{shell} completion lacks the robot id {id}");
        }
        for id in &lessons {
            assert!(script.contains(id.as_str()), "{shell} completion lacks the lesson id {id}");
        }
    }
}

/// Writes `text` to a scratch file named `name`; its path.
fn scratch(name: &str, text: &str) -> std::path::PathBuf {
    let file = std::env::temp_dir().join(format!("nelab-{}-{name}", std::process::id()));
    std::fs::write(&file, text).expect("written");
    file
}

#[test]
fn completion_scripts_are_valid_in_their_shells() {
    for (shell, check) in [("bash", "-n"), ("zsh", "-n"), ("fish", "--no-execute")] {
        let file = scratch(&format!("completion.{shell}"), &stdout(&["completions", shell]));
        if common::tool(shell) {
            let run = Command::new(shell).arg(check).arg(&file).output().expect("the shell runs");
            assert!(run.status.success(), "{shell} {check}: {}", String::from_utf8_lossy(&run.stderr));
        }
        let _ = std::fs::remove_file(&file);
    }
}

#[test]
fn fish_completes_robot_ids_and_lesson_ids() {
    let file = scratch("complete.fish", &stdout(&["completions", "fish"]));
    if common::tool("fish") {
        for (line, expected) in
            [("nelab trace pu", "puma560-mdh"), ("nelab lesson er", "errata"), ("nelab st", "stanford-rrp")]
        {
            let script = format!("source {}; complete -C '{line}'", file.display());
            let run = Command::new("fish").args(["-c", &script]).output().expect("fish runs");
            let offered = String::from_utf8_lossy(&run.stdout);
            assert!(offered.lines().any(|l| l.starts_with(expected)), "`{line}` offers:\n{offered}");
        }
    }
    let _ = std::fs::remove_file(&file);
}

#[test]
fn the_manual_pages_render_with_man() {
    if !common::tool("man") {
        return;
    }
    for (page, title, flag) in [(None, "nelab", "--tip-force"), (Some("trace"), "nelab-trace", "--format")] {
        let roff = stdout(&page.map_or(vec!["man"], |p| vec!["man", p]));
        let file = std::env::temp_dir().join(format!("nelab-{}-{}.1", page.unwrap_or("main"), std::process::id()));
        std::fs::write(&file, roff).expect("written");
        let shown = Command::new("man").arg("-l").arg(&file).env("MANWIDTH", "80").output().expect("man runs");
        let _ = std::fs::remove_file(&file);
        let text = String::from_utf8_lossy(&shown.stdout);
        assert!(shown.status.success(), "man -l failed: {}", String::from_utf8_lossy(&shown.stderr));
        assert!(text.contains("NAME") && text.contains(title) && text.contains(flag), "{title}(1):\n{text}");
    }
    let dir = std::env::temp_dir().join(format!("nelab-man-{}", std::process::id()));
    stdout(&["man", "--dir", dir.to_str().expect("utf-8 path")]);
    for page in ["nelab.1", "nelab-trace.1", "nelab-derive.1", "nelab-check.1"] {
        assert!(dir.join(page).is_file(), "{page} written");
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_mistyped_subcommand_is_named() {
    for (typed, meant) in [("trcae", "nelab trace"), ("robot", "nelab robots"), ("drive", "nelab derive")] {
        let out = nelab(&[typed, "planar2r"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{typed}: {err}");
        assert!(err.starts_with("error:") && err.contains(&format!("did you mean `{meant}`?")), "{typed}: {err}");
    }
    // A robot's typo still gets the robot's hint, not a subcommand's.
    let err = String::from_utf8_lossy(&nelab(&["planar2", "--q", "0,0"]).stderr).into_owned();
    assert!(err.contains("did you mean `planar2r`?") && !err.contains("nelab trace"), "{err}");
    assert!(!String::from_utf8_lossy(&nelab(&["man", "trcae"]).stderr).is_empty());
}

/// `nelab lesson ID` on a terminal: rendered (no `**`, `#`, code fences; headings underlined),
/// wrapped to the terminal's width, and paged through `$PAGER` when longer than the screen.
/// Piped, it is the lesson's Markdown as written.
#[test]
fn lessons_are_rendered_and_paged_on_a_terminal_and_plain_when_piped() {
    let piped = stdout(&["lesson", "forward", "--lang", "en"]);
    assert!(piped.starts_with("# Forward iterations") && piped.contains("**from the base to the gripper**"));
    if !common::tool("tmux") {
        return;
    }
    let socket = format!("nelab-lesson-{}", std::process::id());
    let tmux = |args: &[&str]| {
        Command::new("tmux").args(["-L", &socket, "-f", "/dev/null"]).args(args).output().expect("tmux runs")
    };
    let paged = std::env::temp_dir().join(format!("nelab-paged-{}.txt", std::process::id()));
    let _ = std::fs::remove_file(&paged);
    let command = format!(
        "env NO_COLOR=1 PAGER='cat > {}' {} lesson forward --lang en; tmux -L {socket} wait-for -S done",
        paged.display(),
        env!("CARGO_BIN_EXE_nelab")
    );
    tmux(&["new-session", "-d", "-s", "l", "-x", "72", "-y", "24", "sh"]);
    tmux(&["send-keys", "-t", "l", &command, "Enter"]);
    let waited = Command::new("timeout")
        .args(["10", "tmux", "-L", &socket, "-f", "/dev/null", "wait-for", "done"])
        .status()
        .expect("timeout runs");
    tmux(&["kill-server"]);
    assert!(waited.success(), "the lesson command ended");
    let shown = std::fs::read_to_string(&paged).expect("the pager received the lesson");
    let _ = std::fs::remove_file(&paged);
    assert!(shown.starts_with("Forward iterations\n══════════════════\n"), "{shown}");
    assert!(!shown.contains("**") && !shown.contains("```") && !shown.contains("\n#"), "{shown}");
    assert!(shown.contains("from the base to the"), "{shown}");
    let widest = shown.lines().filter(|l| !l.starts_with("    ")).map(nelab::cli::terminal_markdown::shown_width).max();
    assert!(widest.is_some_and(|w| w <= 72), "prose fits the 72-column terminal: {widest:?}");
}
