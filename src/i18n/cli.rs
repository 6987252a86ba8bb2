//! The command line's words: `--help` (about, argument help, headings, placeholders), the
//! argument parser's errors, and the errors and hints of `nelab`'s own commands. Texts in
//! `pt/cli.rs` and `en/cli.rs`.
//!
//! A command's about and an argument's help are written in English once, as the clap doc
//! comment that `--help` shows; that text is the English catalogue's. Every other catalogue
//! keys its own by the command and the argument's id (`trace`, `format`); a test walks the
//! whole command line and fails on an id a catalogue lacks, so a new flag comes with its words.

use crate::i18n::{Lang, Message};

/// A word of the command line. `command` is a subcommand's path (`""` for `nelab` itself,
/// `"trace"`); `english` is the clap doc comment.
#[expect(missing_docs, reason = "a message's documentation is its texts, in `pt/cli.rs` and `en/cli.rs`")]
#[derive(Clone, Debug, PartialEq)]
pub enum CliMsg<'a> {
    // ---- --help ------------------------------------------------------------------------------
    About {
        command: &'a str,
        english: &'a str,
    },
    Help {
        command: &'a str,
        arg: &'a str,
        english: &'a str,
    },
    /// A value's placeholder in the usage line (`ROBOT`, `LIST`).
    ValueName(&'a str),
    /// The headings, each followed by `:`.
    UsageHeading,
    CommandsHeading,
    ArgumentsHeading,
    OptionsHeading,
    /// `[OPTIONS]` and `<COMMAND>` in a usage line.
    OptionsWord,
    CommandWord,
    /// The values an argument takes, and its default.
    Values {
        list: &'a str,
    },
    Default {
        value: &'a str,
    },
    HelpFlag,
    VersionFlag,
    HelpCommand,
    /// `help`'s own argument: the command whose help to print.
    HelpCommandArg,
    // ---- the parser's errors -----------------------------------------------------------------
    UnknownArgument {
        arg: &'a str,
    },
    UnknownCommand {
        command: &'a str,
    },
    DidYouMean {
        suggestion: &'a str,
    },
    InvalidValue {
        value: &'a str,
        arg: &'a str,
    },
    PossibleValues {
        list: &'a str,
    },
    MissingValue {
        arg: &'a str,
    },
    MissingRequired {
        args: &'a str,
    },
    Conflict {
        arg: &'a str,
        other: &'a str,
    },
    TooMany {
        value: &'a str,
    },
    MissingCommand {
        commands: &'a str,
    },
    Unexpected,
    SeeHelp {
        command: &'a str,
    },
    // ---- nelab's own -------------------------------------------------------------------------
    /// The word before a hint (`error:` stays `error:` in every language, for scripts).
    Hint,
    /// `warning:` before a warning on standard error.
    Warning,
    NoCommand {
        word: &'a str,
    },
    MistypedCommand {
        near: &'a str,
        names: &'a str,
    },
    TooLarge {
        what: &'a str,
        stop: &'a str,
    },
    CannotWrite {
        why: &'a str,
    },
}

impl CliMsg<'_> {
    /// The message in `lang` ([`Message::text`], callable without the trait in scope).
    pub fn text(&self, lang: Lang) -> String {
        Message::text(self, lang)
    }
}
