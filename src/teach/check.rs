//! The homework checker: is a student's expression the derived one?
//!
//! Decided exactly — the canonical difference (right − yours) is zero — and confirmed
//! numerically at random states. When they differ, the report says where (a state and
//! both values), what (each term missing, extra or with a wrong coefficient, in the
//! textbook notation) and, for a torque, which part of τ = M q̈ + V + G is wrong.

use crate::derive::{factor_order, textbook};
use crate::dynamics::{JointState, Quantity, Trace, Value, trace};
use crate::robot::RobotModel;
use crate::symbolic::{
    Expr, ParseContext, ParseError, Rational, Symbol, Term, fold_angles, parse_list, term_form, terms,
};
use std::fmt::Write;

/// What a student's answer is compared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// τ_i (a force for a prismatic joint).
    Tau(usize),
    /// A quantity of the trace and the frame it is expressed in (also its subscript).
    Quantity(Quantity, usize),
}

/// Reads `tau1`, `w2`, `wd2`, `vd1`, `vcd1`, `F2`, `N2`, `f1`, `n0` (also `omega2`, `omega_dot2`, …).
///
/// # Errors
/// A message listing the names understood.
pub fn target(name: &str) -> Result<Target, String> {
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (stem, digits) = name.split_at(split);
    let index: usize = digits.parse().map_err(|_| format!("`{name}` needs a link number, e.g. `{stem}1`"))?;
    let quantity = match stem {
        "tau" | "τ" => return Ok(Target::Tau(index)),
        "w" | "omega" | "ω" => Quantity::Omega,
        "wd" | "omega_dot" => Quantity::OmegaDot,
        "vd" | "v_dot" => Quantity::VDot,
        "vcd" | "v_c_dot" => Quantity::VcDot,
        "F" => Quantity::F,
        "N" => Quantity::N,
        "f" => Quantity::f,
        "n" => Quantity::n,
        _ => {
            return Err(format!(
                "unknown quantity `{name}`: use tau1, w1 (ω), wd1 (ω̇), vd1 (v̇), vcd1 (v̇c), F1, N1, f0, n0 — the number is the frame, as in ^1ω_1 and ^0f_0"
            ));
        }
    };
    Ok(Target::Quantity(quantity, index))
}

impl Target {
    /// As on the board: `τ₁`, `²ω̇₂`, `⁰f₀`.
    pub fn notation(self) -> String {
        match self {
            Target::Tau(i) => crate::dynamics::latex_to_unicode(&format!(r"\tau_{{{i}}}")),
            Target::Quantity(q, frame) => q.notation(frame),
        }
    }
}

/// Why a check could not be made.
#[derive(Debug, Clone, PartialEq)]
pub enum CheckError {
    /// The answer does not parse (shown with a caret).
    Syntax(ParseError),
    /// The target does not exist for this robot, or the answer has the wrong shape.
    Usage(String),
}

impl std::fmt::Display for CheckError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CheckError::Syntax(e) => write!(f, "your answer: {e}"),
            CheckError::Usage(m) => write!(f, "{m}"),
        }
    }
}

/// The checker's verdict, and its explanation for people.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub equal: bool,
    pub report: String,
}

/// The parse context of a robot: its parameters and joints (so `c12`, `θ̇1`, `d3` work).
pub fn context(model: &RobotModel) -> ParseContext {
    ParseContext { parameters: model.parameters.iter().map(|p| p.name.clone()).collect(), joints: model.joint_kinds() }
}

