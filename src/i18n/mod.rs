//! The words of the user interface, in Portuguese (pt-BR, the notes' language) and English:
//! one catalogue for the stepper and the command line.
//!
//! [`Lang`] is chosen as POSIX chooses the language of messages: the `--lang` flag, then the
//! first of `LC_ALL`, `LC_MESSAGES`, `LANG` that is set and not empty (`pt`, `pt_BR.UTF-8` →
//! Portuguese; anything else, `C` included → English). Numbers keep the decimal point in both
//! languages (`0.5`, as the expression syntax reads them).
//!
//! Every message is a [`Msg`]; [`Msg::both`] is one `match` whose every arm gives the pair
//! `[pt, en]`, so a message without one of its translations does not compile.
//!
//! # Adding a message
//! Add a variant to [`Msg`] (its data as fields), add its arm to [`Msg::both`] with both texts,
//! and call `Msg::Variant { … }.text(lang)` where it is shown. A message that is a constant
//! `&'static str` pair goes in [`Msg::both`] like any other. The tests of the stepper walk its
//! screens in both languages and fail on English words left on a Portuguese screen
//! (`tests/tui_present.rs`, `screens`): add a screen there when you add one.

use crate::dynamics::{Convention, JointKind, Law, Phase};
use std::fmt;

pub mod document;
mod en;
mod pt;

/// A message written by the Portuguese catalogue (`src/i18n/pt/`, one file per area).
pub trait Pt {
    /// The message in Portuguese (pt-BR), in the notes' terms.
    fn pt(&self) -> String;
}

/// A message written by the English catalogue (`src/i18n/en/`, one file per area).
pub trait En {
    /// The message in English.
    fn en(&self) -> String;
}

/// A message: data (an enum of an area, its fields what the text puts in) that every
/// catalogue writes in its language. Code shows `message.text(lang)` and never branches on
/// the language; a message missing from a catalogue does not compile.
pub trait Message: Pt + En {
    /// The message in `lang`.
    fn text(&self, lang: Lang) -> String {
        match lang {
            Lang::Pt => self.pt(),
            Lang::En => self.en(),
        }
    }
}

impl<T: Pt + En + ?Sized> Message for T {}

/// The language of the interface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Lang {
    /// Portuguese (Brazil), the notes' language.
    Pt,
    #[default]
    /// English.
    En,
}

impl Lang {
    /// Both languages, Portuguese first.
    pub const ALL: [Lang; 2] = [Lang::Pt, Lang::En];

    /// `pt` or `en`: the folder of the lessons.
    pub fn code(self) -> &'static str {
        match self {
            Lang::Pt => "pt",
            Lang::En => "en",
        }
    }

    /// This language's text of a `[pt, en]` pair.
    pub fn pick(self, pair: &[String; 2]) -> &str {
        &pair[usize::from(self == Lang::En)]
    }

    /// A locale or a code (`pt`, `pt_BR.UTF-8`, `en_US`, `C`): Portuguese when it starts with `pt`.
    pub fn from_locale(locale: &str) -> Lang {
        if locale.trim().to_ascii_lowercase().starts_with("pt") { Lang::Pt } else { Lang::En }
    }

    /// The flag, else the environment in POSIX order (`LC_ALL`, `LC_MESSAGES`, `LANG`).
    pub fn detect(flag: Option<&str>) -> Lang {
        Lang::choose(flag, |name| std::env::var(name).ok())
    }

    /// [`Lang::detect`] with the environment read through `env` (for tests).
    pub fn choose(flag: Option<&str>, env: impl Fn(&str) -> Option<String>) -> Lang {
        if let Some(f) = flag {
            return Lang::from_locale(f);
        }
        ["LC_ALL", "LC_MESSAGES", "LANG"]
            .iter()
            .find_map(|name| env(name).filter(|v| !v.is_empty()))
            .map_or(Lang::En, |v| Lang::from_locale(&v))
    }
}

impl fmt::Display for Lang {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.code())
    }
}

/// Which of the two loads at a joint a sentence speaks of.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LoadKind {
    /// The force f.
    Force,
    /// The moment n.
    Moment,
}

/// Every message of the interface. Fields are what the text puts in; numbers come formatted.
#[expect(missing_docs, reason = "a message's documentation is its two texts, in `Msg::both`")]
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

    /// The keys, as the overlay's left column shows them (named keys in `lang`).
    pub fn keys(self, lang: Lang) -> &'static str {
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
            HelpKey::Play if lang == Lang::Pt => "Espaço",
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

fn load_pt(load: LoadKind) -> &'static str {
    match load {
        LoadKind::Force => "a força",
        LoadKind::Moment => "o momento",
    }
}

fn load_en(load: LoadKind) -> &'static str {
    match load {
        LoadKind::Force => "the force",
        LoadKind::Moment => "the moment",
    }
}

