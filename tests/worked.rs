//! The one model of a worked step (`nelab::worked`): every formula tree, evaluated with its
//! operands' values by a small algebra of its own here, gives the value the recursion
//! computed (random states and tip loads, every bundled robot and random arms of both
//! conventions); every format shows each operand with its value, the tip load included;
//! and snapshots of one step of each equation family, numeric and symbolic, in every format.

mod common;

use common::{Rng, bundled_cases, random_cases, random_state, snapshot};
use nalgebra::{Matrix3, RowVector3, Vector3};
use nelab::cli::StateArgs;
use nelab::dynamics::{Convention, Robot, Value, trace};
use nelab::tui::{Action, App, format, update};
use nelab::worked::{Amount, Operand, Tree, Worked, unicode_name, worked};
use std::process::Command;

/// A value of the test's algebra: a scalar, a column, a row (a transposed column), a matrix.
#[derive(Clone, Debug)]
enum V {
    S(f64),
    C(Vector3<f64>),
    R(RowVector3<f64>),
    M(Matrix3<f64>),
}

fn add(a: V, b: V, minus: bool) -> V {
    let k = if minus { -1.0 } else { 1.0 };
    match (a, b) {
        (V::S(x), V::S(y)) => V::S(x + k * y),
        (V::C(x), V::C(y)) => V::C(x + y * k),
        (a, b) => panic!("cannot add {a:?} and {b:?}"),
    }
}

fn mul(a: V, b: V) -> V {
    match (a, b) {
        (V::S(x), V::S(y)) => V::S(x * y),
        (V::S(x), V::C(v)) | (V::C(v), V::S(x)) => V::C(v * x),
        (V::S(x), V::M(m)) | (V::M(m), V::S(x)) => V::M(m * x),
        (V::M(m), V::C(v)) => V::C(m * v),
        (V::M(a), V::M(b)) => V::M(a * b),
        (V::R(r), V::C(v)) => V::S((r * v)[0]),
        (a, b) => panic!("cannot multiply {a:?} by {b:?}"),
    }
}

/// The tree's value with the operands' values from `w`.
fn eval(t: &Tree, w: &Worked<f64>) -> V {
    match t {
        Tree::Leaf(op) => match w.value(op) {
            Some(Amount::Scalar(x)) => V::S(*x),
            Some(Amount::Vector(v)) => V::C(*v),
            Some(Amount::Matrix(m)) => V::M(*m),
            None => panic!("{op:?} has no value"),
        },
        Tree::Zero => V::C(Vector3::zeros()),
        Tree::Number(k) => V::S(f64::from(*k)),
        Tree::Sum(terms) => {
            let mut acc: Option<V> = None;
            for (minus, t) in terms {
                let x = eval(t, w);
                acc = Some(match acc {
                    None if *minus => mul(V::S(-1.0), x),
                    None => x,
                    Some(a) => add(a, x, *minus),
                });
            }
            acc.expect("a sum has terms")
        }
        Tree::Product(factors) => factors.iter().map(|f| eval(f, w)).reduce(mul).expect("a product has factors"),
        Tree::Cross(a, b) => match (eval(a, w), eval(b, w)) {
            (V::C(a), V::C(b)) => V::C(a.cross(&b)),
            (a, b) => panic!("cannot cross {a:?} and {b:?}"),
        },
        Tree::Transpose(t) => match eval(t, w) {
            V::C(v) => V::R(v.transpose()),
            x => panic!("cannot transpose {x:?}"),
        },
        Tree::Paren(t) | Tree::Bracket(t) => eval(t, w),
    }
}

fn close(a: &V, b: &Value<f64>) -> bool {
    let tol = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + x.abs().max(y.abs()));
    match (a, b) {
        (V::S(x), Value::Scalar(y)) => tol(*x, *y),
        (V::C(x), Value::Vector(y)) => x.iter().zip(y.iter()).all(|(x, y)| tol(*x, *y)),
        _ => false,
    }
}