/// The derived value of `target`: one expression (τ) or three (a vector, in its frame).
///
/// # Errors
/// A target this robot does not have, with the ones it has.
pub fn reference(model: &RobotModel, symbolic: &Trace<Expr>, target: Target) -> Result<Vec<Expr>, String> {
    match target {
        Target::Tau(i) => symbolic
            .tau
            .get(i.wrapping_sub(1))
            .map(|t| vec![t.clone()])
            .ok_or_else(|| format!("`{}` has {} joints: τ1 … τ{}", model.id, model.dof(), model.dof())),
        Target::Quantity(q, frame) => {
            let step = symbolic.steps.iter().find(|s| s.quantity == q && s.frame == frame);
            match step.map(|s| &s.value) {
                Some(Value::Vector(v)) => Ok(v.iter().cloned().collect()),
                Some(Value::Scalar(x)) => Ok(vec![x.clone()]),
                None => {
                    let frames: Vec<String> =
                        symbolic.steps.iter().filter(|s| s.quantity == q).map(|s| q.notation(s.frame)).collect();
                    Err(format!(
                        "the trace of `{}` has no {}; it has {}",
                        model.id,
                        q.notation(frame),
                        frames.join(", ")
                    ))
                }
            }
        }
    }
}

/// Checks `answer` against the derived `target` of `model`.
///
/// # Errors
/// A syntax error in the answer, an unknown target, or a wrong number of components.
pub fn check(model: &RobotModel, target: Target, answer: &str) -> Result<Outcome, CheckError> {
    let symbolic = trace(&model.symbolic(), &model.symbolic_state());
    check_against(model, &symbolic, target, answer)
}

/// [`check`] with the symbolic trace already computed (a homework sheet checks many answers).
///
/// # Errors
/// As [`check`].
pub fn check_against(
    model: &RobotModel,
    symbolic: &Trace<Expr>,
    target: Target,
    answer: &str,
) -> Result<Outcome, CheckError> {
    let right = reference(model, symbolic, target).map_err(CheckError::Usage)?;
    let yours = parse_list(answer, &context(model)).map_err(CheckError::Syntax)?;
    if yours.len() != right.len() {
        let shape =
            |n: usize| if n == 1 { "one value".to_string() } else { format!("a vector of {n} components [x, y, z]") };
        return Err(CheckError::Usage(format!(
            "{} is {}, but the answer is {}",
            target.notation(),
            shape(right.len()),
            shape(yours.len())
        )));
    }
    let differences: Vec<Expr> = right.iter().zip(&yours).map(|(r, y)| r.clone() - y.clone()).collect();
    let equal = differences.iter().all(Expr::is_zero);
    let mut report = String::new();
    let name = target.notation();
    if equal {
        let confirmed = confirm_numerically(model, &right, &yours);
        let _ =
            writeln!(report, "equal: your {name} is the derived one (exactly; confirmed at {confirmed} random states)");
        return Ok(Outcome { equal, report });
    }
    let _ = writeln!(report, "different: your {name} is not the derived one");
    if let Some(point) = witness(model, &right, &yours) {
        report.push_str(&point);
    }
    let joints = model.joint_kinds();
    let axes = ["x", "y", "z"];
    for (k, d) in differences.iter().enumerate() {
        if d.is_zero() {
            continue;
        }
        let which = if right.len() == 3 { format!("{name}, component {}", axes[k]) } else { name.clone() };
        let _ = writeln!(report, "  right − yours = {}", textbook(d).unicode(&joints));
        for line in term_words(&which, &right[k], &yours[k], d, &joints) {
            let _ = writeln!(report, "  {line}");
        }
        if let Target::Tau(_) = target {
            let _ = writeln!(report, "  the mistake is in {}", part_of(d, model.dof()));
        }
    }
    Ok(Outcome { equal, report })
}

