//! The stepper in a lecture hall: every screen in both languages (no English word on a
//! Portuguese screen, no Portuguese word on an English one), the themes' contrast, the
//! arm-only view, the sliders (q within qlim, τ against the recursion's fast path), values
//! outside qlim flagged, the reproducing command read back by `nelab trace --format json`,
//! auto-play, the quiz, and the table's τ row read down its column.

mod common;

use common::foreign;

use nelab::dynamics::{JointState, Phase, Quantity, tau};
use nelab::i18n::{HelpKey, Lang, Msg};
use nelab::tui::app::{Field, Overlay, PLAY_SECONDS, SLIDER_STEPS};
use nelab::tui::theme::{Theme, contrast};
use nelab::tui::{Action, App, ThemeName, format, render, update};
use nelab::workbench::Inputs;
use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::style::Color;
use std::collections::BTreeMap;
use std::process::Command;

fn app_with(robot: &str, args: &Inputs, lang: Lang) -> App {
    App::new(&[robot.to_string()], args).expect("bundled robots load").with_lang(lang)
}

fn app(robot: &str, lang: Lang) -> App {
    app_with(robot, &Inputs::default(), lang)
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

fn draw(app: &App, width: u16, height: u16) -> Terminal<TestBackend> {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).expect("a test backend never fails");
    terminal.draw(|frame| render(app, frame)).expect("drawing on a test backend never fails");
    terminal
}

/// The screen as text, one line per row, trailing blanks removed.
fn screen(app: &App, width: u16, height: u16) -> String {
    let terminal = draw(app, width, height);
    let buffer = terminal.backend().buffer();
    (0..height)
        .map(|y| (0..width).map(|x| buffer[(x, y)].symbol()).collect::<String>().trim_end().to_string())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The screen, then every (foreground, background) pair drawn on it with its contrast ratio.
fn styled_screen(app: &App, width: u16, height: u16) -> String {
    let terminal = draw(app, width, height);
    let buffer = terminal.backend().buffer();
    let mut pairs: BTreeMap<String, usize> = BTreeMap::new();
    for cell in buffer.content() {
        if cell.symbol().trim().is_empty() {
            continue;
        }
        let ratio = contrast(cell.fg, cell.bg).map_or("?".to_string(), |r| format!("{r:.1}"));
        *pairs.entry(format!("{:?} on {:?}: {ratio}:1", cell.fg, cell.bg)).or_default() += 1;
    }
    let legend: Vec<String> = pairs.into_iter().map(|(k, n)| format!("{k} ({n} cells)")).collect();
    format!("{}\n--- colours ---\n{}", screen(app, width, height), legend.join("\n"))
}

// ---- the language of every screen ------------------------------------------------------------

/// Every screen of the stepper, by name: each step of a standard, a modified-DH and a
/// prismatic robot, every overlay, every mode, the notices, the status with its warnings.
fn screens(lang: Lang) -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = Vec::new();
    let shot = |out: &mut Vec<(String, String)>, name: &str, a: &App, w: u16, h: u16| {
        out.push((name.to_string(), screen(a, w, h)));
    };
    for robot in ["planar2r", "planar2r-mdh", "stanford", "cartesian"] {
        let mut a = app(robot, lang);
        for k in 0..a.trace().steps.len() {
            go(&mut a, k);
            shot(&mut out, &format!("{robot} step {}", k + 1), &a, 120, 40);
        }
        shot(&mut out, &format!("{robot} at 80×24"), &a, 80, 24);
    }
    let mut a = app("planar2r", lang);
    act(&mut a, &[Action::Help]);
    shot(&mut out, "help", &a, 120, 60);
    act(&mut a, &[Action::Close, Action::Picker]);
    // The picker's labels are the robot files' names (data, in English): only the frame is checked.
    let labels: Vec<String> = a.entries().iter().map(|e| e.label.clone()).collect();
    let mut picker = screen(&a, 120, 40);
    for l in &labels {
        picker = picker.replace(l.as_str(), "");
    }
    shot(&mut out, "picker frame", &a, 120, 40);
    let last = out.len() - 1;
    out[last].1 = picker;
    let mut a = app("planar2r", lang);
    act(&mut a, &[Action::Edit]);
    shot(&mut out, "editor", &a, 120, 40);
    act(&mut a, &"pi/".chars().map(Action::Input).collect::<Vec<_>>());
    act(&mut a, &[Action::Confirm]);
    shot(&mut out, "editor, a syntax error", &a, 120, 40);
    act(&mut a, &[Action::ClearInput, Action::Down, Action::Down, Action::Down, Action::Down, Action::Down]);
    act(&mut a, &[Action::Down, Action::Down, Action::Down, Action::Input('-'), Action::Input('1'), Action::Confirm]);
    shot(&mut out, "editor, a negative mass", &a, 120, 40);
    act(&mut a, &[Action::ClearInput, Action::Input('2'), Action::Confirm]);
    shot(&mut out, "editor, applied", &a, 120, 40);
    act(&mut a, &[Action::Close]);
    shot(&mut out, "status with a changed parameter", &a, 80, 24);

    let mut a = app("planar2r", lang);
    act(&mut a, &[Action::Lessons]);
    // Lesson ids are the same in every language (`nelab lesson forward`): only the rest is checked.
    let mut list = screen(&a, 120, 40);
    for l in a.lessons() {
        list = list.replace(&format!(" {} ", l.id), " ");
    }
    out.push(("lesson list".into(), list));
    act(&mut a, &[Action::Confirm]);
    shot(&mut out, "lesson pane", &a, 120, 40);
    act(&mut a, &[Action::LessonPrevious]);
    shot(&mut out, "lesson, first step", &a, 120, 40);
    act(&mut a, &[Action::Next]);
    shot(&mut out, "lesson, moved off", &a, 80, 24);

    let mut a = app("planar2r", lang);
    act(&mut a, &[Action::Pose, Action::Down, Action::Slide { direction: 1, fine: false }]);
    shot(&mut out, "sliders", &a, 100, 30);
    act(&mut a, &[Action::Close, Action::ToggleArmOnly, Action::Last]);
    shot(&mut out, "arm only", &a, 120, 40);
    act(&mut a, &[Action::ToggleArmOnly, Action::ToggleMode, Action::Last]);
    shot(&mut out, "symbolic", &a, 120, 40);
    act(&mut a, &[Action::ToggleMode, Action::ToggleQuiz, Action::First, Action::Next]);
    shot(&mut out, "quiz, hidden", &a, 120, 40);
    act(&mut a, &[Action::Next]);
    shot(&mut out, "quiz, revealed", &a, 120, 40);
    for notice in [
        Action::ToggleGravity,
        Action::ToggleGravity,
        Action::PrintCommand,
        Action::CycleTheme,
        Action::TogglePlay,
        Action::Faster,
        Action::TogglePlay,
        Action::ToggleQuiz,
        Action::Close,
        Action::ToggleViewMode,
    ] {
        act(&mut a, std::slice::from_ref(&notice));
        shot(&mut out, &format!("notice of {notice:?}"), &a, 120, 40);
    }
    let mut a = app("puma560", lang);
    act(&mut a, &[Action::ToggleMode]);
    shot(&mut out, "symbolic refused", &a, 120, 40);
    let args = Inputs { q: Some("0,0,-1,0,0,0".into()), set: vec!["g=9.8".into()], ..Inputs::default() };
    let a = app_with("stanford", &args, lang);
    shot(&mut out, "outside qlim, --set", &a, 80, 24);
    shot(&mut out, "too small", &a, 40, 10);
    out
}

