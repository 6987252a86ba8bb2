//! Trajectories and batches: τ of every row is the trace's bitwise, the power the joints put
//! in equals dE/dt along the move (energies from the independent kinematics), and bad rows
//! stop the batch with their line and column.

mod common;

use nelab::batch::{Columns, Options, batch};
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
            let options = Options { columns, jobs, ..Options::default() };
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
    let options = Options { columns: Columns::Tau, ..Options::default() };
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
    assert_eq!(column("n1_z"), trace["links"][0]["n"][2].as_f64().unwrap());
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
