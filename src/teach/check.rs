//! The homework checker: is a student's expression the derived one?
//!
//! The verdict is a promise: never "different" for equal things. It is decided exactly where
//! the canonical form can (the difference right − yours, cleared of the sums it divides by and
//! with half angles made whole, is a canonical polynomial: zero or not), and otherwise by
//! numbers at random states — with random parameter values too, so that `9.81` written for
//! `g` is caught as "equal for this robot's numbers, not as formulas". When neither can tell,
//! the verdict says so ([`Kind::Undecided`]). A wrong answer is also compared with the
//! mistaken recursions ([`Mistake`]) and with the right quantity in the neighbouring frames,
//! to name the misconception. The result is data ([`Verdict`]); the text report and JSON
//! are rendered from it.

use super::dice::Dice;
use crate::derive::{factor_order, textbook};
use crate::dynamics::{
    JointKind, JointState, Mistake, Phase, Quantity, StepId, Trace, Value, tau_with, trace, trace_with,
};
use crate::i18n::check::{CheckMsg, How, Part};
use crate::i18n::{Lang, Message};
use crate::robot::RobotModel;
use crate::symbolic::{
    Env, Expr, ParseContext, ParseError, Rational, Symbol, Term, Zero, budget, fold_angles, parse, parse_list,
    run_together, term_form, terms, zero_test,
};
use serde::Serialize;
use std::fmt::Write;

/// What a student's answer is compared with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// τ_i (a force for a prismatic joint).
    Tau(usize),
    /// A quantity of the trace and the frame it is expressed in (also its subscript).
    Quantity(Quantity, usize),
}

/// `τ₂` → `τ2`: subscript and superscript digits read as digits.
fn plain_digits(name: &str) -> String {
    name.chars()
        .map(|c| {
            let plain = crate::scripts::from_subscript(c).or_else(|| crate::scripts::from_superscript(c));
            plain.filter(char::is_ascii_digit).unwrap_or(c)
        })
        .collect()
}

/// A name `check` does not read as τᵢ or a quantity in a frame.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TargetError {
    /// A quantity without its number (`tau`, `omega`).
    NoLinkNumber {
        /// The name as given.
        name: String,
        /// Its quantity part.
        stem: String,
    },
    /// A name that is no quantity of the recursion.
    UnknownQuantity(String),
}

impl TargetError {
    fn message(&self) -> CheckMsg<'_> {
        match self {
            TargetError::NoLinkNumber { name, stem } => CheckMsg::NoLinkNumber { name, stem },
            TargetError::UnknownQuantity(name) => CheckMsg::UnknownQuantity { name },
        }
    }
}

impl crate::i18n::Pt for TargetError {
    fn pt(&self) -> String {
        crate::i18n::Pt::pt(&self.message())
    }
}

impl crate::i18n::En for TargetError {
    fn en(&self) -> String {
        crate::i18n::En::en(&self.message())
    }
}

impl std::fmt::Display for TargetError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&crate::i18n::En::en(self))
    }
}

impl std::error::Error for TargetError {}

/// Reads `tau1`, `w2`, `wd2`, `vd1`, `vcd1`, `F2`, `N2`, `f1`, `n0`, and the spellings users
/// try: `tau_2`, `τ2`, `τ₂`, `omega2`, `omega_dot2`, `v_dot1`, `v_c_dot1`.
///
/// # Errors
/// A message listing the names understood.
pub fn target(name: &str) -> Result<Target, TargetError> {
    let name = plain_digits(name.trim());
    let split = name.find(|c: char| c.is_ascii_digit()).unwrap_or(name.len());
    let (stem, digits) = name.split_at(split);
    let stem = stem.trim_end_matches(['_', ' ']);
    let index: usize =
        digits.parse().map_err(|_| TargetError::NoLinkNumber { name: name.clone(), stem: stem.to_string() })?;
    // One table of spellings, shared with `verify` and `batch`.
    let unknown = || TargetError::UnknownQuantity(name.clone());
    let key = crate::dynamics::spelling::key_of_stem(stem).ok_or_else(unknown)?;
    if key == "tau" {
        return Ok(Target::Tau(index));
    }
    let quantity = Quantity::ALL.into_iter().find(|q| q.json_key() == key).ok_or_else(unknown)?;
    Ok(Target::Quantity(quantity, index))
}

impl Target {
    /// As on the board: `τ₁`, `²ω̇₂`, `⁰f₀`.
    pub fn notation(self) -> String {
        match self {
            Target::Tau(i) => format!("τ{}", crate::scripts::lowered(&i.to_string())),
            Target::Quantity(q, frame) => q.notation(frame),
        }
    }
}

/// Why a check could not be made.
#[derive(Debug, Clone, PartialEq)]
pub enum CheckError {
    /// The answer does not parse (shown with a caret).
    Syntax(ParseError),
    /// The target does not exist for this robot, or the answer has the wrong shape.
    Usage(String),
}

impl CheckError {
    /// The error in `lang` (a syntax error with its caret).
    pub fn text(&self, lang: Lang) -> String {
        match self {
            CheckError::Syntax(e) => CheckMsg::YourAnswer { error: &e.to_string() }.text(lang),
            CheckError::Usage(m) => m.clone(),
        }
    }
}

impl std::fmt::Display for CheckError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text(Lang::En))
    }
}

/// How the checker is to decide.
#[derive(Debug, Clone, Default)]
pub struct CheckOptions {
    /// Decide at the robot's parameter values (numbers written for parameters are then equal).
    pub numeric: bool,
    /// Relations `name = expression` substituted into both sides first (`lc2 = l2/2`).
    pub assume: Vec<(String, Expr)>,
    /// The language of the verdicts' errors and reports.
    pub lang: Lang,
}

