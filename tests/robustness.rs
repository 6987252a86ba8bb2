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

/// Wall-clock bound for one run, against a hang only: the algebra's budget is counted in
/// units (20 million, 1–2 s idle, several seconds on a busy machine) and its clock guard is
/// 60 s; the budget, not this bound, is what keeps a run short.
const BOUND: Duration = Duration::from_secs(90);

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
    // Seven links need more than the 20 million units: on any machine, under any load.
    let err = fails(&["derive", &seven, "--format", "json"]);
    assert!(err.contains("more than 20000000 steps"), "{err}");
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
    // R12 (issue 27): Rust's prelude (`let None = …` is a pattern), C's and Python's.
    let parameters = ["q", "def", "math", "fn", "int", "x0", "s1", "None", "Some", "Ok", "Err", "NULL", "M_E", "len"];
    let mut text = String::from(
        "name = \"hostile\"\nconvention = \"standard\"\ngravity = [0, \"-g\", 0]\n[parameters]\ng = 9.81\n",
    );
    for (k, p) in parameters.iter().enumerate() {
        text.push_str(&format!("{p} = 0.{}\n", k + 11));
    }
    text.push_str("[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = \"q + x0\"\nalpha = 0\nmass = \"def + s1\"\ncom = [\"math\", 0, 0]\ninertia = { xx = 0, yy = 0, zz = \"fn\" }\n");
    text.push_str("[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = \"int\"\nalpha = 0\nmass = \"1 + None + Some + Ok + Err + NULL + M_E + len\"\ncom = [0.5, 0, 0]\ninertia = { xx = 0, yy = 0, zz = 0.1 }\n");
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

// Issue 27: the same answer on any machine, and nothing unbounded.

/// `nelab args` beside `2 × cores` spinning threads of this process, with no wall-clock bound:
/// the answer must not depend on how fast the machine is.
fn nelab_loaded(args: &[&str]) -> Output {
    use std::sync::atomic::{AtomicBool, Ordering};
    let busy = std::thread::available_parallelism().map_or(2, std::num::NonZeroUsize::get) * 2;
    let stop = AtomicBool::new(false);
    std::thread::scope(|scope| {
        for _ in 0..busy {
            scope.spawn(|| {
                let mut x = 1u64;
                while !stop.load(Ordering::Relaxed) {
                    x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
                }
            });
        }
        let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs");
        stop.store(true, Ordering::Relaxed);
        out
    })
}

#[test]
fn work_limits_give_the_idle_answer_on_a_loaded_machine() {
    let dir = scratch("loaded");
    let path = |n: usize| {
        let file = dir.join(format!("arm{n}.toml"));
        fs::write(&file, arm(n)).expect("write");
        file.to_str().expect("utf-8 path").to_string()
    };
    let (six, seven) = (path(6), path(7));
    // Six links take about 6 million of the 20 million units (about 1 s idle, several seconds
    // beside busy threads); seven links need more than 20 million, two thirds of a check of
    // puma560's τ₁ (6.7 million) is spent deciding that `q1` is not it.
    for (args, status) in [
        (vec!["derive", six.as_str()], 0),
        (vec!["derive", seven.as_str(), "--format", "json"], 2),
        (vec!["check", "puma560", "--tau", "1", "q1", "--format", "json"], 1),
    ] {
        let idle = Command::new(env!("CARGO_BIN_EXE_nelab")).args(&args).output().expect("runs");
        let loaded = nelab_loaded(&args);
        let what = args.join(" ");
        assert_eq!(idle.status.code(), Some(status), "{what} idle: {}", text(&idle.stderr));
        assert_eq!(loaded.status.code(), Some(status), "{what} loaded: {}", text(&loaded.stderr));
        assert_eq!(text(&loaded.stdout), text(&idle.stdout), "{what}: another answer under load");
        assert_eq!(text(&loaded.stderr), text(&idle.stderr), "{what}: another message under load");
        if status == 2 {
            let err = text(&loaded.stderr);
            assert!(err.contains("too large") && err.contains("20000000 steps"), "{err}");
        }
    }
}

