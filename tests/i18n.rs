//! The catalogues: the stepper's words for F, N, f and n as the notes use them, every command
//! and argument of the command line written by every catalogue, and the pseudo-locale
//! (`--lang xx`, every catalogue text as `⟦English⟧`) over every command and every stepper
//! screen: a word outside the brackets is one no catalogue wrote.

mod common;

use common::{data_words, stray_words};
use nelab::i18n::{CliMsg, Lang, LoadKind, Msg};
use std::process::Command;

// ---- F, N, f, n in the notes' meaning ------------------------------------------------------------

#[test]
fn the_stepper_says_f_n_and_the_resultants_as_the_notes_do() {
    let pt = |m: Msg| m.text(Lang::Pt);
    // (18), (19): the force and the moment the accelerations need, resultants on the link.
    assert_eq!(pt(Msg::Inertial { i: 2, k: 2 }), "força resultante sobre o elo 2 (Newton), no sistema {2}");
    assert_eq!(
        pt(Msg::EulerMoment { i: 2, k: 2 }),
        "momento resultante sobre o elo 2 em torno do seu centro de massa (Euler), no sistema {2}"
    );
    // §4.4: the hand's load; only a moment is taken about a point.
    assert_eq!(
        pt(Msg::HandLoad { load: LoadKind::Force, k: 3 }),
        "a força que a garra exerce no ambiente, no sistema {3}"
    );
    assert_eq!(
        pt(Msg::HandLoad { load: LoadKind::Moment, k: 3 }),
        "o momento que a garra exerce no ambiente, em torno da origem de {3}, no sistema {3}"
    );
    assert_eq!(
        pt(Msg::HandLoadCraig { load: LoadKind::Force, k: 3 }),
        "a força que a garra exerce no ambiente, em {3} (paralelo a {2}, na ponta)"
    );
    // (20), (21): what link i − 1 exerts on link i at joint i.
    assert_eq!(
        pt(Msg::JointLoad { load: LoadKind::Force, i: 2, k: 1 }),
        "a força que o elo 1 exerce no elo 2 na junta 2, no sistema {1}"
    );
    assert_eq!(
        pt(Msg::JointLoad { load: LoadKind::Moment, i: 2, k: 1 }),
        "o momento que o elo 1 exerce no elo 2 na junta 2, no sistema {1}"
    );
    assert_eq!(
        pt(Msg::BaseLoad { load: LoadKind::Force, k: 0 }),
        "a força que a base exerce no elo 1 na junta 1, no sistema {0}"
    );
    // One meaning each: no "inercial" (−F is the inertia force, N is no moment of inertia),
    // and no force about a point, in any family.
    let forces = [
        Msg::Inertial { i: 1, k: 1 },
        Msg::HandLoad { load: LoadKind::Force, k: 2 },
        Msg::HandLoadCraig { load: LoadKind::Force, k: 2 },
        Msg::BaseLoad { load: LoadKind::Force, k: 0 },
        Msg::JointLoad { load: LoadKind::Force, i: 2, k: 1 },
    ];
    for m in forces {
        let text = pt(m);
        assert!(!text.contains("em torno") && !text.contains("inercial"), "{text}");
    }
    assert!(!pt(Msg::EulerMoment { i: 1, k: 1 }).contains("inercial"));
}

// ---- the command line -----------------------------------------------------------------------------

#[test]
fn every_command_and_argument_has_its_words_in_every_catalogue() {
    let ids = nelab::cli::catalogue_ids();
    assert!(ids.len() > 80, "{} ids", ids.len());
    let mut missing = Vec::new();
    for (command, arg, _) in &ids {
        // Written by the catalogue for every command: help, version, and `help`'s own.
        if matches!(arg.as_deref(), Some("help" | "version")) || command == "help" {
            continue;
        }
        // A sentinel for the English: a catalogue that falls back to it lacks the id.
        let sentinel = "\u{0}";
        let message = match arg {
            None => CliMsg::About { command, english: sentinel },
            Some(arg) => CliMsg::Help { command, arg, english: sentinel },
        };
        if message.text(Lang::Pt) == sentinel {
            missing.push(format!("{command} {arg:?}"));
        }
    }
    assert!(missing.is_empty(), "no Portuguese for {missing:?}");
    // And the English is the doc comment: every id has one.
    let empty: Vec<_> = ids.iter().filter(|(_, _, english)| english.is_empty()).collect();
    assert!(empty.is_empty(), "no English help for {empty:?}");
}

