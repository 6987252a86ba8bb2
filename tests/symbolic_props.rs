//! Properties of the symbolic engine on random expressions, and the parser on hostile input.
//!
//! A random expression tree is built twice: with f64 arithmetic (the independent side) and
//! with `Expr` (the engine). The two must agree in value at random points; the plain text
//! of the `Expr` must parse back to the very same node; the tree's own text must parse to
//! it too; `diff` and `time_derivative` must agree with finite differences of the f64 tree.

use nelab::dynamics::JointKind;
use nelab::symbolic::{Env, Expr, ParseContext, Rational, Symbol, parse};
use proptest::prelude::*;
use std::collections::HashMap;
use std::time::{Duration, Instant};

const PARAMS: [&str; 7] = ["l1", "l2", "m1", "m2", "g", "a", "b"];
/// q1…q3 revolute, q4 prismatic.
const JOINTS: [JointKind; 4] = [JointKind::Revolute, JointKind::Revolute, JointKind::Revolute, JointKind::Prismatic];

fn ctx() -> ParseContext {
    ParseContext { parameters: PARAMS.map(String::from).to_vec(), joints: JOINTS.to_vec() }
}

/// An expression of the grammar, kept as a tree so that it can be evaluated without the engine.
#[derive(Clone, Debug)]
enum T {
    /// p/q.
    Num(i64, i64),
    Param(usize),
    Q(usize),
    Qd(usize),
    Qdd(usize),
    Pi,
    Add(Box<T>, Box<T>),
    Sub(Box<T>, Box<T>),
    /// The flag: written as juxtaposition `(x) (y)` rather than `(x)*(y)`.
    Mul(Box<T>, Box<T>, bool),
    Neg(Box<T>),
    /// x / (p/q), p ≠ 0.
    DivNum(Box<T>, i64, i64),
    /// xⁿ, n ∈ 0…3.
    Pow(Box<T>, i64),
    /// (Σ kⱼ·parameterⱼ)^n for n < 0: parameters are positive, so the sum never vanishes.
    InvSum(Vec<(i64, usize)>, i64),
    SqrtParam(usize),
    Sin(Box<T>),
    Cos(Box<T>),
    /// sin/cos: negative powers of sines and cosines.
    Tan(Box<T>),
}

/// A point: parameters positive, angles anywhere, rates moderate.
#[derive(Clone, Debug)]
struct Point {
    params: [f64; 7],
    q: [f64; 4],
    qd: [f64; 4],
    qdd: [f64; 4],
}

impl Point {
    fn get(&self, s: &Symbol) -> Option<f64> {
        Some(match s {
            Symbol::Param(p) => self.params[PARAMS.iter().position(|n| *n == &**p)?],
            Symbol::Q(i) => *self.q.get(i - 1)?,
            Symbol::Qd(i) => *self.qd.get(i - 1)?,
            Symbol::Qdd(i) => *self.qdd.get(i - 1)?,
        })
    }

    fn with(&self, s: &Symbol, x: f64) -> Point {
        let mut p = self.clone();
        match s {
            Symbol::Param(name) => p.params[PARAMS.iter().position(|n| *n == &**name).unwrap()] = x,
            Symbol::Q(i) => p.q[i - 1] = x,
            Symbol::Qd(i) => p.qd[i - 1] = x,
            Symbol::Qdd(i) => p.qdd[i - 1] = x,
        }
        p
    }

    /// Moved along the motion q(t) = q + q̇t + q̈t²/2, q̇(t) = q̇ + q̈t (q̈ constant).
    fn at_time(&self, t: f64) -> Point {
        let mut p = self.clone();
        for i in 0..4 {
            p.q[i] = self.q[i] + self.qd[i] * t + self.qdd[i] * t * t / 2.0;
            p.qd[i] = self.qd[i] + self.qdd[i] * t;
        }
        p
    }

