//! The symbolic engine, feature by feature, as a specification.
//!
//! Every line states one fact: `check(a, b)` says the two spellings parse to the SAME
//! canonical expression (structural equality is the contract of `Expr`), `check_ne` that
//! they must not, `plain`/`unicode`/`latex` what a printer writes. The expected side is
//! always written by hand (or comes from a textbook, f64 arithmetic or a compiler), never
//! from the engine's own output.
//!
//! The second half runs the Newton–Euler recursion with `Expr` as its scalar and checks
//! it link by link against hand derivations, against the closed forms of Craig (Ex. 6.6)
//! and Spong, against Lagrange's equations (built with this engine's calculus), and
//! against the numeric recursion for every bundled robot.

mod common;

use common::Rng;
use nelab::dynamics::{self, JointKind, JointState, Quantity, Trace, Value};
use nelab::robot::{BUNDLED, RobotModel, resolve};
use nelab::symbolic::{Env, EvalError, Expr, Form, Func, ParseContext, Rational, Symbol, parse};
use std::collections::HashMap;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// Three revolute joints and one prismatic (q4 is d4), and the parameters of the examples.
const JOINTS: [JointKind; 4] = [JointKind::Revolute, JointKind::Revolute, JointKind::Revolute, JointKind::Prismatic];

fn ctx() -> ParseContext {
    ParseContext {
        parameters: ["l1", "l2", "m1", "m2", "g", "a", "b"].map(String::from).to_vec(),
        joints: JOINTS.to_vec(),
    }
}

/// An undefined value (√−1, tan(π/2), a number too large to work out) is an input error.
#[track_caller]
fn undefined_input(input: &str) -> bool {
    parse(input, &ctx()).is_err_and(|e| e.message.contains("undefined") || e.message.contains("too large"))
}

#[track_caller]
fn parse_in(input: &str, ctx: &ParseContext) -> Expr {
    parse(input, ctx).unwrap_or_else(|e| panic!("`{input}` does not parse:\n{e}"))
}

#[track_caller]
fn p(input: &str) -> Expr {
    parse_in(input, &ctx())
}

/// The two spellings are one canonical expression.
#[track_caller]
fn check(input: &str, expected: &str) {
    let (a, b) = (p(input), p(expected));
    assert_eq!(a, b, "\n  `{input}` gives  {a}\n  `{expected}` gives  {b}");
}

/// The two spellings are different expressions.
#[track_caller]
fn check_ne(input: &str, other: &str) {
    let (a, b) = (p(input), p(other));
    assert_ne!(a, b, "`{input}` and `{other}` must differ; both give {a}");
}

/// `input` is the exact number num/den.
#[track_caller]
fn number(input: &str, num: i128, den: i128) {
    assert_eq!(p(input).as_num().cloned(), Rational::new(num, den), "`{input}` gives {}", p(input));
}

#[track_caller]
fn plain(input: &str, expected: &str) {
    let e = p(input);
    assert_eq!(e.to_string(), expected, "plain text of `{input}`");
    assert_eq!(p(expected), e, "`{expected}` parses back to `{input}`");
}

#[track_caller]
fn unicode(input: &str, expected: &str) {
    assert_eq!(p(input).unicode(&JOINTS), expected, "Unicode of `{input}`");
}

#[track_caller]
fn latex(input: &str, expected: &str) {
    assert_eq!(p(input).latex(&JOINTS), expected, "LaTeX of `{input}`");
}

/// `input` is refused, with the caret at character `at` and a message containing `message`.
#[track_caller]
fn refused(input: &str, at: usize, message: &str) {
    let e = parse(input, &ctx()).expect_err(input);
    assert_eq!(e.at, at, "caret of `{input}`:\n{e}");
    assert!(e.message.contains(message), "message of `{input}`:\n{e}");
}

/// q ∈ [−π, π), q̇ ∈ [−2, 2), q̈ ∈ [−3, 3): a state for test points.
fn state(rng: &mut Rng, n: usize) -> JointState<f64> {
    common::random_state(rng, &vec![(-PI, PI); n])
}

/// An environment for the test context: parameters and a state, all given.
fn env_at(rng: &mut Rng) -> Env {
    let mut env = Env { parameters: HashMap::default(), q: vec![], qd: vec![], qdd: vec![] };
    for name in ctx().parameters {
        env.parameters.insert(name, rng.uniform(0.5, 2.0));
    }
    let state = state(rng, 4);
    (env.q, env.qd, env.qdd) = (state.q, state.qd, state.qdd);
    env
}

// ---------------------------------------------------------------------------------------
// Numbers: exact rationals, constant folding
// ---------------------------------------------------------------------------------------

#[test]
fn numbers_fold_exactly() {
    number("1/3 + 1/6", 1, 2);
    check("1/3 + 1/6", "1/2");
    number("0.1 + 0.2", 3, 10);
    check("0.1 + 0.2", "3/10");
    number("0.4318", 2159, 5000);
    number("1.5e-1", 3, 20);
    number("2.5E2", 250, 1);
    number("6/4", 3, 2);
    number("-(-3)", 3, 1);
    number("10 - 0.5*4", 8, 1);
    number("2^10", 1024, 1);
    number("2^-2", 1, 4);
    number("(2/3)^3", 8, 27);
    number("(-1/2)^3", -1, 8);
    number("4^(1/2)", 2, 1);
    number("(9/4)^(3/2)", 27, 8);
    number("2^3^2", 512, 1); // right-associative: 2^(3^2)
    number("-2^2", -4, 1); // the power binds tighter than the sign
    number("1/3 - 1/3", 0, 1);
    number("0^0", 1, 1);
    number("2^62 2^62", 1 << 124, 1);
    assert_eq!(p("1/3"), Expr::ratio(1, 3));
    assert_eq!(p("-7/21"), Expr::ratio(-1, 3));
}

