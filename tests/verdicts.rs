//! The checker's verdicts (issue 10): right answers written any way are equal, numbers for
//! parameters are named as such, undecidable forms are "undecided" (exit 3), wrong answers
//! name the mistaken recursion or frame they match, sheets grade every entry, and the JSON
//! verdict carries the same facts as the text. The reference for "right" is Craig Ex. 6.6
//! (planar2r τ₂ = m₂l₁l₂c₂θ̈₁ + m₂l₁l₂s₂θ̇₁² + m₂l₂gc₁₂ + m₂l₂²(θ̈₁ + θ̈₂)) and the lessons' answers.

mod common;

use common::scratch;

use std::process::{Command, Output};

fn nelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs")
}

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let o = nelab(args);
    (o.status.code(), String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// Craig Ex. 6.6, τ₂.
const TAU2: &str = "m2 l1 l2 c2 qdd1 + m2 l1 l2 s2 qd1^2 + m2 l2 g c12 + m2 l2^2 (qdd1 + qdd2)";

fn tau2_with(gravity: &str) -> String {
    format!("m2 l1 l2 c2 qdd1 + m2 l1 l2 s2 qd1^2 + {gravity} + m2 l2^2 (qdd1 + qdd2)")
}

#[test]
fn quotients_by_sums_that_cancel_are_equal() {
    let cancels = format!("({TAU2}) (m1 + m2)/(m1 + m2)");
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", &cancels]);
    assert_eq!(code, Some(0), "{out}");
    assert!(out.starts_with("equal:") && out.contains("exactly"), "{out}");
    let (code, out, _) = run(&["check", "planar2r", "--quantity", "w2", "[0, 0, (qd1^2 - qd2^2)/(qd1 - qd2)]"]);
    assert_eq!(code, Some(0), "{out}");
}

#[test]
fn a_number_for_a_parameter_is_equal_for_the_robots_numbers_not_as_formulas() {
    let answer = tau2_with("9.81 m2 l2 c12");
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", &answer]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("for this robot's numbers (g = 9.81), not for other values"), "{out}");
    // No M, V, G blame for an answer that only lacks the symbol.
    assert!(!out.contains("the mistake is in"), "{out}");
    let (code, out, _) = run(&["check", "planar2r", "--numeric", "--tau", "2", &answer]);
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("at this robot's parameter values"), "{out}");
}

#[test]
fn relations_between_parameters_are_assumed_on_both_sides() {
    // Spong's τ₂ for uniform rods, written with lc2 = l2/2 and I2 = m2 l2²/12 put in.
    let rods = "m2 (l2/2) l1 c2 qdd1 + (m2 (l2/2)^2 + m2 l2^2/12)(qdd1+qdd2) + m2 l1 (l2/2) s2 qd1^2 + m2 (l2/2) g c12";
    let (code, out, _) = run(&["check", "planar2r-rods", "--tau", "2", rods]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.starts_with("different as formulas") && out.contains("lc2 = 0.5"), "{out}");
    let (code, out, _) = run(&["check", "planar2r-rods", "--tau", "2", "--assume", "lc2=l2/2,I2=m2*l2^2/12", rods]);
    assert_eq!(code, Some(0), "{out}");
    let (code, _, err) = run(&["check", "planar2r-rods", "--tau", "2", "--assume", "lc9=1", rods]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("lc9") && err.contains("lc2"), "{err}");
}

#[test]
fn half_angles_are_decided_exactly_and_unknown_forms_are_undecided() {
    let half = tau2_with("m2 l2 g c12").replace("c2 qdd1", "(cos(q2/2)^2 - sin(q2/2)^2) qdd1");
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", &half]);
    assert_eq!(code, Some(0), "{out}");
    let twice = tau2_with("m2 l2 g c12").replace("s2 qd1^2", "2 sin(q2/2) cos(q2/2) qd1^2");
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", &twice]);
    assert_eq!(code, Some(0), "{out}");
    // sin(π/12) = (√6 − √2)/4 is true, but not something the canonical form decides.
    let exact_value = format!("{TAU2} + sin(pi/12) - (sqrt(6) - sqrt(2))/4");
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", &exact_value]);
    assert_eq!(code, Some(3), "{out}");
    assert!(out.starts_with("undecided: could not decide exactly") && out.contains("20 random states"), "{out}");
    assert!(!out.contains("different"), "{out}");
}

