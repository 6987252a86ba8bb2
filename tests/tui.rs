//! The stepper without a terminal: the app driven by actions, screens rendered on ratatui's
//! `TestBackend` (insta snapshots in `snapshots/`), the numbers on screen checked against
//! `nelab trace --format json`, and the binary's behaviour without a TTY.

use nelab::cli::StateArgs;
use nelab::dynamics::{Equation, Phase, Quantity, tau};
use nelab::robot::{BUNDLED, resolve};
use nelab::tui::app::{Field, Overlay, Preset, Scroll};
use nelab::tui::{Action, App, Mode, format, keys, render, update};
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use std::f64::consts::PI;
use std::process::{Command, Stdio};

fn app(robot: &str) -> App {
    App::new(&[robot.to_string()], &StateArgs::default()).expect("bundled robots load")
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

/// Every snapshot goes through here: the files live in the top-level `snapshots/`.
fn snapshot(name: &str, app: &App, width: u16, height: u16) {
    let text = screen(app, width, height);
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("../snapshots");
    settings.bind(|| insta::assert_snapshot!(name, text));
}

/// τ by the recursion's fast path for `planar2r` with these flags.
fn tau_for(args: StateArgs) -> Vec<f64> {
    let setup = args.setup(resolve("planar2r").expect("bundled")).expect("valid flags");
    tau(&setup.robot, &setup.state)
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
    assert_eq!((a.cursor, s.phase, s.link, s.quantity), (9, Phase::Forward, 2, Quantity::Omega));
    assert_eq!(s.equation, Equation::Notes(11));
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
    assert_eq!(a.cursor, 0);
}

#[test]
fn end_is_the_last_torque_and_stepping_stops_there() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Last]);
    let s = a.step().expect("a last step");
    assert_eq!((s.phase, s.link, s.quantity, s.equation), (Phase::Backward, 1, Quantity::Tau, Equation::Notes(22)));
    let last = a.cursor;
    act(&mut a, &[Action::Next, Action::NextLink]);
    assert_eq!(a.cursor, last);
    assert_eq!(last + 1, a.trace.steps.len());
    act(&mut a, &[Action::First, Action::Previous]);
    assert_eq!(a.cursor, 0);
}

// ---- editing --------------------------------------------------------------------------------

#[test]
fn edit_refuses_a_broken_expression_in_place_and_accepts_pi_over_4() {
    let mut a = app("planar2r");
    let (q_before, tau_before) = (a.state.q.clone(), a.trace.tau.clone());
    act(&mut a, &[Action::Edit]);
    act(&mut a, &typed("pi/"));
    act(&mut a, &[Action::Confirm]);
    let Overlay::Editor(editor) = &a.overlay else { panic!("the editor stays open") };
    let why = editor.error.clone().expect("`pi/` is refused with a reason");
    assert!(why.contains("pi/") && why.contains('^'), "the reason shows the input and a caret: {why}");
    assert_eq!((&a.state.q, &a.trace.tau), (&q_before, &tau_before), "nothing changed");
    let shown = screen(&a, 120, 40);
    assert!(shown.contains("refused"), "the reason is on screen:\n{shown}");

    act(&mut a, &[Action::ClearInput]);
    act(&mut a, &typed("pi/4"));
    act(&mut a, &[Action::Confirm]);
    let Overlay::Editor(editor) = &a.overlay else { panic!("the editor stays open") };
    assert_eq!(editor.error, None);
    assert!((a.state.q[0] - PI / 4.0).abs() < 1e-15);
    let expected = tau_for(StateArgs { q: Some("pi/4,pi/4".into()), ..StateArgs::default() });
    assert!(close(&a.trace.tau, &expected), "τ recomputed: {:?} vs {expected:?}", a.trace.tau);
    assert_ne!(a.trace.tau, tau_before);
}

#[test]
fn edit_moves_between_fields_and_refuses_an_unphysical_parameter() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Edit]);
    let fields = a.fields();
    let m2 = fields
        .iter()
        .position(|f| matches!(f, Field::Parameter(p) if a.model.parameters[*p].name == "m2"))
        .expect("planar2r has m2");
    act(&mut a, &times(Action::Down, m2));
    act(&mut a, &typed("-1"));
    act(&mut a, &[Action::Down]);
    let Overlay::Editor(editor) = &a.overlay else { panic!("the editor stays open") };
    assert_eq!(editor.selected, m2, "a refused input keeps the field");
    assert!(editor.error.as_deref().is_some_and(|e| e.contains("link 2") && e.contains("mass")), "{editor:?}");
    act(&mut a, &[Action::ClearInput]);
    act(&mut a, &typed("2*m1"));
    act(&mut a, &[Action::Confirm, Action::Close]);
    assert_eq!(a.overlay, Overlay::None);
    let expected = tau_for(StateArgs { set: vec!["m2=4".into()], ..StateArgs::default() });
    assert!(close(&a.trace.tau, &expected), "{:?} vs {expected:?}", a.trace.tau);
}

