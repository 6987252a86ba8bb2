//! Worked solutions: the whole of `trace puma560 --format latex` (59 steps: each step worked
//! out from its formula tree, laid out to the page) and `--format markdown`, from a trace.
//!
//! Target (issue 11): the LaTeX worked solution for puma560 under 10 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::dynamics::trace;
use nelab::i18n::Lang;
use nelab::report::{Run, latex, markdown};
use nelab::robot::resolve;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let model = resolve("puma560").expect("bundled robots load");
    let robot = model.numeric();
    let state = model.default_state();
    let trace = trace(&robot, &state);
    assert_eq!(trace.steps.len(), 59);
    let run = Run { model: &model, robot: &robot, state: &state, trace: &trace };
    c.bench_function("worked/latex/puma560", |b| b.iter(|| latex(black_box(&run), Lang::En).len()));
    c.bench_function("worked/markdown/puma560", |b| b.iter(|| markdown(black_box(&run), Lang::En).len()));
}

criterion_group!(benches, bench);
criterion_main!(benches);
