//! The reports' words in Portuguese.

use crate::dynamics::{Convention, JointKind, Phase};
use crate::i18n::ReportMsg;
use crate::words::count;

impl crate::i18n::Pt for ReportMsg<'_> {
    fn pt(&self) -> String {
        match *self {
            ReportMsg::Joints { n, kinds, convention } => format!(
                "{} {kinds}, {}",
                count(n, "junta", "juntas"),
                match convention {
                    Convention::Standard => "DH padrão (as notas, eqs. 11–23)",
                    Convention::Modified => "DH modificada (o Newton–Euler iterativo de Craig)",
                }
            ),
            ReportMsg::Step => "passo".to_string(),
            ReportMsg::Equation => "eq.".to_string(),
            ReportMsg::Quantity => "grandeza".to_string(),
            ReportMsg::Frame => "sistema".to_string(),
            ReportMsg::Unit => "unidade".to_string(),
            ReportMsg::Iteration { phase: Phase::Init, .. } => "inicialização".to_string(),
            ReportMsg::Iteration { phase: Phase::Forward, link } => format!("iteração direta, i = {link}"),
            ReportMsg::Iteration { phase: Phase::Backward, link } => format!("iteração reversa, i = {link}"),
            ReportMsg::Id => "id".to_string(),
            ReportMsg::Name => "nome".to_string(),
            ReportMsg::JointsColumn => "juntas".to_string(),
            ReportMsg::ConventionColumn => "convenção".to_string(),
            ReportMsg::Source => "fonte".to_string(),
            ReportMsg::ConventionWord(Convention::Standard) => "padrão".to_string(),
            ReportMsg::ConventionWord(Convention::Modified) => "modificada".to_string(),
            ReportMsg::LongExpression { size, value } => format!("(uma expressão de {size} nós por extenso) = {value}"),
            ReportMsg::ConventionLine(Convention::Standard) => {
                "convenção: DH padrão (as notas): ⁱ⁻¹Tᵢ = Rz(θᵢ) Tz(dᵢ) Tx(aᵢ) Rx(αᵢ), sistema {i} na extremidade distal do elo i"
                    .to_string()
            }
            ReportMsg::ConventionLine(Convention::Modified) => {
                "convenção: DH modificada (Craig): ⁱ⁻¹Tᵢ = Rx(αᵢ₋₁) Tx(aᵢ₋₁) Rz(θᵢ) Tz(dᵢ), sistema {i} na junta i".to_string()
            }
            ReportMsg::GravityLine { g } => format!("gravidade (sistema {{0}}): {g}"),
            ReportMsg::Parameters => "parâmetros".to_string(),
            ReportMsg::None => "(nenhum)".to_string(),
            ReportMsg::DhTable => "tabela DH".to_string(),
            ReportMsg::Joint => "junta".to_string(),
            ReportMsg::Range => "intervalo".to_string(),
            ReportMsg::JointKind(JointKind::Revolute) => "rotacional".to_string(),
            ReportMsg::JointKind(JointKind::Prismatic) => "prismática".to_string(),
            ReportMsg::InertialData => {
                "parâmetros de inércia (no sistema {i}; tensor de inércia em relação ao centro de massa)".to_string()
            }
            ReportMsg::Link { i, name, mass } => format!("elo {i}{name}: m = {mass}"),
            ReportMsg::DefaultState { q, qd, qdd } => format!("estado padrão: q = {q}, q̇ = {qd}, q̈ = {qdd}"),
            ReportMsg::TipLoad { force, moment, at } => {
                format!("carga na garra (sistema {{n}}): força {force}, momento {moment}, aplicados em {at}")
            }
            ReportMsg::Warnings => "avisos".to_string(),
            ReportMsg::Warning { text } => format!("aviso: {text}"),
            ReportMsg::PlotTitle { robot, seconds } => {
                format!("{robot}: τ(t) = M q̈ + V + G ao longo de um movimento quíntico de {seconds} s")
            }
            ReportMsg::CannotDraw { file, why } => format!("não consigo desenhar {file}: {why}"),
            ReportMsg::DrawHint => "dê -o tau.svg ou -o tau.png".to_string(),
            ReportMsg::NothingToDraw => "nada a desenhar: nenhuma amostra".to_string(),
            ReportMsg::FigureFormat { file } => format!("{file}: a figura se escreve como .svg ou .png"),
            ReportMsg::Wrote { file, samples, joints } => {
                format!("{file} escrito ({}, {})", count(samples, "amostra", "amostras"), count(joints, "junta", "juntas"))
            }
        }
    }
}
