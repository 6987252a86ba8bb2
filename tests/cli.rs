//! The `nelab` binary as a user runs it: the listings, the trace in every format, the
//! state flags as people type them, and bad input, which must exit 2 with `error:` and a
//! hint on stderr, never a panic.

use serde_json::Value;
use std::io::{BufRead, BufReader};
use std::process::{Command, Output, Stdio};

fn nelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).expect("UTF-8 output")
}

/// Runs `nelab args`, which must succeed; its stdout.
fn ok(args: &[&str]) -> String {
    let out = nelab(args);
    let stderr = text(&out.stderr);
    assert!(out.status.success(), "nelab {} exited {:?}:\n{stderr}", args.join(" "), out.status.code());
    assert!(!stderr.contains("panicked"), "{stderr}");
    text(&out.stdout)
}

/// Runs `nelab args`, which must fail as bad input does: exit 2, `error:` on stderr, no
/// panic, nothing on stdout. Its stderr.
fn fails(args: &[&str]) -> String {
    let out = nelab(args);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "nelab {}:\n{stderr}", args.join(" "));
    assert!(stderr.starts_with("error:"), "nelab {}:\n{stderr}", args.join(" "));
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(out.stdout.is_empty(), "stdout: {}", text(&out.stdout));
    stderr
}

/// `nelab trace ARGS --format json`, parsed.
fn trace_json(args: &[&str]) -> Value {
    let mut all = vec!["trace"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "json"]);
    serde_json::from_str(&ok(&all)).unwrap_or_else(|e| panic!("nelab {}: not JSON: {e}", all.join(" ")))
}

fn numbers(v: &Value) -> Vec<f64> {
    v.as_array().unwrap_or_else(|| panic!("not an array: {v}")).iter().map(|x| x.as_f64().expect("a number")).collect()
}

fn tau(args: &[&str]) -> Vec<f64> {
    numbers(&trace_json(args)["tau"])
}

fn assert_close(found: &[f64], expected: &[f64], what: &str) {
    assert_eq!(found.len(), expected.len(), "{what}: {found:?} vs {expected:?}");
    for (f, e) in found.iter().zip(expected) {
        assert!((f - e).abs() <= 1e-9 * (1.0 + e.abs()), "{what}: {found:?} vs {expected:?}");
    }
}

/// The planar 2R arm's parameters, as in `robots/planar2r.toml`.
#[derive(Clone, Copy)]
struct Arm {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
}

const PLANAR2R: Arm = Arm { l1: 1.0, l2: 0.8, m1: 2.0, m2: 1.5, g: 9.81 };

/// Craig's Example 6.6 closed form.
fn craig(arm: Arm, q: [f64; 2], qd: [f64; 2], qdd: [f64; 2]) -> [f64; 2] {
    let Arm { l1, l2, m1, m2, g } = arm;
    let (c1, c2, s2, c12) = (q[0].cos(), q[1].cos(), q[1].sin(), (q[0] + q[1]).cos());
    let tau1 =
        m2 * l2 * l2 * (qdd[0] + qdd[1]) + m2 * l1 * l2 * c2 * (2.0 * qdd[0] + qdd[1]) + (m1 + m2) * l1 * l1 * qdd[0]
            - m2 * l1 * l2 * s2 * qd[1] * qd[1]
            - 2.0 * m2 * l1 * l2 * s2 * qd[0] * qd[1]
            + m2 * l2 * g * c12
            + (m1 + m2) * l1 * g * c1;
    let tau2 = m2 * l1 * l2 * c2 * qdd[0]
        + m2 * l1 * l2 * s2 * qd[0] * qd[0]
        + m2 * l2 * g * c12
        + m2 * l2 * l2 * (qdd[0] + qdd[1]);
    [tau1, tau2]
}

/// The default state of `robots/planar2r.toml`.
const Q: [f64; 2] = [std::f64::consts::FRAC_PI_6, std::f64::consts::FRAC_PI_4];
const QD: [f64; 2] = [0.5, -0.3];
const QDD: [f64; 2] = [0.1, 0.2];

// ---------------------------------------------------------------------------------------
// Listings.

