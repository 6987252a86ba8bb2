//! τ(t) figures: `nelab plot` writes an SVG that parses as XML with one polyline per curve
//! (τ, M q̈, V, G for each joint) of exactly the samples asked for, and whose points are the
//! batch's numbers; the stepper's plot view (key `t`) follows its cursor with the recursion.

mod common;

use nelab::batch::profile;
use nelab::dynamics::{JointState, Quintic, tau};
use nelab::tui::{Action, App, render, update};
use nelab::workbench::Inputs;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::process::Command;

fn polylines(svg: &str) -> Vec<(String, Vec<(f64, f64)>)> {
    svg.split("<polyline")
        .skip(1)
        .map(|p| {
            let attr = |name: &str| {
                let start = p.find(&format!("{name}=\"")).map_or(0, |k| k + name.len() + 2);
                p[start..].split('"').next().unwrap_or_default().to_string()
            };
            let points = attr("points")
                .split_whitespace()
                .map(|xy| {
                    let (x, y) = xy.split_once(',').expect("x,y");
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            (attr("stroke"), points)
        })
        .collect()
}

#[test]
fn the_svg_has_one_polyline_per_curve_with_every_sample() {
    let file = std::env::temp_dir().join(format!("nelab-plot-{}.svg", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args([
            "plot",
            "puma560",
            "--from",
            "0,0,0,0,0,0",
            "--to",
            "pi/2,-pi/4,pi/4,0.7,-pi/3,-1",
            "--time",
            "1.5",
            "--steps",
            "73",
            "-o",
        ])
        .arg(&file)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let svg = std::fs::read_to_string(&file).unwrap();
    if common::tool("python3") {
        let parsed = Command::new("python3")
            .args(["-c", "import sys, xml.etree.ElementTree as E; r = E.parse(sys.argv[1]).getroot(); print(r.tag)"])
            .arg(&file)
            .output()
            .unwrap();
        assert!(parsed.status.success(), "not XML: {}", String::from_utf8_lossy(&parsed.stderr));
        assert_eq!(String::from_utf8_lossy(&parsed.stdout).trim(), "{http://www.w3.org/2000/svg}svg");
    }
    let curves: Vec<_> = polylines(&svg).into_iter().filter(|(_, p)| p.len() > 2).collect();
    assert_eq!(curves.len(), 6 * 4, "τ, M q̈, V, G for each of 6 joints");
    for (k, (stroke, points)) in curves.iter().enumerate() {
        assert_eq!(points.len(), 73, "curve {k}");
        let expected = ["#000000", "#1F77B4", "#FF7F0E", "#2CA02C"][k % 4];
        assert_eq!(stroke.to_uppercase(), expected, "curve {k}");
        assert!(points.windows(2).all(|w| w[0].0 <= w[1].0), "curve {k}: t increases");
    }
    // Joint 1's τ starts and ends at rest with nothing to hold (z₀ is vertical): its first and
    // last points sit at the same height, on the line of τ = 0, where G (flat zero) lies.
    let (tau1, g1) = (&curves[0].1, &curves[3].1);
    assert_eq!(tau1[0].1, tau1[72].1);
    assert!(g1.iter().all(|p| p.1 == tau1[0].1));
    for text in ["t (s)", "τ₁ (N·m)", "τ₆ (N·m)", "M q̈"] {
        assert!(svg.contains(text), "{text}");
    }
    std::fs::remove_file(&file).ok();

    let png = file.with_extension("png");
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["plot", "stanford", "--from", "0,0,0.5,0,0,0", "--to", "1,1,1,1,1,1", "-o"])
        .arg(&png)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert_eq!(&std::fs::read(&png).unwrap()[..8], b"\x89PNG\r\n\x1a\n");
    std::fs::remove_file(&png).ok();
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["plot", "planar2r", "--from", "0,0", "--to", "1,1", "-o", "tau.pdf"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains(".svg or .png"));
}

fn screen(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    terminal.draw(|frame| render(app, frame)).unwrap();
    let buffer = terminal.backend().buffer();
    (0..height)
        .map(|y| (0..width).map(|x| buffer[(x, y)].symbol()).collect::<String>().trim_end().to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_plot_view_moves_the_stepper_along_the_trajectory() {
    let args =
        Inputs { q: Some("0.2,-0.4".into()), qd: Some("0,0".into()), qdd: Some("0,0".into()), ..Inputs::default() };
    let mut app = App::new(&["planar2r".to_string()], &args).unwrap();
    // The goal q* from the editor's last two fields.
    update(&mut app, Action::Edit);
    let goal_field = app.fields().len() - 2;
    for _ in 0..goal_field {
        update(&mut app, Action::Down);
    }
    for c in "1.2".chars() {
        update(&mut app, Action::Input(c));
    }
    update(&mut app, Action::Down);
    for c in "0.6".chars() {
        update(&mut app, Action::Input(c));
    }
    update(&mut app, Action::Confirm);
    update(&mut app, Action::Close);
    assert_eq!(app.goal(), Some(&[1.2, 0.6][..]));
    update(&mut app, Action::Plot);
    let view = app.plot().cloned().expect("the plot view opens");
    let path = Quintic::new(vec![0.2, -0.4], vec![1.2, 0.6], 2.0).unwrap();
    assert_eq!(view.samples, profile(app.robot(), &path, 101));
    for _ in 0..30 {
        update(&mut app, Action::PlotCursor(1));
    }
    update(&mut app, Action::PlotJoint(1));
    let t = 30.0 * 2.0 / 100.0;
    let expected: JointState<f64> = path.at(t);
    assert_eq!(app.state(), &expected, "the stepper's state is the trajectory's at t = {t}");
    assert_eq!(app.trace().tau, tau(app.robot(), &expected), "and the recursion ran there");
    assert_eq!(app.trace().tau, view.samples[30].tau);
    let text = screen(&app, 100, 30);
    let title = format!("joint 2 t = {} s:", nelab::tui::format::number(t));
    assert!(text.contains(&title), "{text}");
    let tau2 = format!("τ={}", nelab::tui::format::number(view.samples[30].tau[1]));
    assert!(text.contains(&tau2), "{tau2}\n{text}");
    common::snapshot("plot_view_planar2r_100x30", &text);
    update(&mut app, Action::Plot);
    assert!(app.plot().is_none());
}