/// An `--assume` relation that does not read: which, and why.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct AssumptionError(pub String);

/// A target the robot does not have: the message names the ones it has.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct NoSuchTarget(pub String);

/// Reads `--assume lc2=l2/2,I2=m2*l2^2/12` (also `;` between relations).
///
/// # Errors
/// A relation without `=`, an unknown name, or a syntax error in its expression.
pub fn read_assumptions(model: &RobotModel, text: &str, lang: Lang) -> Result<Vec<(String, Expr)>, AssumptionError> {
    let context = context(model);
    let say = |m: CheckMsg<'_>| AssumptionError(m.text(lang));
    text.split([',', ';'])
        .filter(|r| !r.trim().is_empty())
        .map(|relation| {
            let (name, value) = relation.split_once('=').ok_or_else(|| say(CheckMsg::AssumeForm { relation }))?;
            let name = name.trim();
            if model.parameter(name).is_none() {
                let names: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
                return Err(say(CheckMsg::AssumeUnknown { name, robot: &model.id, names: &names.join(", ") }));
            }
            let e = parse(value, &context).map_err(|e| say(CheckMsg::AssumeSyntax { name, error: &e.to_string() }))?;
            if e.contains(&Symbol::param(name)) {
                return Err(say(CheckMsg::AssumeSelf { name }));
            }
            Ok((name.to_string(), e))
        })
        .collect()
}

/// equal, different or undecided.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// Equal as formulas (or, with `--numeric`, at the robot's values).
    Equal,
    /// Different: a witness state shows it.
    Different,
    /// Not decided exactly, and equal at every random state tried.
    Undecided,
}

/// How the verdict was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Basis {
    /// By the canonical form: true for every value of every symbol.
    Exact,
    /// By numbers at random states and parameter values.
    RandomStates,
    /// By numbers at the robot's own parameter values (`--numeric`).
    RobotValues,
}

/// A state where the two sides were evaluated, and both values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Witness {
    /// q at the witness state.
    pub q: Vec<f64>,
    /// q̇ there.
    pub qd: Vec<f64>,
    /// q̈ there.
    pub qdd: Vec<f64>,
    /// The parameters' values there.
    pub parameters: Vec<(String, f64)>,
    /// The derived value (left out of JSON and text with `--hide-answer`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub right: Option<Vec<f64>>,
    /// The answer's value there.
    pub yours: Vec<f64>,
}

/// How a term of the difference stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TermIs {
    /// In the right answer, not in yours.
    Missing,
    /// In yours, not in the right answer.
    Extra,
    /// In both, with another coefficient.
    Wrong,
}

/// One term of right − yours.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TermDifference {
    /// Missing, extra or wrong.
    pub is: TermIs,
    /// Your term (absent when missing).
    pub yours: Option<String>,
    /// The right term (absent when extra; hidden with `--hide-answer`).
    pub right: Option<String>,
    /// Its joint rates (`θ̇₁ θ̇₂`), what a hidden answer still tells; `None`: no joint rate
    /// (a gravity or constant term).
    pub rates: Option<String>,
}

/// One component (or the scalar) that differs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Component {
    /// `x`, `y`, `z`, or absent for a scalar.
    pub axis: Option<&'static str>,
    /// right − yours (hidden with `--hide-answer`).
    pub difference: Option<String>,
    /// The terms that differ.
    pub terms: Vec<TermDifference>,
    /// More terms than listed.
    pub more: usize,
    /// For a torque: which of M q̈, V, G the difference lies in.
    pub parts: Vec<Part>,
}

/// The slip that explains a wrong answer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Misconception {
    /// `base-axis`, …, or `frame` for the right quantity in a neighbouring frame.
    pub id: String,
    /// The slip, in words (English in JSON, in every language).
    pub message: String,
    /// The quantity and the slip, for the text in the reader's language.
    #[serde(skip)]
    pub slip: (String, Slip),
}

/// What a misconception is: the right value in a neighbouring frame, or a mistaken recursion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slip {
    /// The right quantity of frame {frame} written in {other}.
    Frame {
        /// The frame it was written in.
        other: usize,
        /// The frame it belongs in.
        frame: usize,
    },
    /// A classic slip of the recursion.
    Mistake(Mistake),
}

impl Misconception {
    /// The misconception `slip` of the quantity `name` (`²ω₂`).
    pub fn new(name: &str, slip: Slip) -> Self {
        let id = match slip {
            Slip::Frame { .. } => "frame".to_string(),
            Slip::Mistake(m) => m.id().to_string(),
        };
        let mut m = Misconception { id, message: String::new(), slip: (name.to_string(), slip) };
        m.message = m.text(Lang::En);
        m
    }

    /// "this is ²ω₂ written in {1}: …", "this is τ₂ with …" in `lang`.
    pub fn text(&self, lang: Lang) -> String {
        let name = self.slip.0.as_str();
        match self.slip.1 {
            Slip::Frame { other, frame } => CheckMsg::Frame { name, other, frame }.text(lang),
            Slip::Mistake(mistake) => CheckMsg::Slip { name, mistake }.text(lang),
        }
    }
}

/// The checker's verdict as data; [`Verdict::text`] and JSON render it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verdict {
    /// `τ₂`, `²ω₂`.
    pub target: String,
    /// Equal, different or undecided.
    pub verdict: Kind,
    /// Exactly, or by numbers.
    pub basis: Basis,
    /// Random states tried, and how many agreed numerically.
    pub states: usize,
    /// How many of them agreed.
    pub agreeing: usize,
    /// Where they differ (or, when equal only for the robot's numbers, where that shows).
    pub witness: Option<Witness>,
    /// Equal at the robot's parameter values but not as formulas: the parameters that matter,
    /// with their values (`g = 9.81`).
    pub only_for_values_of: Vec<String>,
    /// Different exactly, yet the same double at every state: a number of the answer differs
    /// from the robot's beyond the 16th digit (`0.30929618394737324` for `…26`).
    pub only_beyond_double_precision: bool,
    /// The components that differ.
    pub components: Vec<Component>,
    /// The slip that explains the difference, if one does.
    pub misconception: Option<Misconception>,
    /// The derived answer in Unicode (absent with `--hide-answer`).
    pub right: Option<String>,
}

