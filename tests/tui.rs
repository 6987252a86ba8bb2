//! The stepper without a terminal: the app driven by actions, screens rendered on ratatui's
//! `TestBackend` (insta snapshots in `snapshots/`), the numbers on screen checked against
//! `nelab trace --format json`, the closed forms of symbolic mode against `nelab::derive`,
//! lessons driving the stepper, and the binary's behaviour without a TTY.

mod common;

use nelab::derive::{tau_newton_euler, textbook};
use nelab::dynamics::{Equation, Phase, Quantity, tau};
use nelab::i18n::Lang;
use nelab::robot::{BUNDLED, resolve};
use nelab::symbolic::Symbol;
use nelab::teach::lesson::{Exercise, Lesson, LessonStep, lessons_in};
use nelab::tui::app::{Field, OpenLesson, Overlay, Scroll};
use nelab::tui::camera::Preset;
use nelab::tui::{Action, App, Mode, format, keys, render, update};
use nelab::workbench::{Inputs, Workbench};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::f64::consts::PI;
use std::process::{Command, Stdio};

/// The stepper in English, whatever the locale of the test run.
fn app(robot: &str) -> App {
    App::new(&[robot.to_string()], &Inputs::default()).expect("bundled robots load").with_lang(Lang::En)
}

/// Takes the stepper to step `k` the way a person does: the first step, then → k times.
fn go(app: &mut App, k: usize) {
    update(app, Action::First);
    for _ in 0..k {
        update(app, Action::Next);
    }
}

fn act(app: &mut App, actions: &[Action]) {
    for a in actions {
        update(app, a.clone());
    }
}

fn times(action: Action, k: usize) -> Vec<Action> {
    vec![action; k]
}

fn typed(text: &str) -> Vec<Action> {
    text.chars().map(Action::Input).collect()
}

/// The screen as text, one line per row, trailing blanks removed.
fn screen(app: &App, width: u16, height: u16) -> String {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test backend never fails");
    terminal.draw(|frame| render(app, frame)).expect("drawing on a test backend never fails");
    let buffer = terminal.backend().buffer();
    (0..height)
        .map(|y| (0..width).map(|x| buffer[(x, y)].symbol()).collect::<String>().trim_end().to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

/// A screen as a named snapshot, through the one snapshot helper (`snapshots/tui__NAME.snap`).
fn snapshot(name: &str, app: &App, width: u16, height: u16) {
    common::snapshot(&format!("tui__{name}"), &screen(app, width, height));
}

/// τ by the recursion's fast path for `planar2r` with these flags.
fn tau_for(args: &Inputs) -> Vec<f64> {
    let bench = Workbench::new(resolve("planar2r").expect("bundled"), args).expect("valid flags");
    tau(bench.robot(), bench.state())
}

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12 * (1.0 + y.abs()))
}

// ---- stepping -------------------------------------------------------------------------------

#[test]
fn next_walks_the_steps_in_the_order_of_the_notes() {
    let mut a = app("planar2r");
    let first = a.step().expect("a first step");
    assert_eq!((first.phase, first.quantity, first.equation.label()), (Phase::Init, Quantity::Omega, "§4.4".into()));
    // 5 initial values, then ω ω̇ v̇ v̇c of link 1: the tenth step is ²ω₂ by (11).
    act(&mut a, &times(Action::Next, 9));
    let s = a.step().expect("step 10");
    assert_eq!((a.cursor(), s.phase, s.link, s.quantity), (9, Phase::Forward, 2, Quantity::Omega));
    assert_eq!(s.equation, Equation::Notes(nelab::dynamics::Law::OmegaRevolute));
    act(&mut a, &[Action::Previous]);
    assert_eq!(a.step().map(|s| (s.link, s.quantity)), Some((1, Quantity::VcDot)));
}

#[test]
fn page_keys_move_a_whole_iteration() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::NextLink]);
    assert_eq!(a.step().map(|s| (s.phase, s.link, s.quantity)), Some((Phase::Forward, 1, Quantity::Omega)));
    act(&mut a, &[Action::NextLink, Action::NextLink]);
    assert_eq!(a.step().map(|s| (s.phase, s.link, s.quantity)), Some((Phase::Backward, 2, Quantity::F)));
    act(&mut a, &[Action::Next, Action::Next, Action::PreviousLink]);
    assert_eq!(a.step().map(|s| (s.phase, s.link, s.quantity)), Some((Phase::Backward, 2, Quantity::F)));
    act(&mut a, &[Action::PreviousLink]);
    assert_eq!(a.step().map(|s| (s.phase, s.link, s.quantity)), Some((Phase::Forward, 2, Quantity::Omega)));
    act(&mut a, &[Action::First, Action::PreviousLink]);
    assert_eq!(a.cursor(), 0);
}

#[test]
fn end_is_the_last_torque_and_stepping_stops_there() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Last]);
    let s = a.step().expect("a last step");
    assert_eq!(
        (s.phase, s.link, s.quantity, s.equation),
        (Phase::Backward, 1, Quantity::Tau, Equation::Notes(nelab::dynamics::Law::TauRevolute))
    );
    let last = a.cursor();
    act(&mut a, &[Action::Next, Action::NextLink]);
    assert_eq!(a.cursor(), last);
    assert_eq!(last + 1, a.trace().steps.len());
    act(&mut a, &[Action::First, Action::Previous]);
    assert_eq!(a.cursor(), 0);
}

// ---- editing --------------------------------------------------------------------------------

