//! The stepper's words in English.

use crate::dynamics::{Convention, JointKind, Phase};
use crate::i18n::{HelpKey, LoadKind, Msg};

impl crate::i18n::En for Msg<'_> {
    #[expect(clippy::too_many_lines, reason = "one exhaustive match: a message missing here does not compile")]
    fn en(&self) -> String {
        match *self {
            Msg::Phase(Phase::Init) => "initialization".to_string(),
            Msg::Phase(Phase::Forward) => "forward".to_string(),
            Msg::Phase(Phase::Backward) => "backward".to_string(),
            Msg::Convention(Convention::Standard) => "standard".to_string(),
            Msg::Convention(Convention::Modified) => "modified".to_string(),
            Msg::Craig(c) => c.craig_name().to_string(),
            Msg::Dh(Convention::Standard) => "standard DH".to_string(),
            Msg::Dh(Convention::Modified) => "modified DH".to_string(),
            Msg::Joint(JointKind::Revolute) => "revolute".to_string(),
            Msg::Joint(JointKind::Prismatic) => "prismatic".to_string(),
            Msg::Numeric => "numeric".to_string(),
            Msg::Symbolic => "symbolic".to_string(),
            Msg::StepTitle { k, n } => format!(" Step {k}/{n} "),
            Msg::NoSteps => "no steps".to_string(),
            Msg::MoreBelow { lines, key } => format!(" ↓ {lines} more ({key} or wheel) "),
            Msg::MoreAbove { key } => format!(" ↑ more ({key}) "),
            Msg::Where => "where ".to_string(),
            Msg::From => "from  ".to_string(),
            Msg::BaseStill => "the base does not rotate".to_string(),
            Msg::BaseNoAngular => "nor does it accelerate angularly".to_string(),
            Msg::BaseGravity => "the base accelerates upward by g: gravity enters every link through v̇ (g toggles it)".to_string(),
            Msg::Omega { i, k } => format!("angular velocity of link {i}, in frame {{{k}}}"),
            Msg::OmegaDot { i, k } => format!("angular acceleration of link {i}, in frame {{{k}}}"),
            Msg::VDot { k } => format!("linear acceleration of the origin of frame {{{k}}}"),
            Msg::VcDot { i, k } => format!("linear acceleration of link {i}'s centre of mass, in frame {{{k}}}"),
            Msg::Inertial { i, k } => format!("resultant force on link {i} (Newton), in frame {{{k}}}"),
            Msg::EulerMoment { i, k } => {
                format!("resultant moment on link {i} about its centre of mass (Euler), in frame {{{k}}}")
            }
            Msg::HandLoad { load: LoadKind::Force, k } => {
                format!("the force the hand exerts on the environment, in frame {{{k}}}")
            }
            Msg::HandLoad { load: LoadKind::Moment, k } => {
                format!("the moment the hand exerts on the environment, about the origin of {{{k}}}, in frame {{{k}}}")
            }
            Msg::HandLoadCraig { load, k } => format!(
                                "{} the hand exerts on the environment, in {{{k}}} (parallel to {{{}}}, at the tip)",
                                load_en(load),
                                k.saturating_sub(1)
                            ),
            Msg::BaseLoad { load, k } => format!("{} the base exerts on link 1 at joint 1, in frame {{{k}}}", load_en(load)),
            Msg::JointLoad { load, i, k } => format!("{} link {} exerts on link {i} at joint {i}, in frame {{{k}}}", load_en(load), i - 1),
            Msg::TauForce { i } => format!("force of joint {i}: the component of f along the joint axis"),
            Msg::TauTorque { i } => format!("torque of joint {i}: the component of n along the joint axis"),
            Msg::GravityOperand => "gravity in {0} (g toggles it)".to_string(),
            Msg::TipFrame { tip, last } => format!("I (frame {{{tip}}} is {{{last}}} moved to the tip)"),
            Msg::QuizHidden => "= ?   (quiz mode: what is the result? → shows the numbers)".to_string(),
            Msg::GravityOn { g } => format!("gravity on {g}"),
            Msg::GravityOff => "gravity OFF (v̇₀ = 0)".to_string(),
            Msg::ViewMode => " · VIEW: ←→↑↓ turn, v done".to_string(),
            Msg::StepOf { k, n } => format!("step {k}/{n} "),
            Msg::Keys => "←/→ step  PgUp/PgDn link  e edit  m pose  r robot  s symbolic  g gravity  a arm  c colours  Space play  ? help  q quit".to_string(),
            Msg::ShortKeys => "←/→ step  e edit  m pose  a arm  ? help  q quit".to_string(),
            Msg::LessonKeys => "n/p lesson step  J/K scroll it  ←/→ step  L/Esc close lesson  ? help".to_string(),
            Msg::WideLessonKeys => "n/p (or ]/[) lesson step  J/K scroll lesson  ←/→ step  s symbolic  e edit  L/Esc close lesson  ? help  q quit".to_string(),
            Msg::PoseKeys => "↑↓ choose  ←/→ move  Shift fine  Home/End limits  m/Esc close".to_string(),
            Msg::ArmKeys => "a/Esc back  ←/→ step  v turn  1 2 3 0 views  c colours  ? help".to_string(),
            Msg::Changed { list } => format!("changed: {list}"),
            Msg::OutsideLimits { joint, value, lo, hi } => format!("⚠ {joint} = {value} outside qlim [{lo}, {hi}]"),
            Msg::Playing { seconds } => format!("▶ {seconds} s/step"),
            Msg::QuizOn => "quiz".to_string(),
            Msg::SymbolicOn => "symbolic: the parameters and q, q̇, q̈ stay symbols, as on the board — s: numbers".to_string(),
            // `derive` stays within its work budget up to about 7 links of ordinary data; past that only numbers.
            Msg::SymbolicRefused { max, robot, links, source } if links <= 7 => format!(
                                "symbolic mode is for arms of up to {max} links ({robot} has {links}); try `nelab derive {source} --form trace`"
                            ),
            Msg::SymbolicRefused { max, robot, links, source } => format!(
                                "symbolic mode is for arms of up to {max} links ({robot} has {links}); closed forms of {links} links are too large: `nelab trace {source}` gives every step in numbers"
                            ),
            Msg::LessonsDoNotLoad { why } => format!("the lessons do not load: {why}"),
            Msg::NoLessons => "no lessons are bundled yet (they go in lessons/pt and lessons/en)".to_string(),
            Msg::LessonNoSteps => "this lesson has no steps in the stepper".to_string(),
            Msg::LessonNoStepsRead => "this lesson has no steps in the stepper: read it in the pane".to_string(),
            Msg::LessonLast { count } => format!("that was the lesson's last step ({count}/{count}); L closes it"),
            Msg::LessonFirst => "this is the lesson's first step".to_string(),
            Msg::GravityToggled { on: true, tau } => format!("gravity on → τ = {tau}"),
            Msg::GravityToggled { on: false, tau } => format!("gravity off: v̇₀ = 0, as in the notes → τ = {tau}"),
            Msg::Loaded { robot } => format!("{robot} loaded"),
            Msg::LoadedNumeric { robot, why } => format!("{robot} loaded, in numbers: {why}"),
            Msg::StepOnRobot { name, robot } => format!("this step is on {name}: {robot} loaded"),
            Msg::LessonRobot { robot, why } => format!("lesson robot `{robot}`: {why}"),
            Msg::LessonStepFailed { k, n, why } => format!("lesson step {k}/{n}: {why}"),
            Msg::NoSuchStep { robot, phase, i, quantity } => format!("{robot} has no step ({}, i = {i}, {quantity})", Msg::Phase(phase).en()),
            Msg::RobotFailed { robot, why } => format!("robot `{robot}`: {why}"),
            Msg::NegativeMass { link, mass } => format!("link {link}: mass {mass} is negative; a mass must be ≥ 0"),
            Msg::BadInertia { link, why } => format!("link {link}: {why}"),
            Msg::Applied { name, value, tau } => format!("{name} = {value} → τ = {tau}"),
            Msg::NotFinite { text, value } => format!("`{text}` is {value}, not a finite number"),
            Msg::SyntaxAt { at } => format!("the expression does not read from character {at}:"),
            Msg::Command { command } => format!("to reproduce: {command}"),
            Msg::Theme { name } => format!("theme {name}"),
            Msg::PlayStarted { seconds } => format!("playing: one step every {seconds} s (Space stops, + − change it)"),
            Msg::PlayStopped => "playing stopped".to_string(),
            Msg::PlaySpeed { seconds } => format!("one step every {seconds} s"),
            Msg::QuizToggled { on: true } => "quiz: each step shows its formula before its numbers (→ reveals)".to_string(),
            Msg::QuizToggled { on: false } => "quiz off".to_string(),
            Msg::NothingToClose => "Esc: nothing open to close — q quits".to_string(),
            Msg::JointOutside { joint, value, lo, hi } => format!("joint {joint} is outside its qlim: q{joint} = {value}, the range is [{lo}, {hi}]"),
            Msg::WrongLength { name, count, robot, n } => format!(
                                "{name} has {}; {robot} has {}",
                                crate::words::count(count, "value", "values"),
                                crate::words::count(n, "joint", "joints")
                            ),
            Msg::NotAValue { name, k, value } => format!("{name}[{k}] = {value}: a number or an expression such as \"pi/4\""),
            Msg::NoTerminal { robot } => format!(
                                "the stepper needs a terminal (stdin and stdout are not both a TTY)\n  hint: for the same steps as text, run `nelab trace {robot}` (add --format json for scripts)"
                            ),
            Msg::TerminalFailed { why } => format!("the terminal failed: {why}"),
            Msg::HelpTitle => " Keys — ? or Esc closes ".to_string(),
            Msg::HelpScrolls => " ↑↓ or wheel scrolls ".to_string(),
            Msg::HelpNote => "The table fills in as you step; the current cell is highlighted; τᵢ sits in the column of ⁱ⁻¹nᵢ₋₁, which it is read from. In the backward iterations the arm shows f and n (with a curved arrow about its axis) at the joint.".to_string(),
            Msg::HelpNumbers => "Numbers use the decimal point (0.5), as the expression syntax does; lists are separated by commas.".to_string(),
            Msg::HelpKey(key) => help_text(key).to_string(),
            Msg::KeyCaps(key) => key.caps().to_string(),
            Msg::PickerTitle => " Robot — ↑↓ choose, Enter loads, Esc closes ".to_string(),
            Msg::DoesNotLoad { why } => format!("does not load: {why}"),
            Msg::LessonsTitle => " Lessons — ↑↓ choose, Enter opens, Esc closes ".to_string(),
            Msg::Steps { n: 1 } => " · 1 step".to_string(),
            Msg::Steps { n } => format!(" · {n} steps"),
            Msg::EditorHint => "Enter applies · Tab ↑↓ move · Ctrl-U clears".to_string(),
            Msg::EditorTitle => " Edit q, q̇, q̈, parameters · Esc closes ".to_string(),
            Msg::Refused => "  refused (Tab again drops it):".to_string(),
            Msg::PoseTitle => " Pose — sliders per joint, as on a teach pendant ".to_string(),
            Msg::PoseHint => "↑↓ choose · ←/→ move · Shift+←/→ fine · Home/End limits".to_string(),
            Msg::PoseOutside => "outside qlim".to_string(),
            Msg::TooSmall => "nelab needs a larger terminal".to_string(),
            Msg::AtLeast { w, h, width, height } => format!("at least {w}×{h}, this one is {width}×{height}"),
            Msg::ArmFrom { columns } => format!("(the arm appears from {columns} columns; q quits)"),
            Msg::Quantities => " Quantities ".to_string(),
            Msg::QuantitiesScrolled { a, b, last } => format!(" Quantities · frames {{{a}}}…{{{b}}} of {{0}}…{{{last}}} (wheel scrolls) "),
            Msg::ArmTitle { view } => format!(" Arm · {view} "),
            Msg::ViewName { preset } => format!("{preset} view"),
            Msg::ViewAngles { azimuth, elevation } => format!("az {azimuth}° el {elevation}°"),
            Msg::Axes => " axes · ".to_string(),
            Msg::CurrentLink => "current link".to_string(),
            Msg::LongestArrow { f, n } => format!("longest arrow: |f| {f}, |n| {n}"),
            Msg::LessonTitle { section, title } => format!(" Lesson §{section} · {title} "),
            Msg::LessonStep => "Step".to_string(),
            Msg::LessonMoved => "(the stepper has moved off this step: n / p return to the lesson's steps)".to_string(),
            Msg::LessonNoStepsPane => "(this lesson has no steps in the stepper)".to_string(),
            Msg::Exercises => "Exercises".to_string(),
            Msg::StepsInStepper { robot } => format!("Steps in the stepper (nelab {robot}, key L)"),
            Msg::LessonsList { lang } => format!("lessons ({lang}); read one with `nelab lesson ID`:"),
            Msg::NoLesson { id } => format!("no lesson `{id}`"),
            Msg::Check => "check".to_string(),
            Msg::PlotTitle => "τ along the move to q*".to_string(),
            Msg::PlotTime => "t (s)".to_string(),
            Msg::PlotJoint => "joint".to_string(),
            Msg::PlotKeys => "← → time · ↑ ↓ joint · e q* · t close".to_string(),
            Msg::PlotOpened => "plot: ← → move along the trajectory, the recursion follows; set the goal q* in the editor (e)".to_string(),
        }
    }
}

