//! The real binary in a real terminal: tmux runs a shell at 120×40, the stepper is started in
//! it, keys are sent, the screen is read back with `capture-pane`. After `q` (and Ctrl-C) the
//! process has ended and the shell reads lines again: the terminal was restored. In
//! Portuguese no English word of the interface shows; the sliders keep q within qlim and the
//! τ they show is `nelab trace --format json`'s for the command `x` prints on exit.
//!
//! Skipped, with a notice, where tmux is not installed (CI installs it).

mod common;

use nelab::robot::resolve;
use nelab::tui::format;
use nelab::workbench::{Inputs, Workbench};
use std::process::{Command, Output};
use std::thread::sleep;
use std::time::{Duration, Instant};

/// A tmux server of our own (its own socket), killed when the test ends, pass or fail.
struct Tmux {
    socket: String,
}

impl Tmux {
    fn start(name: &str) -> Option<Tmux> {
        Tmux::sized(name, 120, 40)
    }

    fn sized(name: &str, width: u16, height: u16) -> Option<Tmux> {
        if !common::tool("tmux") {
            return None;
        }
        let tmux = Tmux { socket: format!("nelab-e2e-{name}-{}", std::process::id()) };
        let (w, h) = (width.to_string(), height.to_string());
        let out = tmux.run(&["new-session", "-d", "-s", "e2e", "-x", &w, "-y", &h, "env PS1='e2e$ ' sh"]);
        assert!(out.status.success(), "tmux new-session: {}", String::from_utf8_lossy(&out.stderr));
        Some(tmux)
    }

    fn run(&self, args: &[&str]) -> Output {
        Command::new("tmux").args(["-L", &self.socket, "-f", "/dev/null"]).args(args).output().expect("tmux runs")
    }

    fn keys(&self, keys: &[&str]) {
        for k in keys {
            self.run(&["send-keys", "-t", "e2e", k]);
            // One key at a time: an Escape followed at once by another key reads as Alt+key.
            sleep(Duration::from_millis(40));
        }
    }

    fn line(&self, text: &str) {
        self.run(&["send-keys", "-t", "e2e", "-l", text]);
        self.run(&["send-keys", "-t", "e2e", "Enter"]);
    }

    /// A tmux format of the pane: `#{cursor_flag}` (1: the cursor shows), `#{alternate_on}`,
    /// `#{mouse_any_flag}` (1: the application asked for mouse reports).
    fn pane(&self, format: &str) -> String {
        String::from_utf8_lossy(&self.run(&["display-message", "-p", "-t", "e2e", format]).stdout).trim().to_string()
    }

    fn screen(&self) -> String {
        String::from_utf8_lossy(&self.run(&["capture-pane", "-p", "-t", "e2e"]).stdout).into_owned()
    }

    /// Waits (up to 10 s) for the screen to satisfy `ok`; returns the last screen.
    fn wait(&self, what: &str, ok: impl Fn(&str) -> bool) -> String {
        let start = Instant::now();
        loop {
            let screen = self.screen();
            if ok(&screen) {
                return screen;
            }
            assert!(start.elapsed() < Duration::from_secs(10), "timed out waiting for {what}; the screen:\n{screen}");
            sleep(Duration::from_millis(50));
        }
    }
}

impl Drop for Tmux {
    fn drop(&mut self) {
        let _ = self.run(&["kill-server"]);
    }
}

fn start_stepper(tmux: &Tmux) {
    tmux.wait("the shell prompt", |s| s.contains("e2e$"));
    tmux.line(&format!("{} planar2r; echo rc=$?", env!("CARGO_BIN_EXE_nelab")));
    tmux.wait("the first step", |s| s.contains("Step 1/23") && s.contains("initialization"));
}

/// After the stepper: the process is gone and the shell runs a typed line again (it would not
/// in raw mode: Enter would not end the line).
fn assert_restored(tmux: &Tmux) {
    let screen = tmux.wait("the stepper to exit", |s| s.contains("rc=0"));
    assert!(!screen.contains("Quantities"), "the alternate screen is left:\n{screen}");
    tmux.line("echo restored-$((40+2))");
    tmux.wait("the shell to answer", |s| s.contains("restored-42"));
    let panes = tmux.run(&["list-panes", "-t", "e2e", "-F", "#{pane_current_command}"]);
    assert_eq!(String::from_utf8_lossy(&panes.stdout).trim(), "sh", "only the shell is left");
}