#[test]
fn the_units_a_derive_spends_are_the_same_in_every_run() {
    use nelab::symbolic::budget::{Limits, spent, within};
    // Each run in a fresh thread: a fresh table of expressions, as a new process has.
    let run = |args: &'static [&'static str]| {
        std::thread::spawn(move || {
            let cli = <nelab::cli::Cli as clap::Parser>::parse_from(args);
            let before = spent();
            let all = Limits { work: u64::MAX / 4, time: Duration::from_secs(3600) };
            let mut out = Vec::new();
            let ok = within(all, || nelab::cli::run(cli.command.as_ref().expect("a command"), &mut out).is_ok());
            (spent() - before, ok, out)
        })
        .join()
        .expect("the run ends")
    };
    // The biggest bundled derive: its units, far under the limit of 20 million.
    let args: &[&str] = &["nelab", "derive", "puma560", "--form", "mvg"];
    let (first, second) = (run(args), run(args));
    assert_eq!(first.1, Ok(true));
    assert_eq!(first.0, second.0, "the same derive spent other units");
    assert_eq!(first.2, second.2);
    assert!(first.0 > 100_000 && first.0 < 2_000_000, "puma560 --form mvg spent {} units", first.0);
}

/// `x` written with 17 significant digits, as CAD exports and `repr` of NumPy's values write it.
fn seventeen(x: f64) -> String {
    if x == 0.0 {
        return "0.0".into();
    }
    let decimals = usize::try_from(16 - x.abs().log10().floor() as i64).unwrap_or(0);
    format!("{x:.decimals$}")
}

/// A random arm of 1–3 links whose every number is written with 17 digits: α, θ multiples of
/// π/2, lengths and masses short decimals, centres of mass thirds of them (no short decimal).
fn seventeen_digit_arm(rng: &mut common::Rng, k: usize) -> String {
    use std::f64::consts::{FRAC_PI_2, PI};
    let convention = ["standard", "modified"][k % 2];
    let mut file =
        format!("name = \"arm {k}\"\nconvention = \"{convention}\"\ngravity = [0, 0, {}]\n", seventeen(-9.81));
    let short = |rng: &mut common::Rng| (1 + rng.index(999)) as f64 / 1000.0;
    for _ in 0..=rng.index(3) {
        let prismatic = rng.coin();
        let alpha = [0.0, FRAC_PI_2, -FRAC_PI_2, PI][rng.index(4)];
        let theta = [0.0, FRAC_PI_2, -FRAC_PI_2][rng.index(3)];
        let (a, d, mass) = (short(rng), if rng.coin() { short(rng) } else { 0.0 }, 5.0 * short(rng));
        let com: Vec<String> = (0..3).map(|_| seventeen(short(rng) / 3.0)).collect();
        let inertia: Vec<String> = (0..3).map(|_| seventeen(short(rng) / 10.0)).collect();
        file.push_str(&format!(
            "[[links]]\njoint = \"{}\"\ntheta = {}\nd = {}\na = {}\nalpha = {}\nmass = {}\ncom = [{}]\ninertia = {{ xx = {}, yy = {}, zz = {} }}\n",
            if prismatic { "prismatic" } else { "revolute" },
            seventeen(theta),
            seventeen(d),
            seventeen(a),
            seventeen(alpha),
            seventeen(mass),
            com.join(", "),
            inertia[0],
            inertia[1],
            inertia[2],
        ));
    }
    file
}

#[test]
fn every_small_arm_with_seventeen_digit_data_derives_within_the_limit() {
    let dir = scratch("seventeen");
    let mut rng = common::Rng::new(27);
    let mut kinds = std::collections::BTreeSet::new();
    for k in 0..50 {
        let source = seventeen_digit_arm(&mut rng, k);
        kinds
            .extend(source.lines().filter(|l| l.starts_with("joint") || l.starts_with("convention")).map(String::from));
        let file = dir.join(format!("arm{k}.toml"));
        fs::write(&file, &source).expect("write");
        let out = nelab(&["derive", file.to_str().expect("path")]);
        assert_eq!(out.status.code(), Some(0), "{source}\n{}", text(&out.stderr));
        assert!(text(&out.stdout).contains("τ₁ = "), "{}", text(&out.stdout));
        // α and θ multiples of π/2 read as π/2: the notice names each.
        assert!(!source.contains("1.5707963267948966") || text(&out.stderr).contains("π/2"), "{source}");
    }
    assert_eq!(kinds.len(), 4, "both conventions and both joint types: {kinds:?}");
}

