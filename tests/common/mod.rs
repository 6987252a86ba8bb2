//! Shared helpers for the physics tests: a seeded PRNG, random robots and states,
//! finite differences and a comparison that explains itself when it fails.
//!
//! Nothing here calls the Newton–Euler recursion: these are the tools of the
//! independent side of the checks.

// Each integration test is its own crate; one that uses only part of this module
// must not trip `dead_code`.
#![allow(dead_code, reason = "each test crate uses a different part of the helpers")]

use nalgebra::{Matrix3, Vector3};
use nelab::dynamics::{Convention, JointKind, JointState, Link, Robot, Tip};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::ops::{Add, Mul, Sub};

/// SplitMix64: small, fast, deterministic; plenty for test inputs.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in 0 … n−1.
    pub fn index(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    pub fn coin(&mut self) -> bool {
        self.next_u64() & 1 == 1
    }

    pub fn vector3(&mut self, lo: f64, hi: f64) -> Vector3<f64> {
        Vector3::new(self.uniform(lo, hi), self.uniform(lo, hi), self.uniform(lo, hi))
    }

    /// An angle: a third of the time one of the special values 0, ±π/2, π (parallel and
    /// perpendicular axes are where DH code most often goes wrong), else uniform in [−π, π).
    pub fn angle(&mut self) -> f64 {
        if self.index(3) == 0 { [0.0, PI / 2.0, -PI / 2.0, PI][self.index(4)] } else { self.uniform(-PI, PI) }
    }
}

/// A robot to test, with the range each joint variable is sampled from.
pub struct Case {
    pub name: String,
    pub robot: Robot<f64>,
    pub ranges: Vec<(f64, f64)>,
}

/// Sampling range of a joint without a `qlim`.
pub fn default_range(kind: JointKind) -> (f64, f64) {
    match kind {
        JointKind::Revolute => (-PI, PI),
        JointKind::Prismatic => (-1.0, 1.0),
    }
}

/// Every bundled robot with its own data, sampled inside its joint limits.
pub fn bundled_cases() -> Vec<Case> {
    nelab::robot::BUNDLED
        .iter()
        .map(|(id, _)| {
            let model = nelab::robot::resolve(id).unwrap_or_else(|e| panic!("bundled robot {id} does not load: {e:?}"));
            let ranges = model.links.iter().map(|l| l.qlim.unwrap_or_else(|| default_range(l.joint))).collect();
            Case { name: (*id).to_string(), robot: model.numeric(), ranges }
        })
        .collect()
}

/// A random positive-definite inertia A·Aᵀ (plus a little of the identity, so that it is
/// not nearly singular).
pub fn random_inertia(rng: &mut Rng) -> Matrix3<f64> {
    let a = Matrix3::from_fn(|_, _| rng.uniform(-0.6, 0.6));
    a * a.transpose() + Matrix3::identity() * 1e-3
}

/// A random serial arm: 1–6 links, each revolute or prismatic, random DH constants,
/// masses in [0.1, 5), centres of mass in a 1.2 m cube, inertias A·Aᵀ, gravity random.
pub fn random_robot(rng: &mut Rng, convention: Convention) -> Robot<f64> {
    let n = 1 + rng.index(6);
    let links = (0..n)
        .map(|_| {
            let joint = if rng.coin() { JointKind::Revolute } else { JointKind::Prismatic };
            let dh = [rng.angle(), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.angle()];
            let mass = rng.uniform(0.1, 5.0);
            let p_c = rng.vector3(-0.6, 0.6);
            let inertia = random_inertia(rng);
            Link::new(joint, dh, mass, p_c, inertia)
        })
        .collect();
    Robot { convention, gravity: rng.vector3(-10.0, 10.0), links, tip: Tip::default() }
}

pub fn random_cases(rng: &mut Rng, convention: Convention, count: usize) -> Vec<Case> {
    (0..count)
        .map(|k| {
            let robot = random_robot(rng, convention);
            let ranges = robot.links.iter().map(|l| default_range(l.joint())).collect();
            Case { name: format!("random {} #{k} ({})", convention, robot.joints()), robot, ranges }
        })
        .collect()
}