#[test]
fn edit_refuses_a_broken_expression_in_place_and_accepts_pi_over_4() {
    let mut a = app("planar2r");
    let (q_before, tau_before) = (a.state().q.clone(), a.trace().tau.clone());
    act(&mut a, &[Action::Edit]);
    act(&mut a, &typed("pi/"));
    act(&mut a, &[Action::Confirm]);
    let Overlay::Editor(editor) = a.overlay() else { panic!("the editor stays open") };
    let why = editor.error.clone().expect("`pi/` is refused with a reason");
    assert!(why.contains("pi/") && why.contains('^'), "the reason shows the input and a caret: {why}");
    assert_eq!((&a.state().q, &a.trace().tau), (&q_before, &tau_before), "nothing changed");
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("refused"), "the reason is on screen:\n{shown}");

    act(&mut a, &[Action::ClearInput]);
    act(&mut a, &typed("pi/4"));
    act(&mut a, &[Action::Confirm]);
    let Overlay::Editor(editor) = a.overlay() else { panic!("the editor stays open") };
    assert_eq!(editor.error, None);
    assert!((a.state().q[0] - PI / 4.0).abs() < 1e-15);
    let expected = tau_for(&Inputs { q: Some("pi/4,pi/4".into()), ..Inputs::default() });
    assert!(close(&a.trace().tau, &expected), "τ recomputed: {:?} vs {expected:?}", a.trace().tau);
    assert_ne!(a.trace().tau, tau_before);
}

#[test]
fn edit_moves_between_fields_and_refuses_an_unphysical_parameter() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Edit]);
    let fields = a.fields();
    let m2 = fields
        .iter()
        .position(|f| matches!(f, Field::Parameter(p) if a.model().parameters[*p].name == "m2"))
        .expect("planar2r has m2");
    act(&mut a, &times(Action::Down, m2));
    act(&mut a, &typed("-1"));
    act(&mut a, &[Action::Down]);
    let Overlay::Editor(editor) = a.overlay() else { panic!("the editor stays open") };
    assert_eq!(editor.selected, m2, "a refused input keeps the field");
    assert!(editor.error.as_deref().is_some_and(|e| e.contains("link 2") && e.contains("mass")), "{editor:?}");
    act(&mut a, &[Action::ClearInput]);
    act(&mut a, &typed("2*m1"));
    act(&mut a, &[Action::Confirm, Action::Close]);
    assert_eq!(a.overlay(), &Overlay::None);
    let expected = tau_for(&Inputs { set: vec!["m2=4".into()], ..Inputs::default() });
    assert!(close(&a.trace().tau, &expected), "{:?} vs {expected:?}", a.trace().tau);
}

#[test]
fn an_empty_input_changes_nothing() {
    let mut a = app("planar2r");
    let before = a.trace().tau.clone();
    act(&mut a, &[Action::Edit, Action::Confirm, Action::Down, Action::Up]);
    assert_eq!(a.trace().tau, before);
}

// ---- toggles --------------------------------------------------------------------------------

#[test]
fn gravity_off_gives_the_torques_with_zero_gravity() {
    let mut a = app("planar2r");
    let with = a.trace().tau.clone();
    act(&mut a, &[Action::ToggleGravity]);
    assert!(!a.gravity_on());
    let expected = tau_for(&Inputs { gravity: Some("0,0,0".into()), ..Inputs::default() });
    assert!(close(&a.trace().tau, &expected), "{:?} vs {expected:?}", a.trace().tau);
    assert_eq!(a.trace().steps[2].value, nelab::dynamics::Value::Vector(nalgebra::Vector3::zeros()), "v̇₀ = 0");
    act(&mut a, &[Action::ToggleGravity]);
    assert!(close(&a.trace().tau, &with));
}

/// The index of the step computing `quantity` in iteration `link` (not the initialization).
fn step_of(a: &App, quantity: Quantity, link: usize) -> usize {
    a.trace()
        .steps
        .iter()
        .position(|s| s.quantity == quantity && s.link == link && s.phase != Phase::Init)
        .expect("a step")
}

#[test]
fn symbolic_mode_shows_the_closed_forms_as_on_the_board() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::ToggleMode]);
    assert_eq!(a.mode(), Mode::Symbolic);
    let k = step_of(&a, Quantity::Omega, 2);
    go(&mut a, k);
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("²ω₂ = [0, 0, θ̇₁ + θ̇₂]"), "{shown}");
    assert!(shown.contains("from  ²R₁([0, 0, θ̇₁] + θ̇₂·[0, 0, 1])"), "what was put in:\n{shown}");
    assert!(row(&shown, "ω").contains("[0, 0, θ̇₁]"), "the table holds closed forms:\n{shown}");
    act(&mut a, &[Action::Next]);
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("²ω̇₂ = [0, 0, θ̈₁ + θ̈₂]"), "{shown}");
    assert!(shown.contains("gravity on [0, −g, 0]"), "gravity as the file writes it:\n{shown}");

    // τ₂ is the derived closed form, in textbook layout, whole (the pane is wide enough here).
    let model = resolve("planar2r").expect("bundled");
    let tau2 = &tau_newton_euler(&model)[1];
    let text = textbook(tau2).unicode(&model.joint_kinds());
    let k = step_of(&a, Quantity::Tau, 2);
    go(&mut a, k);
    let shown = screen(&a, 200, 40);
    assert!(shown.contains(&format!("τ₂ = {text}")), "τ₂ = {text}\n{shown}");
    assert_eq!(a.symbolic().as_ref().map(|s| &s.trace.tau[1]), Some(tau2), "the trace is the derived τ");

    act(&mut a, &[Action::ToggleMode]);
    assert_eq!(a.mode(), Mode::Numeric);
    let k = step_of(&a, Quantity::Omega, 2);
    go(&mut a, k);
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("= [0, 0, 0.2]") && !shown.contains("θ̇₁ + θ̇₂"), "numbers again:\n{shown}");
}

