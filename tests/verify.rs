//! `verify`: a student's dump against the recursion. A right dump passes; a dump written by
//! each mistaken recursion is stopped at the quantity the slip first corrupts (by the slip's
//! definition: the equation it changes) and named; a dump wrong in τ only names τ and the
//! state; bad files exit 2 with their line.

mod common;

use nelab::batch::links_json;
use nelab::dynamics::{JointState, Mistake, Robot, trace_with};
use nelab::i18n::Lang;
use nelab::teach::verify::{read_answers, verify};
use std::process::Command;

fn robot(id: &str) -> Robot<f64> {
    nelab::robot::resolve(id).unwrap().numeric()
}

fn state(n: usize) -> JointState<f64> {
    let pick = |v: [f64; 6]| v[..n].to_vec();
    JointState {
        q: pick([0.3, -0.7, 0.9, 0.4, -1.1, 0.6]),
        qd: pick([1.2, -0.8, 0.5, 1.5, -1.3, 0.7]),
        qdd: pick([0.4, 1.1, -0.9, 0.6, 0.8, -1.4]),
    }
}

/// What a student's program that makes `mistake` prints: `trace --format json`'s fields.
fn dump(robot: &Robot<f64>, s: &JointState<f64>, mistake: Mistake) -> String {
    let t = trace_with(robot, s, mistake);
    serde_json::json!({"q": s.q, "qd": s.qd, "qdd": s.qdd, "tau": t.tau, "links": links_json(robot, &t)}).to_string()
}

/// Each slip, an arm where it shows, and where the notes' recursion first feels it.
fn cases() -> Vec<(Mistake, &'static str, &'static str, &'static str)> {
    vec![
        // (11): ω of the first joint whose axis is not z₀ (PUMA joint 2, α₁ = π/2).
        (Mistake::BaseAxis, "puma560", "w", "(11)"),
        // (13): the levers in {i} crossed with ω, ω̇ in {i−1}.
        (Mistake::MixedFrames, "puma560", "vd", "(13)"),
        // (19): Euler's equation, first met at link n in the backward iterations.
        (Mistake::OmegaZeroInEuler, "puma560", "N", "(19)"),
        // (20): the tip load enters the force balance of link n.
        (Mistake::TipSign, "puma560", "f", "(20)"),
        // (16): v̇ of the Stanford arm's prismatic joint 3.
        (Mistake::NoPrismaticCoriolis, "stanford", "vd", "(16)"),
        // (13) at i = 1: v̇₀ = ±g enters the first link's acceleration.
        (Mistake::GravitySign, "puma560", "vd", "(13)"),
        (Mistake::NoGravity, "puma560", "vd", "(13)"),
        // (17): the centre of mass's acceleration.
        (Mistake::ComFrame, "puma560", "vcd", "(17)"),
        // (19): N with the inertia about the joint, first at link n.
        (Mistake::InertiaAboutJoint, "puma560", "N", "(19)"),
        // (12) without ω × θ̇ Ẑ: ω̇ of the first joint whose axis is not parallel to the one before.
        (Mistake::NoOmegaCrossAxis, "puma560", "wd", "(12)"),
    ]
}

fn arm(id: &str, mistake: Mistake) -> Robot<f64> {
    let mut r = robot(id);
    if mistake == Mistake::TipSign {
        r.tip.force = nalgebra::Vector3::new(3.0, -2.0, 5.0);
    }
    r
}

#[test]
fn a_right_dump_passes() {
    for id in ["planar2r", "planar2r-mdh", "puma560", "puma560-mdh", "stanford", "cylindrical", "scara"] {
        let r = robot(id);
        let s = state(r.dof());
        let answers = read_answers(&dump(&r, &s, Mistake::None), r.dof(), r.convention, Lang::En).unwrap();
        let v = verify(&r, &answers, 1e-6);
        assert_eq!(v[0].difference, None, "{id}");
        assert_eq!(v[0].compared, r.dof() * 11, "{id}: R, p, 8 quantities and τ per link");
    }
}