impl Msg<'_> {
    /// The message in `lang`.
    pub fn text(&self, lang: Lang) -> String {
        let [pt, en] = self.both();
        match lang {
            Lang::Pt => pt,
            Lang::En => en,
        }
    }

    /// `[pt, en]`: every arm gives both, so a missing translation does not compile.
    #[expect(
        clippy::too_many_lines,
        reason = "one match holds every message in both languages, so a missing translation does not compile"
    )]
    pub fn both(&self) -> [String; 2] {
        let s = |pt: &str, en: &str| [pt.to_string(), en.to_string()];
        match *self {
            Msg::Phase(Phase::Init) => s("inicialização", "initialization"),
            Msg::Phase(Phase::Forward) => s("iteração direta", "forward"),
            Msg::Phase(Phase::Backward) => s("iteração reversa", "backward"),
            Msg::Convention(Convention::Standard) => s("padrão", "standard"),
            Msg::Convention(Convention::Modified) => s("modificada", "modified"),
            Msg::Craig(c) => craig(c),
            Msg::Dh(Convention::Standard) => s("DH padrão", "standard DH"),
            Msg::Dh(Convention::Modified) => s("DH modificada", "modified DH"),
            Msg::Joint(JointKind::Revolute) => s("rotacional", "revolute"),
            Msg::Joint(JointKind::Prismatic) => s("prismática", "prismatic"),
            Msg::Numeric => s("numérico", "numeric"),
            Msg::Symbolic => s("simbólico", "symbolic"),

            Msg::StepTitle { k, n } => [format!(" Passo {k}/{n} "), format!(" Step {k}/{n} ")],
            Msg::NoSteps => s("sem passos", "no steps"),
            Msg::MoreBelow { lines, key } => {
                [format!(" ↓ mais {lines} ({key} ou roda) "), format!(" ↓ {lines} more ({key} or wheel) ")]
            }
            Msg::MoreAbove { key } => [format!(" ↑ mais ({key}) "), format!(" ↑ more ({key}) ")],
            Msg::Where => s("onde ", "where "),
            Msg::From => s("de  ", "from  "),
            Msg::BaseStill => s("a base não gira", "the base does not rotate"),
            Msg::BaseNoAngular => s("nem tem aceleração angular", "nor does it accelerate angularly"),
            Msg::BaseGravity => s(
                "a base acelera para cima com g: a gravidade entra em cada elo por v̇ (g liga e desliga)",
                "the base accelerates upward by g: gravity enters every link through v̇ (g toggles it)",
            ),
            Msg::Omega { i, k } => [
                format!("velocidade angular do elo {i}, no sistema {{{k}}}"),
                format!("angular velocity of link {i}, in frame {{{k}}}"),
            ],
            Msg::OmegaDot { i, k } => [
                format!("aceleração angular do elo {i}, no sistema {{{k}}}"),
                format!("angular acceleration of link {i}, in frame {{{k}}}"),
            ],
            Msg::VDot { k } => [
                format!("aceleração linear da origem do sistema {{{k}}}"),
                format!("linear acceleration of the origin of frame {{{k}}}"),
            ],
            Msg::VcDot { i, k } => [
                format!("aceleração linear do centro de massa do elo {i}, no sistema {{{k}}}"),
                format!("linear acceleration of link {i}'s centre of mass, in frame {{{k}}}"),
            ],
            Msg::Inertial { i, k } => [
                format!("força inercial do elo {i} (Newton), no sistema {{{k}}}"),
                format!("inertial force of link {i} (Newton), in frame {{{k}}}"),
            ],
            Msg::EulerMoment { i, k } => [
                format!("momento inercial do elo {i} em torno do centro de massa (Euler), no sistema {{{k}}}"),
                format!("inertial moment of link {i} about its centre of mass (Euler), in frame {{{k}}}"),
            ],
            Msg::HandLoad { load, k } => [
                format!("{} que a garra exerce no ambiente, em torno da origem de {{{k}}}, em {{{k}}}", load_pt(load)),
                format!(
                    "{} the hand exerts on the environment, about the origin of {{{k}}}, in {{{k}}}",
                    load_en(load)
                ),
            ],
            Msg::HandLoadCraig { load, k } => [
                format!(
                    "{} que a garra exerce no ambiente, em {{{k}}} (paralelo a {{{}}}, na ponta)",
                    load_pt(load),
                    k.saturating_sub(1)
                ),
                format!(
                    "{} the hand exerts on the environment, in {{{k}}} (parallel to {{{}}}, at the tip)",
                    load_en(load),
                    k.saturating_sub(1)
                ),
            ],
            Msg::BaseLoad { load, k } => [
                format!("{} que a base exerce no elo 1 na junta 1, no sistema {{{k}}}", load_pt(load)),
                format!("{} the base exerts on link 1 at joint 1, in frame {{{k}}}", load_en(load)),
            ],
            Msg::JointLoad { load, i, k } => [
                format!("{} que o elo {} exerce no elo {i} na junta {i}, no sistema {{{k}}}", load_pt(load), i - 1),
                format!("{} link {} exerts on link {i} at joint {i}, in frame {{{k}}}", load_en(load), i - 1),
            ],
            Msg::TauForce { i } => [
                format!("força da junta {i}: a componente de f ao longo do eixo da junta"),
                format!("force of joint {i}: the component of f along the joint axis"),
            ],
            Msg::TauTorque { i } => [
                format!("torque da junta {i}: a componente de n ao longo do eixo da junta"),
                format!("torque of joint {i}: the component of n along the joint axis"),
            ],
            Msg::GravityOperand => s("gravidade em {0} (g liga e desliga)", "gravity in {0} (g toggles it)"),
            Msg::TipFrame { tip, last } => [
                format!("I (o sistema {{{tip}}} é {{{last}}} levado à ponta)"),
                format!("I (frame {{{tip}}} is {{{last}}} moved to the tip)"),
            ],
            Msg::QuizHidden => s(
                "= ?   (modo quiz: qual é o resultado? → mostra os números)",
                "= ?   (quiz mode: what is the result? → shows the numbers)",
            ),

            Msg::GravityOn { g } => [format!("gravidade ligada {g}"), format!("gravity on {g}")],
            Msg::GravityOff => s("gravidade DESLIGADA (v̇₀ = 0)", "gravity OFF (v̇₀ = 0)"),
            Msg::ViewMode => s(" · VISTA: ←→↑↓ gira, v termina", " · VIEW: ←→↑↓ turn, v done"),
            Msg::StepOf { k, n } => [format!("passo {k}/{n} "), format!("step {k}/{n} ")],
            Msg::Keys => s(
                "←/→ passo  PgUp/PgDn elo  e editar  m pose  r robô  s simbólico  g gravidade  a braço  c cores  Espaço tocar  ? ajuda  q sair",
                "←/→ step  PgUp/PgDn link  e edit  m pose  r robot  s symbolic  g gravity  a arm  c colours  Space play  ? help  q quit",
            ),
            Msg::ShortKeys => s(
                "←/→ passo  e editar  m pose  a braço  ? ajuda  q sair",
                "←/→ step  e edit  m pose  a arm  ? help  q quit",
            ),
            Msg::LessonKeys => s(
                "n/p passo da lição  J/K rola  ←/→ passo  L/Esc fecha  ? ajuda",
                "n/p lesson step  J/K scroll it  ←/→ step  L/Esc close lesson  ? help",
            ),
            Msg::WideLessonKeys => s(
                "n/p (ou ]/[) passo da lição  J/K rola a lição  ←/→ passo  s simbólico  e editar  L/Esc fecha a lição  ? ajuda  q sair",
                "n/p (or ]/[) lesson step  J/K scroll lesson  ←/→ step  s symbolic  e edit  L/Esc close lesson  ? help  q quit",
            ),
            Msg::PoseKeys => s(
                "↑↓ escolhe  ←/→ move  Shift fino  Home/End limites  m/Esc fecha",
                "↑↓ choose  ←/→ move  Shift fine  Home/End limits  m/Esc close",
            ),
            Msg::ArmKeys => s(
                "a/Esc volta  ←/→ passo  v gira  1 2 3 0 vistas  c cores  ? ajuda",
                "a/Esc back  ←/→ step  v turn  1 2 3 0 views  c colours  ? help",
            ),
            Msg::Changed { list } => [format!("alterado: {list}"), format!("changed: {list}")],
            Msg::OutsideLimits { joint, value, lo, hi } => [
                format!("⚠ {joint} = {value} fora de qlim [{lo}, {hi}]"),
                format!("⚠ {joint} = {value} outside qlim [{lo}, {hi}]"),
            ],
            Msg::Playing { seconds } => [format!("▶ {seconds} s/passo"), format!("▶ {seconds} s/step")],
            Msg::QuizOn => s("quiz", "quiz"),

            Msg::SymbolicOn => s(
                "simbólico: os parâmetros e q, q̇, q̈ ficam símbolos, como no quadro — s: números",
                "symbolic: the parameters and q, q̇, q̈ stay symbols, as on the board — s: numbers",
            ),
            // `derive` stays within its work budget up to about 7 links of ordinary data; past that only numbers.
            Msg::SymbolicRefused { max, robot, links, source } if links <= 7 => [
                format!(
                    "o modo simbólico é para braços de até {max} elos ({robot} tem {links}); experimente `nelab derive {source} --form trace`"
                ),
                format!(
                    "symbolic mode is for arms of up to {max} links ({robot} has {links}); try `nelab derive {source} --form trace`"
                ),
            ],
            Msg::SymbolicRefused { max, robot, links, source } => [
                format!(
                    "o modo simbólico é para braços de até {max} elos ({robot} tem {links}); formas fechadas de {links} elos são grandes demais: `nelab trace {source}` dá cada passo em números"
                ),
                format!(
                    "symbolic mode is for arms of up to {max} links ({robot} has {links}); closed forms of {links} links are too large: `nelab trace {source}` gives every step in numbers"
                ),
            ],
            Msg::LessonsDoNotLoad { why } => {
                [format!("as lições não carregam: {why}"), format!("the lessons do not load: {why}")]
            }
            Msg::NoLessons => s(
                "nenhuma lição incluída ainda (elas vão em lessons/pt e lessons/en)",
                "no lessons are bundled yet (they go in lessons/pt and lessons/en)",
            ),
            Msg::LessonNoSteps => s("esta lição não tem passos no stepper", "this lesson has no steps in the stepper"),
            Msg::LessonNoStepsRead => s(
                "esta lição não tem passos no stepper: leia-a no painel",
                "this lesson has no steps in the stepper: read it in the pane",
            ),
            Msg::LessonLast { count } => [
                format!("esse foi o último passo da lição ({count}/{count}); L a fecha"),
                format!("that was the lesson's last step ({count}/{count}); L closes it"),
            ],
            Msg::LessonFirst => s("este é o primeiro passo da lição", "this is the lesson's first step"),
            Msg::GravityToggled { on: true, tau } => {
                [format!("gravidade ligada → τ = {tau}"), format!("gravity on → τ = {tau}")]
            }
            Msg::GravityToggled { on: false, tau } => [
                format!("gravidade desligada: v̇₀ = 0, como nas notas → τ = {tau}"),
                format!("gravity off: v̇₀ = 0, as in the notes → τ = {tau}"),
            ],
            Msg::Loaded { robot } => [format!("{robot} carregado"), format!("{robot} loaded")],
            Msg::LoadedNumeric { robot, why } => {
                [format!("{robot} carregado, em números: {why}"), format!("{robot} loaded, in numbers: {why}")]
            }
            Msg::StepOnRobot { name, robot } => [
                format!("este passo é do {name}: {robot} carregado"),
                format!("this step is on {name}: {robot} loaded"),
            ],
            Msg::LessonRobot { robot, why } => {
                [format!("robô da lição `{robot}`: {why}"), format!("lesson robot `{robot}`: {why}")]
            }
            Msg::LessonStepFailed { k, n, why } => {
                [format!("passo {k}/{n} da lição: {why}"), format!("lesson step {k}/{n}: {why}")]
            }
            Msg::NoSuchStep { robot, phase, i, quantity } => [
                format!("{robot} não tem o passo ({}, i = {i}, {quantity})", Msg::Phase(phase).text(Lang::Pt)),
                format!("{robot} has no step ({}, i = {i}, {quantity})", Msg::Phase(phase).text(Lang::En)),
            ],
            Msg::RobotFailed { robot, why } => [format!("robô `{robot}`: {why}"), format!("robot `{robot}`: {why}")],
            Msg::NegativeMass { link, mass } => [
                format!("elo {link}: a massa {mass} é negativa; uma massa deve ser ≥ 0"),
                format!("link {link}: mass {mass} is negative; a mass must be ≥ 0"),
            ],
            Msg::BadInertia { link, why } => [
                format!(
                    "elo {link}: o tensor de inércia não é positivo semidefinido (xx, yy, zz ≥ 0, xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz, det ≥ 0)"
                ),
                format!("link {link}: {why}"),
            ],
            Msg::Applied { name, value, tau } => {
                [format!("{name} = {value} → τ = {tau}"), format!("{name} = {value} → τ = {tau}")]
            }
            Msg::NotFinite { text, value } => [
                format!("`{text}` dá {value}, não um número finito"),
                format!("`{text}` is {value}, not a finite number"),
            ],
            Msg::SyntaxAt { at } => [
                format!("a expressão não é lida a partir do caractere {at}:"),
                format!("the expression does not read from character {at}:"),
            ],
            Msg::Command { command } => [format!("para reproduzir: {command}"), format!("to reproduce: {command}")],
            Msg::Theme { name } => [format!("tema {name}"), format!("theme {name}")],
            Msg::PlayStarted { seconds } => [
                format!("reprodução: um passo a cada {seconds} s (Espaço para, + − muda)"),
                format!("playing: one step every {seconds} s (Space stops, + − change it)"),
            ],
            Msg::PlayStopped => s("reprodução parada", "playing stopped"),
            Msg::PlaySpeed { seconds } => {
                [format!("um passo a cada {seconds} s"), format!("one step every {seconds} s")]
            }
            Msg::QuizToggled { on: true } => s(
                "quiz: cada passo mostra a fórmula antes dos números (→ revela)",
                "quiz: each step shows its formula before its numbers (→ reveals)",
            ),
            Msg::QuizToggled { on: false } => s("quiz desligado", "quiz off"),
            Msg::NothingToClose => s("Esc: nada aberto para fechar — q sai", "Esc: nothing open to close — q quits"),
            Msg::JointOutside { joint, value, lo, hi } => [
                format!("a junta {joint} está fora do seu qlim: q{joint} = {value}, o intervalo é [{lo}, {hi}]"),
                format!("joint {joint} is outside its qlim: q{joint} = {value}, the range is [{lo}, {hi}]"),
            ],
            Msg::WrongLength { name, count, robot, n } => [
                format!(
                    "{name} tem {}; {robot} tem {}",
                    crate::words::count(count, "valor", "valores"),
                    crate::words::count(n, "junta", "juntas")
                ),
                format!(
                    "{name} has {}; {robot} has {}",
                    crate::words::count(count, "value", "values"),
                    crate::words::count(n, "joint", "joints")
                ),
            ],
            Msg::NotAValue { name, k, value } => [
                format!("{name}[{k}] = {value}: um número ou uma expressão como \"pi/4\""),
                format!("{name}[{k}] = {value}: a number or an expression such as \"pi/4\""),
            ],
            Msg::NoTerminal { robot } => [
                format!(
                    "o stepper precisa de um terminal (stdin e stdout não são ambos TTY)\n  dica: para os mesmos passos em texto, rode `nelab trace {robot}` (--format json para scripts)"
                ),
                format!(
                    "the stepper needs a terminal (stdin and stdout are not both a TTY)\n  hint: for the same steps as text, run `nelab trace {robot}` (add --format json for scripts)"
                ),
            ],
            Msg::TerminalFailed { why } => [format!("o terminal falhou: {why}"), format!("the terminal failed: {why}")],

            Msg::HelpTitle => s(" Teclas — ? ou Esc fecha ", " Keys — ? or Esc closes "),
            Msg::HelpScrolls => s(" ↑↓ ou roda rola ", " ↑↓ or wheel scrolls "),
            Msg::HelpNote => s(
                "A tabela se preenche a cada passo; a célula atual fica destacada; τᵢ fica na coluna de ⁱ⁻¹nᵢ₋₁, de onde sai. Nas iterações reversas o braço mostra f e n (com uma seta curva em torno do eixo) na junta.",
                "The table fills in as you step; the current cell is highlighted; τᵢ sits in the column of ⁱ⁻¹nᵢ₋₁, which it is read from. In the backward iterations the arm shows f and n (with a curved arrow about its axis) at the joint.",
            ),
            Msg::HelpNumbers => s(
                "Números com ponto decimal (0.5), como na sintaxe das expressões; listas separadas por vírgulas.",
                "Numbers use the decimal point (0.5), as the expression syntax does; lists are separated by commas.",
            ),
            Msg::HelpKey(key) => help_text(key),
            Msg::PickerTitle => {
                s(" Robô — ↑↓ escolhe, Enter carrega, Esc fecha ", " Robot — ↑↓ choose, Enter loads, Esc closes ")
            }
            Msg::DoesNotLoad { why } => [format!("não carrega: {why}"), format!("does not load: {why}")],
            Msg::LessonsTitle => {
                s(" Lições — ↑↓ escolhe, Enter abre, Esc fecha ", " Lessons — ↑↓ choose, Enter opens, Esc closes ")
            }
            Msg::Steps { n: 1 } => s(" · 1 passo", " · 1 step"),
            Msg::Steps { n } => [format!(" · {n} passos"), format!(" · {n} steps")],
            Msg::EditorHint => {
                s("Enter aplica · Tab ↑↓ move · Ctrl-U limpa", "Enter applies · Tab ↑↓ move · Ctrl-U clears")
            }
            Msg::EditorTitle => {
                s(" Editar q, q̇, q̈, parâmetros · Esc fecha ", " Edit q, q̇, q̈, parameters · Esc closes ")
            }
            Msg::Refused => s("  recusado (Tab de novo descarta):", "  refused (Tab again drops it):"),
            Msg::PoseTitle => {
                s(" Pose — controles deslizantes por junta ", " Pose — sliders per joint, as on a teach pendant ")
            }
            Msg::PoseHint => s(
                "↑↓ escolhe · ←/→ move · Shift+←/→ fino · Home/End limites",
                "↑↓ choose · ←/→ move · Shift+←/→ fine · Home/End limits",
            ),
            Msg::PoseOutside => s("fora de qlim", "outside qlim"),

            Msg::TooSmall => s("o nelab precisa de um terminal maior", "nelab needs a larger terminal"),
            Msg::AtLeast { w, h, width, height } => [
                format!("pelo menos {w}×{h}, este tem {width}×{height}"),
                format!("at least {w}×{h}, this one is {width}×{height}"),
            ],
            Msg::ArmFrom { columns } => [
                format!("(o braço aparece a partir de {columns} colunas; q sai)"),
                format!("(the arm appears from {columns} columns; q quits)"),
            ],
            Msg::Quantities => s(" Grandezas ", " Quantities "),
            Msg::QuantitiesScrolled { a, b, last } => [
                format!(" Grandezas · sistemas {{{a}}}…{{{b}}} de {{0}}…{{{last}}} (a roda rola) "),
                format!(" Quantities · frames {{{a}}}…{{{b}}} of {{0}}…{{{last}}} (wheel scrolls) "),
            ],
            Msg::ArmTitle { view } => [format!(" Braço · {view} "), format!(" Arm · {view} ")],
            Msg::ViewName { preset } => [format!("vista {preset}"), format!("{preset} view")],
            Msg::ViewAngles { azimuth, elevation } => {
                [format!("az {azimuth}° el {elevation}°"), format!("az {azimuth}° el {elevation}°")]
            }
            Msg::Axes => s(" eixos · ", " axes · "),
            Msg::CurrentLink => s("elo atual", "current link"),
            Msg::LongestArrow { f, n } => {
                [format!("maior seta: |f| {f}, |n| {n}"), format!("longest arrow: |f| {f}, |n| {n}")]
            }
            Msg::LessonTitle { section, title } => {
                [format!(" Lição §{section} · {title} "), format!(" Lesson §{section} · {title} ")]
            }
            Msg::LessonStep => s("Passo", "Step"),
            Msg::LessonMoved => s(
                "(o stepper saiu deste passo: n / p voltam aos passos da lição)",
                "(the stepper has moved off this step: n / p return to the lesson's steps)",
            ),
            Msg::LessonNoStepsPane => {
                s("(esta lição não tem passos no stepper)", "(this lesson has no steps in the stepper)")
            }
            Msg::Exercises => s("Exercícios", "Exercises"),
            Msg::StepsInStepper { robot } => [
                format!("Passos no stepper (nelab {robot}, tecla L)"),
                format!("Steps in the stepper (nelab {robot}, key L)"),
            ],
            Msg::LessonsList { lang } => [
                format!("lições ({lang}); leia uma com `nelab lesson ID`:"),
                format!("lessons ({lang}); read one with `nelab lesson ID`:"),
            ],
            Msg::NoLesson { id } => [format!("não há lição `{id}`"), format!("no lesson `{id}`")],
            Msg::Check => s("conferir", "check"),
            Msg::PlotTitle => s("τ ao longo do movimento até q*", "τ along the move to q*"),
            Msg::PlotTime => s("t (s)", "t (s)"),
            Msg::PlotJoint => s("junta", "joint"),
            Msg::PlotKeys => s("← → tempo · ↑ ↓ junta · e q* · t fecha", "← → time · ↑ ↓ joint · e q* · t close"),
            Msg::PlotOpened => s(
                "gráfico: ← → percorrem a trajetória, a recursão acompanha; a meta q* se define no editor (e)",
                "plot: ← → move along the trajectory, the recursion follows; set the goal q* in the editor (e)",
            ),
        }
    }
}

