//! Reading robot files (SPEC §1): a valid bundled robot, a broken one (the error, its key
//! path followed through the TOML parser's events, its quoted line), and a hostile megabyte.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::robot::{BUNDLED, load};
use std::hint::black_box;

fn bundled(id: &str) -> &'static str {
    BUNDLED.iter().find(|(name, _)| *name == id).map(|(_, text)| *text).expect("a bundled robot")
}

fn bench_robot_files(c: &mut Criterion) {
    let puma = bundled("puma560");
    c.bench_function("load/puma560", |b| b.iter(|| load("puma560", "puma560.toml", black_box(puma))));
    // The same file with its first link's header left open: a syntax error, with its key path.
    let broken = puma.replacen("[[links]]", "[[links]", 1);
    c.bench_function("load_error/puma560_unclosed_header", |b| b.iter(|| load("p", "p.toml", black_box(&broken))));
    let headers = format!("{}x = = 1\n", "[[a]]\n[[b]]\n".repeat(75_000));
    c.bench_function("load_error/150k_headers", |b| b.iter(|| load("h", "h.toml", black_box(&headers))));
}

criterion_group!(benches, bench_robot_files);
criterion_main!(benches);
