//! The words of the user interface: one catalogue per language, every message data.
//!
//! A message is a value of an area's enum (`stepper::Msg`, `file::FileMsg`, …, declared in
//! `src/i18n/<area>.rs`); each language's catalogue writes it: `pt/<area>.rs` implements
//! [`Pt`] and `en/<area>.rs` implements [`En`], each with one exhaustive `match`, so a message
//! missing from a catalogue does not compile. [`Message`] (blanket over both) gives
//! `message.text(lang)`; code never branches on the language.
//!
//! [`Lang`] is chosen as POSIX chooses the language of messages: the `--lang` flag, then the
//! first of `LC_ALL`, `LC_MESSAGES`, `LANG` that is set and not empty (`pt`, `pt_BR.UTF-8` →
//! Portuguese; anything else, `C` included → English). Numbers keep the decimal point in both
//! languages (`0.5`, as the expression syntax reads them). [`Lang::Xx`], the pseudo-locale of
//! the tests, writes every text as `⟦English⟧`, so a word outside brackets is one no catalogue
//! wrote.
//!
//! # Adding a message
//! Add a variant to the area's enum (its data as fields), its arm to the area's match in
//! `pt/` and in `en/`, and show it with `Variant { … }.text(lang)`.
//!
//! # Adding a language
//! A variant of [`Lang`] (its code in [`Lang::from_code`]), a trait like [`Pt`], one folder of
//! catalogues like `pt/` (one file per area), its arm in [`Message::text`], and `lessons/<code>/`.

use std::fmt;
use std::sync::OnceLock;

pub mod check;
pub mod cli;
pub mod document;
mod en;
pub mod file;
pub mod input;
pub mod lessons;
pub mod limits;
mod pt;
pub mod report;
pub mod stepper;
pub mod texts;
pub mod tui;
pub mod verify;

pub use cli::CliMsg;
pub use file::FileMsg;
pub use input::InputMsg;
pub use report::ReportMsg;
pub use stepper::{HelpKey, LoadKind, Msg};
pub use texts::Texts;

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
            Lang::Xx => pseudo(&self.en()),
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
    /// The pseudo-locale of the tests (`--lang xx`): every catalogue text as `⟦English⟧`.
    Xx,
}

/// `text` as the pseudo-locale writes it: `⟦text⟧`.
fn pseudo(text: &str) -> String {
    format!("⟦{text}⟧")
}

/// The language the command line chose (`--lang`, read before the arguments are parsed).
static CHOSEN: OnceLock<Lang> = OnceLock::new();

impl Lang {
    /// The languages people read, Portuguese first (the pseudo-locale is not one).
    pub const ALL: [Lang; 2] = [Lang::Pt, Lang::En];

    /// The codes `--lang` takes, the pseudo-locale's last.
    pub const CODES: [&str; 3] = ["pt", "en", "xx"];

    /// `pt`, `en` or `xx`: the `--lang` code, and the folder of the lessons.
    pub fn code(self) -> &'static str {
        match self {
            Lang::Pt => "pt",
            Lang::En => "en",
            Lang::Xx => "xx",
        }
    }

    /// A `--lang` code (`pt`, `en`, `xx`), else `None`.
    pub fn from_code(code: &str) -> Option<Lang> {
        [Lang::Pt, Lang::En, Lang::Xx].into_iter().find(|lang| lang.code() == code)
    }

    /// This language's text of a `[pt, en]` pair.
    pub fn pick(self, pair: &[String; 2]) -> String {
        match self {
            Lang::Pt => pair[0].clone(),
            Lang::En => pair[1].clone(),
            Lang::Xx => pseudo(&pair[1]),
        }
    }

    /// A locale or a code (`pt`, `pt_BR.UTF-8`, `en_US`, `C`, `xx`): Portuguese when it starts
    /// with `pt`, the pseudo-locale for `xx`, else English.
    pub fn from_locale(locale: &str) -> Lang {
        let locale = locale.trim().to_ascii_lowercase();
        if locale.starts_with("pt") {
            Lang::Pt
        } else if locale == "xx" {
            Lang::Xx
        } else {
            Lang::En
        }
    }

    /// The flag, else the language the command line chose ([`Lang::choose_once`]), else the
    /// environment in POSIX order (`LC_ALL`, `LC_MESSAGES`, `LANG`). Every command reads its
    /// language here, with `None`.
    pub fn detect(flag: Option<&str>) -> Lang {
        match (flag, CHOSEN.get()) {
            (None, Some(chosen)) => *chosen,
            _ => Lang::choose(flag, |name| std::env::var(name).ok()),
        }
    }

    /// Fixes the process's language, once, from the command line's `--lang` (or the
    /// environment when it has none): later [`Lang::detect`]`(None)` calls return it.
    pub fn choose_once(flag: Option<&str>) -> Lang {
        *CHOSEN.get_or_init(|| Lang::choose(flag, |name| std::env::var(name).ok()))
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
