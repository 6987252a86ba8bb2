//! `check` in English.

use crate::dynamics::Mistake;
use crate::i18n::check::{CheckMsg, How, Part};

fn part(p: Part) -> &'static str {
    match p {
        Part::Inertia => "M(q) q̈ (the inertia terms)",
        Part::Velocity => "V(q, q̇) (the Coriolis and centrifugal terms)",
        Part::Gravity => "G(q) (the gravity terms)",
    }
}

fn mistake(m: Mistake) -> &'static str {
    match m {
        Mistake::None => "the right recursion",
        Mistake::BaseAxis => "every joint turning about the base axis ⁰Ẑ₀ instead of ⁱ⁻¹Ẑᵢ₋₁",
        Mistake::MixedFrames => {
            "the lever arm ⁱRᵢ₋₁ ⁱ⁻¹Pᵢ (in {i}) crossed with ⁱ⁻¹ω̇ᵢ, ⁱ⁻¹ωᵢ (in {i−1}), as in the line before (13)"
        }
        Mistake::OmegaZeroInEuler => "⁰ωᵢ instead of ⁱωᵢ in Euler's equation (19)",
        Mistake::TipSign => {
            "the tip load with the wrong sign (the force on the gripper instead of the force it exerts)"
        }
        Mistake::NoPrismaticCoriolis => "the Coriolis term 2 ω × ḋ Ẑ of a prismatic joint left out of v̇",
        Mistake::GravitySign => "gravity with the wrong sign (v̇₀ = +g instead of −g)",
        Mistake::NoGravity => "gravity forgotten (v̇₀ = 0 instead of −g)",
        Mistake::ComFrame => {
            "the centre of mass measured from the other end of the link (from the joint instead of the origin of {i})"
        }
        Mistake::InertiaAboutJoint => "the inertia about the joint instead of about the centre of mass",
        Mistake::NoOmegaCrossAxis => "equation (12) without its term ⁱ⁻¹ωᵢ₋₁ × θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁",
    }
}

fn shape(n: usize) -> String {
    match n {
        1 => "one value".to_string(),
        3 => "a vector of 3 components [x, y, z]".to_string(),
        n => format!("a list of {}", crate::words::count(n, "value", "values")),
    }
}

