//! The classic mistakes of the Newton–Euler recursion, as a switch of the one recursion.
//!
//! Each [`Mistake`] is a slip that students copy from the notes or make on their own
//! (the errata lesson, `nelab lesson errata`, explains the first four). The recursion
//! is monomorphised per mistake (a `const` parameter), so the right path,
//! [`Mistake::None`], compiles to exactly the plain recursion and costs nothing.

/// A slip in the Newton–Euler recursion; [`Mistake::None`] is the right recursion.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Mistake {
    /// The right recursion.
    #[default]
    None = 0,
    /// Every revolute joint turns about the base axis ⁰Ẑ₀ (ⁱ⁻ⁱẐᵢ₋ᵢ read literally) in (11), (12).
    BaseAxis = 1,
    /// The line before (13): ⁱ⁻¹ω̇ᵢ × ⁱRᵢ₋₁ ⁱ⁻¹Pᵢ, a lever arm in {i} crossed with vectors in {i−1}.
    MixedFrames = 2,
    /// Euler's equation (19) with ⁰ωᵢ × ᶜⁱI ⁱωᵢ (the last line of §1.1 as printed).
    OmegaZeroInEuler = 3,
    /// The tip load with the wrong sign: the force acting on the gripper for ⁿfₙ, ⁿnₙ.
    TipSign = 4,
    /// A prismatic joint's v̇ (16) without its Coriolis term 2 ω × ḋ Ẑ.
    NoPrismaticCoriolis = 5,
    /// v̇₀ = +g instead of −g.
    GravitySign = 6,
    /// v̇₀ = 0: gravity forgotten.
    NoGravity = 7,
    /// The centre of mass measured from the other end of the link: standard DH from the joint
    /// (the origin of {i−1}) instead of the origin of {i}; modified DH from the next joint.
    ComFrame = 8,
    /// The inertia about the joint axis's origin (parallel axes) in place of ᶜⁱIᵢ about the centre of mass.
    InertiaAboutJoint = 9,
    /// (12) without its last term ⁱ⁻¹ωᵢ₋₁ × θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁ (Craig's ⁱ⁺¹Rᵢ ⁱωᵢ × θ̇ᵢ₊₁ ⁱ⁺¹Ẑᵢ₊₁ likewise).
    NoOmegaCrossAxis = 10,
}

impl Mistake {
    /// Every mistake, the right recursion excluded.
    pub const ALL: [Mistake; 10] = [
        Mistake::BaseAxis,
        Mistake::MixedFrames,
        Mistake::OmegaZeroInEuler,
        Mistake::TipSign,
        Mistake::NoPrismaticCoriolis,
        Mistake::GravitySign,
        Mistake::NoGravity,
        Mistake::ComFrame,
        Mistake::InertiaAboutJoint,
        Mistake::NoOmegaCrossAxis,
    ];

    /// A short stable name (`base-axis`), for JSON and command lines.
    pub fn id(self) -> &'static str {
        match self {
            Mistake::None => "none",
            Mistake::BaseAxis => "base-axis",
            Mistake::MixedFrames => "mixed-frames",
            Mistake::OmegaZeroInEuler => "omega0-in-euler",
            Mistake::TipSign => "tip-sign",
            Mistake::NoPrismaticCoriolis => "no-prismatic-coriolis",
            Mistake::GravitySign => "gravity-sign",
            Mistake::NoGravity => "no-gravity",
            Mistake::ComFrame => "com-frame",
            Mistake::InertiaAboutJoint => "inertia-about-joint",
            Mistake::NoOmegaCrossAxis => "no-omega-cross-axis",
        }
    }

    /// The section of the errata lesson (`nelab lesson errata`) that explains it, if any.
    pub fn erratum(self) -> Option<u8> {
        match self {
            Mistake::BaseAxis => Some(1),
            Mistake::OmegaZeroInEuler => Some(2),
            Mistake::TipSign => Some(4),
            Mistake::MixedFrames => Some(5),
            _ => None,
        }
    }

    /// Whether the const parameter `code` of the recursion is this mistake.
    #[inline]
    pub(crate) const fn is(self, code: u8) -> bool {
        self as u8 == code
    }
}
