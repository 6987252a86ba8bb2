//! The stepper's state and its only mutation.
//!
//! [`App`] is plain data: the robot in its state and the trace computed from them (a
//! [`Workbench`], once per change, never per frame), where the stepper stands and what is
//! open. Every input becomes an [`Action`]; [`update`] applies one and never reads a file.
//! The fields are private to the stepper: tests drive the app with actions, read it through
//! its accessors, and never need a terminal.

use crate::dynamics::kinematics::Pose;
use crate::dynamics::{Convention, JointKind, JointState, Phase, Robot, Step, StepId, Trace, Value, trace};
use crate::i18n::tui::TuiMsg;
use crate::i18n::{Lang, Message, Msg};
use crate::report::display::top_level_commas;
use crate::robot::{BUNDLED, DEFAULT, RobotError, RobotModel, bundled, resolve};
use crate::symbolic::Expr;
use crate::teach::lesson::{Lesson, LessonStep, lessons_in};
use crate::workbench::{InputError, Inputs, Loads, NumberError, Workbench, number};
use nalgebra::Vector3;

use super::camera::{Preset, View};
use super::format::{self, Notation};
use super::lesson;
use super::plot::{self, PlotView};
use super::theme::{Theme, ThemeName};

/// Symbolic mode is for arms of up to this many links (beyond, the closed forms fill pages).
pub const SYMBOLIC_LINKS: usize = 3;

/// Numbers, or closed forms (parameters and q, q̇, q̈ kept as symbols).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Every step's value as numbers, for the state and parameters typed.
    Numeric,
    /// The symbolic trace ([`App::symbolic`]) is shown; only for arms of up to [`SYMBOLIC_LINKS`] links.
    Symbolic,
}

impl Mode {
    /// The mode's name in `lang` (for the status bar).
    pub fn text(self, lang: Lang) -> String {
        match self {
            Mode::Numeric => Msg::Numeric.text(lang),
            Mode::Symbolic => Msg::Symbolic.text(lang),
        }
    }
}

/// The recursion on `Expr`: the robot with its parameters as symbols, the joint state as
/// symbols, every step's closed form, and their textbook text laid out once. It depends on
/// neither the state nor the parameters' values, so only another robot or the gravity toggle
/// computes it again.
#[derive(Clone, Debug)]
pub struct Symbolic {
    /// The arm, its parameters as symbols (mᵢ, lᵢ, …).
    pub robot: Robot<Expr>,
    /// q, q̇, q̈ as symbols.
    pub state: JointState<Expr>,
    /// Every step's closed form.
    pub trace: Trace<Expr>,
    /// The steps' textbook text, laid out once.
    pub notation: Notation,
}

impl Symbolic {
    /// The symbolic trace of the workbench's arm (typed loads exact, gravity zero when it is off).
    pub fn new(bench: &Workbench) -> Symbolic {
        let (model, robot) = (bench.model(), bench.symbolic_robot());
        let state = model.symbolic_state();
        let trace = trace(&robot, &state);
        let mut notation = Notation::new(model.joint_kinds());
        let mut learn = |e: &Expr| notation.learn(e);
        for step in &trace.steps {
            match &step.value {
                Value::Vector(v) => v.iter().for_each(&mut learn),
                Value::Scalar(x) => learn(x),
            }
        }
        for (r, p) in &trace.geometry {
            r.iter().chain(p.iter()).for_each(&mut learn);
        }
        for link in &robot.links {
            learn(link.mass());
            link.p_c().iter().chain(link.inertia().iter()).for_each(&mut learn);
        }
        let tip = &robot.tip;
        robot
            .gravity
            .iter()
            .chain(tip.force.iter())
            .chain(tip.moment.iter())
            .chain(tip.position.iter())
            .for_each(&mut learn);
        state.qd.iter().chain(&state.qdd).for_each(&mut learn);
        Symbolic { robot, state, trace, notation }
    }
}

/// The lesson open in the lesson pane: which one (index into [`App::lessons`]), which of its
/// steps the stepper was taken to, and how far its pane is scrolled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OpenLesson {
    /// Which lesson: an index into [`App::lessons`].
    pub index: usize,
    /// The lesson's step the stepper was taken to.
    pub step: usize,
    /// Lines scrolled in the lesson pane.
    pub scroll: u16,
}

/// One robot of the picker: a bundled id or a file named on the command line.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// What [`resolve`] takes.
    pub source: String,
    /// `Planar 2R, point masses · RR · standard`, or why it does not load.
    pub label: String,
    /// The robot, loaded once (for the label) and kept, so choosing it reads nothing again.
    pub model: Result<RobotModel, RobotError>,
}

impl Entry {
    /// `source` loaded (a file is read here, never by [`update`]).
    fn load(source: &str, lang: Lang) -> Entry {
        let model = resolve(source);
        Entry { label: describe(&model, lang), source: source.to_string(), model }
    }
}

/// A field of the editor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// qₖ, joint k (0-based).
    Q(usize),
    /// q̇ₖ, joint k.
    Qd(usize),
    /// q̈ₖ, joint k.
    Qdd(usize),
    /// Index into the model's parameters.
    Parameter(usize),
    /// The plot view's goal pose q*, joint k.
    Goal(usize),
}

/// The most characters a field of the editor holds: a number or a short expression fits many
/// times over; a paste beyond it is cut there, and the editor says so.
pub const MAX_INPUT: usize = 200;

/// The editor of q, q̇, q̈ and the parameters: the selected field and what is typed there.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Editor {
    /// The selected field: an index into [`App::fields`].
    pub selected: usize,
    /// What is typed in it, not yet applied: at most [`MAX_INPUT`] characters.
    pub input: String,
    /// Why the last input was refused (shown in place, under the field).
    pub error: Option<String>,
    /// How many times an input was read as a number (once per Enter or move, never per key).
    pub parses: usize,
}

/// What covers part of the screen and takes the keys.
#[derive(Clone, Debug, PartialEq)]
pub enum Overlay {
    /// Nothing: the keys go to the stepper.
    None,
    /// The keys (`?`).
    Help,
    /// The robot picker (`r`).
    Picker {
        /// The highlighted entry: an index into [`App::entries`].
        selected: usize,
        /// Why the last robot chosen does not load.
        error: Option<String>,
    },
    /// The editor of q, q̇, q̈ and the parameters (`e`).
    Editor(Editor),
    /// The list of lessons (`L`).
    Lessons {
        /// The highlighted lesson: an index into [`App::lessons`].
        selected: usize,
    },
    /// The sliders (`m`): `selected` indexes the first 3n [`App::fields`] (q, q̇, q̈).
    Pose {
        /// The selected slider.
        selected: usize,
    },
}

/// Which pane a scroll moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scroll {
    /// The step pane, by lines.
    Step,
    /// The lesson pane, by lines.
    Lesson,
    /// The quantity table, by columns.
    Table,
    /// The open overlay, by lines.
    Overlay,
}

