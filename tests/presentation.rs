//! What a reader sees besides the numbers: every value with its unit (rad/s, rad/s², m/s², N,
//! N·m; a prismatic joint's τ is a force), counts that agree with their noun, no `-0.0` in
//! JSON, and small values that keep their significant digits instead of reading as zeros.

use serde_json::Value;
use std::process::{Command, Output};

fn nelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs")
}

fn ok(args: &[&str]) -> String {
    let out = nelab(args);
    assert!(out.status.success(), "nelab {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("text")
}

/// The unit each quantity's table row must end with, by its symbol's first letters.
fn expected_unit(quantity: &str, prismatic_tau: bool) -> &'static str {
    match quantity.trim_start_matches(|c: char| "⁰¹²³⁴⁵⁶⁷⁸⁹".contains(c)) {
        q if q.starts_with("ω̇") => "rad/s²",
        q if q.starts_with('ω') => "rad/s",
        q if q.starts_with("v̇") => "m/s²",
        q if q.starts_with('F') || q.starts_with('f') => "N",
        q if q.starts_with('N') || q.starts_with('n') => "N·m",
        q if q.starts_with('τ') && prismatic_tau => "N",
        q if q.starts_with('τ') => "N·m",
        q => panic!("unknown quantity {q}"),
    }
}

#[test]
fn every_table_row_has_its_unit_and_a_prismatic_tau_is_a_force() {
    let table = ok(&["trace", "stanford-rrp"]);
    let mut rows = 0;
    for line in table.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        if !line.starts_with(' ') || words.len() < 4 || words[0].parse::<usize>().is_err() {
            continue;
        }
        let quantity = words[2];
        let prismatic = quantity == "τ₃"; // stanford-rrp is RRP
        assert_eq!(words.last().copied(), Some(expected_unit(quantity, prismatic)), "{line}");
        rows += 1;
    }
    assert_eq!(rows, 5 + 3 * 4 + 3 * 5, "every step of the 3-link trace was read");
    assert!(table.contains("q   = [0.523599 rad, -0.785398 rad, 0.6 m]"), "{table}");
    let result = table.lines().find(|l| l.starts_with("τ = [")).expect("the result line");
    assert!(result.matches(" N·m").count() == 2 && result.ends_with(" N]"), "{result}");
}

#[test]
fn worked_solutions_carry_units() {
    let markdown = ok(&["trace", "stanford-rrp", "--format", "markdown"]);
    assert!(markdown.contains("¹ω₁ = [0, -0.4, 0] rad/s |"), "{markdown}");
    assert!(markdown.contains("0.6 m]") && markdown.contains("m/s²"));
    let result = markdown.lines().last().expect("a result line");
    assert!(result.starts_with("τ = [") && result.matches(" N·m").count() == 2 && result.ends_with(" N]"), "{result}");
    let latex = ok(&["trace", "stanford-rrp", "--format", "latex"]);
    for unit in [r"\mathrm{rad/s}", r"\mathrm{rad/s^2}", r"\mathrm{m/s^2}", r"\mathrm{N}", r"\mathrm{N\,m}"] {
        assert!(latex.contains(unit), "LaTeX lacks {unit}");
    }
    let tau_line = latex.lines().find(|l| l.contains(r"\tau = \begin{bmatrix}")).expect("the result, a column");
    assert_eq!(tau_line.matches(r"\mathrm{N\,m}").count(), 2, "{tau_line}");
    assert!(tau_line.contains(r"\,\mathrm{N} \end{bmatrix}"), "{tau_line}");
}

#[test]
fn json_has_no_negative_zeros_and_stays_unitless() {
    for robot in ["planar2r", "stanford", "puma560"] {
        let text = ok(&["trace", robot, "--format", "json"]);
        assert!(!text.contains("-0.0,") && !text.contains("-0.0\n"), "{robot}: a -0.0 in the JSON");
        let json: Value = serde_json::from_str(&text).expect("JSON");
        assert!(json["tau"].as_array().is_some_and(|t| t.iter().all(Value::is_number)), "τ is plain numbers (SI)");
    }
}