#[test]
fn misconceptions_are_named_from_the_mistaken_recursions() {
    let cases: [(&str, &str, &str, &str); 5] = [
        ("planar2r", "--tau=2", &tau2_with("- m2 l2 g c12"), "with gravity with the wrong sign"),
        ("planar2r", "--tau=2", &tau2_with("0"), "gravity forgotten"),
        (
            "stanford-rrp",
            "--quantity=w2",
            "[-s2 (qd1+qd2), 0, c2 (qd1 + qd2)]",
            "see erratum 1 (`nelab lesson errata`)",
        ),
        ("stanford-rrp", "--quantity=w2", "[0, -qd1, qd2]", "this is ²ω₂ written in {1}: multiply by ²R₁"),
        (
            "planar2r-rods",
            "--tau=2",
            // Spong's τ₂ with I2 about the joint: I2 + m2 lc2².
            "m2 l1 lc2 c2 qdd1 + (2 m2 lc2^2 + I2) (qdd1 + qdd2) + m2 l1 lc2 s2 qd1^2 + m2 lc2 g c12",
            "the inertia about the joint instead of about the centre of mass",
        ),
    ];
    for (robot, flag, answer, named) in cases {
        let (code, out, _) = run(&["check", robot, flag, answer]);
        assert_eq!(code, Some(1), "{out}");
        assert!(out.contains(named), "{robot} {answer}: expected “{named}” in\n{out}");
    }
}

