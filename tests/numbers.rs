//! Numbers as people write them in `nelab derive`: decimal data print as decimals — exact
//! in plain and JSON (they parse back to the same τ), rounded to `--digits` significant digits
//! in Unicode and LaTeX — while a formula's small fractions (m₂ l₂²/3) stay fractions;
//! `--exact` prints the exact rationals as before; `--numeric` evaluates functions of
//! constants (cos(3/10)) and the rounded τ still agrees with the recursion to its precision;
//! `--format json` carries every field of every form.

mod common;

use common::{Rng, random_state, snapshot};
use nelab::derive::{tau_newton_euler, textbook, with_parameter_values};
use nelab::dynamics::{JointState, tau};
use nelab::robot::{BUNDLED, RobotModel, resolve};
use nelab::symbolic::{Expr, Form, Numbers, ParseContext, Rational, parse, terms};
use serde_json::Value;
use std::process::Command;

/// A 2R arm with its second axis tilted by 0.3 rad and a 0.2 rad joint offset.
const TILTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/valid/tilted_axis_2r.toml");

fn nelab(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("nelab runs");
    assert!(out.status.success(), "nelab {}: {}", args.join(" "), String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("utf-8")
}

fn read(model: &RobotModel, text: &str) -> Expr {
    let ctx = ParseContext {
        parameters: model.parameters.iter().map(|p| p.name.clone()).collect(),
        joints: model.joint_kinds(),
    };
    parse(text, &ctx).unwrap_or_else(|e| panic!("{}: does not parse back: {e}\n{text}", model.id))
}

/// The lines of `text` with the continuation lines of a broken formula (indented) joined to
/// the line they continue.
fn logical_lines(text: &str) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for line in text.lines() {
        match lines.last_mut() {
            Some(last) if line.starts_with(' ') && !last.is_empty() => {
                last.push(' ');
                last.push_str(line.trim_start());
            }
            _ => lines.push(line.to_string()),
        }
    }
    lines
}

/// The right-hand sides of the `τ₁ = …` (Unicode) or `tau1 = …` (plain) lines.
fn torques(text: &str) -> Vec<String> {
    logical_lines(text)
        .into_iter()
        .filter(|l| l.starts_with('τ') || l.starts_with("tau"))
        .filter_map(|l| l.split_once(" = ").map(|(_, rhs)| rhs.to_string()))
        .collect()
}

/// τ as derived, with the parameters' values put in for `--numeric` (exact).
fn exact_tau(model: &RobotModel, numeric: bool) -> Vec<Expr> {
    let t = tau_newton_euler(model);
    if numeric { t.iter().map(|e| with_parameter_values(model, e)).collect() } else { t }
}

/// Every number of `exact` beside the same place in `people` (the same form with its
/// numbers written for people).
fn number_pairs(exact: &Form, people: &Form, out: &mut Vec<(Rational, Form)>) {
    match (exact, people) {
        (Form::Num(r), other) => out.push((r.clone(), other.clone())),
        (Form::Sum(a), Form::Sum(b)) | (Form::Product(a), Form::Product(b)) => {
            assert_eq!(a.len(), b.len(), "writing numbers changes only numbers");
            a.iter().zip(b).for_each(|(x, y)| number_pairs(x, y, out));
        }
        (Form::Power(a, m), Form::Power(b, n)) => {
            assert_eq!(m, n);
            number_pairs(a, b, out);
        }
        (Form::Neg(a), Form::Neg(b)) | (Form::Call(_, a), Form::Call(_, b)) => number_pairs(a, b, out),
        (a, b) => assert_eq!(a, b, "writing numbers changes only numbers"),
    }
}

/// Decimal places of a decimal's text.
fn places(text: &str) -> i64 {
    text.split_once('.').map_or(0, |(_, f)| f.len() as i64)
}

fn significant(text: &str) -> usize {
    text.chars().filter(char::is_ascii_digit).collect::<String>().trim_start_matches('0').len()
}

