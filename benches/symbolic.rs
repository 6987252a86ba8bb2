//! The symbolic engine: τ as closed forms (the recursion with `Expr` as its scalar) for
//! planar3r and stanford-rrp, and parsing a 200-character student expression.
//!
//! Expressions are hash-consed in a thread-local table, so repeated runs can share nodes.
//! Three figures tell how much that matters:
//! - `cold`: before criterion starts, each computation once in a fresh thread (a fresh,
//!   empty table), timed with `Instant` — what a user's first `nelab derive` pays;
//! - the criterion figure: each iteration drops its result, so its nodes die and the next
//!   iteration interns them anew (only the robot's own constants stay in the table);
//! - `warm`: one result is kept alive, so every node an iteration builds is already in the
//!   table (the arithmetic still runs; only allocations are saved).

use criterion::{Criterion, criterion_group};
use nelab::dynamics::tau;
use nelab::robot::resolve;
use nelab::symbolic::{ParseContext, parse};
use std::hint::black_box;
use std::time::{Duration, Instant};

const ROBOTS: [&str; 2] = ["planar3r", "stanford-rrp"];

/// What a student types for τ1 of planar3r: Craig's abbreviations, juxtaposition, aliases.
const STUDENT: &str = "(m1 lc1^2 + I1 + m2 (l1^2 + lc2^2 + 2 l1 lc2 c2) + I2) thdd1 \
                       + m2 (lc2^2 + l1 lc2 c2) thdd2 - 2 m2 l1 lc2 s2 thd1 thd2 - m2 l1 lc2 s2 thd2^2 \
                       + (m1 lc1 + m2 l1) g c1 + m2 lc2 g c12 + m3 g lc3 c123";

fn student_context() -> ParseContext {
    let model = resolve("planar3r").expect("bundled robots load");
    ParseContext { parameters: model.parameters.iter().map(|p| p.name.clone()).collect(), joints: model.joint_kinds() }
}

fn symbolic_tau(c: &mut Criterion) {
    for id in ROBOTS {
        let model = resolve(id).expect("bundled robots load");
        let (robot, state) = (model.symbolic(), model.symbolic_state());
        c.bench_function(&format!("symbolic tau/{id}"), |b| b.iter(|| tau(black_box(&robot), black_box(&state))));
        let kept = tau(&robot, &state);
        c.bench_function(&format!("symbolic tau/{id} (warm table)"), |b| {
            b.iter(|| tau(black_box(&robot), black_box(&state)));
        });
        drop(kept);
    }
}

fn student_parse(c: &mut Criterion) {
    let ctx = student_context();
    c.bench_function(&format!("parse/student expression ({} chars)", STUDENT.chars().count()), |b| {
        b.iter(|| parse(black_box(STUDENT), &ctx).expect("the student expression parses"));
    });
}

/// Builds τ of `id` and times it (the model is loaded first, outside the timing).
fn time_tau(id: &str) -> (Duration, Vec<nelab::symbolic::Expr>) {
    let model = resolve(id).expect("bundled robots load");
    let (robot, state) = (model.symbolic(), model.symbolic_state());
    let start = Instant::now();
    let taus = tau(&robot, &state);
    (start.elapsed(), black_box(taus))
}

/// In a fresh thread (an empty table): the first run, a second run after the first result
/// was dropped, and a third while the second's result is kept alive.
fn three_runs(id: &'static str) -> [Duration; 3] {
    std::thread::spawn(move || {
        let (first, _) = time_tau(id);
        let (second, kept) = time_tau(id);
        let (third, _) = time_tau(id);
        drop(kept);
        [first, second, third]
    })
    .join()
    .expect("the runs finish")
}

fn cold_runs() {
    for id in ROBOTS {
        let [first, second, warm] = three_runs(id);
        eprintln!(
            "symbolic tau/{id}: first run in a fresh thread {first:?}; again {second:?}; with a result alive {warm:?}"
        );
    }
    let student = std::thread::spawn(|| {
        let ctx = student_context();
        let start = Instant::now();
        black_box(parse(STUDENT, &ctx).expect("the student expression parses"));
        start.elapsed()
    });
    eprintln!(
        "parse/student expression: first run in a fresh thread {:?}",
        student.join().expect("the parse finishes")
    );
}

criterion_group!(benches, symbolic_tau, student_parse);

fn main() {
    cold_runs();
    benches();
    Criterion::default().configure_from_args().final_summary();
}