/// Joint positions inside `ranges`.
pub fn random_q(rng: &mut Rng, ranges: &[(f64, f64)]) -> Vec<f64> {
    ranges.iter().map(|&(lo, hi)| rng.uniform(lo, hi)).collect()
}

/// q inside the ranges, q̇ in [−2, 2), q̈ in [−3, 3).
pub fn random_state(rng: &mut Rng, ranges: &[(f64, f64)]) -> JointState<f64> {
    let n = ranges.len();
    JointState {
        q: random_q(rng, ranges),
        qd: (0..n).map(|_| rng.uniform(-2.0, 2.0)).collect(),
        qdd: (0..n).map(|_| rng.uniform(-3.0, 3.0)).collect(),
    }
}

/// The five-point central difference (f(x−2h) − 8f(x−h) + 8f(x+h) − f(x+2h)) / 12h:
/// truncation error h⁴ f⁽⁵⁾/30, rounding error about ε|f|/h.
pub fn derivative<V>(f: impl Fn(f64) -> V, x: f64, h: f64) -> V
where
    V: Add<Output = V> + Sub<Output = V> + Mul<f64, Output = V>,
{
    let (p1, m1, p2, m2) = (f(x + h), f(x - h), f(x + 2.0 * h), f(x - 2.0 * h));
    (p1 - m1) * (8.0 / (12.0 * h)) - (p2 - m2) * (1.0 / (12.0 * h))
}

/// q + s e_j.
pub fn nudged(q: &[f64], j: usize, s: f64) -> Vec<f64> {
    let mut q = q.to_vec();
    q[j] += s;
    q
}

/// The vector of a skew-symmetric matrix S = [w]×, from its antisymmetric part.
pub fn vee(s: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(s[(2, 1)] - s[(1, 2)], s[(0, 2)] - s[(2, 0)], s[(1, 0)] - s[(0, 1)]) * 0.5
}

/// The largest error relative to its tolerance seen by [`assert_close`]; tests print it.
#[derive(Default, Clone, Copy, Debug)]
pub struct Worst(pub f64);

impl Worst {
    pub fn update(&mut self, ratio: f64) {
        self.0 = self.0.max(ratio);
    }
}

/// Asserts |aᵢ − eᵢ| ≤ rel · max(|aᵢ|, |eᵢ|, 1) for every i (torques in N·m or N, so the
/// floor 1 means "relative for large values, absolute rel for values below one").
/// Returns the worst error/tolerance ratio. `what` describes the case (robot, state).
pub fn assert_close(actual: &[f64], expected: &[f64], rel: f64, what: impl FnOnce() -> String) -> f64 {
    assert_close_floor(actual, expected, rel, 1.0, what)
}

/// [`assert_close`] with tolerance rel · max(|aᵢ|, |eᵢ|, floor).
pub fn assert_close_floor(
    actual: &[f64],
    expected: &[f64],
    rel: f64,
    floor: f64,
    what: impl FnOnce() -> String,
) -> f64 {
    assert_eq!(actual.len(), expected.len(), "length mismatch: {}", what());
    let mut worst = 0.0f64;
    let mut bad = Vec::new();
    for (i, (&a, &e)) in actual.iter().zip(expected).enumerate() {
        let tol = rel * a.abs().max(e.abs()).max(floor);
        let err = (a - e).abs();
        // A NaN or an infinity in either value fails too.
        if !err.is_finite() || err > tol {
            bad.push(i);
        }
        worst = worst.max(if err.is_finite() { err / tol } else { f64::INFINITY });
    }
    if !bad.is_empty() {
        let mut msg = format!("{}\n  rel tolerance {rel:e} (floor {floor})\n", what());
        for (i, (&a, &e)) in actual.iter().zip(expected).enumerate() {
            let mark = if bad.contains(&i) { "  <-- " } else { "" };
            let _ = writeln!(msg, "  [{i}] actual {a:+.15e}  expected {e:+.15e}  diff {:+.3e}{mark}", a - e);
        }
        panic!("{msg}");
    }
    worst
}

