//! Answers as students write them (issue 10, SPEC §4): every printer's output parses back to
//! the same expression — every closed form (τ and every trace step) of every bundled arm of
//! ≤ 3 links, and random expressions —, LaTeX and Unicode spellings, common names, vectors.

mod common;

use common::Rng;
use nelab::derive::textbook;
use nelab::dynamics::{Value, trace};
use nelab::robot::{BUNDLED, RobotModel, resolve};
use nelab::symbolic::{Expr, ParseContext, Zero, parse, parse_list, zero_test};
use nelab::teach::check::context;

fn model(id: &str) -> RobotModel {
    resolve(id).unwrap_or_else(|e| panic!("{id}: {e:?}"))
}

/// `text` parses in `ctx` to exactly `e`.
fn round_trips(e: &Expr, text: &str, ctx: &ParseContext, what: &str) {
    let back = parse(text, ctx).unwrap_or_else(|err| panic!("{what}: `{text}` does not parse back: {err}"));
    assert!(
        back == *e || zero_test(&(back.clone() - e.clone())) == Zero::Yes,
        "{what}: `{text}` parses to something else"
    );
}

#[test]
fn every_closed_form_of_every_small_bundled_arm_parses_back_from_every_printer() {
    let mut forms = 0;
    for (id, _) in BUNDLED {
        let m = model(id);
        if m.dof() > 3 {
            continue;
        }
        let (ctx, joints) = (context(&m), m.joint_kinds());
        let t = trace(&m.symbolic(), &m.symbolic_state());
        let mut exprs: Vec<Expr> = t.tau.clone();
        for step in &t.steps {
            match &step.value {
                Value::Vector(v) => exprs.extend(v.iter().cloned()),
                Value::Scalar(x) => exprs.push(x.clone()),
            }
        }
        for e in &exprs {
            let form = textbook(e);
            round_trips(e, &form.plain(), &ctx, id);
            round_trips(e, &form.unicode(&joints), &ctx, id);
            round_trips(e, &form.latex(&joints), &ctx, id);
            forms += 1;
        }
    }
    assert!(forms > 300, "only {forms} closed forms");
}

#[test]
fn random_expressions_parse_back_from_every_printer() {
    let m = model("stanford-rrp");
    let (ctx, joints) = (context(&m), m.joint_kinds());
    let atoms = ["q1", "q2", "qd1", "qd3", "qdd2", "d3", "m2", "pc3z", "I1xx", "g", "c2", "s12", "2", "1/3", "pi"];
    let mut rng = Rng::new(10);
    for _ in 0..300 {
        let mut text = String::new();
        for k in 0..(2 + rng.index(5)) {
            if k > 0 {
                text.push_str([" + ", " - ", " * ", " "][rng.index(4)]);
            }
            let a = atoms[rng.index(atoms.len())];
            match rng.index(4) {
                0 => text.push_str(&format!("({a} + {})^2", atoms[rng.index(atoms.len())])),
                1 => text.push_str(&format!("sin({a})")),
                _ => text.push_str(a),
            }
        }
        let e = parse(&text, &ctx).unwrap_or_else(|err| panic!("`{text}`: {err}"));
        let form = textbook(&e);
        for printed in [form.plain(), form.unicode(&joints), form.latex(&joints)] {
            round_trips(&e, &printed, &ctx, &text);
        }
    }
}

