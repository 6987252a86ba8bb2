//! What a typed value has wrong, in English.

use crate::i18n::InputMsg;
use crate::words::count;

impl crate::i18n::En for InputMsg<'_> {
    fn en(&self) -> String {
        match *self {
            InputMsg::ValueRule { names } => {
                format!("each value is a number or an expression over pi and the parameters ({names}), such as pi/4")
            }
            InputMsg::NoNames => "none".to_string(),
            InputMsg::Count { flag, found, expected: 3 } => {
                format!("{flag} has {}, but it needs 3 components (x,y,z)", count(found, "value", "values"))
            }
            InputMsg::Count { flag, found, expected } => format!(
                "{flag} has {}, but it needs {}, one per joint",
                count(found, "value", "values"),
                count(expected, "value", "values")
            ),
            InputMsg::ForExample { flag, values } => format!("for example {flag} {values}"),
            InputMsg::NotAPair { pair } => format!("--set {pair}: expected NAME=VALUE"),
            InputMsg::PairExample => "for example --set m2=1.5".to_string(),
            InputMsg::PhysicsWithSet { link, why } => format!("with --set, link {link}: {why}"),
            InputMsg::NotFiniteWithSet { key } => format!("with --set, {key} is not a finite number"),
            InputMsg::CheckSet { given } => format!("check the values given with --set ({given})"),
            InputMsg::NoParameter { robot, name } => format!("--set: `{robot}` has no parameter `{name}`"),
            InputMsg::Parameters { near: Some(near), all } => format!("did you mean `{near}`? its parameters: {all}"),
            InputMsg::Parameters { near: None, all } => format!("its parameters: {all}"),
        }
    }
}
