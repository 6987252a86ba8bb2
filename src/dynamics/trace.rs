//! What the recursion reports: every quantity it computes, with the phase, the link,
//! the frame it is expressed in and the equation it comes from.
//!
//! A [`Recorder`] receives the steps. `()` records nothing and costs nothing (the
//! closures it is handed are never called); a [`Trace`] keeps everything.

use super::{Equation, JointKind};
use nalgebra::{Matrix3, Vector3};

/// Which part of the procedure of §4.4 a step belongs to; a lesson file names it
/// `init`, `forward` or `backward`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// ω₀, ω̇₀, v̇₀ (with gravity) and the tip load.
    Init,
    /// Iterations i = 1 … n (ω, ω̇, v̇, v̇c; and F, N for Craig).
    Forward,
    /// Iterations i = n … 1 (F, N, f, n, τ).
    Backward,
}

impl Phase {
    /// The name in a lesson file: `init`, `forward`, `backward`.
    pub fn name(self) -> &'static str {
        match self {
            Phase::Init => "init",
            Phase::Forward => "forward",
            Phase::Backward => "backward",
        }
    }
}

/// `initialization`, `forward`, `backward`: the phase in words.
impl std::fmt::Display for Phase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Phase::Init => "initialization",
            Phase::Forward => "forward",
            Phase::Backward => "backward",
        })
    }
}

/// The quantities of the notes, by their names there (in a lesson file, by [`Quantity::name`]).
#[expect(non_camel_case_types, reason = "f and n are the notes' names, beside F and N")]
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord, serde::Deserialize)]
pub enum Quantity {
    /// ω: angular velocity of the link.
    #[serde(rename = "omega")]
    Omega,
    /// ω̇: angular acceleration.
    #[serde(rename = "omega_dot")]
    OmegaDot,
    /// v̇: linear acceleration of the frame origin.
    #[serde(rename = "v_dot")]
    VDot,
    /// v̇c: linear acceleration of the centre of mass.
    #[serde(rename = "v_c_dot")]
    VcDot,
    /// F = m v̇c: the inertial force (Newton).
    F,
    /// N = I ω̇ + ω × I ω: the inertial moment (Euler).
    N,
    /// f: force exerted on a link by its predecessor, at the joint.
    f,
    /// n: moment exerted on a link by its predecessor, at the joint.
    n,
    /// τ: the joint torque (or force, for a prismatic joint).
    #[serde(rename = "tau")]
    Tau,
}

impl Quantity {
    /// Every quantity, in the order the recursion computes them.
    pub const ALL: [Quantity; 9] = [
        Quantity::Omega,
        Quantity::OmegaDot,
        Quantity::VDot,
        Quantity::VcDot,
        Quantity::F,
        Quantity::N,
        Quantity::f,
        Quantity::n,
        Quantity::Tau,
    ];

    /// The notes' name in code: `omega`, `omega_dot`, `v_dot`, `v_c_dot`, `F`, `N`, `f`, `n`, `tau`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Omega => "omega",
            Quantity::OmegaDot => "omega_dot",
            Quantity::VDot => "v_dot",
            Quantity::VcDot => "v_c_dot",
            Quantity::F => "F",
            Quantity::N => "N",
            Quantity::f => "f",
            Quantity::n => "n",
            Quantity::Tau => "tau",
        }
    }

    /// The field name of `trace --format json` (SPEC §2).
    pub fn json_key(self) -> &'static str {
        match self {
            Quantity::Omega => "w",
            Quantity::OmegaDot => "wd",
            Quantity::VDot => "vd",
            Quantity::VcDot => "vcd",
            other => other.name(),
        }
    }

    /// The symbol on the board: ω, ω̇, v̇, v̇c, F, N, f, n, τ.
    pub fn symbol(self) -> &'static str {
        match self {
            Quantity::Omega => "ω",
            Quantity::OmegaDot => "ω̇",
            Quantity::VDot => "v̇",
            Quantity::VcDot => "v̇c",
            Quantity::F => "F",
            Quantity::N => "N",
            Quantity::f => "f",
            Quantity::n => "n",
            Quantity::Tau => "τ",
        }
    }

    /// The SI unit of the value, in Unicode and in LaTeX: ω rad/s, ω̇ rad/s², v̇ and v̇c m/s²,
    /// F and f N, N and n N·m; τ is a moment (N·m) at a revolute joint and a force (N) at a
    /// prismatic one (the notes' 𝓕ᵢ, eq. 23).
    pub fn unit(self, joint: JointKind) -> Unit {
        let (unicode, latex) = match self {
            Quantity::Omega => ("rad/s", r"\mathrm{rad/s}"),
            Quantity::OmegaDot => ("rad/s²", r"\mathrm{rad/s^2}"),
            Quantity::VDot | Quantity::VcDot => ("m/s²", r"\mathrm{m/s^2}"),
            Quantity::F | Quantity::f => ("N", r"\mathrm{N}"),
            Quantity::N | Quantity::n => ("N·m", r"\mathrm{N\,m}"),
            Quantity::Tau => match joint {
                JointKind::Revolute => ("N·m", r"\mathrm{N\,m}"),
                JointKind::Prismatic => ("N", r"\mathrm{N}"),
            },
        };
        Unit { unicode, latex }
    }

    /// `^{frame}ω_{frame}` in Unicode, e.g. `²ω̇₂`, `⁰f₀`.
    pub fn notation(self, frame: usize) -> String {
        let frame = frame.to_string();
        format!("{}{}{}", crate::scripts::raised(&frame), self.symbol(), crate::scripts::lowered(&frame))
    }
}

