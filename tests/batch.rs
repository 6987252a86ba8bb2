//! Trajectories and batches: τ of every row is the trace's bitwise, the power the joints put
//! in equals dE/dt along the move (energies from the independent kinematics), and bad rows
//! stop the batch with their line and column.

mod common;

use nelab::batch::{BatchOptions, Columns, batch};
use nelab::dynamics::kinematics::{kinetic_energy, potential_energy};
use nelab::dynamics::{Quintic, trace};
use std::io::Write;
use std::process::{Command, Stdio};

fn nelab(args: &[&str], stdin: &str) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut input = child.stdin.take().expect("stdin is piped");
    let text = stdin.to_string();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(text.as_bytes());
    });
    let out = child.wait_with_output().expect("the binary ends");
    writer.join().expect("the writer ends");
    out
}

fn stdout(out: &std::process::Output) -> String {
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout.clone()).expect("UTF-8")
}

const FROM: &str = "0.1,-0.4,0.3,-1,0.5,2";
const TO: &str = "pi/2,-pi/4,pi/4,0.7,-pi/3,-1";

fn puma_rows(steps: usize) -> String {
    let steps = steps.to_string();
    stdout(&nelab(&["trajectory", "puma560", "--from", FROM, "--to", TO, "--time", "1.5", "--steps", &steps], ""))
}

fn numbers(line: &str) -> Vec<f64> {
    line.split(',').map(|x| x.parse().expect("a number")).collect()
}

#[test]
fn ten_thousand_puma_rows_equal_the_trace_bitwise() {
    let rows = puma_rows(10_000);
    let robot = nelab::robot::resolve("puma560").unwrap().numeric();
    let out = stdout(&nelab(&["batch", "puma560", "-"], &rows));
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("t,tau1,tau2,tau3,tau4,tau5,tau6"));
    let inputs: Vec<Vec<f64>> = rows.lines().skip(1).map(numbers).collect();
    let outputs: Vec<Vec<f64>> = lines.map(numbers).collect();
    assert_eq!(outputs.len(), 10_000);
    for (k, (row, input)) in outputs.iter().zip(&inputs).enumerate() {
        assert_eq!(row[0].to_bits(), input[0].to_bits(), "row {k}: t");
        let state = nelab::dynamics::JointState {
            q: input[1..7].to_vec(),
            qd: input[7..13].to_vec(),
            qdd: input[13..19].to_vec(),
        };
        let expected = trace(&robot, &state).tau;
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&row[1..]), bits(&expected), "row {k} at t = {}", row[0]);
    }
    // And the command itself, for a few rows: `nelab trace --format json` prints the same τ.
    for k in [0, 1234, 5000, 9999] {
        let input = &inputs[k];
        let list = |r: std::ops::Range<usize>| input[r].iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(",");
        let json = stdout(&nelab(
            &["trace", "puma560", "--q", &list(1..7), "--qd", &list(7..13), "--qdd", &list(13..19), "--format", "json"],
            "",
        ));
        let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
        let tau: Vec<f64> = doc["tau"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        assert_eq!(
            tau.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            outputs[k][1..].iter().map(|x| x.to_bits()).collect::<Vec<_>>()
        );
    }
}

#[test]
fn one_core_and_all_cores_write_the_same_bytes() {
    let rows = puma_rows(3000);
    let robot = nelab::robot::resolve("puma560").unwrap().numeric();
    for columns in [Columns::Tau, Columns::Split, Columns::All] {
        let run = |jobs| {
            let mut out = Vec::new();
            let options = BatchOptions { columns, jobs, ..BatchOptions::default() };
            batch(&robot, rows.as_bytes(), &mut out, &options, &mut |_| {}).unwrap();
            out
        };
        assert_eq!(run(1), run(2), "{columns:?}");
    }
}

