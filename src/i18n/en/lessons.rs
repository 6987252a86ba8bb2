//! `nelab lesson` in English.

use crate::dynamics::Phase;
use crate::i18n::lessons::{LessonKind, LessonMsg};

impl crate::i18n::En for LessonMsg<'_> {
    fn en(&self) -> String {
        match self {
            LessonMsg::Label { section: Some(section), .. } => format!("§{section}"),
            LessonMsg::Label { section: None, kind } => match kind {
                LessonKind::Example => "example".into(),
                LessonKind::Appendix => "appendix".into(),
                LessonKind::Exercise => "exercise".into(),
            },
            LessonMsg::StepsHeading => "Steps in the stepper (key L; each names its robot)".into(),
            LessonMsg::Step { phase, link, quantity, robot } => {
                let phase = match phase {
                    Phase::Init => "initialization",
                    Phase::Forward => "forward",
                    Phase::Backward => "backward",
                };
                format!("{phase}, i = {link}, {}, robot {robot}", quantity.symbol())
            }
            LessonMsg::Check => "check".into(),
            LessonMsg::Exercises => "Exercises".into(),
        }
    }
}