#[test]
fn floats_that_mean_exact_values_are_read_as_them_with_a_notice() {
    let dir = scratch("exact");
    let write = |folder: &str, alpha: &str, a: &str| {
        fs::create_dir_all(dir.join(folder)).expect("a folder");
        let file = dir.join(folder).join("arm.toml");
        let source =
            arm(2).replace("alpha = \"pi/2\"", &format!("alpha = {alpha}")).replace("a = 0.3", &format!("a = {a}"));
        fs::write(&file, source).expect("write");
        file.to_str().expect("path").to_string()
    };
    let doubles = write("doubles", "1.5707963267948966", "0.29999999999999999");
    let exact = write("exact", "\"pi/2\"", "0.3");
    let derive = |file: &str, extra: &[&str], lang: &str| {
        let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
            .args(["derive", file])
            .args(extra)
            .env("LC_ALL", lang)
            .output()
            .expect("runs");
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        (text(&out.stdout), text(&out.stderr))
    };
    let (read, notice) = derive(&doubles, &[], "C");
    let (written, quiet) = derive(&exact, &[], "C");
    assert_eq!(read, written, "π/2 and 0.3 written as doubles give another closed form");
    assert!(quiet.is_empty(), "{quiet}");
    assert!(notice.contains("notice: links[1].alpha = 1.5707963267948966 read as π/2"), "{notice}");
    assert!(
        notice.contains("links[1].a = 0.29999999999999999 read as 0.3") && notice.contains("--literal"),
        "{notice}"
    );
    let (_, aviso) = derive(&doubles, &[], "pt_BR.UTF-8");
    assert!(aviso.contains("aviso: links[1].alpha = 1.5707963267948966 lido como π/2"), "{aviso}");
    // --literal keeps the numbers as written: cos α is then not 0, and the form is another.
    let (literal, silent) = derive(&doubles, &["--literal"], "C");
    assert!(silent.is_empty(), "{silent}");
    assert_ne!(literal, written);
}

#[test]
fn plot_and_trajectory_steps_are_bounded_and_say_so() {
    let dir = scratch("steps");
    let svg = dir.join("tau.svg");
    let svg = svg.to_str().expect("path");
    let plot =
        |steps: &'static str| vec!["plot", "planar2r", "--from", "0,0", "--to", "1,1", "--steps", steps, "-o", svg];
    // R1 (capacity overflow, exit 101), R2 (SIGABRT asking for 104 GB), R3 (a million samples).
    for steps in ["18446744073709551615", "1000000000", "3000000", "10001"] {
        let err = fails(&plot(steps));
        assert!(err.contains("more than the 10000 samples") && err.contains("--steps 10000 or fewer"), "{err}");
    }
    assert!(!Path::new(svg).exists(), "a refused figure was written");
    let out = nelab(&plot("10000"));
    assert!(out.status.success() && text(&out.stdout).contains("(10000 samples, 2 joints)"), "{}", text(&out.stderr));
    // R7: days of output.
    let err = fails(&["trajectory", "planar2r", "--from", "0,0", "--to", "1,1", "--steps", "1000000000000"]);
    assert!(err.contains("more than the 1000000 rows"), "{err}");
    // The bounds are in --help.
    for command in ["plot", "trajectory"] {
        let help = text(&nelab(&[command, "--help"]).stdout);
        assert!(help.contains("1000000") && help.contains("10000"), "{command} --help: {help}");
    }
    let help = text(&nelab(&["batch", "--help"]).stdout);
    assert!(help.contains("at most 4 per core"), "{help}");
}

#[test]
fn moves_and_rows_whose_numbers_overflow_are_refused() {
    // R5: q₁ − q₀ beyond a double, or T so short that q̈ is.
    for args in [
        vec!["trajectory", "planar2r", "--from", "-1e308,0", "--to", "1e308,1"],
        vec!["trajectory", "planar2r", "--from", "0,0", "--to", "1,1", "--time", "1e-300"],
    ] {
        let err = fails(&args);
        assert!(err.contains("too large for a double") && err.contains("hint:"), "{err}");
    }
    // A move that stays finite is nelab's own output, and batch reads it back.
    let rows = nelab(&["trajectory", "planar2r", "--from", "-1e150,0", "--to", "1e150,1", "--time", "1e-3"]);
    assert!(rows.status.success(), "{}", text(&rows.stderr));
    assert!(!text(&rows.stdout).contains("NaN") && !text(&rows.stdout).contains("inf"));
    // R6: finite rows whose τ overflows are an error at their line, not NaN with exit 0.
    let mut child = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["batch", "planar2r", "--format", "json"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let input = "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,1,1,0,0\n0.1,0,0,1e200,1e200,0,0\n";
    std::io::Write::write_all(&mut child.stdin.take().expect("stdin"), input.as_bytes()).expect("write");
    let out = child.wait_with_output().expect("ends");
    let err = text(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("<stdin>:3:1: τ1 is not a finite number"), "{err}");
    assert!(!text(&out.stdout).contains("null"), "{}", text(&out.stdout));
}

#[test]
fn batch_threads_are_bounded() {
    // R4: ten thousand threads for one row took more than 20 s.
    let dir = scratch("jobs");
    let rows = dir.join("rows.csv");
    fs::write(&rows, "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0.5,0.1,0,0,0,0\n").expect("write");
    let rows = rows.to_str().expect("path");
    let err = fails(&["batch", "planar2r", rows, "--jobs", "10000"]);
    let cores = std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get);
    assert!(err.contains(&format!("give --jobs {} or fewer", 4 * cores)), "{err}");
    let out = nelab(&["batch", "planar2r", rows, "--jobs", &(4 * cores).to_string()]);
    assert!(out.status.success() && text(&out.stdout).starts_with("t,tau1,tau2\n0.0,"), "{}", text(&out.stderr));
}