#[test]
fn the_stepper_steps_in_a_terminal_and_restores_it_on_q() {
    let Some(tmux) = Tmux::start("q") else { return };
    start_stepper(&tmux);
    tmux.keys(&["Right"; 9]);
    let screen = tmux.wait("step 10", |s| s.contains("Step 10/23"));
    assert!(screen.contains("forward · i = 2 · eq. (11)"), "{screen}");
    assert!(screen.contains("²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)"), "{screen}");
    assert!(screen.contains("= [0, 0, 0.2]"), "{screen}");

    tmux.keys(&["End"]);
    let screen = tmux.wait("the last step", |s| s.contains("Step 23/23"));
    let bench = Workbench::new(resolve("planar2r").expect("bundled"), &Inputs::default()).expect("its state");
    let tau1 = format::number(nelab::dynamics::tau(bench.robot(), bench.state())[0]);
    assert!(screen.contains("eq. (22)") && screen.contains(&format!("= {tau1}")), "τ₁ = {tau1}:\n{screen}");

    tmux.keys(&["?"]);
    tmux.wait("the help", |s| s.contains("Keys — ? or Esc closes"));
    tmux.keys(&["Escape"]);
    tmux.wait("the help to close", |s| !s.contains("Keys — ?"));
    tmux.keys(&["q"]);
    assert_restored(&tmux);
}

#[test]
fn symbolic_mode_and_a_lesson_in_a_terminal() {
    let Some(tmux) = Tmux::start("symbolic") else { return };
    start_stepper(&tmux);
    tmux.keys(&["s"]);
    tmux.wait("symbolic mode", |s| s.contains("· symbolic ·"));
    tmux.keys(&["Right"; 9]);
    let screen = tmux.wait("step 10", |s| s.contains("Step 10/23"));
    assert!(screen.contains("²ω₂ = [0, 0, θ̇₁ + θ̇₂]"), "{screen}");
    tmux.keys(&["s"]);
    tmux.wait("numbers again", |s| s.contains("· numeric ·") && s.contains("= [0, 0, 0.2]"));

    tmux.keys(&["L"]);
    let screen = tmux.wait("the lessons or why there are none", |s| {
        s.contains("Lessons — ↑↓ choose") || s.contains("no lessons are bundled")
    });
    if screen.contains("Lessons — ↑↓ choose") {
        tmux.keys(&["Enter"]);
        tmux.wait("the lesson pane", |s| s.contains("Lesson §") && s.contains("Step 1/"));
        tmux.keys(&["Escape"]);
        tmux.wait("the lesson to close", |s| !s.contains("Lesson §") && s.contains("Quantities"));
    }
    tmux.keys(&["q"]);
    assert_restored(&tmux);
}

#[test]
fn ctrl_c_quits_and_restores_the_terminal() {
    let Some(tmux) = Tmux::start("ctrl-c") else { return };
    start_stepper(&tmux);
    tmux.keys(&["PageDown"]);
    tmux.wait("the first forward step", |s| s.contains("Step 6/23"));
    tmux.keys(&["C-c"]);
    assert_restored(&tmux);
}

#[test]
fn resizing_the_terminal_keeps_it_running() {
    let Some(tmux) = Tmux::start("resize") else { return };
    start_stepper(&tmux);
    tmux.run(&["resize-window", "-t", "e2e", "-x", "30", "-y", "8"]);
    tmux.wait("the size notice", |s| s.contains("at least 60×16"));
    tmux.run(&["resize-window", "-t", "e2e", "-x", "100", "-y", "30"]);
    tmux.wait("the stepper again", |s| s.contains("Step 1/23"));
    tmux.keys(&["q"]);
    assert_restored(&tmux);
}