impl Verdict {
    /// Is the answer right?
    pub fn equal(&self) -> bool {
        self.verdict == Kind::Equal
    }

    /// The report for people in `lang`, rendered from the verdict alone.
    pub fn text(&self, lang: Lang) -> String {
        let mut out = String::new();
        let mut line = |indent: &str, m: CheckMsg<'_>| {
            let _ = writeln!(out, "{indent}{}", m.text(lang));
        };
        let name = self.target.as_str();
        let how = match self.basis {
            Basis::Exact => How::Exactly,
            Basis::RandomStates => How::Numerically,
            Basis::RobotValues => How::AtRobotValues,
        };
        let (agreeing, states) = (self.agreeing, self.states);
        match self.verdict {
            Kind::Equal if states == 0 => line("", CheckMsg::EqualExactly { name }),
            Kind::Equal => line("", CheckMsg::Equal { name, how, agreeing, states }),
            Kind::Undecided if states == 0 => line("", CheckMsg::UndecidedNoState { name }),
            Kind::Undecided => line("", CheckMsg::Undecided { name, states }),
            Kind::Different if !self.only_for_values_of.is_empty() => {
                line("", CheckMsg::DifferentForValues { name, values: &self.only_for_values_of.join(", ") });
                line("  ", CheckMsg::DifferentForValuesHint);
            }
            Kind::Different if self.only_beyond_double_precision => {
                line("", CheckMsg::BeyondDouble { name, states });
                line("  ", CheckMsg::BeyondDoubleHint);
            }
            Kind::Different => line("", CheckMsg::Different { name }),
        }
        if let Some(m) = &self.misconception {
            let _ = writeln!(out, "  {}", m.text(lang));
        }
        if let Some(w) = &self.witness {
            let parameters: Vec<String> =
                w.parameters.iter().map(|(p, v)| format!("{p} = {}", crate::report::compact(*v))).collect();
            let at =
                CheckMsg::At { q: &fmt(&w.q), qd: &fmt(&w.qd), qdd: &fmt(&w.qdd), parameters: &parameters.join(", ") };
            let _ = writeln!(out, "  {}", at.text(lang));
            let (r, y) = distinct_texts(w.right.as_deref(), &w.yours);
            if let Some(r) = r {
                let _ = writeln!(out, "    {}", CheckMsg::Right { value: &r }.text(lang));
            }
            let _ = writeln!(out, "    {}", CheckMsg::Yours { value: &y }.text(lang));
        }
        for c in &self.components {
            let which = match c.axis {
                Some(axis) => CheckMsg::ComponentOf { name, axis }.text(lang),
                None => name.to_string(),
            };
            let which = which.as_str();
            let mut say = |m: CheckMsg<'_>| {
                let _ = writeln!(out, "  {}", m.text(lang));
            };
            if let Some(difference) = &c.difference {
                say(CheckMsg::RightMinusYours { difference });
            }
            for t in &c.terms {
                let rates = t.rates.as_deref().map_or_else(|| CheckMsg::NoRate.text(lang), str::to_string);
                let rates = rates.as_str();
                say(match (t.is, &t.yours, &t.right) {
                    (TermIs::Missing, _, Some(term)) => CheckMsg::Missing { which, term },
                    (TermIs::Missing, _, None) => CheckMsg::MissingIn { which, rates },
                    (TermIs::Extra, Some(term), _) => CheckMsg::Extra { which, term },
                    (TermIs::Wrong, Some(yours), Some(right)) => CheckMsg::WrongTerm { which, yours, right },
                    (_, Some(yours), None) => CheckMsg::NotRight { which, yours },
                    (_, None, _) => CheckMsg::WrongIn { which, rates },
                });
            }
            if c.more > 0 {
                say(CheckMsg::More { count: c.more });
            }
            if !c.parts.is_empty() {
                say(CheckMsg::MistakeIn { parts: &c.parts });
            }
        }
        out
    }
}

fn fmt(v: &[f64]) -> String {
    match v {
        [x] => crate::report::fixed(*x),
        v => crate::report::fixed_list(v),
    }
}

/// Both value lists as text, with more digits when the short forms would read the same.
fn distinct_texts(right: Option<&[f64]>, yours: &[f64]) -> (Option<String>, String) {
    let full = |v: &[f64]| {
        let items: Vec<String> = v.iter().map(|x| format!("{x:e}")).collect();
        if items.len() == 1 { items[0].clone() } else { format!("[{}]", items.join(", ")) }
    };
    match right {
        Some(r) if fmt(r) == fmt(yours) && r != yours => (Some(full(r)), full(yours)),
        Some(r) => (Some(fmt(r)), fmt(yours)),
        None => (None, fmt(yours)),
    }
}

/// The parse context of a robot: its parameters and joints (so `c12`, `θ̇1`, `d3` work).
pub fn context(model: &RobotModel) -> ParseContext {
    ParseContext { parameters: model.parameters.iter().map(|p| p.name.clone()).collect(), joints: model.joint_kinds() }
}