/// Every input, as one value.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// The next step (in a quiz, first its numbers).
    Next,
    /// The previous step.
    Previous,
    /// The first step of the next iteration (link).
    NextLink,
    /// The first step of this iteration, or of the one before.
    PreviousLink,
    /// The first step (or entry).
    First,
    /// The last step (or entry).
    Last,
    /// Opens or closes the key overlay.
    Help,
    /// Opens the robot picker.
    Picker,
    /// Opens the editor.
    Edit,
    /// Numeric ↔ symbolic.
    ToggleMode,
    /// Opens the list of lessons; with a lesson open, closes it.
    Lessons,
    /// The open lesson's next / previous step (the stepper goes there).
    LessonNext,
    /// See [`Action::LessonNext`].
    LessonPrevious,
    /// Gravity on ↔ off.
    ToggleGravity,
    /// Arrows turn the view until the mode is left.
    ToggleViewMode,
    /// Turns the view by these degrees.
    Turn {
        /// About the vertical, degrees.
        azimuth: f64,
        /// Up or down, degrees.
        elevation: f64,
    },
    /// Goes to a named view.
    Preset(Preset),
    /// Scrolls a pane by this much (lines or columns; negative: up or left).
    Scroll(Scroll, i32),
    /// In an overlay: the previous / next entry or field.
    Up,
    /// See [`Action::Up`].
    Down,
    /// In an overlay: load the robot, apply the input.
    Confirm,
    /// Closes the overlay (or leaves view mode, or closes the lesson).
    Close,
    /// A character typed into the editor.
    Input(char),
    /// Deletes the input's last character.
    Backspace,
    /// Clears the input.
    ClearInput,
    /// The terminal changed size: nothing to update, the next frame lays out anew.
    Resize,
    /// The arm alone on the whole screen, and back.
    ToggleArmOnly,
    /// The next colour theme.
    CycleTheme,
    /// Opens the sliders.
    Pose,
    /// In the sliders: moves the selected value by one step (`fine`: a tenth of one) in `direction` (±1).
    Slide {
        /// +1 or −1.
        direction: i8,
        /// A tenth of a step.
        fine: bool,
    },
    /// Auto-play on / off; a tick of its clock (one step); faster, slower.
    TogglePlay,
    /// See [`Action::TogglePlay`].
    Tick,
    /// See [`Action::TogglePlay`].
    Faster,
    /// See [`Action::TogglePlay`].
    Slower,
    /// Shows the `nelab trace …` command of this robot and state (and keeps it for stdout).
    PrintCommand,
    /// The formula of each step before its numbers.
    ToggleQuiz,
    /// Opens or closes the plot view (`t`).
    Plot,
    /// Moves the plot's cursor by this many samples (the state follows).
    PlotCursor(i32),
    /// Shows the plot of another joint.
    PlotJoint(i32),
    /// Ctrl-Z: the stepper stops as a shell job (the event loop gives the terminal back).
    Suspend,
    /// Leaves the stepper.
    Quit,
}

/// Auto-play's interval: default, shortest, longest (seconds).
pub const PLAY_SECONDS: f64 = 1.0;
/// See [`PLAY_SECONDS`].
pub const PLAY_FASTEST: f64 = 0.25;
/// See [`PLAY_SECONDS`].
pub const PLAY_SLOWEST: f64 = 10.0;
/// A slider's range is divided into this many steps (Shift: ten times as many).
pub const SLIDER_STEPS: f64 = 40.0;

/// Everything the stepper shows, as plain data.
#[derive(Clone, Debug)]
pub struct App {
    pub(super) running: bool,
    /// The robot picker's list: bundled robots, then files from the command line.
    pub(super) entries: Vec<Entry>,
    /// The entry of the robot shown.
    pub(super) current: usize,
    /// The robot (`--set` and edited parameters applied, typed loads) in its state: the
    /// numeric arm as the recursion ran it (gravity zero when it is off), its every step,
    /// frames {0} … {n} in the base frame.
    pub(super) bench: Workbench,
    /// Revolute joint values are edited in degrees (`--deg`).
    pub(super) degrees: bool,
    /// The index of the current step in `trace.steps`.
    pub(super) cursor: usize,
    pub(super) mode: Mode,
    /// The symbolic trace of the current robot and gravity, once symbolic mode asked for it.
    pub(super) symbolic: Option<Symbolic>,
    /// How many times a symbolic trace was computed (each robot and gravity setting once).
    pub(super) symbolic_runs: usize,
    /// The lessons in the user's language (`LANG`), and why there are none if they did not load.
    pub(super) lessons: Vec<Lesson>,
    pub(super) lessons_error: Option<String>,
    /// The lesson shown beside the step pane.
    pub(super) lesson: Option<OpenLesson>,
    pub(super) view: View,
    /// Arrow keys turn the view instead of stepping.
    pub(super) view_mode: bool,
    pub(super) overlay: Overlay,
    /// Lines scrolled in the step pane, columns in the table, lines in the overlay.
    pub(super) scroll_step: u16,
    pub(super) scroll_table: i32,
    pub(super) scroll_overlay: u16,
    /// A one-line message for the status bar, until the next action.
    pub(super) notice: Option<String>,
    /// The language of every word on screen.
    pub(super) lang: Lang,
    pub(super) theme: ThemeName,
    /// `NO_COLOR` is set: highlights by reverse video.
    pub(super) no_color: bool,
    /// The arm alone on the screen (`a`).
    pub(super) arm_only: bool,
    /// Auto-play, one step every `play_seconds`.
    pub(super) playing: bool,
    pub(super) play_seconds: f64,
    /// Quiz mode: a step shows its formula first, its numbers after the next →.
    pub(super) quiz: bool,
    pub(super) revealed: bool,
    /// The parameters as the robot file gives them, before `--set` and the editor.
    pub(super) file_parameters: Vec<(String, f64)>,
    /// The commands `x` printed, written to stdout when the stepper ends.
    pub(super) commands: Vec<String>,
    /// q, q̇, q̈ of each joint as a person wrote them (robot file, `--q …`, editor, lesson):
    /// `x` writes a value so while its text still reads as it (see [`App::command`]).
    pub(super) written: Written,
    /// The plot view (`t`), when open.
    pub(super) plot: Option<PlotView>,
    /// The plot's goal pose q*, once set in the editor.
    pub(super) goal: Option<Vec<f64>>,
}

impl App {
    /// The same stepper in `lang`: every word on screen and the lessons.
    pub fn with_lang(mut self, lang: Lang) -> App {
        self.lang = lang;
        for e in &mut self.entries {
            e.label = describe(&e.model, lang);
        }
        match lessons_in(lang.code()) {
            Ok(l) => (self.lessons, self.lessons_error) = (l, None),
            Err(e) => (self.lessons, self.lessons_error) = (Vec::new(), Some(e.to_string())),
        }
        self
    }

    /// The same stepper with these lessons instead of the bundled ones (none: "no lessons").
    pub fn with_lessons(mut self, lessons: Vec<Lesson>) -> App {
        (self.lessons, self.lessons_error) = (lessons, None);
        self
    }

    /// The same stepper in colour theme `theme`.
    pub fn with_theme(mut self, theme: ThemeName) -> App {
        self.theme = theme;
        self
    }

    /// The same stepper with highlights by reverse video only (as under `NO_COLOR`), or not.
    pub fn with_no_color(mut self, no_color: bool) -> App {
        self.no_color = no_color;
        self
    }