/// τ·q̇ = dE/dt with E = ½ q̇ᵀM(q)q̇ + V(q) from the kinematics (no recursion), by central
/// differences of E along the quintic, within 1e-6 of the largest power of the move.
#[test]
fn the_joints_power_is_the_rate_of_change_of_the_energy() {
    let robot = nelab::robot::resolve("puma560").unwrap().numeric();
    let steps = 201;
    let path = Quintic::new(numbers("0.1,-0.4,0.3,-1,0.5,2"), vec![1.2, -0.8, 0.9, 0.7, -1.0, -1.0], 1.5).unwrap();
    let mut input = Vec::new();
    let args = [
        "nelab",
        "trajectory",
        "puma560",
        "--from",
        "0.1,-0.4,0.3,-1,0.5,2",
        "--to",
        "1.2,-0.8,0.9,0.7,-1,-1",
        "--time",
        "1.5",
        "--steps",
        "201",
    ];
    let nelab::cli::Cli { command: Some(command), .. } = <nelab::cli::Cli as clap::Parser>::parse_from(args) else {
        panic!()
    };
    nelab::cli::run(&command, &mut input).unwrap();
    let mut out = Vec::new();
    let options = BatchOptions { columns: Columns::Tau, ..BatchOptions::default() };
    batch(&robot, input.as_slice(), &mut out, &options, &mut |_| {}).unwrap();
    let text = String::from_utf8(out).unwrap();
    let energy = |t: f64| {
        let s = path.at(t);
        kinetic_energy(&robot, &s.q, &s.qd) + potential_energy(&robot, &s.q)
    };
    let h = 1e-4;
    let mut checked = Vec::new();
    for (k, line) in text.lines().skip(1).enumerate() {
        let row = numbers(line);
        let t = row[0];
        assert_eq!(t.to_bits(), path.time(k, steps).to_bits());
        if t < h || t > path.duration() - h {
            continue;
        }
        let qd = path.at(t).qd;
        let power: f64 = row[1..].iter().zip(&qd).map(|(tau, v)| tau * v).sum();
        let rate = (energy(t + h) - energy(t - h)) / (2.0 * h);
        checked.push((t, power, rate));
    }
    let peak = checked.iter().map(|(_, p, _)| p.abs()).fold(0.0, f64::max);
    assert!(peak > 10.0, "the move must do real work: peak {peak} W");
    for (t, power, rate) in checked {
        assert!((power - rate).abs() <= 1e-6 * peak, "t = {t}: τ·q̇ = {power}, dE/dt = {rate} (peak {peak})");
    }
}

#[test]
fn the_parts_add_up_and_match_their_definitions() {
    let rows = puma_rows(50);
    let out = stdout(&nelab(&["batch", "puma560", "--split"], &rows));
    let robot = nelab::robot::resolve("puma560").unwrap().numeric();
    let inputs: Vec<Vec<f64>> = rows.lines().skip(1).map(numbers).collect();
    for (line, input) in out.lines().skip(1).zip(&inputs) {
        let row = numbers(line);
        let q = input[1..7].to_vec();
        // G: the torque that holds the arm still at q; from M(q) (kinematics) M q̈.
        let held = nelab::dynamics::tau(
            &robot,
            &nelab::dynamics::JointState { q: q.clone(), qd: vec![0.0; 6], qdd: vec![0.0; 6] },
        );
        let m = nelab::dynamics::kinematics::mass_matrix(&robot, &q);
        let m_qdd = &m * nalgebra::DVector::from_column_slice(&input[13..19]);
        for i in 0..6 {
            let (tau, mq, v, g) = (row[1 + i], row[7 + i], row[13 + i], row[19 + i]);
            assert!(
                (mq + v + g - tau).abs() <= 1e-9 * (1.0 + tau.abs()),
                "joint {}: parts {mq} + {v} + {g} ≠ τ {tau}",
                i + 1
            );
            assert_eq!(g.to_bits(), held[i].to_bits());
            assert!(
                (mq - m_qdd[i]).abs() <= 1e-9 * (1.0 + m_qdd[i].abs()),
                "joint {}: M q̈ {mq} vs {}",
                i + 1,
                m_qdd[i]
            );
        }
    }
}