fn with_tip(mut robot: Robot<f64>, rng: &mut Rng) -> Robot<f64> {
    robot.tip.force = rng.vector3(-20.0, 20.0);
    robot.tip.moment = rng.vector3(-5.0, 5.0);
    robot.tip.position = rng.vector3(-0.5, 0.5);
    robot
}

#[test]
fn every_formula_evaluated_with_its_operands_gives_the_step() {
    let mut rng = Rng::new(11);
    let mut cases = bundled_cases();
    cases.extend(random_cases(&mut rng, Convention::Standard, 12));
    cases.extend(random_cases(&mut rng, Convention::Modified, 12));
    let mut steps = 0;
    for case in cases {
        let robot = with_tip(case.robot, &mut rng);
        let state = random_state(&mut rng, &case.ranges);
        let t = trace(&robot, &state);
        for step in &t.steps {
            let w = worked(&robot, &state, &t, step);
            let value = eval(&w.formula.rhs, &w);
            assert!(
                close(&value, &step.value),
                "{}: {} = {value:?}, the recursion: {:?}",
                case.name,
                w.unicode(),
                step.value
            );
            steps += 1;
        }
    }
    assert!(steps > 1000, "only {steps} steps were checked");
}

#[test]
fn formulas_read_like_the_board() {
    let model = nelab::robot::resolve("planar2r").expect("bundled");
    let robot = model.numeric();
    let state = model.default_state();
    let t = trace(&robot, &state);
    let formulas: Vec<String> = t.steps.iter().map(|s| nelab::worked::formula_of(s).unicode()).collect();
    for expected in [
        "⁰v̇₀ = -⁰g",
        "²n₂ = nₜᵢₚ + ²Pₜᵢₚ × fₜᵢₚ",
        "²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)",
        "²ω̇₂ = ²R₁(¹ω̇₁ + θ̈₂ ¹Ẑ₁ + ¹ω₁ × θ̇₂ ¹Ẑ₁)",
        "²v̇₂ = ²R₁ ¹v̇₁ + ²ω̇₂ × ²R₁ ¹P₂ + ²ω₂ × (²ω₂ × ²R₁ ¹P₂)",
        "²F₂ = m₂ ²v̇c₂",
        "²N₂ = ᶜ²I₂ ²ω̇₂ + ²ω₂ × ᶜ²I₂ ²ω₂",
        "¹n₁ = ¹R₂[²N₂ + ²n₂ + (²Pc₂ - ²P₁) × ²R₁ ¹f₁ - ²Pc₂ × ²f₂]",
        "τ₁ = ⁰n₀ᵀ ⁰Ẑ₀",
    ] {
        assert!(formulas.iter().any(|f| f == expected), "no step reads {expected}: {formulas:#?}");
    }
    let f20 = t.steps.iter().find(|s| s.equation.label() == "(20)").expect("(20)");
    assert_eq!(
        nelab::worked::formula_of(f20).latex(),
        r"{}^{1}f_{1} = {}^{1}R_{2}\left({}^{2}F_{2} + {}^{2}f_{2}\right)"
    );
    let mdh = nelab::robot::resolve("planar2r-mdh").expect("bundled");
    let t = trace(&mdh.numeric(), &mdh.default_state());
    let tip: Vec<String> = t.steps[3..5].iter().map(|s| nelab::worked::formula_of(s).unicode()).collect();
    assert_eq!(tip, ["³f₃ = fₜᵢₚ", "³n₃ = nₜᵢₚ"], "Craig's tip load is in {{n+1}}, its lever in the balance of link n");
}

// ---- every format, the same operands with the same values ---------------------------------

fn nelab(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).output().expect("nelab runs");
    assert!(out.status.success(), "nelab {args:?}: {}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).expect("UTF-8")
}

const TIP: [&str; 4] = ["--tip-force", "0,-10,0", "--tip-moment", "0,0,1.5"];

/// The Markdown table rows of the steps, in order.
fn markdown_rows(md: &str) -> Vec<String> {
    md.lines().filter(|l| l.starts_with("| ") && !l.starts_with("| eq.")).map(str::to_string).collect()
}

