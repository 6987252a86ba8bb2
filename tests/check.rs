//! The homework checker, as a student meets it: right answers pass, wrong ones are
//! explained (where, what, which part of τ), bad syntax is pointed at; sheets name the
//! first wrong step. Also the exercise generator and the worked-solution documents.

mod common;

use common::scratch;

use std::process::{Command, Output};

fn nelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs")
}

fn text(o: &Output) -> (String, String) {
    (String::from_utf8_lossy(&o.stdout).into_owned(), String::from_utf8_lossy(&o.stderr).into_owned())
}

/// Craig's Example 6.6, τ1, written as a student would.
const CRAIG_TAU1: &str = "m2 l2^2 (qdd1+qdd2) + m2 l1 l2 c2 (2 qdd1 + qdd2) + (m1+m2) l1^2 qdd1 - m2 l1 l2 s2 qd2^2 - 2 m2 l1 l2 s2 qd1 qd2 + m2 l2 g c12 + (m1+m2) l1 g c1";

#[test]
fn craig_closed_form_is_accepted_in_any_spelling() {
    for answer in [
        CRAIG_TAU1,
        "m2*l2**2*(thdd1+thdd2) + m2*l1*l2*cos(theta2)*(2*ddq1 + ddq2) + (m1+m2)*l1^2*θ̈1 - m2 l1 l2 sin(q2) (dq2^2 + 2 dq1 dq2) + m2 l2 g (c1 c2 - s1 s2) + (m1+m2) l1 g cos(q1)",
    ] {
        let o = nelab(&["check", "planar2r", "--tau", "1", answer]);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(0), "{out}{err}");
        assert!(out.starts_with("equal"), "{out}");
    }
}

#[test]
fn a_missing_coriolis_term_is_named_with_its_part() {
    let wrong = CRAIG_TAU1.replace(" - 2 m2 l1 l2 s2 qd1 qd2", "");
    let o = nelab(&["check", "planar2r", "--tau", "1", &wrong]);
    let (out, _) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}");
    assert!(out.contains("your τ₁ is missing −2m₂ l₁ l₂ s₂ θ̇₁ θ̇₂"), "{out}");
    assert!(out.contains("V(q, q̇)") && !out.contains("G(q)") && !out.contains("M(q)"), "{out}");
    // A concrete state with both values, and they differ by the missing term there.
    assert!(out.contains("right:") && out.contains("yours:"), "{out}");
}

#[test]
fn wrong_gravity_and_wrong_inertia_are_told_apart() {
    let gravity = CRAIG_TAU1.replace("m2 l2 g c12", "m2 l2 g c1");
    let (out, _) = text(&nelab(&["check", "planar2r", "--tau", "1", &gravity]));
    assert!(out.contains("G(q)") && !out.contains("V(q"), "{out}");
    assert!(out.contains("has an extra m₂ l₂ g c₁") && out.contains("is missing m₂ l₂ g c₁₂"), "{out}");
    let inertia = CRAIG_TAU1.replace("(m1+m2) l1^2 qdd1", "m1 l1^2 qdd1");
    let (out, _) = text(&nelab(&["check", "planar2r", "--tau", "1", &inertia]));
    assert!(out.contains("M(q) q̈") && out.contains("is missing m₂ l₁² θ̈₁"), "{out}");
    let coefficient = CRAIG_TAU1.replace("2 qdd1 + qdd2", "3 qdd1 + qdd2");
    let (out, _) = text(&nelab(&["check", "planar2r", "--tau", "1", &coefficient]));
    assert!(out.contains("has 3m₂ l₁ l₂ c₂ θ̈₁ where 2m₂ l₁ l₂ c₂ θ̈₁ is right"), "{out}");
}