#[test]
fn a_long_closed_form_wraps_and_scrolls_in_the_step_pane() {
    let mut a = app("planar3r");
    act(&mut a, &[Action::ToggleMode, Action::Last]);
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("τ₁ = m₃ l₂ lc₃ c₃ (2θ̈₁ + 2θ̈₂ + θ̈₃)"), "{shown}");
    assert!(shown.contains("     + m₃ lc₃ g c₁₂₃"), "continuation lines start with an operator:\n{shown}");
    assert!(shown.contains("more (↓ or wheel)"), "the rest is below:\n{shown}");
    act(&mut a, &[Action::Scroll(Scroll::Step, 30)]);
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("]ᵀ·[0, 0, 1]") && shown.contains("↑ more"), "scrolled to the end, a full page:\n{shown}");
}

#[test]
fn symbolic_mode_refuses_an_arm_of_more_than_three_links() {
    for robot in ["puma560", "scara"] {
        let mut a = app(robot);
        act(&mut a, &[Action::ToggleMode]);
        assert_eq!(a.mode(), Mode::Numeric, "{robot} stays numeric");
        assert!(a.symbolic().is_none());
        let notice = a.notice().expect("a notice");
        assert!(notice.contains("symbolic mode is for arms of up to 3 links"), "{notice}");
        assert!(notice.contains(&format!("nelab derive {robot} --form trace")), "{notice}");
        assert!(screen(&a, 200, 40).contains("symbolic mode is for arms of up to 3 links"));
    }
}

#[test]
fn the_symbolic_trace_is_computed_once_per_robot_and_gravity() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::ToggleMode]);
    let computed = |a: &App| a.symbolic_runs();
    let first = computed(&a);
    assert_eq!(first, 1, "computed on the toggle");
    // Stepping, a new state, a new parameter value, a trip to numbers and back: the same trace.
    act(&mut a, &[Action::Next, Action::Edit]);
    act(&mut a, &typed("pi/3"));
    act(&mut a, &[Action::Confirm, Action::Close, Action::ToggleMode, Action::ToggleMode]);
    let m2 = a.fields().iter().position(|f| matches!(f, Field::Parameter(p) if a.model().parameters[*p].name == "m2"));
    act(&mut a, &[Action::Edit]);
    act(&mut a, &times(Action::Down, m2.expect("planar2r has m2")));
    act(&mut a, &typed("3"));
    act(&mut a, &[Action::Confirm, Action::Close]);
    assert!((a.state().q[0] - PI / 3.0).abs() < 1e-15 && a.model().parameter("m2") == Some(3.0));
    assert_eq!(computed(&a), first, "not computed again");
    // Gravity off: computed again, and g is gone from every torque.
    act(&mut a, &[Action::ToggleGravity]);
    assert_eq!(computed(&a), first + 1);
    let g = Symbol::param("g");
    let tau = &a.symbolic().as_ref().expect("still symbolic").trace.tau;
    assert!(tau.iter().all(|t| !t.contains(&g)), "{tau:?}");
    assert!(screen(&a, 120, 40).contains("gravity OFF"));
    // Another robot: computed for it; one of six links: back to numbers, with the reason.
    act(&mut a, &[Action::Picker, Action::First]);
    let index = |a: &App, id: &str| a.entries().iter().position(|e| e.source == id).expect("listed");
    let k = index(&a, "planar3r");
    act(&mut a, &times(Action::Down, k));
    act(&mut a, &[Action::Confirm]);
    assert_eq!((a.mode(), a.symbolic().as_ref().map(|s| s.trace.tau.len())), (Mode::Symbolic, Some(3)));
    act(&mut a, &[Action::Picker, Action::First]);
    let k = index(&a, "puma560");
    act(&mut a, &times(Action::Down, k));
    act(&mut a, &[Action::Confirm]);
    assert_eq!((a.mode(), a.symbolic().is_none()), (Mode::Numeric, true));
    assert!(a.notice().is_some_and(|n| n.contains("puma560 loaded") && n.contains("up to 3 links")));
}

#[test]
fn the_picker_loads_another_robot() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Last, Action::Picker]);
    let puma = a.entries().iter().position(|e| e.source == "puma560").expect("puma560 is listed");
    assert_eq!(a.entries().len(), BUNDLED.len());
    act(&mut a, &[Action::First]);
    act(&mut a, &times(Action::Down, puma));
    act(&mut a, &[Action::Confirm]);
    assert_eq!((a.model().id.as_str(), a.dof(), a.cursor(), a.overlay()), ("puma560", 6, 0, &Overlay::None));
    assert_eq!(a.trace().steps.len(), 5 + 4 * 6 + 5 * 6, "5 initial values, 4 forward and 5 backward per link");
}

#[test]
fn a_file_named_on_the_command_line_joins_the_picker() {
    let path = format!("{}/robots/planar2r.toml", env!("CARGO_MANIFEST_DIR"));
    let a = App::new(std::slice::from_ref(&path), &Inputs::default()).expect("the file loads");
    assert_eq!(a.entries().len(), BUNDLED.len() + 1);
    assert_eq!(a.entries()[a.current()].source, path);
}

#[test]
fn view_turns_and_snaps_to_presets() {
    let mut a = app("puma560");
    assert_eq!(a.view(), Preset::Oblique.view());
    act(&mut a, &[Action::ToggleViewMode, Action::Turn { azimuth: 15.0, elevation: 100.0 }]);
    assert_eq!((a.view().azimuth, a.view().elevation), (-45.0, 90.0));
    act(&mut a, &[Action::Preset(Preset::XZ)]);
    assert_eq!(a.view().preset(), Some(Preset::XZ));
    assert_eq!(app("planar2r").view().preset(), Some(Preset::XY), "a planar arm is seen from above its plane");
}

#[test]
fn quit_help_and_scroll() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Help]);
    assert_eq!(a.overlay(), &Overlay::Help);
    act(&mut a, &[Action::Scroll(Scroll::Overlay, 3), Action::Close]);
    assert_eq!(a.overlay(), &Overlay::None);
    act(&mut a, &[Action::Scroll(Scroll::Step, -5), Action::Scroll(Scroll::Table, 2)]);
    assert_eq!((a.scroll_step(), a.scroll_table()), (0, 2));
    act(&mut a, &[Action::Quit]);
    assert!(!a.running());
}