/// A state, compactly, for failure messages.
pub fn show_state(s: &JointState<f64>) -> String {
    format!("q = {:?}\n  qd = {:?}\n  qdd = {:?}", s.q, s.qd, s.qdd)
}

/// Every insta snapshot goes through here: named, in the top-level `snapshots/` folder.
pub fn snapshot(name: &str, text: &str) {
    let mut settings = insta::Settings::clone_current();
    // Relative to this file (tests/common/mod.rs): the top-level snapshots/ folder.
    settings.set_snapshot_path("../../snapshots");
    settings.set_prepend_module_to_snapshot(false);
    settings.bind(|| insta::assert_snapshot!(name, text));
}

/// Whether the external `program` (tmux, pdflatex, cc, python3, rustc) answers `--version`
/// (tmux: `-V`). In CI (`CI` or `NELAB_REQUIRE_TOOLS` set) a missing tool is a failure, so
/// a test that needs it can never pass by skipping; elsewhere it says so and returns false.
pub fn tool(program: &str) -> bool {
    let flag = if program.ends_with("tmux") { "-V" } else { "--version" };
    let found = std::process::Command::new(program).arg(flag).output().is_ok_and(|o| o.status.success());
    let required = ["CI", "NELAB_REQUIRE_TOOLS"].iter().any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()));
    assert!(found || !required, "`{program}` is required here (CI or NELAB_REQUIRE_TOOLS is set) but does not run");
    if !found {
        eprintln!("notice: `{program}` is not installed; this check is skipped (it fails in CI)");
    }
    found
}

// ---- the stepper's two languages -------------------------------------------------------------

/// Words that are English UI words and never Portuguese ones.
pub const ENGLISH: &[&str] = &[
    "the",
    "of",
    "and",
    "step",
    "steps",
    "link",
    "links",
    "frame",
    "joint",
    "gravity",
    "on",
    "off",
    "quit",
    "help",
    "edit",
    "robot",
    "lessons",
    "lesson",
    "numeric",
    "symbolic",
    "view",
    "arm",
    "keys",
    "refused",
    "more",
    "where",
    "from",
    "force",
    "moment",
    "velocity",
    "acceleration",
    "inertial",
    "hand",
    "axes",
    "current",
    "longest",
    "arrow",
    "choose",
    "loads",
    "opens",
    "closes",
    "close",
    "applies",
    "clears",
    "changed",
    "outside",
    "playing",
    "theme",
    "colours",
    "play",
    "next",
    "previous",
    "scroll",
    "wheel",
    "needs",
    "larger",
    "least",
    "this",
    "with",
    "to",
    "in",
    "for",
    "by",
    "about",
    "is",
    "it",
    "back",
    "turn",
    "views",
    "fine",
    "limits",
    "standard",
    "modified",
    "forward",
    "backward",
    "initialization",
    "outward",
    "inward",
    "sliders",
    "nothing",
    "open",
    "loaded",
    "reproduce",
    "every",
    "seconds",
    "stopped",
    "numbers",
    "formula",
    "shows",
    "exercises",
    "mass",
    "negative",
    "expression",
    "read",
    "character",
    "range",
    "does",
    "not",
    "rotate",
    "nor",
];

/// Words that are Portuguese UI words and never English ones.
pub const PORTUGUESE: &[&str] = &[
    "passo",
    "passos",
    "elo",
    "elos",
    "sistema",
    "junta",
    "gravidade",
    "ligada",
    "desligada",
    "sair",
    "ajuda",
    "editar",
    "robô",
    "lições",
    "lição",
    "numérico",
    "simbólico",
    "vista",
    "braço",
    "teclas",
    "recusado",
    "mais",
    "onde",
    "força",
    "momento",
    "velocidade",
    "aceleração",
    "eixos",
    "atual",
    "seta",
    "escolhe",
    "fecha",
    "aplica",
    "alterado",
    "fora",
    "cores",
    "próximo",
    "anterior",
    "rola",
    "roda",
    "padrão",
    "iteração",
    "direta",
    "reversa",
    "inicialização",
    "nada",
    "carregado",
    "número",
    "números",
    "fórmula",
    "exercícios",
    "massa",
    "garra",
];