    /// The colours of the screen.
    pub fn colors(&self) -> Theme {
        Theme::of(self.theme, self.no_color)
    }

    /// A message in the stepper's language.
    pub fn text(&self, msg: &Msg) -> String {
        msg.text(self.lang)
    }

    /// The stepper on the first of `robots` (default `planar2r`) with the command line's state
    /// flags. Every robot of the picker is loaded here, once.
    ///
    /// # Errors
    /// The robot does not load, or a flag is malformed (the messages of `nelab trace`).
    pub fn new(robots: &[String], inputs: &Inputs) -> Result<App, StartError> {
        let first = robots.first().map_or(DEFAULT, String::as_str);
        let mut sources: Vec<String> = BUNDLED.iter().map(|(id, _)| (*id).to_string()).collect();
        for r in robots {
            if !sources.contains(r) {
                sources.push(r.clone());
            }
        }
        let current = sources.iter().position(|s| s == first).unwrap_or(0);
        let entries: Vec<Entry> = sources.iter().map(|source| Entry::load(source, Lang::default())).collect();
        let file = entries[current].model.clone()?;
        let file_parameters = file.parameters.iter().map(|p| (p.name.clone(), p.value)).collect();
        let mut written = Written::of(&file);
        if !inputs.deg {
            for (k, text) in [&inputs.q, &inputs.qd, &inputs.qdd].into_iter().enumerate() {
                if let Some(text) = text {
                    written.0[k] =
                        top_level_commas(text).0.into_iter().map(|(_, t)| Some(t.trim().to_string())).collect();
                }
            }
        }
        let bench = Workbench::new(file, inputs)?;
        let lang = Lang::detect(None);
        let (lessons, lessons_error) = match lessons_in(lang.code()) {
            Ok(l) => (l, None),
            Err(e) => (Vec::new(), Some(e.to_string())),
        };
        let view = Preset::suited_to(bench.poses()).view();
        Ok(App {
            running: true,
            entries,
            current,
            bench,
            degrees: inputs.deg,
            cursor: 0,
            mode: Mode::Numeric,
            symbolic: None,
            symbolic_runs: 0,
            lessons,
            lessons_error,
            lesson: None,
            view,
            view_mode: false,
            overlay: Overlay::None,
            scroll_step: 0,
            scroll_table: 0,
            scroll_overlay: 0,
            notice: None,
            lang,
            theme: ThemeName::Dark,
            no_color: std::env::var_os("NO_COLOR").is_some_and(|v| !v.is_empty()),
            arm_only: false,
            playing: false,
            play_seconds: PLAY_SECONDS,
            quiz: false,
            revealed: false,
            file_parameters,
            commands: Vec::new(),
            written,
            plot: None,
            goal: None,
        })
    }

    /// The robot model: the file with `--set` and edited parameters applied.
    pub fn model(&self) -> &RobotModel {
        self.bench.model()
    }

    /// The numeric arm as the recursion ran it (gravity zero when it is off).
    pub fn robot(&self) -> &Robot<f64> {
        self.bench.robot()
    }

    /// q, q̇, q̈ the recursion ran on.
    pub fn state(&self) -> &JointState<f64> {
        self.bench.state()
    }

    /// The recursion's every step for [`App::robot`] in [`App::state`].
    pub fn trace(&self) -> &Trace<f64> {
        self.bench.trace()
    }

    /// Frames {0} … {n} in the base frame, for the drawing.
    pub fn poses(&self) -> &[Pose<f64>] {
        self.bench.poses()
    }

    /// Gravity is on (`g` toggles it).
    pub fn gravity_on(&self) -> bool {
        self.bench.gravity_on()
    }

    /// Until [`Action::Quit`].
    pub fn running(&self) -> bool {
        self.running
    }

