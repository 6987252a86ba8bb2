//! Code emitted from the recursion (`nelab::derive::emit`), checked against the numeric
//! recursion it was recorded from:
//!
//! - the program itself, interpreted, for every bundled robot at 50 random states, with
//!   the parameters as inputs and with them folded in as numbers;
//! - both recursions it can record (the notes' and the customized one), interpreted;
//! - the emitted Rust, compiled with `rustc -O` and run (and the C with `cc -O2 -lm`, the
//!   Python with `python3`), for τ of planar2r, puma560 and stanford, for M, V, G of
//!   planar2r-rods (against M, V, G taken from the numeric recursion) and for closed forms
//!   with roots, π, powers and quotients (against the expressions evaluated);
//! - operation counts: puma560's τ in at most 340 flops (SYMORO's customized Newton–Euler
//!   for the PUMA takes about 340), counted in the emitted code; the others against upper
//!   bounds measured when the emitter was written.
//!
//! Agreement is to 1e-12 relative to max(|τ|, 1), per component.
//! Run with `--nocapture` to see the operation counts.

mod common;

use common::{Rng, default_range, random_state};
use nelab::derive::emit::{OperationCount, Program, Recursion, record_expressions, record_tau, record_tau_by};
use nelab::derive::{split, tau_newton_euler};
use nelab::dynamics::{JointKind, JointState, tau};
use nelab::robot::{BUNDLED, RobotModel, resolve};
use nelab::symbolic::{Expr, Language, ParseContext, Symbol, parse};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

const TOLERANCE: f64 = 1e-12;

fn model(id: &str) -> RobotModel {
    resolve(id).unwrap_or_else(|e| panic!("bundled robot {id} does not load: {e:?}"))
}

fn parameter_values(model: &RobotModel) -> Vec<f64> {
    model.parameters.iter().map(|p| p.value).collect()
}

/// `count` random states inside the joint limits, from a seed of their own.
fn states(model: &RobotModel, seed: u64, count: usize) -> Vec<JointState<f64>> {
    let ranges: Vec<(f64, f64)> =
        model.links.iter().map(|l| l.qlim.unwrap_or_else(|| default_range(l.joint))).collect();
    let mut rng = Rng::new(seed);
    (0..count).map(|_| random_state(&mut rng, &ranges)).collect()
}

/// Every component of `actual` within 1e-12·max(|expected|, 1) of `expected`.
fn assert_agrees(context: &str, actual: &[f64], expected: &[f64]) {
    assert_eq!(actual.len(), expected.len(), "{context}: {} values, expected {}", actual.len(), expected.len());
    for (k, (a, e)) in actual.iter().zip(expected).enumerate() {
        let tolerance = TOLERANCE * e.abs().max(1.0);
        assert!(
            (a - e).abs() <= tolerance,
            "{context}: τ{} = {a:e}, the recursion gives {e:e} (|Δ| = {:e})",
            k + 1,
            (a - e).abs()
        );
    }
}

#[test]
fn the_program_agrees_with_the_recursion_for_every_bundled_robot() {
    for (id, _) in BUNDLED {
        let model = model(id);
        let robot = model.numeric();
        let parameters = parameter_values(&model);
        for numeric in [false, true] {
            let program = record_tau(&model, numeric);
            assert_eq!(program.parameters().len(), if numeric { 0 } else { parameters.len() });
            for (k, s) in states(&model, 7, 50).iter().enumerate() {
                let actual = program.eval(&s.q, &s.qd, &s.qdd, &parameters);
                assert_agrees(&format!("{id} (numeric parameters: {numeric}), state {k}"), &actual, &tau(&robot, s));
            }
        }
    }
}

#[test]
fn both_recursions_agree_with_the_recursion_for_every_bundled_robot() {
    for (id, _) in BUNDLED {
        let model = model(id);
        let robot = model.numeric();
        let parameters = parameter_values(&model);
        for recursion in [Recursion::General, Recursion::Customized] {
            let program = record_tau_by(&model, false, recursion);
            for (k, s) in states(&model, 19, 20).iter().enumerate() {
                let actual = program.eval(&s.q, &s.qd, &s.qdd, &parameters);
                assert_agrees(&format!("{id} ({recursion:?}), state {k}"), &actual, &tau(&robot, s));
            }
        }
    }
}