#[test]
fn robots_lists_every_bundled_robot_with_its_joints() {
    let out = ok(&["robots"]);
    let expected = [
        ("planar2r", "RR"),
        ("planar2r-mdh", "RR"),
        ("planar2r-rods", "RR"),
        ("planar3r", "RRR"),
        ("stanford", "RRPRRR"),
        ("stanford-rrp", "RRP"),
        ("puma560", "RRRRRR"),
        ("puma560-mdh", "RRRRRR"),
        ("scara", "RRPR"),
        ("cylindrical", "RPP"),
        ("cartesian", "PPP"),
    ];
    let rows: Vec<Vec<&str>> = out.lines().skip(1).map(|l| l.split_whitespace().collect()).collect();
    assert_eq!(rows.len(), expected.len(), "{out}");
    for (id, joints) in expected {
        let row = rows.iter().find(|r| r.first() == Some(&id)).unwrap_or_else(|| panic!("no `{id}` in\n{out}"));
        assert!(row.contains(&joints), "`{id}` should list joints {joints}: {row:?}");
        assert!(row.iter().any(|w| *w == "standard" || *w == "modified"), "no convention for {id}: {row:?}");
    }
}

#[test]
fn show_stanford_prints_the_dh_table_and_the_link_5_warning() {
    let out = ok(&["show", "stanford"]);
    assert!(out.contains("DH table"), "{out}");
    let table: Vec<&str> = out.lines().skip_while(|l| *l != "DH table").skip(2).take_while(|l| !l.is_empty()).collect();
    assert_eq!(table.len(), 6, "six DH rows:\n{out}");
    let kinds: Vec<&str> = table.iter().map(|row| row.split_whitespace().nth(1).unwrap_or("")).collect();
    assert_eq!(kinds, ["revolute", "revolute", "prismatic", "revolute", "revolute", "revolute"]);
    assert!(table[2].contains("q3"), "the prismatic joint's d is q3: {}", table[2]);
    let warnings = out.split("\nwarnings\n").nth(1).expect("a warnings section");
    let link5: Vec<&str> = warnings.lines().filter(|l| l.contains("link 5:")).collect();
    assert!(link5.iter().any(|w| w.contains("triangle inequality")), "{warnings}");
}

// ---------------------------------------------------------------------------------------
// The trace, in JSON, against Craig's closed form.

#[test]
fn trace_json_has_the_spec_fields() {
    let json = trace_json(&["planar2r"]);
    assert_eq!(json["robot"], "planar2r");
    assert_eq!(json["convention"], "standard");
    assert_eq!(json["dof"], 2);
    assert_eq!(json["parameters"]["l2"], 0.8);
    assert_close(&numbers(&json["gravity"]), &[0.0, -9.81, 0.0], "gravity");
    assert_close(&numbers(&json["q"]), &Q, "q");
    assert_close(&numbers(&json["qd"]), &QD, "qd");
    assert_close(&numbers(&json["qdd"]), &QDD, "qdd");
    let links = json["links"].as_array().expect("links");
    assert_eq!(links.len(), 2);
    for (k, link) in links.iter().enumerate() {
        assert_eq!(link["i"], k + 1);
        assert_eq!(link["joint"], "revolute");
        let r = link["R"].as_array().expect("R");
        assert!(r.len() == 3 && r.iter().all(|row| numbers(row).len() == 3), "R is 3×3: {r:?}");
        for field in ["p", "w", "wd", "vd", "vcd", "F", "N", "f", "n"] {
            assert_eq!(numbers(&link[field]).len(), 3, "links[{k}].{field}");
        }
        assert_eq!(link["tau"].as_f64(), json["tau"][k].as_f64(), "links[{k}].tau");
    }
}

#[test]
fn trace_tau_agrees_with_craigs_closed_form() {
    assert_close(&tau(&["planar2r"]), &craig(PLANAR2R, Q, QD, QDD), "default state");
    assert_close(&tau(&["planar2r-mdh"]), &craig(PLANAR2R, Q, QD, QDD), "modified DH");
}

#[test]
fn state_flags_as_people_type_them() {
    let zero = [0.0, 0.0];
    let (q, qd, qdd) = ([-0.5, 0.2], [0.3, -1.0], [2.0, 0.5]);
    let found = tau(&["planar2r", "--q", "-0.5,0.2", "--qd", "0.3,-1", "--qdd", "2, 0.5"]);
    assert_close(&found, &craig(PLANAR2R, q, qd, qdd), "--q -0.5,0.2");
    let found = tau(&["planar2r", "--q", "pi/4,0", "--qd", "0,0", "--qdd", "0,0"]);
    assert_close(&found, &craig(PLANAR2R, [std::f64::consts::FRAC_PI_4, 0.0], zero, zero), "--q pi/4,0");
    let q_of = |args: &[&str]| numbers(&trace_json(args)["q"]);
    let degrees = q_of(&["planar2r", "--q", "30,45", "--deg"]);
    assert_close(&degrees, &q_of(&["planar2r", "--q", "pi/6,pi/4"]), "--deg");
    assert_close(&degrees, &Q, "--deg");
    assert_close(&tau(&["planar2r", "--q", "30,45", "--deg"]), &tau(&["planar2r", "--q", "pi/6,pi/4"]), "--deg");
}