/// The pseudo-locale (every catalogue text as `⟦English⟧`) on every screen: a word outside the
/// brackets is one no catalogue wrote. A lesson's own text (lessons/) and the robots' data
/// (ids, parameters, citations) are not the catalogue's.
#[test]
fn every_screen_in_the_pseudo_locale_shows_only_catalogue_text() {
    let allowed = common::data_words();
    // A lesson's own words (its text, steps and exercises: lessons/), and the lesson pane's
    // frame, which the stepper writes in the lesson's language (a lesson missing in the
    // pseudo-locale is shown in another).
    let mut lessons: Vec<String> = nelab::teach::lesson::lessons()
        .expect("the lessons load")
        .iter()
        .flat_map(|l| common::words(&format!("{l:?}")))
        .collect();
    for m in [Msg::LessonTitle { section: "", title: "" }, Msg::LessonStep, Msg::LessonMoved, Msg::LessonNoStepsPane] {
        lessons.extend(common::words(&m.text(Lang::En)));
    }
    let all = screens(Lang::Xx);
    assert!(all.len() > 150, "{} screens", all.len());
    let mut failures = Vec::new();
    for (name, text) in &all {
        let mut stray = common::stray_words(text, &allowed);
        if name.starts_with("lesson") {
            stray.retain(|w| !lessons.contains(&w.to_lowercase()));
        }
        if !stray.is_empty() {
            failures.push(format!("screen `{name}`: {stray:?}\n{text}"));
        }
    }
    assert!(failures.is_empty(), "{} screens:\n{}", failures.len(), failures.join("\n\n"));
}

