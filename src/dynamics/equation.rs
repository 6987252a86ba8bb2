//! The equations a trace step comes from: their numbers in the notes (or names in Craig).
//! Their formulas are trees (`crate::worked`), rendered to LaTeX and Unicode there.

/// Where a step's formula comes from.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Equation {
    /// The initialization of §4.4: ω_0, ω̇_0, v̇_0 (with gravity) and the tip load.
    Init(Init),
    /// One of the numbered equations of the notes (11–23, standard DH).
    Notes(Notes),
    /// A step of Craig's iterative Newton–Euler algorithm (modified DH).
    Craig(Craig),
}

/// The initial values.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Init {
    /// ⁰ω₀ = 0: the base does not rotate.
    Omega,
    /// ⁰ω̇₀ = 0.
    OmegaDot,
    /// ⁰v̇₀ = −g: gravity, as an upward acceleration of the base.
    VDot,
    /// Notes: ^n f_n (the notes write f_{n+1}); Craig: ^{n+1}f_{n+1}.
    TipForce,
    /// The tip moment: notes ⁿnₙ, Craig ⁿ⁺¹nₙ₊₁, as for `TipForce`.
    TipMoment,
}

/// The numbered equations of the notes (§4.4, standard DH), by what they compute.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Notes {
    /// (11) ω, revolute joint.
    OmegaRevolute,
    /// (12) ω̇, revolute joint.
    OmegaDotRevolute,
    /// (13) v̇, revolute joint.
    VDotRevolute,
    /// (14) ω, prismatic joint.
    OmegaPrismatic,
    /// (15) ω̇, prismatic joint.
    OmegaDotPrismatic,
    /// (16) v̇, prismatic joint.
    VDotPrismatic,
    /// (17) v̇c.
    VcDot,
    /// (18) F = m v̇c.
    Force,
    /// (19) N = I ω̇ + ω × I ω.
    Moment,
    /// (20) f, inward.
    ForceBalance,
    /// (21) n, inward.
    MomentBalance,
    /// (22) τ = nᵀẐ.
    TauRevolute,
    /// (23) τ = fᵀẐ.
    TauPrismatic,
}

impl Notes {
    /// The equation's number in the notes: 11–23.
    pub fn number(self) -> u8 {
        match self {
            Notes::OmegaRevolute => 11,
            Notes::OmegaDotRevolute => 12,
            Notes::VDotRevolute => 13,
            Notes::OmegaPrismatic => 14,
            Notes::OmegaDotPrismatic => 15,
            Notes::VDotPrismatic => 16,
            Notes::VcDot => 17,
            Notes::Force => 18,
            Notes::Moment => 19,
            Notes::ForceBalance => 20,
            Notes::MomentBalance => 21,
            Notes::TauRevolute => 22,
            Notes::TauPrismatic => 23,
        }
    }
}

/// Craig's steps, named as in his summary of the algorithm (§6.5).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Craig {
    /// Outward ω, revolute joint.
    OmegaRevolute,
    /// Outward ω, prismatic joint.
    OmegaPrismatic,
    /// Outward ω̇, revolute joint.
    OmegaDotRevolute,
    /// Outward ω̇, prismatic joint.
    OmegaDotPrismatic,
    /// Outward v̇, revolute joint.
    VDotRevolute,
    /// Outward v̇, prismatic joint.
    VDotPrismatic,
    /// Outward v̇c, the acceleration of the centre of mass.
    VcDot,
    /// Outward F = m v̇c.
    Force,
    /// Outward N = ᶜI ω̇ + ω × ᶜI ω (Euler).
    Moment,
    /// Inward f: the force balance of link i.
    ForceBalance,
    /// Inward n: the moment balance of link i.
    MomentBalance,
    /// τ = nᵀẐ, revolute joint.
    TauRevolute,
    /// τ = fᵀẐ, prismatic joint.
    TauPrismatic,
}

impl Equation {
    /// A short citation: `(11)` for the notes, `Craig: outward ω̇ (revolute)` for Craig.
    pub fn label(self) -> String {
        match self {
            Equation::Init(_) => "§4.4".into(),
            Equation::Notes(e) => format!("({})", e.number()),
            Equation::Craig(c) => format!("Craig: {}", c.name()),
        }
    }
}

impl Craig {
    /// The step's name in Craig's summary (`outward ω̇ (revolute)`).
    pub fn name(self) -> &'static str {
        match self {
            Craig::OmegaRevolute => "outward ω (revolute)",
            Craig::OmegaPrismatic => "outward ω (prismatic)",
            Craig::OmegaDotRevolute => "outward ω̇ (revolute)",
            Craig::OmegaDotPrismatic => "outward ω̇ (prismatic)",
            Craig::VDotRevolute => "outward v̇ (revolute)",
            Craig::VDotPrismatic => "outward v̇ (prismatic)",
            Craig::VcDot => "outward v̇c",
            Craig::Force => "outward F = m v̇c",
            Craig::Moment => "outward N (Euler)",
            Craig::ForceBalance => "inward f",
            Craig::MomentBalance => "inward n",
            Craig::TauRevolute => "τ = nᵀẐ",
            Craig::TauPrismatic => "τ = fᵀẐ",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_cite_the_notes_and_craig() {
        assert_eq!(Equation::Notes(Notes::OmegaRevolute).label(), "(11)");
        assert_eq!(Equation::Notes(Notes::TauPrismatic).label(), "(23)");
        assert_eq!(Equation::Init(Init::VDot).label(), "§4.4");
        assert_eq!(Equation::Craig(Craig::OmegaDotRevolute).label(), "Craig: outward ω̇ (revolute)");
    }
}