    /// The robot picker's list: bundled robots, then files from the command line.
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }

    /// The entry of the robot shown.
    pub fn current(&self) -> usize {
        self.current
    }

    /// The index of the current step in [`App::trace`]'s steps.
    pub fn cursor(&self) -> usize {
        self.cursor
    }

    /// Numbers or closed forms.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// The symbolic trace of the current robot and gravity, once symbolic mode asked for it.
    pub fn symbolic(&self) -> Option<&Symbolic> {
        self.symbolic.as_ref()
    }

    /// How many times a symbolic trace was computed since the stepper started.
    pub fn symbolic_runs(&self) -> usize {
        self.symbolic_runs
    }

    /// The lessons in the stepper's language.
    pub fn lessons(&self) -> &[Lesson] {
        &self.lessons
    }

    /// The lesson shown beside the step pane.
    pub fn lesson(&self) -> Option<OpenLesson> {
        self.lesson
    }

    /// Where the arm view's camera looks from.
    pub fn view(&self) -> View {
        self.view
    }

    /// Arrow keys turn the view instead of stepping.
    pub fn view_mode(&self) -> bool {
        self.view_mode
    }

    /// Lines scrolled in the step pane.
    pub fn scroll_step(&self) -> u16 {
        self.scroll_step
    }

    /// Columns scrolled in the table.
    pub fn scroll_table(&self) -> i32 {
        self.scroll_table
    }

    /// Lines scrolled in the overlay.
    pub fn scroll_overlay(&self) -> u16 {
        self.scroll_overlay
    }

    /// What covers part of the screen and takes the keys.
    pub fn overlay(&self) -> &Overlay {
        &self.overlay
    }

    /// The one-line message of the status bar, until the next action.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref()
    }

    /// The language of every word on screen.
    pub fn lang(&self) -> Lang {
        self.lang
    }

    /// The colour theme.
    pub fn theme(&self) -> ThemeName {
        self.theme
    }

    /// The arm alone on the screen (`a`).
    pub fn arm_only(&self) -> bool {
        self.arm_only
    }

    /// Auto-play is on.
    pub fn playing(&self) -> bool {
        self.playing
    }

    /// Auto-play's interval, in seconds.
    pub fn play_seconds(&self) -> f64 {
        self.play_seconds
    }

    /// Quiz mode: a step shows its formula first, its numbers after the next →.
    pub fn quiz(&self) -> bool {
        self.quiz
    }

    /// The commands `x` printed, written to stdout when the stepper ends.
    pub fn commands(&self) -> &[String] {
        &self.commands
    }

    /// The plot view (`t`), when open.
    pub fn plot(&self) -> Option<&PlotView> {
        self.plot.as_ref()
    }

    /// The plot's goal pose q*, once set in the editor.
    pub fn goal(&self) -> Option<&[f64]> {
        self.goal.as_deref()
    }

    /// The step the stepper stands on.
    pub fn step(&self) -> Option<&Step<f64>> {
        self.trace().steps.get(self.cursor)
    }

    /// The number of joints n.
    pub fn dof(&self) -> usize {
        self.robot().dof()
    }

    /// The editor's fields, in order: q, q̇, q̈ per joint, then the parameters.
    pub fn fields(&self) -> Vec<Field> {
        let n = self.dof();
        (0..n)
            .map(Field::Q)
            .chain((0..n).map(Field::Qd))
            .chain((0..n).map(Field::Qdd))
            .chain((0..self.model().parameters.len()).map(Field::Parameter))
            .chain((0..n).map(Field::Goal))
            .collect()
    }

    /// A field's name as on the board (`q₁`, `q̇₂`, `l1`) and its unit note.
    pub fn field_name(&self, field: Field) -> String {
        let unit = |k: usize| match self.model().links.get(k).map(|l| l.joint) {
            Some(JointKind::Revolute) if self.degrees => " (°)",
            _ => "",
        };
        match field {
            Field::Q(k) => format!("q{}{}", format::sub(k + 1), unit(k)),
            Field::Qd(k) => format!("q̇{}{}", format::sub(k + 1), unit(k)),
            Field::Qdd(k) => format!("q̈{}{}", format::sub(k + 1), unit(k)),
            Field::Parameter(p) => self.model().parameters.get(p).map(|p| p.name.clone()).unwrap_or_default(),
            Field::Goal(k) => format!("q{}*{}", format::sub(k + 1), unit(k)),
        }
    }

    /// A field's current value, in the unit it is edited in.
    pub fn field_value(&self, field: Field) -> f64 {
        let shown = |k: usize, v: f64| match self.model().links.get(k).map(|l| l.joint) {
            Some(JointKind::Revolute) if self.degrees => v.to_degrees(),
            _ => v,
        };
        let at = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(f64::NAN);
        match field {
            Field::Q(k) => shown(k, at(&self.state().q, k)),
            Field::Qd(k) => shown(k, at(&self.state().qd, k)),
            Field::Qdd(k) => shown(k, at(&self.state().qdd, k)),
            Field::Parameter(p) => self.model().parameters.get(p).map_or(f64::NAN, |p| p.value),
            Field::Goal(k) => shown(k, at(&self.goal.clone().unwrap_or_else(|| plot::default_goal(self)), k)),
        }
    }

    /// The gravity the robot has when gravity is on (the file's, or `--gravity`).
    pub fn gravity(&self) -> Vector3<f64> {
        self.bench.gravity()
    }

    /// The cursor stays on a step of the trace after it ran again.
    fn recomputed(&mut self) {
        self.cursor = self.cursor.min(self.trace().steps.len().saturating_sub(1));
    }

    /// Puts the arm in `state` and runs the recursion again.
    pub(crate) fn set_state(&mut self, state: JointState<f64>) {
        self.bench.set_state(state);
        self.recomputed();
    }

    /// Changes the state in place and runs the recursion again.
    fn edit_state(&mut self, edit: impl FnOnce(&mut JointState<f64>)) {
        self.bench.edit_state(edit);
        self.recomputed();
    }

    /// Samples the open plot view again (new goal, parameters or gravity), from the same start.
    fn refresh_plot(&mut self) {
        if let Some(view) = self.plot.take() {
            self.plot = PlotView::from_start(self, view.path.at(0.0).q).map(|v| PlotView {
                cursor: view.cursor,
                joint: view.joint,
                ..v
            });
            if let Some(v) = &self.plot {
                self.set_state(v.path.at(v.time()));
            }
        }
    }

    /// (phase, link) of step k: the iteration it belongs to (all of the initialization is one).
    fn group(&self, k: usize) -> Option<(Phase, usize)> {
        self.trace().steps.get(k).map(|s| (s.phase, if s.phase == Phase::Init { 0 } else { s.link }))
    }

    fn group_start(&self, k: usize) -> usize {
        let g = self.group(k);
        let mut s = k;
        while s > 0 && self.group(s - 1) == g {
            s -= 1;
        }
        s
    }

    fn last(&self) -> usize {
        self.trace().steps.len().saturating_sub(1)
    }

    fn go(&mut self, k: usize) {
        let k = k.min(self.last());
        if k != self.cursor {
            self.revealed = false;
        }
        self.cursor = k;
        self.scroll_step = 0;
        self.scroll_table = 0;
    }

    fn load(&mut self, entry: usize) -> Result<(), String> {
        let loaded = self.entries.get(entry).map(|e| e.model.clone()).ok_or("no such entry")?;
        let model = loaded.map_err(|e| e.text(self.lang))?;
        self.install(entry, model, None);
        Ok(())
    }

    /// Puts `model` (the robot of `entry`) on the screen in `state` (else its default state).
    fn install(&mut self, entry: usize, model: RobotModel, state: Option<JointState<f64>>) {
        self.written = Written::of(&model);
        let state = state.unwrap_or_else(|| model.default_state());
        self.file_parameters = model.parameters.iter().map(|p| (p.name.clone(), p.value)).collect();
        self.bench = Workbench::at(model, state);
        self.current = entry;
        self.cursor = 0;
        self.plot = None;
        self.goal = None;
        self.view = Preset::suited_to(self.poses()).view();
        self.go(0);
        self.symbolic = None;
        if self.mode == Mode::Symbolic && !self.refresh_symbolic() {
            self.mode = Mode::Numeric;
        }
    }

    /// The entry of a robot source, added to the picker's list if it is not there (every
    /// bundled robot is listed, so what is added is a name that is not one: no file is read).
    fn entry_of(&mut self, source: &str) -> usize {
        if let Some(k) = self.entries.iter().position(|e| e.source == source) {
            return k;
        }
        let model = bundled(source);
        self.entries.push(Entry { label: describe(&model, self.lang), source: source.to_string(), model });
        self.entries.len() - 1
    }

    /// Computes the symbolic trace if it is not there and the arm is small enough; whether
    /// there is one now.
    fn refresh_symbolic(&mut self) -> bool {
        if self.dof() > SYMBOLIC_LINKS {
            self.symbolic = None;
            return false;
        }
        if self.symbolic.is_none() {
            self.symbolic = Some(Symbolic::new(&self.bench));
            self.symbolic_runs += 1;
        }
        true
    }

    /// Why symbolic mode is refused for this arm, and what to run instead.
    pub fn symbolic_refusal(&self) -> String {
        self.text(&Msg::SymbolicRefused {
            max: SYMBOLIC_LINKS,
            robot: &self.model().id,
            links: self.dof(),
            source: self.source(),
        })
    }

    /// What the robot was loaded from (a bundled id or a path).
    pub fn source(&self) -> &str {
        self.entries.get(self.current).map_or(self.model().id.as_str(), |e| e.source.as_str())
    }

    /// A slider's range for `field`, in SI units: q within `qlim` (else ±π rad, ±1 m), q̇
    /// within ±π rad/s (±1 m/s), q̈ within ±2π rad/s² (±2 m/s²).
    pub fn slider_range(&self, field: Field) -> (f64, f64) {
        let kind = |k: usize| self.model().links.get(k).map_or(JointKind::Revolute, |l| l.joint);
        let sym = |revolute: f64, prismatic: f64, k: usize| {
            let r = if kind(k) == JointKind::Revolute { revolute } else { prismatic };
            (-r, r)
        };
        let pi = std::f64::consts::PI;
        match field {
            Field::Q(k) => self.model().links.get(k).and_then(|l| l.qlim).unwrap_or_else(|| sym(pi, 1.0, k)),
            Field::Qd(k) => sym(pi, 1.0, k),
            Field::Qdd(k) => sym(2.0 * pi, 2.0, k),
            Field::Parameter(_) | Field::Goal(_) => (f64::NEG_INFINITY, f64::INFINITY),
        }
    }

    /// A joint value in SI units.
    fn joint_value(&self, field: Field) -> Option<f64> {
        match field {
            Field::Q(k) => self.state().q.get(k).copied(),
            Field::Qd(k) => self.state().qd.get(k).copied(),
            Field::Qdd(k) => self.state().qdd.get(k).copied(),
            Field::Parameter(_) | Field::Goal(_) => None,
        }
    }

    /// Sets a joint value (SI units) and runs the recursion again.
    fn set_joint_value(&mut self, field: Field, value: f64) {
        self.edit_state(|state| {
            let slot = match field {
                Field::Q(k) => state.q.get_mut(k),
                Field::Qd(k) => state.qd.get_mut(k),
                Field::Qdd(k) => state.qdd.get_mut(k),
                Field::Parameter(_) | Field::Goal(_) => None,
            };
            if let Some(v) = slot {
                *v = value;
            }
        });
    }

    /// Moves a slider by a step of its range (a tenth of one when `fine`), kept within the range.
    fn slide(&mut self, field: Field, direction: i8, fine: bool) {
        let (lo, hi) = self.slider_range(field);
        let Some(v) = self.joint_value(field) else { return };
        let step = (hi - lo) / SLIDER_STEPS / if fine { 10.0 } else { 1.0 };
        let moved = (v + f64::from(direction) * step).clamp(lo.min(v), hi.max(v));
        // A value outside the range (typed in the editor) moves back towards it, never further out.
        let moved = if (lo..=hi).contains(&v) { moved.clamp(lo, hi) } else { moved };
        // The value the slider shows is the value the arm gets (so `x` writes those digits).
        let shown = format::number(moved).parse().unwrap_or(moved);
        let shown = if (lo.min(v)..=hi.max(v)).contains(&shown) { shown } else { moved };
        self.set_joint_value(field, shown);
    }

    /// The joints whose q lies outside their `qlim`: (field name, value, range) as shown.
    pub fn outside_limits(&self) -> Vec<(String, f64, (f64, f64))> {
        self.model()
            .outside_limits(&self.state().q)
            .into_iter()
            .map(|(k, q, range)| (self.field_name(Field::Q(k)), q, range))
            .collect()
    }

    /// What differs from the robot file: edited or `--set` parameters, gravity, tip loads.
    pub fn changes(&self) -> Vec<String> {
        let mut out: Vec<String> = self
            .model()
            .parameters
            .iter()
            .filter(|p| self.file_parameters.iter().find(|(n, _)| *n == p.name).is_none_or(|(_, v)| *v != p.value))
            .map(|p| format!("{} = {}", p.name, format::number(p.value)))
            .collect();
        let loads = self.bench.loads();
        for (name, load) in [("g⃗", &loads.gravity), ("f_tip", &loads.tip_force), ("n_tip", &loads.tip_moment)] {
            if let Some(l) = load {
                out.push(format!("{name} = {}", format::list(l.value.as_slice())));
            }
        }
        out
    }

    /// The `nelab trace …` command that reproduces the robot, state and parameters on screen.
    /// A joint value is written as a person wrote it (`pi/6`) while that text still reads as
    /// exactly the value; else as the screen shows it when those digits read back exactly; else
    /// with the shortest digits that do (Rust's `f64` display), so the command always runs the
    /// same trace as the screen.
    pub fn command(&self) -> String {
        let state = self.state();
        let list = |which: usize, v: &[f64]| {
            let texts = &self.written.0[which];
            let word = v
                .iter()
                .enumerate()
                .map(|(k, &x)| {
                    let digits = exact_number(x);
                    match texts.get(k).and_then(Option::as_deref) {
                        // `3/10` from a file reads better as `0.3`; `pi/6` and `1/3` as they are.
                        Some(t)
                            if !self.degrees
                                && (t.contains(char::is_alphabetic) || digits.len() > t.len())
                                && number(t, self.model()).is_ok_and(|y| y == x) =>
                        {
                            t.to_string()
                        }
                        _ => digits,
                    }
                })
                .collect::<Vec<_>>()
                .join(",");
            shell_word(&word)
        };
        let mut cmd = format!(
            "nelab trace {} --q {} --qd {} --qdd {}",
            shell_word(self.source()),
            list(0, &state.q),
            list(1, &state.qd),
            list(2, &state.qdd)
        );
        for p in &self.model().parameters {
            if self.file_parameters.iter().find(|(n, _)| *n == p.name).is_none_or(|(_, v)| *v != p.value) {
                cmd.push_str(&format!(" --set {}={}", shell_word(&p.name), exact_number(p.value)));
            }
        }
        let Loads { gravity, tip_force, tip_moment } = self.bench.loads();
        let value = |l: &Option<crate::workbench::Load>| l.as_ref().map(|l| l.value);
        let gravity = if self.gravity_on() { value(gravity) } else { Some(Vector3::zeros()) };
        for (flag, v) in
            [("--gravity", gravity), ("--tip-force", value(tip_force)), ("--tip-moment", value(tip_moment))]
        {
            if let Some(v) = v {
                let v: Vec<String> = v.iter().map(|&x| exact_number(x)).collect();
                cmd.push_str(&format!(" {flag} {}", shell_word(&v.join(","))));
            }
        }
        cmd
    }

    /// Whether the current step's numbers are hidden (quiz mode, not yet revealed).
    pub fn hidden(&self) -> bool {
        self.quiz && !self.revealed
    }

    /// The open lesson and the lesson step it stands on.
    pub fn open_lesson(&self) -> Option<(&Lesson, OpenLesson)> {
        let open = self.lesson?;
        Some((self.lessons.get(open.index)?, open))
    }

    /// Opens lesson `index` at its first step.
    fn start_lesson(&mut self, index: usize) {
        let Some(l) = self.lessons.get(index) else { return };
        let (robot, steps) = (l.robot.clone(), l.steps.len());
        self.lesson = Some(OpenLesson { index, step: 0, scroll: 0 });
        if steps > 0 {
            self.lesson_step(0);
            return;
        }
        let current = self.entries.get(self.current).map(|e| e.source.clone());
        if current.as_deref() != Some(robot.as_str()) {
            let entry = self.entry_of(&robot);
            if let Err(why) = self.load(entry) {
                self.notice = Some(self.text(&Msg::LessonRobot { robot: &robot, why: &why }));
                return;
            }
        }
        self.notice = Some(self.text(&Msg::LessonNoStepsRead));
    }

    /// Takes the stepper to step `k` of the open lesson: its robot (loaded if it is another),
    /// its state (the robot's default where it gives none) and the step of the trace it names.
    fn lesson_step(&mut self, k: usize) {
        let Some((l, open)) = self.open_lesson() else { return };
        let Some(step) = l.steps.get(k).cloned() else { return };
        let robot = step.robot.clone().unwrap_or_else(|| l.robot.clone());
        let n = l.steps.len();
        self.lesson = Some(OpenLesson { step: k, scroll: 0, ..open });
        if let Err(why) = self.show_lesson_step(&step, &robot) {
            self.notice = Some(self.text(&Msg::LessonStepFailed { k: k + 1, n, why: &why }));
        }
    }

    /// [`App::lesson_step`]'s work: nothing changes unless the robot, the state and the step
    /// are all found.
    fn show_lesson_step(&mut self, step: &LessonStep, robot: &str) -> Result<(), String> {
        let target = lesson::target(step);
        let current = self.entries.get(self.current).map(|e| e.source.clone());
        let model = if current.as_deref() == Some(robot) {
            None
        } else {
            let listed = self.entries.iter().find(|e| e.source == robot).map(|e| e.model.clone());
            let loaded = listed.unwrap_or_else(|| bundled(robot));
            Some(loaded.map_err(|e| self.text(&Msg::RobotFailed { robot, why: &e.text(self.lang) }))?)
        };
        let on = model.as_ref().unwrap_or(self.model());
        let mut written = Written::of(on);
        let state = lesson::state(step, on, self.lang, &mut written)?;
        let mode = self.mode;
        if let Some(model) = model {
            let entry = self.entry_of(robot);
            self.install(entry, model, Some(state));
            self.notice = Some(
                self.text(&Msg::StepOnRobot { name: &self.model().name.text(self.lang), robot: &self.model().id }),
            );
        } else {
            self.set_state(state);
        }
        if mode == Mode::Symbolic && self.mode == Mode::Numeric {
            self.notice = Some(self.symbolic_refusal());
        }
        let at = self.trace().position(target).ok_or_else(|| {
            let StepId { phase, link, quantity } = target;
            self.text(&Msg::NoSuchStep { robot: &self.model().id, phase, i: link, quantity: quantity.name() })
        })?;
        self.go(at);
        self.written = written;
        Ok(())
    }

    /// Applies the editor's input to its field: refused (with the reason) or the recursion runs again.
    fn commit(&mut self) -> Result<(), String> {
        let Overlay::Editor(editor) = &self.overlay else { return Ok(()) };
        let text = editor.input.trim().to_string();
        if text.is_empty() {
            return Ok(());
        }
        let fields = self.fields();
        let Some(&field) = fields.get(editor.selected) else { return Ok(()) };
        if let Some(e) = self.editor_mut() {
            e.parses += 1;
        }
        let value = evaluate(&text, self.model(), self.lang)?;
        let name = self.field_name(field);
        match field {
            Field::Q(k) => self.written.set(0, k, &text),
            Field::Qd(k) => self.written.set(1, k, &text),
            Field::Qdd(k) => self.written.set(2, k, &text),
            Field::Parameter(_) | Field::Goal(_) => {}
        }
        let radians = |k: usize, v: f64| match self.model().links.get(k).map(|l| l.joint) {
            Some(JointKind::Revolute) if self.degrees => v.to_radians(),
            _ => v,
        };
        match field {
            Field::Q(k) => {
                let v = radians(k, value);
                self.edit_state(|s| s.q[k] = v);
            }
            Field::Qd(k) => {
                let v = radians(k, value);
                self.edit_state(|s| s.qd[k] = v);
            }
            Field::Qdd(k) => {
                let v = radians(k, value);
                self.edit_state(|s| s.qdd[k] = v);
            }
            Field::Parameter(p) => {
                let mut model = self.model().clone();
                let pname = model.parameters[p].name.clone();
                model.set_parameter(&pname, value).map_err(|e| e.to_string())?;
                model.check_physics().map_err(|(link, why)| {
                    let mass = model.numeric().links.get(link - 1).map_or(0.0, |l| *l.mass());
                    if mass.is_finite() && mass >= 0.0 {
                        self.text(&Msg::BadInertia { link, why: &self.lang.pick(&why) })
                    } else {
                        self.text(&Msg::NegativeMass { link, mass: &format::number(mass) })
                    }
                })?;
                self.bench.set_model(model);
                self.recomputed();
            }
            Field::Goal(k) => {
                let mut goal = self.goal.clone().unwrap_or_else(|| plot::default_goal(self));
                goal[k] = radians(k, value);
                self.goal = Some(goal);
            }
        }
        let (value, tau) = (format::number(value), format::list(&self.trace().tau));
        self.refresh_plot();
        self.notice = Some(self.text(&Msg::Applied { name: &name, value: &value, tau: &tau }));
        Ok(())
    }

    fn editor_mut(&mut self) -> Option<&mut Editor> {
        match &mut self.overlay {
            Overlay::Editor(e) => Some(e),
            _ => None,
        }
    }

    /// Commits the input, then moves the selection by `delta` fields. A refused input stays,
    /// with its reason, until the next move, which drops it and moves on.
    fn move_field(&mut self, delta: isize) {
        let count = self.fields().len();
        let refused = self.editor_mut().is_some_and(|e| e.error.is_some());
        match if refused { Ok(()) } else { self.commit() } {
            Ok(()) => {
                if let Some(e) = self.editor_mut() {
                    e.selected = e.selected.saturating_add_signed(delta).min(count.saturating_sub(1));
                    e.input.clear();
                    e.error = None;
                }
            }
            Err(why) => {
                if let Some(e) = self.editor_mut() {
                    e.error = Some(why);
                }
            }
        }
    }
}