#[test]
fn a_figure_is_written_only_to_a_regular_file() {
    // R8: a FIFO blocked the writer forever.
    if !common::tool("mkfifo") {
        return;
    }
    let dir = scratch("fifo-out");
    let fifo = dir.join("tau.svg");
    assert!(Command::new("mkfifo").arg(&fifo).status().expect("mkfifo").success());
    for output in [fifo.to_str().expect("path"), "/dev/null", dir.to_str().expect("path")] {
        let err = fails(&["plot", "planar2r", "--from", "0,0", "--to", "1,1", "-o", output]);
        assert!(err.contains("is not a regular file"), "{err}");
    }
}

#[test]
fn names_from_files_are_escaped_in_every_format() {
    let dir = scratch("file-names");
    // R11: ESC and BEL in the file's name; R19: a Markdown link in the robot's name.
    let file = dir.join("arm\u{1b}]0;owned\u{7}.toml");
    let link = "[click](javascript:alert(1)) *x* `y`";
    fs::write(&file, arm(1).replace("name = \"arm\"", &format!("name = \"{link}\""))).expect("write");
    let path = file.to_str().expect("path");
    let svg = dir.join("tau\u{1b}[2J.svg");
    let svg = svg.to_str().expect("path");
    for args in [
        vec!["derive", path],
        vec!["derive", path, "--format", "latex"],
        vec!["trace", path, "--format", "latex"],
        vec!["trace", path, "--format", "markdown"],
        vec!["trace", path],
        vec!["plot", path, "--from", "0", "--to", "1", "-o", svg],
    ] {
        let out = nelab(&args);
        assert!(out.status.success(), "{}: {}", args.join(" "), text(&out.stderr));
        let shown = text(&out.stdout);
        assert!(!shown.contains('\u{1b}') && !shown.contains('\u{7}'), "{}: {shown:?}", args.join(" "));
        assert!(shown.contains("u{1b}") || shown.contains(r"u\{1b\}"), "{}: {shown}", args.join(" "));
    }
    let markdown = text(&nelab(&["trace", path, "--format", "markdown"]).stdout);
    assert!(markdown.contains(r"\[click\](javascript:alert(1)) \*x\* \`y\`"), "{markdown}");
    let latex = text(&nelab(&["trace", path, "--format", "latex"]).stdout);
    assert!(latex.contains(r"arm\textbackslash{}u\{1b\}]0;owned\textbackslash{}u\{7\}"), "{latex}");
}

#[test]
fn a_failing_pager_falls_back_to_printing() {
    // R10: a pager that is not found, fails or is killed showed nothing, and exit 0.
    if !common::tool("tmux") {
        return;
    }
    let last = "forward";
    for (k, pager) in ["nelab-no-such-pager", "false", "kill -9 $$"].iter().enumerate() {
        let session = format!("nelab-pager-{}-{k}", std::process::id());
        let script = format!(
            "PAGER='{pager}' LC_ALL=C {} lesson {last}; echo \"exit=$?\"; sleep 30",
            env!("CARGO_BIN_EXE_nelab")
        );
        let started = Command::new("tmux")
            .args(["new-session", "-d", "-s", &session, "-x", "80", "-y", "24", &script])
            .status()
            .expect("tmux");
        assert!(started.success());
        let mut screen = String::new();
        for _ in 0..100 {
            std::thread::sleep(Duration::from_millis(100));
            let out =
                Command::new("tmux").args(["capture-pane", "-p", "-S", "-", "-t", &session]).output().expect("tmux");
            screen = text(&out.stdout);
            if screen.contains("exit=") {
                break;
            }
        }
        let _ = Command::new("tmux").args(["kill-session", "-t", &session]).status();
        assert!(screen.contains("exit=0"), "{pager}: {screen}");
        assert!(screen.contains(&format!("the pager `{pager}` failed")), "{pager}: {screen}");
        assert!(screen.contains("Forward iterations"), "{pager}: the lesson is not shown:\n{screen}");
    }
}