#[test]
fn set_overrides_a_parameter_as_the_closed_form_says() {
    let heavier = Arm { m2: 3.0, ..PLANAR2R };
    assert_close(&tau(&["planar2r", "--set", "m2=3"]), &craig(heavier, Q, QD, QDD), "--set m2=3");
    let json = trace_json(&["planar2r", "--set", "m2=3", "--set", "l1=1/2"]);
    assert_eq!(json["parameters"]["m2"], 3.0);
    let both = Arm { m2: 3.0, l1: 0.5, ..PLANAR2R };
    assert_close(&numbers(&json["tau"]), &craig(both, Q, QD, QDD), "--set twice");
}

#[test]
fn zero_gravity_gives_the_notes_initial_acceleration() {
    let json = trace_json(&["planar2r", "--gravity", "0,0,0"]);
    assert_close(&numbers(&json["gravity"]), &[0.0; 3], "gravity");
    assert_close(&numbers(&json["tau"]), &craig(Arm { g: 0.0, ..PLANAR2R }, Q, QD, QDD), "tau with g = 0");
    // v̇0 = 0, so link 1's frame (at the elbow, l1 along x1) has only the
    // centripetal and tangential accelerations of the joint-1 rotation.
    let l1 = PLANAR2R.l1;
    let vd1 = numbers(&json["links"][0]["vd"]);
    assert_close(&vd1, &[-l1 * QD[0] * QD[0], l1 * QDD[0], 0.0], "vd1 with v̇0 = 0");
    // With gravity, v̇0 = −g = [0, g, 0] in {0}, seen in {1}: Rᵀ [0, g, 0].
    let vd1 = numbers(&trace_json(&["planar2r"])["links"][0]["vd"]);
    let (c, s, g) = (Q[0].cos(), Q[0].sin(), PLANAR2R.g);
    assert_close(&vd1, &[-l1 * QD[0] * QD[0] + s * g, l1 * QDD[0] + c * g, 0.0], "vd1 with gravity");
}

#[test]
fn tip_force_and_moment_reach_the_joints() {
    let still = ["planar2r", "--q", "0,0", "--qd", "0,0", "--qdd", "0,0", "--gravity", "0,0,0"];
    assert_close(&tau(&still), &[0.0, 0.0], "no load");
    let mut pushed = still.to_vec();
    pushed.extend_from_slice(&["--tip-force", "0,1,0"]);
    let with_force = tau(&pushed);
    assert!(with_force.iter().all(|t| t.abs() > 1e-6), "--tip-force changes tau: {with_force:?}");
    let mut turned = still.to_vec();
    turned.extend_from_slice(&["--tip-moment", "0,0,1"]);
    // A moment about z, which every joint axis is parallel to, loads each joint by it.
    assert_close(&tau(&turned), &[1.0, 1.0], "--tip-moment 0,0,1");
    let json = trace_json(&pushed);
    assert!(numbers(&json["links"][1]["f"]).iter().any(|f| f.abs() > 1e-6), "f at joint 2 carries the load");
}

// ---------------------------------------------------------------------------------------
// Bad input: exit 2, `error:`, a hint, no panic.

#[test]
fn an_unknown_robot_names_the_near_one() {
    let err = fails(&["trace", "planr2r"]);
    assert!(err.contains("did you mean `planar2r`"), "{err}");
    let err = fails(&["show", "no/such/robot.toml"]);
    assert!(err.contains("no/such/robot.toml"), "{err}");
}

#[test]
fn a_wrong_number_of_values_says_how_many() {
    let err = fails(&["trace", "planar2r", "--q", "1,2,3"]);
    assert!(err.contains("--q") && err.contains("3 values") && err.contains('2'), "{err}");
    assert!(err.contains("hint:"), "{err}");
    let err = fails(&["trace", "planar2r", "--gravity", "0,-9.81"]);
    assert!(err.contains("--gravity") && err.contains("3 components"), "{err}");
}