#[test]
fn keys_map_to_actions() {
    use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    let key = |code| KeyEvent::new(code, KeyModifiers::NONE);
    let mut a = app("planar2r");
    for (code, action) in [
        (KeyCode::Right, Action::Next),
        (KeyCode::Char('l'), Action::Next),
        (KeyCode::Left, Action::Previous),
        (KeyCode::Char('h'), Action::Previous),
        (KeyCode::PageDown, Action::NextLink),
        (KeyCode::PageUp, Action::PreviousLink),
        (KeyCode::Home, Action::First),
        (KeyCode::End, Action::Last),
        (KeyCode::Char('?'), Action::Help),
        (KeyCode::Char('r'), Action::Picker),
        (KeyCode::Char('e'), Action::Edit),
        (KeyCode::Char('s'), Action::ToggleMode),
        (KeyCode::Char('L'), Action::Lessons),
        (KeyCode::Char('g'), Action::ToggleGravity),
        (KeyCode::Char('v'), Action::ToggleViewMode),
        (KeyCode::Char('1'), Action::Preset(Preset::XY)),
        (KeyCode::Char('q'), Action::Quit),
        (KeyCode::Esc, Action::Close),
    ] {
        assert_eq!(keys::key_action(&a, &key(code)), Some(action), "{code:?}");
    }
    let ctrl_c = KeyEvent::new(KeyCode::Char('c'), KeyModifiers::CONTROL);
    assert_eq!(keys::key_action(&a, &ctrl_c), Some(Action::Quit));
    update(&mut a, Action::Edit);
    assert_eq!(keys::key_action(&a, &key(KeyCode::Char('q'))), Some(Action::Input('q')), "q is typed in the editor");
    assert_eq!(keys::key_action(&a, &ctrl_c), Some(Action::Quit), "Ctrl-C quits from anywhere");
    update(&mut a, Action::Close);
    update(&mut a, Action::ToggleViewMode);
    assert_eq!(keys::key_action(&a, &key(KeyCode::Right)), Some(Action::Turn { azimuth: 15.0, elevation: 0.0 }));
    assert_eq!(keys::key_action(&a, &key(KeyCode::Esc)), Some(Action::ToggleViewMode));
}

// ---- rendering ------------------------------------------------------------------------------

#[test]
fn every_robot_renders_at_every_size_without_panicking() {
    let sizes =
        [(0, 0), (1, 1), (20, 5), (59, 15), (60, 16), (61, 40), (89, 24), (90, 16), (100, 30), (120, 40), (240, 70)];
    for (id, _) in BUNDLED {
        let mut a = app(id);
        let last = a.trace().steps.len() - 1;
        for cursor in [0, last / 2, last] {
            go(&mut a, cursor);
            for (w, h) in sizes {
                let _ = screen(&a, w, h);
            }
        }
    }
    let mut a = app("puma560");
    for overlay in [Action::Help, Action::Picker, Action::Edit] {
        act(&mut a, &[overlay, Action::Confirm]);
        for (w, h) in sizes {
            let _ = screen(&a, w, h);
        }
        act(&mut a, &[Action::Close]);
    }
    act(&mut a, &[Action::ToggleMode, Action::ToggleGravity, Action::Preset(Preset::YZ)]);
    for (w, h) in sizes {
        let _ = screen(&a, w, h);
    }
    // Symbolic mode and a lesson, on every arm small enough, at every size.
    for (id, _) in BUNDLED {
        let a = app(id);
        let mut a = a.with_lessons(vec![lesson()]);
        act(&mut a, &[Action::ToggleMode, Action::Last, Action::Lessons, Action::Confirm, Action::LessonNext]);
        act(
            &mut a,
            &[Action::Lessons, Action::Lessons, Action::Down, Action::Confirm, Action::Scroll(Scroll::Lesson, 3)],
        );
        for (w, h) in sizes {
            let _ = screen(&a, w, h);
        }
    }
}

#[test]
fn a_small_terminal_says_how_big_it_must_be() {
    let a = app("planar2r");
    assert!(screen(&a, 59, 20).contains("at least 60×16, this one is 59×20"));
    assert!(screen(&a, 60, 16).contains("Quantities"));
    assert_eq!(screen(&a, 0, 0), "");
}

#[test]
fn snapshot_first_step() {
    snapshot("first_step", &app("planar2r"), 100, 30);
}

#[test]
fn snapshot_forward_step_of_link_2() {
    let mut a = app("planar2r");
    act(&mut a, &times(Action::Next, 9));
    snapshot("forward_link_2", &a, 100, 30);
}

#[test]
fn snapshot_backward_step_with_f_and_n() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::NextLink, Action::NextLink, Action::NextLink]);
    act(&mut a, &times(Action::Next, 3));
    assert_eq!(a.step().map(|s| (s.link, s.quantity)), Some((2, Quantity::n)));
    snapshot("backward_f_n", &a, 120, 40);
}

#[test]
fn snapshot_craig_backward_step() {
    let mut a = app("planar2r-mdh");
    act(&mut a, &[Action::Last, Action::Previous]);
    snapshot("craig_moment_balance", &a, 120, 40);
}

#[test]
fn snapshot_symbolic_mode() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::ToggleMode, Action::Last]);
    snapshot("symbolic_mode", &a, 100, 30);
}

#[test]
fn snapshot_lesson_pane() {
    let a = app("planar2r");
    let mut a = a.with_lessons(vec![lesson()]);
    act(&mut a, &[Action::Lessons, Action::Confirm]);
    snapshot("lesson_pane", &a, 100, 30);
}

#[test]
fn snapshot_lesson_list() {
    let a = app("planar2r");
    let mut other = lesson();
    (other.id, other.section, other.title) = ("backward".into(), "4.2".into(), "Backward iterations".into());
    let mut a = a.with_lessons(vec![lesson(), other]);
    act(&mut a, &[Action::Lessons, Action::Down]);
    snapshot("lesson_list", &a, 100, 30);
}