/// The value of `target` in `symbolic`: one expression (τ) or three (a vector, in its frame).
///
/// # Errors
/// A target this robot does not have, with the ones it has.
pub fn reference(
    model: &RobotModel,
    symbolic: &Trace<Expr>,
    target: Target,
    lang: Lang,
) -> Result<Vec<Expr>, NoSuchTarget> {
    let n = model.dof();
    match target {
        Target::Tau(i) => symbolic
            .tau
            .get(i.wrapping_sub(1))
            .map(|t| vec![t.clone()])
            .ok_or_else(|| NoSuchTarget(CheckMsg::NoTau { robot: &model.id, n }.text(lang))),
        Target::Quantity(q, frame) => {
            let step = symbolic.position_in_frame(q, frame).map(|k| &symbolic.steps[k]);
            match step.map(|s| &s.value) {
                Some(Value::Vector(v)) => Ok(v.iter().cloned().collect()),
                Some(Value::Scalar(x)) => Ok(vec![x.clone()]),
                None => {
                    let frames: Vec<String> =
                        symbolic.steps.iter().filter(|s| s.quantity == q).map(|s| q.notation(s.frame)).collect();
                    let target = q.notation(frame);
                    Err(NoSuchTarget(
                        CheckMsg::NoSuchQuantity { robot: &model.id, n, target: &target, has: &frames.join(", ") }
                            .text(lang),
                    ))
                }
            }
        }
    }
}

/// Checks `answer` against the derived `target` of `model`.
///
/// # Errors
/// A syntax error in the answer, an unknown target, or a wrong number of components.
pub fn check(model: &RobotModel, target: Target, answer: &str) -> Result<Verdict, CheckError> {
    check_with(model, target, answer, &CheckOptions::default(), false)
}

/// [`check`] with options; `hide_answer` keeps the right answer out of the verdict.
///
/// # Errors
/// As [`check`].
pub fn check_with(
    model: &RobotModel,
    target: Target,
    answer: &str,
    options: &CheckOptions,
    hide_answer: bool,
) -> Result<Verdict, CheckError> {
    let mut checker = Checker::new(model, options);
    checker.check(target, answer, hide_answer)
}

/// The symbolic traces a check needs, computed once (a sheet checks many answers).
pub struct Checker<'m> {
    model: &'m RobotModel,
    options: &'m CheckOptions,
    right: Trace<Expr>,
    /// The mistaken runs, computed when first needed: τ only, or every step.
    mistaken_tau: Option<Vec<(Mistake, Trace<Expr>)>>,
    mistaken: Option<Vec<(Mistake, Trace<Expr>)>>,
}

/// The mistakes that can change anything on `robot` (no 2ω×ḋ without a prismatic joint,
/// no tip sign without a tip load), run with every step kept or for τ only.
fn mistaken_runs(model: &RobotModel, steps: bool) -> Vec<(Mistake, Trace<Expr>)> {
    let (robot, state) = (model.symbolic(), model.symbolic_state());
    let prismatic = robot.links.iter().any(|l| l.joint() == JointKind::Prismatic);
    let tip = robot.tip.force.iter().chain(robot.tip.moment.iter()).any(|e| !e.is_zero());
    Mistake::ALL
        .iter()
        .filter(|m| match m {
            Mistake::NoPrismaticCoriolis => prismatic,
            Mistake::TipSign => tip,
            _ => true,
        })
        .map(|m| {
            let run = if steps {
                trace_with(&robot, &state, *m)
            } else {
                Trace { geometry: Vec::new(), steps: Vec::new(), tau: tau_with(&robot, &state, *m) }
            };
            (*m, run)
        })
        .collect()
}

impl<'m> Checker<'m> {
    /// A checker for `model`: the right recursion and the mistaken ones, run once.
    pub fn new(model: &'m RobotModel, options: &'m CheckOptions) -> Self {
        let right = trace(&model.symbolic(), &model.symbolic_state());
        Checker { model, options, right, mistaken_tau: None, mistaken: None }
    }

    /// `e` with the assumed relations put in.
    fn assumed(&self, e: &Expr) -> Expr {
        assumed_with(&self.options.assume, e)
    }

    /// Checks one answer.
    ///
    /// # Errors
    /// As [`check`].
    pub fn check(&mut self, target: Target, answer: &str, hide_answer: bool) -> Result<Verdict, CheckError> {
        let model = self.model;
        let lang = self.options.lang;
        let usage = |m: CheckMsg<'_>| CheckError::Usage(m.text(lang));
        let name = target.notation();
        let right = reference(model, &self.right, target, lang).map_err(|e| CheckError::Usage(e.0))?;
        let yours = parse_list(answer, &context(model)).map_err(CheckError::Syntax)?;
        if yours.len() != right.len() {
            let mut message = CheckMsg::Shape { target: &name, right: right.len(), yours: yours.len() }.text(lang);
            if yours.len() < right.len()
                && let Some(piece) = run_together(answer)
            {
                let _ = write!(message, "\n  {}", CheckMsg::RunTogether { piece: &piece }.text(lang));
            }
            return Err(CheckError::Usage(message));
        }
        let right: Vec<Expr> = right.iter().map(|e| self.assumed(e)).collect();
        let yours: Vec<Expr> = yours.iter().map(|e| self.assumed(e)).collect();
        if right.iter().any(Expr::is_undefined) {
            return Err(usage(CheckMsg::DerivedUndefined { target: &name, robot: &model.id }));
        }
        if yours.iter().any(Expr::is_undefined) {
            return Err(usage(CheckMsg::YoursUndefined { target: &name }));
        }
        if undefined_at_robot_values(model, &right, &yours) {
            return Err(usage(CheckMsg::YoursUndefinedAtValues { target: &name }));
        }
        let joints = model.joint_kinds();
        let mut verdict = decide(model, &right, &yours, self.options.numeric);
        verdict.target = target.notation();
        if !hide_answer {
            verdict.right = Some(show_list(&right, &joints));
        }
        if verdict.verdict == Kind::Different {
            if verdict.only_for_values_of.is_empty() {
                verdict.components = components(&right, &yours, target, model.dof(), &joints, hide_answer);
            }
            verdict.misconception = self.misconception(target, &yours);
        }
        if hide_answer && let Some(w) = &mut verdict.witness {
            w.right = None;
        }
        Ok(verdict)
    }