#[test]
fn parameters_stay_inputs() {
    let mut model = model("planar3r");
    let program = record_tau(&model, false);
    for (name, value) in [("l1", 1.3), ("m2", 0.7), ("lc3", 0.1), ("I2", 0.02), ("g", 1.62)] {
        model.set_parameter(name, value).expect("planar3r has the parameter");
    }
    let robot = model.numeric();
    let parameters = parameter_values(&model);
    for (k, s) in states(&model, 11, 20).iter().enumerate() {
        assert_agrees(
            &format!("planar3r with new parameters, state {k}"),
            &program.eval(&s.q, &s.qd, &s.qdd, &parameters),
            &tau(&robot, s),
        );
    }
}

#[test]
fn multiples_of_half_pi_fold_exactly() {
    for id in ["puma560", "stanford", "stanford-rrp", "puma560-mdh", "cartesian"] {
        let model = model(id);
        let revolute = model.joint_kinds().iter().filter(|&&k| k == JointKind::Revolute).count();
        for numeric in [false, true] {
            let program = record_tau(&model, numeric);
            let count = program.operation_count();
            assert!(
                count.sins <= revolute && count.coss <= revolute,
                "{id}: {count}: sin/cos of a constant angle recorded"
            );
            let rust = program.to_rust("tau");
            for residue in ["6.123233995736766e-17", "1.8369701987210297e-16"] {
                assert!(!rust.contains(residue), "{id}: cos(π/2) in floating point left in the code:\n{rust}");
            }
        }
    }
}

/// A 3R arm whose revolute joints have constant offsets θ of a quarter turn and more.
const OFFSET_ARM: &str = r#"
name = "offset 3R"
summary = "revolute joints with constant offsets"
source = "nelab tests"
convention = "standard"
gravity = [0, 0, "-g"]

[parameters]
g = 9.81
l = 0.7

[[links]]
joint = "revolute"
theta = "pi/2"
d = 0.3
a = 0
alpha = "pi/2"
mass = 2
com = [0, 0.1, 0]
inertia = { xx = 0.1, yy = 0.2, zz = 0.15 }

[[links]]
joint = "revolute"
theta = "-pi/2"
d = 0
a = "l"
alpha = 0
mass = 1.5
com = ["-l/2", 0, 0.05]
inertia = { xx = 0.01, yy = 0.06, zz = 0.06 }

[[links]]
joint = "revolute"
theta = "3*pi/2"
d = 0.1
a = 0.2
alpha = "-pi/2"
mass = 0.5
com = [0, 0, 0.02]
inertia = { xx = 0.004, yy = 0.004, zz = 0.002 }
"#;

#[test]
fn quarter_turn_offsets_of_revolute_joints_are_exact() {
    let model = nelab::robot::load("offset3r", "offset3r.toml", OFFSET_ARM).expect("the test arm loads");
    let (robot, parameters) = (model.numeric(), parameter_values(&model));
    for numeric in [false, true] {
        let program = record_tau(&model, numeric);
        let count = program.operation_count();
        assert!(count.sins <= 3 && count.coss <= 3, "{count}: a sine of q + θ instead of ±sin q, ±cos q");
        assert!(!program.to_rust("tau").contains("1.5707963267948966"), "π/2 left in the code");
        for (k, s) in states(&model, 5, 20).iter().enumerate() {
            let actual = program.eval(&s.q, &s.qd, &s.qdd, &parameters);
            assert_agrees(&format!("offset 3R (numeric parameters: {numeric}), state {k}"), &actual, &tau(&robot, s));
        }
    }
}

/// (robot, numeric parameters, bound on all operations) as measured: a regression fails.
const BOUNDS: &[(&str, bool, usize)] = &[
    ("planar2r", false, 34),
    ("planar2r", true, 28),
    ("planar3r", false, 82),
    ("planar3r", true, 59),
    ("stanford-rrp", false, 127),
    ("stanford-rrp", true, 100),
    ("puma560", false, 347),
    ("puma560", true, 347),
    ("stanford", false, 293),
    ("stanford", true, 293),
];

#[test]
fn operation_counts_stay_within_the_measured_bounds() {
    for &(id, numeric, bound) in BOUNDS {
        let count: OperationCount = record_tau(&model(id), numeric).operation_count();
        let kind = if numeric { "parameters folded" } else { "parameters symbolic" };
        println!("{id:13} {kind:19} {count} ({} flops)", count.flops());
        assert!(count.total() <= bound, "{id} ({kind}): {count}, more than the {bound} measured");
    }
}