/// A step of the LaTeX handout: the block (one `align*` per initialization, or iteration
/// and link) it stands in, its row's left-hand side (citation and name) and all its rows.
struct TexStep {
    block: usize,
    lhs: String,
    text: String,
}

/// The LaTeX handout read back: its steps in order, and each block's "with:" line (the
/// matrices said there for the first time in the document).
struct TexDoc {
    steps: Vec<TexStep>,
    given: Vec<String>,
}

/// The handout's blocks and, in them, its steps: a step begins at a row with a left-hand
/// side, or at the row of its long citation (Craig's names) before one.
fn latex_steps(tex: &str) -> TexDoc {
    let mut doc = TexDoc { steps: Vec::new(), given: Vec::new() };
    for chunk in tex.split("\\subsection*{").skip(1) {
        let Some((head, rest)) = chunk.split_once("\\begin{align*}\n") else { continue };
        let body = rest.split("\\end{align*}").next().unwrap_or("");
        let block = doc.given.len();
        doc.given.push(head.split_once("}\n").map_or(head, |(_, h)| h).trim().to_string());
        let mut label_row = false;
        for row in body.lines() {
            let lhs = row.split_once('&').map_or(row, |(l, _)| l).trim();
            let citation = row.trim_start().starts_with(r"&\text{\small ");
            let starts = citation || (!lhs.is_empty() && !label_row);
            if starts {
                doc.steps.push(TexStep { block, lhs: String::new(), text: String::new() });
            }
            let step = doc.steps.last_mut().expect("a block begins with a step");
            if !lhs.is_empty() {
                step.lhs = lhs.to_string();
            }
            step.text += row;
            step.text.push('\n');
            label_row = citation;
        }
    }
    doc
}

/// A vector as the handout writes it in a row: a small column.
fn small_column(v: &[String]) -> String {
    format!(r"\left[\begin{{smallmatrix}} {} \end{{smallmatrix}}\right]", v.join(r" \\ "))
}

/// Whether `text` shows the vector `name = v`: a small column, or component by component.
fn shows_vector(text: &str, name: &str, v: &[String]) -> bool {
    text.contains(&small_column(v))
        || ["x", "y", "z"]
            .iter()
            .zip(v)
            .all(|(axis, c)| text.contains(&format!(r"\left({name}\right)_{{{axis}}} = {c}")))
}

/// The LaTeX numbers of a vector.
fn tex_vector(v: &Vector3<f64>) -> [String; 3] {
    [0, 1, 2].map(|k| nelab::report::handout::number(v[k]))
}

/// Step `k`'s operand `op` in the LaTeX handout: a matrix said by name, with its rows, in
/// the "with:" line of its block or of one before (said once in the document); a vector in
/// place or below by name ("where …"), or — a result of an earlier step — by name here and
/// with this value as that step's result; a scalar by its value.
fn expect_latex(w: &Worked<f64>, op: &Operand, doc: &TexDoc, k: usize, what: &str) {
    let step = &doc.steps[k];
    let name = nelab::worked::latex_name(op);
    match w.value(op).expect("every operand has a value") {
        Amount::Vector(v) => {
            let v = if matches!(op, Operand::Axis(_)) { ["0", "0", "1"].map(String::from) } else { tex_vector(v) };
            let here = shows_vector(&step.text, &name, &v);
            // A result of an earlier step is said where it was computed: here by name only.
            let earlier = step.text.contains(&name)
                && doc.steps[..k].iter().rev().find(|s| s.lhs.ends_with(&name)).is_some_and(|s| {
                    s.text.contains(&format!("= {}", small_column(&v))) || shows_vector(&s.text, &name, &v)
                });
            assert!(here || earlier, "{what}: LaTeX lacks {op:?} = {v:?}\n{}", step.text);
        }
        Amount::Matrix(m) => {
            assert!(step.text.contains(&name), "{what}: LaTeX's formula lacks {name}\n{}", step.text);
            let rows: Vec<String> = (0..3)
                .map(|r| (0..3).map(|c| nelab::report::handout::number(m[(r, c)])).collect::<Vec<_>>().join(" & "))
                .collect();
            let said = format!(r"${name} = \begin{{bmatrix}} {} \end{{bmatrix}}$", rows.join(r" \\ "));
            assert!(
                doc.given[..=step.block].iter().any(|g| g.contains(&said)),
                "{what}: no block up to this one says {said}\n{:#?}",
                &doc.given[..=step.block]
            );
        }
        Amount::Scalar(x) => {
            let c = nelab::report::handout::number(*x);
            assert!(step.text.contains(&c), "{what}: LaTeX lacks {op:?} = {c}\n{}", step.text);
        }
    }
}