    /// The mistaken recursion or the neighbouring frame whose value is exactly `yours`.
    fn misconception(&mut self, target: Target, yours: &[Expr]) -> Option<Misconception> {
        let model = self.model;
        let same =
            |a: &[Expr], b: &[Expr]| a.iter().zip(b).all(|(x, y)| zero_test(&(x.clone() - y.clone())) == Zero::Yes);
        let name = target.notation();
        if let Target::Quantity(q, frame) = target
            && q != Quantity::Tau
            && let Ok(v) = reference(model, &self.right, target, Lang::En)
            && v.len() == 3
        {
            let v = nalgebra::Vector3::new(v[0].clone(), v[1].clone(), v[2].clone());
            // ^{f-1}R_f v (written in {f−1}) and ^{f+1}R_f v = (^fR_{f+1})ᵀ v (written in {f+1}).
            let mut neighbours = Vec::new();
            if frame >= 1
                && let Some((r, _)) = self.right.geometry.get(frame - 1)
            {
                neighbours.push((frame - 1, r * &v));
            }
            if let Some((r, _)) = self.right.geometry.get(frame) {
                neighbours.push((frame + 1, r.transpose() * &v));
            }
            for (other, w) in neighbours {
                let w: Vec<Expr> = w.iter().map(|e| self.assumed(e)).collect();
                if same(&w, yours) {
                    return Some(Misconception::new(&name, Slip::Frame { other, frame }));
                }
            }
        }
        let mistaken = match target {
            Target::Tau(_) => self.mistaken_tau.get_or_insert_with(|| mistaken_runs(model, false)),
            Target::Quantity(..) => self.mistaken.get_or_insert_with(|| mistaken_runs(model, true)),
        };
        let assume = &self.options.assume;
        let found = mistaken.iter().find_map(|(m, t)| {
            let v: Vec<Expr> = reference(model, t, target, Lang::En).ok()?;
            let v: Vec<Expr> = v.iter().map(|e| assumed_with(assume, e)).collect();
            same(&v, yours).then_some(*m)
        })?;
        Some(Misconception::new(&name, Slip::Mistake(found)))
    }
}

/// Whether `yours` has no value at the robot's parameter values at any sample state where
/// `right` has one (√ of a negative parameter, `sqrt(-sqrt(m1))`): bad input, not undecided.
fn undefined_at_robot_values(model: &RobotModel, right: &[Expr], yours: &[Expr]) -> bool {
    let defined = |v: &[Expr], env: &Env| v.iter().all(|e| e.eval_in(env).is_ok_and(f64::is_finite));
    let mut right_defined = false;
    for state in sample_states(model, STATES) {
        let env = model.env(&state);
        if defined(yours, &env) {
            return false;
        }
        right_defined |= defined(right, &env);
    }
    right_defined
}

/// `e` with the relations `name = expression` put in.
fn assumed_with(assume: &[(String, Expr)], e: &Expr) -> Expr {
    if assume.is_empty() {
        return e.clone();
    }
    e.substitute(&|s| match s {
        Symbol::Param(p) => assume.iter().find(|(n, _)| **n == **p).map(|(_, e)| e.clone()),
        _ => None,
    })
}

fn show_list(v: &[Expr], joints: &[JointKind]) -> String {
    let items: Vec<String> = v.iter().map(|e| textbook(e).unicode(joints)).collect();
    if items.len() == 1 { items[0].clone() } else { format!("[{}]", items.join(", ")) }
}

/// The number of random states tried.
const STATES: usize = 20;

/// Where both sides were evaluated: a state, the parameter values, both values.
struct Sample {
    state: JointState<f64>,
    parameters: Vec<(String, f64)>,
    right: Vec<f64>,
    yours: Vec<f64>,
}

impl Sample {
    /// The largest gap relative to `scale`, per component.
    fn gap(&self, scale: &[f64]) -> f64 {
        self.right.iter().zip(&self.yours).zip(scale).map(|((a, b), s)| (a - b).abs() / s).fold(0.0, f64::max)
    }

    fn witness(&self) -> Witness {
        Witness {
            q: self.state.q.clone(),
            qd: self.state.qd.clone(),
            qdd: self.state.qdd.clone(),
            parameters: self.parameters.clone(),
            right: Some(self.right.clone()),
            yours: self.yours.clone(),
        }
    }
}

/// The relative gap below which two values count as equal.
const TOLERANCE: f64 = 1e-9;

/// The relative gap of a few rounding errors of a double: values this close print the same.
const DOUBLE_PRECISION: f64 = 1e-14;

