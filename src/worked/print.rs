//! A formula tree as LaTeX (math mode, no delimiters) or as Unicode, as on the board:
//! `²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)`. Each leaf is written by a callback: its name for the
//! formula, its value for the formula with the values put in.

use super::tree::{Operand, Point, Rate, Tree};
use crate::dynamics::Quantity;

/// How a tree is spelt: LaTeX or Unicode, and what stands between two factors that sit side
/// by side (`\,` or a space in a formula, `·` between values). A factor in brackets follows
/// with nothing between.
#[derive(Clone, Copy, Debug)]
pub struct Spelling {
    /// LaTeX (else Unicode).
    pub latex: bool,
    /// What stands between two factors side by side.
    pub juxtapose: &'static str,
    /// Vectors put in as columns (a document's displays), else as rows `[x, y, z]ᵀ` (Markdown's
    /// one-line math, where `\\` would be read as an escape).
    pub columns: bool,
}

impl Spelling {
    /// LaTeX as in the notes: `{}^{2}R_{1}\,{}^{1}P_{2}`.
    pub const LATEX: Spelling = Spelling { latex: true, juxtapose: r"\,", columns: true };
    /// LaTeX for Markdown's `$…$`: no `\,` (a Markdown escape where math is not protected).
    pub const MARKDOWN: Spelling = Spelling { latex: true, juxtapose: " ", columns: false };
    /// Unicode formulas: `²R₁ ¹P₂`.
    pub const UNICODE: Spelling = Spelling { latex: false, juxtapose: " ", columns: false };
    /// Unicode with values: `²R₁·[0.5, 0, 0]`.
    pub const UNICODE_VALUES: Spelling = Spelling { latex: false, juxtapose: "·", columns: false };
}

/// `term`, its leaves written by `leaf`.
pub fn print(term: &Tree, spelling: Spelling, leaf: &mut dyn FnMut(&Operand) -> String) -> String {
    let mut out = String::new();
    write(term, spelling, leaf, &mut out);
    out
}

fn write(term: &Tree, s: Spelling, leaf: &mut dyn FnMut(&Operand) -> String, out: &mut String) {
    let (times, open_paren, close_paren, open_bracket, close_bracket, transpose) = if s.latex {
        (r" \times ", r"\left(", r"\right)", r"\left[", r"\right]", "^{T}")
    } else {
        (" × ", "(", ")", "[", "]", "ᵀ")
    };
    match term {
        Tree::Leaf(op) => out.push_str(&leaf(op)),
        Tree::Zero => out.push('0'),
        Tree::Number(k) => out.push_str(&k.to_string()),
        Tree::Sum(terms) => {
            for (k, (minus, t)) in terms.iter().enumerate() {
                out.push_str(match (k, minus) {
                    (0, false) => "",
                    (0, true) => "-",
                    (_, false) => " + ",
                    (_, true) => " - ",
                });
                write(t, s, leaf, out);
            }
        }
        Tree::Product(factors) => {
            for (k, t) in factors.iter().enumerate() {
                if k > 0 && !matches!(t, Tree::Paren(_) | Tree::Bracket(_)) {
                    out.push_str(s.juxtapose);
                }
                write(t, s, leaf, out);
            }
        }
        Tree::Cross(a, b) => {
            write(a, s, leaf, out);
            out.push_str(times);
            write(b, s, leaf, out);
        }
        Tree::Transpose(t) => {
            // A value already written as a transposed row (`[x, y, z]ᵀ`, a column) transposed
            // again is the row itself: `[x, y, z]`, not `[x, y, z]ᵀᵀ`.
            let start = out.len();
            write(t, s, leaf, out);
            if out[start..].ends_with(transpose) {
                out.truncate(out.len() - transpose.len());
            } else {
                out.push_str(transpose);
            }
        }
        Tree::Paren(t) => {
            out.push_str(open_paren);
            write(t, s, leaf, out);
            out.push_str(close_paren);
        }
        Tree::Bracket(t) => {
            out.push_str(open_bracket);
            write(t, s, leaf, out);
            out.push_str(close_bracket);
        }
    }
}