#[test]
fn snapshot_help_overlay() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Help]);
    snapshot("help", &a, 100, 30);
}

#[test]
fn snapshot_editor_refusal() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Edit]);
    act(&mut a, &typed("pi/"));
    act(&mut a, &[Action::Confirm]);
    snapshot("editor_refused", &a, 120, 40);
}

#[test]
fn snapshot_tiny_terminal() {
    snapshot("tiny", &app("planar2r"), 20, 5);
}

// ---- the numbers on screen are the trace's --------------------------------------------------

fn trace_json(robot: &str) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["trace", robot, "--format", "json"])
        .output()
        .expect("the binary runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("trace --format json is JSON")
}

fn numbers(v: &serde_json::Value) -> Vec<f64> {
    match v {
        serde_json::Value::Array(xs) => xs.iter().filter_map(serde_json::Value::as_f64).collect(),
        other => other.as_f64().into_iter().collect(),
    }
}

fn json_vector(v: &serde_json::Value) -> String {
    let xs = numbers(v);
    format::vector(&nalgebra::Vector3::new(xs[0], xs[1], xs[2]), &format::Notation::default())
}

/// The table row of `symbol` (`ω`, `τ`) on the screen.
fn row<'s>(screen: &'s str, symbol: &str) -> &'s str {
    screen
        .lines()
        .skip_while(|l| !l.contains("Quantities"))
        .find(|l| l.trim_start_matches('│').starts_with(&format!("{symbol} ")))
        .unwrap_or_else(|| panic!("no row {symbol} in\n{screen}"))
}

#[test]
fn the_table_shows_the_numbers_of_trace_json() {
    for robot in ["planar2r", "planar2r-mdh", "planar3r"] {
        let json = trace_json(robot);
        let mut a = app(robot);
        act(&mut a, &[Action::Last]);
        let shown = screen(&a, 160, 40);
        let links = json["links"].as_array().expect("links");
        for link in links {
            let i = link["i"].as_u64().expect("i");
            let omega = json_vector(&link["w"]);
            assert!(row(&shown, "ω").contains(&omega), "{robot}: ω{i} = {omega} on screen");
            let tau = format::number(numbers(&link["tau"])[0]);
            assert!(row(&shown, "τ").contains(&tau), "{robot}: τ{i} = {tau} on screen");
            for (symbol, key) in [("F", "F"), ("N", "N"), ("f", "f"), ("n", "n")] {
                let v = json_vector(&link[key]);
                assert!(row(&shown, symbol).contains(&v), "{robot}: {symbol}{i} = {v} on screen");
            }
        }
    }
}

#[test]
fn each_step_shows_its_json_value_as_its_result() {
    let json = trace_json("planar2r");
    let steps = json["steps"].as_array().expect("steps");
    let mut a = app("planar2r");
    for (k, step) in steps.iter().enumerate() {
        let shown = screen(&a, 120, 40);
        let value = match &step["value"] {
            v @ serde_json::Value::Array(_) => json_vector(v),
            v => format::number(v.as_f64().expect("a number")),
        };
        let label = step["equation"].as_str().expect("an equation label");
        assert!(shown.contains(&format!("= {value}")), "step {k}: result {value}\n{shown}");
        assert!(shown.contains(label), "step {k}: equation {label}");
        update(&mut a, Action::Next);
    }
}

// ---- without a terminal ---------------------------------------------------------------------

#[test]
fn without_a_terminal_it_says_so_and_exits_2() {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .arg("puma560")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .output()
        .expect("the binary runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("needs a terminal") && stderr.contains("nelab trace puma560"), "{stderr}");
    assert!(out.stdout.is_empty(), "nothing drawn on a pipe");
}

#[test]
fn a_bad_robot_or_flag_is_an_error_before_any_drawing() {
    for args in [&["nosuchrobot"][..], &["planar2r", "--q", "1,2,3"]] {
        let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(args).stdin(Stdio::null()).output().expect("runs");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.starts_with("error:"), "{args:?}: {stderr}");
    }
}

#[test]
fn the_wheel_scrolls_the_pane_under_the_pointer() {
    use ratatui::crossterm::event::{Event, KeyModifiers, MouseEvent, MouseEventKind};
    use ratatui::layout::Rect;
    let wheel = |kind, column, row| Event::Mouse(MouseEvent { kind, column, row, modifiers: KeyModifiers::NONE });
    let area = Rect::new(0, 0, 120, 40);
    let mut a = app("planar2r");
    let r = nelab::tui::render::regions(&a, area).expect("120×40 is large enough");
    let (table, step) = (r.table.expect("no lesson is open"), r.right);
    assert_eq!(
        keys::action(&a, &wheel(MouseEventKind::ScrollDown, table.x + 5, table.y + 3), area),
        Some(Action::Scroll(Scroll::Table, 1))
    );
    assert_eq!(
        keys::action(&a, &wheel(MouseEventKind::ScrollUp, step.x + 5, step.y + 3), area),
        Some(Action::Scroll(Scroll::Step, -1))
    );
    update(&mut a, Action::Help);
    assert_eq!(
        keys::action(&a, &wheel(MouseEventKind::ScrollDown, 0, 0), area),
        Some(Action::Scroll(Scroll::Overlay, 1))
    );
}

// ---- lessons --------------------------------------------------------------------------------

fn lesson_step(phase: &str, link: usize, quantity: &str, text: &str) -> LessonStep {
    LessonStep {
        phase: toml::Value::String(phase.into()).try_into().expect("a phase"),
        link,
        quantity: toml::Value::String(quantity.into()).try_into().expect("a quantity"),
        text: text.into(),
        robot: None,
        q: None,
        qd: None,
        qdd: None,
    }
}