/// Craig's steps (§6.5), in Portuguese beside his own (English) names.
fn craig(law: Law) -> [String; 2] {
    let pt = match law {
        Law::OmegaRevolute => "ω para fora (rotacional)",
        Law::OmegaPrismatic => "ω para fora (prismática)",
        Law::OmegaDotRevolute => "ω̇ para fora (rotacional)",
        Law::OmegaDotPrismatic => "ω̇ para fora (prismática)",
        Law::VDotRevolute => "v̇ para fora (rotacional)",
        Law::VDotPrismatic => "v̇ para fora (prismática)",
        Law::VcDot => "v̇c para fora",
        Law::Force => "F = m v̇c para fora",
        Law::Moment => "N para fora (Euler)",
        Law::ForceBalance => "f para dentro",
        Law::MomentBalance => "n para dentro",
        Law::TauRevolute => "τ = nᵀẐ",
        Law::TauPrismatic => "τ = fᵀẐ",
    };
    [pt.to_string(), law.craig_name().to_string()]
}

fn help_text(key: HelpKey) -> [String; 2] {
    let (pt, en) = match key {
        HelpKey::Next => ("próximo passo (no quiz: primeiro os números)", "next step (in the quiz: the numbers first)"),
        HelpKey::Previous => ("passo anterior", "previous step"),
        HelpKey::NextLink => ("próxima iteração (um elo inteiro)", "next iteration (a whole link)"),
        HelpKey::PreviousLink => {
            ("início desta iteração, depois a anterior", "start of this iteration, then the previous one")
        }
        HelpKey::Ends => ("primeiro passo, último passo", "first step, last step"),
        HelpKey::Scroll => (
            "rola o painel do passo (a roda do mouse rola o painel sob ela)",
            "scroll the step pane (the mouse wheel scrolls the pane under it)",
        ),
        HelpKey::Edit => (
            "edita q, q̇, q̈ e os parâmetros (Enter aplica, Esc fecha)",
            "edit q, q̇, q̈ and the parameters (Enter applies, Esc closes)",
        ),
        HelpKey::Pose => (
            "pose com controles deslizantes: ↑↓ junta, ←/→ move dentro de qlim, Shift fino",
            "pose with sliders: ↑↓ joint, ←/→ moves within qlim, Shift fine",
        ),
        HelpKey::Robot => (
            "escolhe um robô (os incluídos e os arquivos da linha de comando)",
            "pick a robot (bundled ones and files named on the command line)",
        ),
        HelpKey::Symbolic => (
            "numérico ↔ simbólico: formas fechadas como no quadro (até 3 elos)",
            "numeric ↔ symbolic: closed forms as on the board (up to 3 links)",
        ),
        HelpKey::Lessons => (
            "lições: Enter abre uma ao lado do passo; o stepper a acompanha",
            "lessons: Enter opens one beside the step; the stepper follows it",
        ),
        HelpKey::LessonSteps => (
            "numa lição: próximo / anterior passo (robô, estado); J K a rolam",
            "in a lesson: its next / previous step (robot, state); J K scroll it",
        ),
        HelpKey::LessonClose => {
            ("numa lição: fecha-a (o stepper fica onde está)", "in a lesson: close it (the stepper stays where it is)")
        }
        HelpKey::Gravity => (
            "gravidade liga/desliga (desligada: v̇₀ = 0, como nas notas)",
            "gravity on/off (off: v̇₀ = 0, as in the notes)",
        ),
        HelpKey::Turn => (
            "gira a vista: ←→ azimute, ↑↓ elevação, v ou Esc ao terminar",
            "turn the view: ←→ azimuth, ↑↓ elevation, v or Esc when done",
        ),
        HelpKey::Presets => {
            ("vê o plano XY, XZ, YZ de {0}; 0: a vista 3-D", "view the XY, XZ, YZ plane of {0}; 0: the 3-D view")
        }
        HelpKey::ArmOnly => (
            "só o braço, na tela inteira (para projetor); a ou Esc volta",
            "the arm alone, on the whole screen (for a projector); a or Esc back",
        ),
        HelpKey::Theme => ("cores: escuro → claro → alto contraste", "colours: dark → light → high contrast"),
        HelpKey::Play => ("reprodução automática: um passo por intervalo", "auto-play: one step per interval"),
        HelpKey::Speed => ("reprodução mais rápida / mais lenta", "play faster / slower"),
        HelpKey::Command => (
            "o comando `nelab trace …` que reproduz este robô e estado (também impresso ao sair)",
            "the `nelab trace …` command that reproduces this robot and state (printed on exit too)",
        ),
        HelpKey::Quiz => (
            "quiz: a fórmula de cada passo antes dos números, para perguntar à turma",
            "quiz: each step's formula before its numbers, to ask the class",
        ),
        HelpKey::Plot => (
            "τ(t) até a meta q* (definida com e): ←→ tempo, ↑↓ junta",
            "plot τ(t) to the goal q* (set with e): ←→ time, ↑↓ joint",
        ),
        HelpKey::Help => ("esta ajuda", "this help"),
        HelpKey::Quit => ("sair (Esc só fecha o que está aberto)", "quit (Esc only closes what is open)"),
    };
    [pt.to_string(), en.to_string()]
}

