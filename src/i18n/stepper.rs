//! The stepper's words (and `nelab lesson`'s): every message the stepper shows, as data.
//! Its texts are in `pt/stepper.rs` and `en/stepper.rs`.

use crate::dynamics::{Convention, JointKind, Law, Phase};
use crate::i18n::{Lang, Message};

/// Which of the two loads at a joint a sentence speaks of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadKind {
    /// The force f.
    Force,
    /// The moment n.
    Moment,
}

/// Every message of the stepper and of `nelab lesson`. Fields are what the text puts in;
/// numbers come formatted.
#[expect(missing_docs, reason = "a message's documentation is its texts, in `pt/stepper.rs` and `en/stepper.rs`")]
#[derive(Clone, Debug, PartialEq)]
pub enum Msg<'a> {
    // ---- words --------------------------------------------------------------------------
    Phase(Phase),
    Convention(Convention),
    /// The name of one of Craig's steps (a modified-DH robot's equation label).
    Craig(Law),
    /// `standard DH`, `DH padrão`.
    Dh(Convention),
    Joint(JointKind),
    Numeric,
    Symbolic,
    // ---- the step pane ------------------------------------------------------------------
    StepTitle {
        k: usize,
        n: usize,
    },
    NoSteps,
    MoreBelow {
        lines: usize,
        key: &'a str,
    },
    MoreAbove {
        key: &'a str,
    },
    Where,
    From,
    BaseStill,
    BaseNoAngular,
    BaseGravity,
    Omega {
        i: usize,
        k: usize,
    },
    OmegaDot {
        i: usize,
        k: usize,
    },
    VDot {
        k: usize,
    },
    VcDot {
        i: usize,
        k: usize,
    },
    Inertial {
        i: usize,
        k: usize,
    },
    EulerMoment {
        i: usize,
        k: usize,
    },
    HandLoad {
        load: LoadKind,
        k: usize,
    },
    HandLoadCraig {
        load: LoadKind,
        k: usize,
    },
    BaseLoad {
        load: LoadKind,
        k: usize,
    },
    JointLoad {
        load: LoadKind,
        i: usize,
        k: usize,
    },
    TauForce {
        i: usize,
    },
    TauTorque {
        i: usize,
    },
    /// The operand g of v̇₀ = −g; Craig's tip frame.
    GravityOperand,
    TipFrame {
        tip: usize,
        last: usize,
    },
    /// Quiz mode: the numbers come with the next key press.
    QuizHidden,
    // ---- the status bar -----------------------------------------------------------------
    GravityOn {
        g: &'a str,
    },
    GravityOff,
    ViewMode,
    StepOf {
        k: usize,
        n: usize,
    },
    Keys,
    ShortKeys,
    LessonKeys,
    WideLessonKeys,
    PoseKeys,
    ArmKeys,
    Changed {
        list: &'a str,
    },
    OutsideLimits {
        joint: &'a str,
        value: &'a str,
        lo: &'a str,
        hi: &'a str,
    },
    Playing {
        seconds: &'a str,
    },
    QuizOn,
    // ---- notices ------------------------------------------------------------------------
    SymbolicOn,
    SymbolicRefused {
        max: usize,
        robot: &'a str,
        links: usize,
        source: &'a str,
    },
    LessonsDoNotLoad {
        why: &'a str,
    },
    NoLessons,
    LessonNoSteps,
    LessonNoStepsRead,
    LessonLast {
        count: usize,
    },
    LessonFirst,
    GravityToggled {
        on: bool,
        tau: &'a str,
    },
    Loaded {
        robot: &'a str,
    },
    LoadedNumeric {
        robot: &'a str,
        why: &'a str,
    },
    StepOnRobot {
        name: &'a str,
        robot: &'a str,
    },
    LessonRobot {
        robot: &'a str,
        why: &'a str,
    },
    LessonStepFailed {
        k: usize,
        n: usize,
        why: &'a str,
    },
    NoSuchStep {
        robot: &'a str,
        phase: Phase,
        i: usize,
        quantity: &'a str,
    },
    RobotFailed {
        robot: &'a str,
        why: &'a str,
    },
    Applied {
        name: &'a str,
        value: &'a str,
        tau: &'a str,
    },
    /// The physical refusals in the stepper's words: a mass below zero, an inertia that is not
    /// a tensor (`why`: the check's own message, shown in English only).
    NegativeMass {
        link: usize,
        mass: &'a str,
    },
    BadInertia {
        link: usize,
        why: &'a str,
    },
    NotFinite {
        text: &'a str,
        value: &'a str,
    },
    SyntaxAt {
        at: usize,
    },
    Command {
        command: &'a str,
    },
    Theme {
        name: &'a str,
    },
    PlayStarted {
        seconds: &'a str,
    },
    PlayStopped,
    PlaySpeed {
        seconds: &'a str,
    },
    QuizToggled {
        on: bool,
    },
    NothingToClose,
    JointOutside {
        joint: usize,
        value: &'a str,
        lo: &'a str,
        hi: &'a str,
    },
    WrongLength {
        name: &'a str,
        count: usize,
        robot: &'a str,
        n: usize,
    },
    NotAValue {
        name: &'a str,
        k: usize,
        value: &'a str,
    },
    NoTerminal {
        robot: &'a str,
    },
    TerminalFailed {
        why: &'a str,
    },
    // ---- overlays -----------------------------------------------------------------------
    HelpTitle,
    HelpScrolls,
    HelpNote,
    HelpNumbers,
    HelpKey(HelpKey),
    /// The keys of a row of the overlay.
    KeyCaps(HelpKey),
    PickerTitle,
    DoesNotLoad {
        why: &'a str,
    },
    LessonsTitle,
    Steps {
        n: usize,
    },
    EditorHint,
    EditorTitle,
    Refused,
    PoseTitle,
    PoseHint,
    PoseOutside,
    // ---- panes --------------------------------------------------------------------------
    TooSmall,
    AtLeast {
        w: u16,
        h: u16,
        width: u16,
        height: u16,
    },
    ArmFrom {
        columns: u16,
    },
    Quantities,
    QuantitiesScrolled {
        a: usize,
        b: usize,
        last: usize,
    },
    ArmTitle {
        view: &'a str,
    },
    ViewName {
        preset: &'a str,
    },
    ViewAngles {
        azimuth: &'a str,
        elevation: &'a str,
    },
    Axes,
    CurrentLink,
    LongestArrow {
        f: &'a str,
        n: &'a str,
    },
    LessonTitle {
        section: &'a str,
        title: &'a str,
    },
    LessonStep,
    LessonMoved,
    LessonNoStepsPane,
    Exercises,
    StepsInStepper {
        robot: &'a str,
    },
    LessonsList {
        lang: Lang,
    },
    NoLesson {
        id: &'a str,
    },
    Check,
    /// The plot view (`t`).
    PlotTitle,
    PlotTime,
    PlotJoint,
    PlotKeys,
    PlotOpened,
}