/// A text typed in the editor (or a lesson's front matter): a [`number`] read against the
/// model's parameters, its error in the stepper's language.
///
/// # Errors
/// The parser's message (with a caret under the place), an unknown name, a value that is not finite.
pub(super) fn evaluate(text: &str, model: &RobotModel, lang: Lang) -> Result<f64, String> {
    number(text, model).map_err(|e| match (e, lang) {
        // The parser speaks English: in Portuguese, where it stops, with the caret under it.
        (NumberError::Syntax(e), Lang::Pt | Lang::Xx) => {
            let caret = " ".repeat(e.at);
            format!("{}\n  {}\n  {caret}^", Msg::SyntaxAt { at: e.at + 1 }.text(lang), e.input)
        }
        (NumberError::Syntax(e), Lang::En) => e.to_string(),
        (NumberError::Undefined { why, .. }, _) => why.to_string(),
        (NumberError::NotFinite { text, value }, _) => {
            Msg::NotFinite { text: &text, value: &value.to_string() }.text(lang)
        }
    })
}

/// q, q̇, q̈ of each joint as written (`written.0[0][k]`: qₖ₊₁'s text), `None` where a
/// value was never typed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Written(pub [Vec<Option<String>>; 3]);

impl Written {
    /// The robot file's `[state]` as plain expressions (`pi/6`), else nothing written.
    fn of(model: &RobotModel) -> Written {
        let texts = |v: &[Expr]| v.iter().map(|e| Some(crate::symbolic::form(e).plain())).collect();
        model.state.as_ref().map_or_else(Written::default, |s| Written([texts(&s.q), texts(&s.qd), texts(&s.qdd)]))
    }

