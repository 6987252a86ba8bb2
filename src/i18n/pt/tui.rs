//! O passo a passo (`nelab [ROBÔ]`), em português.

use crate::i18n::Pt;
use crate::i18n::tui::TuiMsg;

impl Pt for TuiMsg<'_> {
    fn pt(&self) -> String {
        match self {
            TuiMsg::FieldFull { max } => format!("o campo aceita no máximo {max} caracteres; o resto foi descartado"),
            TuiMsg::QuantitiesScrolled { a, b, last } => {
                format!(" Grandezas · sistemas {{{a}}}…{{{b}}} de {{0}}…{{{last}}} (< > ou a roda rolam) ")
            }
            TuiMsg::HelpTableScroll => {
                "rola a tabela de grandezas para os lados, um sistema de coordenadas por vez".into()
            }
            TuiMsg::LessonRobots { robots, steps: 1 } => format!("{robots} · 1 passo"),
            TuiMsg::LessonRobots { robots, steps: 0 } => (*robots).to_string(),
            TuiMsg::LessonRobots { robots, steps } => format!("{robots} · {steps} passos"),
        }
    }
}