#[test]
fn each_mistaken_recursion_is_caught_where_it_first_shows_and_named() {
    for (mistake, id, key, equation) in cases() {
        let r = arm(id, mistake);
        let s = state(r.dof());
        let answers = read_answers(&dump(&r, &s, mistake), r.dof(), r.convention, Lang::En).unwrap();
        let v = verify(&r, &answers, 1e-6);
        let d = v[0].difference.as_ref().unwrap_or_else(|| panic!("{mistake:?} on {id} passed"));
        assert_eq!((d.field.key, d.equation.as_str()), (key, equation), "{mistake:?} on {id}: {d:?}");
        assert_eq!(d.mistakes, vec![mistake], "{mistake:?} on {id}: {d:?}");
        // The numbers shown are the ones compared: expected is the right recursion's.
        let right = nelab::dynamics::trace(&r, &s);
        assert_eq!(Some(d.expected.clone()), nelab::batch::link_field(&right, d.field.link, key));
        assert_ne!(d.given.iter().map(|x| x.unwrap()).collect::<Vec<_>>(), d.expected);
    }
}

#[test]
fn the_slips_land_on_the_links_their_definitions_say() {
    let link_of = |mistake| {
        let (_, id, ..) = cases().into_iter().find(|c| c.0 == mistake).unwrap();
        let r = arm(id, mistake);
        let s = state(r.dof());
        verify(&r, &read_answers(&dump(&r, &s, mistake), r.dof(), r.convention, Lang::En).unwrap(), 1e-6)[0]
            .difference
            .as_ref()
            .unwrap()
            .field
            .link
    };
    assert_eq!(link_of(Mistake::BaseAxis), 2, "joint 1 turns about z₀ anyway");
    assert_eq!(link_of(Mistake::GravitySign), 1);
    assert_eq!(link_of(Mistake::NoGravity), 1);
    assert_eq!(link_of(Mistake::NoPrismaticCoriolis), 3, "the Stanford arm's prismatic joint");
    assert_eq!(link_of(Mistake::TipSign), 6);
    assert_eq!(link_of(Mistake::OmegaZeroInEuler), 6, "backward iterations start at n");
}

#[test]
fn a_dump_wrong_in_tau_only_names_tau_and_the_state() {
    let r = robot("planar2r");
    let right = state(2);
    let mut other = right.clone();
    other.q = vec![1.0, -0.2];
    let wrong = nelab::dynamics::tau_with(&r, &other, Mistake::GravitySign);
    let good = nelab::dynamics::tau(&r, &right);
    let row = |s: &JointState<f64>, tau: &[f64]| {
        let all: Vec<String> = s.q.iter().chain(&s.qd).chain(&s.qdd).chain(tau).map(|x| format!("{x:?}")).collect();
        all.join(",")
    };
    let file = format!("q1,q2,qd1,qd2,qdd1,qdd2,tau1,tau2\n{}\n{}\n", row(&right, &good), row(&other, &wrong));
    let v = verify(&r, &read_answers(&file, 2, r.convention, Lang::En).unwrap(), 1e-6);
    assert_eq!(v[0].difference, None);
    let d = v[1].difference.as_ref().unwrap();
    assert_eq!(v[1].line, 3);
    assert_eq!(v[1].state, other);
    assert_eq!((d.field.key, d.field.link, d.equation.as_str()), ("tau", 2, "(22)"));
    assert_eq!(d.mistakes, vec![Mistake::GravitySign]);

    let path = std::env::temp_dir().join(format!("nelab-verify-{}.csv", std::process::id()));
    std::fs::write(&path, &file).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["verify", "planar2r"]).arg(&path).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("state 2 (line 3): q = [1, -0.2]"), "{text}");
    assert!(text.contains("differs at τ₂ (tau2, equation (22))"), "{text}");
    assert!(text.contains("gravity with the wrong sign"), "{text}");
    assert!(text.contains("1 of 2 states match"), "{text}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn a_small_error_within_the_tolerance_passes_and_beyond_it_does_not() {
    let r = robot("puma560");
    let s = state(6);
    let tau = nelab::dynamics::tau(&r, &s);
    let answer = |scale: f64| {
        let mut t = tau.clone();
        t[1] *= scale;
        let text = serde_json::json!({"q": s.q, "qd": s.qd, "qdd": s.qdd, "tau": t}).to_string();
        verify(&r, &read_answers(&text, 6, r.convention, Lang::En).unwrap(), 1e-6)[0].difference.clone()
    };
    assert_eq!(answer(1.0 + 5e-7), None);
    let d = answer(1.0 + 5e-6).expect("5e-6 relative is beyond 1e-6");
    assert_eq!(d.field.name(r.convention), "tau2");
    assert_eq!(d.mistakes, vec![]);
}

