//! The robot file as written (SPEC §1): serde structs that keep each value's place.

use serde::Deserialize;
use serde::de::{self, Deserializer, Visitor};
use std::collections::BTreeMap;
use std::fmt;
use toml::Spanned;

/// A value: a TOML number, or a string in the expression syntax (`"l1"`, `"-pi/2"`).
#[derive(Clone, Debug, PartialEq)]
pub enum RawValue {
    Number(f64),
    Text(String),
}

impl<'de> Deserialize<'de> for RawValue {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ValueVisitor;
        impl Visitor<'_> for ValueVisitor {
            type Value = RawValue;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a number or an expression in quotes, such as 0.5, \"l1\" or \"-pi/2\"")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<RawValue, E> {
                Ok(RawValue::Number(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<RawValue, E> {
                // Robot data are small integers where they are integers at all.
                #[expect(
                    clippy::cast_precision_loss,
                    reason = "TOML integers beyond 2⁵³ are no robot's data; the nearest double is meant"
                )]
                Ok(RawValue::Number(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<RawValue, E> {
                #[expect(
                    clippy::cast_precision_loss,
                    reason = "TOML integers beyond 2⁵³ are no robot's data; the nearest double is meant"
                )]
                Ok(RawValue::Number(v as f64))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<RawValue, E> {
                Ok(RawValue::Text(v.to_string()))
            }
        }
        deserializer.deserialize_any(ValueVisitor)
    }
}

pub type SpannedValue = Spanned<RawValue>;
pub type Vector = Spanned<Vec<SpannedValue>>;

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub struct RawRobot {
    pub name: Spanned<crate::i18n::Texts>,
    pub summary: Option<crate::i18n::Texts>,
    pub source: Option<String>,
    pub convention: Spanned<String>,
    pub gravity: Option<Vector>,
    #[serde(default)]
    pub parameters: BTreeMap<Spanned<String>, SpannedValue>,
    pub state: Option<RawState>,
    pub tip: Option<RawTip>,
    pub links: Spanned<Vec<Spanned<RawLink>>>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub struct RawState {
    pub q: Option<Vector>,
    pub qd: Option<Vector>,
    pub qdd: Option<Vector>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub struct RawTip {
    pub force: Option<Vector>,
    pub moment: Option<Vector>,
    pub position: Option<Vector>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub struct RawLink {
    pub name: Option<crate::i18n::Texts>,
    pub joint: Spanned<String>,
    pub theta: SpannedValue,
    pub d: SpannedValue,
    pub a: SpannedValue,
    pub alpha: SpannedValue,
    pub mass: SpannedValue,
    pub com: Option<Vector>,
    pub inertia: Option<Spanned<RawInertia>>,
    pub qlim: Option<Vector>,
}

#[derive(Deserialize, Debug)]
#[serde(deny_unknown_fields)]
pub struct RawInertia {
    pub xx: SpannedValue,
    pub yy: SpannedValue,
    pub zz: SpannedValue,
    pub xy: Option<SpannedValue>,
    pub xz: Option<SpannedValue>,
    pub yz: Option<SpannedValue>,
}

/// The keys each table allows, for "did you mean" hints.
pub const TOP_KEYS: &[&str] =
    &["name", "summary", "source", "convention", "gravity", "parameters", "state", "tip", "links"];
pub const LINK_KEYS: &[&str] = &["name", "joint", "theta", "d", "a", "alpha", "mass", "com", "inertia", "qlim"];
pub const INERTIA_KEYS: &[&str] = &["xx", "yy", "zz", "xy", "xz", "yz"];
pub const STATE_KEYS: &[&str] = &["q", "qd", "qdd"];
pub const TIP_KEYS: &[&str] = &["force", "moment", "position"];