#[test]
fn every_screen_is_in_one_language() {
    for lang in Lang::ALL {
        let all = screens(lang);
        assert!(all.len() > 150, "{} screens", all.len());
        for (name, text) in &all {
            let wrong = foreign(text, lang);
            assert!(wrong.is_empty(), "{lang} screen `{name}` has {wrong:?}:\n{text}");
        }
    }
}

#[test]
fn the_word_lists_catch_what_they_should() {
    assert_eq!(foreign("Step 1/23 · the hand", Lang::Pt), vec!["hand", "step", "the"]);
    assert_eq!(foreign("Passo 1/23 · a base", Lang::En), vec!["passo"]);
    assert!(foreign("iteração reversa · i = 1 · eq. (22)", Lang::Pt).is_empty());
}

#[test]
fn every_message_has_two_different_texts_where_it_has_words() {
    // Both texts exist by construction (`Msg::both` returns the pair); here: they differ
    // wherever the message holds an English word, so nothing was pasted untranslated.
    let mut msgs: Vec<Msg> = HelpKey::ALL.iter().map(|&k| Msg::HelpKey(k)).collect();
    msgs.extend([
        Msg::Keys,
        Msg::ShortKeys,
        Msg::LessonKeys,
        Msg::WideLessonKeys,
        Msg::PoseKeys,
        Msg::ArmKeys,
        Msg::HelpNote,
        Msg::HelpNumbers,
        Msg::EditorHint,
        Msg::PoseHint,
        Msg::QuizHidden,
        Msg::BaseGravity,
    ]);
    for m in msgs {
        let [pt, en] = Lang::ALL.map(|lang| m.text(lang));
        assert_ne!(pt, en, "{m:?}");
        assert!(foreign(&pt, Lang::Pt).is_empty(), "{m:?}: English in `{pt}`: {:?}", foreign(&pt, Lang::Pt));
        assert!(foreign(&en, Lang::En).is_empty(), "{m:?}: Portuguese in `{en}`");
    }
    let pt = Msg::HelpNumbers.text(Lang::Pt);
    assert!(pt.contains("ponto decimal") && pt.contains("0.5"), "the help says numbers keep the point: {pt}");
}

#[test]
fn lesson_list_is_in_the_chosen_language() {
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["lesson", "--lang", "pt"]).output().expect("runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && text.starts_with("lições (pt)"), "{text}");
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["lesson"])
        .env("LC_ALL", "pt_BR.UTF-8")
        .env("LANG", "en_US.UTF-8")
        .output()
        .expect("runs");
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("lições (pt)"), "LC_ALL comes before LANG");
}

// ---- keys that must not lose the class's work ---------------------------------------------

#[test]
fn esc_never_quits_from_the_main_view() {
    use ratatui::crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
    let mut a = app("planar2r", Lang::En);
    let esc = KeyEvent::new(KeyCode::Esc, KeyModifiers::NONE);
    for _ in 0..5 {
        let action = nelab::tui::keys::key_action(&a, &esc).expect("Esc does something");
        act(&mut a, &[action]);
        assert!(a.running(), "Esc quit");
    }
    act(&mut a, &[Action::ToggleArmOnly]);
    let action = nelab::tui::keys::key_action(&a, &esc).expect("Esc closes the arm view");
    act(&mut a, &[action]);
    assert!(a.running() && !a.arm_only());
    act(&mut a, &[Action::Quit]);
    assert!(!a.running(), "q quits");
}

#[test]
fn the_editor_moves_on_after_a_refused_value() {
    let mut a = app("planar2r", Lang::En);
    act(&mut a, &[Action::Edit, Action::Input('x'), Action::Input('/'), Action::Down]);
    let Overlay::Editor(e) = a.overlay() else { panic!("the editor stays open") };
    assert!(e.error.is_some() && e.selected == 0, "the first Tab shows why: {e:?}");
    act(&mut a, &[Action::Down]);
    let Overlay::Editor(e) = a.overlay() else { panic!("the editor stays open") };
    assert_eq!((e.selected, e.input.as_str(), e.error.is_none()), (1, "", true), "the second Tab moves on");
    act(&mut a, &[Action::Input('1'), Action::Down, Action::Up]);
    let Overlay::Editor(e) = a.overlay() else { panic!("the editor stays open") };
    assert_eq!(e.selected, 1);
    assert_eq!(a.state().q[1], 1.0, "q₂ = 1 applied by Tab");
}

