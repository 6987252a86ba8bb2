//! Closed forms: the Newton–Euler τ equals Lagrange's exactly; the textbook forms are
//! snapshots for the eye, and each is proved by parsing it back (exact equality with the
//! canonical τ) and by evaluating it against the numeric recursion at random states.

mod common;

use common::{Rng, snapshot};
use nelab::derive::{christoffel, split, tau_lagrange, tau_newton_euler, textbook};
use nelab::dynamics::{JointState, tau};
use nelab::robot::{RobotModel, resolve};
use nelab::symbolic::{Expr, ParseContext, parse};

/// Every 2- and 3-link arm: the bundled ones and the first three links of the 6-link arms.
fn small_arms() -> Vec<RobotModel> {
    let mut arms: Vec<RobotModel> =
        ["planar2r", "planar2r-mdh", "planar2r-rods", "planar3r", "stanford-rrp", "cylindrical", "cartesian"]
            .iter()
            .map(|id| resolve(id).expect("bundled"))
            .collect();
    for id in ["scara", "puma560", "puma560-mdh", "stanford"] {
        arms.push(resolve(id).expect("bundled").first_links(3));
    }
    arms
}

fn context(model: &RobotModel) -> ParseContext {
    ParseContext { parameters: model.parameters.iter().map(|p| p.name.clone()).collect(), joints: model.joint_kinds() }
}

/// A random state within the joints' ranges (prismatic joints inside their travel).
fn random_state(rng: &mut Rng, model: &RobotModel) -> JointState<f64> {
    let mut s = JointState::zeros(model.dof());
    for (k, link) in model.links.iter().enumerate() {
        let (lo, hi) = link.qlim.unwrap_or((-3.0, 3.0));
        s.q[k] = rng.uniform(lo, hi);
        s.qd[k] = rng.uniform(-2.0, 2.0);
        s.qdd[k] = rng.uniform(-3.0, 3.0);
    }
    s
}

/// The model with every parameter scaled by a random factor in [0.5, 2].
fn random_parameters(rng: &mut Rng, model: &RobotModel) -> RobotModel {
    let mut m = model.clone();
    for p in &model.parameters {
        let value = p.value * rng.uniform(0.5, 2.0);
        m.set_parameter(&p.name, value).expect("known parameter");
    }
    m
}

/// Parses the printed textbook form back (it must be the same polynomial as τ), then
/// evaluates it at ≥ 100 random states and parameter values against the numeric recursion.
fn prove(model: &RobotModel, tau_symbolic: &[Expr], seed: u64) {
    let ctx = context(model);
    // Term by term (the sum of the parsed terms), so that a six-link τ fits the parser's
    // budget for one answer.
    let printed: Vec<Expr> = tau_symbolic
        .iter()
        .map(|t| {
            top_level_terms(&textbook(t).plain()).iter().fold(Expr::zero(), |sum, term| {
                let e = parse(term, &ctx)
                    .unwrap_or_else(|e| panic!("{}: the textbook term {term} does not parse: {e}", model.id));
                sum + e
            })
        })
        .collect();
    for (k, (p, t)) in printed.iter().zip(tau_symbolic).enumerate() {
        assert_eq!(p, t, "{}: τ{} printed in textbook form is not the derived τ", model.id, k + 1);
    }
    let mut rng = Rng::new(seed);
    for case in 0..100 {
        let m = random_parameters(&mut rng, model);
        let state = random_state(&mut rng, &m);
        let numeric = tau(&m.numeric(), &state);
        let env = m.env(&state);
        for (k, (p, n)) in printed.iter().zip(&numeric).enumerate() {
            let value = p.eval_in(&env).expect("every symbol has a value");
            let error = (value - n).abs() / n.abs().max(1.0);
            assert!(error <= 1e-9, "{} case {case}: τ{} closed form {value} vs recursion {n}", model.id, k + 1);
        }
    }
}

/// The top-level terms of a plain sum, each with its sign: "a*(b + c) - d" → ["a*(b + c)", "-d"].
fn top_level_terms(text: &str) -> Vec<String> {
    let mut terms = vec![String::new()];
    let mut depth = 0;
    let chars: Vec<char> = text.chars().collect();
    for (k, &c) in chars.iter().enumerate() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            '+' | '-' if depth == 0 && k > 0 && chars[k - 1] == ' ' && chars.get(k + 1) == Some(&' ') => {
                terms.push(String::new());
            }
            _ => {}
        }
        terms.last_mut().expect("one term").push(c);
    }
    let signed = |t: &str| match (t.strip_prefix("+ "), t.strip_prefix("- ")) {
        (Some(rest), _) => rest.to_string(),
        (_, Some(rest)) => format!("-({rest})"),
        _ => t.to_string(),
    };
    terms.iter().map(|t| signed(t.trim())).filter(|t| !t.is_empty()).collect()
}

