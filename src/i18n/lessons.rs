//! The words of `nelab lesson` that the lessons' own files do not hold: a lesson's label in
//! the course (a section of the notes, or what it is when it follows none) and its step list.

use crate::dynamics::{Phase, Quantity};

/// What a lesson is when it follows no single section of the notes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LessonKind {
    /// A robot worked end to end.
    Example,
    /// A topic the notes leave out or run across (DH conventions, gravity, errata, Craig ch. 6).
    Appendix,
    /// An exercise to do away from the stepper.
    Exercise,
}

/// A message of `nelab lesson`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LessonMsg<'a> {
    /// A lesson's label: `§4.1` for a section of the notes, else the word for its kind.
    Label {
        /// The notes' section, if the lesson follows one.
        section: Option<&'a str>,
        /// What it is otherwise.
        kind: LessonKind,
    },
    /// The heading of a lesson's step list.
    StepsHeading,
    /// One line of the step list: the step, and the robot it runs on.
    Step {
        /// The phase of the procedure.
        phase: Phase,
        /// Link i.
        link: usize,
        /// The quantity computed.
        quantity: Quantity,
        /// The bundled robot the step runs on.
        robot: &'a str,
    },
    /// The prefix of an exercise's check command.
    Check,
    /// The heading of the exercises.
    Exercises,
}