/// `--lang pt` at 80×24 and 120×40: the main view, the help, the sliders, the arm alone; no
/// English word of the interface on any of them.
#[test]
fn portuguese_screens_have_no_english_words() {
    for (w, h) in [(80, 24), (120, 40)] {
        let Some(tmux) = Tmux::sized(&format!("pt-{w}"), w, h) else { return };
        tmux.wait("the shell prompt", |s| s.contains("e2e$"));
        tmux.line(&format!("{} planar2r --lang pt; echo rc=$?", env!("CARGO_BIN_EXE_nelab")));
        tmux.wait("the first step", |s| s.contains("Passo 1/23") && s.contains("inicialização"));
        let mut seen = Vec::new();
        tmux.keys(&["End"]);
        seen.push(tmux.wait("the last step", |s| s.contains("Passo 23/23")));
        tmux.keys(&["?"]);
        seen.push(tmux.wait("the help", |s| s.contains("Teclas")));
        tmux.keys(&["Escape", "m"]);
        seen.push(tmux.wait("the sliders", |s| s.contains("Pose —")));
        tmux.keys(&["Escape", "a"]);
        seen.push(tmux.wait("the arm alone", |s| s.contains("a/Esc volta")));
        tmux.keys(&["Escape", "Escape"]);
        seen.push(tmux.wait("Esc never quits", |s| s.contains("nada aberto") && s.contains("Grandezas")));
        for screen in &seen {
            let english = common::foreign(screen, nelab::i18n::Lang::Pt);
            assert!(english.is_empty(), "{w}×{h}: {english:?} on\n{screen}");
        }
        tmux.keys(&["q"]);
        assert_restored(&tmux);
    }
}

/// The sliders in a terminal: d₃ of the Stanford arm pushed past the end of its qlim stops at
/// 1.27 m; the τ on screen is `nelab trace … --format json`'s for the command `x` printed.
#[test]
fn sliders_stay_within_qlim_and_the_torques_match_trace_json() {
    let Some(tmux) = Tmux::start("sliders") else { return };
    tmux.wait("the shell prompt", |s| s.contains("e2e$"));
    tmux.line(&format!("{} stanford --lang en; echo rc=$?", env!("CARGO_BIN_EXE_nelab")));
    tmux.wait("the first step", |s| s.contains("Step 1/59"));
    tmux.keys(&["m", "Down", "Down"]);
    tmux.keys(&["Right"; 45]);
    let screen = tmux.wait("q₃ at the top of its range", |s| s.contains("1.27") && s.contains("▸ q₃"));
    let shown =
        screen.lines().find_map(|l| l.trim_matches(|c| c == '│' || c == ' ').strip_prefix("τ = ").map(str::to_string));
    let shown = shown.unwrap_or_else(|| panic!("τ on the sliders' pane:\n{screen}"));
    tmux.keys(&["Escape", "x", "q"]);
    tmux.wait("the stepper to exit", |s| s.contains("rc=0"));
    // Written to stdout once the terminal is restored: the shell's screen, wrapped lines joined.
    let joined = tmux.run(&["capture-pane", "-p", "-J", "-t", "e2e"]).stdout;
    let printed = String::from_utf8_lossy(&joined).into_owned();
    let command =
        printed.lines().find(|l| l.starts_with("nelab trace ")).unwrap_or_else(|| panic!("printed: {printed}"));
    let args: Vec<&str> = command.split_whitespace().skip(1).collect();
    let q = args.iter().position(|a| *a == "--q").map(|k| args[k + 1]).expect("--q");
    let q3: f64 = q.split(',').nth(2).and_then(|v| v.parse().ok()).expect("q3");
    assert_eq!(q3, 1.27, "held at the top of qlim = [0.3048, 1.27]");
    let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(&args).args(["--format", "json"]).output().expect("runs");
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON");
    let tau: Vec<f64> = json["tau"].as_array().expect("tau").iter().filter_map(serde_json::Value::as_f64).collect();
    assert_eq!(shown.trim(), format::list(&tau), "the τ shown is trace's for {command}");
}

/// The stepper's process id: the child of the pane's shell.
fn stepper_pid(tmux: &Tmux) -> String {
    let shell = tmux.run(&["list-panes", "-t", "e2e", "-F", "#{pane_pid}"]);
    let shell = String::from_utf8_lossy(&shell.stdout).trim().to_string();
    let children =
        std::fs::read_to_string(format!("/proc/{shell}/task/{shell}/children")).expect("the shell's children");
    children.split_whitespace().next().expect("the stepper runs").to_string()
}