/// The words of a screen: runs of letters, lower-cased.
pub fn words(text: &str) -> Vec<String> {
    text.split(|c: char| !c.is_alphabetic()).filter(|w| !w.is_empty()).map(str::to_lowercase).collect()
}

/// Words of `text` that belong to the other language.
pub fn foreign(text: &str, lang: nelab::i18n::Lang) -> Vec<String> {
    let list = if lang == nelab::i18n::Lang::Pt { ENGLISH } else { PORTUGUESE };
    let mut found: Vec<String> = words(text).into_iter().filter(|w| list.contains(&w.as_str())).collect();
    found.sort();
    found.dedup();
    found
}

/// Craig, Introduction to Robotics, Example 6.6 (point masses at the distal ends,
/// gravity along −Y0), written out here independently of the library.
pub fn craig_example_6_6(l1: f64, l2: f64, m1: f64, m2: f64, g: f64, s: &JointState<f64>) -> [f64; 2] {
    let (q1, q2) = (s.q[0], s.q[1]);
    let (qd1, qd2) = (s.qd[0], s.qd[1]);
    let (qdd1, qdd2) = (s.qdd[0], s.qdd[1]);
    let (c1, c2, s2, c12) = (q1.cos(), q2.cos(), q2.sin(), (q1 + q2).cos());
    let tau1 = m2 * l2 * l2 * (qdd1 + qdd2) + m2 * l1 * l2 * c2 * (2.0 * qdd1 + qdd2) + (m1 + m2) * l1 * l1 * qdd1
        - m2 * l1 * l2 * s2 * qd2 * qd2
        - 2.0 * m2 * l1 * l2 * s2 * qd1 * qd2
        + m2 * l2 * g * c12
        + (m1 + m2) * l1 * g * c1;
    let tau2 =
        m2 * l1 * l2 * c2 * qdd1 + m2 * l1 * l2 * s2 * qd1 * qd1 + m2 * l2 * g * c12 + m2 * l2 * l2 * (qdd1 + qdd2);
    [tau1, tau2]
}

/// Spong, Hutchinson & Vidyasagar, the planar elbow manipulator (ch. 7):
/// τ = M q̈ + C q̇ + φ with the Christoffel symbols c121 = c211 = c221 = h, c112 = −h.
pub fn spong_planar_elbow(p: &[f64; 8], g: f64, s: &JointState<f64>) -> [f64; 2] {
    let [l1, _l2, lc1, lc2, m1, m2, i1, i2] = *p;
    let (q1, q2) = (s.q[0], s.q[1]);
    let (qd1, qd2) = (s.qd[0], s.qd[1]);
    let (qdd1, qdd2) = (s.qdd[0], s.qdd[1]);
    let (c1, c2, s2, c12) = (q1.cos(), q2.cos(), q2.sin(), (q1 + q2).cos());
    let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
    let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
    let m22 = m2 * lc2 * lc2 + i2;
    let h = -m2 * l1 * lc2 * s2;
    let phi1 = (m1 * lc1 + m2 * l1) * g * c1 + m2 * lc2 * g * c12;
    let phi2 = m2 * lc2 * g * c12;
    let tau1 = m11 * qdd1 + m12 * qdd2 + h * qd2 * qd2 + 2.0 * h * qd1 * qd2 + phi1;
    let tau2 = m12 * qdd1 + m22 * qdd2 - h * qd1 * qd1 + phi2;
    [tau1, tau2]
}