/// An operand's name in LaTeX: `{}^{2}\dot{v}_{c2}`, `{}^{1}R_{2}`, `\dot{\theta}_{2}`.
pub fn latex_name(op: &Operand) -> String {
    let framed = |a: usize, symbol: &str, sub: String| format!("{{}}^{{{a}}}{symbol}_{{{sub}}}");
    match *op {
        Operand::Vector { quantity, frame } => {
            let (symbol, sub) = match quantity {
                Quantity::Omega => (r"\omega", frame.to_string()),
                Quantity::OmegaDot => (r"\dot{\omega}", frame.to_string()),
                Quantity::VDot => (r"\dot{v}", frame.to_string()),
                Quantity::VcDot => (r"\dot{v}", format!("c{frame}")),
                Quantity::Tau => (r"\tau", frame.to_string()),
                q => (q.name(), frame.to_string()),
            };
            framed(frame, symbol, sub)
        }
        Operand::Tau(i) => format!(r"\tau_{{{i}}}"),
        Operand::Rotation { frame, of } => framed(frame, "R", of.to_string()),
        Operand::Position { frame, of } => framed(frame, "P", point(of)),
        Operand::Inertia(i) => format!(r"{{}}^{{c{i}}}I_{{{i}}}"),
        Operand::Mass(i) => format!("m_{{{i}}}"),
        Operand::JointRate { rate, joint, prismatic } => {
            let accent = if rate == Rate::Velocity { "dot" } else { "ddot" };
            let letter = if prismatic { "d" } else { r"\theta" };
            format!(r"\{accent}{{{letter}}}_{{{joint}}}")
        }
        Operand::Axis(a) => framed(a, r"\hat{Z}", a.to_string()),
        Operand::Gravity => r"{}^{0}g".into(),
        Operand::TipForce => "f_{tip}".into(),
        Operand::TipMoment => "n_{tip}".into(),
    }
}

fn point(p: Point) -> String {
    match p {
        Point::Origin(b) => b.to_string(),
        Point::Com(i) => format!("c{i}"),
        Point::Tip => "tip".into(),
    }
}

/// An operand's name in Unicode: `²v̇c₂`, `¹R₂`, `θ̇₂`, `ᶜ²I₂`, `fₜᵢₚ`.
pub fn unicode_name(op: &Operand) -> String {
    let (sup, sub) = (crate::scripts::raised, crate::scripts::lowered);
    let framed = |a: usize, symbol: &str, b: &str| format!("{}{symbol}{}", sup(&a.to_string()), sub(b));
    match *op {
        Operand::Vector { quantity, frame } => {
            let b = if quantity == Quantity::VcDot { format!("c{frame}") } else { frame.to_string() };
            let symbol = if quantity == Quantity::VcDot { "v\u{307}" } else { quantity.symbol() };
            framed(frame, symbol, &b)
        }
        Operand::Tau(i) => format!("τ{}", sub(&i.to_string())),
        Operand::Rotation { frame, of } => framed(frame, "R", &of.to_string()),
        Operand::Position { frame, of } => framed(frame, "P", &point(of)),
        Operand::Inertia(i) => format!("{}I{}", sup(&format!("c{i}")), sub(&i.to_string())),
        Operand::Mass(i) => format!("m{}", sub(&i.to_string())),
        Operand::JointRate { rate, joint, prismatic } => {
            let accent = if rate == Rate::Velocity { '\u{307}' } else { '\u{308}' };
            format!("{}{accent}{}", if prismatic { 'd' } else { 'θ' }, sub(&joint.to_string()))
        }
        Operand::Axis(a) => framed(a, "Ẑ", &a.to_string()),
        Operand::Gravity => "⁰g".into(),
        Operand::TipForce => format!("f{}", sub("tip")),
        Operand::TipMoment => format!("n{}", sub("tip")),
    }
}