/// The terminal is back as the shell left it: cooked mode with echo (`stty -a` in the pane),
/// the alternate screen gone, the status `rc=…` printed.
fn assert_given_back(tmux: &Tmux, status: &str) {
    let screen = tmux.wait("the stepper to exit", |s| s.contains(&format!("rc={status}")));
    assert!(!screen.contains("Quantities"), "the alternate screen is left:\n{screen}");
    tmux.line(
        "clear; echo mode-$((1+1)): $(stty -a | tr ' ' '\\n' | grep -x -e icanon -e -icanon -e echo -e -echo | sort | tr '\\n' ' ')",
    );
    let screen = tmux.wait("stty", |s| s.contains("mode-2:"));
    assert!(screen.contains("mode-2: echo icanon"), "raw mode is left on:\n{screen}");
    assert_eq!(tmux.pane("#{cursor_flag} #{mouse_any_flag}"), "1 0", "the cursor shows, mouse reports are off");
}

#[test]
fn signals_from_outside_restore_the_terminal_and_exit_128_plus_the_signal() {
    for (signal, status) in [("INT", "130"), ("TERM", "143"), ("HUP", "129"), ("QUIT", "131")] {
        let Some(tmux) = Tmux::start(&format!("signal-{signal}")) else { return };
        start_stepper(&tmux);
        let pid = stepper_pid(&tmux);
        let killed = Command::new("kill").args([&format!("-{signal}"), &pid]).status().expect("kill runs");
        assert!(killed.success());
        assert_given_back(&tmux, status);
    }
}

#[test]
fn a_panic_in_the_stepper_restores_the_terminal() {
    let Some(tmux) = Tmux::start("panic") else { return };
    tmux.wait("the shell prompt", |s| s.contains("e2e$"));
    let line = format!(
        "{}=1 {} planar2r 2>/dev/null; echo rc=$?",
        nelab::tui::terminal::TEST_PANIC,
        env!("CARGO_BIN_EXE_nelab")
    );
    tmux.line(&line);
    assert_given_back(&tmux, "101");
}

/// A stopped stepper (Ctrl-Z, or SIGTSTP from outside) leaves a usable shell: the prompt and
/// the job's line readable on the normal screen, cooked mode with echo, the cursor shown,
/// mouse reports off. After `fg` the stepper's screen is back whole and it takes keys again.
fn assert_stops_and_comes_back(tmux: &Tmux, stop: impl Fn()) {
    tmux.wait("the shell prompt", |s| s.contains("e2e$"));
    tmux.line(env!("CARGO_BIN_EXE_nelab"));
    tmux.wait("the first step", |s| s.contains("Step 1/23"));
    stop();
    let screen = tmux.wait("the job to stop", |s| s.contains("Stopped"));
    assert!(!screen.contains("Quantities"), "the alternate screen is left:\n{screen}");
    assert_eq!(tmux.pane("#{alternate_on} #{cursor_flag} #{mouse_any_flag}"), "0 1 0", "{screen}");
    tmux.line("echo mode-$((1+1)): $(stty -a | tr ' ' '\\n' | grep -x -e icanon -e -icanon -e echo -e -echo | sort | tr '\\n' ' ')");
    let screen = tmux.wait("stty", |s| s.contains("mode-2:"));
    assert!(screen.contains("mode-2: echo icanon"), "raw mode is left on while stopped:\n{screen}");
    tmux.line("fg");
    let screen = tmux.wait("the stepper's screen again", |s| s.contains("Step 1/23") && s.contains("Quantities"));
    assert!(!screen.contains("mode-2"), "the screen is drawn whole after fg:\n{screen}");
    assert_eq!(tmux.pane("#{alternate_on} #{mouse_any_flag}"), "1 1");
    tmux.keys(&["Right"]);
    tmux.wait("a step after fg", |s| s.contains("Step 2/23"));
    tmux.keys(&["q"]);
    tmux.wait("the shell after q", |s| !s.contains("Quantities") && s.contains("e2e$"));
    assert_eq!(tmux.pane("#{cursor_flag} #{mouse_any_flag}"), "1 0");
}

#[test]
fn ctrl_z_gives_the_shell_a_usable_terminal_and_fg_redraws_the_stepper() {
    let Some(tmux) = Tmux::start("ctrl-z") else { return };
    assert_stops_and_comes_back(&tmux, || tmux.keys(&["C-z"]));
}

#[test]
fn sigtstp_from_outside_gives_the_terminal_back_and_fg_redraws_the_stepper() {
    let Some(tmux) = Tmux::start("tstp") else { return };
    assert_stops_and_comes_back(&tmux, || {
        let pid = stepper_pid(&tmux);
        let stopped = Command::new("kill").args(["-TSTP", &pid]).status().expect("kill runs");
        assert!(stopped.success());
    });
}