    fn env(&self) -> Env {
        Env {
            parameters: PARAMS.iter().zip(self.params).map(|(n, x)| (n.to_string(), x)).collect::<HashMap<_, _>>(),
            q: self.q.to_vec(),
            qd: self.qd.to_vec(),
            qdd: self.qdd.to_vec(),
        }
    }
}

impl T {
    fn value(&self, p: &Point) -> f64 {
        match self {
            T::Num(n, d) => *n as f64 / *d as f64,
            T::Param(k) => p.params[*k],
            T::Q(i) => p.q[i - 1],
            T::Qd(i) => p.qd[i - 1],
            T::Qdd(i) => p.qdd[i - 1],
            T::Pi => std::f64::consts::PI,
            T::Add(a, b) => a.value(p) + b.value(p),
            T::Sub(a, b) => a.value(p) - b.value(p),
            T::Mul(a, b, _) => a.value(p) * b.value(p),
            T::Neg(a) => -a.value(p),
            T::DivNum(a, n, d) => a.value(p) / (*n as f64 / *d as f64),
            T::Pow(a, n) => a.value(p).powi(*n as i32),
            T::InvSum(terms, n) => terms.iter().map(|(k, j)| *k as f64 * p.params[*j]).sum::<f64>().powi(*n as i32),
            T::SqrtParam(k) => p.params[*k].sqrt(),
            T::Sin(a) => a.value(p).sin(),
            T::Cos(a) => a.value(p).cos(),
            T::Tan(a) => a.value(p).tan(),
        }
    }

    /// A bound on the sum of |terms| of the expanded form: rounding in either evaluation
    /// is a few ulps of it. sin and cos of k·x (|k| ≤ 3) expand to at most 8 (in |·|).
    fn magnitude(&self, p: &Point) -> f64 {
        match self {
            T::Add(a, b) | T::Sub(a, b) => a.magnitude(p) + b.magnitude(p),
            T::Mul(a, b, _) => a.magnitude(p) * b.magnitude(p),
            T::Neg(a) => a.magnitude(p),
            T::DivNum(a, n, d) => a.magnitude(p) * *d as f64 / n.abs() as f64,
            T::Pow(a, n) => a.magnitude(p).powi(*n as i32),
            T::Sin(a) | T::Cos(a) => 8f64.powi(a.pieces()),
            T::Tan(a) => 8f64.powi(a.pieces()) / a.value(p).cos().powi(2),
            other => other.value(p).abs(),
        }
    }

    /// How many terms an angle has (for the magnitude bound).
    fn pieces(&self) -> i32 {
        match self {
            T::Add(a, b) | T::Sub(a, b) => a.pieces() + b.pieces(),
            _ => 1,
        }
    }

    fn expr(&self) -> Expr {
        match self {
            T::Num(n, d) => Expr::ratio(*n, *d),
            T::Param(k) => Expr::param(PARAMS[*k]),
            T::Q(i) => Expr::q(*i),
            T::Qd(i) => Expr::qd(*i),
            T::Qdd(i) => Expr::qdd(*i),
            T::Pi => Expr::pi(),
            T::Add(a, b) => a.expr() + b.expr(),
            T::Sub(a, b) => a.expr() - b.expr(),
            T::Mul(a, b, _) => a.expr() * b.expr(),
            T::Neg(a) => -a.expr(),
            T::DivNum(a, n, d) => a.expr() / Expr::ratio(*n, *d),
            T::Pow(a, n) => a.expr().powi(*n),
            T::InvSum(terms, n) => {
                terms.iter().fold(Expr::zero(), |s, (k, j)| s + Expr::int(*k) * Expr::param(PARAMS[*j])).powi(*n)
            }
            T::SqrtParam(k) => Expr::param(PARAMS[*k]).sqrt(),
            T::Sin(a) => a.expr().sin(),
            T::Cos(a) => a.expr().cos(),
            T::Tan(a) => a.expr().sin() / a.expr().cos(),
        }
    }