/// What a robot file (or a file named for one) can have wrong, and how to put it right: the
/// words of [`crate::robot::RobotError`] and of the reads before it, `[pt, en]` as
/// [`Msg::both`] gives them. The command line prints the English; the stepper shows its
/// language.
#[expect(missing_docs, reason = "a message's documentation is its two texts, in `FileMsg::both`")]
#[derive(Clone, Debug, PartialEq)]
pub enum FileMsg<'a> {
    // ---- reading --------------------------------------------------------------------------
    CannotRead {
        name: &'a str,
        why: &'a str,
    },
    NotRegular {
        name: &'a str,
    },
    TooLarge {
        name: &'a str,
        kib: u64,
    },
    NotUtf8 {
        name: &'a str,
        at: usize,
    },
    GiveRobot,
    NoSuchRobot {
        name: &'a str,
    },
    BundledRobots {
        near: Option<&'a str>,
        list: &'a str,
    },
    NotARobotName {
        name: &'a str,
    },
    SheetRobot,
    // ---- TOML -----------------------------------------------------------------------------
    /// The TOML parser's own (English) words.
    Syntax {
        toml: &'a str,
    },
    SyntaxHint {
        toml: &'a str,
    },
    /// serde's words for a shape it does not take.
    NotARobot {
        serde: &'a str,
    },
    UnknownKey {
        key: &'a str,
    },
    NearKey {
        near: &'a str,
        list: &'a str,
    },
    AllowedKeys {
        list: &'a str,
    },
    MissingKey,
    AddLinks,
    AddTopKey {
        field: &'a str,
        help: &'a str,
    },
    AddKey {
        field: &'a str,
        table: &'a str,
        help: &'a str,
    },
    /// A table as the file shows it: `links[2]`, `links[2].inertia`, `state`.
    Table {
        table: &'a str,
    },
    Misplaced {
        field: &'a str,
        table: &'a str,
    },
    WrongType {
        found: &'a str,
    },
    Expected {
        what: &'a str,
    },
    SeeSpec,
    /// What goes in a key, in words (`None`: a key with no help).
    FieldHelp {
        field: &'a str,
    },
    // ---- values ---------------------------------------------------------------------------
    UnknownConvention {
        written: &'a str,
    },
    NearConvention {
        near: &'a str,
    },
    NoLinks,
    BadName {
        name: &'a str,
    },
    NameRule,
    BuiltinName {
        name: &'a str,
    },
    OtherName,
    ParameterRule,
    UnknownJoint {
        written: &'a str,
    },
    NearJoint {
        near: &'a str,
    },
    EmptyRange {
        lo: f64,
        hi: f64,
    },
    WriteRange,
    StateLength {
        name: &'a str,
        values: usize,
        joints: usize,
    },
    OnePerJoint {
        n: usize,
    },
    Components {
        found: usize,
    },
    WriteXyz,
    Values {
        n: usize,
        found: usize,
    },
    Infinite {
        written: &'a str,
    },
    WriteFinite,
    NotFinite {
        written: &'a str,
        value: &'a str,
    },
    Uses {
        values: &'a str,
    },
    CheckUndefined,
    /// The expression parser's own (English) words.
    Unreadable {
        parser: &'a str,
    },
    ValueSyntax {
        names: Option<&'a str>,
    },
    // ---- physics --------------------------------------------------------------------------
    NegativeMass {
        mass: &'a str,
    },
    InertiaNotFinite,
    NotSemidefinite {
        moments: &'a str,
    },
    TensorRule,
    ChangeThere {
        values: &'a str,
    },
}