#[test]
fn an_empty_input_changes_nothing() {
    let mut a = app("planar2r");
    let before = a.trace.tau.clone();
    act(&mut a, &[Action::Edit, Action::Confirm, Action::Down, Action::Up]);
    assert_eq!(a.trace.tau, before);
}

// ---- toggles --------------------------------------------------------------------------------

#[test]
fn gravity_off_gives_the_torques_with_zero_gravity() {
    let mut a = app("planar2r");
    let with = a.trace.tau.clone();
    act(&mut a, &[Action::ToggleGravity]);
    assert!(!a.gravity_on);
    let expected = tau_for(StateArgs { gravity: Some("0,0,0".into()), ..StateArgs::default() });
    assert!(close(&a.trace.tau, &expected), "{:?} vs {expected:?}", a.trace.tau);
    assert_eq!(a.trace.steps[2].value, nelab::dynamics::Value::Vector(nalgebra::Vector3::zeros()), "v̇₀ = 0");
    act(&mut a, &[Action::ToggleGravity]);
    assert!(close(&a.trace.tau, &with));
}

#[test]
fn symbolic_mode_shows_its_notice_and_toggles_back() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::ToggleMode]);
    assert_eq!(a.mode, Mode::Symbolic);
    assert!(screen(&a, 120, 40).contains("symbolic mode arrives with the symbolic engine"));
    act(&mut a, &[Action::ToggleMode]);
    assert_eq!(a.mode, Mode::Numeric);
    assert!(!screen(&a, 120, 40).contains("symbolic mode arrives"));
}

#[test]
fn the_picker_loads_another_robot() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Last, Action::Picker]);
    let puma = a.entries.iter().position(|e| e.source == "puma560").expect("puma560 is listed");
    assert_eq!(a.entries.len(), BUNDLED.len());
    act(&mut a, &[Action::First]);
    act(&mut a, &times(Action::Down, puma));
    act(&mut a, &[Action::Confirm]);
    assert_eq!((a.model.id.as_str(), a.dof(), a.cursor, &a.overlay), ("puma560", 6, 0, &Overlay::None));
    assert_eq!(a.trace.steps.len(), 5 + 4 * 6 + 5 * 6, "5 initial values, 4 forward and 5 backward per link");
}

#[test]
fn a_file_named_on_the_command_line_joins_the_picker() {
    let path = format!("{}/robots/planar2r.toml", env!("CARGO_MANIFEST_DIR"));
    let a = App::new(std::slice::from_ref(&path), &StateArgs::default()).expect("the file loads");
    assert_eq!(a.entries.len(), BUNDLED.len() + 1);
    assert_eq!(a.entries[a.current].source, path);
}

#[test]
fn view_turns_and_snaps_to_presets() {
    let mut a = app("puma560");
    assert_eq!(a.view, Preset::Oblique.view());
    act(&mut a, &[Action::ToggleViewMode, Action::Turn { azimuth: 15.0, elevation: 100.0 }]);
    assert_eq!((a.view.azimuth, a.view.elevation), (-45.0, 90.0));
    act(&mut a, &[Action::Preset(Preset::XZ)]);
    assert_eq!(a.view.preset(), Some(Preset::XZ));
    assert_eq!(app("planar2r").view.preset(), Some(Preset::XY), "a planar arm is seen from above its plane");
}

#[test]
fn quit_help_and_scroll() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::Help]);
    assert_eq!(a.overlay, Overlay::Help);
    act(&mut a, &[Action::Scroll(Scroll::Overlay, 3), Action::Close]);
    assert_eq!(a.overlay, Overlay::None);
    act(&mut a, &[Action::Scroll(Scroll::Step, -5), Action::Scroll(Scroll::Table, 2)]);
    assert_eq!((a.scroll_step, a.scroll_table), (0, 2));
    act(&mut a, &[Action::Quit]);
    assert!(!a.running);
}

#[test]
fn keys_map_to_actions() {
    use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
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
        (KeyCode::Char('g'), Action::ToggleGravity),
        (KeyCode::Char('v'), Action::ToggleViewMode),
        (KeyCode::Char('1'), Action::Preset(Preset::XY)),
        (KeyCode::Char('q'), Action::Quit),
        (KeyCode::Esc, Action::Quit),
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
        let last = a.trace.steps.len() - 1;
        for cursor in [0, last / 2, last] {
            a.cursor = cursor;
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
fn snapshot_symbolic_notice() {
    let mut a = app("planar2r");
    act(&mut a, &[Action::NextLink, Action::ToggleMode]);
    snapshot("symbolic_notice", &a, 100, 30);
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
    format::vector(&nalgebra::Vector3::new(xs[0], xs[1], xs[2]))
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
    use crossterm::event::{Event, KeyModifiers, MouseEvent, MouseEventKind};
    use ratatui::layout::Rect;
    let wheel = |kind, column, row| Event::Mouse(MouseEvent { kind, column, row, modifiers: KeyModifiers::NONE });
    let area = Rect::new(0, 0, 120, 40);
    let mut a = app("planar2r");
    let r = nelab::tui::render::regions(&a, area).expect("120×40 is large enough");
    let (table, step) = (r.table, r.right);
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