    /// The tree in the plain syntax, every operation parenthesized.
    fn text(&self) -> String {
        match self {
            T::Num(n, d) => format!("({n}/{d})"),
            T::Param(k) => PARAMS[*k].to_string(),
            T::Q(i) => format!("q{i}"),
            T::Qd(i) => format!("qd{i}"),
            T::Qdd(i) => format!("qdd{i}"),
            T::Pi => "pi".into(),
            T::Add(a, b) => format!("({} + {})", a.text(), b.text()),
            T::Sub(a, b) => format!("({} - {})", a.text(), b.text()),
            T::Mul(a, b, true) => format!("(({}) ({}))", a.text(), b.text()),
            T::Mul(a, b, false) => format!("({} * {})", a.text(), b.text()),
            T::Neg(a) => format!("(-{})", a.text()),
            T::DivNum(a, n, d) => format!("({} / ({n}/{d}))", a.text()),
            T::Pow(a, n) => format!("({}^{n})", a.text()),
            T::InvSum(terms, n) => {
                let sum: Vec<String> = terms.iter().map(|(k, j)| format!("{k}*{}", PARAMS[*j])).collect();
                format!("(({})^({n}))", sum.join(" + "))
            }
            T::SqrtParam(k) => format!("sqrt({})", PARAMS[*k]),
            T::Sin(a) => format!("sin({})", a.text()),
            T::Cos(a) => format!("cos({})", a.text()),
            T::Tan(a) => format!("tan({})", a.text()),
        }
    }
}

fn point() -> impl Strategy<Value = Point> {
    (
        proptest::array::uniform7(0.5f64..2.0),
        proptest::array::uniform4(-3.2f64..3.2),
        proptest::array::uniform4(-2.0f64..2.0),
        proptest::array::uniform4(-2.0f64..2.0),
    )
        .prop_map(|(params, q, qd, qdd)| Point { params, q, qd, qdd })
}

fn atom() -> impl Strategy<Value = T> {
    prop_oneof![
        3 => (-9i64..=9, 1i64..=6).prop_map(|(n, d)| T::Num(n, d)),
        4 => (0..PARAMS.len()).prop_map(T::Param),
        3 => (1usize..=4).prop_map(T::Q),
        2 => (1usize..=4).prop_map(T::Qd),
        2 => (1usize..=4).prop_map(T::Qdd),
        1 => Just(T::Pi),
        1 => (0..PARAMS.len()).prop_map(T::SqrtParam),
        1 => (prop::collection::vec((1i64..=3, 0..PARAMS.len()), 1..=3), -3i64..=-1).prop_map(|(t, n)| T::InvSum(t, n)),
    ]
}

/// An angle: a small sum of small multiples of joint angles, parameters and π/12.
fn angle() -> impl Strategy<Value = T> {
    let piece = prop_oneof![
        (1usize..=3).prop_map(T::Q),
        Just(T::Q(4)),
        (0..PARAMS.len()).prop_map(T::Param),
        Just(T::Pi),
        (-3i64..=3, 1i64..=2).prop_map(|(n, d)| T::Num(n, d)),
    ];
    let multiple =
        (prop_oneof![Just(1i64), Just(1), Just(-1), Just(2), Just(3), Just(-2)], piece).prop_map(|(k, x)| match k {
            1 => x,
            k => T::Mul(Box::new(T::Num(k, if matches!(x, T::Pi) { 12 } else { 1 })), Box::new(x), false),
        });
    prop::collection::vec((multiple, any::<bool>()), 1..=3).prop_map(|pieces| {
        let mut it = pieces.into_iter();
        let first = it.next().map_or(T::Num(0, 1), |(x, _)| x);
        it.fold(
            first,
            |acc, (x, minus)| {
                if minus { T::Sub(Box::new(acc), Box::new(x)) } else { T::Add(Box::new(acc), Box::new(x)) }
            },
        )
    })
}