#[test]
fn like_terms_merge_and_products_expand() {
    check("2 a + 3 a", "5 a");
    check("a b - b a", "0");
    check("a/2 + a/2", "a");
    check("l1 + l2 - l1", "l2");
    check("m1 m2 / m1", "m2");
    check("l1 m2", "m2 l1");
    check("a^2 a^3", "a^5");
    check("a^3 / a", "a^2");
    check("(a^2)^3", "a^6");
    check("a^-1 a", "1");
    check("(a b)^2", "a^2 b^2");
    check("(a + b)^2", "a^2 + 2 a b + b^2");
    check("(a + b)(a - b)", "a^2 - b^2");
    check("(a + b)^3 - (a - b)^3", "6 a^2 b + 2 b^3");
    check("(a + 1)^2 - 1", "a^2 + 2 a");
    check("(a + b)/2", "a/2 + b/2");
    check("2 (a + b) - 2 a", "2 b");
    check("(l1 + l2)^2 - (l1 - l2)^2", "4 l1 l2");
    check("2 m2 l1 l2 c2", "2*m2*l1*l2*cos(q2)");
    check("m2 l1 l2 c2 (2 qdd1 + qdd2)", "2 m2 l1 l2 c2 qdd1 + m2 l1 l2 c2 qdd2");
    check_ne("a + b", "a b");
    check_ne("a^2", "2 a");
    check_ne("(a + b)^2", "a^2 + b^2");
}

#[test]
fn negative_powers_of_sums_have_one_spelling() {
    check("1/(2 a + 2 b)", "1/(2 (b + a))");
    check("1/(2 a + 2 b)", "(1/2) (a + b)^-1");
    check("3/(a + b)", "3 (b + a)^-1");
    check("1/(-a - b)", "-1/(a + b)");
    check("(a + b)^-2 (a + b)^-1", "(a + b)^-3");
    check("1/(1/(a + b))", "a + b");
    check("((a + b)^-1)^-2", "a^2 + 2 a b + b^2");
    check("1/(2 a)", "(1/2) a^-1");
    check("a/(a b)", "1/b");
}

#[test]
fn square_roots() {
    check("sqrt(a)^2", "a");
    check("sqrt(a) sqrt(a)", "a");
    check("sqrt(a)^3", "a sqrt(a)");
    check("1/sqrt(a)^2", "1/a");
    check("a^(1/2)", "sqrt(a)");
    check("a^(3/2)", "a sqrt(a)");
    check("sqrt(2)^2", "2");
    check("sqrt(4)", "2");
    check("sqrt(9/4)", "3/2");
    check("sqrt(0)", "0");
    check("sqrt(a + b)^2", "a + b");
    // √(a²) is |a|, not a.
    check_ne("sqrt(a^2)", "a");
    assert!(undefined_input("sqrt(-1)"));
}

// ---------------------------------------------------------------------------------------
// Trigonometry
// ---------------------------------------------------------------------------------------

#[test]
fn trig_is_exact_at_multiples_of_a_quarter_turn() {
    check("cos(pi/2)", "0");
    check("sin(pi/2)", "1");
    check("sin(pi)", "0");
    check("cos(pi)", "-1");
    check("sin(3 pi/2)", "-1");
    check("cos(3 pi/2)", "0");
    check("cos(2 pi)", "1");
    check("sin(-pi/2)", "-1");
    check("sin(5 pi/2)", "1");
    check("cos(-7 pi/2)", "0");
    check("sin(101 pi)", "0");
    check("cos(101 pi)", "-1");
    check("sin(q1 + pi/2)", "cos(q1)");
    check("cos(q1 + pi/2)", "-sin(q1)");
    check("cos(q1 - pi)", "-cos(q1)");
    check("sin(q1 - pi)", "-sin(q1)");
    check("sin(q1 + 2 pi)", "sin(q1)");
    check("cos(q1 + 3 pi/2)", "sin(q1)");
    check("cos(pi/2 - q1)", "sin(q1)");
    check("sin(pi - q1)", "sin(q1)");
    check("tan(pi/4)", "1");
    check("tan(q1 + pi)", "tan(q1)");
}