/// Writes `contents` to a file `name` in a folder of this test process, and returns its path.
pub fn scratch(name: &str, contents: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("nelab-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, contents).expect("write");
    path
}

// ---- the pseudo-locale ------------------------------------------------------------------------

/// What is left of `text` outside `⟦…⟧` that reads as a word: runs of three or more letters
/// that are not a flag (`--tip-force`), an identifier, a joint list (`RRP`) or a name from the
/// data (`allowed`: robot ids, parameters, citations, as whole words or whole phrases).
pub fn stray_words(text: &str, allowed: &[String]) -> Vec<String> {
    let mut outside = String::new();
    let mut depth = 0usize;
    let mut chars = text.chars().peekable();
    let mut previous = ' ';
    while let Some(c) = chars.next() {
        match c {
            '⟦' => depth += 1,
            '⟧' => depth = depth.saturating_sub(1),
            // A flag: `-o`, `--tip-force`.
            '-' if depth == 0
                && !previous.is_alphanumeric()
                && chars.peek().is_some_and(|n| n.is_ascii_alphabetic() || *n == '-') =>
            {
                while chars.peek().is_some_and(|n| n.is_ascii_alphanumeric() || *n == '-' || *n == '_') {
                    chars.next();
                }
                outside.push(' ');
            }
            _ if depth == 0 => outside.push(c),
            _ => {}
        }
        previous = c;
    }
    for phrase in allowed.iter().filter(|a| a.contains([' ', '-'])) {
        outside = outside.replace(phrase.as_str(), " ");
    }
    let mut words: Vec<String> = outside
        .split(|c: char| !c.is_alphanumeric() && c != '_')
        // Letters of words (not the sub- and superscripts of a symbol such as fₜᵢₚ).
        .filter(|w| w.chars().count() >= 3 && w.chars().all(|c| c.is_ascii_alphabetic() || ('À'..='ÿ').contains(&c)))
        .filter(|w| !IDENTIFIERS.contains(w) && !SUBCOMMANDS.contains(w) && !allowed.iter().any(|a| a == w))
        .filter(|w| !w.chars().all(|c| c == 'R' || c == 'P'))
        .map(str::to_string)
        .collect();
    words.sort();
    words.dedup();
    words
}

/// Names that are no word of any language: the program, commands and flags, units, formats,
/// the fields of machine-readable output, file kinds, keys, the expression syntax's names.
pub const IDENTIFIERS: &[&str] = &[
    "nelab",
    "error",
    "rad",
    "sqrt",
    "sin",
    "cos",
    "tan",
    "pi",
    "qdd",
    "csv",
    "json",
    "toml",
    "svg",
    "png",
    "tau",
    "lang",
    "bash",
    "zsh",
    "fish",
    "elvish",
    "powershell",
    "deg",
    "qlim",
    "qd",
    "PgUp",
    "PgDn",
    "Esc",
    "Ctrl",
    "Shift",
    "Tab",
    "Enter",
    "Home",
    "End",
    "TTY",
    "SPEC",
    "NO_COLOR",
    "LC_ALL",
    "LC_MESSAGES",
    "LANG",
    "NaN",
    "ciI",
    "Craig",
];

/// The subcommands of `nelab`: identifiers on every screen, and (in tests/docs.rs) the first
/// word that tells a command line from the stepper.
pub const SUBCOMMANDS: &[&str] = &[
    "robots",
    "show",
    "trace",
    "derive",
    "check",
    "lesson",
    "exercise",
    "trajectory",
    "batch",
    "verify",
    "sheet",
    "plot",
    "completions",
    "man",
    "help",
];

/// The words of the data a command shows as given: the bundled robots' ids, parameters and
/// citations, and the lessons (lessons/<lang>/, content of their own).
pub fn data_words() -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (id, _) in nelab::robot::BUNDLED {
        let model = nelab::robot::resolve(id).expect("bundled robots load");
        out.push(model.source.clone());
        out.push(id.to_string());
        out.extend(model.parameters.iter().map(|p| p.name.clone()));
    }
    out.sort_by_key(|s| std::cmp::Reverse(s.len()));
    out
}