fn tree() -> impl Strategy<Value = T> {
    let leaf = prop_oneof![
        6 => atom(),
        1 => angle().prop_map(|a| T::Sin(Box::new(a))),
        1 => angle().prop_map(|a| T::Cos(Box::new(a))),
        1 => angle().prop_map(|a| T::Tan(Box::new(a))),
    ];
    // A power's base is a small sum of atoms, so that nested powers cannot explode.
    let base = prop::collection::vec(atom(), 1..=3).prop_map(|xs| {
        let mut it = xs.into_iter();
        let first = it.next().unwrap_or(T::Num(1, 1));
        it.fold(first, |acc, x| T::Add(Box::new(acc), Box::new(x)))
    });
    let power = (base, 0i64..=3).prop_map(|(b, n)| T::Pow(Box::new(b), n));
    let leaf = prop_oneof![5 => leaf, 1 => power];
    leaf.prop_recursive(3, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| T::Add(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| T::Sub(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone(), any::<bool>()).prop_map(|(a, b, j)| T::Mul(Box::new(a), Box::new(b), j)),
            inner.clone().prop_map(|a| T::Neg(Box::new(a))),
            (inner, prop_oneof![-7i64..=-1, 1i64..=7], 1i64..=5).prop_map(|(a, n, d)| T::DivNum(Box::new(a), n, d)),
        ]
    })
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig { cases, failure_persistence: None, ..ProptestConfig::default() }
}

/// The symbols a derivative may be taken by.
fn by() -> impl Strategy<Value = Symbol> {
    prop_oneof![
        Just(Symbol::Q(1)),
        Just(Symbol::Q(2)),
        Just(Symbol::Q(4)),
        Just(Symbol::Qd(1)),
        Just(Symbol::param("a")),
        Just(Symbol::param("l1")),
    ]
}

/// f′(x) by the five-point stencil (error h⁴ f⁽⁵⁾/30).
fn stencil(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (-f(x + 2.0 * h) + 8.0 * f(x + h) - 8.0 * f(x - h) + f(x - 2.0 * h)) / (12.0 * h)
}

/// f′(x) by the stencil, when steps h and h/2 agree within `tolerance` (else the difference
/// cannot be trusted there: a pole of tan is near).
fn derivative(f: impl Fn(f64) -> f64, x: f64, tolerance: f64) -> Option<f64> {
    let (coarse, fine) = (stencil(&f, x, 2e-3), stencil(&f, x, 1e-3));
    (coarse.is_finite() && fine.is_finite() && (coarse - fine).abs() <= tolerance / 10.0).then_some(fine)
}