#[test]
fn counts_agree_with_their_noun() {
    let one = String::from_utf8_lossy(&nelab(&["trace", "planar2r", "--q", "1"]).stderr).into_owned();
    assert!(one.contains("--q has 1 value, but it needs 2 values, one per joint"), "{one}");
    let three = String::from_utf8_lossy(&nelab(&["trace", "planar2r", "--q", "1,2,3"]).stderr).into_owned();
    assert!(three.contains("--q has 3 values, but it needs 2 values"), "{three}");
    let two =
        String::from_utf8_lossy(&nelab(&["check", "planar2r", "--quantity", "w2", "[0, qd1]"]).stderr).into_owned();
    assert!(two.contains("is a vector of 3 components [x, y, z], but the answer is a list of 2 values"), "{two}");
    let report = String::from_utf8_lossy(&nelab(&["check", "planar2r", "--tau", "1", "qd1"]).stdout).into_owned();
    let more = report.lines().find(|l| l.contains("… and")).expect("a long list of differences is cut");
    let n: usize = more.split_whitespace().nth(2).and_then(|w| w.parse().ok()).expect("a count");
    assert!(more.ends_with(if n == 1 { "more term" } else { "more terms" }), "{more}");
}

/// τ is linear in the masses of a point-mass arm: with m₁ = m₂ = 10⁻⁶ it is 10⁻⁶ times τ with
/// unit masses, and the table must print those small torques with their digits.
#[test]
fn a_micro_robots_torques_keep_their_significant_digits() {
    let unit: Value =
        serde_json::from_str(&ok(&["trace", "planar2r", "--set", "m1=1", "--set", "m2=1", "--format", "json"]))
            .expect("JSON");
    let table = ok(&["trace", "planar2r", "--set", "m1=1e-6", "--set", "m2=1e-6"]);
    let line = table.lines().find(|l| l.starts_with("τ = [")).expect("the τ line");
    let printed: Vec<f64> = line
        .trim_start_matches("τ = [")
        .trim_end_matches(']')
        .split(", ")
        .map(|v| v.trim_end_matches(" N·m").parse().expect("a number"))
        .collect();
    let unit_tau: Vec<f64> = unit["tau"].as_array().expect("τ").iter().map(|t| t.as_f64().expect("number")).collect();
    for (p, u) in printed.iter().zip(&unit_tau) {
        let expected = u * 1e-6;
        assert!(expected.abs() < 1e-3, "the case is a small torque");
        assert!(((p - expected) / expected).abs() < 1e-5, "{line}: {p} vs {expected}");
    }
}

mod common;

#[test]
fn the_planar2r_handout_and_its_homework_sheet_read_as_printed() {
    common::snapshot("handout_trace_planar2r", &ok(&["trace", "planar2r", "--format", "latex", "--lang", "en"]));
    common::snapshot(
        "handout_exercise_rr_42",
        &ok(&["exercise", "--seed", "42", "--joints", "RR", "--format", "latex", "--lang", "en"]),
    );
    common::snapshot("handout_sheet_planar2r_pt", &ok(&["sheet", "planar2r", "--lang", "pt"]));
}

#[test]
fn the_state_is_written_as_given_and_vectors_as_columns() {
    let tex = ok(&["trace", "planar2r", "--format", "latex", "--lang", "en"]);
    // planar2r's [state] is q = [pi/6, pi/4].
    assert!(tex.contains(r"q = \begin{bmatrix} \pi/6 \\ \pi/4 \end{bmatrix}\;\mathrm{rad}"), "{tex}");
    // ⁰g = [0, −9.81, 0] put into (§4.4) as a column, not a row.
    assert!(tex.contains(r"-\left[\begin{smallmatrix} 0 \\ -9.81 \\ 0 \end{smallmatrix}\right]"), "{tex}");
    assert!(!tex.contains(r"\left[0, -9.81, 0\right]"), "a row vector is left");
    // Each rotation is said once: ¹R₀ heads link 1's forward block and is not written again.
    assert_eq!(tex.matches(r"{}^{1}R_{0} = \begin{bmatrix}").count(), 1, "{tex}");
    // θ̇₁ = 0.5 is put in bare; a negative rate gets parentheses: precedence, not wrapping.
    assert!(!tex.contains(r"\left(0.5\right)") && tex.contains(r"\left(-0.3\right)"), "{tex}");
}