/// Step `k`'s own result in the LaTeX handout, and its left-hand side.
fn expect_latex_result(w: &Worked<f64>, value: &Value<f64>, label: &str, doc: &TexDoc, k: usize, what: &str) {
    let step = &doc.steps[k];
    let lhs = w.lhs_latex();
    assert!(step.lhs.ends_with(&lhs), "{what}: the row reads {} for {lhs}", step.lhs);
    if label.starts_with('(') {
        assert_eq!(step.lhs, format!(r"\text{{{label}}}\quad {lhs}"), "{what}: the citation beside the formula");
    }
    match value {
        Value::Scalar(x) => {
            let c = nelab::report::handout::number(*x);
            assert!(step.text.contains(&format!("= {c}")), "{what}: LaTeX lacks the result {c}\n{}", step.text);
        }
        Value::Vector(v) => {
            let v = tex_vector(v);
            assert!(
                step.text.contains(&format!("= {}", small_column(&v))) || shows_vector(&step.text, &lhs, &v),
                "{what}: LaTeX lacks the result {v:?}\n{}",
                step.text
            );
        }
    }
}

/// The stepper's pane for step `k`, 200 columns wide (nothing wrapped).
fn pane(app: &mut App, k: usize) -> String {
    update(app, Action::First);
    for _ in 0..k {
        update(app, Action::Next);
    }
    let lines = nelab::tui::render::step_lines(app, 200);
    lines.iter().map(|l| l.spans.iter().map(|s| s.content.as_ref()).collect::<String>()).collect::<Vec<_>>().join("\n")
}

fn compact_vector(v: &Vector3<f64>) -> [String; 3] {
    [0, 1, 2].map(|k| nelab::report::compact(v[k]))
}

/// The operand's value as Markdown writes it (compact numbers), and as the stepper does (four
/// significant digits); LaTeX is [`expect_latex`]'s.
fn expect_shown(w: &Worked<f64>, op: &Operand, dof: usize, md: &str, stepper: &str, what: &str) {
    let plain = format::Notation::default();
    match w.value(op).expect("every operand has a value") {
        Amount::Vector(v) => {
            let [x, y, z] = compact_vector(v);
            let row = format!(r"\left[{x}, {y}, {z}\right]");
            assert!(md.contains(&row), "{what}: Markdown lacks {op:?} = {row}\n{md}");
            if !matches!(op, Operand::Axis(_)) {
                let shown = format::vector(v, &plain);
                assert!(stepper.contains(&shown), "{what}: the stepper lacks {op:?} = {shown}\n{stepper}");
            }
        }
        Amount::Matrix(m) => {
            for r in 0..3 {
                let cells: Vec<String> = (0..3).map(|c| nelab::report::compact(m[(r, c)])).collect();
                assert!(
                    md.contains(&format!(r"\left[{}\right]", cells.join(", "))),
                    "{what}: Markdown lacks row {r} of {op:?}\n{md}"
                );
                let cells: Vec<String> = (0..3).map(|c| format::number(m[(r, c)])).collect();
                let line = stepper.lines().find(|l| {
                    let mut rest = *l;
                    cells.iter().all(|c| rest.find(c.as_str()).map(|k| rest = &rest[k + c.len()..]).is_some())
                });
                // Craig's {n+1} is parallel to {n}: the stepper says so in words.
                let tip_frame = matches!(op, Operand::Rotation { of, .. } if *of > dof);
                // ⁱRᵢ₋₁ beside ⁱ⁻¹Rᵢ in (21): written as its transpose, whose rows are checked.
                let transposed = match *op {
                    Operand::Rotation { frame, of } => {
                        let up = unicode_name(&Operand::Rotation { frame: of, of: frame });
                        stepper.contains(&format!("{} = ({up})ᵀ", unicode_name(op)))
                            && w.operands.iter().any(|(o, _)| *o == Operand::Rotation { frame: of, of: frame })
                    }
                    _ => false,
                };
                assert!(
                    line.is_some() || tip_frame || transposed,
                    "{what}: the stepper lacks row {r} of {op:?}\n{stepper}"
                );
            }
        }
        Amount::Scalar(x) => {
            let c = nelab::report::compact(*x);
            assert!(md.contains(&c), "{what}: Markdown lacks {op:?} = {c}");
            assert!(stepper.contains(&format::number(*x)), "{what}: the stepper lacks {op:?} = {x}\n{stepper}");
        }
    }
}