#[test]
fn all_gives_the_fields_of_trace_json() {
    let rows = "q1,q2,qd1,qd2,qdd1,qdd2\n0.3,0.5,1,-2,0.5,0.1\n";
    let json_rows = r#"{"q":[0.3,0.5],"qd":[1,-2],"qdd":[0.5,0.1]}"#;
    let trace = stdout(&nelab(
        &["trace", "planar2r", "--q", "0.3,0.5", "--qd", "1,-2", "--qdd", "0.5,0.1", "--format", "json"],
        "",
    ));
    let trace: serde_json::Value = serde_json::from_str(&trace).unwrap();
    let line = stdout(&nelab(&["batch", "planar2r", "--all"], json_rows));
    let row: serde_json::Value = serde_json::from_str(line.trim()).unwrap();
    assert_eq!(row["links"], trace["links"]);
    assert_eq!(row["tau"], trace["tau"]);
    let csv = stdout(&nelab(&["batch", "planar2r", "--all"], rows));
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let values = numbers(lines.next().unwrap());
    let column = |name: &str| values[header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no {name}"))];
    assert_eq!(header.len(), 2 + 2 * (9 + 3 + 8 * 3));
    assert_eq!(column("w2_z"), trace["links"][1]["w"][2].as_f64().unwrap());
    assert_eq!(column("R1_12"), trace["links"][0]["R"][0][1].as_f64().unwrap());
    // In the notes' names: link 1's n at joint 1 is ⁰n₀ (standard DH).
    assert_eq!(column("n0_z"), trace["links"][0]["n"][2].as_f64().unwrap());
    assert_eq!(column("vcd2_x"), trace["links"][1]["vcd"][0].as_f64().unwrap());
}

/// Bad input: exit 2, `error:` with `<stdin>:line:column`, and the rows before it written.
#[test]
fn bad_rows_name_their_line_and_column() {
    let header = "t,q1,q2,qd1,qd2,qdd1,qdd2\n";
    let cases = [
        (format!("{header}0,1,2,3,4,5,6\n0,1,NaN,3,4,5,6\n"), "<stdin>:3:5:", "not a finite number"),
        (format!("{header}0,1,2,3,4,5,6\n0,1,2,3,4,inf,6\n"), "<stdin>:3:11:", "not a finite number"),
        (format!("{header}0,1,2,3,4,5,6\n\n0,1,2,x,4,5,6\n"), "<stdin>:4:7:", "`qd1` is `x`, not a number"),
        (format!("{header}0,1,2,3,4,5\n"), "<stdin>:2:12:", "`qdd2` is missing"),
        (format!("{header}0,1,2,3,4,5,6,7\n"), "<stdin>:2:15:", "8 fields"),
        ("t,q1,q2,qd1,qd2,qdd1,qdd3\n".to_string(), "<stdin>:1:22:", "unknown column `qdd3`"),
        ("t,q1,q2,qd1,qd2,qdd1\n".to_string(), "<stdin>:1:1:", "no column `qdd2`"),
        ("{\"q\":[1,2],\"qd\":[0,0],\"qdd\":[0]}\n".to_string(), "<stdin>:1:", "`qdd` has 1 values"),
        ("{\"q\":[1,2],\"qd\":[0,0],\"qdd\":[0,1e999]}\n".to_string(), "<stdin>:1:", "out of range"),
        (
            "{\"q\":[1,2],\"qd\":[0,0],\"qdd\":[0,0]}\n{\"q\":[1,2],\"qd\":[0,0],\"qdd\":[0,0],\"tau\":[1,2]}\n"
                .to_string(),
            "<stdin>:2:",
            "unknown field `tau`",
        ),
    ];
    for (input, place, message) in cases {
        let out = nelab(&["batch", "planar2r"], &input);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{input}: {stderr}");
        assert!(stderr.starts_with(&format!("error: {place}")), "{input}\n{stderr}");
        assert!(stderr.contains(message), "{input}\n{stderr}");
        let written = String::from_utf8_lossy(&out.stdout);
        let good_rows = input
            .lines()
            .skip(1)
            .take_while(|l| l.trim().is_empty() || l.starts_with("0,1,2,3,4,5,6") && l.len() == 13)
            .filter(|l| !l.is_empty())
            .count();
        if input.starts_with('t') {
            assert_eq!(written.lines().count().saturating_sub(1), good_rows, "{input}: {written}");
        }
    }
    let out = nelab(&["batch", "planar2r", "/dev/zero"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not a regular file"));
}

#[test]
fn trajectory_is_at_rest_at_both_ends_and_reaches_the_goal() {
    let rows = stdout(&nelab(
        &["trajectory", "planar2r", "--from", "0,90", "--to", "45,-90", "--deg", "--time", "2", "--steps", "3"],
        "",
    ));
    let lines: Vec<Vec<f64>> = rows.lines().skip(1).map(numbers).collect();
    let d = std::f64::consts::PI / 180.0;
    assert_eq!(lines[0], vec![0.0, 0.0, 90.0 * d, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(lines[2], vec![2.0, 45.0 * d, -90.0 * d, 0.0, 0.0, 0.0, 0.0]);
    // Midway: half the way, the peak speed 15/8 Δq/T, no acceleration.
    assert_eq!(lines[1][0], 1.0);
    assert!((lines[1][1] - 22.5 * d).abs() < 1e-15);
    assert!((lines[1][3] - 15.0 / 8.0 * 45.0 * d / 2.0).abs() < 1e-12);
    assert!(lines[1][5].abs() < 1e-12);
    let json = stdout(&nelab(
        &["trajectory", "planar2r", "--from", "0,0", "--to", "1,1", "--steps", "2", "--format", "json"],
        "",
    ));
    let first: serde_json::Value = serde_json::from_str(json.lines().next().unwrap()).unwrap();
    assert_eq!(first["q"], serde_json::json!([0.0, 0.0]));
    for (args, message) in [
        (vec!["--from", "0", "--to", "1,1"], "--from has 1 value,"),
        (vec!["--from", "0,0", "--to", "1,1", "--time", "0"], "positive"),
        (vec!["--from", "0,0", "--to", "1,1", "--steps", "1"], "--steps 1"),
        (vec!["--from", "0,0", "--to", "1,(1"], "--to"),
    ] {
        let mut all = vec!["trajectory", "planar2r"];
        all.extend(args);
        let out = nelab(&all, "");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains(message), "{stderr}");
    }
}

#[test]
fn trajectories_end_exactly_at_t_and_the_target() {
    // T = 123.456 ended at 123.45599999999999, q(T) some ulps off the target, q̈(T) ≈ 5e-19.
    let rows = stdout(&nelab(
        &["trajectory", "planar2r", "--from", "0.1,-2.9", "--to", "1.3,0.7", "--time", "123.456", "--steps", "1001"],
        "",
    ));
    let last = numbers(rows.lines().last().expect("rows"));
    assert_eq!(last, vec![123.456, 1.3, 0.7, 0.0, 0.0, 0.0, 0.0]);
    // Any ends, any T: q(T) = q₁, q̇(T) = q̈(T) = 0 exactly, and t = T at the last sample.
    let mut rng = common::Rng::new(27);
    for _ in 0..2000 {
        let (from, to) = (vec![rng.uniform(-9.0, 9.0)], vec![rng.uniform(-9.0, 9.0)]);
        let big_t = rng.uniform(1e-3, 1e3);
        let path = Quintic::new(from, to.clone(), big_t).expect("a move");
        let steps = 2 + rng.index(5000);
        let (t, end) = path.samples(steps).last().expect("samples");
        assert_eq!(t, big_t, "{steps} steps");
        assert_eq!((end.q, end.qd, end.qdd), (to, vec![0.0], vec![0.0]));
    }
}

/// Rows of planar2r as `t,q1,q2,qd1,qd2,qdd1,qdd2` values, varied and reproducible.
fn planar_values(rows: usize) -> Vec<[f64; 7]> {
    (0..rows)
        .map(|k| {
            let x = k as f64;
            [x * 1e-3, (0.37 * x).sin(), -(0.11 * x).cos() * 2.0, 3.0 * (0.05 * x).sin(), 1e-7 * x, -x / 7.0, 0.25]
        })
        .collect()
}

const PLANAR_HEADER: &str = "t,q1,q2,qd1,qd2,qdd1,qdd2\n";

/// The rows as `{:?}` prints them, one per line.
fn plain_csv(values: &[[f64; 7]]) -> String {
    let mut text = PLANAR_HEADER.to_string();
    for row in values {
        text += &row.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>().join(",");
        text.push('\n');
    }
    text
}

/// The same rows spelt every way a reader must take: spaces and tabs around fields, CRLF,
/// blank lines, `+` signs and exponents, a no-break space; (line, text) of every line after
/// the header, numbered from 2.
fn messy_lines(values: &[[f64; 7]]) -> Vec<String> {
    let mut lines = Vec::new();
    for (k, row) in values.iter().enumerate() {
        if k % 13 == 5 {
            lines.push(if k % 2 == 0 { String::new() } else { " \t ".to_string() });
        }
        let fields: Vec<String> = row
            .iter()
            .map(|x| match k % 6 {
                1 => format!(" {x:?}\t"),
                2 if *x >= 0.0 => format!("+{x:e}"),
                3 => format!("{x:E}"),
                4 => format!("\u{a0}{x:?}"),
                _ => format!("{x:?}"),
            })
            .collect();
        let end = if k % 5 == 0 { "\r" } else { "" };
        lines.push(format!("{}{end}", fields.join(",")));
    }
    lines
}

fn run_batch(input: &str, jobs: usize) -> (Vec<u8>, Result<usize, nelab::batch::BatchError>) {
    let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
    let mut out = Vec::new();
    let options = BatchOptions { jobs, ..BatchOptions::default() };
    let result = batch(&robot, input.as_bytes(), &mut out, &options, &mut |_| {});
    (out, result)
}

fn row_error(result: Result<usize, nelab::batch::BatchError>) -> nelab::batch::rows::RowError {
    match result {
        Err(nelab::batch::BatchError::Row(e)) => e,
        other => panic!("a row error, not {other:?}"),
    }
}

/// Blocks, pieces and the careful path for unusual spellings give the τ of `tau` itself,
/// bitwise, and the same bytes as the plain spelling, on one core and on two.
#[test]
fn rows_read_the_same_across_blocks_and_spellings() {
    let values = planar_values(60_000);
    let plain = plain_csv(&values);
    let messy = format!("{PLANAR_HEADER}{}\n", messy_lines(&values).join("\n"));
    assert!(messy.len() > 3 * nelab::batch::BLOCK, "the input spans several blocks");
    let (expected, rows) = run_batch(&plain, 1);
    assert_eq!(rows.unwrap(), values.len());
    let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
    let text = String::from_utf8(expected.clone()).unwrap();
    for (line, row) in text.lines().skip(1).zip(&values).step_by(997) {
        let state =
            nelab::dynamics::JointState { q: row[1..3].to_vec(), qd: row[3..5].to_vec(), qdd: row[5..7].to_vec() };
        let tau = nelab::dynamics::tau(&robot, &state);
        let written = numbers(line);
        assert_eq!(written[0].to_bits(), row[0].to_bits());
        assert_eq!(written[1].to_bits(), tau[0].to_bits(), "{line}");
        assert_eq!(written[2].to_bits(), tau[1].to_bits(), "{line}");
    }
    for jobs in [1, 2] {
        let (out, rows) = run_batch(&messy, jobs);
        assert_eq!(rows.unwrap(), values.len());
        assert!(out == expected, "jobs = {jobs}: the messy spelling gives other bytes");
        // Without a final newline, the last row still counts.
        let (out, rows) = run_batch(messy.trim_end_matches('\n'), jobs);
        assert_eq!(rows.unwrap(), values.len());
        assert!(out == expected, "jobs = {jobs}: without the last newline");
    }
}

/// A bad row in the third block is named by its line in the file (blank lines counted) and
/// its column, and every row before it is written; the same for JSON lines and for bytes
/// that are not UTF-8.
#[test]
fn a_bad_row_far_in_is_named_by_its_line_and_column() {
    let values = planar_values(80_000);
    let lines = messy_lines(&values);
    let bad = (60_123..).find(|&k| !lines[k].trim().is_empty()).unwrap();
    let rows_before = lines[..bad].iter().filter(|l| !l.trim().is_empty()).count();
    let (good, _) = run_batch(&plain_csv(&values[..rows_before]), 1);
    let line_of = |k: usize| k + 2;
    let start: usize = PLANAR_HEADER.len() + lines[..bad].iter().map(|l| l.len() + 1).sum::<usize>();
    assert!(start > 2 * nelab::batch::BLOCK, "the bad row is in the third block or later");
    for (field, spoilt, message) in [(3, "x", "`qd1` is `x`, not a number"), (5, "inf", "not a finite number")] {
        let mut spoilt_lines = lines.clone();
        let mut fields: Vec<String> = spoilt_lines[bad].split(',').map(String::from).collect();
        let column = fields[..field].iter().map(|f| f.chars().count() + 1).sum::<usize>() + 1;
        fields[field] = spoilt.to_string();
        spoilt_lines[bad] = fields.join(",");
        let input = format!("{PLANAR_HEADER}{}\n", spoilt_lines.join("\n"));
        for jobs in [1, 2] {
            let (out, result) = run_batch(&input, jobs);
            let e = row_error(result);
            assert_eq!((e.line, e.column), (line_of(bad), column), "jobs = {jobs}: {e}");
            assert!(e.message.contains(message), "{e}");
            assert!(out == good, "jobs = {jobs}: the rows before line {} are written, and no others", line_of(bad));
        }
    }
    // Bytes that are not UTF-8: the column is the byte's.
    let mut input = format!("{PLANAR_HEADER}{}\n", lines.join("\n")).into_bytes();
    input[start + 4] = 0xff;
    let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
    let e = row_error(batch(&robot, input.as_slice(), &mut Vec::new(), &BatchOptions::default(), &mut |_| {}));
    assert_eq!((e.line, e.column, e.message.as_str()), (line_of(bad), 5, "not UTF-8 text"));
    // JSON lines: the first line is a row, and a bad one is named by its line.
    let json: Vec<String> = values
        .iter()
        .enumerate()
        .map(|(k, r)| match k {
            k if k == bad => format!("{{\"t\":{:?},\"q\":[1],\"qd\":[0,0],\"qdd\":[0,0]}}", r[0]),
            _ => format!(
                "{{\"t\":{:?},\"q\":[{:?},{:?}],\"qd\":[{:?},{:?}],\"qdd\":[{:?},{:?}]}}",
                r[0], r[1], r[2], r[3], r[4], r[5], r[6]
            ),
        })
        .collect();
    let input = format!("{}\n", json.join("\n"));
    assert!(input.len() > 3 * nelab::batch::BLOCK);
    for jobs in [1, 2] {
        let (out, result) = run_batch(&input, jobs);
        let e = row_error(result);
        assert_eq!(e.line, bad + 1, "{e}");
        assert!(e.message.contains("`q` has 1 values"), "{e}");
        assert_eq!(out.iter().filter(|&&b| b == b'\n').count(), bad, "jobs = {jobs}");
    }
}

/// A line longer than a block is refused, named by its line, before it fills the memory.
#[test]
fn a_line_longer_than_a_block_is_refused() {
    let mut input = plain_csv(&planar_values(3));
    input.push_str(&"1".repeat(nelab::batch::BLOCK + 10));
    input.push_str("\n0,0,0,0,0,0,0\n");
    let (out, result) = run_batch(&input, 2);
    let e = row_error(result);
    let message: String = e.message.chars().take(80).collect();
    assert_eq!(e.line, 5, "{message}");
    assert!(e.message.contains("longer than"), "{message}");
    assert_eq!(String::from_utf8(out).unwrap().lines().count(), 4, "the header and the three rows before it");
}

mod plain_path {
    use nelab::batch::rows::CsvLayout;
    use nelab::dynamics::JointState;
    use proptest::prelude::*;

    /// A field: a number in one of Rust's spellings with blanks around it, or a token a
    /// reader must think twice about.
    fn field() -> impl Strategy<Value = (String, bool)> {
        let number = (any::<f64>().prop_filter("finite", |x| x.is_finite()), 0..4usize, "[ \t\r]{0,2}", "[ \t\r]{0,2}")
            .prop_map(|(x, style, before, after)| {
                let x = if style == 3 { (x * 1e-300).abs() } else { x };
                let text = match style {
                    0 => format!("{x:?}"),
                    1 => format!("{x:e}"),
                    2 => format!("{x}"),
                    _ => format!("+{x:E}"),
                };
                (format!("{before}{text}{after}"), true)
            });
        let odd = prop::sample::select(vec![
            "",
            " ",
            "x",
            "1e",
            "1e+",
            ".",
            "+",
            "-",
            "+-1",
            "1.2.3",
            "inf",
            "-inf",
            "NaN",
            "infinity",
            "1e999",
            "0x10",
            "1_0",
            "\u{a0}1",
            "1\u{2003}",
            "١",
            "1 2",
            ".5",
            "5.",
            "-0",
            "+.5e-3",
            "00012",
        ])
        .prop_map(|s| (s.to_string(), false));
        prop_oneof![4 => number, 1 => odd]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

        /// The plain path reads a line only as the careful one does, bitwise, and always
        /// reads plain numbers.
        #[test]
        fn plain_rows_read_as_the_careful_path_reads_them(
            fields in prop::collection::vec(field(), 6..=8),
            end in prop::sample::select(vec!["", "\n", "\r\n", "\n0,1,2\n"]),
        ) {
            let layout = CsvLayout::new("t,q1,q2,qd1,qd2,qdd1,qdd2", 1, 2).unwrap();
            let line: String = fields.iter().map(|(f, _)| f.as_str()).collect::<Vec<_>>().join(",");
            let text = format!("{line}{end}");
            let careful = layout.row(line.trim_end_matches(['\n', '\r']), 7);
            let mut state = JointState::zeros(2);
            let plain = layout.read_plain(text.as_bytes(), &mut state);
            if fields.len() == 7 && fields.iter().all(|(_, number)| *number) {
                prop_assert!(plain.is_some(), "{text:?}");
            }
            if let Some((t, used)) = plain {
                let row = careful.expect("the careful path reads it too");
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                prop_assert_eq!(t.map(f64::to_bits), row.t.map(f64::to_bits));
                prop_assert_eq!(bits(&state.q), bits(&row.state.q));
                prop_assert_eq!(bits(&state.qd), bits(&row.state.qd));
                prop_assert_eq!(bits(&state.qdd), bits(&row.state.qdd));
                let line_end = line.len() + usize::from(end.starts_with('\n')) + if end.starts_with("\r\n") { 2 } else { 0 };
                prop_assert_eq!(used, line_end, "{:?}", text);
            }
        }
    }
}
