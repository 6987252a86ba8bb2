//! τ only (the `()` recorder, workspace reused) and the full trace, for planar2r, stanford, puma560;
//! and puma560's τ as `nelab derive puma560 --format rust` emits it (`generated/puma560_tau.rs`,
//! checked in; `tests/emit.rs` checks that it is what nelab emits today).
//!
//! Targets (issue 2): τ-only ≤ 80 ns for planar2r and ≤ 350 ns for puma560; full trace ≤ 3 µs for puma560.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::dynamics::{Workspace, inverse_dynamics, trace};
use nelab::robot::resolve;
use std::hint::black_box;

/// `puma560_tau(q, qd, qdd, g)`, emitted by nelab.
mod generated {
    include!("generated/puma560_tau.rs");
}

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
    let model = resolve("puma560").expect("bundled robots load");
    let state = model.default_state();
    let array = |v: &[f64]| -> [f64; 6] { v.try_into().expect("six joints") };
    let (q, qd, qdd) = (array(&state.q), array(&state.qd), array(&state.qdd));
    let g = model.parameter("g").expect("puma560 has the parameter g");
    c.bench_function("tau_emitted/puma560", |b| {
        b.iter(|| generated::puma560_tau(black_box(&q), black_box(&qd), black_box(&qdd), black_box(g))[0]);
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