impl crate::i18n::En for CheckMsg<'_> {
    #[expect(clippy::too_many_lines, reason = "one exhaustive match: every message of the area")]
    fn en(&self) -> String {
        match self {
            CheckMsg::EqualExactly { name } => format!("equal: your {name} is the derived one (exactly)"),
            CheckMsg::Equal { name, how, agreeing, states } => {
                let how = match how {
                    How::Exactly => "exactly",
                    How::Numerically => "numerically",
                    How::AtRobotValues => "at this robot's parameter values",
                };
                format!("equal: your {name} is the derived one ({how}; confirmed at {agreeing} of {states} random states)")
            }
            CheckMsg::UndecidedNoState { name } => format!(
                "undecided: could not decide exactly whether your {name} is the derived one, and neither side could be evaluated at any random state"
            ),
            CheckMsg::Undecided { name, states } => format!(
                "undecided: could not decide exactly whether your {name} is the derived one; they are equal at all {states} random states tried"
            ),
            CheckMsg::DifferentForValues { name, values } => format!(
                "different as formulas: your {name} equals the derived one for this robot's numbers ({values}), not for other values of them"
            ),
            CheckMsg::DifferentForValuesHint => "a number stands where the derived form has a parameter (or a relation between parameters is assumed); write the parameter, pass --assume NAME=EXPR, or --numeric to compare numbers".into(),
            CheckMsg::BeyondDouble { name, states } => format!(
                "different beyond double precision: your {name} and the derived one have the same value to 14 significant digits at all {states} states tried, yet differ exactly"
            ),
            CheckMsg::BeyondDoubleHint => "a number in your answer differs from the robot's in its last digits: copy the robot file's numbers digit for digit, or pass --numeric to compare values".into(),
            CheckMsg::Different { name } => format!("different: your {name} is not the derived one"),
            CheckMsg::At { q, qd, qdd, parameters } => {
                let with = if parameters.is_empty() { "no parameters" } else { parameters };
                format!("at q = {q}, q̇ = {qd}, q̈ = {qdd}, with {with}:")
            }
            CheckMsg::Right { value } => format!("right: {value}"),
            CheckMsg::Yours { value } => format!("yours: {value}"),
            CheckMsg::ComponentOf { name, axis } => format!("{name}, component {axis}"),
            CheckMsg::RightMinusYours { difference } => format!("right − yours = {difference}"),
            CheckMsg::Missing { which, term } => format!("your {which} is missing {term}"),
            CheckMsg::MissingIn { which, rates } => format!("your {which} is missing a term in {rates}"),
            CheckMsg::Extra { which, term } => format!("your {which} has an extra {term}"),
            CheckMsg::WrongTerm { which, yours, right } => format!("your {which} has {yours} where {right} is right"),
            CheckMsg::NotRight { which, yours } => format!("your {which} has {yours}, which is not right"),
            CheckMsg::WrongIn { which, rates } => format!("your {which} has a wrong term in {rates}"),
            CheckMsg::NoRate => "no joint rate (a gravity or constant term)".into(),
            CheckMsg::More { count } => format!("… and {count} more {}", crate::words::noun(*count, "term", "terms")),
            CheckMsg::Part(p) => part(*p).into(),
            CheckMsg::MistakeIn { parts } => {
                let parts: Vec<&str> = parts.iter().map(|p| part(*p)).collect();
                format!("the mistake is in {}", parts.join(" and "))
            }
            CheckMsg::Frame { name, other, frame } => {
                let sup = crate::scripts::raised(&frame.to_string());
                let sub = crate::scripts::lowered(&other.to_string());
                format!("this is {name} written in {{{other}}}: multiply by {sup}R{sub} to write it in {{{frame}}}")
            }
            CheckMsg::Slip { name, mistake: m } => {
                let see = m.erratum().map_or_else(String::new, |k| format!(" — see erratum {k} (`nelab lesson errata`)"));
                format!("this is {name} with {}{see}", mistake(*m))
            }
            CheckMsg::Mistake(m) => mistake(*m).into(),
            CheckMsg::YourAnswer { error } => format!("your answer: {error}"),
            CheckMsg::Shape { target, right, yours } => {
                format!("{target} is {}, but the answer is {}", shape(*right), shape(*yours))
            }
            CheckMsg::RunTogether { piece } => format!("`{piece}` was read as one product: a comma missing?"),
            CheckMsg::DerivedUndefined { target, robot } => format!(
                "the derived {target} of `{robot}` is undefined (a division by zero or the root of a negative number in its values); compare numbers with `nelab trace`"
            ),
            CheckMsg::YoursUndefined { target } => {
                format!("your {target} is undefined (a division by zero, or a number too large to work out)")
            }
            CheckMsg::YoursUndefinedAtValues { target } => format!(
                "your {target} is undefined at this robot's parameter values (the root of a negative number, or a division by zero), at every state tried"
            ),
            CheckMsg::NoLinkNumber { name, stem } => format!("`{name}` needs a link number, e.g. `{stem}1`"),
            CheckMsg::UnknownQuantity { name } => format!(
                "unknown quantity `{name}`: use tau1, w1 (ω), wd1 (ω̇), vd1 (v̇), vcd1 (v̇c), F1, N1, f0, n0 — the number is the frame, as in ¹ω₁ and ⁰f₀"
            ),
            CheckMsg::NoTau { robot, n } => format!("`{robot}` has {n} joints: τ1 … τ{n}"),
            CheckMsg::NoSuchQuantity { robot, n, target, has } => {
                format!("`{robot}` has {n} links, and its trace has no {target}; it has {has}")
            }
            CheckMsg::AssumeForm { relation } => format!("--assume `{relation}`: expected NAME=EXPR, e.g. lc2=l2/2"),
            CheckMsg::AssumeUnknown { name, robot, names } => {
                format!("--assume `{name}`: not a parameter of `{robot}` ({names})")
            }
            CheckMsg::AssumeSyntax { name, error } => format!("--assume {name}: {error}"),
            CheckMsg::AssumeSelf { name } => format!("--assume {name}: the relation uses {name} itself"),
            CheckMsg::AssumeHint => "for example --assume lc2=l2/2,I2=m2*l2^2/12".into(),
            CheckMsg::SyntaxNames => "names: q1 qd1 qdd1 (θ1 θ̇1 θ̈1, d3 for a prismatic joint), c1 s12 …, the robot's parameters (`nelab show ROBOT`)".into(),
            CheckMsg::TooLarge { stop } => {
                format!("comparing the answer with the derived one is too large to work out symbolically: {stop}")
            }
            CheckMsg::TooLargeHint => {
                "the difference has too many terms to analyse: write the answer as a sum of fewer, simpler terms".into()
            }
            CheckMsg::SayWhat => "say what to check: --tau N, --quantity NAME or --answers FILE".into(),
            CheckMsg::SayWhatHint => "nelab check planar2r --tau 2 'm2 l1 l2 c2 qdd1 + …'".into(),
            CheckMsg::GiveExpression { name } => format!("give the expression to check for {name}"),
            CheckMsg::GiveExpressionHint => "put it in quotes after the flag".into(),
            CheckMsg::Tol => "for example --tol 1e-6".into(),
            CheckMsg::GiveSheet => "give the sheet: a .toml file with [answers]".into(),
            CheckMsg::SheetNoRobot => "the sheet names no robot".into(),
            CheckMsg::SheetNoRobotHint => "add robot = \"planar2r\" to the sheet, or give the robot".into(),
            CheckMsg::SheetRobotMismatch { named, given } => {
                format!("the sheet is for `{named}`, but the command line says `{given}`")
            }
            CheckMsg::SheetRobotMismatchHint => "give `-` to use the sheet's robot, or fix the sheet's robot = …".into(),
            CheckMsg::SheetRobotPlace { name } => {
                format!("the sheet's robot `{name}` is neither a bundled robot nor a .toml file beside the sheet")
            }
            CheckMsg::SheetRobotPlaceHint => "a sheet names a bundled id (`nelab robots`) or a file in its own folder, robot = \"arm.toml\"; give any other robot on the command line".into(),
            CheckMsg::EntryError { key, error } => format!("answers.{key}: {error}"),
            CheckMsg::EntryTooLarge { stop } => {
                format!("too large to compare with the derived one ({stop}): write it as a sum of fewer, simpler terms")
            }
            CheckMsg::AllRight { graded } => format!("all {graded} answers are right"),
            CheckMsg::NoneWrong { graded } => format!("no wrong answer among the {graded} graded"),
            CheckMsg::WrongStep { step, root: true } => {
                format!("first wrong step: {step} (the root: later steps build on it)")
            }
            CheckMsg::WrongStep { step, root: false } => format!("wrong step: {step}"),
            CheckMsg::ComesFrom { formula } => format!("it comes from {formula}"),
            CheckMsg::ShouldBe { target, right } => format!("it should be {target} = {right}"),
            CheckMsg::MoreWrong { count } => {
                format!("{count} more wrong {}", crate::words::noun(*count, "entry", "entries")) + " (without --first, each is explained)"
            }
            CheckMsg::NothingGraded => "no entry of the sheet could be graded (marked ! above)".into(),
            CheckMsg::NothingGradedHint => "fix those entries: the keys are w1, wd1, vd1, vcd1, F1, N1, f0, n0, tau1, …".into(),
        }
    }
}