/// A lesson of three steps: planar2r in a state of its own, then planar3r, then back.
fn lesson() -> Lesson {
    let mut first = lesson_step(
        "forward",
        2,
        "omega",
        "The angular velocities add up: ²ω₂ is ¹ω₁ turned into {2} plus θ̇₂ about z.",
    );
    first.q = Some(vec![toml::Value::Float(0.5), toml::Value::String("pi/4".into())]);
    let mut second = lesson_step("backward", 1, "tau", "With a third link, τ₁ carries all three.");
    second.robot = Some("planar3r".into());
    second.qd = Some(vec![toml::Value::Integer(1), toml::Value::Integer(0), toml::Value::String("-1/2".into())]);
    let third = lesson_step("init", 0, "v_dot", "Gravity enters as an upward acceleration of the base.");
    Lesson {
        id: "forward".into(),
        lang: "en".into(),
        title: "Forward iterations".into(),
        section: "4.1".into(),
        equations: vec![11, 12, 13],
        robot: "planar2r".into(),
        order: 1,
        steps: vec![first, second, third],
        exercises: vec![Exercise {
            id: "w2".into(),
            prompt: "Write ²ω₂ for the planar 2R arm.".into(),
            robot: None,
            quantity: "w2".into(),
            answer: "[0, 0, qd1 + qd2]".into(),
        }],
        body: "# Outward\n\nThe forward iterations go from the base to the hand.\nEach link adds its joint's rate.\n\n- ω: (11)\n- ω̇: (12)\n".into(),
        file: "test".into(),
    }
}

fn at(a: &App) -> (Phase, usize, Quantity) {
    let s = a.step().expect("a step");
    (s.phase, s.link, s.quantity)
}

#[test]
fn a_lesson_takes_the_stepper_to_its_steps() {
    use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    let a = app("planar3r");
    let mut a = a.with_lessons(vec![lesson()]);
    act(&mut a, &[Action::Lessons]);
    assert_eq!(a.overlay(), &Overlay::Lessons { selected: 0 });
    assert!(screen(&a, 100, 30).contains("forward §4.1 Forward iterations (planar2r → planar3r · 3 steps)"));
    act(&mut a, &[Action::Confirm]);
    assert_eq!(a.overlay(), &Overlay::None);
    assert_eq!(a.lesson(), Some(OpenLesson { index: 0, step: 0, scroll: 0 }));
    assert_eq!((a.model().id.as_str(), at(&a)), ("planar2r", (Phase::Forward, 2, Quantity::Omega)));
    assert_eq!(a.state().q, vec![0.5, PI / 4.0], "the lesson's q, read like the editor reads it");
    assert_eq!(
        a.state().qd,
        resolve("planar2r").expect("bundled").default_state().qd,
        "the file's q̇ where none is given"
    );
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("Lesson §4.1 · Forward iterations"), "{shown}");
    assert!(shown.contains("Step 1/3 · ²ω₂ (forward, i = 2)"), "{shown}");
    assert!(shown.contains("The angular velocities add up"), "{shown}");

    act(&mut a, &[Action::LessonNext]);
    assert_eq!((a.model().id.as_str(), at(&a)), ("planar3r", (Phase::Backward, 1, Quantity::Tau)), "another robot");
    assert_eq!(a.state().qd, vec![1.0, 0.0, -0.5], "and another state");
    assert_eq!(a.lesson().map(|l| l.step), Some(1));
    act(&mut a, &[Action::LessonNext]);
    assert_eq!((a.model().id.as_str(), at(&a)), ("planar2r", (Phase::Init, 0, Quantity::VDot)));
    act(&mut a, &[Action::LessonNext]);
    assert_eq!(a.lesson().map(|l| l.step), Some(2), "the last step stays");
    assert!(a.notice().is_some_and(|n| n.contains("last step")));
    act(&mut a, &[Action::LessonPrevious, Action::LessonPrevious]);
    assert_eq!(
        (a.model().id.as_str(), at(&a), a.state().q.clone()),
        ("planar2r", (Phase::Forward, 2, Quantity::Omega), vec![0.5, PI / 4.0])
    );

    // The normal keys keep working; the pane says when the stepper has left the lesson's step.
    act(&mut a, &[Action::Next]);
    assert_eq!(at(&a), (Phase::Forward, 2, Quantity::OmegaDot));
    assert!(screen(&a, 120, 40).contains("the stepper has moved off this step"));
    act(&mut a, &[Action::LessonPrevious]);
    assert_eq!(at(&a), (Phase::Forward, 2, Quantity::OmegaDot), "p on the first step stays");

    // Esc closes the lesson (and only then quits); the stepper stays where it is.
    let key = |code| KeyEvent::new(code, KeyModifiers::NONE);
    for (code, action) in [
        (KeyCode::Char('n'), Action::LessonNext),
        (KeyCode::Char(']'), Action::LessonNext),
        (KeyCode::Char('p'), Action::LessonPrevious),
        (KeyCode::Char('['), Action::LessonPrevious),
        (KeyCode::Char('J'), Action::Scroll(Scroll::Lesson, 1)),
        (KeyCode::Char('L'), Action::Lessons),
        (KeyCode::Esc, Action::Close),
        (KeyCode::Right, Action::Next),
    ] {
        assert_eq!(keys::key_action(&a, &key(code)), Some(action), "{code:?} in a lesson");
    }
    let esc = keys::key_action(&a, &key(KeyCode::Esc)).expect("Esc does something");
    act(&mut a, &[esc]);
    assert_eq!((a.lesson(), a.running(), at(&a)), (None, true, (Phase::Forward, 2, Quantity::OmegaDot)));
    assert!(!screen(&a, 120, 40).contains("Lesson §"));
    // One Esc too many never quits: it says what quits.
    assert_eq!(keys::key_action(&a, &key(KeyCode::Esc)), Some(Action::Close));
    act(&mut a, &[Action::Close]);
    assert!(a.running() && a.notice().is_some_and(|n| n.contains("q quits")), "{:?}", a.notice());
    assert_eq!(keys::key_action(&a, &key(KeyCode::Char('n'))), None, "n is a lesson's key");
}