#[test]
fn the_status_shows_every_change_and_never_collides_at_80_columns() {
    let args =
        Inputs { set: vec!["l1=1.2".into(), "m2=2".into()], gravity: Some("0,0,0".into()), ..Default::default() };
    let mut a = app_with("planar2r", &args, Lang::En);
    let text = screen(&a, 80, 24);
    assert!(text.contains("changed: l1 = 1.2  m2 = 2  g⃗ = [0, 0, 0]"), "{text}");
    act(&mut a, &[Action::Edit]);
    for _ in 0..8 {
        act(&mut a, &[Action::Down]);
    }
    act(&mut a, &[Action::Input('3'), Action::Confirm, Action::Close]);
    assert!(screen(&a, 80, 24).contains("m1 = 3"), "an edited parameter joins them");
    for robot in ["stanford", "puma560", "planar2r"] {
        let mut a = app(robot, Lang::Pt);
        act(&mut a, &[Action::Last]);
        let text = screen(&a, 80, 24);
        let status = text.lines().rev().find(|l| l.contains(" · ")).expect("the status line");
        if let Some(at) = status.find("passo ") {
            assert!(status[..at].ends_with("  "), "`passo` runs into the text before it: {status}");
        }
    }
}

// ---- the table ------------------------------------------------------------------------------

#[test]
fn tau_sits_under_the_n_it_is_read_from() {
    for robot in ["planar2r", "planar2r-mdh", "stanford"] {
        let a = {
            let mut a = app(robot, Lang::En);
            act(&mut a, &[Action::Last]);
            a
        };
        let grid = nelab::tui::render::grid(a.trace());
        let row = |q: Quantity| Quantity::ALL.iter().position(|&x| x == q).expect("a row");
        for (k, step) in a.trace().steps.iter().enumerate().filter(|(_, s)| s.quantity == Quantity::Tau) {
            let column = grid.cells[row(Quantity::Tau)].iter().position(|&c| c == Some(k)).expect("τ is placed");
            let n = grid.cells[row(Quantity::n)][column].map(|j| &a.trace().steps[j]).expect("an n above τ");
            let nelab::dynamics::Value::Vector(v) = &n.value else { panic!("n is a vector") };
            // τᵢ is the z component of the n (or f, prismatic) of its column: the same frame.
            assert_eq!(n.frame, step.frame, "{robot}: τ{} under {}", step.link, n.notation());
            let nelab::dynamics::Value::Scalar(t) = step.value else { panic!("τ is a scalar") };
            let prismatic = a.robot().links[step.link - 1].joint() == nelab::dynamics::JointKind::Prismatic;
            if !prismatic {
                assert!((t - v.z).abs() < 1e-12 * (1.0 + t.abs()), "{robot}: τ{} = {t}, n_z = {}", step.link, v.z);
            }
        }
    }
    let mut a = app("planar2r", Lang::En);
    act(&mut a, &[Action::Last]);
    let text = screen(&a, 80, 24);
    // The table's n row (the arm's legend above has one too).
    let n_row = text.lines().rev().find(|l| l.starts_with("│n ")).expect("the n row");
    let tau_row = text.lines().find(|l| l.starts_with("│τ ")).expect("the τ row");
    let under = |row: &str, what: &str| row.chars().collect::<String>().find(what).map(|b| row[..b].chars().count());
    assert_eq!(under(tau_row, "τ₁ = 33.94"), under(n_row, "[0, 0, 33.94]"), "τ₁ under ⁰n₀:\n{text}");
    common::snapshot("present_tau_row_80x24_en", &text);
}

// ---- sliders --------------------------------------------------------------------------------

fn fast_tau(a: &App) -> Vec<f64> {
    tau(a.robot(), &JointState { q: a.state().q.clone(), qd: a.state().qd.clone(), qdd: a.state().qdd.clone() })
}