fn closed_form_text(model: &RobotModel, tau_symbolic: &[Expr]) -> String {
    let joints = model.joint_kinds();
    let mut text = String::new();
    let mut total = 0;
    for (k, t) in tau_symbolic.iter().enumerate() {
        let f = textbook(t);
        total += f.operation_count();
        text.push_str(&format!("τ{} = {}\n", k + 1, f.unicode(&joints)));
    }
    text.push_str(&format!(
        "operations: {total} (expanded: {})\n",
        tau_symbolic.iter().map(Expr::operation_count).sum::<usize>()
    ));
    text
}

#[test]
fn newton_euler_equals_lagrange_exactly_on_every_small_arm() {
    for model in small_arms() {
        let ne = tau_newton_euler(&model);
        let lagrange = tau_lagrange(&model);
        for (k, (a, b)) in ne.iter().zip(&lagrange).enumerate() {
            let difference = a.clone() - b.clone();
            assert!(
                difference.is_zero(),
                "{}: τ{} (Newton–Euler) − τ{} (Lagrange) = {difference}",
                model.id,
                k + 1,
                k + 1
            );
        }
    }
}

#[test]
fn textbook_closed_forms() {
    let names = [
        ("planar2r", "closed_form_planar2r"),
        ("planar2r-mdh", "closed_form_planar2r_mdh"),
        ("planar2r-rods", "closed_form_planar2r_rods"),
        ("planar3r", "closed_form_planar3r"),
        ("stanford-rrp", "closed_form_stanford_rrp"),
        ("cylindrical", "closed_form_cylindrical"),
        ("cartesian", "closed_form_cartesian"),
        ("scara[1..3]", "closed_form_scara_first_three"),
    ];
    let arms = small_arms();
    for (seed, (id, snapshot_name)) in names.iter().enumerate() {
        let model = arms.iter().find(|m| m.id == *id).expect("listed arm");
        let t = tau_newton_euler(model);
        prove(model, &t, seed as u64 + 1);
        snapshot(snapshot_name, &closed_form_text(model, &t));
    }
}

#[test]
fn planar2r_has_the_structure_of_craig_example_6_6() {
    let model = resolve("planar2r").expect("bundled");
    let joints = model.joint_kinds();
    let t = tau_newton_euler(&model);
    // The terms Craig writes, each present as a factored group rather than expanded.
    let tau1 = textbook(&t[0]).unicode(&joints);
    for piece in ["m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂)", "(m₁ + m₂) l₁² θ̈₁", "m₂ l₂² (θ̈₁ + θ̈₂)", "(m₁ + m₂) l₁ g c₁", "m₂ l₂ g c₁₂"]
    {
        assert!(tau1.contains(piece), "τ1 = {tau1} lacks {piece}");
    }
    let tau2 = textbook(&t[1]).unicode(&joints);
    assert_eq!(tau2, "m₂ l₁ l₂ c₂ θ̈₁ + m₂ l₂² (θ̈₁ + θ̈₂) + m₂ l₁ l₂ s₂ θ̇₁² + m₂ l₂ g c₁₂");
    // Not a 40-term expanded sum: Craig's τ1 has seven groups.
    let nelab::symbolic::Form::Sum(groups) = textbook(&t[0]) else { panic!("τ1 is a sum") };
    assert!(groups.len() <= 7, "τ1 has {} top-level terms", groups.len());
}

