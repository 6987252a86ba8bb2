//! `check` against grammar-generated answers (issue 15): 2 000 random expressions, right,
//! wrong, deep, large or malformed, on planar2r, stanford-rrp and puma560. Each ends — equal,
//! different, or bad input — within the algebra's budget, as the command does, and never
//! panics. The library is called directly (what `nelab check` runs, in two threads) rather
//! than 2 000 processes.

mod common;

use common::Rng;
use nelab::robot::resolve;
use nelab::symbolic::budget::{Limits, Stop, within};
use nelab::teach::check::{Target, check};
use std::time::{Duration, Instant};

/// An expression of the syntax of SPEC §4, up to `depth` levels deep, over `n` joints.
fn expression(rng: &mut Rng, depth: usize, n: usize) -> String {
    let joint = |rng: &mut Rng| 1 + rng.index(n);
    if depth == 0 || rng.index(4) == 0 {
        return match rng.index(12) {
            0 => format!("{}", rng.index(100)),
            1 => format!("{}.{}", rng.index(10), rng.index(1000)),
            2 => "pi".into(),
            3 => format!("q{}", joint(rng)),
            4 => format!("qd{}", joint(rng)),
            5 => format!("qdd{}", joint(rng)),
            6 => format!("c{}", joint(rng)),
            7 => format!("s{}{}", joint(rng), joint(rng)),
            8 => format!("th{}", joint(rng)),
            9 => ["g", "l1", "m2", "d1", "a2"][rng.index(5)].into(),
            10 => format!("c{}", (0..=rng.index(8)).map(|_| joint(rng).to_string()).collect::<String>()),
            _ => format!("{}/{}", 1 + rng.index(9), rng.index(9)),
        };
    }
    let sub = |rng: &mut Rng| expression(rng, depth - 1, n);
    match rng.index(11) {
        0 => format!("{} + {}", sub(rng), sub(rng)),
        1 => format!("{} - {}", sub(rng), sub(rng)),
        2 => format!("{} * {}", sub(rng), sub(rng)),
        3 => format!("{} {}", sub(rng), sub(rng)),
        4 => format!("({}) / ({})", sub(rng), sub(rng)),
        5 => format!("({})^{}", sub(rng), ["2", "3", "-1", "1/2", "7", "-2"][rng.index(6)]),
        6 => format!("{}({})", ["sin", "cos", "tan", "sqrt"][rng.index(4)], sub(rng)),
        7 => format!("-({})", sub(rng)),
        8 => format!(
            "{}({}q{} + {}q{})",
            ["sin", "cos"][rng.index(2)],
            rng.index(5),
            joint(rng),
            rng.index(5),
            joint(rng)
        ),
        9 => {
            // A typo: a character dropped or a stray one put in.
            let mut s = sub(rng);
            let at = rng.index(s.len() + 1);
            if rng.coin() && at < s.len() && s.is_char_boundary(at) && s.is_char_boundary(at + 1) {
                s.remove(at);
            } else if s.is_char_boundary(at) {
                s.insert(at, ['(', ')', '*', '^', '.', '$', ','][rng.index(7)]);
            }
            s
        }
        _ => format!("({})", sub(rng)),
    }
}

#[test]
fn two_thousand_random_answers_each_end_within_the_budget() {
    let robots = ["planar2r", "stanford-rrp", "puma560"];
    let slowest = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..2u64)
            .map(|worker| {
                scope.spawn(move || {
                    let mut rng = Rng::new(0x15_2000 + worker);
                    let mut slowest = (Duration::ZERO, String::new());
                    for k in 0..1000 {
                        let id = robots[k % robots.len()];
                        let model = resolve(id).expect("bundled");
                        let n = model.dof();
                        let depth = 1 + rng.index(4);
                        let answer = expression(&mut rng, depth, n);
                        let target = Target::Tau(1 + rng.index(n));
                        let start = Instant::now();
                        // As `nelab check` runs it: the verdict, an input error, or the budget's stop
                        // — by its units, never by the clock guard (which would mean work uncharged).
                        let result = within(Limits::COMMAND, || check(&model, target, &answer));
                        assert!(
                            !matches!(result, Err(Stop::Time(_))),
                            "{id} {target:?} {answer}: the clock stopped it"
                        );
                        let took = start.elapsed();
                        if took > slowest.0 {
                            slowest = (took, format!("{id} {target:?} {answer}"));
                        }
                    }
                    slowest
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().expect("no answer panics")).max().expect("two workers")
    });
    // The budget stops the algebra after 20 million units (1–2 s idle); what that takes in
    // seconds depends on the machine and its load, so it is shown, not asserted.
    eprintln!("slowest: {:?} for {}", slowest.0, slowest.1);
}
