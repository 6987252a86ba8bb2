//! The checker's promise over many cases (issue 10): random right answers — the derived forms
//! rewritten (any printer, factors that cancel, quotients by sums, sin² + cos², half and double
//! angles, the expanded canonical form) — are equal, and random single mutations (a term's
//! sign, a term dropped, a factor 2, an index swapped) are different; ≥ 1000 cases, no wrong
//! verdict, and no "different" whose witness prints the same numbers for both sides.
//!
//! Whether a mutation really changed the value is decided without the checker: the mutation is
//! made on the canonical polynomial (complete for these arms' closed forms), so it changed the
//! answer exactly when the canonical node changed.

mod common;

use common::Rng;
use nelab::derive::textbook;
use nelab::robot::{RobotModel, resolve};
use nelab::symbolic::{Expr, Symbol, form, terms};
use nelab::teach::check::{CheckOptions, Checker, Kind, Target, target};

const ROBOTS: [&str; 6] = ["planar2r", "planar2r-rods", "planar2r-mdh", "planar3r", "stanford-rrp", "cylindrical"];

fn model(id: &str) -> RobotModel {
    resolve(id).unwrap_or_else(|e| panic!("{id}: {e:?}"))
}

/// One component written out by a randomly chosen printer.
fn print(e: &Expr, m: &RobotModel, rng: &mut Rng) -> String {
    let joints = m.joint_kinds();
    match rng.index(4) {
        0 => textbook(e).plain(),
        1 => textbook(e).unicode(&joints),
        2 => textbook(e).latex(&joints),
        _ => form(e).plain(),
    }
}

/// A random rewriting of `plain` (the textbook plain form) that keeps its value.
fn rewrite(plain: &str, m: &RobotModel, rng: &mut Rng) -> String {
    let p = &m.parameters[rng.index(m.parameters.len())].name;
    match rng.index(7) {
        0 => format!("({plain}) ({p} + 1)/({p} + 1)"),
        1 => format!("({plain}) + sin(q1)^2 + cos(q1)^2 - 1"),
        2 if m.dof() >= 2 => format!("({plain}) * (qd1^2 - qd2^2)/(qd1 - qd2) / (qd1 + qd2)"),
        3 => plain.replace("cos(q2)", "(cos(q2/2)^2 - sin(q2/2)^2)"),
        4 => plain.replace("sin(q1)", "(2 sin(q1/2) cos(q1/2))"),
        5 => format!("2*(({plain})/2)"),
        _ => format!("({plain}) - {p} qd1 + qd1 {p}"),
    }
}

/// A random single mutation of `e`: None when it happens to leave the value unchanged.
fn mutate(e: &Expr, n: usize, rng: &mut Rng) -> Option<Expr> {
    let ts = terms(e);
    let term = |k: usize| -> Expr {
        let t = &ts[k];
        t.factors.iter().fold(Expr::num(t.coefficient.clone()), |acc, (b, p)| acc * b.powi(*p))
    };
    let mutated = match (rng.index(5), ts.len()) {
        (_, 0) => e.clone() + Expr::qd(1),
        (0, len) => e.clone() - term(rng.index(len)) * Expr::int(2),
        (1, len) => e.clone() - term(rng.index(len)),
        (2, len) => e.clone() + term(rng.index(len)),
        (3, _) => e.clone() * Expr::int(2),
        _ => {
            // An index swapped: q_a ↔ q_b (and their rates) in the whole component.
            let (a, b) = (1 + rng.index(n), 1 + rng.index(n));
            e.substitute(&|s| match s {
                Symbol::Q(i) if *i == a => Some(Expr::q(b)),
                Symbol::Q(i) if *i == b => Some(Expr::q(a)),
                Symbol::Qd(i) if *i == a => Some(Expr::qd(b)),
                Symbol::Qd(i) if *i == b => Some(Expr::qd(a)),
                _ => None,
            })
        }
    };
    (mutated != *e).then_some(mutated)
}

#[test]
fn a_thousand_rewritings_and_mutations_get_the_right_verdict() {
    let mut rng = Rng::new(0x10_c4ec);
    let (mut cases, mut equals, mut wrong) = (0, 0, Vec::new());
    let options = CheckOptions::default();
    for id in ROBOTS {
        let m = model(id);
        let n = m.dof();
        let mut checker = Checker::new(&m, &options);
        let right = nelab::dynamics::trace(&m.symbolic(), &m.symbolic_state());
        let mut targets: Vec<Target> = (1..=n).map(Target::Tau).collect();
        for name in [format!("w{n}"), format!("vd{n}"), format!("F{n}"), "n0".to_string(), "n1".to_string()] {
            let t = target(&name).expect("a quantity name");
            if nelab::teach::check::reference(&m, &right, t, nelab::i18n::Lang::En).is_ok() {
                targets.push(t);
            }
        }
        for _ in 0..180 {
            let t = targets[rng.index(targets.len())];
            let values =
                nelab::teach::check::reference(&m, &right, t, nelab::i18n::Lang::En).expect("the target exists");
            let k = rng.index(values.len());
            let equal = rng.coin();
            let mut components: Vec<String> = values.iter().map(|e| textbook(e).plain()).collect();
            if equal {
                components[k] = rewrite(&components[k], &m, &mut rng);
                if rng.coin() {
                    let printed = print(&values[k], &m, &mut rng);
                    components[k] = rewrite(&format!("({printed})"), &m, &mut rng);
                    if printed.contains('\\') {
                        // LaTeX inside plain parentheses: keep it pure LaTeX instead.
                        components[k] = printed;
                    }
                }
            } else {
                let Some(mutated) = mutate(&values[k], n, &mut rng) else { continue };
                components[k] = print(&mutated, &m, &mut rng);
            }
            let answer = if values.len() == 1 { components.remove(0) } else { format!("[{}]", components.join(", ")) };
            cases += 1;
            equals += usize::from(equal);
            let verdict = match checker.check(t, &answer, false) {
                Ok(v) => v,
                Err(e) => {
                    wrong.push(format!("{id} {}: `{answer}` refused: {e}", t.notation()));
                    continue;
                }
            };
            let expected = if equal { Kind::Equal } else { Kind::Different };
            if verdict.verdict != expected {
                wrong.push(format!(
                    "{id} {}: `{answer}` judged {:?}\n{}",
                    t.notation(),
                    verdict.verdict,
                    verdict.text(nelab::i18n::Lang::En)
                ));
            }
            if let Some(w) = &verdict.witness
                && verdict.verdict == Kind::Different
                && w.right.as_deref() == Some(w.yours.as_slice())
            {
                wrong.push(format!(
                    "{id}: a witness with equal values under “different”\n{}",
                    verdict.text(nelab::i18n::Lang::En)
                ));
            }
        }
    }
    eprintln!("{cases} cases, {equals} right answers rewritten, {} mutations", cases - equals);
    assert!(cases >= 1000 && equals >= 300 && cases - equals >= 300, "only {cases} cases ({equals} equal)");
    assert!(wrong.is_empty(), "{} wrong verdicts of {cases}:\n{}", wrong.len(), wrong.join("\n"));
}