    /// Joint `k`'s value of q (`which` 0), q̇ (1) or q̈ (2) was written `text`.
    pub(super) fn set(&mut self, which: usize, k: usize, text: &str) {
        let Some(values) = self.0.get_mut(which) else { return };
        if values.len() <= k {
            values.resize(k + 1, None);
        }
        values[k] = Some(text.to_string());
    }
}

/// `x` as the screen shows it ([`format::number`]) when that reads back as exactly `x`, else
/// the shortest decimal that does.
fn exact_number(x: f64) -> String {
    let shown = format::number(x);
    if shown.parse::<f64>().is_ok_and(|y| y == x) { shown } else { x.to_string() }
}

/// Why the stepper does not start: the robot does not load, or a typed value is refused.
#[derive(Debug, thiserror::Error)]
pub enum StartError {
    /// The robot does not load.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// A typed value (q, q̇, q̈, a parameter) is refused.
    #[error(transparent)]
    Input(#[from] InputError),
}

/// `word` as one shell word: as it is when it is plain, else in single quotes.
fn shell_word(word: &str) -> String {
    if !word.is_empty() && word.chars().all(|c| c.is_ascii_alphanumeric() || "_-./=+,:".contains(c)) {
        word.to_string()
    } else {
        format!("'{}'", word.replace('\'', r"'\''"))
    }
}

/// A picker line for a loaded robot source.
fn describe(loaded: &Result<RobotModel, RobotError>, lang: Lang) -> String {
    match loaded {
        Ok(m) => format!("{} · {} · {}", m.name, m.joints(), Msg::Convention(m.convention).text(lang)),
        Err(e) => Msg::DoesNotLoad { why: e.text(lang).lines().next().unwrap_or_default() }.text(lang),
    }
}

/// Applies one action. The only place the app changes.
pub fn update(app: &mut App, action: Action) {
    if action != Action::Tick {
        app.notice = None;
    }
    match &app.overlay {
        Overlay::Help => return update_help(app, &action),
        Overlay::Picker { .. } => return update_picker(app, &action),
        Overlay::Editor(_) => return update_editor(app, &action),
        Overlay::Lessons { .. } => return update_lessons(app, &action),
        Overlay::Pose { .. } => return update_pose(app, action),
        Overlay::None => {}
    }
    match action {
        Action::Next if app.hidden() => app.revealed = true,
        Action::Next => app.go(app.cursor + 1),
        Action::Tick => {
            if app.hidden() {
                app.revealed = true;
            } else if app.cursor < app.last() {
                app.go(app.cursor + 1);
            } else {
                app.playing = false;
            }
        }
        Action::TogglePlay => {
            app.playing = !app.playing;
            let seconds = format::number(app.play_seconds);
            app.notice = Some(if app.playing {
                if app.cursor == app.last() {
                    app.go(0);
                }
                app.text(&Msg::PlayStarted { seconds: &seconds })
            } else {
                app.text(&Msg::PlayStopped)
            });
        }
        Action::Faster | Action::Slower => {
            let factor = if action == Action::Faster { 0.5 } else { 2.0 };
            app.play_seconds = (app.play_seconds * factor).clamp(PLAY_FASTEST, PLAY_SLOWEST);
            app.notice = Some(app.text(&Msg::PlaySpeed { seconds: &format::number(app.play_seconds) }));
        }
        Action::ToggleQuiz => {
            app.quiz = !app.quiz;
            app.revealed = false;
            app.notice = Some(app.text(&Msg::QuizToggled { on: app.quiz }));
        }
        Action::PrintCommand => {
            let command = app.command();
            app.notice = Some(app.text(&Msg::Command { command: &command }));
            app.commands.push(command);
        }
        Action::ToggleArmOnly => app.arm_only = !app.arm_only,
        Action::CycleTheme => {
            app.theme = app.theme.next();
            app.notice = Some(app.text(&Msg::Theme { name: &app.theme.to_string() }));
        }
        Action::Pose => {
            app.overlay = Overlay::Pose { selected: 0 };
            app.scroll_overlay = 0;
        }
        Action::Previous => app.go(app.cursor.saturating_sub(1)),
        Action::NextLink => {
            let g = app.group(app.cursor);
            let next = (app.cursor + 1..app.trace().steps.len()).find(|&k| app.group(k) != g);
            app.go(next.unwrap_or(app.last()));
        }
        Action::PreviousLink => {
            let start = app.group_start(app.cursor);
            let target = if start < app.cursor || start == 0 { start } else { app.group_start(start - 1) };
            app.go(target);
        }
        Action::First => app.go(0),
        Action::Last => app.go(app.last()),
        Action::Help => {
            app.overlay = Overlay::Help;
            app.scroll_overlay = 0;
        }
        Action::Picker => {
            app.overlay = Overlay::Picker { selected: app.current, error: None };
            app.scroll_overlay = 0;
        }
        Action::Edit => {
            app.overlay = Overlay::Editor(Editor::default());
            app.scroll_overlay = 0;
        }
        Action::ToggleMode if app.mode == Mode::Symbolic => app.mode = Mode::Numeric,
        Action::ToggleMode => {
            if app.refresh_symbolic() {
                app.mode = Mode::Symbolic;
                app.notice = Some(app.text(&Msg::SymbolicOn));
            } else {
                app.notice = Some(app.symbolic_refusal());
            }
        }
        Action::Lessons if app.lesson.is_some() => app.lesson = None,
        Action::Lessons => match (&app.lessons_error, app.lessons.is_empty()) {
            (Some(why), _) => app.notice = Some(app.text(&Msg::LessonsDoNotLoad { why })),
            (None, true) => app.notice = Some(app.text(&Msg::NoLessons)),
            (None, false) => {
                app.overlay = Overlay::Lessons { selected: app.lesson.map_or(0, |l| l.index) };
                app.scroll_overlay = 0;
            }
        },
        Action::LessonNext | Action::LessonPrevious => {
            if let Some((l, open)) = app.open_lesson() {
                let count = l.steps.len();
                let next = if action == Action::LessonNext { open.step + 1 } else { open.step.wrapping_sub(1) };
                if next < count {
                    app.lesson_step(next);
                } else if count == 0 {
                    app.notice = Some(app.text(&Msg::LessonNoSteps));
                } else if action == Action::LessonNext {
                    app.notice = Some(app.text(&Msg::LessonLast { count }));
                } else {
                    app.notice = Some(app.text(&Msg::LessonFirst));
                }
            }
        }
        Action::ToggleGravity => {
            app.bench.set_gravity_on(!app.gravity_on());
            app.recomputed();
            app.symbolic = None;
            if app.mode == Mode::Symbolic {
                app.refresh_symbolic();
            }
            let tau = format::list(&app.trace().tau);
            app.refresh_plot();
            app.notice = Some(app.text(&Msg::GravityToggled { on: app.gravity_on(), tau: &tau }));
        }
        Action::ToggleViewMode => app.view_mode = !app.view_mode,
        Action::Turn { azimuth, elevation } => {
            app.view = app.view.turned(azimuth, elevation);
        }
        Action::Preset(p) => app.view = p.view(),
        Action::Scroll(Scroll::Step, d) => app.scroll_step = app.scroll_step.saturating_add_signed(clamp16(d)),
        Action::Scroll(Scroll::Table, d) => app.scroll_table = app.scroll_table.saturating_add(d),
        Action::Close if app.view_mode => app.view_mode = false,
        Action::Close if app.arm_only => app.arm_only = false,
        Action::Close if app.lesson.is_some() => app.lesson = None,
        Action::Close if app.playing => app.playing = false,
        Action::Close => app.notice = Some(app.text(&Msg::NothingToClose)),
        Action::Scroll(Scroll::Lesson, d) => {
            if let Some(open) = &mut app.lesson {
                open.scroll = open.scroll.saturating_add_signed(clamp16(d));
            }
        }
        Action::Quit => app.running = false,
        Action::Plot | Action::PlotCursor(_) | Action::PlotJoint(_) => plot::update_plot(app, &action),
        Action::Scroll(Scroll::Overlay, _)
        | Action::Up
        | Action::Down
        | Action::Confirm
        | Action::Input(_)
        | Action::Backspace
        | Action::ClearInput
        | Action::Slide { .. }
        | Action::Suspend
        | Action::Resize => {}
    }
}

/// The sliders: ↑↓ choose among q, q̇, q̈ of every joint, ←/→ move, Home/End go to the range's ends.
fn update_pose(app: &mut App, action: Action) {
    let Overlay::Pose { selected } = app.overlay else { return };
    let count = 3 * app.dof();
    let field = app.fields().get(selected).copied();
    let select = |app: &mut App, k: usize| app.overlay = Overlay::Pose { selected: k.min(count.saturating_sub(1)) };
    match action {
        Action::Up => select(app, selected.saturating_sub(1)),
        Action::Down => select(app, selected + 1),
        Action::Scroll(_, d) => select(app, selected.saturating_add_signed(d as isize)),
        Action::Slide { direction, fine } => {
            if let Some(f) = field {
                app.slide(f, direction, fine);
            }
        }
        Action::First | Action::Last => {
            if let Some(f) = field {
                let (lo, hi) = app.slider_range(f);
                app.set_joint_value(f, if action == Action::First { lo } else { hi });
            }
        }
        // Stepping and auto-play go on under the sliders.
        Action::Next | Action::Previous | Action::Tick | Action::TogglePlay => {
            app.overlay = Overlay::None;
            update(app, action);
            app.overlay = Overlay::Pose { selected };
        }
        Action::Pose | Action::Close => app.overlay = Overlay::None,
        Action::Quit => app.running = false,
        _ => {}
    }
}

fn clamp16(d: i32) -> i16 {
    i16::try_from(d.clamp(i32::from(i16::MIN), i32::from(i16::MAX))).unwrap_or(0)
}

fn update_help(app: &mut App, action: &Action) {
    match *action {
        Action::Help | Action::Close => app.overlay = Overlay::None,
        Action::Quit => app.running = false,
        Action::Scroll(_, d) => app.scroll_overlay = app.scroll_overlay.saturating_add_signed(clamp16(d)),
        Action::Up => app.scroll_overlay = app.scroll_overlay.saturating_sub(1),
        Action::Down => app.scroll_overlay = app.scroll_overlay.saturating_add(1),
        _ => {}
    }
}

fn update_picker(app: &mut App, action: &Action) {
    let Overlay::Picker { selected, .. } = &app.overlay else { return };
    let (selected, count, mode) = (*selected, app.entries.len(), app.mode);
    let select = |app: &mut App, k: usize| app.overlay = Overlay::Picker { selected: k, error: None };
    match *action {
        Action::Up => select(app, selected.saturating_sub(1)),
        Action::Down => select(app, (selected + 1).min(count.saturating_sub(1))),
        Action::Scroll(_, d) => select(app, selected.saturating_add_signed(d as isize).min(count.saturating_sub(1))),
        Action::First => select(app, 0),
        Action::Last => select(app, count.saturating_sub(1)),
        Action::Confirm => match app.load(selected) {
            Ok(()) => {
                app.overlay = Overlay::None;
                app.notice = Some(app.text(&Msg::Loaded { robot: &app.model().id }));
                if mode == Mode::Symbolic && app.mode == Mode::Numeric {
                    let why = app.symbolic_refusal();
                    app.notice = Some(app.text(&Msg::LoadedNumeric { robot: &app.model().id, why: &why }));
                }
            }
            Err(why) => app.overlay = Overlay::Picker { selected, error: Some(why) },
        },
        Action::Picker | Action::Close => app.overlay = Overlay::None,
        Action::Quit => app.running = false,
        _ => {}
    }
}

fn update_lessons(app: &mut App, action: &Action) {
    let Overlay::Lessons { selected } = app.overlay else { return };
    let last = app.lessons.len().saturating_sub(1);
    let select = |app: &mut App, k: usize| app.overlay = Overlay::Lessons { selected: k.min(last) };
    match *action {
        Action::Up => select(app, selected.saturating_sub(1)),
        Action::Down => select(app, selected + 1),
        Action::Scroll(_, d) => select(app, selected.saturating_add_signed(d as isize)),
        Action::First => select(app, 0),
        Action::Last => select(app, last),
        Action::Confirm => {
            app.overlay = Overlay::None;
            app.start_lesson(selected);
        }
        Action::Lessons | Action::Close => app.overlay = Overlay::None,
        Action::Quit => app.running = false,
        _ => {}
    }
}

fn update_editor(app: &mut App, action: &Action) {
    match *action {
        Action::Input(c) => {
            let full = TuiMsg::FieldFull { max: MAX_INPUT }.text(app.lang);
            if let Some(e) = app.editor_mut() {
                // Counting the characters is linear, but the field is short: every key is O(MAX_INPUT).
                if e.input.chars().count() < MAX_INPUT {
                    e.input.push(c);
                    e.error = None;
                } else {
                    e.error = Some(full);
                }
            }
        }
        Action::Backspace => {
            if let Some(e) = app.editor_mut() {
                e.input.pop();
                e.error = None;
            }
        }
        Action::ClearInput => {
            if let Some(e) = app.editor_mut() {
                e.input.clear();
                e.error = None;
            }
        }
        Action::Up => app.move_field(-1),
        Action::Down => app.move_field(1),
        // The wheel moves between fields only when nothing is typed: it never applies an input.
        Action::Scroll(_, d) if app.editor_mut().is_some_and(|e| e.input.is_empty()) => app.move_field(d as isize),
        Action::Confirm => match app.commit() {
            Ok(()) => {
                if let Some(e) = app.editor_mut() {
                    e.input.clear();
                    e.error = None;
                }
            }
            Err(why) => {
                if let Some(e) = app.editor_mut() {
                    e.error = Some(why);
                }
            }
        },
        Action::Close | Action::Edit => app.overlay = Overlay::None,
        Action::Quit => app.running = false,
        _ => {}
    }
}

/// The origin and orientation in {0} of the frame a step's value is expressed in
/// (Craig's tip frame {n+1} is {n} moved to the tip position).
pub fn frame_pose(app: &App, frame: usize) -> Option<(Vector3<f64>, nalgebra::Matrix3<f64>)> {
    if let Some(p) = app.poses().get(frame) {
        return Some((p.origin, p.rotation));
    }
    let last = app.poses().last()?;
    (app.robot().convention == Convention::Modified && frame == app.poses().len())
        .then(|| (last.origin + last.rotation * app.robot().tip.position, last.rotation))
}
