//! Derive + textbook form (issue targets: planar2r ≤ 5 ms, planar3r ≤ 20 ms,
//! stanford-rrp ≤ 50 ms, stanford 6-link ≤ 5 s).
//!
//! Expressions are hash-consed per thread, so a repeated run finds its nodes already
//! built; each iteration here runs in a fresh thread so the table starts empty, as for
//! a user's first `nelab derive`.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::derive::{tau_newton_euler, textbook};
use nelab::robot::resolve;
use std::time::Duration;

fn derive_and_lay_out(id: &str) -> usize {
    let id = id.to_string();
    std::thread::spawn(move || {
        let model = resolve(&id).expect("bundled robots load");
        tau_newton_euler(&model).iter().map(|t| textbook(t).operation_count()).sum()
    })
    .join()
    .unwrap_or(0)
}

fn bench(c: &mut Criterion) {
    for id in ["planar2r", "planar3r", "stanford-rrp"] {
        c.bench_function(&format!("derive+textbook/{id}"), |b| b.iter(|| derive_and_lay_out(id)));
    }
    let mut slow = c.benchmark_group("derive+textbook-6link");
    slow.sample_size(10).measurement_time(Duration::from_secs(5));
    slow.bench_function("stanford", |b| b.iter(|| derive_and_lay_out("stanford")));
    slow.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