fn nelab(args: &[&str]) -> (String, String, Option<i32>) {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(args)
        .env_remove("LC_ALL")
        .env_remove("LC_MESSAGES")
        .env("LANG", "C")
        .output()
        .expect("the binary runs");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        out.status.code(),
    )
}

#[test]
fn the_parser_speaks_portuguese_and_keeps_error_first() {
    let (_, err, code) = nelab(&["trace", "planar2r", "--formt", "json", "--lang", "pt"]);
    assert_eq!(code, Some(2));
    assert!(err.starts_with("error: argumento inesperado `--formt`\n  dica: quis dizer `--format`?"), "{err}");
    assert!(err.contains("Uso: nelab trace [OPÇÕES] <ROBÔ>"), "{err}");
    let (_, err, _) = nelab(&["--lang", "pt", "trace", "planar2r", "--format", "xml"]);
    assert!(err.starts_with("error: valor inválido `xml` para `--format <FORMATO>`"), "{err}");
    assert!(err.contains("dica: valores possíveis: table, json, markdown, latex"), "{err}");
    let (_, err, _) = nelab(&["trace", "planar2r", "--lang=pt", "--q"]);
    assert!(err.starts_with("error: `--q <LISTA>` precisa de um valor"), "{err}");
    let (out, _, code) = nelab(&["--lang", "pt", "trace", "--help"]);
    assert_eq!(code, Some(0));
    for heading in ["Uso: nelab trace", "Argumentos:", "Opções:", "cada grandeza de cada iteração, em números"] {
        assert!(out.contains(heading), "{heading} in {out}");
    }
    let (out, _, _) = nelab(&["--help", "--lang", "pt"]);
    assert!(out.contains("Comandos:") && out.contains("robots       lista os robôs incluídos"), "{out}");
    // English as before, from the locale.
    let (_, err, _) = nelab(&["trace", "planar2r", "--formt", "json"]);
    assert!(err.starts_with("error: unexpected argument `--formt`\n  hint: did you mean `--format`?"), "{err}");
}

// ---- the pseudo-locale -----------------------------------------------------------------------------

/// Commands whose texts are not all in the catalogue yet (check, verify and `derive ROBOT` are:
/// they run below). What English remains, precisely:
/// - `exercise`: the robot file it writes (`--format toml`, the default) has English literals
///   of `teach::exercise`: the comment `save as exercise.toml, then …`, `name = "Exercise N
///   (RR)"`, `summary = "A RR arm generated by …"`, `source = "nelab exercise generator, …"`.
/// - `trace --format latex|markdown` (and `exercise --format latex|markdown`): the words are
///   `DocMsg`'s, but this test has no filter yet for LaTeX commands (`\begin`), math (`$…$`,
///   `f_{tip}`), TikZ options (`below right`, `line cap`) and the LaTeX source's comments
///   (`% the origins of frames …`, English), and `\usepackage[english]{babel}` is written for
///   the pseudo-locale.
/// - `derive` beyond `derive ROBOT` (not run here): its errors and hints (`--digits rounds the
///   numbers people read …`, `the closed form of … is undefined …`, `--form trace shows the
///   steps …`), `--form mvg`'s notes on Christoffel symbols, the code headers (`every step of
///   the recursion`, `closed forms`) are still literals in `src/cli/derive.rs`.
const PENDING: [&str; 3] = ["exercise", "trace --format latex", "trace --format markdown"];

/// The lessons' titles and ids, as `nelab lesson` lists them (content of `lessons/`, not of a catalogue).
fn lesson_titles() -> Vec<String> {
    let mut out: Vec<String> = nelab::teach::lesson::lessons()
        .expect("the lessons load")
        .iter()
        .flat_map(|l| [l.title.clone(), l.id.clone(), l.section.clone()])
        .collect();
    out.sort_by_key(|s| std::cmp::Reverse(s.len()));
    out
}