#[test]
fn intermediate_quantities_in_their_frames() {
    for (name, answer) in [
        ("wd2", "[0, 0, qdd1+qdd2]"),
        ("w1", "[0, 0, thd1]"),
        ("vd1", "[g s1 - l1 qd1^2, l1 qdd1 + g c1, 0]"),
        ("n0", "[0, 0, tau1]"),
    ] {
        let answer = answer.replace("tau1", CRAIG_TAU1);
        let o = nelab(&["check", "planar2r", "--quantity", name, &answer]);
        assert_eq!(o.status.code(), Some(0), "{name}: {:?}", text(&o));
    }
    // Craig's frames: ^2f_2 is the force at joint 2, in frame {2}.
    let o = nelab(&["check", "planar2r-mdh", "--quantity", "f3", "[0, 0, 0]"]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
}

#[test]
fn bad_answers_are_usage_errors_with_a_caret() {
    let o = nelab(&["check", "planar2r", "--tau", "1", "m2 l1 * (qdd1 +"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(err.starts_with("error:") && err.contains('^'), "{err}");
    let o = nelab(&["check", "planar2r", "--tau", "1", "m3 qdd1"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(err.contains("unknown name `m3`") && err.contains("did you mean"), "{err}");
    for args in [
        vec!["check", "planar2r", "--tau", "3", "0"],
        vec!["check", "planar2r", "--quantity", "w9", "[0,0,0]"],
        vec!["check", "planar2r", "--quantity", "x1", "0"],
        vec!["check", "planar2r", "--quantity", "w1", "0"],
        vec!["check", "planar2r", "--tau", "1"],
        vec!["check", "planar2r"],
    ] {
        let o = nelab(&args);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.starts_with("error:") && !err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn a_sheet_reports_the_first_wrong_step_and_its_equation() {
    let sheet = scratch(
        "sheet.toml",
        r#"robot = "planar2r"
[answers]
tau2 = "0"
w1 = "[0, 0, qd1]"
wd2 = "[0, 0, qdd2]"
vd1 = "[g s1 - l1 qd1^2, l1 qdd1 + g c1, 0]"
"#,
    );
    let o = nelab(&["check", "-", "--answers", sheet.to_str().expect("utf-8 path")]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{err}");
    // In the order of the recursion, not of the sheet: ω1, v̇1 right, then ω̇2 wrong.
    let marks: Vec<&str> = out.lines().take(4).collect();
    assert_eq!(marks, ["✓ (11) ¹ω₁", "✓ (13) ¹v̇₁", "✗ (12) ²ω̇₂", "✗ (22) τ₂"], "{out}");
    assert!(out.contains("first wrong step: (12) ²ω̇₂"), "{out}");
    assert!(out.contains("it should be ²ω̇₂ = [0, 0, θ̈₁ + θ̈₂]"), "{out}");
    assert!(out.contains("it comes from ²ω̇₂ = ²R₁(¹ω̇₁ + θ̈₂ ¹Ẑ₁ + ¹ω₁ × θ̇₂ ¹Ẑ₁)"), "{out}");
    let right = scratch("right.toml", "robot = \"planar2r\"\n[answers]\nw2 = \"[0, 0, qd1 + qd2]\"\n");
    let o = nelab(&["check", "-", "--answers", right.to_str().expect("utf-8 path")]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
    let broken = scratch("broken.toml", "robot = \"planar2r\"\n[answers]\nw2 = \"[0, 0, qd1 +]\"\n");
    let o = nelab(&["check", "-", "--answers", broken.to_str().expect("utf-8 path")]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(out.contains("! answers.w2") && out.contains('^'), "{out}");
    assert!(err.starts_with("error:"), "{err}");
}

#[test]
fn exercises_load_and_their_keys_are_right() {
    for (seed, joints) in [(1, "RR"), (2, "RRP"), (3, "PRR"), (4, "RPR"), (5, "P"), (6, "RRRRRR")] {
        let o = nelab(&["exercise", "--seed", &seed.to_string(), "--joints", joints]);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(0), "{err}");
        let file = scratch(&format!("exercise-{seed}.toml"), &out);
        let model = nelab::robot::load("exercise", "exercise.toml", &out).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(model.joints(), joints);
        // The key's τ is the recursion's at the file's state.
        let tau = nelab::dynamics::tau(&model.numeric(), &model.default_state());
        for (i, t) in tau.iter().enumerate() {
            let line = format!("# τ{} = {} at the [state] above", i + 1, nelab::report::fixed(*t));
            assert!(out.contains(&line), "missing `{line}` in\n{out}");
        }
        // The file works with the other commands.
        let trace = nelab(&["trace", file.to_str().expect("utf-8 path")]);
        assert_eq!(trace.status.code(), Some(0));
    }
    let a = text(&nelab(&["exercise", "--seed", "10", "--joints", "RRP", "--no-key"])).0;
    let b = text(&nelab(&["exercise", "--seed", "11", "--joints", "RRP", "--no-key"])).0;
    assert_ne!(a, b, "two seeds, one exercise");
    assert!(!a.contains("answer key"));
    for bad in ["RX", "", "RRRRRRR"] {
        let o = nelab(&["exercise", "--joints", bad]);
        assert_eq!(o.status.code(), Some(2), "--joints {bad}");
    }
}

/// Braces balance and every \begin has its \end.
fn assert_well_formed_latex(latex: &str) {
    let mut depth = 0i64;
    let mut escaped = false;
    for c in latex.chars() {
        match (escaped, c) {
            (false, '\\') => escaped = true,
            (false, '{') => depth += 1,
            (false, '}') => depth -= 1,
            _ => escaped = false,
        }
        assert!(depth >= 0, "a `}}` closes nothing");
    }
    assert_eq!(depth, 0, "unbalanced braces");
    let mut stack = Vec::new();
    for part in latex.split("\\begin{").skip(1) {
        stack.push(part.split('}').next().unwrap_or("").to_string());
    }
    let ends: Vec<String> =
        latex.split("\\end{").skip(1).map(|p| p.split('}').next().unwrap_or("").to_string()).collect();
    stack.sort();
    let mut sorted_ends = ends.clone();
    sorted_ends.sort();
    assert_eq!(stack, sorted_ends, "\\begin and \\end do not match");
    assert!(latex.contains("\\documentclass") && latex.contains("\\end{document}"));
}

#[test]
fn worked_solutions_are_well_formed_latex_and_compile() {
    let documents = [
        text(&nelab(&["trace", "planar2r", "--format", "latex"])).0,
        text(&nelab(&["trace", "stanford", "--format", "latex"])).0,
        text(&nelab(&["derive", "planar2r", "--form", "trace", "--format", "latex"])).0,
        text(&nelab(&["derive", "stanford-rrp", "--form", "mvg", "--format", "latex"])).0,
    ];
    for (k, doc) in documents.iter().enumerate() {
        assert_well_formed_latex(doc);
        if common::tool("pdflatex") {
            let file = scratch(&format!("doc{k}.tex"), doc);
            let dir = file.parent().expect("folder");
            let run = Command::new("pdflatex")
                .args(["-interaction=nonstopmode", "-halt-on-error"])
                .arg(&file)
                .current_dir(dir)
                .output()
                .expect("pdflatex runs");
            assert!(run.status.success(), "pdflatex failed on document {k}:\n{}", String::from_utf8_lossy(&run.stdout));
        }
    }
}

#[test]
fn worked_solutions_show_each_step_with_its_values_put_in() {
    let markdown = text(&nelab(&["trace", "planar2r", "--format", "markdown"])).0;
    // Equation, substitution (the previous step's value, the joint rate, the axis), result.
    // Math in `$…$` (GitHub, Markdown previews), vectors as columns (`[…]^T`); the result in Unicode.
    let row = markdown.lines().find(|l| l.starts_with(r"| (11) | ${}^{2}\omega_{2} = ")).expect("eq. (11) for link 2");
    assert!(
        row.contains(
            r"| $= {}^{2}R_{1}\left(\left[0, 0, 0.5\right]^{T} + \left(-0.3\right) \left[0, 0, 1\right]^{T}\right)$"
        ) && row.ends_with("| ²ω₂ = [0, 0, 0.2] rad/s |"),
        "{row}"
    );
    let row = markdown.lines().find(|l| l.starts_with(r"| (21) | ${}^{1}n_{1} = ")).expect("eq. (21) for link 2");
    assert!(
        row.contains(r"- \left[-0.8, 0, 0\right]^{T}\right) \times {}^{2}R_{1} \left[6.694, 13.114181, 0\right]^{T}"),
        "{row}"
    );
    // The symbolic worked solution puts the previous closed forms in.
    let latex = text(&nelab(&["derive", "planar2r", "--form", "trace", "--format", "latex"])).0;
    // Vectors are columns: ¹ω₁ = [0, 0, θ̇₁]ᵀ put into (11) for link 2, and ²ω₂ = [0, 0, θ̇₁ + θ̇₂]ᵀ out.
    let column = |entries: &str| format!(r"\left[\begin{{smallmatrix}} {entries} \end{{smallmatrix}}\right]");
    let row = latex.lines().find(|l| l.contains(r"{}^{2}\omega_{2} &=")).expect("eq. (11) for link 2");
    assert!(
        row.contains(&format!(
            r"{{}}^{{2}}R_{{1}}\left({} + \dot{{\theta}}_{{2}}",
            column(r"0 \\ 0 \\ \dot{\theta}_{1}")
        )) && row.contains(&column(r"0 \\ 0 \\ \dot{\theta}_{1} + \dot{\theta}_{2}")),
        "the substitution of ¹ω₁ into eq. (11) for link 2: {row}"
    );
}

fn sheet_path(name: &str, body: &str) -> String {
    scratch(name, body).to_str().expect("utf-8 path").to_string()
}

fn nelab_in(lang: &str, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(args)
        .env("LC_ALL", lang)
        .env_remove("LC_MESSAGES")
        .env_remove("LANG")
        .output()
        .expect("the binary runs")
}

/// ²ω₂ wrong (θ̇₂ forgotten) and τ₁ wrong (0): both explained in recursion order, ²ω₂ the root.
const TWO_WRONG: &str = "robot = \"planar2r\"\n[answers]\ntau1 = \"0\"\nw1 = \"[0, 0, qd1]\"\nw2 = \"[0, 0, qd1]\"\n";

#[test]
fn a_sheet_explains_every_wrong_entry_and_names_the_root() {
    let path = sheet_path("two_wrong.toml", TWO_WRONG);
    let o = nelab(&["check", "-", "--answers", &path]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{err}");
    let root = out.find("first wrong step: (11) ²ω₂ (the root").unwrap_or_else(|| panic!("no root in\n{out}"));
    let later = out.find("wrong step: (22) τ₁").unwrap_or_else(|| panic!("τ₁ not explained in\n{out}"));
    assert!(root < later, "recursion order: ²ω₂ before τ₁\n{out}");
    // Each explained: the right value of ²ω₂ (θ̇₁ + θ̇₂ about z) and the missing terms of τ₁.
    assert!(out.contains("it should be ²ω₂ = [0, 0, θ̇₁ + θ̇₂]"), "{out}");
    assert!(out.contains("your ²ω₂, component z is missing θ̇₂"), "{out}");
    assert!(out.contains("your τ₁ is missing"), "{out}");
    let o = nelab(&["check", "-", "--answers", &path, "--first"]);
    let (first, _) = text(&o);
    assert!(first.contains("first wrong step: (11) ²ω₂") && !first.contains("wrong step: (22) τ₁"), "{first}");
    assert!(first.contains("1 more wrong"), "{first}");
    let o = nelab(&["check", "-", "--answers", &path, "--format", "json"]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("json");
    let entries = v["entries"].as_array().expect("entries");
    let roots: Vec<&str> = entries.iter().filter(|e| e["root"] == true).filter_map(|e| e["key"].as_str()).collect();
    assert_eq!(roots, ["w2"]);
    let wrong = entries.iter().filter(|e| e["verdict"]["verdict"] == "different").count();
    assert_eq!(wrong, 2, "{v}");
}

#[test]
fn a_wrong_entry_beside_an_unreadable_one_exits_1_and_nothing_graded_exits_2() {
    let path =
        sheet_path("wrong_and_bad.toml", "robot = \"planar2r\"\n[answers]\nw1 = \"[0, 0, 2 qd1]\"\nw2 = \"[0, 0,\"\n");
    let o = nelab(&["check", "-", "--answers", &path]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{err}");
    assert!(out.contains("✗ (11) ¹ω₁") && out.contains("! answers.w2"), "{out}");
    let path = sheet_path("only_bad.toml", "robot = \"planar2r\"\n[answers]\nw2 = \"[0, 0,\"\nzz9 = \"1\"\n");
    let o = nelab(&["check", "-", "--answers", &path]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.starts_with("error: no entry of the sheet could be graded"), "{err}");
}

#[test]
fn one_entry_too_large_to_compare_is_marked_and_the_others_are_graded() {
    let nested = (0..20).fold("q1".to_string(), |e, _| format!("tan({e})"));
    let body =
        format!("robot = \"planar2r\"\n[answers]\nw1 = \"[0, 0, qd1]\"\nw2 = \"[0, 0, {nested}]\"\ntau1 = \"0\"\n");
    let path = sheet_path("too_large.toml", &body);
    let o = nelab(&["check", "-", "--answers", &path]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(1), "{out}{err}");
    assert!(out.contains("✓ (11) ¹ω₁") && out.contains("✗ (22) τ₁"), "{out}");
    assert!(out.contains("! answers.w2: "), "the large entry is named:\n{out}");
}

#[test]
fn a_sheet_robot_is_a_bundled_id_or_a_file_beside_the_sheet() {
    let beside =
        sheet_path("arm.toml", nelab::robot::BUNDLED.iter().find(|(id, _)| *id == "planar2r").expect("planar2r").1);
    let dir = std::path::Path::new(&beside).parent().expect("folder").to_path_buf();
    std::fs::create_dir_all(dir.join("sub")).expect("sub folder");
    std::fs::write(dir.join("sub").join("arm.toml"), "not a robot").expect("write");
    let outside = dir.parent().expect("parent").join("outside-arm.toml");
    for robot in
        [outside.display().to_string(), "../outside-arm.toml".into(), "sub/arm.toml".into(), "./arm.toml".into()]
    {
        let path = sheet_path("far.toml", &format!("robot = {robot:?}\n[answers]\nw1 = \"[0, 0, qd1]\"\n"));
        let o = nelab(&["check", "-", "--answers", &path]);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{robot}: {out}{err}");
        assert!(err.contains("neither a bundled robot nor a .toml file beside the sheet"), "{robot}: {err}");
        assert!(
            !err.contains("not a robot") && !err.contains("No such file"),
            "{robot}: nothing about the file leaks: {err}"
        );
    }
    let path = sheet_path("near.toml", "robot = \"arm.toml\"\n[answers]\nw1 = \"[0, 0, qd1]\"\n");
    let o = nelab(&["check", "-", "--answers", &path]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
}

#[test]
fn undefined_through_a_parameter_is_bad_input_like_sqrt_of_minus_one() {
    for answer in ["[0, sqrt(-sqrt(m1)), 0]", "[0, sqrt(-1), 0]"] {
        let o = nelab(&["check", "stanford-rrp", "--quantity", "wd1", answer]);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{answer}: {out}{err}");
        assert!(err.starts_with("error:") && err.contains("undefined"), "{answer}: {err}");
    }
}

#[test]
fn a_forgotten_comma_is_pointed_out() {
    let o = nelab(&["check", "planar2r", "--quantity", "vd1", "[g s1, g c1 0]"]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2));
    assert!(err.contains("`g c1 0` was read as one product: a comma missing?"), "{err}");
}

#[test]
fn portuguese_reports_of_check_have_no_english_word() {
    let path = sheet_path("pt.toml", TWO_WRONG);
    let wrong = CRAIG_TAU1.replace(" - 2 m2 l1 l2 s2 qd1 qd2", "");
    for args in [
        vec!["check", "planar2r", "--tau", "1", CRAIG_TAU1],
        vec!["check", "planar2r", "--tau", "1", &wrong],
        vec!["check", "planar2r", "--tau", "1", "--hide-answer", &wrong],
        vec!["check", "planar2r", "--quantity", "w2", "[0, 0, qd1]"],
        vec!["check", "-", "--answers", &path],
    ] {
        let o = nelab_in("pt_BR.UTF-8", &args);
        let (out, err) = text(&o);
        assert!(matches!(o.status.code(), Some(0 | 1)), "{args:?}: {out}{err}");
        let english = common::foreign(&format!("{out}{err}"), nelab::i18n::Lang::Pt);
        assert!(english.is_empty(), "{args:?}: English words {english:?} in\n{out}{err}");
        assert!(out.contains("o seu") || out.contains("igual"), "{args:?}: {out}");
    }
}