proptest! {
    #![proptest_config(config(1024))]

    /// Every constructor preserves the value: Expr arithmetic agrees with f64 arithmetic.
    #[test]
    fn constructors_preserve_the_value(t in tree(), p in point()) {
        let expected = t.value(&p);
        prop_assume!(expected.is_finite());
        let e = t.expr();
        prop_assume!(!e.is_undefined()); // an exact overflow: undefined, never wrong
        let got = e.eval(&|s| p.get(s)).unwrap();
        let tolerance = 1e-9 * (1.0 + t.magnitude(&p));
        prop_assert!((got - expected).abs() <= tolerance, "{} = {got}, f64 gives {expected}\n  {}", t.text(), e);
        // The Env route gives the same number.
        prop_assert_eq!(e.eval_in(&p.env()).unwrap(), got);
    }

    /// The plain printer's text parses back to the very same node.
    #[test]
    fn plain_text_parses_back(t in tree()) {
        let e = t.expr();
        prop_assume!(!e.is_undefined());
        let text = e.to_string();
        let back = parse(&text, &ctx());
        // Reading back may expand more than building did (quotients of sums): within the
        // parser's budget or refused as too large, never wrong.
        prop_assume!(!matches!(&back, Err(err) if err.message.contains("too large to expand")));
        prop_assert!(back.is_ok(), "`{}` does not parse: {}", text, back.unwrap_err());
        prop_assert_eq!(back.unwrap(), e, "{}", text);
    }

    /// The parser builds the canonical form the arithmetic builds.
    #[test]
    fn parsing_the_tree_gives_its_expression(t in tree()) {
        let e = t.expr();
        let parsed = parse(&t.text(), &ctx());
        // An undefined value (tan(π/2), an overflow) is an input error at its place.
        if e.is_undefined() {
            prop_assert!(parsed.is_err(), "`{}` is undefined but parses", t.text());
            return Ok(());
        }
        prop_assume!(!matches!(&parsed, Err(err) if err.message.contains("too large to expand")));
        prop_assert!(parsed.is_ok(), "`{}`: {}", t.text(), parsed.unwrap_err());
        prop_assert_eq!(parsed.unwrap(), e, "{}", t.text());
    }

    /// ∂e/∂s agrees with a finite difference of the f64 tree.
    #[test]
    fn diff_agrees_with_finite_differences(t in tree(), p in point(), s in by()) {
        prop_assume!(t.value(&p).is_finite());
        let e = t.expr();
        prop_assume!(!e.is_undefined());
        let d = e.diff(&s);
        let x = p.get(&s).unwrap();
        let tolerance = 1e-5 * (1.0 + t.magnitude(&p));
        let numeric = derivative(|x| t.value(&p.with(&s, x)), x, tolerance);
        prop_assume!(numeric.is_some()); // near a pole of tan: no trustworthy difference
        let numeric = numeric.unwrap();
        let exact = d.eval(&|v| p.get(v)).unwrap();
        let text = t.text();
        prop_assert!((exact - numeric).abs() <= tolerance, "∂/∂{s} of {text}: {exact} vs {numeric}\n  d = {d}");
    }

    /// d/dt along q → q̇ → q̈ agrees with a finite difference along a motion; None iff q̈ occurs.
    #[test]
    fn time_derivative_agrees_with_finite_differences(t in tree(), p in point()) {
        let e = t.expr();
        prop_assume!(!e.is_undefined());
        let rate = e.time_derivative();
        if e.symbols().iter().any(|s| matches!(s, Symbol::Qdd(_))) {
            prop_assert!(rate.is_none());
            return Ok(());
        }
        let Some(rate) = rate else { return Err(TestCaseError::fail(format!("no d/dt of {}", t.text()))) };
        prop_assume!(t.value(&p).is_finite());
        let tolerance = 1e-5 * (1.0 + t.magnitude(&p));
        let numeric = derivative(|time| t.value(&p.at_time(time)), 0.0, tolerance);
        prop_assume!(numeric.is_some());
        let numeric = numeric.unwrap();
        let exact = rate.eval(&|v| p.get(v)).unwrap();
        prop_assert!((exact - numeric).abs() <= tolerance, "d/dt {}: {exact} vs {numeric}", t.text());
    }
}

// ---------------------------------------------------------------------------------------
// The parser on hostile input: it answers (Ok or a placed error), quickly, never panics.
// ---------------------------------------------------------------------------------------

/// Parses within `limit`; an error's caret lies within the input and its text renders.
#[track_caller]
fn answers(input: &str, limit: Duration) -> Result<Expr, String> {
    let start = Instant::now();
    let result = parse(input, &ctx());
    let took = start.elapsed();
    let shown: String = input.chars().take(60).collect();
    assert!(took <= limit, "`{shown}…` took {took:?}");
    result.map_err(|e| {
        assert!(e.at <= input.chars().count(), "caret beyond the input of `{shown}`: {}", e.at);
        let text = e.to_string();
        assert!(text.contains('^'), "{text}");
        e.message
    })
}

/// "Quickly": what takes milliseconds alone, with room for a loaded machine (debug build).
fn quick(input: &str) -> Result<Expr, String> {
    answers(input, Duration::from_secs(2))
}

/// Pieces of input, separated by `|` (a space is a token too).
const TOKENS: &str = "q1|qd2|qdd3|d4|c12|s1|s123|a|b|l1|m2|g|pi|θ̇1|th2|2|0|1/2|0.5e3|1e999|\
                      99999999999999999999999999999999999999999|(|)|(|)|+|-|*|/|^|**| | |\
                      sin(|cos(|tan(|sqrt(|−|·|^-1|^64|^99|$|₂|ḋ4|.|e";