/// The arithmetic operators (+, −, ×, /) on the right of the assignments of emitted code.
fn flops_in(code: &str) -> usize {
    let comment = |l: &str| ["//", "/*", "#", "  "].iter().any(|c| l.starts_with(c) && !l.starts_with("    "));
    code.lines()
        .filter(|l| !comment(l))
        .filter_map(|l| l.split_once(" = ").map(|(_, rhs)| rhs))
        .map(|rhs| [" + ", " - ", " * ", " / "].iter().map(|op| rhs.matches(op).count()).sum::<usize>())
        .sum()
}

#[test]
fn puma560_tau_takes_at_most_340_flops() {
    for id in ["puma560", "stanford"] {
        let program = record_tau(&model(id), false);
        let counted = program.operation_count();
        for language in [Language::Rust, Language::C, Language::Python] {
            let code = program.to_code("tau", language);
            let flops = flops_in(&code);
            assert_eq!(flops, counted.flops(), "{id} {language:?}: the code has {flops} flops, the program {counted}");
            println!("{id} τ in {language:?}: {flops} flops ({counted})");
            if id == "puma560" {
                assert!(flops <= 340, "puma560 τ takes {flops} flops, SYMORO's customized Newton–Euler about 340");
            }
        }
    }
}

/// One emitted function to compile and run: its program, the arguments after q, q̇, q̈
/// and, per state, the values it must give.
struct Case {
    function: String,
    program: Program,
    parameters: Vec<f64>,
    states: Vec<JointState<f64>>,
    expected: Vec<Vec<f64>>,
}

/// τ of planar2r, puma560 and stanford, each with parameters as inputs and folded in; M, V,
/// G of planar2r-rods; closed forms with roots, π, powers and quotients.
fn cases() -> Vec<Case> {
    let mut cases = Vec::new();
    for id in ["planar2r", "puma560", "stanford"] {
        let model = model(id);
        let robot = model.numeric();
        for numeric in [false, true] {
            let function = format!("tau_{}_{}", id.replace('-', "_"), if numeric { "numeric" } else { "symbolic" });
            let states = states(&model, 3, 5);
            let program = record_tau(&model, numeric);
            let parameters = if numeric { vec![] } else { parameter_values(&model) };
            let expected = states.iter().map(|s| tau(&robot, s)).collect();
            cases.push(Case { function, program, parameters, states, expected });
        }
    }
    cases.push(mvg_case());
    cases.push(expressions_case());
    cases
}

/// M, V, G of planar2r-rods with its parameters as inputs; expected from the numeric
/// recursion: G = τ(q, 0, 0), V = τ(q, q̇, 0) − G, column j of M = τ(q, 0, eⱼ) − G.
fn mvg_case() -> Case {
    let model = model("planar2r-rods");
    let n = model.dof();
    let mvg = split(&tau_newton_euler(&model));
    let mut outputs: Vec<Expr> = mvg.m.iter().flatten().cloned().collect();
    outputs.extend(mvg.v.iter().chain(&mvg.g).cloned());
    let names = (0..outputs.len()).map(|k| format!("out{k}")).collect();
    let program = record_expressions(&model, "M, V, G", &outputs, names, false);
    let robot = model.numeric();
    let states = states(&model, 23, 5);
    let expected = states
        .iter()
        .map(|s| {
            let at = |qd: Vec<f64>, qdd: Vec<f64>| tau(&robot, &JointState { q: s.q.clone(), qd, qdd });
            let g = at(vec![0.0; n], vec![0.0; n]);
            let minus_g = |t: Vec<f64>| t.iter().zip(&g).map(|(a, b)| a - b).collect::<Vec<f64>>();
            let columns: Vec<Vec<f64>> = (0..n)
                .map(|j| minus_g(at(vec![0.0; n], (0..n).map(|k| f64::from(u8::from(k == j))).collect())))
                .collect();
            let mut values: Vec<f64> = (0..n).flat_map(|i| columns.iter().map(move |c| c[i])).collect();
            values.extend(minus_g(at(s.qd.clone(), vec![0.0; n])));
            values.extend(g);
            values
        })
        .collect();
    Case { function: "mvg_planar2r_rods".into(), program, parameters: parameter_values(&model), states, expected }
}