/// "your τ1 is missing −2 m₂ l₁ l₂ s₂ θ̇₁ θ̇₂", term by term of the difference (at most eight).
fn term_words(
    which: &str,
    right: &Expr,
    yours: &Expr,
    difference: &Expr,
    joints: &[crate::dynamics::JointKind],
) -> Vec<String> {
    // Angle sums folded in all three, so a term reads c₁₂ as the student wrote it.
    let folded = |e: &Expr| fold_angles(terms(e));
    let (right, yours) = (folded(right), folded(yours));
    let coefficient =
        |ts: &[Term], t: &Term| ts.iter().find(|u| u.key() == t.key()).map_or(Rational::ZERO, |u| u.coefficient);
    let show = |k: Rational, t: &Term| {
        term_form(&Term { coefficient: k, factors: t.factors.clone() }, &factor_order).unicode(joints)
    };
    let all = folded(difference);
    let mut lines: Vec<String> = all
        .iter()
        .take(8)
        .map(|t| {
            let (r, y) = (coefficient(&right, t), coefficient(&yours, t));
            if y.is_zero() {
                format!("your {which} is missing {}", show(r, t))
            } else if r.is_zero() {
                format!("your {which} has an extra {}", show(y, t))
            } else {
                format!("your {which} has {} where {} is right", show(y, t), show(r, t))
            }
        })
        .collect();
    if all.len() > 8 {
        lines.push(format!("… and {} more terms", all.len() - 8));
    }
    lines
}

/// Which of M q̈, V, G a torque difference lies in.
fn part_of(d: &Expr, n: usize) -> String {
    let at_rest = d.substitute(&|s| matches!(s, Symbol::Qd(_) | Symbol::Qdd(_)).then(Expr::zero));
    let inertial = (1..=n).fold(Expr::zero(), |acc, j| acc + d.diff(&Symbol::Qdd(j)) * Expr::qdd(j));
    let velocity = d.clone() - inertial.clone() - at_rest.clone();
    let mut parts = Vec::new();
    if !inertial.is_zero() {
        parts.push("M(q) q̈ (the inertia terms)");
    }
    if !velocity.is_zero() {
        parts.push("V(q, q̇) (the Coriolis and centrifugal terms)");
    }
    if !at_rest.is_zero() {
        parts.push("G(q) (the gravity terms)");
    }
    parts.join(" and ")
}

/// Deterministic pseudo-random states within the joints' ranges.
fn sample_states(model: &RobotModel, count: usize) -> Vec<JointState<f64>> {
    let mut seed: u64 = 0x5eed_1234_abcd_ef01;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        #[allow(clippy::cast_precision_loss)]
        let unit = (seed >> 11) as f64 / (1u64 << 53) as f64;
        unit
    };
    (0..count)
        .map(|_| {
            let mut s = JointState::zeros(model.dof());
            for (k, link) in model.links.iter().enumerate() {
                let (lo, hi) = link.qlim.unwrap_or((-3.0, 3.0));
                s.q[k] = lo + (hi - lo) * next();
                s.qd[k] = 4.0 * next() - 2.0;
                s.qdd[k] = 4.0 * next() - 2.0;
            }
            s
        })
        .collect()
}

fn values(model: &RobotModel, state: &JointState<f64>, exprs: &[Expr]) -> Option<Vec<f64>> {
    let env = model.env(state);
    exprs.iter().map(|e| e.eval_in(&env).ok()).collect()
}

/// How many random states agree numerically (all should, when the forms are equal).
fn confirm_numerically(model: &RobotModel, right: &[Expr], yours: &[Expr]) -> usize {
    sample_states(model, 20)
        .iter()
        .filter(|s| match (values(model, s, right), values(model, s, yours)) {
            (Some(r), Some(y)) => r.iter().zip(&y).all(|(a, b)| (a - b).abs() <= 1e-9 * a.abs().max(1.0)),
            _ => false,
        })
        .count()
}

/// The state (of 20 tried) where the answers differ most, with both values.
fn witness(model: &RobotModel, right: &[Expr], yours: &[Expr]) -> Option<String> {
    let fmt = |v: &[f64]| match v {
        [x] => crate::report::fixed(*x),
        v => crate::report::fixed_list(v),
    };
    let best = sample_states(model, 20)
        .into_iter()
        .filter_map(|s| {
            let (r, y) = (values(model, &s, right)?, values(model, &s, yours)?);
            let gap = r.iter().zip(&y).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            Some((gap, s, r, y))
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))?;
    let (_, s, r, y) = best;
    let values: Vec<String> =
        model.parameters.iter().map(|p| format!("{} = {}", p.name, crate::report::compact(p.value))).collect();
    let parameters = if values.is_empty() { "no parameters".to_string() } else { values.join(", ") };
    Some(format!(
        "  at q = {}, q̇ = {}, q̈ = {}, with {}:\n    right: {}\n    yours: {}\n",
        fmt(&s.q),
        fmt(&s.qd),
        fmt(&s.qdd),
        parameters,
        fmt(&r),
        fmt(&y)
    ))
}

