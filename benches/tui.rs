//! One full render of the stepper at 120×40 on a `TestBackend`. Target (issue 6): ≤ 2 ms each.
//!
//! - puma560, numeric, a backward step (arrows, legend, the widest substitution, the table
//!   scrolled);
//! - planar3r, symbolic, ¹n₁ (the longest closed forms: the step pane wraps a page of them, every
//!   cell of the table is a cut closed form) — the textbook text is laid out once per trace, so
//!   this measures the drawing, not the algebra;
//! - puma560 in each theme, and in the arm-only view (half-block canvas, thick links, big digits);
//! - stanford with the sliders open;
//! - and, for scale, what the `s` key costs once: planar3r's symbolic trace and its layout.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::tui::app::Symbolic;
use nelab::tui::{Action, App, ThemeName, render, update};
use nelab::workbench::{Inputs, Workbench};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::hint::black_box;

fn app(robot: &str, actions: &[Action]) -> App {
    let mut app = App::new(&[robot.to_string()], &Inputs::default()).expect("bundled");
    for a in actions {
        update(&mut app, a.clone());
    }
    app
}

fn bench(c: &mut Criterion) {
    let mut puma = vec![Action::NextLink; 7];
    puma.extend([Action::Next, Action::Next, Action::Next]);
    let puma = app("puma560", &puma);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test backend never fails");
    c.bench_function("tui/render/puma560/120x40", |b| {
        b.iter(|| {
            terminal.draw(|frame| render(black_box(&puma), frame)).expect("drawing on a test backend never fails");
        });
    });

    for theme in ThemeName::ALL {
        let themed = puma.clone().with_theme(theme);
        c.bench_function(&format!("tui/render/puma560-{theme}/120x40"), |b| {
            b.iter(|| {
                terminal
                    .draw(|frame| render(black_box(&themed), frame))
                    .expect("drawing on a test backend never fails");
            });
        });
        let mut arm = themed.clone();
        update(&mut arm, Action::ToggleArmOnly);
        c.bench_function(&format!("tui/render/puma560-arm-only-{theme}/120x40"), |b| {
            b.iter(|| {
                terminal.draw(|frame| render(black_box(&arm), frame)).expect("drawing on a test backend never fails");
            });
        });
    }
    let mut pose = app("stanford", &[Action::Pose, Action::Down, Action::Down]);
    c.bench_function("tui/render/stanford-sliders/120x40", |b| {
        b.iter(|| {
            terminal.draw(|frame| render(black_box(&pose), frame)).expect("drawing on a test backend never fails");
        });
    });
    // One slider step: the recursion, the poses and a full render, as the class sees it.
    c.bench_function("tui/slide-and-render/stanford/120x40", |b| {
        let mut direction = 1;
        b.iter(|| {
            direction = -direction;
            update(&mut pose, Action::Slide { direction, fine: false });
            terminal.draw(|frame| render(black_box(&pose), frame)).expect("drawing on a test backend never fails");
        });
    });

    let planar3r = app("planar3r", &[Action::ToggleMode, Action::Last, Action::Previous]);
    assert!(planar3r.symbolic().is_some(), "planar3r is small enough for symbolic mode");
    c.bench_function("tui/render/planar3r-symbolic/120x40", |b| {
        b.iter(|| {
            terminal.draw(|frame| render(black_box(&planar3r), frame)).expect("drawing on a test backend never fails");
        });
    });

    let bench = Workbench::at(planar3r.model().clone(), planar3r.state().clone());
    c.bench_function("tui/symbolic-trace/planar3r", |b| b.iter(|| Symbolic::new(black_box(&bench))));
}

criterion_group!(benches, bench);
criterion_main!(benches);