#[test]
fn the_lesson_pane_shows_the_body_and_the_exercises_with_their_check_command() {
    let a = app("planar2r");
    let mut a = a.with_lessons(vec![lesson()]);
    act(&mut a, &[Action::Lessons, Action::Confirm]);
    let lines: Vec<String> = nelab::tui::render::lesson_lines(&a, 46)
        .iter()
        .map(|l| l.spans.iter().map(|s| s.content.as_ref()).collect())
        .collect();
    let text = lines.join("\n");
    let flowing = text.split_whitespace().collect::<Vec<_>>().join(" ");
    for part in [
        "Outward",
        "The forward iterations go from the base to the hand. Each link adds its joint's rate.",
        "- ω: (11) - ω̇: (12)",
        "Exercises (w2) Write ²ω₂ for the planar 2R arm.",
        "nelab check planar2r --quantity w2 '…'",
    ] {
        assert!(flowing.contains(part), "{part:?} in\n{text}");
    }
    assert!(lines.iter().any(|l| l == "- ω: (11)"), "a list item on a line of its own:\n{text}");
    assert!(lines.iter().all(|l| nelab::report::display_width(l) <= 46), "wrapped to the pane:\n{text}");
    // The pane scrolls (J, the wheel), and a new lesson step starts at its top.
    act(&mut a, &[Action::Scroll(Scroll::Lesson, 4)]);
    assert_eq!(a.lesson().map(|l| l.scroll), Some(4));
    act(&mut a, &[Action::LessonNext]);
    assert_eq!(a.lesson().map(|l| l.scroll), Some(0));
}

#[test]
fn on_a_narrow_screen_the_lesson_takes_the_tables_place() {
    let a = app("planar2r");
    let mut a = a.with_lessons(vec![lesson()]);
    act(&mut a, &[Action::Lessons, Action::Confirm]);
    let area = ratatui::layout::Rect::new(0, 0, 80, 30);
    let r = nelab::tui::render::regions(&a, area).expect("large enough");
    assert_eq!((r.arm, r.table), (None, None));
    let shown = screen(&a, 80, 30);
    assert!(
        shown.contains("Lesson §4.1") && shown.contains("²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)") && !shown.contains("Quantities"),
        "{shown}"
    );
    let wide = nelab::tui::render::regions(&a, ratatui::layout::Rect::new(0, 0, 120, 40)).expect("large enough");
    assert!(wide.arm.is_none() && wide.table.is_some() && wide.lesson.is_some(), "beside the step, in the arm's place");
}

#[test]
fn lessons_say_so_when_there_are_none_or_a_step_is_wrong() {
    let a = app("planar2r");
    let mut a = a.with_lessons(vec![]);
    act(&mut a, &[Action::Lessons]);
    assert_eq!(a.overlay(), &Overlay::None);
    assert!(a.notice().is_some_and(|n| n.contains("no lessons are bundled yet")), "{:?}", a.notice());

    // (A step naming no phase or quantity cannot be made: the lesson file is refused when
    // it is read, see tests/lessons.rs.)
    let mut broken = lesson();
    broken.steps[1].q = Some(vec![toml::Value::String("pi/".into()); 3]);
    broken.steps[2].robot = Some("nosuchrobot".into());
    let mut a = a.with_lessons(vec![broken]);
    act(&mut a, &[Action::Lessons, Action::Confirm]);
    let before = (a.cursor(), a.state().clone());
    act(&mut a, &[Action::LessonNext]);
    assert!(
        a.notice().is_some_and(|n| n.contains("lesson step 2/3") && n.contains("q[1]") && n.contains("pi/")),
        "{:?}",
        a.notice()
    );
    assert_eq!((a.cursor(), a.state()), (before.0, &before.1), "nothing moved");
    assert_eq!(a.model().id, "planar2r", "the robot is not changed by a step that does not read");
    act(&mut a, &[Action::LessonNext]);
    assert!(a.notice().is_some_and(|n| n.contains("nosuchrobot")), "{:?}", a.notice());
    let _ = screen(&a, 100, 30);
}

#[test]
fn a_lesson_in_symbolic_mode_keeps_it_where_the_arm_is_small_enough() {
    let a = app("planar2r");
    let mut l = lesson();
    l.steps[1].robot = Some("puma560".into());
    l.steps[1].qd = None;
    let mut a = a.with_lessons(vec![l]);
    act(&mut a, &[Action::ToggleMode, Action::Lessons, Action::Confirm]);
    assert_eq!(a.mode(), Mode::Symbolic);
    assert!(screen(&a, 120, 40).contains("²ω₂ = [0, 0, θ̇₁ + θ̇₂]"));
    act(&mut a, &[Action::LessonNext]);
    assert_eq!((a.model().id.as_str(), a.mode()), ("puma560", Mode::Numeric));
    assert!(a.notice().is_some_and(|n| n.contains("up to 3 links")), "{:?}", a.notice());
}

#[test]
fn every_step_of_every_bundled_lesson_can_be_selected_in_the_stepper() {
    for lang in ["pt", "en"] {
        let lessons = lessons_in(lang).expect("the bundled lessons parse");
        for (index, l) in lessons.iter().enumerate() {
            let a = app("planar2r");
            let mut a = a.with_lessons(lessons.clone());
            act(&mut a, &[Action::Lessons, Action::First]);
            act(&mut a, &times(Action::Down, index));
            act(&mut a, &[Action::Confirm]);
            for (k, step) in l.steps.iter().enumerate() {
                if k > 0 {
                    act(&mut a, &[Action::LessonNext]);
                }
                let place = format!("{lang}/{} step {}", l.id, k + 1);
                assert_eq!(a.lesson().map(|o| o.step), Some(k), "{place}");
                let robot = step.robot.as_deref().unwrap_or(&l.robot);
                assert_eq!(a.entries()[a.current()].source, robot, "{place}: {:?}", a.notice());
                let target = nelab::tui::lesson::target(step);
                assert_eq!(at(&a).0, target.phase, "{place}: {:?}", a.notice());
                assert_eq!(at(&a).2, target.quantity, "{place}: {:?}", a.notice());
                assert!(!a.notice().is_some_and(|n| n.starts_with("lesson step")), "{place}: {:?}", a.notice());
                assert!(
                    screen(&a, 120, 40).contains(step.text.split_whitespace().next().unwrap_or_default()),
                    "{place}"
                );
            }
        }
    }
}

