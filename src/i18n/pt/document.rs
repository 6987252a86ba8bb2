//! As palavras dos documentos em português.

use crate::dynamics::{Convention, JointKind};
use crate::i18n::document::DocMsg;

impl crate::i18n::Pt for DocMsg<'_> {
    fn pt(&self) -> String {
        match *self {
            DocMsg::Convention(Convention::Standard) => {
                "Sistemas de coordenadas: DH padrão (as notas, eqs. 11–23).".into()
            }
            DocMsg::Convention(Convention::Modified) => {
                "Sistemas de coordenadas: DH modificada (Newton–Euler iterativo de Craig).".into()
            }
            DocMsg::State => "Estado".into(),
            DocMsg::Gravity => "gravidade".into(),
            DocMsg::Parameters => "Parâmetros".into(),
            DocMsg::NoParameters => "nenhum".into(),
            DocMsg::Source => "Fonte".into(),
            DocMsg::DhTable => "Parâmetros de Denavit–Hartenberg".into(),
            DocMsg::JointColumn => "junta".into(),
            DocMsg::Joint(JointKind::Revolute) => "rotacional".into(),
            DocMsg::Joint(JointKind::Prismatic) => "prismática".into(),
            DocMsg::Drawing { links } => format!(
                "O braço neste estado: elos, juntas 1–{links} e os eixos x e z dos sistemas de coordenadas \
                 {{0}}–{{{links}}}."
            ),
            DocMsg::DrawingSymbolic { links } => format!(
                "O braço no estado do seu arquivo (as fórmulas valem em qualquer estado): juntas 1–{links}, \
                 sistemas {{0}}–{{{links}}}."
            ),
            DocMsg::Initialization => "Inicialização".into(),
            DocMsg::Forward { link } => format!("Iteração direta, i = {link}"),
            DocMsg::Backward { link } => format!("Iteração reversa, i = {link}"),
            DocMsg::Result => "Resultado".into(),
            DocMsg::Columns => "eq.|fórmula|com os valores|resultado".into(),
            DocMsg::Where => "onde".into(),
            DocMsg::Given => "com".into(),
            DocMsg::Heading { id, name } => format!("Newton–Euler: {id} — {name}"),
            DocMsg::ExerciseHeading { seed, joints } => {
                format!("Exercício {seed}: Newton–Euler para um braço {joints}")
            }
            DocMsg::Statement { links, joints } => format!(
                "O braço {joints} abaixo tem {links} elos, descritos pelos parâmetros de Denavit–Hartenberg da \
                 tabela e desenhado no estado dado. Usando a formulação recursiva de Newton–Euler, calcule os \
                 torques e forças nas juntas τ que produzem o movimento dado."
            ),
            DocMsg::Data => "Dados".into(),
            DocMsg::InertialData { p_c, inertia } => format!(
                "O centro de massa {p_c} e o tensor de inércia {inertia} de cada elo são dados no seu próprio \
                 sistema de coordenadas {{i}}."
            ),
            DocMsg::Tasks => "O que calcular".into(),
            DocMsg::TaskForward { links, quantities } => {
                format!("As iterações diretas, i = 1, …, {links}: {quantities}, cada um no sistema {{i}}.")
            }
            DocMsg::TaskBackward { links, quantities } => {
                format!("As iterações reversas, i = {links}, …, 1: {quantities}.")
            }
            DocMsg::TaskClosedForm => "τ em forma fechada, em função de q, q̇, q̈ e dos parâmetros.".into(),
            DocMsg::Answer => "Resposta".into(),
            DocMsg::Key { seed } => format!("Gabarito do exercício {seed}"),
            DocMsg::KeyNumeric => "τ no estado dado".into(),
            DocMsg::KeyClosedForm => "τ em forma fechada".into(),
            DocMsg::KeyLastLink { quantities } => format!("{quantities} do último elo no estado dado"),
            DocMsg::SheetIntro { robot } => format!("Folha de exercício para {robot}: seus resultados, passo a passo."),
            DocMsg::SheetHow { robot } => format!(
                "Descomente uma linha e escreva a sua expressão (sintaxe: nelab check --help); \
                 corrija com `nelab check - --answers ARQUIVO` (este arquivo indica {robot})."
            ),
            DocMsg::SheetPhase { forward: true, link } => format!("Iteração direta, i = {link}"),
            DocMsg::SheetPhase { forward: false, link } => format!("Iteração reversa, i = {link}"),
            DocMsg::DeriveTau => "torques nas juntas em forma fechada".into(),
            DocMsg::DeriveTraceSymbolic => "cada passo da recursão, simbolicamente".into(),
            DocMsg::DeriveSubstituted => "parâmetros substituídos pelos seus valores".into(),
            DocMsg::DeriveParameters { names } => format!("parâmetros: {names}"),
            DocMsg::DeriveRounded { digits } => {
                format!("; números arredondados para {digits} algarismos significativos")
            }
            DocMsg::DeriveHeading { id, name, what, method, parameters, numbers } => {
                format!("{id} — {name}: {what} ({method}, forma de livro-texto; {parameters}{numbers})")
            }
            DocMsg::DeriveOperations { total, expanded } => {
                format!("operações: {total} na forma de livro-texto ({expanded} na forma expandida)")
            }
        }
    }
}