#[test]
fn planar2r_latex_and_mvg() {
    let model = resolve("planar2r").expect("bundled");
    let joints = model.joint_kinds();
    let t = tau_newton_euler(&model);
    let latex: String = t
        .iter()
        .enumerate()
        .map(|(k, e)| format!("\\tau_{{{}}} &= {} \\\\\n", k + 1, textbook(e).latex(&joints)))
        .collect();
    snapshot("closed_form_planar2r_latex", &latex);

    let mvg = split(&t);
    // τ = M q̈ + V + G exactly, and V in Christoffel form is V.
    let gamma = christoffel(&mvg.m);
    for i in 0..2 {
        let inertial = (0..2).fold(Expr::zero(), |acc, j| acc + mvg.m[i][j].clone() * Expr::qdd(j + 1));
        assert_eq!(inertial + mvg.v[i].clone() + mvg.g[i].clone(), t[i], "τ{} ≠ M q̈ + V + G", i + 1);
        let christoffel_v = (0..2)
            .flat_map(|j| (0..2).map(move |k| (j, k)))
            .fold(Expr::zero(), |acc, (j, k)| acc + gamma[i][j][k].clone() * Expr::qd(j + 1) * Expr::qd(k + 1));
        assert_eq!(christoffel_v, mvg.v[i], "V{} ≠ Σ Γ q̇ q̇", i + 1);
    }
    // Craig's M for this arm, written out: M11 = l2² m2 + 2 l1 l2 m2 c2 + l1² (m1 + m2), M12 = l2² m2 + l1 l2 m2 c2, M22 = l2² m2.
    let ctx = context(&model);
    let craig = |s: &str| parse(s, &ctx).expect("valid");
    assert_eq!(mvg.m[0][0], craig("l2^2 m2 + 2 l1 l2 m2 c2 + l1^2 (m1 + m2)"));
    assert_eq!(mvg.m[0][1], craig("l2^2 m2 + l1 l2 m2 c2"));
    assert_eq!(mvg.m[1][0], mvg.m[0][1]);
    assert_eq!(mvg.m[1][1], craig("l2^2 m2"));
    assert_eq!(mvg.g[0], craig("m2 l2 g c12 + (m1 + m2) l1 g c1"));
    let mut text = String::new();
    for (name, e) in [
        ("M11", &mvg.m[0][0]),
        ("M12", &mvg.m[0][1]),
        ("M22", &mvg.m[1][1]),
        ("V1", &mvg.v[0]),
        ("V2", &mvg.v[1]),
        ("G1", &mvg.g[0]),
        ("G2", &mvg.g[1]),
    ] {
        text.push_str(&format!("{name} = {}\n", textbook(e).unicode(&joints)));
    }
    snapshot("closed_form_planar2r_mvg", &text);
}

#[test]
fn stanford_six_link_closed_form_completes_and_agrees() {
    let model = resolve("stanford").expect("bundled");
    let t = tau_newton_euler(&model);
    let numeric = model.numeric();
    let mut rng = Rng::new(99);
    for _ in 0..20 {
        let state = random_state(&mut rng, &model);
        let expected = tau(&numeric, &state);
        let env = model.env(&state);
        for (e, n) in t.iter().zip(&expected) {
            let value = e.eval_in(&env).expect("bound");
            assert!((value - n).abs() <= 1e-9 * n.abs().max(1.0), "{value} vs {n}");
        }
    }
    let ops: usize = t.iter().map(|e| textbook(e).operation_count()).sum();
    println!("stanford: textbook form {ops} operations");
}

/// The bundled arms of `robots/`.
fn bundled_ids() -> Vec<String> {
    let mut ids: Vec<String> = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/robots"))
        .expect("robots/")
        .filter_map(|e| e.ok()?.path().file_stem()?.to_str().map(str::to_string))
        .collect();
    ids.sort();
    ids
}

fn unicode_tau(id: &str) -> Vec<String> {
    let model = small_arms().into_iter().find(|m| m.id == id).expect("listed arm");
    let joints = model.joint_kinds();
    tau_newton_euler(&model).iter().map(|t| textbook(t).unicode(&joints)).collect()
}

#[test]
fn perfect_squares_are_folded_where_the_textbooks_fold_them() {
    // Craig's ²v̇₂ of the planar 2R: −l₂(θ̇₁ + θ̇₂)², a step of the recursion.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["derive", "planar2r", "--form", "trace"])
        .output()
        .expect("nelab runs");
    let trace = String::from_utf8(out.stdout).expect("utf-8");
    assert!(trace.contains("l₁ s₂ θ̈₁ − l₂ (θ̇₁ + θ̇₂)² − l₁ c₂ θ̇₁²"), "{trace}");
    assert!(!trace.contains("2θ̇₁ θ̇₂ + θ̇₁² + θ̇₂²"), "{trace}");
    // Planar 3R, τ₃: the centripetal term of link 2's rate.
    let planar3r = unicode_tau("planar3r");
    assert!(planar3r[2].contains("m₃ l₂ lc₃ s₃ (θ̇₁ + θ̇₂)²"), "{}", planar3r[2]);
    // Stanford RRP, τ₁: the link inertias about the base axis, Paul's m₃ (d₃ + pc₃z)².
    let stanford = unicode_tau("stanford-rrp");
    for square in ["m₃ (d₃ + pc₃z)²", "m₃ (a₃ − d₂)²", "m₂ (d₂ + pc₂y)²"] {
        assert!(stanford[0].contains(square), "τ₁ = {} lacks {square}", stanford[0]);
    }
    assert!(!stanford[0].contains("2d₃") && !stanford[0].contains("2d₂"), "{}", stanford[0]);
}