#[test]
fn decimal_data_print_as_exact_decimals_that_parse_back_to_the_same_tau() {
    for (robot, numeric) in [("puma560", false), ("stanford-rrp", true), ("planar3r", true)] {
        let model = resolve(robot).expect("bundled");
        let exact = exact_tau(&model, numeric);
        let flag: &[&str] = if numeric { &["--numeric"] } else { &[] };
        // Plain output is exact: decimals written in full, and they read back as τ itself.
        let plain = nelab(&[&["derive", robot, "--format", "plain"], flag].concat());
        assert!(plain.contains('.'), "{robot}: decimal data print as decimals:\n{plain}");
        let printed = torques(&plain);
        assert_eq!(printed.len(), model.dof());
        if robot == "puma560" {
            // The example: 12428185949θ̈₁/8000000000 is 1.553523243625 θ̈₁.
            // In Craig's order M₁₁ θ̈₁ leads, its constant first: (1.553523243625 + …)*qdd1.
            assert!(printed[0].starts_with("(1.553523243625 + "), "{}", &printed[0][..80]);
            assert!(!plain.contains("/8000000000"), "no fraction of decimal data is left");
            continue; // six links: the parser's budget is for answers, not the PUMA's τ
        }
        for (k, (p, t)) in printed.iter().zip(&exact).enumerate() {
            assert_eq!(&read(&model, p), t, "{robot} τ{}: the printed decimals are not the exact τ", k + 1);
        }
        // Unicode with as many digits as the data have: no number is rounded, τ reads back.
        let unicode = nelab(&[&["derive", robot, "--digits", "30"], flag].concat());
        assert!(!unicode.contains("rounded"), "{unicode}");
        for (k, (p, t)) in torques(&unicode).iter().zip(&exact).enumerate() {
            assert_eq!(&read(&model, p), t, "{robot} τ{} (Unicode, 30 digits)", k + 1);
        }
    }
}

#[test]
fn the_three_json_spellings_are_exact_with_decimals() {
    for (robot, numeric) in [("stanford-rrp", true), ("planar2r-rods", true), ("planar3r", false)] {
        let model = resolve(robot).expect("bundled");
        let exact = exact_tau(&model, numeric);
        let flag: &[&str] = if numeric { &["--numeric"] } else { &[] };
        let doc: Value =
            serde_json::from_str(&nelab(&[&["derive", robot, "--format", "json"], flag].concat())).expect("json");
        for (k, t) in exact.iter().enumerate() {
            for spelling in ["plain", "unicode", "latex"] {
                let text = doc["tau"][k][spelling].as_str().expect("a string");
                assert_eq!(&read(&model, text), t, "{robot} τ{} {spelling}: {text}", k + 1);
            }
        }
    }
}

#[test]
fn digits_round_each_number_to_half_a_unit_of_its_last_place() {
    let arms = [
        (resolve("puma560").expect("bundled").first_links(3), false),
        (resolve("stanford-rrp").expect("bundled"), true),
    ];
    for (model, numeric) in &arms {
        for t in exact_tau(model, *numeric) {
            let exact = textbook(&t);
            for digits in [1, 2, 3, 4, 6, 9] {
                let (people, rounded) = exact.clone().with_numbers(Numbers::rounded(digits, 12));
                let mut pairs = Vec::new();
                number_pairs(&exact, &people, &mut pairs);
                let mut any_rounded = false;
                for (r, written) in pairs {
                    match written {
                        Form::Num(kept) => {
                            assert_eq!(kept, r);
                            // Kept as a fraction: an integer or a formula's small denominator.
                            let small = (1..=12)
                                .filter(|d| d % 5 != 0)
                                .any(|d: i128| (&r * &Rational::integer(d)).is_integer());
                            assert!(r.is_integer() || small, "{r} should be a decimal");
                        }
                        Form::Decimal(text) => {
                            let value = Rational::from_decimal(&text).expect("a decimal");
                            let error = (&value - &r).to_f64().abs();
                            let half_unit = 0.5 * 10f64.powi(-places(&text) as i32);
                            assert!(error <= half_unit * (1.0 + 1e-12), "{r} written {text} ({digits} digits)");
                            let integer_digits = text.split('.').next().map_or(0, |w| w.trim_start_matches('0').len());
                            assert!(
                                significant(&text) <= digits as usize || places(&text) == 0 && integer_digits > 0,
                                "{text} has more than {digits} significant digits"
                            );
                            any_rounded |= value != r;
                        }
                        other => panic!("a number became {other:?}"),
                    }
                }
                assert_eq!(rounded, any_rounded, "the rounded flag says whether a number was rounded");
            }
        }
    }
    // The header says so, with the digits asked for; the default is 4.
    let header = |args: &[&str]| nelab(args).lines().next().unwrap_or_default().to_string();
    assert!(header(&["derive", "puma560"]).contains("numbers rounded to 4 significant digits"));
    assert!(header(&["derive", "puma560", "--digits", "3"]).contains("numbers rounded to 3 significant digits"));
    assert!(!header(&["derive", "planar2r"]).contains("rounded"), "nothing to round in a closed form of symbols");
    let tau1 = &torques(&nelab(&["derive", "puma560", "--digits", "3"]))[0];
    assert!(tau1.starts_with("1.55 θ̈₁ "), "{}", &tau1[..60]);
}