impl FileMsg<'_> {
    /// The message in `lang`.
    pub fn text(&self, lang: Lang) -> String {
        let [pt, en] = self.both();
        if lang == Lang::Pt { pt } else { en }
    }

    /// `[pt, en]`.
    #[expect(
        clippy::too_many_lines,
        reason = "one match holds every message in both languages, so a missing translation does not compile"
    )]
    pub fn both(&self) -> [String; 2] {
        let s = |pt: &str, en: &str| [pt.to_string(), en.to_string()];
        match *self {
            FileMsg::CannotRead { name, why } => {
                [format!("não consigo ler {name}: {why}"), format!("cannot read {name}: {why}")]
            }
            FileMsg::NotRegular { name } => [
                format!("{name} não é um arquivo comum (é uma pasta, um dispositivo ou um pipe): dê um arquivo .toml"),
                format!("{name} is not a regular file (a folder, a device or a pipe): give a .toml file"),
            ],
            FileMsg::TooLarge { name, kib } => [
                format!("{name} tem mais de {kib} KiB: não é um arquivo de robô nem uma folha de respostas"),
                format!("{name} is larger than {kib} KiB: not a robot file or a sheet"),
            ],
            FileMsg::NotUtf8 { name, at } => [
                format!(
                    "{name} não é texto UTF-8 (o byte {at} não é): não é um arquivo de robô nem uma folha de respostas"
                ),
                format!("{name} is not UTF-8 text (byte {at} is not): not a robot file or a sheet"),
            ],
            FileMsg::GiveRobot => s(
                "dê o id de um robô incluído (veja `nelab robots`) ou o caminho de um arquivo .toml",
                "give a bundled robot id (see `nelab robots`) or the path of a .toml file",
            ),
            FileMsg::NoSuchRobot { name } => [
                format!("não há robô incluído `{name}` nem arquivo com esse nome"),
                format!("no bundled robot `{name}` and no such file"),
            ],
            FileMsg::BundledRobots { near, list } => match near {
                Some(n) => [
                    format!("quis dizer `{n}`? robôs incluídos: {list}"),
                    format!("did you mean `{n}`? bundled robots: {list}"),
                ],
                None => [format!("robôs incluídos: {list}"), format!("bundled robots: {list}")],
            },
            FileMsg::NotARobotName { name } => [
                format!("`{name}` não é um robô incluído nem um arquivo .toml"),
                format!("`{name}` is neither a bundled robot nor a .toml file"),
            ],
            FileMsg::SheetRobot => s(
                "uma folha nomeia um robô incluído (`robot = \"planar2r\"`, veja `nelab robots`) ou um arquivo .toml ao lado dela",
                "a sheet names a bundled robot (`robot = \"planar2r\"`, see `nelab robots`) or a .toml file beside it",
            ),
            FileMsg::Syntax { toml } => {
                let what = if toml.starts_with("duplicate key") {
                    ": chave repetida"
                } else if toml.starts_with("invalid basic string") {
                    ": texto entre aspas sem fim"
                } else {
                    ""
                };
                [format!("erro de sintaxe TOML{what}"), format!("TOML syntax error: {toml}")]
            }
            FileMsg::SyntaxHint { toml } if toml.starts_with("duplicate key") => s(
                "uma chave aparece uma vez por tabela: fique com uma delas",
                "a key may appear once per table: keep one of them",
            ),
            FileMsg::SyntaxHint { toml } if toml.starts_with("invalid basic string") => {
                s("feche o texto com `\"` na mesma linha", "close the text with `\"` on the same line")
            }
            FileMsg::SyntaxHint { .. } => s(
                "TOML se escreve `chave = valor`, um por linha, com texto entre aspas duplas e tabelas com cabeçalho [nome] ou [[links]]",
                "TOML is written `key = value`, one per line, with text in double quotes and tables headed [name] or [[links]]",
            ),
            FileMsg::NotARobot { serde } => {
                ["valor que um arquivo de robô não aceita aqui (SPEC §1)".to_string(), serde.to_string()]
            }
            FileMsg::UnknownKey { key } => [format!("chave desconhecida `{key}`"), format!("unknown key `{key}`")],
            FileMsg::NearKey { near, list } => [
                format!("quis dizer `{near}`? (aceitas aqui: {list})"),
                format!("did you mean `{near}`? (allowed here: {list})"),
            ],
            FileMsg::AllowedKeys { list } => [format!("aceitas aqui: {list}"), format!("allowed here: {list}")],
            FileMsg::MissingKey => s("falta uma chave", "missing key"),
            FileMsg::AddLinks => s(
                "acrescente uma tabela [[links]] por junta, cada uma com joint, theta, d, a, alpha e mass",
                "add one [[links]] table per joint, each with joint, theta, d, a, alpha and mass",
            ),
            FileMsg::AddTopKey { field, help } => [
                format!("acrescente `{field} = …` no início do arquivo, acima do primeiro cabeçalho [tabela] ({help})"),
                format!("add `{field} = …` at the top of the file, above the first [table] header ({help})"),
            ],
            FileMsg::AddKey { field, table, help } => [
                format!("acrescente `{field} = …` à {table} que começa aqui ({help})"),
                format!("add `{field} = …` to {table} that starts here ({help})"),
            ],
            FileMsg::Table { table } => match table.rsplit_once('.') {
                Some((_, inline)) => [format!("tabela {inline}"), format!("the {inline} table")],
                None if table.starts_with("links") => s("tabela [[links]]", "the [[links]] table"),
                None => [format!("tabela [{table}]"), format!("the [{table}] table")],
            },
            FileMsg::Misplaced { field, table } => [
                format!(
                    "`{field}` é uma chave do início do arquivo, mas o TOML põe as chaves abaixo de um cabeçalho na {table}: mova-a para cima do primeiro cabeçalho"
                ),
                format!(
                    "`{field}` is a top-level key, but TOML puts the keys below a header into {table}: move it above the first header"
                ),
            ],
            FileMsg::WrongType { found } => {
                [format!("tipo errado: veio {}", found_pt(found)), format!("wrong type: found {found}")]
            }
            FileMsg::Expected { what } => [format!("esperado: {what}"), format!("expected {what}")],
            FileMsg::SeeSpec => s("veja SPEC §1", "see SPEC §1"),
            FileMsg::FieldHelp { field } => field_help(field),
            FileMsg::UnknownConvention { written } => {
                [format!("convenção desconhecida \"{written}\""), format!("unknown convention \"{written}\"")]
            }
            FileMsg::NearConvention { near } => [
                format!("quis dizer \"{near}\"? (\"standard\": a DH das notas; \"modified\": a de Craig)"),
                format!("did you mean \"{near}\"? (\"standard\": the notes' DH; \"modified\": Craig's)"),
            ],
            FileMsg::NoLinks => s("um robô precisa de pelo menos um elo", "a robot needs at least one link"),
            FileMsg::BadName { name } => {
                [format!("`{name}` não serve como nome"), format!("`{name}` is not a usable name")]
            }
            FileMsg::NameRule => {
                s("comece com uma letra; use letras, algarismos e _", "start with a letter; use letters, digits and _")
            }
            FileMsg::BuiltinName { name } => {
                [format!("`{name}` é um nome reservado"), format!("`{name}` is a built-in name")]
            }
            FileMsg::OtherName => {
                s("escolha outro nome, como `pi2` ou `my_pi`", "choose another name, such as `pi2` or `my_pi`")
            }
            FileMsg::ParameterRule => s(
                "o valor de um parâmetro é um número ou uma expressão em números e pi, não em outros parâmetros",
                "a parameter's value is a number or an expression over numbers and pi, not other parameters",
            ),
            FileMsg::UnknownJoint { written } => {
                [format!("tipo de junta desconhecido \"{written}\""), format!("unknown joint type \"{written}\"")]
            }
            FileMsg::NearJoint { near } => [
                format!("quis dizer \"{near}\"? (\"revolute\": rotacional; \"prismatic\": prismática)"),
                format!("did you mean \"{near}\"? (\"revolute\" or \"prismatic\")"),
            ],
            FileMsg::EmptyRange { lo, hi } => {
                [format!("o intervalo [{lo}, {hi}] é vazio"), format!("the range [{lo}, {hi}] is empty")]
            }
            FileMsg::WriteRange => s("escreva [menor, maior]", "write [lowest, highest]"),
            FileMsg::StateLength { name, values, joints } => [
                format!(
                    "`{name}` tem {}, mas o robô tem {}",
                    crate::words::count(values, "valor", "valores"),
                    crate::words::count(joints, "junta", "juntas")
                ),
                format!(
                    "`{name}` has {}, but the robot has {}",
                    crate::words::count(values, "value", "values"),
                    crate::words::count(joints, "joint", "joints")
                ),
            ],
            FileMsg::OnePerJoint { n } => {
                [format!("dê um valor por junta: {n} ao todo"), format!("give one value per joint: {n} in all")]
            }
            FileMsg::Components { found } => {
                [format!("esperadas 3 componentes, vieram {found}"), format!("expected 3 components, found {found}")]
            }
            FileMsg::WriteXyz => s("escreva [x, y, z]", "write [x, y, z]"),
            FileMsg::Values { n, found } => {
                [format!("esperados {n} valores, vieram {found}"), format!("expected {n} values, found {found}")]
            }
            FileMsg::Infinite { written } => {
                [format!("{written} não é um número finito"), format!("{written} is not a finite number")]
            }
            FileMsg::WriteFinite => s("escreva um número finito", "write a finite number"),
            FileMsg::NotFinite { written, value } => {
                let pt_value = if value == "undefined" { "indefinido" } else { value };
                [
                    format!("`{written}` não é um número finito (vale {pt_value})"),
                    format!("`{written}` is not a finite number (it is {value})"),
                ]
            }
            FileMsg::Uses { values } => {
                [format!("usa {values} (de [parameters])"), format!("it uses {values} (from [parameters])")]
            }
            FileMsg::CheckUndefined => s(
                "procure uma divisão por zero, a raiz de um número negativo ou uma potência enorme",
                "check for a division by zero, the root of a negative number or a huge power",
            ),
            FileMsg::Unreadable { parser } => {
                ["esta expressão não se lê (o ^ mostra onde o leitor parou)".to_string(), parser.to_string()]
            }
            FileMsg::ValueSyntax { names } => {
                let [pt_names, en_names] = match names {
                    Some(n) => [n.to_string(), n.to_string()],
                    None => s("o arquivo não tem nenhum", "the file has none"),
                };
                [
                    format!(
                        "um valor é um número ou uma expressão em números, pi e os nomes de [parameters] ({pt_names}); variáveis de junta como q1 nunca aparecem em arquivos de robô"
                    ),
                    format!(
                        "a value is a number or an expression over numbers, pi and the [parameters] names ({en_names}); joint variables such as q1 never appear in robot files"
                    ),
                ]
            }
            FileMsg::NegativeMass { mass } => [
                format!("a massa {mass} é negativa; uma massa é ≥ 0"),
                format!("mass {mass} is negative; a mass must be ≥ 0"),
            ],
            FileMsg::InertiaNotFinite => s(
                "o tensor de inércia tem uma entrada que não é um número finito",
                "the inertia tensor has an entry that is not a finite number",
            ),
            FileMsg::NotSemidefinite { moments } => [
                format!(
                    "o tensor de inércia não é positivo semidefinido (momentos principais {moments}): um tensor precisa de xx, yy, zz ≥ 0 e xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (e det ≥ 0)"
                ),
                format!(
                    "the inertia tensor is not positive semidefinite (principal moments {moments}): a tensor needs xx, yy, zz ≥ 0 and xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (and det ≥ 0)"
                ),
            ],
            FileMsg::TensorRule => s(
                "o tensor de um corpo tem xx, yy, zz ≥ 0 e xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (e det ≥ 0); a inércia é em torno do centro de massa",
                "a body's tensor has xx, yy, zz ≥ 0 and xy² ≤ xx·yy, xz² ≤ xx·zz, yz² ≤ yy·zz (and det ≥ 0); inertia is about the centre of mass",
            ),
            FileMsg::ChangeThere { values } => [
                format!("usa {values} (de [parameters]): corrija lá"),
                format!("it uses {values} (from [parameters]): change it there"),
            ],
        }
    }
}