#[test]
fn every_command_in_the_pseudo_locale_shows_only_catalogue_text() {
    let dir = std::env::temp_dir().join(format!("nelab-i18n-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let svg = dir.join("tau.svg");
    let svg = svg.to_str().expect("a UTF-8 path");
    let rows = dir.join("rows.csv");
    std::fs::write(&rows, "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0,0\n").expect("a temporary file");
    let rows = rows.to_str().expect("a UTF-8 path");
    let answers = dir.join("answers.toml");
    std::fs::write(
        &answers,
        "robot = \"planar2r\"\n[answers]\nw1 = \"[0,0,qd1]\"\nw2 = \"[0,0,qd1]\"\ntau1 = \"m2\"\nbogus = \"1\"\n",
    )
    .expect("a temporary file");
    let answers = answers.to_str().expect("a UTF-8 path");
    let results = dir.join("results.csv");
    std::fs::write(&results, "q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n0,0,0,0,0,0,1,2\n0.1,0.2,0,0,0,0,24.5,3\n")
        .expect("a temporary file");
    let results = results.to_str().expect("a UTF-8 path");
    let header = dir.join("q.csv");
    std::fs::write(&header, "q1,q2\n0,0\n").expect("a temporary file");
    let header = header.to_str().expect("a UTF-8 path");
    let mut runs: Vec<Vec<&str>> = vec![
        vec!["robots"],
        vec!["show", "planar2r"],
        vec!["show", "stanford"],
        vec!["show", "cartesian"],
        vec!["trace", "planar2r"],
        vec!["trace", "stanford", "--q", "0,0,-1,0,0,0"],
        vec!["trace", "puma560-mdh"],
        vec!["trajectory", "planar2r", "--from", "0,0", "--to", "1,1", "--steps", "3"],
        vec!["batch", "planar2r", rows],
        vec!["plot", "planar2r", "--from", "0,0", "--to", "1,1", "-o", svg],
        vec!["lesson"],
        vec!["nelab-no-such-word"],
        vec!["trcae", "planar2r"],
        vec!["trace", "no-such-robot"],
        vec!["trace", "planar2r", "--formt", "json"],
        vec!["trace", "planar2r", "--format", "xml"],
        vec!["trace", "planar2r", "--q"],
        vec!["trace"],
        vec!["plot", "planar2r", "--from", "0,0", "--to", "1,1", "-o", "tau.pdf"],
        vec!["check", "planar2r", "--tau", "1", "m2*l1"],
        vec!["check", "planar2r", "--tau", "1", "m2*l1", "--hide-answer"],
        vec!["check", "planar2r", "--quantity", "w2", "[0,0,qd1]"],
        vec!["check", "planar2r", "--tau", "1", "m2*("],
        vec!["check", "planar2r", "--tau", "2", "x"],
        vec!["check", "planar2r", "--quantity", "zz", "1"],
        vec!["check", "-", "--answers", answers],
        vec!["check", "-", "--answers", answers, "--first"],
        vec!["derive", "planar2r"],
        vec!["verify", "planar2r", results],
        vec!["verify", "planar2r", header],
        vec!["verify", "planar2r", rows, "--tol", "0"],
    ];
    let commands: Vec<String> =
        nelab::cli::catalogue_ids().into_iter().filter(|(_, arg, _)| arg.is_none()).map(|(c, _, _)| c).collect();
    let helps: Vec<Vec<String>> = commands
        .iter()
        .map(|c| [c.as_str(), "--help"].into_iter().filter(|w| !w.is_empty()).map(String::from).collect())
        .collect();
    for h in &helps {
        runs.push(h.iter().map(String::as_str).collect());
    }
    let mut allowed = data_words();
    allowed.extend(lesson_titles());
    allowed.push(dir.to_string_lossy().into_owned());
    let mut failures = Vec::new();
    for run in &runs {
        let line = run.join(" ");
        if PENDING.iter().any(|p| line.starts_with(p) && !line.ends_with("--help")) {
            continue;
        }
        let mut args = vec!["--lang", "xx"];
        args.extend(run.iter().copied());
        let (out, err, _) = nelab(&args);
        let mut text = format!("{out}\n{err}");
        if line.starts_with("plot") && !line.contains("pdf") && !line.contains("--help") {
            // The figure's words: the contents of its <text> elements.
            let figure = std::fs::read_to_string(svg).expect("plot writes the figure");
            for part in figure.split("<text").skip(1) {
                let inside = part.split_once('>').map_or("", |(_, rest)| rest);
                text += inside.split("</text>").next().unwrap_or("");
                text.push('\n');
            }
        }
        let stray = stray_words(&text, &allowed);
        if !stray.is_empty() {
            failures.push(format!("`nelab --lang xx {line}`: {stray:?}\n{text}"));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}
