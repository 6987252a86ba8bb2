//! The stepper (`nelab [ROBOT]`), in English.

use crate::i18n::En;
use crate::i18n::tui::TuiMsg;

impl En for TuiMsg<'_> {
    fn en(&self) -> String {
        match self {
            TuiMsg::FieldFull { max } => format!("a field takes at most {max} characters; the rest was dropped"),
            TuiMsg::QuantitiesScrolled { a, b, last } => {
                format!(" Quantities · frames {{{a}}}…{{{b}}} of {{0}}…{{{last}}} (< > or the wheel scroll) ")
            }
            TuiMsg::HelpTableScroll => "scroll the quantity table sideways, one frame at a time".into(),
            TuiMsg::LessonRobots { robots, steps: 1 } => format!("{robots} · 1 step"),
            TuiMsg::LessonRobots { robots, steps: 0 } => (*robots).to_string(),
            TuiMsg::LessonRobots { robots, steps } => format!("{robots} · {steps} steps"),
        }
    }
}
