//! What a robot file (or a file named for one) can have wrong, and how to put it right: the
//! words of [`crate::robot::RobotError`] and of the reads before it. Texts in `pt/file.rs`
//! and `en/file.rs`.

use crate::i18n::{Lang, Message};

/// What a robot file (or a file named for one) can have wrong, and how to put it right: the
/// words of [`crate::robot::RobotError`] and of the reads before it, written by each
/// catalogue (`pt/file.rs`, `en/file.rs`) in the reader's language.
#[expect(missing_docs, reason = "a message's documentation is its texts, in `pt/file.rs` and `en/file.rs`")]
#[derive(Clone, Debug, PartialEq)]
pub enum FileMsg<'a> {
    // ---- reading --------------------------------------------------------------------------
    CannotRead {
        name: &'a str,
        why: &'a str,
    },
    /// A file of rows (`batch`, `verify`) that is a folder or a device.
    RowsNotRegular {
        name: &'a str,
    },
    /// The hint under [`FileMsg::RowsNotRegular`].
    RowsNotRegularHint,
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
    // ---- warnings -------------------------------------------------------------------------
    Triangle {
        moments: [f64; 3],
    },
    FarCentre {
        distance: f64,
        apart: f64,
        reach: f64,
    },
    NoGravity,
    OnLink {
        link: usize,
        message: &'a str,
    },
}

impl FileMsg<'_> {
    /// The message in `lang` ([`Message::text`], callable without the trait in scope).
    pub fn text(&self, lang: Lang) -> String {
        Message::text(self, lang)
    }

    /// Every language's text, in [`Lang::ALL`]'s order: what a [`crate::robot::RobotError`] keeps.
    pub fn both(&self) -> [String; 2] {
        Lang::ALL.map(|lang| self.text(lang))
    }
}

impl From<&FileMsg<'_>> for [String; 2] {
    fn from(message: &FileMsg<'_>) -> [String; 2] {
        message.both()
    }
}