impl From<&FileMsg<'_>> for [String; 2] {
    fn from(message: &FileMsg<'_>) -> [String; 2] {
        message.both()
    }
}

/// serde's words for what it found (`a table`, `string "x"`, `integer `3``), in Portuguese.
fn found_pt(found: &str) -> String {
    const KINDS: [(&str, &str); 7] = [
        ("a table", "uma tabela"),
        ("an array", "uma lista"),
        ("string", "texto"),
        ("integer", "inteiro"),
        ("floating point", "número"),
        ("boolean", "booleano"),
        ("datetime", "data"),
    ];
    for (en, pt) in KINDS {
        if let Some(rest) = found.strip_prefix(en) {
            return format!("{pt}{rest}");
        }
    }
    found.to_string()
}

/// What goes in a robot file's `field`, in words (empty for a key with no help).
fn field_help(field: &str) -> [String; 2] {
    let (pt, en) = match field {
        "name" | "summary" | "source" => ("texto entre aspas duplas", "text in double quotes"),
        "convention" => (
            "\"standard\" (a DH das notas) ou \"modified\" (a de Craig)",
            "\"standard\" (the notes' DH) or \"modified\" (Craig's)",
        ),
        "joint" => ("\"revolute\" (rotacional) ou \"prismatic\" (prismática)", "\"revolute\" or \"prismatic\""),
        "theta" | "d" | "a" | "alpha" => (
            "uma constante DH: um número ou uma expressão entre aspas, como 0.5, \"l1\" ou \"-pi/2\"",
            "a DH constant: a number or an expression in quotes, such as 0.5, \"l1\" or \"-pi/2\"",
        ),
        "mass" => (
            "a massa do elo: um número ou uma expressão entre aspas, como 1.5 ou \"m1\"",
            "the link's mass: a number or an expression in quotes, such as 1.5 or \"m1\"",
        ),
        "xx" | "yy" | "zz" => (
            "um momento de inércia: um número ou uma expressão entre aspas, como 0.1 ou \"I1\"",
            "a moment of inertia: a number or an expression in quotes, such as 0.1 or \"I1\"",
        ),
        "xy" | "xz" | "yz" => (
            "um produto de inércia (0 se omitido): um número ou uma expressão entre aspas",
            "a product of inertia (default 0): a number or an expression in quotes",
        ),
        "gravity" => (
            "[x, y, z]: a aceleração da gravidade no sistema {0}, como [0, 0, \"-g\"]",
            "[x, y, z]: the gravity acceleration in frame {0}, such as [0, 0, \"-g\"]",
        ),
        "com" => (
            "[x, y, z]: o centro de massa no sistema {i} do elo",
            "[x, y, z]: the centre of mass in the link's frame {i}",
        ),
        "force" | "moment" | "position" => ("[x, y, z], no sistema {n}", "[x, y, z], in frame {n}"),
        "inertia" => (
            "uma tabela { xx = …, yy = …, zz = … } (xy, xz, yz são 0 se omitidos)",
            "a table { xx = …, yy = …, zz = … } (xy, xz, yz default to 0)",
        ),
        "qlim" => ("[menor, maior]", "[lowest, highest]"),
        "q" | "qd" | "qdd" => ("um valor por junta, como [0, \"pi/4\"]", "one value per joint, such as [0, \"pi/4\"]"),
        "links" => (
            "uma tabela [[links]] por junta (com colchetes duplos)",
            "one [[links]] table per joint (with double brackets)",
        ),
        "parameters" | "state" | "tip" => ("uma tabela", "a table"),
        _ => ("", ""),
    };
    [pt.to_string(), en.to_string()]
}

