//! Hostile and careless input (issue 15): nothing hangs, nothing blows up, nothing leaks.
//! Each reproduction of the issue is a case here: bounded algebra (exit 2 saying what was too
//! large), undefined values as input errors with a caret, unbounded reads refused, unwritable
//! output handled, and output that carries a reader's input only escaped.

mod common;

use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Wall-clock bound for one run: the algebra's budget is 1.5 s; the rest is slack for a
/// loaded machine (the budget, not this bound, is what keeps a run short).
const BOUND: Duration = Duration::from_secs(10);

fn nelab(args: &[&str]) -> Output {
    let start = Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs");
    assert!(start.elapsed() < BOUND, "nelab {} took {:?}", args.join(" "), start.elapsed());
    out
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Runs `nelab args`, which must fail as bad input does (exit 2, `error:`, no panic); its stderr.
fn fails(args: &[&str]) -> String {
    let out = nelab(args);
    let stderr = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "nelab {}:\n{stderr}", args.join(" "));
    assert!(stderr.starts_with("error:"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

/// A scratch folder of this test's own.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nelab-robustness-{name}-{}", std::process::id()));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).expect("a scratch folder");
    dir
}

fn nested(f: &str, levels: usize, inner: &str) -> String {
    format!("{}{inner}{}", format!("{f}(").repeat(levels), ")".repeat(levels))
}

/// A serial arm of `n` revolute links with ordinary data (two-digit values, diagonal inertia).
fn arm(n: usize) -> String {
    let mut file =
        String::from("name = \"arm\"\nconvention = \"standard\"\ngravity = [0, 0, \"-g\"]\n[parameters]\ng = 9.81\n");
    for k in 0..n {
        let alpha = ["pi/2", "0", "-pi/2"][k % 3];
        file.push_str(&format!(
            "[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0.{}\na = 0.{}\nalpha = \"{alpha}\"\nmass = 1.5\ncom = [0.1, 0.2, 0.3]\ninertia = {{ xx = 0.1, yy = 0.1, zz = 0.1 }}\n",
            k + 1,
            (k + 3) % 10
        ));
    }
    file
}

#[test]
fn nested_functions_are_evaluated_once_per_shared_node() {
    // tan(tan(…)) doubles its tree at every level: 2²⁰ nodes as a tree, 60 as a graph.
    let deep = nested("tan", 20, "q1");
    let err = fails(&["check", "planar2r", "--tau", "1", &deep]);
    assert!(err.contains("too large"), "{err}");
    // In the state and in a robot file the value is a number: evaluated over the graph, fast.
    let q = format!("{},0", nested("tan", 29, "0.1"));
    let out = nelab(&["trace", "planar2r", "--q", &q, "--format", "json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let mut x = 0.1f64;
    for _ in 0..29 {
        x = x.tan();
    }
    let q1 = json["q"][0].as_f64().expect("q1");
    assert!((q1 - x).abs() <= 1e-9 * x.abs().max(1.0), "q1 = {q1}, tan²⁹(0.1) = {x}");
    let dir = scratch("deep-file");
    let file = dir.join("deep.toml");
    fs::write(&file, arm(2).replace("a = 0.3", &format!("a = \"{}\"", nested("tan", 29, "0.1")))).expect("write");
    let out = nelab(&["show", file.to_str().expect("utf-8 path")]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("nodes written out) = "), "{}", text(&out.stdout));
}

#[test]
fn costly_algebra_stops_with_a_reason() {
    for (robot, answer) in [
        ("puma560", "s123456123456123456123456"),
        ("stanford-rrp", "tan(tan(s123))"),
        ("puma560", "sin(3q1+3q2+3q3+3q4+3q5+3q6)*sin(q1+q2+q3+q4+q5+q6)"),
        ("puma560", "sin(4q1+4q2+4q3+4q4+4q5+4q6)"),
        ("planar2r", "(q1+q2+qd1+qd2+qdd1+qdd2+l1+l2)^40"),
        // Found by `cargo fuzz`: it parses within the parser's budget into a sum of some
        // 100 000 terms, which the printers (unbounded, 54 s and 1 GB) could not lay out.
        ("puma560", "S3¹¹8234__c413333.8/C34122133441_4434/4__c41¹¹"),
    ] {
        let tau = if robot == "stanford-rrp" { "2" } else { "1" };
        let err = fails(&["check", robot, "--tau", tau, answer]);
        assert!(err.contains("too large"), "{answer}: {err}");
    }
}

#[test]
fn derive_on_many_links_finishes_or_says_why() {
    let dir = scratch("links");
    let path = |n: usize| {
        let file = dir.join(format!("arm{n}.toml"));
        fs::write(&file, arm(n)).expect("write");
        file.to_str().expect("utf-8 path").to_string()
    };
    let (seven, twelve) = (path(7), path(12));
    let out = nelab(&["derive", &path(3)]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("τ₃ = "));
    for args in
        [vec!["derive", &twelve], vec!["derive", &twelve, "--form", "mvg"], vec!["check", &twelve, "--tau", "1", "q1"]]
    {
        let err = fails(&args);
        assert!(err.contains("too large") && err.contains("hint:"), "{err}");
    }
    // Code for machines does not expand anything: any number of links.
    let out = nelab(&["derive", &twelve, "--format", "c"]);
    assert!(out.status.success() && text(&out.stdout).contains("out[11] = "), "{}", text(&out.stderr));
    let out = nelab(&["derive", &seven, "--format", "json"]);
    assert!(matches!(out.status.code(), Some(0 | 2)), "{}", text(&out.stderr));
}

#[test]
fn undefined_values_are_input_errors_with_a_caret() {
    for (answer, caret, words) in [
        ("sqrt(-1)", 0, "square root of a negative"),
        ("2 + tan(pi/2)", 4, "tan is undefined"),
        // An exact number of 262 145 digits: refused where its power is, before it is worked out.
        ("((10^64)^64)^64", 13, "too large to expand"),
        ("q1^-9223372036854775808", 3, "too large"),
        ("1..2", 2, "one decimal point"),
        ("1.2.3", 3, "one decimal point"),
    ] {
        let err = fails(&["check", "planar2r", "--tau", "1", answer]);
        assert!(err.contains(words), "{answer}: {err}");
        let caret_line = err.lines().find(|l| l.trim() == "^").unwrap_or_else(|| panic!("no caret: {err}"));
        assert_eq!(caret_line.find('^'), Some(2 + caret), "{answer}: {err}");
    }
}

#[test]
fn only_regular_files_of_bounded_size_are_read() {
    for args in [
        vec!["show", "/dev/zero"],
        vec!["show", "/dev/urandom"],
        vec!["show", "/tmp"],
        vec!["check", "planar2r", "--answers", "/dev/zero"],
    ] {
        let err = fails(&args);
        assert!(err.contains("not a regular file"), "{err}");
    }
    let dir = scratch("reads");
    let big = dir.join("big.toml");
    fs::write(&big, format!("# {}\n", "x".repeat(2 << 20))).expect("write");
    assert!(fails(&["show", big.to_str().expect("path")]).contains("larger than 1024 KiB"));
    if common::tool("mkfifo") {
        let fifo = dir.join("fifo.toml");
        assert!(Command::new("mkfifo").arg(&fifo).status().expect("mkfifo").success());
        assert!(fails(&["show", fifo.to_str().expect("path")]).contains("not a regular file"));
    }
    let sheet = dir.join("sheet.toml");
    fs::write(&sheet, "robot = \"/dev/zero\"\n[answers]\nw1 = \"[0, 0, qd1]\"\n").expect("write");
    let err = fails(&["check", "-", "--answers", sheet.to_str().expect("path")]);
    assert!(err.contains("neither a bundled robot nor a .toml file"), "{err}");
}

#[test]
fn a_sheets_robot_is_beside_the_sheet_and_never_echoed() {
    let dir = scratch("sheet");
    fs::create_dir_all(dir.join("class")).expect("a folder");
    fs::write(dir.join("class/arm.toml"), arm(2)).expect("write");
    let secret = dir.join("secret.toml");
    fs::write(&secret, "root:x:0:0:root:/root:/bin/bash\n").expect("write");
    let sheet = dir.join("class/sheet.toml");
    let answers = "[answers]\nw1 = \"[0, 0, qd1]\"\n";
    fs::write(&sheet, format!("robot = \"arm.toml\"\n{answers}")).expect("write");
    // Run from another folder: the robot is found beside the sheet.
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["check", "-", "--answers", sheet.to_str().expect("path")])
        .current_dir(std::env::temp_dir())
        .output()
        .expect("runs");
    // Found and checked (the verdict itself is not the point here).
    assert!(matches!(out.status.code(), Some(0 | 1)) && out.stderr.is_empty(), "{}", text(&out.stderr));
    for robot in ["../secret.toml", "../../../../etc/passwd"] {
        fs::write(&sheet, format!("robot = \"{robot}\"\n{answers}")).expect("write");
        let err = fails(&["check", "-", "--answers", sheet.to_str().expect("path")]);
        assert!(!err.contains("root:"), "the file's content is echoed: {err}");
    }
}

#[test]
fn unwritable_output_is_an_exit_status_not_a_panic() {
    let full = || fs::OpenOptions::new().write(true).open("/dev/full").expect("/dev/full");
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["trace", "nope"]).stderr(full()).output().expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let out =
        Command::new(env!("CARGO_BIN_EXE_nelab")).args(["trace", "puma560"]).stdout(full()).output().expect("runs");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("cannot write the output"), "{}", text(&out.stderr));
    // A reader that stops after one line (`| head -1`).
    let mut child = Command::new(env!("CARGO_BIN_EXE_nelab"))
        // 36 MB of numeric output: more than a pipe holds, and no time budget to run out under load.
        .args([
            "trajectory",
            "puma560",
            "--from",
            "0,0,0,0,0,0",
            "--to",
            "1,1,1,1,1,1",
            "--time",
            "1",
            "--steps",
            "100000",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let mut first = [0u8; 16];
    child.stdout.take().expect("stdout").read_exact(&mut first).expect("some output");
    let out = child.wait_with_output().expect("ends");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(!text(&out.stderr).contains("panicked"));
}

/// A robot file whose stem and parameter names are hostile to every target language.
fn hostile_robot(dir: &Path, stem: &str) -> PathBuf {
    let file = dir.join(format!("{stem}.toml"));
    let parameters = ["q", "def", "math", "fn", "int", "x0", "s1"];
    let mut text = String::from(
        "name = \"hostile\"\nconvention = \"standard\"\ngravity = [0, \"-g\", 0]\n[parameters]\ng = 9.81\n",
    );
    for (k, p) in parameters.iter().enumerate() {
        text.push_str(&format!("{p} = 0.{}\n", k + 1));
    }
    text.push_str("[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = \"q + x0\"\nalpha = 0\nmass = \"def + s1\"\ncom = [\"math\", 0, 0]\ninertia = { xx = 0, yy = 0, zz = \"fn\" }\n");
    text.push_str("[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = \"int\"\nalpha = 0\nmass = 1\ncom = [0.5, 0, 0]\ninertia = { xx = 0, yy = 0, zz = 0.1 }\n");
    fs::write(&file, text).expect("write");
    file
}

fn compiles(language: &str, dir: &Path, code: &str) {
    let (tool, source, args): (&str, &str, Vec<&str>) = match language {
        "c" => ("cc", "tau.c", vec!["-c", "-Wall", "-Werror", "-Wno-unused-variable", "-o", "tau.o", "tau.c"]),
        "rust" => ("rustc", "tau.rs", vec!["--crate-type", "lib", "--edition", "2021", "-o", "libtau.rlib", "tau.rs"]),
        _ => ("python3", "tau.py", vec!["-c", "import tau"]),
    };
    if !common::tool(tool) {
        return;
    }
    fs::write(dir.join(source), code).expect("write");
    let out = Command::new(tool).args(&args).current_dir(dir).output().expect("the compiler runs");
    assert!(out.status.success(), "{language} does not compile:\n{code}\n{}", text(&out.stderr));
}

#[test]
fn generated_code_is_safe_and_compiles_whatever_the_names() {
    let dir = scratch("codegen");
    for stem in ["2link", "my arm", "evil\nimport os; os.system('touch PWNED')\n#"] {
        let file = hostile_robot(&dir, stem);
        for language in ["python", "c", "rust"] {
            for form in ["tau", "mvg"] {
                let out = nelab(&["derive", file.to_str().expect("path"), "--format", language, "--form", form]);
                assert!(out.status.success(), "{stem} {language} {form}: {}", text(&out.stderr));
                let code = text(&out.stdout);
                assert!(!code.contains("\nimport os"), "the file name became code:\n{code}");
                let first: Vec<&str> = code.lines().take(2).collect();
                assert!(first.len() < 2 || first[0] != first[1], "{code}");
                let work = scratch(&format!("compile-{language}-{form}"));
                compiles(language, &work, &code);
                assert!(!work.join("PWNED").exists());
            }
        }
    }
}

#[test]
fn names_from_files_are_shown_not_obeyed() {
    let dir = scratch("names");
    let file = dir.join("arm.toml");
    let hostile =
        arm(1).replace("name = \"arm\"", "name = \"arm\\u001b]0;owned\\u0007\\u001b[2J <script>alert(1)</script>\"");
    fs::write(&file, hostile).expect("write");
    let path = file.to_str().expect("path");
    for args in [vec!["show", path], vec!["trace", path]] {
        let out = nelab(&args);
        assert!(out.status.success(), "{}", text(&out.stderr));
        let shown = text(&out.stdout);
        assert!(!shown.contains('\u{1b}') && !shown.contains('\u{7}'), "{shown:?}");
        assert!(shown.contains("\\u{1b}]0;owned"), "{shown}");
    }
    let out = nelab(&["trace", path, "--format", "markdown"]);
    let markdown = text(&out.stdout);
    assert!(markdown.contains("&lt;script&gt;") && !markdown.contains("<script>"), "{markdown}");
    let err = fails(&["check", "planar2r", "--tau", "1", "q1 \u{1b}[2J"]);
    assert!(!err.contains('\u{1b}') && err.contains("\\u{1b}"), "{err:?}");
}
