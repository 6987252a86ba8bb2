//! Exact numbers without limits (issue 10): float data of 17 significant digits stays exact
//! through `derive`, `check` and `trace`, checked against the numeric recursion and Craig's
//! Example 6.6; big rationals obey the field laws, agree with num-rational (the big path's
//! own crate, an oracle for the small path) and with f64 as Rust rounds it.

mod common;

use common::{Rng, craig_example_6_6, random_state, scratch};
use nelab::dynamics::{JointState, tau};
use nelab::robot::{RobotModel, resolve};
use nelab::symbolic::{Expr, ParseContext, Rational, parse};
use num_bigint::BigInt;
use num_rational::BigRational;
use proptest::prelude::*;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

fn nelab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("the binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// `derive ARGS --format json`: each τ's plain form, after checking that no form of any τ
/// (plain, Unicode, LaTeX) is undefined.
fn derived(args: &[&str]) -> Vec<String> {
    let args: Vec<&str> = args.iter().copied().chain(["--format", "json"]).collect();
    let out = nelab(&args);
    assert!(out.status.success(), "{args:?}: {}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    let taus = json["tau"].as_array().expect("a list of τ");
    for (k, t) in taus.iter().enumerate() {
        for form in ["plain", "unicode", "latex"] {
            let f = t[form].as_str().expect("a string");
            assert!(!f.contains("undefined"), "{args:?}: τ{} ({form}) = {f}", k + 1);
        }
    }
    taus.iter().map(|t| t["plain"].as_str().unwrap_or_default().to_string()).collect()
}

/// Each printed τ, read back, equals `reference` at 100 random states to 1e-12 relative.
fn agrees(model: &RobotModel, printed: &[String], reference: &dyn Fn(&JointState<f64>) -> Vec<f64>) {
    let ctx = ParseContext { parameters: vec![], joints: model.joint_kinds() };
    let taus: Vec<Expr> = printed.iter().map(|t| parse(t, &ctx).unwrap_or_else(|e| panic!("{t}: {e}"))).collect();
    let mut rng = Rng::new(17);
    for case in 0..100 {
        let state = random_state(&mut rng, &vec![(-3.0, 3.0); model.dof()]);
        let expected = reference(&state);
        let env = model.env(&state);
        for (k, (t, x)) in taus.iter().zip(&expected).enumerate() {
            let value = t.eval_in(&env).expect("a number");
            assert!((value - x).abs() <= 1e-12 * x.abs().max(1.0), "case {case}: τ{} = {value}, expected {x}", k + 1);
        }
    }
}

#[test]
fn planar3r_with_float_data_derives_what_the_recursion_computes() {
    let (l1, m2) = ("0.30929618394737326", "1.4761890547323838");
    let printed =
        derived(&["derive", "planar3r", "--numeric", "--set", &format!("l1={l1}"), "--set", &format!("m2={m2}")]);
    let mut model = resolve("planar3r").expect("bundled");
    model.set_parameter("l1", l1.parse().unwrap()).expect("l1");
    model.set_parameter("m2", m2.parse().unwrap()).expect("m2");
    let robot = model.numeric();
    agrees(&model, &printed, &|s| tau(&robot, s));
}

/// Craig's 2R (point masses at the distal ends) with CAD data as written: 17 significant
/// digits (not the shortest spelling of each float), and an inertia of 4.3e-23 about y, which
/// a planar arm never turns (τ is Craig's).
const CAD_2R: [&str; 5] =
    ["0.30929618394737326", "0.27182818284590452", "1.4761890547323838", "0.93417235896271587", "9.80665"];

fn cad_arm() -> String {
    let [l1, l2, m1, m2, g] = CAD_2R;
    let link = |a: &str, m: &str, yy: &str| {
        format!(
            "[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0\na = {a}\nalpha = 0\nmass = {m}\n\
             com = [0, 0, 0]\ninertia = {{ xx = 0, yy = {yy}, zz = 0 }}\n\n"
        )
    };
    let file = format!(
        "name = \"CAD 2R\"\nconvention = \"standard\"\ngravity = [0, -{g}, 0]\n\n{}{}",
        link(l1, m1, "4.2996342683971547e-23"),
        link(l2, m2, "0")
    );
    scratch("cad2r.toml", &file).display().to_string()
}

fn craig(s: &JointState<f64>) -> Vec<f64> {
    let [l1, l2, m1, m2, g] = CAD_2R.map(|x| x.parse::<f64>().expect("a float"));
    craig_example_6_6(l1, l2, m1, m2, g, s).to_vec()
}

#[test]
fn a_2r_arm_with_cad_data_derives_defined_forms_that_check_equal() {
    let arm = cad_arm();
    let printed = derived(&["derive", &arm]);
    agrees(&resolve(&arm).expect("the arm loads"), &printed, &craig);
    // The derived plain form, fed back, is the derived τ.
    for (k, t) in printed.iter().enumerate() {
        let out = nelab(&["check", &arm, "--tau", &(k + 1).to_string(), t]);
        assert_eq!(out.status.code(), Some(0), "τ{}: {}{}", k + 1, text(&out.stdout), text(&out.stderr));
        assert!(text(&out.stdout).starts_with("equal"), "{}", text(&out.stdout));
    }
    // Craig's closed form as a student writes it, with the data typed in: right, then wrong.
    let [l1, l2, m1, m2, g] = CAD_2R;
    let tau1 = format!(
        "{m2}*{l2}^2*(qdd1 + qdd2) + {m2}*{l1}*{l2}*c2*(2*qdd1 + qdd2) + ({m1} + {m2})*{l1}^2*qdd1 \
         - {m2}*{l1}*{l2}*s2*qd2^2 - 2*{m2}*{l1}*{l2}*s2*qd1*qd2 + {m2}*{l2}*{g}*c12 + ({m1} + {m2})*{l1}*{g}*c1"
    );
    let out = nelab(&["check", &arm, "--tau", "1", &tau1]);
    assert_eq!(out.status.code(), Some(0), "{}{}", text(&out.stdout), text(&out.stderr));
    assert!(text(&out.stdout).starts_with("equal"), "{}", text(&out.stdout));
    // The same doubles, other last digits (0.30929618394737324 == 0.30929618394737326 as f64):
    // exactly different, and the report says why instead of printing two equal values.
    assert_eq!("0.30929618394737324".parse::<f64>(), l1.parse::<f64>());
    let respelled = tau1.replace(l1, "0.30929618394737324");
    let out = nelab(&["check", &arm, "--tau", "1", &respelled]);
    let report = text(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{report}{}", text(&out.stderr));
    assert!(report.starts_with("different beyond double precision"), "{report}");
    assert!(!report.contains("right: ") && !report.contains("yours: "), "no witness of equal values:\n{report}");
    let out = nelab(&["check", &arm, "--tau", "1", &respelled, "--numeric"]);
    assert_eq!(out.status.code(), Some(0), "{}{}", text(&out.stdout), text(&out.stderr));
    let out = nelab(&["check", &arm, "--tau", "1", &respelled, "--format", "json"]);
    let verdict: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    assert_eq!(verdict["only_beyond_double_precision"], serde_json::Value::Bool(true));
    let wrong = tau1.replace(&format!("+ {m2}*{l2}*{g}*c12"), &format!("- {m2}*{l2}*{g}*c12"));
    let out = nelab(&["check", &arm, "--tau", "1", &wrong]);
    assert_eq!(out.status.code(), Some(1), "{}{}", text(&out.stdout), text(&out.stderr));
    assert!(text(&out.stdout).starts_with("different"), "{}", text(&out.stdout));
}

#[test]
fn trace_takes_tiny_and_precise_numbers_as_typed() {
    let arm = cad_arm();
    let out = nelab(&["trace", &arm, "--q", "1e-39,1e-30", "--qd", "0.5,-0.3", "--qdd", "0.1,0.2", "--format", "json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(json["q"], serde_json::json!([1e-39, 1e-30]));
    let mut state = JointState::zeros(2);
    (state.q, state.qd, state.qdd) = (vec![1e-39, 1e-30], vec![0.5, -0.3], vec![0.1, 0.2]);
    for (t, x) in json["tau"].as_array().expect("τ").iter().zip(craig(&state)) {
        let t = t.as_f64().expect("a number");
        assert!((t - x).abs() <= 1e-12 * x.abs(), "{t} vs Craig's {x}");
    }
    // JSON rows of a batch too: sin q is q there, so ⁰R₁ shows q₁ as read.
    let rows = scratch("rows.jsonl", "{\"q\":[1e-39,1e-30],\"qd\":[0.5,-0.3],\"qdd\":[0.1,0.2]}\n");
    let out = nelab(&["batch", &arm, &rows.display().to_string(), "--all", "--format", "json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    for row in ["[1e-39,1.0,0.0]", "[1e-30,1.0,0.0]"] {
        assert!(text(&out.stdout).contains(row), "{row} in {}", text(&out.stdout));
    }
    // A value written as an expression in a file reads back as the float it names.
    let file = std::fs::read_to_string(&arm).expect("the arm").replace("a = 0.30929618394737326", "a = \"1e-30\"");
    let tiny = scratch("tiny2r.toml", &file).display().to_string();
    let out = nelab(&["trace", &tiny, "--format", "json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("json");
    assert_eq!(json["links"][0]["p"][0], serde_json::json!(1e-30), "{}", json["links"][0]["p"]);
}

#[test]
fn huge_exact_numbers_end_fast_with_a_reason() {
    for answer in ["((10^64)^64)^64", "123456789^123456789", "q1^99999999", "2^64^64"] {
        let start = Instant::now();
        let out = nelab(&["check", "planar2r", "--tau", "1", answer]);
        assert!(start.elapsed() < Duration::from_secs(3), "{answer} took {:?}", start.elapsed());
        assert_eq!(out.status.code(), Some(2), "{answer}: {}", text(&out.stdout));
        assert!(text(&out.stderr).contains("too large"), "{answer}: {}", text(&out.stderr));
    }
    // Without a budget a power is still bounded (2²² bits), refused at once.
    let start = Instant::now();
    assert_eq!(Rational::integer(3).checked_pow(i64::MAX), None);
    assert_eq!(Rational::from_decimal("0.1").unwrap().checked_pow(1 << 30), None);
    assert!(start.elapsed() < Duration::from_secs(1));
}

// ---- the numbers themselves ---------------------------------------------------------------

fn hash(r: &Rational) -> u64 {
    let mut h = DefaultHasher::new();
    r.hash(&mut h);
    h.finish()
}

#[test]
fn a_value_has_one_representation_whichever_path_made_it() {
    let two_100 = Rational::integer(2).checked_pow(100).unwrap();
    let one = two_100.checked_div(&two_100).unwrap();
    assert_eq!((one.small(), hash(&one)), (Some((1, 1)), hash(&Rational::ONE)));
    // i128::MAX + 1 − 1: out to the big path and back.
    let max = Rational::integer(i128::MAX);
    let back = &(&max + &Rational::ONE) - &Rational::ONE;
    assert_eq!((back.small(), hash(&back)), (Some((i128::MAX, 1)), hash(&max)));
    // A fraction reduced after a product too large for i128.
    let big = Rational::from_integers(BigInt::from(3) * BigInt::from(i128::MAX), BigInt::from(i128::MAX)).unwrap();
    assert_eq!((big.clone(), hash(&big)), (Rational::integer(3), hash(&Rational::integer(3))));
    // −2¹²⁷ is an i128 that cannot be negated: the big form, equal however it is reached.
    let min = Rational::integer(i128::MIN);
    assert_eq!(min, -(Rational::integer(2).checked_pow(127).unwrap()));
    assert_eq!(hash(&min), hash(&(&Rational::integer(i128::MIN + 1) - &Rational::ONE)));
    // Hash-consed expressions: one node.
    assert_eq!(Expr::num(one), Expr::one());
    assert_eq!(Expr::num(back).id(), Expr::num(max).id());
}

/// A rational of up to `limbs` 64-bit words above and below, often small.
fn rational(limbs: usize) -> impl Strategy<Value = Rational> {
    let integer = move |nonzero: bool| {
        (any::<bool>(), prop::collection::vec(any::<u64>(), 1..=limbs), 0u32..64).prop_map(
            move |(minus, words, shift)| {
                let mut n = BigInt::ZERO;
                for w in words {
                    n = (n << 64u32) + BigInt::from(w);
                }
                n >>= shift;
                if nonzero && n == BigInt::ZERO {
                    n = BigInt::from(7);
                }
                if minus { -n } else { n }
            },
        )
    };
    (integer(false), integer(true)).prop_map(|(n, d)| Rational::from_integers(n, d).expect("a nonzero denominator"))
}

fn oracle(r: &Rational) -> BigRational {
    BigRational::new(r.numer(), r.denom())
}

fn config() -> ProptestConfig {
    ProptestConfig { cases: 400, failure_persistence: None, ..ProptestConfig::default() }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn field_laws(a in rational(3), b in rational(3), c in rational(3)) {
        prop_assert_eq!(&(&a + &b) + &c, &a + &(&b + &c));
        prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
        prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
        prop_assert_eq!(&a - &a, Rational::ZERO);
        prop_assert_eq!(&a + &(-&a), Rational::ZERO);
        if !a.is_zero() {
            prop_assert_eq!(&a * &a.checked_recip().unwrap(), Rational::ONE);
            prop_assert_eq!((&b * &a).checked_div(&a), Some(b.clone()));
        }
        prop_assert_eq!(a.checked_pow(3), Some(&(&a * &a) * &a));
        prop_assert_eq!(a.cmp(&b), oracle(&a).cmp(&oracle(&b)));
    }

    #[test]
    fn small_and_big_paths_agree_with_num_rational(a in rational(2), b in rational(2)) {
        for (mine, theirs) in [
            (&a + &b, oracle(&a) + oracle(&b)),
            (&a - &b, oracle(&a) - oracle(&b)),
            (&a * &b, oracle(&a) * oracle(&b)),
            (a.floor(), oracle(&a).floor()),
        ] {
            prop_assert_eq!(oracle(&mine), theirs.clone());
            let again = Rational::from_integers(theirs.numer().clone(), theirs.denom().clone()).unwrap();
            prop_assert_eq!(hash(&mine), hash(&again));
            prop_assert_eq!(mine.small().is_some(), i128::try_from(theirs.numer()).is_ok_and(|n| n != i128::MIN)
                && i128::try_from(theirs.denom()).is_ok());
        }
    }

    #[test]
    fn products_agree_with_f64_within_rounding(a in rational(2), b in rational(2)) {
        let (x, y, xy) = (a.to_f64(), b.to_f64(), (&a * &b).to_f64());
        // Each side is rounded at most twice more than the exact product: 3 units in the last place.
        if (x * y).is_normal() && xy.is_normal() {
            prop_assert!((xy - x * y).abs() <= 3.0 * f64::EPSILON * xy.abs(), "{} × {}: {} vs {}", a, b, xy, x * y);
        }
        if !a.is_negative() && !b.is_negative() && (x + y).is_normal() {
            let sum = (&a + &b).to_f64();
            prop_assert!((sum - (x + y)).abs() <= 3.0 * f64::EPSILON * sum.abs(), "{} + {}: {} vs {}", a, b, sum, x + y);
        }
    }

    #[test]
    fn decimals_round_to_the_float_rust_reads(digits in "[1-9][0-9]{0,39}", point in 0usize..40, exponent in -350i32..350) {
        let point = point.min(digits.len());
        let text = format!("{}.{}e{exponent}", &digits[..point], &digits[point..]);
        let text = if point == 0 { format!("0{text}") } else { text };
        let exact = Rational::from_decimal(&text).expect("in range");
        let float: f64 = text.parse().unwrap();
        prop_assert_eq!(exact.to_f64().to_bits(), float.to_bits(), "{}", text);
        if float.is_finite() && float != 0.0 {
            prop_assert_eq!(Rational::from_f64(float).map(|r| r.to_f64().to_bits()), Some(float.to_bits()));
        }
    }
}