#[test]
fn json_verdict_carries_the_witness_terms_part_and_misconception() {
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", "--format", "json", &tau2_with("- m2 l2 g c12")]);
    assert_eq!(code, Some(1), "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(v["verdict"], "different");
    assert_eq!(v["basis"], "exact");
    assert_eq!(v["misconception"]["id"], "gravity-sign");
    assert_eq!(v["components"][0]["parts"][0], "G(q) (the gravity terms)");
    assert_eq!(v["components"][0]["terms"][0]["is"], "wrong");
    let w = &v["witness"];
    let (right, yours) = (w["right"][0].as_f64().unwrap(), w["yours"][0].as_f64().unwrap());
    // The witness really differs by the gravity term 2 m₂ l₂ g c₁₂ (m₂ = 1.5, l₂ = 0.8).
    let (q1, q2) = (w["q"][0].as_f64().unwrap(), w["q"][1].as_f64().unwrap());
    let expected = 2.0 * 1.5 * 0.8 * 9.81 * (q1 + q2).cos();
    assert!((right - yours - expected).abs() < 1e-6, "{right} - {yours} vs {expected}");
}

#[test]
fn hide_answer_says_what_is_wrong_without_the_right_answer() {
    let answer = "m2 l1 l2 c2 qdd1 + m2 l2 g c12 + m2 l2^2 (qdd1 + qdd2)";
    let (code, out, _) = run(&["check", "planar2r", "--tau", "2", "--hide-answer", answer]);
    assert_eq!(code, Some(1), "{out}");
    assert!(out.contains("is missing a term in θ̇₁²"), "{out}");
    assert!(out.contains("V(q, q̇)"), "{out}");
    for leak in ["right:", "right − yours", "s₂", "is right"] {
        assert!(!out.contains(leak), "`{leak}` leaks the answer:\n{out}");
    }
    let (_, json, _) = run(&["check", "planar2r", "--tau", "2", "--hide-answer", "--format=json", answer]);
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert!(v["right"].is_null() && v["witness"]["right"].is_null() && v["components"][0]["difference"].is_null());
}

#[test]
fn a_sheet_grades_every_entry_it_can() {
    let sheet = scratch(
        "every.toml",
        r#"robot = "planar2r"
[answers]
omega1 = "[0, 0, qd1]"
x7 = "0"
"τ₂" = "0"
w_2 = "[0, 0, qd1 +]"
wd2 = "[0, 0, qdd1 + qdd2]"
"#,
    );
    let path = sheet.to_str().expect("utf-8 path");
    let (code, out, err) = run(&["check", "-", "--answers", path]);
    // Wrong entries exit 1 even beside entries that could not be graded (SPEC §2).
    assert_eq!(code, Some(1), "{out}{err}");
    for line in
        ["✓ (11) ¹ω₁", "✓ (12) ²ω̇₂", "✗ (22) τ₂", "! answers.x7: unknown quantity", "! answers.w_2: your answer"]
    {
        assert!(out.contains(line), "`{line}` missing from\n{out}");
    }
    assert!(out.contains("first wrong step: (22) τ₂"), "{out}");
    let (_, json, _) = run(&["check", "-", "--answers", path, "--format", "json"]);
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert_eq!(v["entries"].as_array().map(Vec::len), Some(5));
    assert_eq!(v["first_wrong"], "τ₂");
    // The command line and the sheet disagree on the robot: an error, not a silent choice.
    let (code, _, err) = run(&["check", "planar2r-rods", "--answers", path]);
    assert_eq!(code, Some(2));
    assert!(err.contains("the sheet is for `planar2r`"), "{err}");
}

#[test]
fn an_index_past_the_arm_says_how_many_links_it_has() {
    let (code, _, err) = run(&["check", "planar2r", "--tau", "3", "0"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("has 2 joints"), "{err}");
    let (code, _, err) = run(&["check", "planar2r", "--quantity", "w9", "[0,0,0]"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("has 2 links"), "{err}");
}

#[test]
fn derive_json_gives_three_spellings_that_check_accepts() {
    for robot in ["planar3r", "stanford-rrp"] {
        let (code, out, _) = run(&["derive", robot, "--format", "json"]);
        assert_eq!(code, Some(0));
        let v: serde_json::Value = serde_json::from_str(&out).expect("json");
        let tau = v["tau"].as_array().expect("tau");
        assert_eq!(tau.len(), 3);
        for (i, form) in tau.iter().enumerate() {
            for spelling in ["plain", "unicode", "latex"] {
                let text = form[spelling].as_str().unwrap_or_else(|| panic!("{robot} tau[{i}].{spelling}"));
                let (code, out, err) = run(&["check", robot, "--tau", &(i + 1).to_string(), text]);
                assert_eq!(code, Some(0), "{robot} τ{} {spelling}: {out}{err}", i + 1);
            }
        }
    }
}

#[test]
fn constants_of_17_digits_are_exact_so_verdicts_are_decided() {
    // Constants of 17 significant digits (they overflowed i128 rationals): exact products of
    // any size, so a wrong answer is "different" and the derived form "equal".
    let digits = "0.30929618394737326";
    let link = |a: &str| {
        format!(
            "[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = {a}\nalpha = 0\nmass = 1.4761890547323838\ncom = [0.1234567890123456, 0, 0]\ninertia = {{ xx = 0, yy = 0.1, zz = {digits} }}\n"
        )
    };
    let robot = format!(
        "name = \"big\"\nsummary = \"17 digits\"\nsource = \"test\"\nconvention = \"standard\"\ngravity = [0, \"-g\", 0]\n[parameters]\ng = 9.81\n{}{}",
        link(digits),
        link("0.7654321098765432")
    );
    let path = scratch("big_digits.toml", &robot);
    let path = path.to_str().expect("utf-8 path");
    let (code, out, err) = run(&["check", path, "--tau", "1", "qdd1"]);
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.starts_with("different") && !out.contains("undefined"), "{out}{err}");
    let (code, derived, err) = run(&["derive", path, "--format", "plain"]);
    assert_eq!(code, Some(0), "{err}");
    let tau1 = derived.lines().find_map(|l| l.strip_prefix("tau1 = ")).expect("τ₁");
    let (code, out, err) = run(&["check", path, "--tau", "1", tau1]);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.starts_with("equal"), "{out}");
}