/// Equal, different or undecided, with the evidence (no terms or misconception yet).
fn decide(model: &RobotModel, right: &[Expr], yours: &[Expr], numeric: bool) -> Verdict {
    let exact: Vec<Zero> = right.iter().zip(yours).map(|(r, y)| zero_test(&(r.clone() - y.clone()))).collect();
    let at_robot = samples(model, right, yours, false);
    let at_random = samples(model, right, yours, true);
    let scale = scales(&at_robot, &at_random, right.len());
    let agree = |s: &[Sample]| s.iter().filter(|x| x.gap(&scale) <= TOLERANCE).count();
    let worst = |s: &[Sample]| s.iter().max_by(|a, b| a.gap(&scale).total_cmp(&b.gap(&scale))).map(Sample::witness);
    let mut v = Verdict {
        target: String::new(),
        verdict: Kind::Equal,
        basis: Basis::Exact,
        states: at_robot.len(),
        agreeing: agree(&at_robot),
        witness: None,
        only_for_values_of: Vec::new(),
        only_beyond_double_precision: false,
        components: Vec::new(),
        misconception: None,
        right: None,
    };
    let robot_agree = v.agreeing == v.states;
    if exact.iter().all(|z| *z == Zero::Yes) {
        return v;
    }
    if at_robot.is_empty() {
        // No state could be evaluated: only the exact test speaks.
        v.verdict = if exact.contains(&Zero::No) { Kind::Different } else { Kind::Undecided };
        return v;
    }
    if numeric {
        v.basis = Basis::RobotValues;
        if !robot_agree {
            v.verdict = Kind::Different;
            v.witness = worst(&at_robot);
        }
        return v;
    }
    let random_agree = agree(&at_random) == at_random.len();
    let decided_different = exact.contains(&Zero::No);
    v.basis = if decided_different { Basis::Exact } else { Basis::RandomStates };
    match (robot_agree, random_agree) {
        (false, _) => {
            v.verdict = Kind::Different;
            v.witness = worst(&at_robot);
        }
        (true, false) => {
            v.verdict = Kind::Different;
            v.witness = worst(&at_random);
            v.only_for_values_of = parameters_that_matter(model, right, yours, &scale);
        }
        (true, true) if decided_different => {
            // Exactly different, by less than the numbers show: the witness prints every digit,
            // unless a double cannot tell them apart at all.
            v.verdict = Kind::Different;
            let same_double = |s: &[Sample]| s.iter().all(|x| x.gap(&scale) <= DOUBLE_PRECISION);
            v.only_beyond_double_precision = same_double(&at_robot) && same_double(&at_random);
            if !v.only_beyond_double_precision {
                v.witness = worst(&at_robot);
            }
        }
        (true, true) => v.verdict = Kind::Undecided,
    }
    v
}

/// Per component, the size of the values seen (so that a gap is relative to it).
fn scales(a: &[Sample], b: &[Sample], n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| {
            a.iter()
                .chain(b)
                .flat_map(|s| [s.right[k].abs(), s.yours[k].abs()])
                .fold(0.0, f64::max)
                .max(f64::MIN_POSITIVE)
        })
        .collect()
}

/// The parameters whose value alone makes the two sides agree.
fn parameters_that_matter(model: &RobotModel, right: &[Expr], yours: &[Expr], scale: &[f64]) -> Vec<String> {
    let states = sample_states(model, 6);
    model
        .parameters
        .iter()
        .filter(|p| {
            let mut values: Vec<(String, f64)> = model.parameters.iter().map(|q| (q.name.clone(), q.value)).collect();
            states.iter().enumerate().any(|(k, s)| {
                for (name, value) in &mut values {
                    if *name == p.name {
                        #[expect(clippy::cast_precision_loss, reason = "k counts parameters: a few")]
                        let nudge = 1.37 + 0.11 * k as f64;
                        *value = p.value * nudge + 0.1 * nudge;
                    }
                }
                let sample = evaluate(model, s, &values, right, yours);
                sample.is_some_and(|x| x.gap(scale) > TOLERANCE)
            })
        })
        .map(|p| format!("{} = {}", p.name, crate::report::compact(p.value)))
        .collect()
}

fn evaluate(
    model: &RobotModel,
    state: &JointState<f64>,
    parameters: &[(String, f64)],
    right: &[Expr],
    yours: &[Expr],
) -> Option<Sample> {
    let mut env: Env = model.env(state);
    env.parameters = parameters.iter().cloned().collect();
    let values =
        |v: &[Expr]| -> Option<Vec<f64>> { v.iter().map(|e| e.eval_in(&env).ok().filter(|x| x.is_finite())).collect() };
    Some(Sample { state: state.clone(), parameters: parameters.to_vec(), right: values(right)?, yours: values(yours)? })
}

/// Both sides at random states, with the robot's parameter values or random ones.
fn samples(model: &RobotModel, right: &[Expr], yours: &[Expr], random_parameters: bool) -> Vec<Sample> {
    let mut dice = Dice::new(0x9e37_79b9_7f4a_7c15);
    sample_states(model, STATES)
        .iter()
        .filter_map(|s| {
            let parameters: Vec<(String, f64)> = model
                .parameters
                .iter()
                .map(|p| {
                    let value = if random_parameters {
                        let u = dice.unit();
                        p.value * (0.6 + 0.8 * u) + 0.3 * (u - 0.5)
                    } else {
                        p.value
                    };
                    (p.name.clone(), value)
                })
                .collect();
            evaluate(model, s, &parameters, right, yours)
        })
        .collect()
}

/// The differing components: right − yours, term by term, and the part of τ.
fn components(
    right: &[Expr],
    yours: &[Expr],
    target: Target,
    n: usize,
    joints: &[JointKind],
    hide_answer: bool,
) -> Vec<Component> {
    let axes = ["x", "y", "z"];
    (0..right.len())
        .filter_map(|k| {
            let d = right[k].clone() - yours[k].clone();
            if zero_test(&d) == Zero::Yes {
                return None;
            }
            let (terms, more) = term_differences(&right[k], &yours[k], &d, joints, hide_answer);
            Some(Component {
                axis: (right.len() == 3).then_some(axes[k]),
                difference: (!hide_answer).then(|| textbook(&d).unicode(joints)),
                terms,
                more,
                parts: if matches!(target, Target::Tau(_)) { part_of(&d, n) } else { Vec::new() },
            })
        })
        .collect()
}