#[test]
fn a_bad_expression_shows_a_caret() {
    let err = fails(&["trace", "planar2r", "--q", "pi/4,2*/1"]);
    assert!(err.starts_with("error: --q:"), "{err}");
    let lines: Vec<&str> = err.lines().collect();
    let input = lines.iter().position(|l| l.trim() == "pi/4,2*/1").unwrap_or_else(|| panic!("no input in\n{err}"));
    let caret = lines.get(input + 1).and_then(|l| l.find('^')).unwrap_or_else(|| panic!("no caret in\n{err}"));
    assert_eq!(lines[input].chars().nth(caret), Some('/'), "the caret is under the second `/`:\n{err}");
    assert_eq!(lines[input].find('/').map(|first| first < caret), Some(true), "{err}");
    assert!(err.contains("hint:"), "{err}");
    let err = fails(&["trace", "planar2r", "--q", "pi/4,q1"]);
    assert!(err.contains("q1"), "{err}");
    let err = fails(&["trace", "planar2r", "--qd", "sqrt(-1),0"]);
    assert!(err.contains("--qd"), "{err}");
}

#[test]
fn set_rejects_unknown_names_and_unphysical_values() {
    let err = fails(&["trace", "planar2r", "--set", "nosuch=1"]);
    assert!(err.contains("nosuch") && err.contains("m1"), "lists the parameters: {err}");
    let err = fails(&["trace", "planar2r", "--set", "m=1"]);
    assert!(err.contains("did you mean"), "{err}");
    let err = fails(&["trace", "planar2r", "--set", "m1=-1"]);
    assert!(err.contains("negative"), "{err}");
    let err = fails(&["show", "planar2r", "--set", "m1"]);
    assert!(err.contains("NAME=VALUE"), "{err}");
}

#[test]
fn unknown_flags_and_formats_are_usage_errors() {
    let err = fails(&["trace", "planar2r", "--bogus"]);
    assert!(err.contains("--bogus"), "{err}");
    let err = fails(&["trace", "planar2r", "--format", "yaml"]);
    assert!(err.contains("yaml") && err.contains("json"), "names the allowed formats: {err}");
    fails(&["frobnicate", "planar2r"]);
}

#[test]
fn a_broken_robot_file_is_reported_with_its_place() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/invalid/unknown_link_key.toml");
    let err = fails(&["show", path]);
    assert!(err.contains("unknown_link_key.toml:11:1: links[1].mas: unknown key"), "{err}");
    assert!(err.contains("did you mean `mass`"), "{err}");
}

// ---------------------------------------------------------------------------------------
// The other formats.

/// Characters as a terminal shows them: combining marks (U+0300–U+036F) take no column.
fn columns(line: &str) -> usize {
    line.chars().filter(|c| !('\u{300}'..='\u{36f}').contains(c)).count()
}

#[test]
fn table_lines_fit_in_100_columns() {
    let mut long = Vec::new();
    for (robot, _) in nelab::robot::BUNDLED {
        let out = ok(&["trace", robot, "--format", "table"]);
        assert!(out.lines().count() > 10, "{robot}: {out}");
        long.extend(out.lines().filter(|l| columns(l) > 100).map(|l| format!("{robot}: {} columns: {l}", columns(l))));
    }
    assert!(long.is_empty(), "lines wider than 100 columns:\n{}", long.join("\n"));
}

/// Every `{` closed in order (`\{` and `\}` are text), every `\begin{x}` closed by `\end{x}`.
fn check_latex(tex: &str) -> Result<(), String> {
    let mut depth = 0i64;
    let mut chars = tex.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\\' => {
                chars.next_if(|c| matches!(c, '{' | '}' | '\\'));
            }
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        if depth < 0 {
            return Err("a `}` closes nothing".into());
        }
    }
    if depth != 0 {
        return Err(format!("{depth} `{{` never closed"));
    }
    let mut open: Vec<&str> = Vec::new();
    for (k, _) in tex.match_indices('\\') {
        let rest = &tex[k + 1..];
        let name = |r: &'static str| rest.strip_prefix(r).and_then(|r| r.split('}').next());
        if let Some(name) = name("begin{") {
            open.push(name);
        } else if let Some(name) = name("end{")
            && open.pop() != Some(name)
        {
            return Err(format!("\\end{{{name}}} does not match"));
        }
    }
    if open.is_empty() { Ok(()) } else { Err(format!("never ended: {open:?}")) }
}

