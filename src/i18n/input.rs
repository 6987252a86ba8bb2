//! What a value typed by a person can have wrong (`--q`, `--set`, `--gravity`, …): the words
//! of [`crate::workbench::InputError`]. Texts in `pt/input.rs` and `en/input.rs`.

use crate::i18n::{Lang, Message};

/// A refused value. `flag` names where it was typed (`--q`, `--set m2`).
#[expect(missing_docs, reason = "a message's documentation is its texts, in `pt/input.rs` and `en/input.rs`")]
#[derive(Clone, Debug, PartialEq)]
pub enum InputMsg<'a> {
    ValueRule { names: &'a str },
    NoNames,
    Count { flag: &'a str, found: usize, expected: usize },
    ForExample { flag: &'a str, values: &'a str },
    NotAPair { pair: &'a str },
    PairExample,
    PhysicsWithSet { link: usize, why: &'a str },
    NotFiniteWithSet { key: &'a str },
    CheckSet { given: &'a str },
    NoParameter { robot: &'a str, name: &'a str },
    Parameters { near: Option<&'a str>, all: &'a str },
}

impl InputMsg<'_> {
    /// The message in `lang` ([`Message::text`], callable without the trait in scope).
    pub fn text(&self, lang: Lang) -> String {
        Message::text(self, lang)
    }
}