/// A unit of measure as people read it (`N·m`) and as LaTeX sets it (`\mathrm{N\,m}`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unit {
    /// The unit in Unicode (`rad/s²`).
    pub unicode: &'static str,
    /// The unit in LaTeX (`\mathrm{rad/s^2}`).
    pub latex: &'static str,
}

/// A step's value: a vector in the step's frame, or a scalar (τ).
#[derive(Clone, Debug, PartialEq)]
pub enum Value<T> {
    /// A vector, in the step's frame.
    Vector(Vector3<T>),
    /// A scalar (τ).
    Scalar(T),
}

/// Where a step stands in the recursion: its phase, its iteration's link i (0 for the base
/// values of the initialization, n for the tip load) and its quantity. One id names one step
/// of a trace (the lessons name steps so, and the stepper goes to them).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct StepId {
    /// The phase: initialization, outward or inward iteration.
    pub phase: Phase,
    /// The iteration's link i (0 for the base values, n for the tip load).
    pub link: usize,
    /// What the step computes (ω, ω̇, v̇, …).
    pub quantity: Quantity,
}

/// One computed quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct Step<T> {
    /// Initialization, forward or backward.
    pub phase: Phase,
    /// The iteration's link i (0 for the base values of the initialization).
    pub link: usize,
    /// What the step computes.
    pub quantity: Quantity,
    /// The frame the value is expressed in (its index is also the quantity's subscript).
    pub frame: usize,
    /// The equation it comes from.
    pub equation: Equation,
    /// The value.
    pub value: Value<T>,
}

impl<T> Step<T> {
    /// The step's place: phase, link, quantity.
    pub fn id(&self) -> StepId {
        StepId { phase: self.phase, link: self.link, quantity: self.quantity }
    }

    /// The quantity as on the board: `²ω̇₂`, `⁰f₀`, and `τ₁` (τ has no frame, only its joint).
    pub fn notation(&self) -> String {
        match self.quantity {
            Quantity::Tau => format!("τ{}", crate::scripts::lowered(&self.link.to_string())),
            q => q.notation(self.frame),
        }
    }
}

/// Receives what the recursion computes.
pub trait Recorder<T> {
    /// Link i's transform (^{i-1}R_i, ^{i-1}P_{i,org}); `transform` is only called by recorders that keep it.
    fn geometry(&mut self, i: usize, transform: impl FnOnce() -> (Matrix3<T>, Vector3<T>));
    /// One step; `step` is only called by recorders that keep it.
    fn record(&mut self, step: impl FnOnce() -> Step<T>);
}

impl<T> Recorder<T> for () {
    #[inline(always)]
    fn geometry(&mut self, _: usize, _: impl FnOnce() -> (Matrix3<T>, Vector3<T>)) {}
    #[inline(always)]
    fn record(&mut self, _: impl FnOnce() -> Step<T>) {}
}

/// Everything one run of the recursion computed, in the order of the notes.
#[derive(Clone, Debug, PartialEq)]
pub struct Trace<T> {
    /// Per link i = 1 … n: (^{i-1}R_i, ^{i-1}P_{i,org}).
    pub geometry: Vec<(Matrix3<T>, Vector3<T>)>,
    /// Every step, in the order the recursion computes them.
    pub steps: Vec<Step<T>>,
    /// τ₁ … τₙ.
    pub tau: Vec<T>,
}

impl<T> Trace<T> {
    /// An empty trace with room for an `n`-link arm's steps.
    pub fn with_capacity(n: usize) -> Self {
        Trace { geometry: Vec::with_capacity(n), steps: Vec::with_capacity(5 + 10 * n), tau: Vec::new() }
    }

    /// The step that computed `quantity` in iteration `link` (forward or backward; not the
    /// initialization's values), if any.
    pub fn get(&self, quantity: Quantity, link: usize) -> Option<&Step<T>> {
        self.steps.iter().find(|s| s.quantity == quantity && s.link == link && s.phase != Phase::Init)
    }

    /// The index of the step `id` names. The initialization's steps are also found by their
    /// quantity alone (their link is 0 for the base values, n for the tip load).
    pub fn position(&self, id: StepId) -> Option<usize> {
        let exact = self.steps.iter().position(|s| s.id() == id);
        exact.or_else(|| {
            (id.phase == Phase::Init)
                .then(|| self.steps.iter().position(|s| s.phase == id.phase && s.quantity == id.quantity))?
        })
    }

    /// The index of the first step of `quantity` expressed in frame `frame` (`²ω₂`; Craig's
    /// tip load is in frame n + 1).
    pub fn position_in_frame(&self, quantity: Quantity, frame: usize) -> Option<usize> {
        self.steps.iter().position(|s| s.quantity == quantity && s.frame == frame)
    }

    /// The last step of `quantity` at or before index `at` (the latest f while the backward
    /// iterations run).
    pub fn latest(&self, quantity: Quantity, at: usize) -> Option<&Step<T>> {
        self.steps.get(..=at)?.iter().rev().find(|s| s.quantity == quantity)
    }
}

impl<T: Clone> Recorder<T> for Trace<T> {
    fn geometry(&mut self, _: usize, transform: impl FnOnce() -> (Matrix3<T>, Vector3<T>)) {
        self.geometry.push(transform());
    }

    fn record(&mut self, step: impl FnOnce() -> Step<T>) {
        self.steps.push(step());
    }
}