#[test]
fn sliders_move_q_within_qlim_and_the_trace_follows() {
    let mut a = app("stanford", Lang::En);
    let (lo, hi) = a.model().links[2].qlim.expect("stanford's d₃ has a qlim");
    act(&mut a, &[Action::Pose, Action::Down, Action::Down]);
    assert_eq!(a.overlay(), &Overlay::Pose { selected: 2 });
    let start = a.state().q[2];
    act(&mut a, &[Action::Slide { direction: 1, fine: false }]);
    let step = (hi - lo) / SLIDER_STEPS;
    // The arm gets the value the slider shows (four significant digits), so `x` writes it short.
    let shown = |q: f64| format::number(q).parse::<f64>() == Ok(q);
    assert!((a.state().q[2] - (start + step).min(hi)).abs() < 1e-4, "one step of the range");
    assert!(shown(a.state().q[2]), "the value is the one shown: {}", a.state().q[2]);
    act(&mut a, &[Action::Slide { direction: -1, fine: true }]);
    assert!((a.state().q[2] - (start + step).min(hi) + step / 10.0).abs() < 2e-4, "Shift: a tenth");
    assert!(shown(a.state().q[2]), "the value is the one shown: {}", a.state().q[2]);
    for _ in 0..100 {
        act(&mut a, &[Action::Slide { direction: 1, fine: false }]);
    }
    assert_eq!(a.state().q[2], hi, "held at the top of qlim");
    assert_eq!(a.trace().tau, fast_tau(&a), "the trace is the new state's");
    for _ in 0..100 {
        act(&mut a, &[Action::Slide { direction: -1, fine: false }]);
    }
    assert_eq!(a.state().q[2], lo);
    act(&mut a, &[Action::Last]);
    assert_eq!(a.state().q[2], hi, "End: the top of the range");
    // q̇ and q̈ have sliders too: q̇₁ within ±π rad/s.
    let before = a.state().qd[0];
    act(&mut a, &[Action::Down, Action::Down, Action::Down, Action::Down, Action::Slide { direction: 1, fine: false }]);
    assert_eq!(a.overlay(), &Overlay::Pose { selected: 6 });
    assert_eq!(a.fields()[6], Field::Qd(0));
    let qd = a.state().qd[0];
    assert!((qd - (before + 2.0 * std::f64::consts::PI / SLIDER_STEPS)).abs() < 1e-4);
    act(&mut a, &[Action::Down, Action::Slide { direction: -1, fine: false }]);
    assert_eq!(a.state().qd[0], qd, "untouched");
    assert_eq!(a.trace().tau, fast_tau(&a));
    let text = screen(&a, 100, 30);
    assert!(
        text.contains("Pose — sliders") && text.contains(&format!("τ = {}", format::list(&a.trace().tau))),
        "{text}"
    );
}

#[test]
fn snapshot_slider_in_use() {
    let mut a = app("stanford", Lang::En);
    act(&mut a, &[Action::Pose, Action::Down, Action::Down]);
    for _ in 0..5 {
        act(&mut a, &[Action::Slide { direction: 1, fine: false }]);
    }
    common::snapshot("present_slider_100x30_en", &screen(&a, 100, 30));
}

#[test]
fn outside_qlim_is_accepted_and_flagged() {
    let args = Inputs { q: Some("0,0,-1,0,0,0".into()), ..Inputs::default() };
    let a = app_with("stanford", &args, Lang::En);
    assert_eq!(a.state().q[2], -1.0, "accepted");
    let text = screen(&a, 80, 24);
    assert!(text.contains("⚠ q₃ = -1 outside qlim [0.3048, 1.27]"), "{text}");
    let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
        .args(["trace", "stanford", "--q", "0,0,-1,0,0,0", "--format", "json"])
        .env("LC_ALL", "C")
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "a warning, not an error: {stderr}");
    assert!(stderr.contains("warning: joint 3 is outside its qlim: q3 = -1, the range is [0.3048, 1.27]"), "{stderr}");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("the JSON is whole");
    assert_eq!(json["q"][2], -1.0);
    // Within the range: no warning.
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(["trace", "stanford"]).output().expect("runs");
    assert!(!String::from_utf8_lossy(&out.stderr).contains("warning: joint"));
}

// ---- presenting -----------------------------------------------------------------------------

