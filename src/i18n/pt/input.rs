//! What a typed value has wrong, in Portuguese.

use crate::i18n::InputMsg;
use crate::words::count;

impl crate::i18n::Pt for InputMsg<'_> {
    fn pt(&self) -> String {
        match *self {
            InputMsg::ValueRule { names } => {
                format!("cada valor é um número ou uma expressão em pi e nos parâmetros ({names}), como pi/4")
            }
            InputMsg::NoNames => "nenhum".to_string(),
            InputMsg::Count { flag, found, expected: 3 } => {
                format!("{flag} tem {}, mas precisa de 3 componentes (x,y,z)", count(found, "valor", "valores"))
            }
            InputMsg::Count { flag, found, expected } => format!(
                "{flag} tem {}, mas precisa de {}, um por junta",
                count(found, "valor", "valores"),
                count(expected, "valor", "valores")
            ),
            InputMsg::ForExample { flag, values } => format!("por exemplo {flag} {values}"),
            InputMsg::NotAPair { pair } => format!("--set {pair}: esperado NOME=VALOR"),
            InputMsg::PairExample => "por exemplo --set m2=1.5".to_string(),
            InputMsg::PhysicsWithSet { link, why } => format!("com --set, elo {link}: {why}"),
            InputMsg::NotFiniteWithSet { key } => format!("com --set, {key} não é um número finito"),
            InputMsg::CheckSet { given } => format!("confira os valores dados com --set ({given})"),
            InputMsg::NoParameter { robot, name } => format!("--set: `{robot}` não tem parâmetro `{name}`"),
            InputMsg::Parameters { near: Some(near), all } => format!("quis dizer `{near}`? seus parâmetros: {all}"),
            InputMsg::Parameters { near: None, all } => format!("seus parâmetros: {all}"),
        }
    }
}