#[test]
fn latex_and_unicode_as_students_write_them() {
    let m = model("planar2r");
    let ctx = context(&m);
    let tau2 = parse("m2 l1 l2 c2 qdd1 + m2 l1 l2 s2 qd1^2 + m2 l2 g c12 + m2 l2^2 (qdd1 + qdd2)", &ctx).unwrap();
    for text in [
        r"m_2 l_1 l_2 \cos\theta_2 \ddot\theta_1 + m_2 l_1 l_2 \sin\theta_2 \dot\theta_1^2 + m_2 l_2 g c_{12} + m_2 l_2^{2} \left(\ddot{\theta}_{1} + \ddot{\theta}_{2}\right)",
        r"m_2 l_1 l_2 \cos(\theta_2) \ddot q_1 + \frac{m_2 l_1 l_2 \sin^2\theta_2 \dot q_1^2}{\sin\theta_2} + m_2 l_2 g \cdot c_{12} + m_2 l_2^2 (\ddot\theta_1 + \ddot\theta_2)",
        "m₂ l₁ l₂ c₂ θ̈₁ + m₂ l₁ l₂ s₂ θ̇₁² + m₂ l₂ g c₁₂ + m₂ l₂² (θ̈₁ + θ̈₂)",
        "m₂·l₁·l₂·c₂·q̈1 + m₂ l₁ l₂ s₂ q̇1² + m₂ l₂ g c₁₂ − (−m₂ l₂² (θ̈₁ + θ̈₂))",
        "m2 l1 l2 C2 qdd_1 + m2 l1 l2 S2 qdot1^2 + m2 l2 g C12 + m2 l2^2 (thetaddot1 + theta_dd2)",
    ] {
        let e = parse(text, &ctx).unwrap_or_else(|err| panic!("`{text}`: {err}"));
        assert_eq!(zero_test(&(e - tau2.clone())), Zero::Yes, "`{text}`");
    }
    let w2 = parse_list("[0, 0, qd1 + qd2]", &ctx).unwrap();
    for text in [
        r"\begin{bmatrix} 0 \\ 0 \\ \dot\theta_1 + \dot\theta_2 \end{bmatrix}",
        "(0, 0, q̇1 + q̇2)",
        "2 [0, 0, (qd1 + qd2)/2]",
        "\\frac{1}{2} \\cdot [0, 0, 2 qd1 + 2 qd2]",
    ] {
        assert_eq!(parse_list(text, &ctx).unwrap_or_else(|e| panic!("`{text}`: {e}")), w2, "`{text}`");
    }
    // A scalar after the vector is not part of the syntax: refused, not misread.
    let err = parse_list("[0, 0, 1/2] (2 qd1 + 2 qd2)", &ctx).expect_err("scalar after");
    assert!(err.message.contains("expected `]`"), "{err}");
}

#[test]
fn a_space_separated_vector_is_refused_with_a_message() {
    let ctx = context(&model("planar2r"));
    let err = parse_list("[0 0 qd1]", &ctx).expect_err("ambiguous");
    assert!(
        err.message.contains("ambiguous")
            && err.hint.as_deref() == Some("separate the components with commas: [a, b, c]")
    );
    assert_eq!(err.at, 3, "{err}");
    // Inside a component, a space still multiplies.
    assert_eq!(parse_list("[0, 0, 2 qd1]", &ctx).unwrap()[2], parse("2*qd1", &ctx).unwrap());
}

#[test]
fn latex_errors_point_into_what_was_typed() {
    let ctx = context(&model("planar2r"));
    let err = parse(r"m_2 \omega_2", &ctx).expect_err("unknown");
    assert!(err.message.contains("omega"), "{err}");
    assert_eq!(err.at, 4, "{err}");
    assert_eq!(err.input, r"m_2 \omega_2");
}

/// Unclosed LaTeX groups (found by the fuzzer): the error's caret stays inside the input.
#[test]
fn a_caret_never_points_past_the_input() {
    let model = model("planar2r");
    let ctx = ParseContext {
        parameters: model.parameters.iter().map(|p| p.name.clone()).collect(),
        joints: model.joint_kinds(),
    };
    for input in ["0{0{8{8{0{0){8{8{0{8", "{)", "a{b{c)", "\\frac{1}{2)"] {
        let err = nelab::symbolic::parse(input, &ctx).expect_err("not an expression");
        assert!(err.at <= input.chars().count(), "{input}: caret at {} of {}", err.at, input.chars().count());
        let _ = err.to_string();
    }
}

#[test]
fn the_root_sign_and_primes_read_as_spec_4_says() {
    let m = model("planar2r");
    let ctx = context(&m);
    let read = |text: &str| parse(text, &ctx).unwrap_or_else(|e| panic!("`{text}`: {e}"));
    assert_eq!(read("(√2)^2 - 2"), Expr::zero());
    assert_eq!(read("√3 √3"), read("3"));
    assert_eq!(read("√(l1) √(l1)"), read("l1"));
    assert_eq!(read("√l1 √l1"), read("l1"));
    assert_eq!(read("q1'"), read("qd1"));
    assert_eq!(read("q1''"), read("qdd1"));
    assert_eq!(read("θ₁'' + θ2'"), read("qdd1 + qd2"));
    assert_eq!(read("qd2'"), read("qdd2"));
    assert_eq!(parse("2'", &ctx).map_err(|e| e.at), Err(1), "a prime after a number is pointed at");
    for bad in ["l1'", "q1'''"] {
        let e = parse(bad, &ctx).expect_err(bad);
        assert!(e.message.contains("prime"), "`{bad}`: {e}");
    }
    // nelab's own Unicode output parses back, roots included.
    let root = read("sqrt(l1) + sqrt(2) qd1");
    round_trips(&root, &textbook(&root).unicode(&m.joint_kinds()), &ctx, "√");
}
