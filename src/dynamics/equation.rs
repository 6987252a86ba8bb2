//! The equations a trace step comes from: their numbers in the notes (or names in Craig).
//! Their formulas are trees (`crate::worked`), rendered to LaTeX and Unicode there.

/// Where a step's formula comes from.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Equation {
    /// The initialization of §4.4: ω_0, ω̇_0, v̇_0 (with gravity) and the tip load.
    Init(Init),
    /// One of the numbered equations of the notes (11–23, standard DH).
    Notes(Law),
    /// A step of Craig's iterative Newton–Euler algorithm (modified DH).
    Craig(Law),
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

/// What a step of the recursion computes, in either form: the notes number these laws
/// (§4.4, eqs 11–23, standard DH), Craig names them (§6.5, modified DH).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Law {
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

impl Law {
    /// The equation's number in the notes: 11–23.
    pub fn number(self) -> u8 {
        match self {
            Law::OmegaRevolute => 11,
            Law::OmegaDotRevolute => 12,
            Law::VDotRevolute => 13,
            Law::OmegaPrismatic => 14,
            Law::OmegaDotPrismatic => 15,
            Law::VDotPrismatic => 16,
            Law::VcDot => 17,
            Law::Force => 18,
            Law::Moment => 19,
            Law::ForceBalance => 20,
            Law::MomentBalance => 21,
            Law::TauRevolute => 22,
            Law::TauPrismatic => 23,
        }
    }

    /// The step's name in Craig's summary (`outward ω̇ (revolute)`).
    pub fn craig_name(self) -> &'static str {
        match self {
            Law::OmegaRevolute => "outward ω (revolute)",
            Law::OmegaPrismatic => "outward ω (prismatic)",
            Law::OmegaDotRevolute => "outward ω̇ (revolute)",
            Law::OmegaDotPrismatic => "outward ω̇ (prismatic)",
            Law::VDotRevolute => "outward v̇ (revolute)",
            Law::VDotPrismatic => "outward v̇ (prismatic)",
            Law::VcDot => "outward v̇c",
            Law::Force => "outward F = m v̇c",
            Law::Moment => "outward N (Euler)",
            Law::ForceBalance => "inward f",
            Law::MomentBalance => "inward n",
            Law::TauRevolute => "τ = nᵀẐ",
            Law::TauPrismatic => "τ = fᵀẐ",
        }
    }
}

impl Equation {
    /// A short citation: `(11)` for the notes, `Craig: outward ω̇ (revolute)` for Craig.
    pub fn label(self) -> String {
        match self {
            Equation::Init(_) => "§4.4".into(),
            Equation::Notes(e) => format!("({})", e.number()),
            Equation::Craig(c) => format!("Craig: {}", c.craig_name()),
        }
    }

    /// The law the step applies (none for the initial values).
    pub fn law(self) -> Option<Law> {
        match self {
            Equation::Init(_) => None,
            Equation::Notes(law) | Equation::Craig(law) => Some(law),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_cite_the_notes_and_craig() {
        assert_eq!(Equation::Notes(Law::OmegaRevolute).label(), "(11)");
        assert_eq!(Equation::Notes(Law::TauPrismatic).label(), "(23)");
        assert_eq!(Equation::Init(Init::VDot).label(), "§4.4");
        assert_eq!(Equation::Craig(Law::OmegaDotRevolute).label(), "Craig: outward ω̇ (revolute)");
    }
}