#[test]
fn latex_has_balanced_braces_and_environments() {
    for robot in ["planar2r", "stanford", "puma560-mdh"] {
        let tex = ok(&["trace", robot, "--format", "latex"]);
        assert!(tex.contains("\\begin{"), "{robot}: no environment");
        if let Err(e) = check_latex(&tex) {
            panic!("{robot}: {e}\n{tex}");
        }
    }
    assert!(check_latex("\\begin{a}{\\}}\\end{a}").is_ok());
    assert!(check_latex("\\begin{a}\\end{b}").is_err() && check_latex("{").is_err());
}

/// The Markdown tables: runs of `|` lines whose second line is a `|---|` separator.
fn markdown_tables(md: &str) -> usize {
    let lines: Vec<&str> = md.lines().collect();
    (0..lines.len())
        .filter(|&k| {
            let starts = k == 0 || !lines[k - 1].trim_start().starts_with('|');
            let header = lines[k].trim_start().starts_with('|');
            let rule = lines.get(k + 1).is_some_and(|l| l.trim_start().starts_with("|-") || l.contains("|:-"));
            starts && header && rule
        })
        .count()
}

#[test]
fn markdown_has_a_table_per_iteration() {
    for (robot, n) in [("planar2r", 2), ("puma560", 6), ("cartesian", 3)] {
        let md = ok(&["trace", robot, "--format", "markdown"]);
        let sections: Vec<&str> = md.split("\n## ").skip(1).collect();
        let iterations: Vec<&str> = sections.iter().copied().filter(|s| s.contains("iteration, i = ")).collect();
        let forward = iterations.iter().filter(|s| s.starts_with("Forward")).count();
        let backward = iterations.iter().filter(|s| s.starts_with("Backward")).count();
        assert_eq!((forward, backward), (n, n), "{robot}: the forward and backward iterations\n{md}");
        for section in iterations.iter().chain(sections.iter().filter(|s| s.starts_with("Initialization"))) {
            assert_eq!(
                markdown_tables(section),
                1,
                "{robot}: one table in `## {}`",
                section.lines().next().unwrap_or("")
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Pipes.

/// A robot file of `n` planar links, written to the test's scratch folder.
fn long_arm(n: usize) -> String {
    let link = "[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = 0.1\nalpha = 0\nmass = 1\n";
    let text = format!("name = \"long arm\"\nconvention = \"standard\"\ngravity = [0, -9.81, 0]\n{}", link.repeat(n));
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("long_arm_{n}.toml"));
    std::fs::write(&path, text).expect("a scratch file");
    path.display().to_string()
}

#[test]
fn a_reader_that_stops_early_is_not_an_error() {
    // 200 links: far more output than a pipe holds, so the writes after the reader has
    // gone fail with a broken pipe (puma560's whole trace would fit in the pipe).
    let arm = long_arm(200);
    for (robot, format) in [(arm.as_str(), "table"), (arm.as_str(), "json"), ("puma560", "table")] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_nelab"))
            .args(["trace", robot, "--format", format])
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("the binary runs");
        let mut first = String::new();
        let mut reader = BufReader::new(child.stdout.take().expect("stdout"));
        reader.read_line(&mut first).expect("one line");
        assert!(!first.is_empty(), "{robot} {format}");
        drop(reader);
        let out = child.wait_with_output().expect("the binary ends");
        let stderr = text(&out.stderr);
        assert!(!stderr.contains("error:") && !stderr.contains("panicked"), "{robot} {format}: {stderr}");
        assert_eq!(out.status.code(), Some(0), "{robot} {format}: {stderr}");
    }
    assert!(ok(&["trace", &arm, "--format", "table"]).len() > 1 << 17, "the long arm's trace outgrows a pipe");
}

#[test]
fn numbers_typed_for_a_numeric_run_are_f64_as_written() {
    // No exact rational is needed: 1e-39 and 17 significant digits are read as f64 and printed
    // back unchanged (read as text: serde_json's default float parsing is not correctly rounded).
    let out = ok(&["trace", "planar2r", "--q", "1e-39,1e-30", "--qd", "0.30929618394737326,0", "--format", "json"]);
    let field = |name: &str| {
        let from = out.find(&format!("\"{name}\": [")).unwrap_or_else(|| panic!("no {name} in {out}"));
        let rest = &out[from..];
        rest[..rest.find(']').expect("closed")].split_whitespace().collect::<String>()
    };
    assert_eq!(field("q"), "\"q\":[1e-39,1e-30", "{out}");
    let qd: f64 = field("qd").trim_start_matches("\"qd\":[").split(',').next().unwrap().parse().unwrap();
    assert_eq!(qd, "0.30929618394737326".parse::<f64>().unwrap());
}