#[test]
fn every_format_shows_the_same_operands_with_the_same_values() {
    for robot in ["planar2r", "stanford-rrp", "planar2r-mdh"] {
        let mut args = vec!["trace", robot];
        args.extend(TIP);
        let md = markdown_rows(&nelab(&[args.as_slice(), &["--format", "markdown"]].concat()));
        let tex = latex_steps(&nelab(&[args.as_slice(), &["--format", "latex"]].concat()));
        let state_args =
            StateArgs { tip_force: Some("0,-10,0".into()), tip_moment: Some("0,0,1.5".into()), ..StateArgs::default() };
        let mut app = App::new(&[robot.to_string()], &state_args.inputs()).expect("bundled");
        let model = nelab::robot::resolve(robot).expect("bundled");
        let mut numeric = model.numeric();
        numeric.tip.force = Vector3::new(0.0, -10.0, 0.0);
        numeric.tip.moment = Vector3::new(0.0, 0.0, 1.5);
        let state = model.default_state();
        let t = trace(&numeric, &state);
        assert_eq!(
            (md.len(), tex.steps.len()),
            (t.steps.len(), t.steps.len()),
            "{robot}: one row and one step per step"
        );
        let blocks = nelab::report::handout::groups(&t.steps);
        assert_eq!(tex.given.len(), blocks.len(), "{robot}: one display per initialization, or iteration and link");
        for (k, step) in t.steps.iter().enumerate() {
            let w = worked(&numeric, &state, &t, step);
            let stepper = pane(&mut app, k);
            let what = format!("{robot} step {} ({})", k + 1, w.unicode());
            let block = blocks.iter().position(|(_, _, range)| range.contains(&k)).expect("every step in a block");
            assert_eq!(tex.steps[k].block, block, "{what}: in its block");
            expect_latex_result(&w, &step.value, &step.equation.label(), &tex, k, &what);
            for (op, _) in &w.operands {
                expect_shown(&w, op, numeric.dof(), &md[k], &stepper, &what);
                expect_latex(&w, op, &tex, k, &what);
            }
        }
        // The tip load itself, in every format.
        let tip = t.steps.iter().position(|s| s.equation.label() == "§4.4" && s.quantity.name() == "f").expect("tip");
        assert!(md[tip].contains(r"$= \left[0, -10, 0\right]^{T}$"), "{}", md[tip]);
        let tip_force = format!("f_{{tip}} = {}", small_column(&["0", "-10", "0"].map(String::from)));
        assert!(tex.steps[tip].text.contains(&tip_force), "{}", tex.steps[tip].text);
        assert!(pane(&mut app, tip).contains("= [0, -10, 0]"));
        let tip_moment = small_column(&["0", "0", "1.5"].map(String::from));
        assert!(tex.steps[tip + 1].text.contains(&format!("= {tip_moment}")), "{}", tex.steps[tip + 1].text);
        assert!(md[tip + 1].contains(r"\left[0, 0, 1.5\right]"), "{}", md[tip + 1]);
    }
}

// ---- snapshots: one step of each family, numeric and symbolic, every format ---------------