#[test]
fn portuguese_documents_speak_portuguese() {
    let tex = ok(&["trace", "planar2r", "--format", "latex", "--lang", "pt"]);
    for word in [
        r"\usepackage[brazil]{babel}",
        "Inicialização",
        "Iteração direta, i = 1",
        "Iteração reversa, i = 2",
        "Parâmetros de Denavit",
        "rotacional",
        "Resultado",
    ] {
        assert!(tex.contains(word), "no `{word}` in the Portuguese handout");
    }
    for word in ["Initialization", "Forward iteration", "Backward iteration", "revolute", "where"] {
        assert!(!tex.contains(word), "`{word}` left in the Portuguese handout");
    }
    let sheet = ok(&["exercise", "--seed", "42", "--joints", "RRP", "--format", "latex", "--lang", "pt"]);
    for word in ["Exercício 42", "O que calcular", "Gabarito do exercício 42", "prismática"] {
        assert!(sheet.contains(word), "no `{word}` in the Portuguese exercise sheet");
    }
    let md = ok(&["derive", "planar2r", "--format", "markdown", "--lang", "pt"]);
    assert!(md.contains('$'), "{md}");
}

#[test]
fn the_key_is_left_out_with_no_key() {
    let with = ok(&["exercise", "--seed", "7", "--joints", "RRP", "--format", "latex", "--lang", "en"]);
    let without = ok(&["exercise", "--seed", "7", "--joints", "RRP", "--format", "latex", "--lang", "en", "--no-key"]);
    assert!(with.contains("Answer key of exercise 7") && with.contains(r"\newpage"));
    assert!(!without.contains("Answer key") && !without.contains(r"\tau_{1} &="), "{without}");
    assert_eq!(
        with,
        ok(&["exercise", "--seed", "7", "--joints", "RRP", "--format", "latex", "--lang", "en"]),
        "the seed reproduces the sheet"
    );
    let md = ok(&["exercise", "--seed", "7", "--joints", "RRP", "--format", "markdown", "--lang", "en"]);
    assert!(md.contains("| $i$ | $\\theta_i$") && md.contains("Answer key of exercise 7"), "{md}");
}

#[test]
fn the_homework_template_is_graded_key_by_key() {
    let template = ok(&["sheet", "planar2r", "--lang", "en"]);
    // Every key the recursion has, in its order: 2 links × (4 forward + 5 backward).
    let keys: Vec<&str> = template.lines().filter_map(|l| l.strip_prefix("# ")?.strip_suffix(" = \"\"")).collect();
    assert_eq!(
        keys,
        [
            "w1", "wd1", "vd1", "vcd1", "w2", "wd2", "vd2", "vcd2", "F2", "N2", "f1", "n1", "tau2", "F1", "N1", "f0",
            "n0", "tau1"
        ]
    );
    // Filled in with the closed forms the notes give for planar2r at link 1 (¹ω₁ = [0, 0, θ̇₁])
    // and a wrong τ₁: `check` reads every key, grades the right one right and the wrong one wrong.
    let filled = template.replace("# w1 = \"\"", "w1 = \"[0, 0, qd1]\"").replace("# tau1 = \"\"", "tau1 = \"0\"");
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("homework_planar2r.toml");
    std::fs::write(&path, filled).expect("a scratch file");
    let out = nelab(&["check", "-", "--answers", path.to_str().expect("a UTF-8 path"), "--format", "json"]);
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(1), "one wrong entry: {text}{}", String::from_utf8_lossy(&out.stderr));
    let json: Value = serde_json::from_str(&text).expect("JSON");
    let entries = json["entries"].as_array().expect("entries");
    let verdict = |key: &str| entries.iter().find(|e| e["key"] == key).map(|e| e["verdict"]["verdict"].clone());
    assert_eq!(verdict("w1"), Some(Value::from("equal")), "{text}");
    assert_eq!(verdict("tau1"), Some(Value::from("different")), "{text}");
}