/// Valid input built to be expensive: big powers, products and multiple angles of sums.
fn heavy() -> impl Strategy<Value = String> {
    let leaf =
        prop::sample::select(vec!["q1", "s1", "c12", "s123", "a", "b", "(a + b + l1)", "(l1 c1 + l2 c12)", "qd1"])
            .prop_map(String::from);
    leaf.prop_recursive(4, 16, 2, |inner| {
        let exponent = prop::sample::select(vec![2, 3, 8, 16, 32, 64, -1, -2, -64]);
        prop_oneof![
            (inner.clone(), exponent).prop_map(|(x, n)| format!("({x})^{n}")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x}) ({y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("{x} + {y}")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x})/({y})")),
            (inner, prop::sample::select(vec![2, 5, 17, 64])).prop_map(|(x, k)| format!("sin({k} ({x}))")),
        ]
    })
}

/// Up to 40 tokens, concatenated.
fn soup() -> impl Strategy<Value = String> {
    prop::collection::vec(prop::sample::select(TOKENS.split('|').collect::<Vec<_>>()), 0..40).prop_map(|t| t.concat())
}

proptest! {
    #![proptest_config(config(1024))]

    #[test]
    fn the_parser_never_panics_on_arbitrary_text(input in any::<String>()) {
        let _ = answers(&input, Duration::from_secs(5));
    }

    #[test]
    fn the_parser_never_panics_on_token_soup(input in soup()) {
        let _ = answers(&input, Duration::from_secs(5));
    }
}

proptest! {
    #![proptest_config(config(128))]

    /// Expensive input is built or refused within seconds (under 1 s in release, in 8000 cases).
    #[test]
    fn the_parser_never_hangs_on_heavy_input(input in heavy()) {
        let _ = answers(&input, Duration::from_secs(5));
    }
}

#[test]
fn deep_nesting_is_refused_not_a_stack_overflow() {
    let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
    assert!(quick(&deep).unwrap_err().contains("nested"));
    assert!(quick(&format!("{}1", "-".repeat(10_000))).unwrap_err().contains("nested"));
    // Unary plus used to recurse without a limit: 100 000 of them overflowed the stack.
    assert!(quick(&format!("{}1", "+".repeat(100_000))).unwrap_err().contains("nested"));
    assert!(quick(&format!("{}1", "-+".repeat(50_000))).unwrap_err().contains("nested"));
    assert!(quick(&format!("{}q1{}", "sin(".repeat(10_000), ")".repeat(10_000))).unwrap_err().contains("nested"));
    assert!(quick(&format!("q1{}", "^2".repeat(10_000))).unwrap_err().contains("nested"));
    assert!(quick(&format!("{}1", "(-".repeat(5_000))).is_err());
    // Within the limit, nesting is fine.
    assert_eq!(quick(&format!("{}a{}", "(".repeat(150), ")".repeat(150))), Ok(Expr::param("a")));
    assert_eq!(quick(&format!("{}a", "--".repeat(90))), Ok(Expr::param("a")));
}

#[test]
fn long_flat_input_is_fine() {
    let sum = format!("{}a", "a + ".repeat(10_000));
    assert_eq!(quick(&sum), Ok(Expr::int(10_001) * Expr::param("a")));
    let product = format!("{}a", "a*".repeat(10_000));
    assert_eq!(quick(&product), Ok(Expr::param("a").powi(10_001)));
    // 2^10000 by 10 000 products, each dearer than the last: more than a reading may spend.
    assert!(quick(&"2 ".repeat(10_000)).unwrap_err().contains("too large"));
    assert_eq!(quick("1/3 + ".repeat(3_000).trim_end_matches(" + ")), Ok(Expr::int(1_000)));
}

