//! The reports' words in English.

use crate::dynamics::{Convention, JointKind, Phase};
use crate::i18n::ReportMsg;

impl crate::i18n::En for ReportMsg<'_> {
    fn en(&self) -> String {
        match *self {
            ReportMsg::Joints { n, kinds, convention } => format!(
                "{n} joints {kinds}, {}",
                match convention {
                    Convention::Standard => "standard DH (the notes, eqs 11–23)",
                    Convention::Modified => "modified DH (Craig's iterative Newton–Euler)",
                }
            ),
            ReportMsg::Step => "step".to_string(),
            ReportMsg::Equation => "eq.".to_string(),
            ReportMsg::Quantity => "quantity".to_string(),
            ReportMsg::Frame => "frame".to_string(),
            ReportMsg::Unit => "unit".to_string(),
            ReportMsg::Iteration { phase: Phase::Init, .. } => "initialization".to_string(),
            ReportMsg::Iteration { phase: Phase::Forward, link } => format!("forward iteration, i = {link}"),
            ReportMsg::Iteration { phase: Phase::Backward, link } => format!("backward iteration, i = {link}"),
            ReportMsg::Id => "id".to_string(),
            ReportMsg::Name => "name".to_string(),
            ReportMsg::JointsColumn => "joints".to_string(),
            ReportMsg::ConventionColumn => "convention".to_string(),
            ReportMsg::Source => "source".to_string(),
            ReportMsg::ConventionWord(Convention::Standard) => "standard".to_string(),
            ReportMsg::ConventionWord(Convention::Modified) => "modified".to_string(),
            ReportMsg::LongExpression { size, value } => format!("(an expression of {size} nodes written out) = {value}"),
            ReportMsg::ConventionLine(Convention::Standard) => {
                "convention: standard DH (the notes): ⁱ⁻¹Tᵢ = Rz(θᵢ) Tz(dᵢ) Tx(aᵢ) Rx(αᵢ), frame {i} at the distal end of link i"
                    .to_string()
            }
            ReportMsg::ConventionLine(Convention::Modified) => {
                "convention: modified DH (Craig): ⁱ⁻¹Tᵢ = Rx(αᵢ₋₁) Tx(aᵢ₋₁) Rz(θᵢ) Tz(dᵢ), frame {i} at joint i".to_string()
            }
            ReportMsg::GravityLine { g } => format!("gravity (frame {{0}}): {g}"),
            ReportMsg::Parameters => "parameters".to_string(),
            ReportMsg::None => "(none)".to_string(),
            ReportMsg::DhTable => "DH table".to_string(),
            ReportMsg::Joint => "joint".to_string(),
            ReportMsg::Range => "range".to_string(),
            ReportMsg::JointKind(JointKind::Revolute) => "revolute".to_string(),
            ReportMsg::JointKind(JointKind::Prismatic) => "prismatic".to_string(),
            ReportMsg::InertialData => "inertial data (in frame {i}; inertia about the centre of mass)".to_string(),
            ReportMsg::Link { i, name, mass } => format!("link {i}{name}: m = {mass}"),
            ReportMsg::DefaultState { q, qd, qdd } => format!("default state: q = {q}, q̇ = {qd}, q̈ = {qdd}"),
            ReportMsg::TipLoad { force, moment, at } => {
                format!("tip load (frame {{n}}): force {force}, moment {moment}, at {at}")
            }
            ReportMsg::Warnings => "warnings".to_string(),
            ReportMsg::Warning { text } => format!("warning: {text}"),
            ReportMsg::PlotTitle { robot, seconds } => {
                format!("{robot}: τ(t) = M q̈ + V + G along a quintic move of {seconds} s")
            }
            ReportMsg::CannotDraw { file, why } => format!("cannot draw {file}: {why}"),
            ReportMsg::DrawHint => "give -o tau.svg or -o tau.png".to_string(),
            ReportMsg::NothingToDraw => "nothing to draw: no samples".to_string(),
            ReportMsg::FigureFormat { file } => format!("{file}: the figure is written as .svg or .png"),
            ReportMsg::Wrote { file, samples, joints } => format!("wrote {file} ({samples} samples, {joints} joints)"),
        }
    }
}