#[cfg(test)]
mod tests {
    use super::Lang;

    #[test]
    fn the_language_follows_the_flag_then_lc_all_lc_messages_lang() {
        let env = |vars: &'static [(&'static str, &'static str)]| {
            move |name: &str| vars.iter().find(|(k, _)| *k == name).map(|(_, v)| (*v).to_string())
        };
        assert_eq!(Lang::choose(Some("pt"), env(&[("LC_ALL", "en_US.UTF-8")])), Lang::Pt);
        assert_eq!(Lang::choose(Some("en"), env(&[("LANG", "pt_BR.UTF-8")])), Lang::En);
        assert_eq!(Lang::choose(None, env(&[("LC_ALL", "pt_BR.UTF-8"), ("LANG", "en_US")])), Lang::Pt);
        assert_eq!(Lang::choose(None, env(&[("LC_ALL", "C"), ("LANG", "pt_BR")])), Lang::En);
        assert_eq!(Lang::choose(None, env(&[("LC_ALL", ""), ("LC_MESSAGES", "pt_PT"), ("LANG", "en")])), Lang::Pt);
        assert_eq!(Lang::choose(None, env(&[("LANG", "pt_BR.UTF-8")])), Lang::Pt);
        assert_eq!(Lang::choose(None, env(&[])), Lang::En);
    }
}