/// The rows of the key overlay (`?`), in order.
#[expect(missing_docs, reason = "a row's documentation is its keys, in `HelpKey::keys`, and its words")]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HelpKey {
    Next,
    Previous,
    NextLink,
    PreviousLink,
    Ends,
    Scroll,
    Edit,
    Pose,
    Robot,
    Symbolic,
    Lessons,
    LessonSteps,
    LessonClose,
    Gravity,
    Turn,
    Presets,
    ArmOnly,
    Theme,
    Play,
    Speed,
    Command,
    Quiz,
    Plot,
    Help,
    Quit,
}

impl HelpKey {
    /// Every row of the overlay, in order.
    pub const ALL: [HelpKey; 25] = [
        HelpKey::Next,
        HelpKey::Previous,
        HelpKey::NextLink,
        HelpKey::PreviousLink,
        HelpKey::Ends,
        HelpKey::Scroll,
        HelpKey::Edit,
        HelpKey::Pose,
        HelpKey::Robot,
        HelpKey::Symbolic,
        HelpKey::Lessons,
        HelpKey::LessonSteps,
        HelpKey::LessonClose,
        HelpKey::Gravity,
        HelpKey::Turn,
        HelpKey::Presets,
        HelpKey::ArmOnly,
        HelpKey::Theme,
        HelpKey::Play,
        HelpKey::Speed,
        HelpKey::Command,
        HelpKey::Quiz,
        HelpKey::Plot,
        HelpKey::Help,
        HelpKey::Quit,
    ];

    /// The keys, as the overlay's left column shows them, in `lang` (a named key is a word).
    pub fn keys(self, lang: Lang) -> String {
        Msg::KeyCaps(self).text(lang)
    }

    /// The keys as printed on them (`Space`, `Home  End`): what a catalogue writes unless its
    /// language names a key otherwise.
    pub fn caps(self) -> &'static str {
        match self {
            HelpKey::Next => "→  l",
            HelpKey::Previous => "←  h",
            HelpKey::NextLink => "PgDn",
            HelpKey::PreviousLink => "PgUp",
            HelpKey::Ends => "Home  End",
            HelpKey::Scroll => "↑ ↓  k j",
            HelpKey::Edit => "e",
            HelpKey::Pose => "m",
            HelpKey::Robot => "r",
            HelpKey::Symbolic => "s",
            HelpKey::Lessons => "L",
            HelpKey::LessonSteps => "n p  ] [",
            HelpKey::LessonClose => "L  Esc",
            HelpKey::Gravity => "g",
            HelpKey::Turn => "v",
            HelpKey::Presets => "1 2 3  0",
            HelpKey::ArmOnly => "a",
            HelpKey::Theme => "c",
            HelpKey::Play => "Space",
            HelpKey::Speed => "+  -",
            HelpKey::Command => "x",
            HelpKey::Quiz => "f",
            HelpKey::Plot => "t",
            HelpKey::Help => "?",
            HelpKey::Quit => "q  Ctrl-C",
        }
    }
}

impl Msg<'_> {
    /// The message in `lang` ([`Message::text`], callable without the trait in scope).
    pub fn text(&self, lang: Lang) -> String {
        Message::text(self, lang)
    }
}