/// Past about 7 links even `derive` runs out of its work budget: the refusal points to the
/// numbers (`nelab trace`), not to a derivation that would be refused too.
#[test]
fn symbolic_mode_on_a_long_arm_points_to_the_numbers() {
    let mut file = String::from("name = \"nine\"\nconvention = \"standard\"\ngravity = [0, 0, -9.81]\n");
    for k in 0..9 {
        file.push_str(&format!(
            "[[links]]\njoint = \"revolute\"\ntheta = 0\nd = 0.{}\na = 0.2\nalpha = \"pi/2\"\nmass = 1\ncom = [0, 0, 0]\ninertia = {{ xx = 0.1, yy = 0.1, zz = 0.1 }}\n",
            k + 1
        ));
    }
    let path = std::env::temp_dir().join(format!("nelab-nine-{}.toml", std::process::id()));
    std::fs::write(&path, file).expect("written");
    let mut a = app(path.to_str().expect("utf-8"));
    act(&mut a, &[Action::ToggleMode]);
    let notice = a.notice().expect("a notice");
    let _ = std::fs::remove_file(&path);
    assert!(notice.contains("closed forms of 9 links are too large") && notice.contains("nelab trace"), "{notice}");
    assert!(!notice.contains("nelab derive"), "{notice}");
}

/// The step pane of a screen: the rows and columns inside the block titled `title`.
fn pane(text: &str, title: &str) -> Vec<String> {
    let lines: Vec<Vec<char>> = text.lines().map(|l| l.chars().collect()).collect();
    let top = lines.iter().position(|l| l.iter().collect::<String>().contains(title)).expect("the pane");
    let head: String = lines[top].iter().collect();
    let left = head[..head.find(title).expect("title")].chars().count() - 2;
    let right = lines[top][left + 1..].iter().position(|&c| c == '┐').map(|k| left + 1 + k).expect("its corner");
    lines[top + 1..]
        .iter()
        .take_while(|l| l.get(left) == Some(&'│'))
        .map(|l| l[left + 1..right.min(l.len())].iter().collect::<String>().trim_end().to_string())
        .collect()
}

#[test]
fn a_long_step_keeps_its_equation_and_result_in_sight_and_never_breaks_a_vector() {
    // Stanford, backward i = 3, eq. (21): the widest substitution of the arm.
    let mut a = app("stanford");
    act(&mut a, &times(Action::Next, 47));
    let step = a.step().expect("a step");
    assert_eq!((step.link, step.quantity), (3, Quantity::n));
    let nelab::dynamics::Value::Vector(n) = &step.value else { panic!("n is a vector") };
    let result = format!(
        "= [{}, {}, {}] N·m",
        nelab::tui::format::number(n.x),
        nelab::tui::format::number(n.y),
        nelab::tui::format::number(n.z)
    );
    for (width, height) in [(80, 24), (100, 30), (120, 40)] {
        let text = screen(&a, width, height);
        let lines = pane(&text, "Step 48/59");
        let joined = lines.join("\n");
        assert!(joined.contains("²n₂ = ²R₃["), "{width}×{height}: the equation\n{text}");
        assert!(lines.iter().any(|l| l.trim_start() == result), "{width}×{height}: the result {result}\n{text}");
        // At the end of every line, no open bracket holds a comma of its own: no vector is
        // broken (²R₃[ … ], the bracket of a product, may span lines).
        let mut open: Vec<bool> = Vec::new();
        for line in &lines {
            for c in line.chars() {
                match c {
                    '[' | '(' => open.push(false),
                    ']' | ')' => {
                        open.pop();
                    }
                    ',' => {
                        if let Some(top) = open.last_mut() {
                            *top = true;
                        }
                    }
                    _ => {}
                }
            }
            assert!(!open.contains(&true), "{width}×{height}: a vector broken at `{line}`\n{text}");
        }
        snapshot(&format!("long_step_stanford_{width}x{height}"), &a, width, height);
    }
}

/// A paste of 40 000 characters into a field is cut at the field's bound, says so, and costs
/// one reading of the number when it is applied, not one per key.
#[test]
fn a_huge_paste_is_cut_at_the_field_bound_and_read_once() {
    use nelab::tui::app::{MAX_INPUT, Overlay};
    let mut app = app("planar2r");
    update(&mut app, Action::Edit);
    for c in std::iter::repeat_n("1+", 20_000).flat_map(str::chars) {
        update(&mut app, Action::Input(c));
    }
    let Overlay::Editor(editor) = app.overlay() else { panic!("the editor is open") };
    assert_eq!(editor.input.chars().count(), MAX_INPUT);
    assert_eq!(editor.parses, 0, "typing reads nothing");
    let full = editor.error.clone().expect("the bound is said on screen");
    assert!(full.contains(&MAX_INPUT.to_string()), "{full}");
    let screen = screen(&app, 100, 30);
    assert!(screen.contains(&MAX_INPUT.to_string()), "the bound shows:\n{screen}");
    update(&mut app, Action::Confirm);
    let Overlay::Editor(editor) = app.overlay() else { panic!("the editor stays open") };
    assert_eq!(editor.parses, 1, "Enter reads the input once");
}