/// "your τ1 is missing −2 m₂ l₁ l₂ s₂ θ̇₁ θ̇₂", term by term of the difference (at most eight).
fn term_differences(
    right: &Expr,
    yours: &Expr,
    difference: &Expr,
    joints: &[JointKind],
    hide_answer: bool,
) -> (Vec<TermDifference>, usize) {
    // Angle sums folded in all three, so a term reads c₁₂ as the student wrote it.
    let folded = |e: &Expr| fold_angles(terms(e));
    let (right, yours) = (folded(right), folded(yours));
    let coefficient = |ts: &[Term], t: &Term| {
        ts.iter().find(|u| u.key() == t.key()).map_or(Rational::ZERO, |u| u.coefficient.clone())
    };
    let show = |k: Rational, t: &Term| {
        term_form(&Term { coefficient: k, factors: t.factors.clone() }, &factor_order).unicode(joints)
    };
    let rates = |t: &Term| {
        let factors: Vec<(Expr, i64)> = t
            .factors
            .iter()
            .filter(|(b, _)| matches!(b.node(), crate::symbolic::Node::Sym(Symbol::Qd(_) | Symbol::Qdd(_))))
            .cloned()
            .collect();
        (!factors.is_empty())
            .then(|| term_form(&Term { coefficient: Rational::ONE, factors }, &factor_order).unicode(joints))
    };
    let all = folded(difference);
    let list = all
        .iter()
        .take(8)
        .map(|t| {
            let (r, y) = (coefficient(&right, t), coefficient(&yours, t));
            let is = if y.is_zero() {
                TermIs::Missing
            } else if r.is_zero() {
                TermIs::Extra
            } else {
                TermIs::Wrong
            };
            TermDifference {
                is,
                yours: (!y.is_zero()).then(|| show(y, t)),
                right: (!r.is_zero() && !hide_answer).then(|| show(r, t)),
                rates: rates(t),
            }
        })
        .collect();
    (list, all.len().saturating_sub(8))
}

/// Which of M q̈, V, G a torque difference lies in.
fn part_of(d: &Expr, n: usize) -> Vec<Part> {
    let at_rest = d.substitute(&|s| matches!(s, Symbol::Qd(_) | Symbol::Qdd(_)).then(Expr::zero));
    let inertial = (1..=n).fold(Expr::zero(), |acc, j| acc + d.diff(&Symbol::Qdd(j)) * Expr::qdd(j));
    let velocity = d.clone() - inertial.clone() - at_rest.clone();
    let mut parts = Vec::new();
    if zero_test(&inertial) != Zero::Yes {
        parts.push(Part::Inertia);
    }
    if zero_test(&velocity) != Zero::Yes {
        parts.push(Part::Velocity);
    }
    if zero_test(&at_rest) != Zero::Yes {
        parts.push(Part::Gravity);
    }
    parts
}

/// Deterministic pseudo-random states within the joints' ranges.
fn sample_states(model: &RobotModel, count: usize) -> Vec<JointState<f64>> {
    let mut dice = Dice::new(0x5eed_1234_abcd_ef01);
    let mut next = move || dice.unit();
    (0..count)
        .map(|_| {
            let mut s = JointState::zeros(model.dof());
            for (k, link) in model.links.iter().enumerate() {
                let (lo, hi) = link.qlim.unwrap_or((-3.0, 3.0));
                s.q[k] = lo + (hi - lo) * next();
                s.qd[k] = 4.0 * next() - 2.0;
                s.qdd[k] = 4.0 * next() - 2.0;
            }
            s
        })
        .collect()
}

/// A homework sheet: a student's intermediate results, by name (`w1 = "[0, 0, qd1]"`).
#[derive(Debug, Clone, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sheet {
    /// The robot, if the sheet names it (the command line may instead).
    pub robot: Option<String>,
    /// The sheet's answers, by key (`w2`, `tau1`).
    pub answers: std::collections::BTreeMap<String, String>,
}

/// Reads a sheet from TOML text.
///
/// # Errors
/// The TOML error, with its place.
pub fn read_sheet(file: &str, text: &str) -> Result<Sheet, SheetError> {
    toml::from_str(text).map_err(|e| {
        let place = match e.span().map(|s| crate::robot::Place::of(file, text, s.start)) {
            Some(p) => format!("{}:{}:{}", p.file, p.line, p.column),
            None => file.to_string(),
        };
        SheetError { place, message: e.message().to_string() }
    })
}

/// A sheet that is not TOML, or not a sheet: where (`file:line:column`), and the TOML
/// crate's message.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{place}: {message}")]
pub struct SheetError {
    /// `file:line:column`, or the file alone.
    pub place: String,
    /// What is wrong.
    pub message: String,
}

/// One entry of a graded sheet: its key, where the recursion computes it, and its verdict
/// (or why it could not be graded).
#[derive(Clone, Debug, Serialize)]
pub struct SheetEntry {
    /// The sheet's key.
    pub key: String,
    /// The step's equation label, e.g. `(13)`, when the key names a step.
    pub equation: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// The verdict, when the entry could be graded.
    pub verdict: Option<Verdict>,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// Why it could not be graded.
    pub error: Option<String>,
    /// For a wrong step: its formula in the notes (what it should be is the verdict's `right`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub formula: Option<String>,
    /// The first wrong step in recursion order: the root cause of the later wrong ones.
    pub root: bool,
}

impl SheetEntry {
    /// Wrong: graded and different.
    fn wrong(&self) -> bool {
        self.verdict.as_ref().is_some_and(|v| v.verdict == Kind::Different)
    }
}

/// A graded sheet: every entry, in the order the recursion computes them.
#[derive(Clone, Debug, Serialize)]
pub struct Graded {
    /// The robot graded against.
    pub robot: String,
    /// Every entry, in recursion order.
    pub entries: Vec<SheetEntry>,
    /// The key of the first wrong step, if any.
    pub first_wrong: Option<String>,
}