#[test]
fn sine_squared_is_kept_where_it_is_shorter_than_one_minus_cosine_squared() {
    // Stanford RRP τ₃ = … − (d₃ + pc₃z) m₃ (s₂² θ̇₁² + θ̇₂²) …, as Paul writes −d₃ s₂² θ̇₁²:
    // not (d₃ + pc₃z) m₃ c₂² θ̇₁² − (d₃ + pc₃z) m₃ (θ̇₁² + θ̇₂²).
    let stanford = unicode_tau("stanford-rrp");
    assert!(stanford[2].contains("− (d₃ + pc₃z) m₃ s₂² θ̇₁²"), "{}", stanford[2]);
    assert!(!stanford[2].contains("c₂²"), "{}", stanford[2]);
    // τ₁: the inertias that turn with link 2 multiply s₂², not (1 − c₂²).
    assert!(stanford[0].contains("(m₃ (d₃ + pc₃z)² + I₂xx + I₃yy) s₂²"), "{}", stanford[0]);
}

#[test]
fn textbook_forms_are_in_craigs_order_accelerations_velocities_gravity() {
    for model in small_arms() {
        let joints = model.joint_kinds();
        for (k, t) in tau_newton_euler(&model).iter().enumerate() {
            let nelab::symbolic::Form::Sum(groups) = textbook(t) else { continue };
            let class = |g: &nelab::symbolic::Form| {
                let text = g.unicode(&joints);
                if text.contains('\u{308}') {
                    0 // a second derivative (combining diaeresis): q̈
                } else if text.contains('\u{307}') {
                    1
                } else {
                    2
                }
            };
            let classes: Vec<u8> = groups.iter().map(class).collect();
            assert!(classes.is_sorted(), "{} τ{}: groups out of Craig's order {classes:?}", model.id, k + 1);
        }
    }
}

#[test]
fn textbook_forms_are_no_longer_than_before_nor_than_expanded() {
    // The operation counts of the issue (before this pass); planar 3R and Stanford RRP shorter.
    let before = [
        ("planar2r", 62, false),
        ("planar2r-rods", 68, false),
        ("planar3r", 253, true),
        ("stanford-rrp", 184, true),
        ("scara[1..3]", 69, false),
    ];
    for model in small_arms() {
        let t = tau_newton_euler(&model);
        let count: usize = t.iter().map(|e| textbook(e).operation_count()).sum();
        let expanded: usize = t.iter().map(Expr::operation_count).sum();
        assert!(count <= expanded, "{}: {count} in textbook form, {expanded} expanded", model.id);
        if let Some((_, bound, shorter)) = before.iter().find(|(id, ..)| *id == model.id) {
            assert!(count <= *bound, "{}: {count} operations, {bound} before", model.id);
            assert!(!shorter || count < *bound, "{}: {count} operations, not below {bound}", model.id);
        }
    }
    // Every bundled arm as `nelab derive` reports it, six links included.
    for id in bundled_ids() {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_nelab")).args(["derive", &id]).output().expect("runs");
        let text = String::from_utf8(out.stdout).expect("utf-8");
        let line = text.lines().find(|l| l.starts_with("operations: ")).unwrap_or_else(|| panic!("{id}: {text}"));
        let numbers: Vec<usize> = line.split(|c: char| !c.is_ascii_digit()).filter_map(|w| w.parse().ok()).collect();
        let [count, expanded] = numbers[..] else { panic!("{id}: {line}") };
        assert!(count <= expanded, "{id}: {line}");
    }
}

#[test]
fn six_link_textbook_forms_read_back_as_tau() {
    // The PUMA 560 with its numbers as exact rationals, and the Stanford arm's symbols.
    for (seed, id) in ["puma560", "stanford"].iter().enumerate() {
        let model = resolve(id).expect("bundled");
        let t = tau_newton_euler(&model);
        prove(&model, &t, 100 + seed as u64);
    }
}
