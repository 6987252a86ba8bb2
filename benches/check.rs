//! `nelab check` for a 3-link τ, end to end in the library (symbolic trace, parse, exact and
//! numeric decision, and for a wrong answer the nine mistaken recursions). Target (issue 10): < 20 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::derive::textbook;
use nelab::dynamics::trace;
use nelab::robot::resolve;
use nelab::teach::check::{CheckOptions, Target, check_with};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    for id in ["planar3r", "stanford-rrp"] {
        let model = resolve(id).expect("bundled robots load");
        let tau1 = &trace(&model.symbolic(), &model.symbolic_state()).tau[0];
        let right = textbook(tau1).plain();
        let wrong = format!("{right} + qd1");
        let options = CheckOptions::default();
        c.bench_function(&format!("check/{id}/tau1-right"), |b| {
            b.iter(|| check_with(&model, Target::Tau(1), black_box(&right), &options, false).map(|v| v.equal()));
        });
        c.bench_function(&format!("check/{id}/tau1-wrong"), |b| {
            b.iter(|| check_with(&model, Target::Tau(1), black_box(&wrong), &options, false).map(|v| v.equal()));
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
