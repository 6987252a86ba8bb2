//! Batch throughput for puma560 (issue 14): rows of a quintic trajectory, CSV in → CSV out.
//!
//! - `batch_memory/jobs=1|2`: the library on text in memory (target: 2 cores ≥ 1.8× one core);
//! - `batch_file/jobs=1|2`: the library from a CSV file to a CSV file;
//! - `batch_process/jobs=1|2`: the whole `nelab batch` process, file to file (target ≥ 1 000 000 rows/s on 2 cores).
//!
//! `jobs` threads parse and compute; with `jobs=1` that is one thread. In both, one more
//! thread copies the input into blocks and the caller writes the output (a few per cent of
//! the work: the copies).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use nelab::batch::{BatchOptions, batch};
use std::io::{BufReader, BufWriter};
use std::process::{Command, Stdio};

const ROWS: usize = 200_000;

fn rows() -> String {
    let robot = "puma560";
    let args = ["nelab", "trajectory", robot, "--from", "0,0,0,0,0,0", "--to", "pi/2,-pi/4,pi/4,0.7,-pi/3,-1"];
    let steps = ROWS.to_string();
    let mut all: Vec<&str> = args.to_vec();
    all.extend(["--time", "10", "--steps", &steps]);
    let cli = <nelab::cli::Cli as clap::Parser>::parse_from(all);
    let mut out = Vec::new();
    nelab::cli::run(cli.command.as_ref().expect("a subcommand"), &mut out).expect("the trajectory is written");
    String::from_utf8(out).expect("UTF-8")
}

fn bench(c: &mut Criterion) {
    let robot = nelab::robot::resolve("puma560").expect("bundled").numeric();
    let text = rows();
    let dir = std::env::temp_dir().join(format!("nelab-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let input = dir.join("in.csv");
    let output = dir.join("out.csv");
    std::fs::write(&input, &text).expect("the input is written");

    let mut group = c.benchmark_group("batch_memory");
    group.throughput(Throughput::Elements(ROWS as u64)).sample_size(10);
    for jobs in [1, 2] {
        let options = BatchOptions { jobs, ..BatchOptions::default() };
        let mut out = Vec::with_capacity(text.len() / 2);
        group.bench_function(format!("jobs={jobs}"), |b| {
            b.iter(|| {
                out.clear();
                batch(&robot, text.as_bytes(), &mut out, &options, &mut |_| {}).expect("the batch runs")
            });
        });
    }
    group.finish();

    let mut group = c.benchmark_group("batch_file");
    group.throughput(Throughput::Elements(ROWS as u64)).sample_size(10);
    for jobs in [1, 2] {
        let options = BatchOptions { jobs, ..BatchOptions::default() };
        group.bench_function(format!("jobs={jobs}"), |b| {
            b.iter(|| {
                let from = BufReader::with_capacity(1 << 16, std::fs::File::open(&input).expect("the input opens"));
                let to = BufWriter::with_capacity(1 << 16, std::fs::File::create(&output).expect("the output opens"));
                batch(&robot, from, to, &options, &mut |_| {}).expect("the batch runs")
            });
        });
    }
    group.finish();

    let mut group = c.benchmark_group("batch_process");
    group.throughput(Throughput::Elements(ROWS as u64)).sample_size(10);
    for jobs in [1, 2] {
        group.bench_function(format!("jobs={jobs}"), |b| {
            b.iter(|| {
                let out = std::fs::File::create(&output).expect("the output opens");
                let status = Command::new(env!("CARGO_BIN_EXE_nelab"))
                    .args(["batch", "puma560", "--jobs", &jobs.to_string()])
                    .arg(&input)
                    .stdout(Stdio::from(out))
                    .status()
                    .expect("the binary runs");
                assert!(status.success());
            });
        });
    }
    group.finish();
    std::fs::remove_dir_all(&dir).ok();
}

criterion_group!(benches, bench);
criterion_main!(benches);