#[test]
fn exact_prints_the_rationals_as_before() {
    for (robot, numeric) in [("puma560", false), ("stanford-rrp", true), ("planar2r-rods", false)] {
        let model = resolve(robot).expect("bundled");
        let exact = exact_tau(&model, numeric);
        let flag: &[&str] = if numeric { &["--numeric"] } else { &[] };
        let unicode = nelab(&[&["derive", robot, "--exact"], flag].concat());
        let plain = nelab(&[&["derive", robot, "--exact", "--format", "plain"], flag].concat());
        assert!(!unicode.contains("rounded"));
        for (k, t) in exact.iter().enumerate() {
            // The printers' own output, fractions and all (wide terms multiplied out to fit
            // 100 columns): the same τ, with no decimal in it.
            let shown = &torques(&unicode)[k];
            assert_eq!(read(&model, shown), *t, "{robot} τ{}", k + 1);
            assert!(!shown.chars().any(|c| c == '.'), "{robot} τ{}: a decimal in {shown}", k + 1);
            assert_eq!(torques(&plain)[k], textbook(t).plain(), "{robot} τ{}", k + 1);
        }
    }
    let puma = nelab(&["derive", "puma560", "--exact"]);
    assert!(puma.contains("τ₁ = 12428185949θ̈₁/8000000000"), "{}", &puma[..300]);
    // A closed form of symbols has only a formula's own numbers: --exact changes nothing.
    assert_eq!(nelab(&["derive", "planar2r-rods", "--exact"]), nelab(&["derive", "planar2r-rods"]));
    let tilted = nelab(&["derive", TILTED]);
    assert!(
        tilted.contains("θ̈₁/3") && tilted.contains("0.05 ("),
        "m l²/3 stays a fraction, d = 0.05 a decimal:\n{tilted}"
    );
    let clash = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["derive", "planar2r", "--exact", "--digits", "3"])
        .output()
        .expect("runs");
    assert_eq!(clash.status.code(), Some(2), "--exact and --digits contradict each other");
    for format in ["plain", "json", "rust"] {
        let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
            .args(["derive", "planar2r", "--digits", "3", "--format", format])
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(2), "--digits with --format {format}: exact formats are not rounded");
        assert!(String::from_utf8_lossy(&out.stderr).contains("--digits"));
    }
}

/// |τ printed − τ of the recursion| at 100 random states, against `tolerance(state)`.
fn agrees_with_the_recursion(model: &RobotModel, printed: &[Expr], tolerance: &dyn Fn(&JointState<f64>, usize) -> f64) {
    let mut rng = Rng::new(12);
    let robot = model.numeric();
    for case in 0..100 {
        let ranges: Vec<(f64, f64)> = model.links.iter().map(|l| l.qlim.unwrap_or((-3.0, 3.0))).collect();
        let state = random_state(&mut rng, &ranges);
        let expected = tau(&robot, &state);
        let env = model.env(&state);
        for (k, (p, n)) in printed.iter().zip(&expected).enumerate() {
            let value = p.eval_in(&env).expect("only joint variables are left");
            let bound = tolerance(&state, k);
            assert!(
                (value - n).abs() <= bound,
                "{} case {case} τ{}: printed {value}, recursion {n} (±{bound})",
                model.id,
                k + 1
            );
        }
    }
}