impl Graded {
    /// Every entry graded and right.
    pub fn all_right(&self) -> bool {
        self.entries.iter().all(|e| e.verdict.as_ref().is_some_and(Verdict::equal))
    }

    /// Some entry could not be graded (unknown key, syntax error, too large).
    pub fn has_errors(&self) -> bool {
        self.entries.iter().any(|e| e.error.is_some())
    }

    /// How many entries were graded.
    pub fn graded(&self) -> usize {
        self.entries.iter().filter(|e| e.verdict.is_some()).count()
    }

    /// Some entry is undecided and none is wrong.
    pub fn undecided(&self) -> bool {
        self.first_wrong.is_none()
            && self.entries.iter().any(|e| e.verdict.as_ref().is_some_and(|v| v.verdict == Kind::Undecided))
    }

    /// The report for people in `lang`: a mark per entry, then every wrong step explained in
    /// recursion order, the first named as the root (`first_only`: that one alone).
    pub fn text(&self, lang: Lang, first_only: bool) -> String {
        let mut report = String::new();
        let label = |e: &SheetEntry| e.equation.as_deref().map_or_else(String::new, |l| format!("{l} "));
        for e in &self.entries {
            match (&e.verdict, &e.error) {
                (Some(v), _) => {
                    let mark = match v.verdict {
                        Kind::Equal => "✓",
                        Kind::Different => "✗",
                        Kind::Undecided => "?",
                    };
                    let _ = writeln!(report, "{mark} {}{}", label(e), v.target);
                }
                (None, Some(error)) => {
                    let _ = writeln!(report, "! {}", CheckMsg::EntryError { key: &e.key, error }.text(lang));
                }
                (None, None) => {}
            }
        }
        let graded = self.graded();
        let wrong: Vec<&SheetEntry> = self.entries.iter().filter(|e| e.wrong()).collect();
        if wrong.is_empty() {
            let m = if self.all_right() { CheckMsg::AllRight { graded } } else { CheckMsg::NoneWrong { graded } };
            let _ = writeln!(report, "{}", m.text(lang));
        }
        let shown = if first_only { 1 } else { wrong.len() };
        for e in wrong.iter().take(shown) {
            let Some(v) = &e.verdict else { continue };
            let step = format!("{}{}", label(e), v.target);
            let _ = writeln!(report, "\n{}", CheckMsg::WrongStep { step: &step, root: e.root }.text(lang));
            if let Some(formula) = &e.formula {
                let _ = writeln!(report, "  {}", CheckMsg::ComesFrom { formula }.text(lang));
            }
            if let Some(right) = &v.right {
                let _ = writeln!(report, "  {}", CheckMsg::ShouldBe { target: &v.target, right }.text(lang));
            }
            report.extend(v.text(lang).lines().skip(1).map(|l| format!("{l}\n")));
        }
        if wrong.len() > shown {
            let _ = writeln!(report, "\n{}", CheckMsg::MoreWrong { count: wrong.len() - shown }.text(lang));
        }
        report
    }
}

/// Checks every answer of a sheet in the order the recursion computes them, each within its
/// own work budget ([`budget::Limits::COMMAND`]): an unknown key, a syntax error or an answer
/// too large to compare is reported for its entry and the others are still graded.
///
/// # Errors
/// The budget's [`budget::Stop`] when the robot's own recursion is too large to derive.
pub fn grade_sheet(
    model: &RobotModel,
    sheet: &Sheet,
    options: &CheckOptions,
    hide_answer: bool,
) -> Result<Graded, budget::Stop> {
    let lang = options.lang;
    let mut checker = budget::within(budget::Limits::COMMAND, || Checker::new(model, options))?;
    let position = |symbolic: &Trace<Expr>, t: Target| match t {
        Target::Tau(i) => symbolic.position(StepId { phase: Phase::Backward, link: i, quantity: Quantity::Tau }),
        Target::Quantity(q, frame) => symbolic.position_in_frame(q, frame),
    };
    let mut graded: Vec<(usize, SheetEntry)> = Vec::new();
    for (key, answer) in &sheet.answers {
        let mut entry =
            SheetEntry { key: key.clone(), equation: None, verdict: None, error: None, formula: None, root: false };
        let located = target(key).map_err(|e| e.text(lang)).and_then(|t| match position(&checker.right, t) {
            Some(at) => Ok((t, at)),
            None => Err(reference(model, &checker.right, t, lang).err().map(|e| e.0).unwrap_or_default()),
        });
        let at = match located {
            Err(error) => {
                entry.error = Some(error);
                usize::MAX
            }
            Ok((t, at)) => {
                let step = &checker.right.steps[at];
                entry.equation = Some(step.equation.label());
                let formula = crate::worked::formula_of(step).unicode();
                match budget::within(budget::Limits::COMMAND, || checker.check(t, answer, hide_answer)) {
                    Ok(Ok(v)) => {
                        if v.verdict == Kind::Different {
                            entry.formula = Some(formula);
                        }
                        entry.verdict = Some(v);
                    }
                    Ok(Err(e)) => entry.error = Some(e.text(lang)),
                    Err(stop) => {
                        // The mistaken runs may have been cut short by the stop: run them afresh.
                        (checker.mistaken, checker.mistaken_tau) = (None, None);
                        entry.error = Some(CheckMsg::EntryTooLarge { stop: &stop.to_string() }.text(lang));
                    }
                }
                at
            }
        };
        graded.push((at, entry));
    }
    graded.sort_by_key(|e| e.0);
    let mut entries: Vec<SheetEntry> = graded.into_iter().map(|(_, e)| e).collect();
    let root = entries.iter_mut().find(|e| e.wrong());
    let first_wrong = root.map(|e| {
        e.root = true;
        e.key.clone()
    });
    Ok(Graded { robot: model.id.clone(), entries, first_wrong })
}
