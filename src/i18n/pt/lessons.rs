//! `nelab lesson` in Portuguese.

use crate::dynamics::Phase;
use crate::i18n::lessons::{LessonKind, LessonMsg};

impl crate::i18n::Pt for LessonMsg<'_> {
    fn pt(&self) -> String {
        match self {
            LessonMsg::Label { section: Some(section), .. } => format!("§{section}"),
            LessonMsg::Label { section: None, kind } => match kind {
                LessonKind::Example => "exemplo".into(),
                LessonKind::Appendix => "apêndice".into(),
                LessonKind::Exercise => "exercício".into(),
            },
            LessonMsg::StepsHeading => "Passos no stepper (tecla L; cada um diz o seu robô)".into(),
            LessonMsg::Step { phase, link, quantity, robot } => {
                let phase = match phase {
                    Phase::Init => "inicialização",
                    Phase::Forward => "iteração direta",
                    Phase::Backward => "iteração reversa",
                };
                format!("{phase}, i = {link}, {}, robô {robot}", quantity.symbol())
            }
            LessonMsg::Check => "conferir".into(),
            LessonMsg::Exercises => "Exercícios".into(),
        }
    }
}
