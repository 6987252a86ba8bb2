//! Texts that come with their translations, from a robot file (SPEC §1: `name`, `summary` and
//! a link's `name` may be `{ pt = "…", en = "…" }`): each language's text is the data itself.

use crate::i18n::{Lang, Message};
use serde::Deserialize;
use std::fmt;

/// One text per language. A file's plain string is the same text in every language.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Texts {
    /// Portuguese.
    pub pt: String,
    /// English.
    pub en: String,
}

impl Texts {
    /// The same text in every language (a name that is no word, a file's plain string).
    pub fn same(text: impl Into<String>) -> Texts {
        let text = text.into();
        Texts { pt: text.clone(), en: text }
    }

    /// Is every language's text empty?
    pub fn is_empty(&self) -> bool {
        self.pt.is_empty() && self.en.is_empty()
    }

    /// The name of an arm's first `k` links: `Stanford arm (links 1–3)`.
    #[must_use]
    pub fn first_links(&self, k: usize) -> Texts {
        Texts { pt: format!("{} (elos 1–{k})", self.pt), en: format!("{} (links 1–{k})", self.en) }
    }

    /// The text in `lang` ([`Message::text`], callable without the trait in scope).
    pub fn text(&self, lang: Lang) -> String {
        Message::text(self, lang)
    }
}

impl crate::i18n::Pt for Texts {
    fn pt(&self) -> String {
        self.pt.clone()
    }
}

impl crate::i18n::En for Texts {
    fn en(&self) -> String {
        self.en.clone()
    }
}

/// The text in the language the command line chose ([`Lang::detect`]).
impl fmt::Display for Texts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text(Lang::detect(None)))
    }
}

/// A file's `"text"` or `{ pt = "…", en = "…" }` (both required).
impl<'de> Deserialize<'de> for Texts {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Same(String),
            Each(Each),
        }
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Each {
            pt: String,
            en: String,
        }
        Ok(match Raw::deserialize(deserializer)? {
            Raw::Same(text) => Texts::same(text),
            Raw::Each(Each { pt, en }) => Texts { pt, en },
        })
    }
}