#[test]
fn numeric_evaluates_functions_of_constants() {
    let model = resolve(TILTED).expect("the fixture loads");
    // Symbolically the constant angles are there; --numeric --exact keeps them exact.
    let exact = nelab(&["derive", TILTED, "--numeric", "--exact", "--format", "plain"]);
    assert!(exact.contains("cos(3/10)") && exact.contains("sin(1/5)"), "{exact}");
    let symbolic = nelab(&["derive", TILTED]);
    assert!(
        symbolic.contains("cos(tilt)") && symbolic.contains("cos(0.2)") && symbolic.contains("0.05 ("),
        "{symbolic}"
    );
    // --numeric evaluates them: no function of a constant is left, only c₂, s₂.
    for format in ["plain", "unicode", "latex"] {
        let text = nelab(&["derive", TILTED, "--numeric", "--format", format]);
        for constant in ["cos(3/10)", "cos(0.3)", "sin(0.3)", "sin(1/5)", "cos(0.2)", "{3}{10}"] {
            assert!(!text.contains(constant), "{format}: {constant} left in\n{text}");
        }
    }
    // Plain is the f64 values' exact decimals: it agrees with the recursion to rounding.
    let plain: Vec<Expr> = torques(&nelab(&["derive", TILTED, "--numeric", "--format", "plain"]))
        .iter()
        .map(|t| read(&model, t))
        .collect();
    agrees_with_the_recursion(&model, &plain, &|_, _| 1e-9);
    // People's output, rounded to d digits: each coefficient within 5·10⁻ᵈ of its size, so τ
    // within that fraction of Σ|terms| (terms of the exact τ at the state; 3× for products of
    // two rounded numbers in a factored form).
    for digits in [3, 4, 8] {
        let text = nelab(&["derive", TILTED, "--numeric", "--digits", &digits.to_string()]);
        assert!(text.contains(&format!("rounded to {digits} significant digits")), "{text}");
        let printed: Vec<Expr> = torques(&text).iter().map(|t| read(&model, t)).collect();
        let relative = 3.0 * 5.0 * 10f64.powi(-digits);
        agrees_with_the_recursion(&model, &printed, &|state, k| {
            let env = model.env(state);
            let size: f64 = terms(&plain[k])
                .iter()
                .map(|t| {
                    let monomial = t.factors.iter().fold(Expr::one(), |m, (b, e)| m * b.powi(*e));
                    (t.coefficient.to_f64() * monomial.eval_in(&env).expect("bound")).abs()
                })
                .sum();
            relative * size + 1e-12
        });
    }
}

#[test]
fn numeric_closed_forms_of_the_bundled_arms_read_as_decimals() {
    // Paul's Stanford data and the PUMA's: no fraction of data, the values as the recursion's.
    for robot in ["stanford-rrp", "puma560"] {
        let text = nelab(&["derive", robot, "--numeric"]);
        assert!(text.contains("numbers rounded to 4 significant digits"), "{robot}");
        assert!(!text.chars().any(|c| c == '/'), "{robot}: a fraction is left:\n{text}");
    }
    let model = resolve("stanford-rrp").expect("bundled");
    let printed: Vec<Expr> = torques(&nelab(&["derive", "stanford-rrp", "--numeric", "--digits", "12"]))
        .iter()
        .map(|t| read(&model, t))
        .collect();
    agrees_with_the_recursion(&model, &printed, &|_, _| 1e-6);
}

/// Every bundled arm of at most three links.
fn small_arms() -> Vec<RobotModel> {
    BUNDLED.iter().map(|(id, _)| resolve(id).expect("bundled")).filter(|m| m.dof() <= 3).collect()
}

fn assert_formula(f: &Value, what: &str) {
    for spelling in ["plain", "unicode", "latex"] {
        assert!(f[spelling].as_str().is_some_and(|s| !s.is_empty()), "{what}: no {spelling} in {f}");
    }
}

fn assert_matrix(v: &Value, n: usize, what: &str) {
    let rows = v.as_array().unwrap_or_else(|| panic!("{what} missing"));
    assert_eq!(rows.len(), n, "{what}");
    for (i, row) in rows.iter().enumerate() {
        let row = row.as_array().expect("a row");
        assert_eq!(row.len(), n, "{what}");
        for (j, f) in row.iter().enumerate() {
            assert_formula(f, &format!("{what}[{i}][{j}]"));
        }
    }
}