#[test]
fn bad_files_exit_2_with_the_line() {
    let cases = [
        ("q1,q2,qd1,qd2,qdd1,qdd2,tau1\n0,0,0,0,0,0,1\n0,0,0,0,0,0,nan\n", ":3:13:", "not a finite number"),
        ("q1,q2,qd1,qd2,qdd1,qdd2,tau9\n", ":1:25:", "unknown column `tau9`"),
        ("q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0\n", ":2:1:", "no quantity to compare"),
        ("q1,q2,qd1,qd2,qdd1,qdd2,tau1\n0,0,0,0,0,0\n", ":2:", "6 fields"),
        (
            "{\"q\":[0,0],\"qd\":[0,0],\"qdd\":[0,0],\"tau\":[1,2]}\n{\"q\":[0,0],\"qd\":[0],\"qdd\":[0,0],\"tau\":[1,2]}\n",
            ":2:1:",
            "`qd` has 1 numbers",
        ),
        ("{\"q\":[0,0],\"qd\":[0,0],\"qdd\":[0,0],\n\"tau\":[1,2],,}\n", ":2:13:", "key must be a string"),
        ("{\"q\":[0,0],\"qd\":[0,0],\"qdd\":[0,0],\"torque\":[1,2]}\n", ":1:1:", "unknown key `torque`"),
        ("", ":1:1:", "empty"),
    ];
    let path = std::env::temp_dir().join(format!("nelab-verify-bad-{}.txt", std::process::id()));
    for (text, place, message) in cases {
        std::fs::write(&path, text).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["verify", "planar2r"]).arg(&path).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{text}: {stderr}");
        assert!(stderr.starts_with(&format!("error: {}{place}", path.display())), "{text}: {stderr}");
        assert!(stderr.contains(message), "{text}: {stderr}");
        assert!(!stderr.contains("panicked"));
    }
    std::fs::remove_file(&path).ok();
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["verify", "planar2r", "/dev/zero"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
}

/// Writes a student program's dump to `csv` and runs `nelab verify puma560` on it: the exit
/// `code` and a report that `says` so; when it passes, every one of the 3 states matches all 54
/// quantities.
fn verify_dump(csv: &std::path::Path, dump: &[u8], code: i32, says: &str) {
    std::fs::write(csv, dump).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["verify", "puma560"]).arg(csv).output().unwrap();
    let report = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(code), "{}: {report}", csv.display());
    assert!(report.contains(says), "{}: {report}", csv.display());
    if code == 0 {
        assert!(report.contains("ok: the 54 quantities given match\n  the same at states 1–3"), "{report}");
    }
}