#[test]
fn huge_numbers_and_exponents_are_refused_quickly() {
    assert!(quick("q1^99999999999999").unwrap_err().contains("too large"));
    assert!(quick("q1^-99999999999999").unwrap_err().contains("too large"));
    assert!(quick("a^(99999999999999999999999999/2)").unwrap_err().contains("too large"));
    assert_eq!(quick(&"9".repeat(100)), Ok(Expr::int(10).powi(100) - Expr::one()));
    assert!(quick(&"9".repeat(1001)).unwrap_err().contains("more than 1000 digits"));
    assert!(quick("1e-99999").is_err());
    assert!(quick("1e99999999999999999999").is_err());
    assert_eq!(quick("(10^30)^64"), Ok(Expr::int(10).powi(64).powi(30)));
    // 10^262144 would take far more than a reading may spend: refused before it is worked out.
    assert!(quick("((10^64)^64)^64").unwrap_err().contains("too large"));
    assert!(quick("123456789^123456789").unwrap_err().contains("too large"));
}

#[test]
fn expansions_too_large_to_build_are_refused_with_a_caret() {
    // (a+b+c+d)^64 has 47 905 terms and took seconds; (a+b+c+d+e)^60 took minutes.
    let ctx = ParseContext { parameters: ["a", "b", "c", "d", "e"].map(String::from).to_vec(), joints: vec![] };
    let refused = |input: &str, at: usize| {
        let start = Instant::now();
        let e = parse(input, &ctx).expect_err(input);
        assert!(start.elapsed() < Duration::from_secs(2), "{input} took {:?}", start.elapsed());
        assert!(e.message.contains("too large"), "{input}: {e}");
        assert_eq!(e.at, at, "{input}: {e}");
    };
    refused("(a+b+c+d)^64", 10);
    refused("(a+b+c+d+e)^60", 12);
    refused("(a+b+c)^64", 8);
    refused("((a+b+c+d)^-1)^-64", 15);
    refused("1/(a+b+c+d)^-64", 2);
    refused("(a+b+c+d+e)^8 (a+b+c+d+e)^8", 14); // a product of two 495-term sums
    refused("(a+b+c+d+e)^8 * (a+b+c+d+e)^8", 16);
    refused("sin(64 a + 64 b + 64 c)", 0);
    refused("(sqrt(a+b+c+d))^64", 16); // (a+b+c+d)^32
    // Large but reasonable expansions are built, and are right.
    let value = |input: &str| parse(input, &ctx).unwrap_or_else(|e| panic!("{e}"));
    let env = |s: &Symbol| match s {
        Symbol::Param(p) => Some(match &**p {
            "a" => 0.3,
            "b" => -0.2,
            "c" => 0.15,
            "d" => 0.5,
            _ => 0.1,
        }),
        _ => None,
    };
    let quartic = value("(a+b+c+d)^16");
    let nelab::symbolic::Node::Add(_, terms) = quartic.node() else { panic!("a sum") };
    assert_eq!(terms.len(), 969, "C(19, 3) monomials of degree 16 in 4 variables");
    assert!((quartic.eval(&env).unwrap() - 0.75f64.powi(16)).abs() < 1e-12);
    let binomial = value("(a + b)^64");
    let mixed = binomial.diff(&Symbol::param("a")).diff(&Symbol::param("b")).eval(&|_| Some(1.0)).unwrap();
    assert!((mixed / (64.0 * 63.0 * 2f64.powi(62)) - 1.0).abs() < 1e-14, "{mixed}");
    let middle = binomial.substitute(&|s| (*s == Symbol::param("b")).then(Expr::one)).diff(&Symbol::param("a"));
    assert_eq!(middle.eval(&|_| Some(0.0)).unwrap(), 64.0);
    assert_eq!(value("(1 + a)^64").substitute(&|_| Some(Expr::one())).as_num().cloned(), Rational::new(1 << 64, 1));
    let _ = value("(a+b+c+d+e)^12");
    let _ = value("sin(a+b+c+d+e)");
}
