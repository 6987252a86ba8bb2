//! τ only (the `()` recorder, workspace reused) and the full trace, for planar2r, stanford, puma560.
//!
//! Targets (issue 2): τ-only ≤ 80 ns for planar2r and ≤ 350 ns for puma560; full trace ≤ 3 µs for puma560.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::dynamics::{Workspace, inverse_dynamics, trace};
use nelab::robot::resolve;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    for id in ["planar2r", "stanford", "puma560"] {
        let model = resolve(id).expect("bundled robots load");
        let robot = model.numeric();
        let state = model.default_state();
        let mut ws = Workspace::new(robot.dof());
        c.bench_function(&format!("tau/{id}"), |b| {
            b.iter(|| inverse_dynamics(black_box(&robot), black_box(&state), &mut ws, &mut ())[0]);
        });
        c.bench_function(&format!("trace/{id}"), |b| b.iter(|| trace(black_box(&robot), black_box(&state))));
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