/// The shipped student program (examples/student_newton_euler.py, plain Python, written from
/// the notes without nelab) passes on every quantity; with v̇₀ = +g it is named.
#[test]
fn the_python_example_passes_and_its_gravity_slip_is_named() {
    if !common::tool("python3") {
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/student_newton_euler.py");
    let source = std::fs::read_to_string(script).unwrap();
    let dir = std::env::temp_dir().join(format!("nelab-example-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text, code, says) in [
        ("right.py", source.clone(), 0, "3 of 3 states match"),
        ("slip.py", source.replace("scale(-1.0, GRAVITY)  #", "GRAVITY  #"), 1, "gravity with the wrong sign"),
    ] {
        assert_ne!(text.len(), 0);
        let path = dir.join(name);
        std::fs::write(&path, &text).unwrap();
        let dump = Command::new("python3").arg(&path).output().unwrap();
        assert!(dump.status.success(), "{}", String::from_utf8_lossy(&dump.stderr));
        verify_dump(&dir.join(format!("{name}.csv")), &dump.stdout, code, says);
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// The shipped Octave/MATLAB program (examples/student_newton_euler.m), run by Octave, passes
/// on every quantity; with v̇₀ = +g it is named.
#[test]
fn the_octave_example_passes_and_its_gravity_slip_is_named() {
    if !common::tool("octave") {
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/student_newton_euler.m");
    let source = std::fs::read_to_string(script).unwrap();
    let slip = source.replace("vd = -g;", "vd = g;");
    assert_ne!(slip, source, "the program sets v̇₀ = −g where the test expects it");
    for (name, text, code, says) in
        [("right", source.clone(), 0, "3 of 3 states match"), ("slip", slip, 1, "gravity with the wrong sign")]
    {
        let dir = std::env::temp_dir().join(format!("nelab-octave-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("student_newton_euler.m"), &text).unwrap();
        let dump = Command::new("octave")
            .args(["--traditional", "--no-gui", "--no-window-system", "--quiet", "--eval", "student_newton_euler"])
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(dump.status.success(), "{}", String::from_utf8_lossy(&dump.stderr));
        verify_dump(&dir.join("mine.csv"), &dump.stdout, code, says);
        std::fs::remove_dir_all(&dir).ok();
    }
}

fn run_verify(robot: &str, name: &str, text: &str, lang: &str) -> (Option<i32>, String, String) {
    let path = common::scratch(name, text);
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["verify", robot])
        .arg(&path)
        .env("LC_ALL", lang)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// PUMA 560's ω and ω̇ by (11) and (12), written here from the notes (standard DH,
/// ⁱ⁻¹Rᵢ = Rz(θᵢ) Rx(αᵢ)), with or without (12)'s term ⁱ⁻¹ωᵢ₋₁ × θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁: a CSV row of
/// w1_x … wd6_z after the state.
fn puma_forward_row(s: &JointState<f64>, with_cross: bool) -> String {
    use nalgebra::{Matrix3, Vector3};
    let alpha = [
        std::f64::consts::FRAC_PI_2,
        0.0,
        -std::f64::consts::FRAC_PI_2,
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        0.0,
    ];
    let z = Vector3::z();
    let (mut w, mut wd) = (Vector3::zeros(), Vector3::zeros());
    let mut values: Vec<f64> = s.q.iter().chain(&s.qd).chain(&s.qdd).copied().collect();
    let mut ws = Vec::new();
    for (i, alpha_i) in alpha.iter().enumerate() {
        let (ct, st, ca, sa) = (s.q[i].cos(), s.q[i].sin(), alpha_i.cos(), alpha_i.sin());
        let r = Matrix3::new(ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0.0, sa, ca);
        let rate = z * s.qd[i];
        let spin = if with_cross { w.cross(&rate) } else { Vector3::zeros() };
        let (w_i, wd_i) = (r.transpose() * (w + rate), r.transpose() * (wd + z * s.qdd[i] + spin));
        ws.push((w_i, wd_i));
        (w, wd) = (w_i, wd_i);
    }
    for (w_i, wd_i) in &ws {
        values.extend(w_i.iter().chain(wd_i.iter()));
    }
    let row: Vec<String> = values.iter().map(|x| format!("{x:?}")).collect();
    row.join(",")
}

fn puma_forward_header() -> String {
    let mut names: Vec<String> =
        ["q", "qd", "qdd"].iter().flat_map(|p| (1..=6).map(move |i| format!("{p}{i}"))).collect();
    for i in 1..=6 {
        for key in ["w", "wd"] {
            names.extend(["x", "y", "z"].map(|c| format!("{key}{i}_{c}")));
        }
    }
    names.join(",")
}

/// The most common slip on a non-planar arm, planted by a recursion written in this test: the
/// report names it, shows (12) with nelab's operands, the difference, and says it once for the
/// states it repeats at.
#[test]
fn the_dropped_omega_cross_axis_term_of_12_is_named_with_the_equation_and_its_operands() {
    let states = [
        state(6),
        JointState { q: vec![0.5, 0.2, -0.4, 0.1, 0.9, -0.3], ..state(6) },
        JointState { qd: vec![0.4; 6], ..state(6) },
    ];
    let right = format!("{}\n{}\n", puma_forward_header(), puma_forward_row(&states[0], true));
    let (code, out, err) = run_verify("puma560", "forward-right.csv", &right, "C");
    assert_eq!(code, Some(0), "the recursion written here is right: {out}{err}");
    let rows: Vec<String> = states.iter().map(|s| puma_forward_row(s, false)).collect();
    let text = format!("{}\n{}\n", puma_forward_header(), rows.join("\n"));
    let r = robot("puma560");
    let v = verify(&r, &read_answers(&text, 6, r.convention, Lang::En).unwrap(), 1e-6);
    for verdict in &v {
        let d = verdict.difference.as_ref().expect("the slip shows");
        assert_eq!((d.field.key, d.field.link, d.equation.as_str()), ("wd", 2, "(12)"));
        assert_eq!(d.mistakes, vec![Mistake::NoOmegaCrossAxis]);
    }
    let (code, out, _) = run_verify("puma560", "forward-slip.csv", &text, "C");
    assert_eq!(code, Some(1), "{out}");
    for says in [
        "differs at ²ω̇₂ (wd2, equation (12)), after 3 that match",
        "²ω̇₂ = ²R₁(¹ω̇₁ + θ̈₂ ¹Ẑ₁ + ¹ω₁ × θ̇₂ ¹Ẑ₁)",
        "with nelab's ²R₁ = ",
        "θ̇₂ = -0.8",
        "difference [",
        "this is what the recursion gives with equation (12) without its term ⁱ⁻¹ωᵢ₋₁ × θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁",
        "the same at states 1–3",
        "0 of 3 states match",
    ] {
        assert!(out.contains(says), "`{says}` missing from\n{out}");
    }
    assert_eq!(out.matches("differs at").count(), 1, "one report for the three states:\n{out}");
    // The difference is given − expected: (12)'s missing term, ²R₁ (¹ω₁ × θ̇₂ ¹Ẑ₁), negated.
    let (code, pt, _) = run_verify("puma560", "forward-slip-pt.csv", &text, "pt_BR.UTF-8");
    assert_eq!(code, Some(1));
    let english = common::foreign(&pt, Lang::Pt);
    assert!(english.is_empty(), "English words {english:?} in\n{pt}");
    assert!(pt.contains("difere em ²ω̇₂") && pt.contains("o mesmo nos estados 1–3"), "{pt}");
}

/// ²ω₂ written in {1}, the notes' ¹ω₂ = ¹ω₁ + θ̇₂ ¹Ẑ₁ = [0, θ̇₁, θ̇₂] of the PUMA (α₁ = π/2):
/// named as `check` names it.
#[test]
fn a_value_written_in_the_neighbouring_frame_is_named() {
    let s = state(6);
    let (qd1, qd2) = (s.qd[0], s.qd[1]);
    let state: Vec<String> = s.q.iter().chain(&s.qd).chain(&s.qdd).map(|x| format!("{x:?}")).collect();
    let header =
        "q1 q2 q3 q4 q5 q6 qd1 qd2 qd3 qd4 qd5 qd6 qdd1 qdd2 qdd3 qdd4 qdd5 qdd6 w1_x w1_y w1_z w2_x w2_y w2_z";
    let text = format!("{header}\n{} 0 {qd1:?} 0 0 {qd1:?} {qd2:?}\n", state.join(" "));
    let (code, out, err) = run_verify("puma560", "neighbour.txt", &text, "C");
    assert_eq!(code, Some(1), "{out}{err}");
    assert!(out.contains("differs at ²ω₂ (w2, equation (11)), after 1 that match"), "{out}");
    assert!(out.contains("this is ²ω₂ written in {1}: multiply by ²R₁"), "{out}");
}

/// SPEC §2: commas, semicolons, tabs or spaces (Octave's `save -ascii` with a header and `#`
/// comments), `tau1` or `tau_1`; errors say what separates columns and name the line.
#[test]
fn every_separator_of_spec_2_and_both_tau_spellings_are_read() {
    let r = robot("planar2r");
    let s = state(2);
    let tau = nelab::dynamics::tau(&r, &s);
    // τ of Craig's Example 6.6, written out independently of the library.
    let craig = common::craig_example_6_6(1.0, 0.8, 2.0, 1.5, 9.81, &s);
    common::assert_close(&tau, &craig, 1e-12, || "planar2r is Craig's Example 6.6".into());
    let values: Vec<String> = s.q.iter().chain(&s.qd).chain(&craig).chain(&s.qdd).map(|x| format!("{x:?}")).collect();
    for (separator, tau_name) in [(",", "tau"), (";", "tau_"), ("\t", "tau"), (" ", "tau_"), ("   ", "tau")] {
        let header = ["q1", "q2", "qd1", "qd2", &format!("{tau_name}1"), &format!("{tau_name}2"), "qdd1", "qdd2"]
            .join(separator);
        let text = format!("# Created by Octave\n{header}\n{}\n", values.join(separator));
        let (code, out, err) = run_verify("planar2r", "sep.txt", &text, "C");
        assert_eq!(code, Some(0), "{separator:?} {tau_name}: {out}{err}");
        assert!(out.contains("1 of 1 states match"), "{out}");
    }
    let (code, _, err) = run_verify("planar2r", "ragged.txt", "q1 q2 qd1 qd2 qdd1 qdd2 tau1\n0 0 0 0 0 0\n", "C");
    assert_eq!(code, Some(2));
    assert!(
        err.contains(":2:") && err.contains("columns are separated by commas, semicolons, tabs or spaces"),
        "{err}"
    );
}

/// Columns in the notes' names pass for a six-link arm (`f0_x` = ⁰f₀ is link 1's force at
/// joint 1); the link-indexed spelling that names no frame of the arm is refused with the new name.
#[test]
fn the_notes_names_are_read_and_the_link_indexed_spelling_is_refused_with_the_new_name() {
    let r = robot("puma560");
    let s = state(6);
    let t = nelab::dynamics::trace(&r, &s);
    let links = links_json(&r, &t);
    let mut header: Vec<String> =
        ["q", "qd", "qdd"].iter().flat_map(|p| (1..=6).map(move |i| format!("{p}{i}"))).collect();
    let mut row: Vec<f64> = s.q.iter().chain(&s.qd).chain(&s.qdd).copied().collect();
    for i in 1..=6 {
        for key in ["f", "n"] {
            // The JSON's links[i].f is ⁱ⁻¹fᵢ₋₁ (SPEC §2): the column of frame i − 1.
            header.extend(["x", "y", "z"].map(|c| format!("{key}{}_{c}", i - 1)));
            row.extend(links[i - 1][key].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()));
        }
    }
    let line: Vec<String> = row.iter().map(|x| format!("{x:?}")).collect();
    let text = format!("{}\n{}\n", header.join(","), line.join(","));
    let (code, out, err) = run_verify("puma560", "notes-names.csv", &text, "C");
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains("ok: the 12 quantities given match"), "{out}");
    let old = text.replace("n5_z", "n6_z");
    let (code, _, err) = run_verify("puma560", "old-names.csv", &old, "C");
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("column `n6_z` is named by link, not by frame: write `n5_z`"), "{err}");
}
