//! One full render of the stepper at 120×40 on a `TestBackend`: puma560, numeric, a backward
//! step (arrows, legend, the widest substitution, the table scrolled). Target (issue 6): ≤ 2 ms.

use criterion::{Criterion, criterion_group, criterion_main};
use nelab::cli::StateArgs;
use nelab::tui::{Action, App, render, update};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut app = App::new(&["puma560".to_string()], &StateArgs::default()).expect("puma560 is bundled");
    for _ in 0..7 {
        update(&mut app, Action::NextLink);
    }
    update(&mut app, Action::Next);
    update(&mut app, Action::Next);
    update(&mut app, Action::Next);
    let mut terminal = Terminal::new(TestBackend::new(120, 40)).expect("a test backend never fails");
    c.bench_function("tui/render/puma560/120x40", |b| {
        b.iter(|| {
            terminal.draw(|frame| render(black_box(&app), frame)).expect("drawing on a test backend never fails");
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