/// Closed forms with shared parts, roots, π, powers (also negative) and quotients, in
/// planar2r-rods' parameters; expected: each expression evaluated.
fn expressions_case() -> Case {
    let model = model("planar2r-rods");
    let context = ParseContext {
        parameters: model.parameters.iter().map(|p| p.name.clone()).collect(),
        joints: model.joint_kinds(),
    };
    let inputs = [
        "m2 l1 l2 c2 qdd1 + m2 l2 g c12 + lc1/(lc1 + lc2)",
        "m2 l1 l2 s2 qd1^2 + m2 l2 g c12 - (lc1 + lc2)^-2",
        "sqrt(I1) + pi qd2^3 + l1 l2 m2 c2 s2",
        "1/3",
    ];
    let outputs: Vec<Expr> = inputs.iter().map(|t| parse(t, &context).expect("the test expressions parse")).collect();
    let names = (0..outputs.len()).map(|k| format!("e{k}")).collect();
    let program = record_expressions(&model, "test expressions", &outputs, names, false);
    let states = states(&model, 29, 5);
    let expected = states
        .iter()
        .map(|s| {
            let env = |symbol: &Symbol| match symbol {
                Symbol::Param(p) => model.parameters.iter().find(|q| *q.name == **p).map(|q| q.value),
                Symbol::Q(i) => Some(s.q[i - 1]),
                Symbol::Qd(i) => Some(s.qd[i - 1]),
                Symbol::Qdd(i) => Some(s.qdd[i - 1]),
            };
            outputs.iter().map(|e| e.eval(&env).expect("the test expressions have values")).collect()
        })
        .collect();
    Case { function: "expressions".into(), program, parameters: parameter_values(&model), states, expected }
}

/// The arguments after q, q̇, q̈: the parameters' values, unless folded in.
fn parameter_arguments(case: &Case) -> String {
    case.parameters.iter().map(|v| format!(", {v:?}")).collect()
}

fn list(values: &[f64]) -> String {
    values.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(", ")
}

/// A Rust program: the emitted functions and a `main` printing `function state τ…` lines.
fn rust_source(cases: &[Case]) -> String {
    let mut src: String = cases.iter().map(|c| c.program.to_rust(&c.function) + "\n").collect();
    src.push_str("fn show(name: &str, k: usize, tau: &[f64]) {\n    print!(\"{name} {k}\");\n");
    src.push_str("    for t in tau {\n        print!(\" {t:e}\");\n    }\n    println!();\n}\n\nfn main() {\n");
    for c in cases {
        for (k, s) in c.states.iter().enumerate() {
            let (q, qd, qdd, p) = (list(&s.q), list(&s.qd), list(&s.qdd), parameter_arguments(c));
            let _ = writeln!(src, "    show(\"{0}\", {k}, &{0}(&[{q}], &[{qd}], &[{qdd}]{p}));", c.function);
        }
    }
    src.push_str("}\n");
    src
}

/// A C program: the emitted functions and a `main` printing `function state τ…` lines.
fn c_source(cases: &[Case]) -> String {
    let mut src = String::from("#include <stdio.h>\n\n");
    src.extend(cases.iter().map(|c| c.program.to_c(&c.function) + "\n"));
    src.push_str(
        "static void show(const char *name, int k, const double *tau, int n) {\n    printf(\"%s %d\", name, k);\n",
    );
    src.push_str(
        "    for (int i = 0; i < n; i++) printf(\" %.17e\", tau[i]);\n    printf(\"\\n\");\n}\n\nint main(void) {\n",
    );
    for c in cases {
        let m = c.program.output_names().len();
        for (k, s) in c.states.iter().enumerate() {
            let (q, qd, qdd, p) = (list(&s.q), list(&s.qd), list(&s.qdd), parameter_arguments(c));
            let _ = writeln!(
                src,
                "    {{\n        const double q[] = {{{q}}}, qd[] = {{{qd}}}, qdd[] = {{{qdd}}};\n        double out[{m}];\n        {0}(q, qd, qdd{p}, out);\n        show(\"{0}\", {k}, out, {m});\n    }}",
                c.function
            );
        }
    }
    src.push_str("    return 0;\n}\n");
    src
}

