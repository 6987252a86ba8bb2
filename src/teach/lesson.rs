//! Lessons: Markdown files with TOML front matter between `+++` lines, one per section of
//! the notes and language (`lessons/pt/*.md`, `lessons/en/*.md`, compiled into the binary).
//!
//! ```text
//! +++
//! id = "forward"                 # the same in every language
//! lang = "pt"                    # "pt" (the notes' language) or "en"
//! title = "Iterações diretas"
//! section = "4.1"                # the section of the notes it follows, or what the lesson is
//!                                # when it follows none: "example", "appendix" or "exercise"
//! equations = [11, 12, 13]       # the notes' equations it explains
//! robot = "planar2r"             # the arm its steps and exercises use by default
//! order = 5                      # its place in the course
//!
//! [[steps]]                      # bound to the stepper, in order
//! phase = "forward"              # "init" | "forward" | "backward"
//! link = 2
//! quantity = "omega"             # omega omega_dot v_dot v_c_dot F N f n tau
//! text = "…"                     # what to say while this step is on the screen
//! # robot, q, qd, qdd: optional, default the lesson's robot and its [state]
//!
//! [[exercises]]
//! id = "w2"
//! prompt = "…"
//! quantity = "w2"                # as in `nelab check --quantity` (or "tau1")
//! answer = "[0, 0, qd1 + qd2]"   # checked by the homework checker in the tests
//! +++
//! Markdown text, equations in Unicode.
//! ```

use crate::dynamics::{Phase, Quantity};
use crate::i18n::lessons::{LessonKind, LessonMsg};
use serde::Deserialize;

/// A lesson's front matter and text.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// The lesson's id, the same in every language.
    pub id: String,
    /// `pt` or `en`.
    pub lang: String,
    /// The title.
    pub title: String,
    /// The section of the notes it follows (`4.1`), or `example`, `appendix`, `exercise` for a
    /// lesson that follows none (see [`Lesson::label`]).
    pub section: String,
    #[serde(default)]
    /// The notes' equations it explains.
    pub equations: Vec<u8>,
    /// The arm its steps and exercises use by default.
    pub robot: String,
    /// Its place in the course.
    pub order: u32,
    #[serde(default)]
    /// The steps it binds to the stepper, in order.
    pub steps: Vec<LessonStep>,
    #[serde(default)]
    /// The exercises the checker grades.
    pub exercises: Vec<Exercise>,
    /// The Markdown after the front matter.
    #[serde(skip)]
    pub body: String,
    /// Where it came from, for messages.
    #[serde(skip)]
    pub file: String,
}

/// The words a lesson's `section` may be instead of a section of the notes.
pub const KINDS: [(&str, LessonKind); 3] =
    [("example", LessonKind::Example), ("appendix", LessonKind::Appendix), ("exercise", LessonKind::Exercise)];

impl Lesson {
    /// Its label in the course: `§4.1` for a section of the notes, else the word for what it is
    /// (exemplo, apêndice, exercício); show it with `.text(lang)`.
    pub fn label(&self) -> LessonMsg<'_> {
        match KINDS.iter().find(|(word, _)| *word == self.section) {
            Some(&(_, kind)) => LessonMsg::Label { section: None, kind },
            None => LessonMsg::Label { section: Some(&self.section), kind: LessonKind::Appendix },
        }
    }

    /// The robot `step` runs on: its own, else the lesson's.
    pub fn robot_of<'a>(&'a self, step: &'a LessonStep) -> &'a str {
        step.robot.as_deref().unwrap_or(&self.robot)
    }
}

/// A step of the stepper that the lesson shows, with what to say about it.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LessonStep {
    /// The part of the procedure: `init`, `forward` or `backward`.
    pub phase: Phase,
    /// Link i (for the initialization: 0 for the base values, n for the tip load).
    pub link: usize,
    /// The quantity, by its name in code (`omega`, `v_c_dot`, `tau`, …).
    pub quantity: Quantity,
    /// What to say while this step is on the screen.
    pub text: String,
    /// The arm, if not the lesson's.
    pub robot: Option<String>,
    /// q, if not the robot's `[state]` (numbers or expressions over pi and the parameters).
    pub q: Option<Vec<toml::Value>>,
    /// q̇, likewise.
    pub qd: Option<Vec<toml::Value>>,
    /// q̈, likewise.
    pub qdd: Option<Vec<toml::Value>>,
}

/// An exercise the checker grades.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Exercise {
    /// The exercise's id.
    pub id: String,
    /// What the student is asked.
    pub prompt: String,
    /// The arm, if not the lesson's.
    pub robot: Option<String>,
    /// The quantity, as `nelab check --quantity` reads it (`w2`, `tau1`).
    pub quantity: String,
    /// The right answer, graded by the checker in the tests.
    pub answer: String,
}

/// A lesson file that does not read: the file, and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {what}")]
pub struct LessonError {
    /// The lesson's file, as `lessons/pt/01-equations.md`.
    pub file: String,
    /// What is wrong with it.
    pub what: LessonFault,
}

/// What can be wrong with a lesson file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LessonFault {
    /// The first line is not `+++`.
    #[error("a lesson starts with a `+++` line (TOML front matter)")]
    NoFrontMatter,
    /// No `+++` line closes the front matter.
    #[error("the front matter is not closed by a `+++` line")]
    Unclosed,
    /// The front matter is not a lesson's TOML (the TOML crate's message).
    #[error("front matter: {0}")]
    FrontMatter(String),
}

/// Every bundled lesson file: (path, text).
pub const BUNDLED: &[(&str, &str)] = &include!(concat!(env!("OUT_DIR"), "/lessons.rs"));

/// Splits `+++ front matter +++ body` and parses the front matter.
///
/// # Errors
/// A message naming the file and what is wrong.
pub fn parse_lesson(file: &str, text: &str) -> Result<Lesson, LessonError> {
    let error = |what| LessonError { file: file.to_string(), what };
    let rest = text.trim_start().strip_prefix("+++").ok_or_else(|| error(LessonFault::NoFrontMatter))?;
    let (front, body) = rest.split_once("\n+++").ok_or_else(|| error(LessonFault::Unclosed))?;
    let mut lesson: Lesson =
        toml::from_str(front).map_err(|e| error(LessonFault::FrontMatter(e.message().to_string())))?;
    lesson.body = body.trim_start_matches(['\r', '\n']).to_string();
    lesson.file = file.to_string();
    Ok(lesson)
}

/// All bundled lessons, in course order then language.
///
/// # Errors
/// The first lesson that does not parse (a bug the tests catch).
pub fn lessons() -> Result<Vec<Lesson>, LessonError> {
    let mut all = BUNDLED.iter().map(|(file, text)| parse_lesson(file, text)).collect::<Result<Vec<_>, _>>()?;
    all.sort_by(|a, b| (a.order, &a.id, &a.lang).cmp(&(b.order, &b.id, &b.lang)));
    Ok(all)
}

/// The lessons in `lang` (falling back to Portuguese, the notes' language, for any missing).
///
/// # Errors
/// As [`lessons`].
pub fn lessons_in(lang: &str) -> Result<Vec<Lesson>, LessonError> {
    let all = lessons()?;
    let mut chosen: Vec<Lesson> = Vec::new();
    for lesson in &all {
        if chosen.iter().any(|l| l.id == lesson.id) {
            continue;
        }
        let preferred = all.iter().find(|l| l.id == lesson.id && l.lang == lang).unwrap_or(lesson);
        chosen.push(preferred.clone());
    }
    Ok(chosen)
}
