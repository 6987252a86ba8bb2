//! The words of `nelab check`: verdicts, term reports, misconceptions, hints and sheet reports.
//! Texts are in `pt/check.rs` and `en/check.rs`; fields come formatted (numbers, formulas).

use crate::dynamics::Mistake;

/// How an equal verdict was reached, as the report says it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum How {
    /// By the canonical form.
    Exactly,
    /// At random states and parameter values.
    Numerically,
    /// At the robot's own parameter values (`--numeric`).
    AtRobotValues,
}

/// The part of τ = M(q) q̈ + V(q, q̇) + G(q) a difference lies in (in JSON, one fixed
/// English text in every language).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Part {
    /// M(q) q̈.
    #[serde(rename = "M(q) q̈ (the inertia terms)")]
    Inertia,
    /// V(q, q̇).
    #[serde(rename = "V(q, q̇) (the Coriolis and centrifugal terms)")]
    Velocity,
    /// G(q).
    #[serde(rename = "G(q) (the gravity terms)")]
    Gravity,
}

/// Every message of `check`.
#[expect(missing_docs, reason = "a message's documentation is its texts, in pt/check.rs and en/check.rs")]
#[derive(Clone, Debug, PartialEq)]
pub enum CheckMsg<'a> {
    // ---- verdicts -----------------------------------------------------------------------
    EqualExactly {
        name: &'a str,
    },
    Equal {
        name: &'a str,
        how: How,
        agreeing: usize,
        states: usize,
    },
    UndecidedNoState {
        name: &'a str,
    },
    Undecided {
        name: &'a str,
        states: usize,
    },
    DifferentForValues {
        name: &'a str,
        values: &'a str,
    },
    DifferentForValuesHint,
    BeyondDouble {
        name: &'a str,
        states: usize,
    },
    BeyondDoubleHint,
    Different {
        name: &'a str,
    },
    /// `at q = …, q̇ = …, q̈ = …, with l1 = 1, …:` (`parameters` empty: none).
    At {
        q: &'a str,
        qd: &'a str,
        qdd: &'a str,
        parameters: &'a str,
    },
    Right {
        value: &'a str,
    },
    Yours {
        value: &'a str,
    },
    // ---- terms --------------------------------------------------------------------------
    /// `τ₂` or `²ω₂, component x`: what the term lines speak of.
    ComponentOf {
        name: &'a str,
        axis: &'a str,
    },
    RightMinusYours {
        difference: &'a str,
    },
    Missing {
        which: &'a str,
        term: &'a str,
    },
    MissingIn {
        which: &'a str,
        rates: &'a str,
    },
    Extra {
        which: &'a str,
        term: &'a str,
    },
    WrongTerm {
        which: &'a str,
        yours: &'a str,
        right: &'a str,
    },
    NotRight {
        which: &'a str,
        yours: &'a str,
    },
    WrongIn {
        which: &'a str,
        rates: &'a str,
    },
    /// The rates of a term without joint rates.
    NoRate,
    More {
        count: usize,
    },
    Part(Part),
    MistakeIn {
        parts: &'a [Part],
    },
    // ---- misconceptions -----------------------------------------------------------------
    /// The right quantity written in the neighbouring frame {other}.
    Frame {
        name: &'a str,
        other: usize,
        frame: usize,
    },
    /// `this is ²ω̇₂ with …` a classic slip.
    Slip {
        name: &'a str,
        mistake: Mistake,
    },
    /// What a mistaken recursion does, completing "… with …".
    Mistake(Mistake),
    // ---- errors -------------------------------------------------------------------------
    YourAnswer {
        error: &'a str,
    },
    Shape {
        target: &'a str,
        right: usize,
        yours: usize,
    },
    /// A forgotten comma: `piece` was read as one product.
    RunTogether {
        piece: &'a str,
    },
    DerivedUndefined {
        target: &'a str,
        robot: &'a str,
    },
    YoursUndefined {
        target: &'a str,
    },
    /// Undefined at every state at the robot's parameter values (√ of a negative parameter).
    YoursUndefinedAtValues {
        target: &'a str,
    },
    NoLinkNumber {
        name: &'a str,
        stem: &'a str,
    },
    UnknownQuantity {
        name: &'a str,
    },
    NoTau {
        robot: &'a str,
        n: usize,
    },
    NoSuchQuantity {
        robot: &'a str,
        n: usize,
        target: &'a str,
        has: &'a str,
    },
    AssumeForm {
        relation: &'a str,
    },
    AssumeUnknown {
        name: &'a str,
        robot: &'a str,
        names: &'a str,
    },
    AssumeSyntax {
        name: &'a str,
        error: &'a str,
    },
    AssumeSelf {
        name: &'a str,
    },
    AssumeHint,
    SyntaxNames,
    TooLarge {
        stop: &'a str,
    },
    TooLargeHint,
    SayWhat,
    SayWhatHint,
    GiveExpression {
        name: &'a str,
    },
    GiveExpressionHint,
    Tol,
    // ---- sheets -------------------------------------------------------------------------
    GiveSheet,
    SheetNoRobot,
    SheetNoRobotHint,
    SheetRobotMismatch {
        named: &'a str,
        given: &'a str,
    },
    SheetRobotMismatchHint,
    /// A sheet's robot that is neither a bundled id nor a `.toml` beside the sheet.
    SheetRobotPlace {
        name: &'a str,
    },
    SheetRobotPlaceHint,
    EntryError {
        key: &'a str,
        error: &'a str,
    },
    EntryTooLarge {
        stop: &'a str,
    },
    AllRight {
        graded: usize,
    },
    NoneWrong {
        graded: usize,
    },
    /// The heading of a wrong entry's explanation; `root` for the first wrong step.
    WrongStep {
        step: &'a str,
        root: bool,
    },
    ComesFrom {
        formula: &'a str,
    },
    ShouldBe {
        target: &'a str,
        right: &'a str,
    },
    /// How many more wrong entries `--first` left out.
    MoreWrong {
        count: usize,
    },
    NothingGraded,
    NothingGradedHint,
}