#[test]
fn json_carries_every_field_of_every_form() {
    let arms = small_arms();
    assert!(arms.len() >= 7, "planar2r, planar2r-mdh, planar2r-rods, planar3r, stanford-rrp, cylindrical, cartesian");
    for model in &arms {
        let id = model.id.as_str();
        let n = model.dof();
        let doc = |extra: &[&str]| -> Value {
            serde_json::from_str(&nelab(&[&["derive", id, "--format", "json"], extra].concat())).expect("json")
        };
        let check_common = |d: &Value| {
            assert_eq!(d["robot"], id);
            assert_eq!(d["dof"], n);
            assert!(d["parameters"].is_array());
            let tau = d["tau"].as_array().expect("tau");
            assert_eq!(tau.len(), n);
            tau.iter().for_each(|f| assert_formula(f, &format!("{id} tau")));
        };
        check_common(&doc(&["--form", "tau"]));
        let mvg = doc(&["--form", "mvg", "--coriolis", "--christoffel"]);
        check_common(&mvg);
        assert_matrix(&mvg["M"], n, &format!("{id} M"));
        assert_matrix(&mvg["C"], n, &format!("{id} C"));
        for key in ["V", "G"] {
            let v = mvg[key].as_array().unwrap_or_else(|| panic!("{id} {key}"));
            assert_eq!(v.len(), n);
            v.iter().for_each(|f| assert_formula(f, &format!("{id} {key}")));
        }
        let gamma = mvg["Gamma"].as_array().expect("Gamma");
        assert_eq!(gamma.len(), n);
        gamma.iter().for_each(|g| assert_matrix(g, n, &format!("{id} Gamma")));
        // Without the flags, no C and no Γ (as in the other formats).
        let plain_mvg = doc(&["--form", "mvg"]);
        assert!(plain_mvg.get("C").is_none() && plain_mvg.get("Gamma").is_none());
        // --form trace: every step the plain format prints, with the same value.
        let trace = doc(&["--form", "trace"]);
        check_common(&trace);
        let lines: Vec<(String, String)> = nelab(&["derive", id, "--form", "trace", "--format", "plain"])
            .lines()
            .filter_map(|l| l.split_once(" = ").map(|(a, b)| (a.to_string(), b.to_string())))
            .collect();
        let steps = trace["steps"].as_array().expect("steps");
        assert_eq!(steps.len(), lines.len(), "{id}: every step");
        for (step, (name, value)) in steps.iter().zip(&lines) {
            assert_eq!(step["name"].as_str(), Some(name.as_str()));
            assert!(["initialization", "forward", "backward"].contains(&step["phase"].as_str().unwrap_or("")));
            let link = step["i"].as_u64().expect("i") as usize;
            assert!(link <= n + 1);
            assert!(step["frame"].as_u64().is_some() && step["quantity"].as_str().is_some());
            assert!(step["equation"].as_str().is_some_and(|e| !e.is_empty()), "{step}");
            assert!(step["formula"]["unicode"].as_str().is_some() && step["formula"]["latex"].as_str().is_some());
            let values: Vec<&Value> = match &step["value"] {
                Value::Array(v) => v.iter().collect(),
                one => vec![one],
            };
            values.iter().for_each(|f| assert_formula(f, &format!("{id} {name}")));
            let json_plain: Vec<&str> = values.iter().map(|f| f["plain"].as_str().unwrap_or("")).collect();
            let joined =
                if json_plain.len() == 1 { json_plain[0].to_string() } else { format!("[{}]", json_plain.join(", ")) };
            assert_eq!(&joined, value, "{id} {name}: JSON and plain disagree");
        }
        assert!(steps.iter().any(|s| s.get("substituted").is_some()), "{id}: the worked formulas");
    }
}

#[test]
fn closed_forms_with_numbers_read_like_a_textbook() {
    snapshot("derive_puma560", &nelab(&["derive", "puma560"]));
    snapshot("derive_stanford_rrp_numeric", &nelab(&["derive", "stanford-rrp", "--numeric"]));
    snapshot("derive_planar2r_rods_numeric", &nelab(&["derive", "planar2r-rods", "--numeric"]));
    let tilted = nelab(&["derive", TILTED, "--numeric"]);
    snapshot("derive_tilted_axis_2r_numeric", &tilted);
}