/// A Python program: the emitted functions, then `function state τ…` lines.
fn python_source(cases: &[Case]) -> String {
    let mut src: String = cases.iter().map(|c| c.program.to_python(&c.function) + "\n\n").collect();
    for c in cases {
        for (k, s) in c.states.iter().enumerate() {
            let (q, qd, qdd, p) = (list(&s.q), list(&s.qd), list(&s.qdd), parameter_arguments(c));
            let _ = writeln!(src, "print('{0}', {k}, *map(repr, {0}([{q}], [{qd}], [{qdd}]{p})))", c.function);
        }
    }
    src
}

/// A fresh directory for one language's files.
fn scratch(language: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("nelab-emit-{}-{language}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

/// Runs `command`, panicking with its output when it fails; its stdout.
fn run(command: &mut Command, what: &str, source: &Path) -> String {
    let output = command.output().unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    assert!(
        output.status.success(),
        "{what} failed ({}); source in {}:\n{}",
        output.status,
        source.display(),
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("the output is text")
}

/// Checks `function state τ…` lines against the numeric recursion, one per case and state.
fn check_output(language: &str, output: &str, cases: &[Case]) {
    let mut printed: HashMap<(String, usize), Vec<f64>> = HashMap::new();
    for line in output.lines() {
        let mut words = line.split_whitespace();
        let (Some(name), Some(k)) = (words.next(), words.next().and_then(|k| k.parse().ok())) else {
            panic!("{language}: unexpected line `{line}`");
        };
        let values = words.map(|w| w.parse().unwrap_or_else(|_| panic!("{language}: `{w}` is not a number"))).collect();
        printed.insert((name.to_string(), k), values);
    }
    for c in cases {
        for (k, expected) in c.expected.iter().enumerate() {
            let actual = printed
                .get(&(c.function.clone(), k))
                .unwrap_or_else(|| panic!("{language}: {} {k} not printed", c.function));
            assert_agrees(&format!("{language} {}, state {k}", c.function), actual, expected);
        }
    }
}

#[test]
fn emitted_rust_compiles_and_agrees() {
    let cases = cases();
    let dir = scratch("rust");
    let (source, binary) = (dir.join("tau.rs"), dir.join("tau"));
    std::fs::write(&source, rust_source(&cases)).expect("the source is written");
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    if !common::tool(&rustc) {
        return;
    }
    run(Command::new(rustc).args(["-O", "--edition", "2021", "-o"]).arg(&binary).arg(&source), "rustc", &source);
    let output = run(&mut Command::new(&binary), "the compiled program", &source);
    check_output("Rust", &output, &cases);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn emitted_c_compiles_and_agrees() {
    if !common::tool("cc") {
        println!("no C compiler (`cc`): the emitted C is not checked");
        return;
    }
    let cases = cases();
    let dir = scratch("c");
    let (source, binary) = (dir.join("tau.c"), dir.join("tau"));
    std::fs::write(&source, c_source(&cases)).expect("the source is written");
    run(Command::new("cc").args(["-O2", "-std=c99", "-o"]).arg(&binary).arg(&source).arg("-lm"), "cc", &source);
    let output = run(&mut Command::new(&binary), "the compiled program", &source);
    check_output("C", &output, &cases);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn emitted_python_runs_and_agrees() {
    if !common::tool("python3") {
        println!("no `python3`: the emitted Python is not checked");
        return;
    }
    let cases = cases();
    let dir = scratch("python");
    let source = dir.join("tau.py");
    std::fs::write(&source, python_source(&cases)).expect("the source is written");
    let output = run(Command::new("python3").arg(&source), "python3", &source);
    check_output("Python", &output, &cases);
    let _ = std::fs::remove_dir_all(dir);
}

/// The emitted τ of puma560 that `benches/dynamics.rs` measures is what nelab emits today.
#[test]
fn the_benchmarked_puma560_code_is_current() {
    let output = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["derive", "puma560", "--format", "rust"])
        .output()
        .expect("nelab runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let emitted = String::from_utf8(output.stdout).expect("the code is text");
    assert_eq!(
        emitted,
        include_str!("../benches/generated/puma560_tau.rs"),
        "benches/generated/puma560_tau.rs is stale: nelab derive puma560 --format rust > benches/generated/puma560_tau.rs"
    );
}
