//! The words of the documents nelab writes to print or read: the worked solutions of `trace`
//! and `derive` (LaTeX and Markdown), the exercise sheets and their keys, and the comments
//! of the homework template (`nelab sheet`).

use crate::dynamics::{Convention, JointKind};

/// A phrase of a document. Mathematics is the caller's (fields `&str`, already written as the
/// document writes it); only words are here, free of markup.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DocMsg<'a> {
    /// The convention the frames follow, as a sentence.
    Convention(Convention),
    /// "State" (before q, q̇, q̈).
    State,
    /// "gravity" (before g in {0}).
    Gravity,
    /// "Parameters" (before `l1 = 1, …`).
    Parameters,
    /// "none" (an arm without parameters).
    NoParameters,
    /// "Source" (where the arm's data come from).
    Source,
    /// The DH table's heading.
    DhTable,
    /// The DH table's column of joint kinds.
    JointColumn,
    /// A joint's kind in words.
    Joint(JointKind),
    /// The drawing's caption: the arm at this pose with frames {0} … {n}.
    Drawing {
        /// n.
        links: usize,
    },
    /// The drawing's caption in a closed-form document (no pose: the one at the file's state).
    DrawingSymbolic {
        /// n.
        links: usize,
    },
    /// "Initialization" (§4.4).
    Initialization,
    /// "Forward iteration, i = k".
    Forward {
        /// k.
        link: usize,
    },
    /// "Backward iteration, i = k".
    Backward {
        /// k.
        link: usize,
    },
    /// "Result".
    Result,
    /// A worked table's four columns, `|` between them: the equation, the formula, the values
    /// put in, the result.
    Columns,
    /// "where" (before values written out below a formula).
    Where,
    /// "Given for this link" (the rotations and inertias said once).
    Given,
    /// A worked solution's heading: "Newton–Euler: id — name".
    Heading {
        /// The robot's id.
        id: &'a str,
        /// The robot's name.
        name: &'a str,
    },
    /// An exercise sheet's heading.
    ExerciseHeading {
        /// The exercise's seed.
        seed: u64,
        /// Its joints, base to tip (`RRP`).
        joints: &'a str,
    },
    /// The exercise's statement, before the DH table.
    Statement {
        /// The number of links.
        links: usize,
        /// Its joints (`RRP`).
        joints: &'a str,
    },
    /// "Data" (the parameters, masses and inertias of the exercise).
    Data,
    /// Each link's centre of mass and inertia are given in its own frame.
    InertialData {
        /// ⁱP_ci, as the document writes mathematics.
        p_c: &'a str,
        /// ᶜⁱIᵢ.
        inertia: &'a str,
    },
    /// "What to compute".
    Tasks,
    /// Task 1: the forward iteration, link by link.
    TaskForward {
        /// n.
        links: usize,
        /// The quantities (ω, ω̇, v̇, v̇c), as the document writes mathematics.
        quantities: &'a str,
    },
    /// Task 2: the backward iteration and τ.
    TaskBackward {
        /// n.
        links: usize,
        /// The quantities (F, N, f, n, τ), as the document writes mathematics.
        quantities: &'a str,
    },
    /// Task 3: τ in closed form.
    TaskClosedForm,
    /// "Answer" (a box to write in).
    Answer,
    /// The key's heading.
    Key {
        /// The exercise's seed.
        seed: u64,
    },
    /// "τ at the given state".
    KeyNumeric,
    /// "τ in closed form".
    KeyClosedForm,
    /// "The last link's ω and v̇ at the given state".
    KeyLastLink {
        /// ω and v̇ of link n, as the document writes mathematics.
        quantities: &'a str,
    },
    /// The homework template's first comment line: what the file is.
    SheetIntro {
        /// The robot's id.
        robot: &'a str,
    },
    /// The homework template's second comment: how to fill it in and check it.
    SheetHow {
        /// The robot's id.
        robot: &'a str,
    },
    /// The homework template's comment before one iteration's keys.
    SheetPhase {
        /// true: forward iteration, false: backward.
        forward: bool,
        /// The link.
        link: usize,
    },
    // ---- derive's closed forms (Unicode) ----------------------------------------------------
    /// What `derive --form tau` shows.
    DeriveTau,
    /// What `derive --form trace` shows.
    DeriveTraceSymbolic,
    /// The parameters were replaced by their values (`--numeric`).
    DeriveSubstituted,
    /// The parameters kept as symbols.
    DeriveParameters {
        /// Their names, comma-separated.
        names: &'a str,
    },
    /// `--digits`: the numbers were rounded.
    DeriveRounded {
        /// Significant digits.
        digits: u32,
    },
    /// The head line of `derive`'s Unicode output.
    DeriveHeading {
        /// Robot id.
        id: &'a str,
        /// Robot name.
        name: &'a str,
        /// [`DocMsg::DeriveTau`], [`DocMsg::DeriveTraceSymbolic`] or the M, V, G formula.
        what: &'a str,
        /// Newton–Euler or Euler–Lagrange.
        method: &'a str,
        /// [`DocMsg::DeriveParameters`] or [`DocMsg::DeriveSubstituted`].
        parameters: &'a str,
        /// [`DocMsg::DeriveRounded`] or empty.
        numbers: &'a str,
    },
    /// How many operations the closed forms take.
    DeriveOperations {
        /// In textbook form.
        total: usize,
        /// Expanded.
        expanded: usize,
    },
}