/// A homework sheet: a student's intermediate results, by name (`w1 = "[0, 0, qd1]"`).
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sheet {
    /// The robot, if the sheet names it (the command line may instead).
    pub robot: Option<String>,
    pub answers: std::collections::BTreeMap<String, String>,
}

/// Reads a sheet from TOML text.
///
/// # Errors
/// The TOML error, with its place.
pub fn read_sheet(file: &str, text: &str) -> Result<Sheet, String> {
    toml::from_str(text).map_err(|e| {
        let place = e.span().map(|s| crate::robot::Place::of(file, text, s.start));
        match place {
            Some(p) => format!("{}:{}:{}: {}", p.file, p.line, p.column, e.message()),
            None => format!("{file}: {}", e.message()),
        }
    })
}

/// Checks every answer of a sheet in the order the recursion computes them and names the
/// first wrong step: what it should be and the equation that produces it.
///
/// # Errors
/// An unknown name or a syntax error in an answer (the first one met).
pub fn grade_sheet(model: &RobotModel, sheet: &Sheet) -> Result<Outcome, CheckError> {
    let symbolic = trace(&model.symbolic(), &model.symbolic_state());
    let position = |t: Target| {
        symbolic.steps.iter().position(|s| match t {
            Target::Tau(i) => s.quantity == Quantity::Tau && s.link == i,
            Target::Quantity(q, frame) => s.quantity == q && s.frame == frame,
        })
    };
    let mut entries = Vec::new();
    for (name, answer) in &sheet.answers {
        let t = target(name).map_err(|e| CheckError::Usage(format!("answers.{name}: {e}")))?;
        let at = position(t).ok_or_else(|| {
            CheckError::Usage(format!("answers.{name}: {}", reference(model, &symbolic, t).err().unwrap_or_default()))
        })?;
        entries.push((at, name, t, answer));
    }
    entries.sort_by_key(|e| e.0);
    let joints = model.joint_kinds();
    let mut report = String::new();
    let mut first_wrong = None;
    for (at, name, t, answer) in &entries {
        let outcome = check_against(model, &symbolic, *t, answer).map_err(|e| match e {
            CheckError::Syntax(p) => CheckError::Usage(format!("answers.{name}: {p}")),
            other => other,
        })?;
        let step = &symbolic.steps[*at];
        let mark = if outcome.equal { "✓" } else { "✗" };
        let _ = writeln!(report, "{mark} {} {}", step.equation.label(), t.notation());
        if !outcome.equal && first_wrong.is_none() {
            first_wrong = Some((step, outcome));
        }
    }
    let equal = first_wrong.is_none();
    match first_wrong {
        None => {
            let _ = writeln!(report, "all {} answers are right", entries.len());
        }
        Some((step, outcome)) => {
            let n = model.dof();
            let right: Vec<String> = match &step.value {
                Value::Vector(v) => v.iter().map(|e| textbook(e).unicode(&joints)).collect(),
                Value::Scalar(x) => vec![textbook(x).unicode(&joints)],
            };
            let right = if right.len() == 1 { right[0].clone() } else { format!("[{}]", right.join(", ")) };
            let _ = writeln!(report, "\nfirst wrong step: {} {}", step.equation.label(), step.notation());
            let _ = writeln!(report, "  it comes from {}", step.equation.formula_unicode(step.link, n));
            let _ = writeln!(report, "  it should be {} = {right}", step.notation());
            report.push_str(&outcome.report.lines().skip(1).map(|l| format!("{l}\n")).collect::<String>());
        }
    }
    Ok(Outcome { equal, report })
}