/// Steps of `robot` by their citation and frame: every family of its equations once.
fn families(robot: &str) -> Vec<(&'static str, usize)> {
    match robot {
        "planar2r" => vec![
            ("§4.4", 0),
            ("§4.4", 2),
            ("(11)", 2),
            ("(12)", 2),
            ("(13)", 2),
            ("(17)", 2),
            ("(18)", 2),
            ("(19)", 2),
            ("(20)", 1),
            ("(21)", 1),
            ("(22)", 1),
        ],
        "stanford-rrp" => vec![("(14)", 3), ("(15)", 3), ("(16)", 3), ("(23)", 2)],
        _ => vec![
            ("Craig: outward ω (revolute)", 2),
            ("Craig: outward ω̇ (revolute)", 2),
            ("Craig: outward v̇ (revolute)", 2),
            ("Craig: outward v̇c", 2),
            ("Craig: outward F = m v̇c", 2),
            ("Craig: outward N (Euler)", 2),
            ("Craig: inward f", 2),
            ("Craig: inward n", 2),
            ("Craig: τ = nᵀẐ", 2),
        ],
    }
}

fn worked_steps_snapshot(robot: &str) -> String {
    let mut args = vec!["trace", robot];
    args.extend(TIP);
    let md = markdown_rows(&nelab(&[args.as_slice(), &["--format", "markdown"]].concat()));
    let tex = latex_steps(&nelab(&[args.as_slice(), &["--format", "latex"]].concat()));
    let derive_tex = latex_steps(&nelab(&["derive", robot, "--form", "trace", "--format", "latex"]));
    // A step's rows, after its block's "with:" line (the matrices said there).
    let shown = |doc: &TexDoc, k: usize| {
        let step = &doc.steps[k];
        let given = &doc.given[step.block];
        if given.is_empty() { step.text.trim().to_string() } else { format!("{given}\n{}", step.text.trim()) }
    };
    let plain = nelab(&["derive", robot, "--form", "trace", "--format", "plain"]);
    let plain: Vec<&str> = plain.lines().collect();
    let json: serde_json::Value =
        serde_json::from_str(&nelab(&["derive", robot, "--form", "trace", "--format", "json"])).expect("JSON");
    let state_args =
        StateArgs { tip_force: Some("0,-10,0".into()), tip_moment: Some("0,0,1.5".into()), ..StateArgs::default() };
    let mut app = App::new(&[robot.to_string()], &state_args.inputs()).expect("bundled");
    let mut symbolic = App::new(&[robot.to_string()], &StateArgs::default().inputs()).expect("bundled");
    update(&mut symbolic, Action::ToggleMode);
    let model = nelab::robot::resolve(robot).expect("bundled");
    let t = trace(&model.numeric(), &model.default_state());
    let mut out = String::new();
    for (label, frame) in families(robot) {
        let k = t
            .steps
            .iter()
            .position(|s| s.equation.label() == label && s.frame == frame)
            .unwrap_or_else(|| panic!("{robot}: no step {label} in frame {frame}"));
        let mut step = json["steps"][k].clone();
        step["value"] = serde_json::Value::String("…".into());
        out += &format!(
            "==== {label}, frame {frame} (step {})\n-- stepper, numeric\n{}\n-- stepper, symbolic\n{}\n-- markdown\n{}\n-- latex\n{}\n-- derive --form trace --format latex\n{}\n-- derive --form trace --format plain\n{}\n-- derive --form trace --format json (value left out)\n{}\n\n",
            k + 1,
            pane(&mut app, k),
            pane(&mut symbolic, k),
            md[k],
            shown(&tex, k),
            shown(&derive_tex, k),
            plain[k],
            serde_json::to_string_pretty(&step).expect("JSON"),
        );
    }
    out
}

#[test]
fn worked_steps_of_the_notes() {
    snapshot("worked_planar2r", &worked_steps_snapshot("planar2r"));
}

#[test]
fn worked_steps_of_a_prismatic_joint() {
    snapshot("worked_stanford_rrp", &worked_steps_snapshot("stanford-rrp"));
}

#[test]
fn worked_steps_of_craig() {
    snapshot("worked_planar2r_mdh", &worked_steps_snapshot("planar2r-mdh"));
}