#[test]
fn trig_is_exact_at_multiples_of_pi_over_6_and_4() {
    check("sin(pi/6)", "1/2");
    check("cos(pi/6)", "sqrt(3)/2");
    check("sin(pi/4)", "sqrt(2)/2");
    check("cos(pi/4)", "sqrt(2)/2");
    check("sin(pi/3)", "sqrt(3)/2");
    check("cos(pi/3)", "1/2");
    check("sin(2 pi/3)", "sqrt(3)/2");
    check("cos(2 pi/3)", "-1/2");
    check("sin(3 pi/4)", "sqrt(2)/2");
    check("cos(3 pi/4)", "-sqrt(2)/2");
    check("sin(5 pi/6)", "1/2");
    check("cos(5 pi/6)", "-sqrt(3)/2");
    check("sin(7 pi/6)", "-1/2");
    check("sin(-pi/4)", "-sqrt(2)/2");
    check("cos(11 pi/6)", "sqrt(3)/2");
    check("sin(11 pi/6)", "-1/2");
    check("sin(pi/4)^2", "1/2");
    check("tan(pi/3)", "sqrt(3)");
    check("sin(q1 + pi/6)", "sin(q1) sqrt(3)/2 + cos(q1)/2");
    // Other multiples stay exact atoms, reduced to the first quadrant.
    check("sin(7 pi/12)", "cos(pi/12)");
    check("sin(pi/12)^2 + cos(pi/12)^2", "1");
    // The exact values are the right ones.
    let value = |s: &str| p(s).eval(&|_| None).unwrap();
    for k in -12..=24 {
        let x = f64::from(k) * PI / 12.0;
        let (s, c) = (value(&format!("sin({k} pi/12)")), value(&format!("cos({k} pi/12)")));
        assert!((s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15, "k = {k}: {s} {c}");
    }
}

#[test]
fn parity() {
    check("sin(-q1)", "-sin(q1)");
    check("cos(-q1)", "cos(q1)");
    check("sin(-2 q1)", "-2 s1 c1");
    check("sin(-a)", "-sin(a)");
    check("sin(-1)", "-sin(1)");
    check("cos(-q1 - q2)", "c12");
    check("sin(q2 - q1)", "s2 c1 - c2 s1");
    check("sin(-q1/2)", "-sin(q1/2)");
}

#[test]
fn sin_squared_plus_cos_squared_is_one_in_any_arrangement() {
    check("sin(q1)^2 + cos(q1)^2", "1");
    check("s1^2 + c1^2", "1");
    check("c1^2 + s1^2 - 1", "0");
    check("(s1^2 + c1^2)^3", "1");
    check("s12^2 + c12^2", "1");
    check("s123^2 + c123^2", "1");
    check("sin(a)^2 + cos(a)^2", "1");
    check("sin(q1/2)^2 + cos(q1/2)^2", "1");
    check("sin(1)^2 + cos(1)^2", "1");
    check("m1 s1^2 + m1 c1^2", "m1");
    check("s1^2 c2^2 + s1^2 s2^2 + c1^2", "1");
    check("(s1 c2)^2 + (s1 s2)^2 + c1^2", "1");
    check("s1^4 - c1^4", "s1^2 - c1^2");
    check("s1^2", "1 - c1^2");
    check("s1^3 + s1 c1^2", "s1");
    check("(l1 c1 + l2 c12)^2 + (l1 s1 + l2 s12)^2", "l1^2 + l2^2 + 2 l1 l2 c2");
    check_ne("s1^2 + c2^2", "1");
}

#[test]
fn angle_sums_and_multiple_angles_expand() {
    check("c12", "c1 c2 - s1 s2");
    check("s12", "s1 c2 + c1 s2");
    check("s123", "s1 c2 c3 + c1 s2 c3 + c1 c2 s3 - s1 s2 s3");
    check("c123", "c1 c2 c3 - s1 s2 c3 - s1 c2 s3 - c1 s2 s3");
    check("c21", "c12");
    check("cos(q1 - q2)", "c1 c2 + s1 s2");
    check("sin(q1 + a)", "s1 cos(a) + c1 sin(a)");
    check("sin(q1 + 1)", "s1 cos(1) + c1 sin(1)");
    check("sin(2 q1)", "2 s1 c1");
    check("s11", "2 s1 c1");
    check("cos(2 q1)", "c1^2 - s1^2");
    check("cos(2 q1)", "2 c1^2 - 1");
    check("cos(2 q1)", "1 - 2 s1^2");
    check("sin(3 q1)", "3 s1 - 4 s1^3");
    check("cos(3 q1)", "4 c1^3 - 3 c1");
    check("sin(2 q1 + 2 q2)", "2 s12 c12");
    check("sin(q1) cos(q2) - cos(q1) sin(q2)", "sin(q1 - q2)");
}

// ---------------------------------------------------------------------------------------
// The student shortcuts of SPEC §4
// ---------------------------------------------------------------------------------------

#[test]
fn juxtaposition_powers_and_operators() {
    check("2 m2 l1 l2 c2", "2*m2*l1*l2*c2");
    check("2(a + b)", "2*(a + b)");
    check("(a)(b)", "a*b");
    check("a b^2", "a*(b^2)");
    check("2 a / 3 b", "(2*a/3)*b"); // left to right at the level of * and /
    check("1/2 m2 l1^2", "m2*l1^2/2");
    check("a**2", "a^2");
    check("a**-1", "1/a");
    check("-a^2", "-(a^2)");
    check("a − b", "a - b");
    check("a·b", "a*b");
    check("a×b", "a*b");
    check("c2 (2 qdd1 + qdd2)", "cos(q2)*(2*qdd1 + qdd2)");
    check("+a", "a");
}

#[test]
fn joint_variable_aliases() {
    for (alias, canonical) in [
        ("theta1", "q1"),
        ("th2", "q2"),
        ("θ3", "q3"),
        ("θ₃", "q3"),
        ("d4", "q4"),
        ("dq1", "qd1"),
        ("thd2", "qd2"),
        ("thetad3", "qd3"),
        ("θ̇1", "qd1"),
        ("θ̇₁", "qd1"),
        ("d\u{307}4", "qd4"),
        ("\u{1e0b}4", "qd4"), // ḋ precomposed: the NFC form of what the Unicode printer writes
        ("ddq1", "qdd1"),
        ("thdd2", "qdd2"),
        ("thetadd3", "qdd3"),
        ("θ̈1", "qdd1"),
        ("d\u{308}₄", "qdd4"),
    ] {
        check(alias, canonical);
    }
    assert_eq!(p("q1"), Expr::q(1));
    assert_eq!(p("qd2"), Expr::qd(2));
    assert_eq!(p("qdd3"), Expr::qdd(3));
    assert_eq!(p("d4"), Expr::q(4));
}

#[test]
fn craig_abbreviations() {
    check("c1", "cos(q1)");
    check("s2", "sin(q2)");
    check("c12", "cos(q1 + q2)");
    check("s123", "sin(q1 + q2 + q3)");
    check("s23", "sin(th2 + theta3)");
    assert_eq!(p("c1"), Expr::q(1).cos());
    assert_eq!(p("s12"), (Expr::q(1) + Expr::q(2)).sin());
}

#[test]
fn a_parameter_named_like_a_shortcut_wins() {
    let names = ["c1", "s12", "th1", "d2", "q3", "qd1", "pi2"];
    let ctx = ParseContext { parameters: names.map(String::from).to_vec(), joints: JOINTS.to_vec() };
    for name in names {
        assert_eq!(parse_in(name, &ctx), Expr::param(name), "`{name}` is the parameter");
    }
    assert_eq!(parse_in("c2", &ctx), Expr::q(2).cos(), "other abbreviations still work");
    assert_eq!(parse_in("q1", &ctx), Expr::q(1));
}

#[test]
fn wrong_spellings_are_refused_with_a_caret() {
    refused("theta4", 0, "revolute spelling"); // joint 4 is prismatic
    refused("a + d1", 4, "prismatic spelling"); // joint 1 is revolute
    refused("q5", 0, "the robot has 4 joints");
    refused("2 c5", 2, "unknown name `c5`");
    refused("q0", 0, "unknown name");
    refused("a + * b", 4, "expected a value");
    refused("(a + b", 6, "expected `)`");
    refused("a )", 2, "unmatched");
    refused("sin q1", 4, "parentheses");
    refused("a $ b", 2, "unexpected character");
    refused("a^b", 2, "must be a number");
    refused("a^(1/3)", 2, "whole number or a half");
    refused("", 0, "end of the expression");
    let hint = parse("m22", &ctx()).unwrap_err().hint.unwrap_or_default();
    assert!(hint.contains("did you mean `m2`"), "{hint}");
}
// ---------------------------------------------------------------------------------------
// Big numbers and division by zero
// ---------------------------------------------------------------------------------------

#[test]
fn big_numbers_are_exact() {
    // The values, from Python's integers and fractions.
    let exact = |input: &str, value: &str| assert_eq!(p(input).to_string(), value, "`{input}`");
    exact("2^62 * 2^62 * 2^62", "98079714615416886934934209737619787751599303819750539264");
    exact("170141183460469231731687303715884105727 + 1", "170141183460469231731687303715884105728");
    exact("-(2^64) * 2^63", "-170141183460469231731687303715884105728");
    exact("-(-(2^64) * 2^63)", "170141183460469231731687303715884105728");
    assert_eq!(p("(2^63)^2 a + (2^63)^2 a"), p("2 * 2^63 * 2^63 a"));
    let big = Expr::int(2).powi(62);
    let mut product = big.clone();
    for _ in 0..3 {
        product *= big.clone();
    }
    assert_eq!(product, Expr::int(2).powi(248));
    // Past i128 and back: the same value is the same node.
    assert_eq!(product.clone() / Expr::int(2).powi(248), Expr::one());
    assert_eq!((Expr::int(i64::MAX) * Expr::int(i64::MAX) * Expr::int(4)) / Expr::int(4), Expr::int(i64::MAX).powi(2));
    let huge = |n: i128, d: i128| Expr::num(Rational::new(n, d).unwrap());
    let r = huge(10i128.pow(30) + 1, 10i128.pow(30) + 7);
    assert_eq!(
        (r.clone() * r.clone()).to_string(),
        "1000000000000000000000000000002000000000000000000000000000001/1000000000000000000000000000014000000000000000000000000000049"
    );
    assert_eq!(
        (r.clone() + huge(1, 10i128.pow(30) + 9)).to_string(),
        "1000000000000000000000000000011000000000000000000000000000016/1000000000000000000000000000016000000000000000000000000000063"
    );
    // Substitute numbers for everything and the result is the number eval gives.
    let mut rng = Rng::new(7);
    let env = env_at(&mut rng);
    let all = |s: &Symbol| env.get(s).and_then(|x| Rational::from_decimal(&format!("{x:.3}"))).map(Expr::num);
    let poly = p("(a + b q1)^3 - 2 a qd2 qdd3 + m1/m2");
    let exact = poly.substitute(&all).as_num().expect("a number").to_f64();
    let rounded = |s: &Symbol| env.get(s).map(|x| format!("{x:.3}").parse::<f64>().unwrap());
    assert!((exact - poly.eval(&rounded).unwrap()).abs() < 1e-9 * exact.abs().max(1.0));
}

#[test]
fn evaluation() {
    let mut rng = Rng::new(11);
    for _ in 0..20 {
        let env = env_at(&mut rng);
        let get = |name: &str| env.parameters[name];
        let (q, qd, qdd) = (&env.q, &env.qd, &env.qdd);
        let value = p("2 m2 l1 l2 c2 + s123 qd1^2 - qdd3/a + sqrt(b) + pi d4").eval_in(&env).unwrap();
        let expected = 2.0 * get("m2") * get("l1") * get("l2") * q[1].cos()
            + (q[0] + q[1] + q[2]).sin() * qd[0] * qd[0]
            - qdd[2] / get("a")
            + get("b").sqrt()
            + PI * q[3];
        assert!((value - expected).abs() < 1e-12 * (1.0 + expected.abs()), "{value} vs {expected}");
    }
    let unbound = (p("a + l1") * Expr::q(9)).eval(&|s| if *s == Symbol::param("a") { Some(1.0) } else { None });
    assert!(matches!(unbound, Err(EvalError::Unbound(_))));
    assert_eq!(p("a q1").eval_in(&Env::default()), Err(EvalError::Unbound(Symbol::param("a"))));
}

// ---------------------------------------------------------------------------------------
// Printers
// ---------------------------------------------------------------------------------------

#[test]
fn plain_printer() {
    // Terms and factors in the documented order: q̈, q̇, q, parameters by name, π, functions.
    plain("b + a", "a + b");
    plain("a - b", "a - b");
    plain("-a", "-a");
    plain("1/3", "1/3");
    plain("-1/3", "-1/3");
    plain("a/3", "a/3");
    plain("2 a/3", "2*a/3");
    plain("-2 a/3 + b", "b - 2*a/3"); // a positive term leads
    plain("1/(a b)", "1/(a*b)");
    plain("a/(3 b)", "a/(3*b)");
    plain("1/(a + b)", "1/(a + b)");
    plain("a^2 b^-3", "a^2/b^3");
    plain("2 m2 l1 l2 c2", "2*l1*l2*m2*cos(q2)");
    plain("m2 qdd1 + qd1^2", "qdd1*m2 + qd1^2");
    plain("1 + c1", "cos(q1) + 1");
    plain("1 - c1", "1 - cos(q1)");
    plain("s1^2", "1 - cos(q1)^2");
    plain("-a - b", "-a - b");
    plain("(a + b)^-2", "(a + b)^-2"); // not 1/(a + b)^2, which reads back as 1/(a^2 + 2*a*b + b^2)
    plain("a (a + b)^-1 / b", "a*(a + b)^-1/b"); // not a/((a + b)*b): that reads back as a/(a*b + b^2)
    plain("3/(a + b)", "3/(a + b)");
    plain("1/(3 (a + b))", "1/(3*(a + b))");
    // sin(x)^2 below the line would read back as 1 - cos(x)^2 (found by the fuzzer).
    plain("s1^-2", "sin(q1)^-2");
    plain("1/s1", "1/sin(q1)");
    plain("a/(b s1)", "a/(b*sin(q1))");
    plain("c3^-2 s3^-2 / 25000", "sin(q3)^-2/(25000*cos(q3)^2)");
    let found = p(".34224/s24/s33/s24/s33");
    assert_eq!(p(&found.to_string()), found, "{found}");
    // Exponents beyond the parser's 64 (built by nesting) print as nested powers (found by the fuzzer).
    plain("(q1^64)^64 q1", "((q1^64)^64*q1)");
    plain("(q1^-64)^2", "1/((q1^2)^64)");
    plain("((a + b)^-8)^11", "(((a + b)^-1)^64*(a + b)^-24)");
    plain("(s1^-8)^11", "((sin(q1)^-1)^64*sin(q1)^-24)");
    let huge = p("((((((((((q1^64)^64)^64)^64)^64)^64)^64)^64)^64)^64) / q2^7");
    assert_eq!(p(&huge.to_string()), huge, "{huge}");
    plain("c12", "cos(q1)*cos(q2) - sin(q1)*sin(q2)");
    plain("sqrt(a)^3", "a*sqrt(a)");
    plain("pi q1", "q1*pi");
    plain("sin(q1/2)", "sin(q1/2)");
    plain("sin(pi/12)", "sin(pi/12)");
    plain("cos(3)", "cos(3)");
    plain("d4 + qd4", "qd4 + q4");
    // Textbook layouts print as plain text too, and read back to the expanded expression.
    let textbook = craig_term_form().plain();
    assert_eq!(textbook, "m2*l1*l2*cos(q2)*(2*qdd1 + qdd2) - m2*l1*l2*sin(q2)*qd2^2"); // its own order
    assert_eq!(p(&textbook), p("m2 l1 l2 c2 (2 qdd1 + qdd2) - m2 l1 l2 s2 qd2^2"));
    let param = |n: &str| Form::Sym(Symbol::param(n));
    let nested = Form::sum(vec![param("a"), Form::Sum(vec![param("b"), param("l1")]).negate()]);
    assert_eq!(nested.plain(), "a - (b + l1)");
}

#[test]
fn unicode_printer() {
    unicode("qd1", "θ̇₁");
    unicode("qdd2", "θ̈₂");
    unicode("q3", "θ₃");
    unicode("q4", "d₄");
    unicode("qd4", "d\u{307}₄"); // ḋ₄, decomposed like θ̇₁ (which has no precomposed form)
    unicode("qdd4", "d\u{308}₄");
    unicode("m2 l1^2", "l₁² m₂");
    unicode("a - b", "a − b");
    unicode("-a", "−a");
    unicode("2 qdd1", "2θ̈₁");
    unicode("q1^3", "θ₁³");
    unicode("a^10", "a¹⁰");
    unicode("a^-2", "1/a²");
    unicode("a/3", "a/3");
    unicode("sqrt(a)", "√a");
    unicode("sqrt(a + b)", "√(a + b)");
    unicode("pi", "π");
    unicode("c1", "c₁");
    unicode("s2 qd1^2", "θ̇₁² s₂");
    unicode("cos(q4)", "cos(d₄)"); // no abbreviation for a prismatic joint
    unicode("m2 l1 l2 s2 qd1^2 - 2 qd2", "θ̇₁² l₁ l₂ m₂ s₂ − 2θ̇₂");
    // Closed forms in textbook layout are `Form`s: c₁₂ for cos(q1 + q2), factored sums.
    let sym = |s: Symbol| Form::Sym(s);
    let q12 = Form::Sum(vec![sym(Symbol::Q(1)), sym(Symbol::Q(2))]);
    assert_eq!(Form::Call(Func::Cos, Box::new(q12.clone())).unicode(&JOINTS), "c₁₂");
    assert_eq!(Form::Call(Func::Sin, Box::new(q12)).latex(&JOINTS), "s_{12}");
    let textbook = craig_term_form();
    assert_eq!(textbook.unicode(&JOINTS), "m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂) − m₂ l₁ l₂ s₂ θ̇₂²");
    // What the Unicode printer writes without superscripts, the parser reads.
    for input in ["qd1 m2 l1", "2 qdd1 + qdd2", "l1 m2 - qd4", "s2 qd1 - c1", "d4 qd4 qdd4", "m2 l1 l2 c2 qdd1"] {
        let e = p(input);
        assert_eq!(parse_in(&e.unicode(&JOINTS), &ctx()), e, "{}", e.unicode(&JOINTS));
    }
}

/// m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂) − m₂ l₁ l₂ s₂ θ̇₂², laid out by hand.
fn craig_term_form() -> Form {
    let param = |n: &str| Form::Sym(Symbol::param(n));
    let q2 = || Box::new(Form::Sym(Symbol::Q(2)));
    let inner = Form::Sum(vec![
        Form::product(vec![Form::Num(Rational::integer(2)), Form::Sym(Symbol::Qdd(1))]),
        Form::Sym(Symbol::Qdd(2)),
    ]);
    let first = Form::product(vec![param("m2"), param("l1"), param("l2"), Form::Call(Func::Cos, q2()), inner]);
    let second = Form::product(vec![
        param("m2"),
        param("l1"),
        param("l2"),
        Form::Call(Func::Sin, q2()),
        Form::Power(Box::new(Form::Sym(Symbol::Qd(2))), 2),
    ]);
    Form::sum(vec![first, second.negate()])
}

#[test]
fn latex_printer() {
    latex("qd1", r"\dot{\theta}_{1}");
    latex("qdd1", r"\ddot{\theta}_{1}");
    latex("q2", r"\theta_{2}");
    latex("q4", "d_{4}");
    latex("qd4", r"\dot{d}_{4}");
    latex("c1", "c_{1}");
    latex("1/3", r"\frac{1}{3}");
    latex("a/3", r"\frac{a}{3}");
    latex("2 a b/3", r"\frac{2 a b}{3}");
    latex("1/a^2", r"\frac{1}{a^{2}}");
    latex("sqrt(a)", r"\sqrt{a}");
    latex("sin(a)", r"\sin\left(a\right)");
    latex("m2 l1^2", "l_{1}^{2} m_{2}");
    latex("a - b", "a - b");
    latex("pi", r"\pi");
    latex("c2^2 qd1", r"\dot{\theta}_{1} c_{2}^{2}");
    assert_eq!(
        craig_term_form().latex(&JOINTS),
        concat!(
            r"m_{2} l_{1} l_{2} c_{2} \left(2 \ddot{\theta}_{1} + \ddot{\theta}_{2}\right)",
            r" - m_{2} l_{1} l_{2} s_{2} \dot{\theta}_{2}^{2}"
        )
    );
}

// ---------------------------------------------------------------------------------------
// The symbolic recursion
// ---------------------------------------------------------------------------------------

fn model_ctx(model: &RobotModel) -> ParseContext {
    ParseContext { parameters: model.parameters.iter().map(|p| p.name.clone()).collect(), joints: model.joint_kinds() }
}

fn symbolic_trace(id: &str) -> (RobotModel, Trace<Expr>) {
    let model = resolve(id).unwrap_or_else(|e| panic!("{id}: {e:?}"));
    let trace = dynamics::trace(&model.symbolic(), &model.symbolic_state());
    (model, trace)
}

/// The vector `quantity` of iteration `link` equals the hand-derived components.
#[track_caller]
fn vector_is(model: &RobotModel, trace: &Trace<Expr>, quantity: Quantity, link: usize, expected: [&str; 3]) {
    let step = trace.get(quantity, link).unwrap_or_else(|| panic!("no {quantity:?} for link {link}"));
    let Value::Vector(v) = &step.value else { panic!("{quantity:?} is not a vector") };
    for (k, text) in expected.iter().enumerate() {
        let want = parse_in(text, &model_ctx(model));
        assert_eq!(
            v[k],
            want,
            "\n{} component {k} of link {link} ({}):\n  got      {}\n  expected {}",
            step.notation(),
            model.id,
            v[k],
            want
        );
    }
}

#[track_caller]
fn taus_are(model: &RobotModel, trace: &Trace<Expr>, expected: &[&str]) {
    assert_eq!(trace.tau.len(), expected.len());
    for (k, text) in expected.iter().enumerate() {
        let want = parse_in(text, &model_ctx(model));
        assert_eq!(
            trace.tau[k],
            want,
            "\nτ{} of {}:\n  got      {}\n  expected {}",
            k + 1,
            model.id,
            trace.tau[k],
            want
        );
    }
}

/// Craig, Example 6.6 (eq. 6.46), in Craig's notation (θ = q, c12 = cos(q1 + q2)).
const CRAIG_TAU: [&str; 2] = [
    "m2 l2^2 (thdd1 + thdd2) + m2 l1 l2 c2 (2 thdd1 + thdd2) + (m1 + m2) l1^2 thdd1 - m2 l1 l2 s2 thd2^2 \
     - 2 m2 l1 l2 s2 thd1 thd2 + m2 l2 g c12 + (m1 + m2) l1 g c1",
    "m2 l1 l2 c2 thdd1 + m2 l1 l2 s2 thd1^2 + m2 l2 g c12 + m2 l2^2 (thdd1 + thdd2)",
];

#[test]
fn planar2r_link_by_link_in_the_notes_frames() {
    use Quantity::*;
    let (model, t) = symbolic_trace("planar2r");
    vector_is(&model, &t, Omega, 1, ["0", "0", "qd1"]);
    vector_is(&model, &t, OmegaDot, 1, ["0", "0", "qdd1"]);
    // Eq. 13 with v̇0 = −g = [0, g, 0], ¹R0 = Rz(q1)ᵀ and ¹P = [l1, 0, 0]:
    // ¹R0 v̇0 = [g s1, g c1, 0], ω̇ × P = [0, l1 qdd1, 0], ω × (ω × P) = [−l1 qd1², 0, 0].
    vector_is(&model, &t, VDot, 1, ["g s1 - l1 qd1^2", "g c1 + l1 qdd1", "0"]);
    vector_is(&model, &t, VcDot, 1, ["g s1 - l1 qd1^2", "g c1 + l1 qdd1", "0"]); // m1 at the origin of {1}
    vector_is(&model, &t, F, 1, ["m1 (g s1 - l1 qd1^2)", "m1 (g c1 + l1 qdd1)", "0"]);
    vector_is(&model, &t, N, 1, ["0", "0", "0"]); // point mass
    vector_is(&model, &t, Omega, 2, ["0", "0", "qd1 + qd2"]);
    vector_is(&model, &t, OmegaDot, 2, ["0", "0", "qdd1 + qdd2"]);
    // ²R1 ¹v̇1 + ω̇2 × [l2, 0, 0] + ω2 × (ω2 × [l2, 0, 0]), with ²R1 = Rz(q2)ᵀ.
    let x = "c2 (g s1 - l1 qd1^2) + s2 (g c1 + l1 qdd1) - l2 (qd1 + qd2)^2";
    let y = "-s2 (g s1 - l1 qd1^2) + c2 (g c1 + l1 qdd1) + l2 (qdd1 + qdd2)";
    vector_is(&model, &t, VDot, 2, [x, y, "0"]);
    vector_is(
        &model,
        &t,
        VDot,
        2,
        [
            "g s12 - l1 c2 qd1^2 + l1 s2 qdd1 - l2 (qd1 + qd2)^2",
            "g c12 + l1 s2 qd1^2 + l1 c2 qdd1 + l2 (qdd1 + qdd2)",
            "0",
        ],
    );
    vector_is(&model, &t, N, 2, ["0", "0", "0"]);
    // ²f₂ = 0, so the force on link 2 at joint 2, in {1}, is ¹R2 m2 ²v̇2.
    vector_is(
        &model,
        &t,
        Quantity::f,
        2,
        [&format!("m2 (c2 ({x}) - s2 ({y}))"), &format!("m2 (s2 ({x}) + c2 ({y}))"), "0"],
    );
    taus_are(&model, &t, &CRAIG_TAU);
}

#[test]
fn planar2r_mdh_link_by_link_in_craigs_frames() {
    use Quantity::*;
    let (model, t) = symbolic_trace("planar2r-mdh");
    // Craig, Example 6.6, the outward iterations.
    vector_is(&model, &t, Omega, 1, ["0", "0", "thd1"]);
    vector_is(&model, &t, OmegaDot, 1, ["0", "0", "thdd1"]);
    vector_is(&model, &t, VDot, 1, ["g s1", "g c1", "0"]);
    vector_is(&model, &t, VcDot, 1, ["-l1 thd1^2 + g s1", "l1 thdd1 + g c1", "0"]);
    vector_is(&model, &t, F, 1, ["-m1 l1 thd1^2 + m1 g s1", "m1 l1 thdd1 + m1 g c1", "0"]);
    vector_is(&model, &t, N, 1, ["0", "0", "0"]);
    vector_is(&model, &t, Omega, 2, ["0", "0", "thd1 + thd2"]);
    vector_is(&model, &t, OmegaDot, 2, ["0", "0", "thdd1 + thdd2"]);
    let vx = "l1 thdd1 s2 - l1 thd1^2 c2 + g s12";
    let vy = "l1 thdd1 c2 + l1 thd1^2 s2 + g c12";
    vector_is(&model, &t, VDot, 2, [vx, vy, "0"]);
    let cx = format!("{vx} - l2 (thd1 + thd2)^2");
    let cy = format!("{vy} + l2 (thdd1 + thdd2)");
    vector_is(&model, &t, VcDot, 2, [&cx, &cy, "0"]);
    vector_is(&model, &t, F, 2, [&format!("m2 ({cx})"), &format!("m2 ({cy})"), "0"]);
    // The inward iterations: ²f₂ = F₂, ²n₂ = [0, 0, τ2]; ¹n₁ = [0, 0, τ1].
    vector_is(&model, &t, Quantity::f, 2, [&format!("m2 ({cx})"), &format!("m2 ({cy})"), "0"]);
    vector_is(&model, &t, Quantity::n, 2, ["0", "0", CRAIG_TAU[1]]);
    vector_is(&model, &t, Quantity::n, 1, ["0", "0", CRAIG_TAU[0]]);
    taus_are(&model, &t, &CRAIG_TAU);
    // The same physical arm in the notes' frames: the very same closed form.
    let (_, standard) = symbolic_trace("planar2r");
    assert_eq!(t.tau, standard.tau);
}

#[test]
fn planar2r_rods_is_spongs_closed_form() {
    let (model, t) = symbolic_trace("planar2r-rods");
    // Spong, Hutchinson, Vidyasagar, ch. 7, planar elbow manipulator.
    let m11 = "m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 c2) + I1 + I2";
    let m12 = "m2 (lc2^2 + l1 lc2 c2) + I2";
    let m22 = "m2 lc2^2 + I2";
    let h = "(-m2 l1 lc2 s2)";
    let phi1 = "(m1 lc1 + m2 l1) g c1 + m2 lc2 g c12";
    let phi2 = "m2 lc2 g c12";
    let tau1 = format!("({m11}) qdd1 + ({m12}) qdd2 + {h} qd2^2 + 2 {h} qd1 qd2 + {phi1}");
    let tau2 = format!("({m12}) qdd1 + ({m22}) qdd2 - {h} qd1^2 + {phi2}");
    vector_is(&model, &t, Quantity::Omega, 2, ["0", "0", "qd1 + qd2"]);
    // ¹v̇c1 = ¹v̇1 + ω̇1 × Pc1 + ω1 × (ω1 × Pc1), with Pc1 = [lc1 − l1, 0, 0].
    vector_is(&model, &t, Quantity::VcDot, 1, ["g s1 - lc1 qd1^2", "g c1 + lc1 qdd1", "0"]);
    vector_is(&model, &t, Quantity::N, 1, ["0", "0", "I1 qdd1"]);
    vector_is(&model, &t, Quantity::N, 2, ["0", "0", "I2 (qdd1 + qdd2)"]);
    taus_are(&model, &t, &[&tau1, &tau2]);
}

/// τ of a planar arm of rods from Lagrange's equations, τᵢ = d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ,
/// with L = Σ ½ mᵢ |v_ci|² + ½ Iᵢ ωᵢ² − mᵢ g y_ci; link i has length lᵢ, its centre of mass
/// lcᵢ from joint i and inertia Iᵢ about it (`None`: point masses at the ends, as Craig's).
fn lagrange_planar(n: usize, rods: bool) -> Vec<Expr> {
    let name = |base: &str, i: usize| Expr::param(&format!("{base}{i}"));
    let g = Expr::param("g");
    let half = Expr::ratio(1, 2);
    let (mut lagrangian, mut x, mut y, mut angle) = (Expr::zero(), Expr::zero(), Expr::zero(), Expr::zero());
    for i in 1..=n {
        angle += Expr::q(i);
        let to_com = if rods { name("lc", i) } else { name("l", i) };
        let (xc, yc) = (x.clone() + to_com.clone() * angle.cos(), y.clone() + to_com * angle.sin());
        let (vx, vy) = (xc.time_derivative().unwrap(), yc.time_derivative().unwrap());
        let omega = angle.time_derivative().unwrap();
        let m = name("m", i);
        lagrangian += half.clone() * m.clone() * (vx.clone() * vx + vy.clone() * vy) - m * g.clone() * yc;
        if rods {
            lagrangian += half.clone() * name("I", i) * omega.clone() * omega;
        }
        x += name("l", i) * angle.cos();
        y += name("l", i) * angle.sin();
    }
    (1..=n)
        .map(|i| {
            let momentum = lagrangian.diff(&Symbol::Qd(i));
            momentum.time_derivative().unwrap() - lagrangian.diff(&Symbol::Q(i))
        })
        .collect()
}

#[test]
fn the_recursion_agrees_with_lagrange_structurally() {
    for (id, n, rods) in
        [("planar2r", 2, false), ("planar2r-mdh", 2, false), ("planar2r-rods", 2, true), ("planar3r", 3, true)]
    {
        let model = resolve(id).unwrap();
        let tau = dynamics::tau(&model.symbolic(), &model.symbolic_state());
        let lagrange = lagrange_planar(n, rods);
        for i in 0..n {
            assert_eq!(
                tau[i],
                lagrange[i],
                "\n{id}: τ{}\n  Newton–Euler {}\n  Lagrange     {}",
                i + 1,
                tau[i],
                lagrange[i]
            );
        }
    }
}

#[test]
fn symbolic_tau_evaluates_to_the_numeric_tau_for_every_bundled_robot() {
    let mut rng = Rng::new(2024);
    for (id, _) in BUNDLED {
        let model = resolve(id).unwrap();
        let symbolic = dynamics::tau(&model.symbolic(), &model.symbolic_state());
        let numeric_robot = model.numeric();
        let n = model.dof();
        for _ in 0..20 {
            let state = state(&mut rng, n);
            let env = model.env(&state);
            let numeric = dynamics::tau(&numeric_robot, &state);
            for i in 0..n {
                let value =
                    symbolic[i].eval_in(&env).unwrap_or_else(|e| panic!("{id}: τ{} does not evaluate: {e}", i + 1));
                let tolerance = 1e-9 * numeric[i].abs().max(1.0);
                assert!(
                    (value - numeric[i]).abs() <= tolerance,
                    "{id}: τ{} = {value} symbolically, {} numerically at {state:?}",
                    i + 1,
                    numeric[i]
                );
            }
        }
    }
}

#[test]
fn symbolic_tau_is_free_of_undefined_and_of_stray_symbols() {
    for (id, _) in BUNDLED {
        let model = resolve(id).unwrap();
        let names: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
        for (i, tau) in dynamics::tau(&model.symbolic(), &model.symbolic_state()).iter().enumerate() {
            assert!(!tau.is_undefined(), "{id}: τ{} is undefined", i + 1);
            for s in tau.symbols() {
                let known = match &s {
                    Symbol::Param(p) => names.contains(&&**p),
                    Symbol::Q(j) | Symbol::Qd(j) | Symbol::Qdd(j) => (1..=model.dof()).contains(j),
                };
                assert!(known, "{id}: τ{} uses {s}", i + 1);
            }
            // τ is linear in the accelerations (M(q) q̈ + …).
            for j in 1..=model.dof() {
                assert!(
                    tau.diff(&Symbol::Qdd(j)).diff(&Symbol::Qdd(j)).is_zero(),
                    "{id}: τ{} is not linear in qdd{j}",
                    i + 1
                );
            }
        }
    }
}

#[test]
fn the_plain_text_of_a_symbolic_tau_parses_back() {
    for id in ["planar2r", "planar3r", "stanford-rrp", "scara", "cylindrical"] {
        let model = resolve(id).unwrap();
        for (i, tau) in dynamics::tau(&model.symbolic(), &model.symbolic_state()).iter().enumerate() {
            let text = tau.to_string();
            assert_eq!(parse_in(&text, &model_ctx(&model)), *tau, "{id}: τ{} = {text}", i + 1);
        }
    }
}