fn load_en(load: LoadKind) -> &'static str {
    match load {
        LoadKind::Force => "the force",
        LoadKind::Moment => "the moment",
    }
}
/// What a row of the key overlay does.
fn help_text(key: HelpKey) -> &'static str {
    match key {
        HelpKey::PreviousLink => "start of this iteration, then the previous one",
        HelpKey::LessonClose => "in a lesson: close it (the stepper stays where it is)",
        HelpKey::Presets => "view the XY, XZ, YZ plane of {0}; 0: the 3-D view",
        HelpKey::Next => "next step (in the quiz: the numbers first)",
        HelpKey::Previous => "previous step",
        HelpKey::NextLink => "next iteration (a whole link)",
        HelpKey::Ends => "first step, last step",
        HelpKey::Scroll => "scroll the step pane (the mouse wheel scrolls the pane under it)",
        HelpKey::Edit => "edit q, q̇, q̈ and the parameters (Enter applies, Esc closes)",
        HelpKey::Pose => "pose with sliders: ↑↓ joint, ←/→ moves within qlim, Shift fine",
        HelpKey::Robot => "pick a robot (bundled ones and files named on the command line)",
        HelpKey::Symbolic => "numeric ↔ symbolic: closed forms as on the board (up to 3 links)",
        HelpKey::Lessons => "lessons: Enter opens one beside the step; the stepper follows it",
        HelpKey::LessonSteps => "in a lesson: its next / previous step (robot, state); J K scroll it",
        HelpKey::Gravity => "gravity on/off (off: v̇₀ = 0, as in the notes)",
        HelpKey::Turn => "turn the view: ←→ azimuth, ↑↓ elevation, v or Esc when done",
        HelpKey::ArmOnly => "the arm alone, on the whole screen (for a projector); a or Esc back",
        HelpKey::Theme => "colours: dark → light → high contrast",
        HelpKey::Play => "auto-play: one step per interval",
        HelpKey::Speed => "play faster / slower",
        HelpKey::Command => "the `nelab trace …` command that reproduces this robot and state (printed on exit too)",
        HelpKey::Quiz => "quiz: each step's formula before its numbers, to ask the class",
        HelpKey::Plot => "plot τ(t) to the goal q* (set with e): ←→ time, ↑↓ joint",
        HelpKey::Help => "this help",
        HelpKey::Quit => "quit (Esc only closes what is open)",
    }
}