/// τ of `nelab trace ARGS --format json`.
fn trace_tau(command: &str) -> Vec<f64> {
    let mut words = command.split_whitespace();
    assert_eq!((words.next(), words.next()), (Some("nelab"), Some("trace")), "{command}");
    let args: Vec<&str> = ["trace"].into_iter().chain(words).collect();
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(&args).args(["--format", "json"]).output().expect("runs");
    assert!(out.status.success(), "{command} ({args:?}): {}", String::from_utf8_lossy(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    json["tau"].as_array().expect("tau").iter().map(|v| v.as_f64().expect("a number")).collect()
}

#[test]
fn the_printed_command_reproduces_the_state_exactly() {
    let mut a = app("planar2r", Lang::En);
    act(&mut a, &[Action::Pose]);
    for _ in 0..3 {
        act(&mut a, &[Action::Slide { direction: 1, fine: true }]);
    }
    act(&mut a, &[Action::Close, Action::ToggleGravity, Action::Edit]);
    for _ in 0..6 {
        act(&mut a, &[Action::Down]);
    }
    act(&mut a, &"1/3".chars().map(Action::Input).collect::<Vec<_>>());
    act(&mut a, &[Action::Confirm, Action::Close, Action::PrintCommand]);
    let command = a.commands().last().expect("kept for stdout").clone();
    assert!(a.notice().is_some_and(|n| n.contains(&command)), "shown too");
    assert!(command.contains("--set l1=0.3333333333333333") && command.contains("--gravity 0,0,0"), "{command}");
    assert_eq!(trace_tau(&command), a.trace().tau, "{command}");
}

#[test]
fn auto_play_steps_once_a_tick_and_stops_at_the_end() {
    let mut a = app("planar2r", Lang::En);
    assert_eq!(a.play_seconds(), PLAY_SECONDS);
    act(&mut a, &[Action::TogglePlay, Action::Tick, Action::Tick, Action::Tick]);
    assert_eq!((a.playing(), a.cursor()), (true, 3));
    act(&mut a, &[Action::Faster]);
    assert_eq!(a.play_seconds(), PLAY_SECONDS / 2.0);
    let n = a.trace().steps.len();
    for _ in 0..n {
        act(&mut a, &[Action::Tick]);
    }
    assert_eq!((a.playing(), a.cursor()), (false, n - 1), "stops on the last step");
    act(&mut a, &[Action::TogglePlay]);
    assert_eq!((a.playing(), a.cursor()), (true, 0), "starts again from the top");
}

#[test]
fn the_quiz_shows_the_formula_before_the_numbers() {
    let mut a = app("planar2r", Lang::En);
    act(&mut a, &[Action::ToggleQuiz]);
    for _ in 0..9 {
        act(&mut a, &[Action::Next, Action::Next]);
    }
    assert_eq!(a.cursor(), 9);
    assert!(a.hidden());
    let hidden = screen(&a, 100, 30);
    assert!(hidden.contains("²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)") && hidden.contains("= ?"), "{hidden}");
    assert!(!hidden.contains("[0, 0, 0.2]"), "the result is hidden, in the pane and the table:\n{hidden}");
    act(&mut a, &[Action::Next]);
    assert_eq!((a.cursor(), a.hidden()), (9, false), "→ reveals, on the same step");
    assert!(screen(&a, 100, 30).contains("= [0, 0, 0.2]"));
}

// ---- themes and projector views -------------------------------------------------------------

#[test]
fn every_theme_colour_contrasts_with_its_background() {
    for name in ThemeName::ALL {
        let t = Theme::of(name, false);
        for (role, color) in t.foregrounds() {
            let ratio = contrast(color, t.background).expect("themes are RGB");
            assert!(ratio >= 4.5, "{}: {role} {color:?} on {:?} is {ratio:.2}:1", name, t.background);
        }
        let ratio = contrast(t.highlight_fg, t.highlight_bg).expect("RGB");
        assert!(ratio >= 7.0, "{name}: the highlight is {ratio:.2}:1");
        assert!(!matches!(t.link, Color::White | Color::Gray | Color::DarkGray), "links have a colour of their own");
    }
    // The screen itself: every drawn cell has a colour of the theme on the theme's background.
    for name in ThemeName::ALL {
        let a = app("puma560", Lang::En);
        let mut a = a.with_theme(name);
        act(&mut a, &vec![Action::NextLink; 8]);
        let t = a.colors();
        let terminal = draw(&a, 120, 40);
        for cell in terminal.backend().buffer().content() {
            assert!(
                cell.bg == t.background || cell.bg == t.highlight_bg,
                "{}: a cell on {:?}, not the theme's background",
                name,
                cell.bg
            );
            if !cell.symbol().trim().is_empty() && cell.bg == t.background {
                let ratio = contrast(cell.fg, cell.bg).unwrap_or(0.0);
                assert!(ratio >= 4.5, "{}: `{}` in {:?} is {ratio:.2}:1", name, cell.symbol(), cell.fg);
            }
        }
    }
}

#[test]
fn without_colours_the_highlights_keep_reverse_video() {
    use ratatui::style::Modifier;
    for name in ThemeName::ALL {
        let t = Theme::of(name, true);
        assert!(t.highlight().add_modifier.contains(Modifier::REVERSED | Modifier::BOLD), "{}", name);
        assert!(t.current().add_modifier.contains(Modifier::UNDERLINED | Modifier::BOLD), "{}", name);
    }
    let a = app("planar2r", Lang::En);
    let mut a = a.with_no_color(true);
    act(&mut a, &[Action::Next]);
    let terminal = draw(&a, 100, 30);
    let reversed =
        terminal.backend().buffer().content().iter().filter(|c| c.modifier.contains(Modifier::REVERSED)).count();
    assert!(reversed >= 9, "the current cell `[0, 0, 0]` is in reverse video ({reversed} cells)");
}

#[test]
fn snapshots_of_the_main_view() {
    // A representative matrix: both languages at the three sizes, and each theme once.
    let backward = |robot: &str, lang: Lang| {
        let mut a = app(robot, lang);
        act(&mut a, &[Action::NextLink, Action::NextLink, Action::NextLink, Action::Next, Action::Next, Action::Next]);
        a
    };
    for (w, h) in [(80, 24), (100, 30), (120, 40)] {
        for lang in Lang::ALL {
            let a = backward("planar2r", lang);
            common::snapshot(&format!("present_main_{w}x{h}_{lang}"), &screen(&a, w, h));
        }
    }
    for (name, (w, h), lang) in [
        (ThemeName::Dark, (120, 40), Lang::Pt),
        (ThemeName::Light, (100, 30), Lang::En),
        (ThemeName::HighContrast, (80, 24), Lang::Pt),
    ] {
        let a = backward("stanford", lang);
        let a = a.with_theme(name);
        common::snapshot(&format!("present_theme_{name}_{w}x{h}_{lang}"), &styled_screen(&a, w, h));
    }
}

#[test]
fn the_arm_only_view_gives_the_drawing_the_screen() {
    let mut a = app("planar2r", Lang::Pt);
    act(&mut a, &[Action::ToggleArmOnly, Action::Last]);
    let r = nelab::tui::render::regions(&a, ratatui::layout::Rect::new(0, 0, 120, 40)).expect("large enough");
    let arm = r.arm.expect("the arm");
    assert_eq!((arm.width, r.table, r.right.width), (120, None, 0), "{r:?}");
    let text = screen(&a, 120, 40);
    // Thick links: cells full or half full, not one-dot braille.
    let blocks = text.chars().filter(|c| matches!(c, '█' | '▀' | '▄')).count();
    let braille = text.chars().filter(|c| ('\u{2800}'..='\u{28ff}').contains(c)).count();
    assert!(blocks > 80 && braille == 0, "{blocks} block cells, {braille} braille:\n{text}");
    assert!(text.contains("τ₁ · iteração reversa · i = 1 · eq. (22)"), "the step in the title:\n{text}");
    common::snapshot("present_arm_only_120x40_pt", &text);
}

#[test]
fn at_80_columns_the_arm_the_equation_the_result_and_the_current_row_stay() {
    for robot in ["planar2r", "stanford", "puma560"] {
        let mut a = app(robot, Lang::En);
        for k in 0..a.trace().steps.len() {
            go(&mut a, k);
            let text = screen(&a, 80, 24);
            let step = &a.trace().steps[k];
            assert!(text.contains("Arm · "), "{robot} step {k}: no arm\n{text}");
            let formula = nelab::worked::formula_of(step).unicode();
            let head: String = formula.chars().take(12).collect();
            assert!(text.contains(&head), "{robot} step {k}: no equation `{head}`\n{text}");
            let value = format::value(&step.value, &format::Notation::default());
            let first: String = value.chars().take(8).collect();
            assert!(text.contains(&format!("= {first}")), "{robot} step {k}: no result `{value}`\n{text}");
            let symbol = step.quantity.symbol();
            assert!(text.lines().any(|l| l.starts_with(&format!("│{symbol} "))), "{robot} step {k}: no {symbol} row");
            if step.phase == Phase::Backward && step.quantity == Quantity::Tau {
                assert!(text.lines().any(|l| l.starts_with("│n ")), "the τ row keeps n above it");
            }
        }
    }
}

// ---- robot files that do not load, in the chosen language ------------------------------------

/// A broken robot file, as the picker lists it and as it answers Enter: the error's words are
/// in the stepper's language; what comes from the file (its path, its line, its keys) is data.
#[test]
fn a_robot_file_that_does_not_load_is_explained_in_the_chosen_language() {
    let good = nelab::robot::BUNDLED.iter().find(|(id, _)| *id == "planar2r").expect("planar2r is bundled").1;
    let dir = std::env::temp_dir().join(format!("nelab-broken-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    // Each: the file's text, and a phrase the Portuguese error must hold.
    let cases: [(&str, String, &str); 6] = [
        ("mistyped-key", good.replacen("mass    =", "mas     =", 1), "chave desconhecida"),
        ("negative-mass", good.replacen("mass    = \"m1\"", "mass    = -2", 1), "massa -2 é negativa"),
        ("toml-syntax", format!("{good}\nname = \"twice\"\n"), "erro de sintaxe TOML"),
        ("joint-type", good.replacen("\"revolute\"", "\"rotary\"", 1), "tipo de junta desconhecido"),
        ("bad-value", good.replacen("a       = \"l1\"", "a       = \"l1 +\"", 1), "expressão não se lê"),
        ("empty-range", good.replacen("qlim    = [-3.14, 3.14]", "qlim    = [1, 0]", 1), "intervalo [1, 0] é vazio"),
    ];
    for (name, text, phrase) in &cases {
        assert_ne!(text, good, "{name}: the file was not broken");
        let path = dir.join(format!("{name}.toml"));
        std::fs::write(&path, text).expect("a temporary file");
        let path = path.display().to_string();
        for lang in Lang::ALL {
            let mut a = App::new(&["planar2r".to_string(), path.clone()], &Inputs::default())
                .expect("the first robot loads")
                .with_lang(lang);
            let k = a.entries().iter().position(|e| e.source == path).expect("the file is in the picker");
            let listed = a.entries()[k].label.clone();
            act(&mut a, &[Action::Picker]);
            act(&mut a, &std::iter::repeat_n(Action::Down, k).collect::<Vec<_>>());
            act(&mut a, &[Action::Confirm]);
            let Overlay::Picker { error: Some(why), .. } = a.overlay() else {
                panic!("{name}: loading a broken file leaves the picker open with its error")
            };
            assert!(why.contains(&path), "{name}: the error names the file:\n{why}");
            let shown = screen(&a, 160, 40);
            assert!(shown.contains(&path), "{name}: the picker shows the error:\n{shown}");
            // The file's own text is data: its path, its lines, the keys of the format.
            let mut words = format!("{listed}\n{why}").replace(&path, "");
            // Longest first, so that a short line (`#`) does not cut a longer one before it goes.
            let mut lines: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
            lines.sort_by_key(|l| std::cmp::Reverse(l.len()));
            for line in lines {
                words = words.replace(line, "");
            }
            for key in ["links", "mass", "mas", "joint", "qlim", "name", "rotary", "revolute", "prismatic", "a, alpha"]
            {
                words = words.replace(key, "");
            }
            let wrong = foreign(&words, lang);
            assert!(wrong.is_empty(), "{lang} {name}: {wrong:?} in\n{words}");
            if lang == Lang::Pt {
                assert!(why.contains(phrase), "{name}: `{phrase}` not in\n{why}");
                assert!(why.contains("dica:") || *name == "negative-mass", "{name}: a hint, in Portuguese:\n{why}");
            } else {
                let english = nelab::robot::resolve(&path).expect_err("the file is broken").to_string();
                assert_eq!(why, &english, "{name}: in English the stepper shows what the command line prints");
            }
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The command `x` shows, read off a 100-column screen (its lines joined where they end in
/// ` \`): q as the robot file writes it and q₆ as typed (`pi/7`, 0.4488 rad), never cut, and
/// running it gives the screen's τ.
#[test]
fn the_x_line_wraps_keeps_pi_over_7_and_runs_the_screens_trace() {
    let mut a = app("puma560", Lang::En);
    act(&mut a, &[Action::Edit]);
    act(&mut a, &vec![Action::Down; 5]);
    act(&mut a, &"pi/7".chars().map(Action::Input).collect::<Vec<_>>());
    act(&mut a, &[Action::Confirm, Action::Close, Action::PrintCommand]);
    assert!((a.state().q[5] - std::f64::consts::PI / 7.0).abs() < 1e-15);
    let shown = screen(&a, 100, 30);
    let start = shown.find("nelab trace").expect("the command is on screen");
    let mut command = String::new();
    for line in shown[start..].lines() {
        let line = line.trim();
        assert!(line.chars().count() < 100, "a line of the command is cut: {line}");
        let Some(more) = line.strip_suffix(" \\") else {
            command.push_str(line);
            break;
        };
        command.push_str(more);
        command.push(' ');
    }
    assert!(shown.lines().filter(|l| l.trim_end().ends_with(" \\")).count() >= 1, "it wraps:\n{shown}");
    assert!(
        command.contains("--q pi/6,pi/4,-pi/3,pi/5,pi/4,pi/7 --qd 0.3,"),
        "q as the file and the editor wrote it: {command}"
    );
    assert_eq!(command, *a.commands().last().expect("kept for stdout"), "the screen shows all of it");
    let tau = trace_tau(&command);
    let expected = nelab::dynamics::tau(a.robot(), a.state());
    assert_eq!(tau, a.trace().tau, "{command}");
    assert_eq!(tau, expected, "the recursion's fast path agrees");
}