/// Runs `nelab args` with `stdin`: exit 0, or 2 with `error:`; never a panic, a signal or a
/// control character of the input echoed.
fn survives(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let mut input = child.stdin.take().expect("stdin");
    let stdin = stdin.to_vec();
    let writer = std::thread::spawn(move || std::io::Write::write_all(&mut input, &stdin));
    let out = child.wait_with_output().expect("ends");
    let _ = writer.join();
    let (what, err) = (args.join(" "), text(&out.stderr));
    assert!(matches!(out.status.code(), Some(0 | 2)), "{what}: {:?}\n{err}", out.status);
    assert!(!err.contains("panicked") && !err.contains('\u{1b}'), "{what}: {err}");
    assert!(out.status.success() || err.starts_with("error:"), "{what}: {err}");
    out
}

#[test]
fn hostile_flags_and_rows_for_plot_trajectory_batch_and_lesson() {
    let dir = scratch("hostile-new");
    let svg = dir.join("tau.svg");
    let svg = svg.to_str().expect("path");
    let deep = "(".repeat(100_000);
    let long = "x".repeat(100_000);
    let mut flags: Vec<Vec<String>> = Vec::new();
    for steps in ["", "-1", "0", "1", "1e3", "NaN", "99999999999999999999999", " 5", "10001"] {
        for command in ["plot", "trajectory"] {
            flags.push(
                [command, "planar2r", "--from", "0,0", "--to", "1,1", "--steps", steps, "-o", svg]
                    .iter()
                    .take(if command == "plot" { 10 } else { 8 })
                    .map(ToString::to_string)
                    .collect(),
            );
        }
    }
    for value in ["nan", "inf", "-1", "0", "1e-320", "1e308", "sqrt(-1)", "tan(pi/2)", &deep, "\u{1b}[2J", &long] {
        for flag in ["--time", "--from", "--to"] {
            let mut args = vec!["trajectory", "planar2r", "--from", "0,0", "--to", "1,1"];
            match flag {
                "--time" => args.extend(["--time", value]),
                "--from" => args[3] = value,
                _ => args[5] = value,
            }
            flags.push(args.iter().map(ToString::to_string).collect());
        }
    }
    for output in ["tau.txt", "/nonexistent/folder/tau.svg", "", "-"] {
        flags.push(
            ["plot", "planar2r", "--from", "0,0", "--to", "1,1", "-o", output]
                .iter()
                .map(ToString::to_string)
                .collect(),
        );
    }
    for jobs in ["-1", "18446744073709551615", "0", "1"] {
        flags.push(["batch", "planar2r", "-", "--jobs", jobs].iter().map(ToString::to_string).collect());
    }
    for id in ["../../etc/passwd", "\u{1b}[2J", &long, ""] {
        flags.push(["lesson", id].iter().map(ToString::to_string).collect());
    }
    let row = b"t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0.5,0.1,0,0,0,0\n";
    for args in &flags {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        survives(&args, row);
    }
    // Rows: bytes of every kind, deep JSON, a huge header, numbers past a double.
    let mut rng = common::Rng::new(27);
    let noise: Vec<u8> = (0..100_000).map(|_| (rng.next_u64() % 256) as u8).collect();
    let wide = format!("t,{}\n", vec!["q1"; 100_000].join(","));
    for input in [
        noise.clone(),
        [b"t,q1,q2,qd1,qd2,qdd1,qdd2\n".as_slice(), &noise].concat(),
        format!("{{\"q\": {}0{}}}\n", "[".repeat(100_000), "]".repeat(100_000)).into_bytes(),
        wide.into_bytes(),
        b"t,q1,q2,qd1,qd2,qdd1,qdd2\n0,1e309,0,0,0,0,0\n".to_vec(),
        b"t,q1,q2,qd1,qd2,qdd1,qdd2\n0,1e300,1e300,1e300,1e300,1e300,1e300\n".to_vec(),
        b"{\"q\": [1e300, 1], \"qd\": [1e300, 1e300], \"qdd\": [0, 0]}\n".to_vec(),
    ] {
        for format in ["csv", "json"] {
            let out = survives(&["batch", "planar2r", "--format", format], &input);
            let shown = text(&out.stdout);
            assert!(!shown.contains("NaN") && !shown.contains("null") && !shown.contains("inf"), "{shown}");
        }
    }
}
