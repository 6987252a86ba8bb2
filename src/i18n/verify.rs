//! The words of `nelab verify`: the report per group of states and the readers' errors. Texts
//! are in `pt/verify.rs` and `en/verify.rs`; numbers and vectors come formatted.

use crate::dynamics::Mistake;

/// Every message of `verify`.
#[expect(missing_docs, reason = "a message's documentation is its texts, in pt/verify.rs and en/verify.rs")]
#[derive(Clone, Debug, PartialEq)]
pub enum VerifyMsg<'a> {
    /// `state 2 (line 3): q = …` — the first state of a group.
    State {
        k: usize,
        line: usize,
        q: &'a str,
        qd: &'a str,
        qdd: &'a str,
    },
    Matches {
        compared: usize,
    },
    /// `differs at ²ω̇₂ (wd2, equation (12)), after 5 that match`.
    Differs {
        notation: &'a str,
        name: &'a str,
        equation: &'a str,
        matched: usize,
    },
    /// The operands' values (nelab's) of the equation, what follows the formula.
    With {
        operands: &'a str,
    },
    Expected {
        value: &'a str,
    },
    Given {
        value: &'a str,
    },
    Difference {
        value: &'a str,
    },
    /// A mistaken recursion gives the values given.
    Slip {
        mistake: Mistake,
    },
    /// The right value of {frame} written in {other}.
    Frame {
        notation: &'a str,
        other: usize,
        frame: usize,
    },
    /// The other states of a group: `the same at states 2–4, 7`.
    Same {
        states: &'a str,
    },
    Summary {
        matching: usize,
        states: usize,
        tol: &'a str,
    },
    // ---- reading ------------------------------------------------------------------------
    Empty,
    NothingToCompare,
    UnknownColumn {
        name: &'a str,
    },
    UnknownColumnHint {
        state: &'a str,
    },
    LinkIndexed {
        name: &'a str,
        instead: &'a str,
    },
    LinkIndexedHint,
    Twice {
        name: &'a str,
    },
    MissingState {
        name: &'a str,
    },
    FieldCount {
        fields: usize,
        header: usize,
    },
    Separators,
    NotANumber {
        name: &'a str,
        text: &'a str,
    },
    NotANumberHint,
    Tol {
        tol: &'a str,
    },
    TolHint,
    Digits,
    CannotRead {
        file: &'a str,
        error: &'a str,
    },
    TooLarge {
        file: &'a str,
        mib: u64,
    },
}
