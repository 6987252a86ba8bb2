//! The documents' words in English.

use crate::dynamics::{Convention, JointKind};
use crate::i18n::document::DocMsg;

impl crate::i18n::En for DocMsg<'_> {
    fn en(&self) -> String {
        match *self {
            DocMsg::Convention(Convention::Standard) => "Frames: standard DH (the notes, eqs 11–23).".into(),
            DocMsg::Convention(Convention::Modified) => "Frames: modified DH (Craig's iterative Newton–Euler).".into(),
            DocMsg::State => "State".into(),
            DocMsg::Gravity => "gravity".into(),
            DocMsg::Parameters => "Parameters".into(),
            DocMsg::NoParameters => "none".into(),
            DocMsg::Source => "Source".into(),
            DocMsg::DhTable => "Denavit–Hartenberg parameters".into(),
            DocMsg::JointColumn => "joint".into(),
            DocMsg::Joint(JointKind::Revolute) => "revolute".into(),
            DocMsg::Joint(JointKind::Prismatic) => "prismatic".into(),
            DocMsg::Drawing { links } => {
                format!(
                    "The arm at this state: links, joints 1–{links} and the x and z axes of frames {{0}}–{{{links}}}."
                )
            }
            DocMsg::DrawingSymbolic { links } => format!(
                "The arm at its file's state (the formulas hold at every state): joints 1–{links}, frames {{0}}–{{{links}}}."
            ),
            DocMsg::Initialization => "Initialization".into(),
            DocMsg::Forward { link } => format!("Forward iteration, i = {link}"),
            DocMsg::Backward { link } => format!("Backward iteration, i = {link}"),
            DocMsg::Result => "Result".into(),
            DocMsg::Columns => "eq.|formula|with the values|result".into(),
            DocMsg::Where => "where".into(),
            DocMsg::Given => "with".into(),
            DocMsg::Heading { id, name } => format!("Newton–Euler: {id} — {name}"),
            DocMsg::ExerciseHeading { seed, joints } => format!("Exercise {seed}: Newton–Euler for a {joints} arm"),
            DocMsg::Statement { links, joints } => format!(
                "The {joints} arm below has {links} links, described by the Denavit–Hartenberg parameters of the table \
                 and drawn at the given state. Using the recursive Newton–Euler formulation, find the joint torques \
                 and forces τ that produce the given motion."
            ),
            DocMsg::Data => "Data".into(),
            DocMsg::InertialData { p_c, inertia } => {
                format!("Each link's centre of mass {p_c} and inertia {inertia} are given in its own frame {{i}}.")
            }
            DocMsg::Tasks => "What to compute".into(),
            DocMsg::TaskForward { links, quantities } => {
                format!("The forward iteration, i = 1, …, {links}: {quantities}, each in frame {{i}}.")
            }
            DocMsg::TaskBackward { links, quantities } => {
                format!("The backward iteration, i = {links}, …, 1: {quantities}.")
            }
            DocMsg::TaskClosedForm => "τ in closed form, as a function of q, q̇, q̈ and the parameters.".into(),
            DocMsg::Answer => "Answer".into(),
            DocMsg::Key { seed } => format!("Answer key of exercise {seed}"),
            DocMsg::KeyNumeric => "τ at the given state".into(),
            DocMsg::KeyClosedForm => "τ in closed form".into(),
            DocMsg::KeyLastLink { quantities } => format!("The last link's {quantities} at the given state"),
            DocMsg::SheetIntro { robot } => format!("Homework sheet for {robot}: your results, step by step."),
            DocMsg::SheetHow { robot } => format!(
                "Uncomment a line and write your expression (syntax: nelab check --help); \
                 grade with `nelab check - --answers FILE` (this file names {robot})."
            ),
            DocMsg::SheetPhase { forward: true, link } => format!("Forward iteration, i = {link}"),
            DocMsg::SheetPhase { forward: false, link } => format!("Backward iteration, i = {link}"),
            DocMsg::DeriveTau => "closed-form joint torques".into(),
            DocMsg::DeriveTraceSymbolic => "every step of the recursion, symbolically".into(),
            DocMsg::DeriveSubstituted => "parameters substituted".into(),
            DocMsg::DeriveParameters { names } => format!("parameters: {names}"),
            DocMsg::DeriveRounded { digits } => format!("; numbers rounded to {digits} significant digits"),
            DocMsg::DeriveHeading { id, name, what, method, parameters, numbers } => {
                format!("{id} — {name}: {what} ({method}, textbook form; {parameters}{numbers})")
            }
            DocMsg::DeriveOperations { total, expanded } => {
                format!("operations: {total} in textbook form ({expanded} expanded)")
            }
        }
    }
}
