//! Each equation of the notes and of Craig's form as a small tree: sums, products
//! (juxtaposition), cross products, transposes and brackets over typed operands.

use crate::dynamics::{Equation, Init, Law, Quantity};

/// A point whose position a formula uses.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Point {
    /// The origin of frame {b}.
    Origin(usize),
    /// The centre of mass of link i.
    Com(usize),
    /// The tool tip, where the load is applied.
    Tip,
}

/// The order of a joint rate: q̇ or q̈.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Rate {
    /// q̇.
    Velocity,
    /// q̈.
    Acceleration,
}

/// A leaf of a formula: something with a value in the trace, the model or the state.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Operand {
    /// ^a q_a: a quantity of the recursion expressed in (and indexed by) frame a.
    Vector {
        /// q: ω, ω̇, v̇, v̇c, F, N, f or n.
        quantity: Quantity,
        /// a.
        frame: usize,
    },
    /// τᵢ.
    Tau(usize),
    /// ^a R_b, b = a ± 1.
    Rotation {
        /// a.
        frame: usize,
        /// b.
        of: usize,
    },
    /// ^a P_b: where a point is, seen from {a}.
    Position {
        /// a.
        frame: usize,
        /// The point.
        of: Point,
    },
    /// ^{ci}Iᵢ: the inertia of link i about its centre of mass.
    Inertia(usize),
    /// mᵢ.
    Mass(usize),
    /// θ̇ᵢ, θ̈ᵢ (revolute) or ḋᵢ, d̈ᵢ (prismatic).
    JointRate {
        /// q̇ or q̈.
        rate: Rate,
        /// i.
        joint: usize,
        /// Joint i is prismatic (ḋᵢ, d̈ᵢ), else revolute (θ̇ᵢ, θ̈ᵢ).
        prismatic: bool,
    },
    /// ^aẐ_a: the unit z axis of frame a, [0, 0, 1].
    Axis(usize),
    /// ⁰g.
    Gravity,
    /// f_tip: the force the tip exerts on the environment.
    TipForce,
    /// n_tip.
    TipMoment,
}

/// A formula's term.
#[derive(Clone, PartialEq, Debug)]
pub enum Tree {
    /// An operand.
    Leaf(Operand),
    /// 0 (a zero vector, e.g. ⁰ω₀).
    Zero,
    /// An integer factor.
    Number(i32),
    /// Terms with their signs (`true`: subtracted); a first negative term reads `-x`.
    Sum(Vec<(bool, Tree)>),
    /// Factors side by side: `ⁱRᵢ₋₁ ⁱ⁻¹ωᵢ₋₁`.
    Product(Vec<Tree>),
    /// a × b.
    Cross(Box<Tree>, Box<Tree>),
    /// xᵀ.
    Transpose(Box<Tree>),
    /// `( … )`.
    Paren(Box<Tree>),
    /// `[ … ]`.
    Bracket(Box<Tree>),
}

/// `lhs = rhs`.
#[derive(Clone, PartialEq, Debug)]
pub struct Formula {
    /// The left-hand side: the step's quantity.
    pub lhs: Tree,
    /// The right-hand side.
    pub rhs: Tree,
}

impl Tree {
    /// The leaves in order of appearance, each once.
    pub fn operands(&self) -> Vec<Operand> {
        let mut out = Vec::new();
        self.visit(&mut |op| {
            if !out.contains(&op) {
                out.push(op);
            }
        });
        out
    }

    fn visit(&self, f: &mut impl FnMut(Operand)) {
        match self {
            Tree::Leaf(op) => f(*op),
            Tree::Zero | Tree::Number(_) => {}
            Tree::Sum(terms) => terms.iter().for_each(|(_, t)| t.visit(f)),
            Tree::Product(factors) => factors.iter().for_each(|t| t.visit(f)),
            Tree::Cross(a, b) => {
                a.visit(f);
                b.visit(f);
            }
            Tree::Transpose(t) | Tree::Paren(t) | Tree::Bracket(t) => t.visit(f),
        }
    }
}

fn leaf(op: Operand) -> Tree {
    Tree::Leaf(op)
}

fn v(quantity: Quantity, frame: usize) -> Tree {
    leaf(Operand::Vector { quantity, frame })
}

fn r(frame: usize, of: usize) -> Tree {
    leaf(Operand::Rotation { frame, of })
}

fn p(frame: usize, of: Point) -> Tree {
    leaf(Operand::Position { frame, of })
}

fn z(frame: usize) -> Tree {
    leaf(Operand::Axis(frame))
}

fn rate(rate: Rate, joint: usize, prismatic: bool) -> Tree {
    leaf(Operand::JointRate { rate, joint, prismatic })
}

fn prod(factors: impl Into<Vec<Tree>>) -> Tree {
    Tree::Product(factors.into())
}

fn cross(a: Tree, b: Tree) -> Tree {
    Tree::Cross(Box::new(a), Box::new(b))
}

fn paren(t: Tree) -> Tree {
    Tree::Paren(Box::new(t))
}

fn sum(terms: impl IntoIterator<Item = Tree>) -> Tree {
    Tree::Sum(terms.into_iter().map(|t| (false, t)).collect())
}

/// ω̇ × p + ω × (ω × p): the acceleration of a point at p of a rotating frame.
fn rotating(omega: &Tree, omega_dot: &Tree, at: &Tree) -> [Tree; 2] {
    [cross(omega_dot.clone(), at.clone()), cross(omega.clone(), paren(cross(omega.clone(), at.clone())))]
}

/// The formula of `equation` for iteration `link`; `frame` is the frame of the step's value
/// (for the tip load: {n} in the notes, {n+1} in Craig's form).
pub fn formula(equation: Equation, link: usize, frame: usize) -> Formula {
    use Quantity::{Omega, OmegaDot, VDot, f, n};
    let (lhs, rhs) = match equation {
        Equation::Init(init) => {
            let (q, rhs) = match init {
                Init::Omega => (Omega, Tree::Zero),
                Init::OmegaDot => (OmegaDot, Tree::Zero),
                Init::VDot => (VDot, Tree::Sum(vec![(true, leaf(Operand::Gravity))])),
                Init::TipForce => (f, leaf(Operand::TipForce)),
                Init::TipMoment => (
                    n,
                    if frame > link {
                        // Craig: the tip position enters the moment balance of link n.
                        leaf(Operand::TipMoment)
                    } else {
                        sum([leaf(Operand::TipMoment), cross(p(frame, Point::Tip), leaf(Operand::TipForce))])
                    },
                ),
            };
            (v(q, frame), rhs)
        }
        Equation::Notes(eq) => standard_dh(eq, link),
        Equation::Craig(eq) => modified_dh(eq, link),
    };
    Formula { lhs, rhs }
}

/// The notes' eqs 11–23 for iteration i (standard DH).
fn standard_dh(eq: Law, i: usize) -> (Tree, Tree) {
    use Quantity::{F, N, Omega, OmegaDot, VDot, VcDot, f, n};
    let prev = i.saturating_sub(1);
    let down = || r(i, prev);
    let lever = || prod([down(), p(prev, Point::Origin(i))]);
    let com = || p(i, Point::Com(i));
    let (w, wd) = (v(Omega, i), v(OmegaDot, i));
    let v13 = || {
        let [a, b] = rotating(&w, &wd, &lever());
        vec![prod([down(), v(VDot, prev)]), a, b]
    };
    match eq {
        Law::OmegaRevolute => {
            (v(Omega, i), prod([down(), paren(sum([v(Omega, prev), prod([rate(Rate::Velocity, i, false), z(prev)])]))]))
        }
        Law::OmegaDotRevolute => (
            v(OmegaDot, i),
            prod([
                down(),
                paren(sum([
                    v(OmegaDot, prev),
                    prod([rate(Rate::Acceleration, i, false), z(prev)]),
                    cross(v(Omega, prev), prod([rate(Rate::Velocity, i, false), z(prev)])),
                ])),
            ]),
        ),
        Law::VDotRevolute => (v(VDot, i), sum(v13())),
        Law::OmegaPrismatic => (v(Omega, i), prod([down(), v(Omega, prev)])),
        Law::OmegaDotPrismatic => (v(OmegaDot, i), prod([down(), v(OmegaDot, prev)])),
        Law::VDotPrismatic => {
            let mut terms = v13();
            terms.push(cross(
                prod([Tree::Number(2), w.clone()]),
                prod([down(), rate(Rate::Velocity, i, true), z(prev)]),
            ));
            terms.push(prod([down(), rate(Rate::Acceleration, i, true), z(prev)]));
            (v(VDot, i), sum(terms))
        }
        Law::VcDot => {
            let [a, b] = rotating(&w, &wd, &com());
            (v(VcDot, i), sum([v(VDot, i), a, b]))
        }
        Law::Force => (v(F, i), prod([leaf(Operand::Mass(i)), v(VcDot, i)])),
        Law::Moment => euler(i),
        Law::ForceBalance => (v(f, prev), prod([r(prev, i), paren(sum([v(F, i), v(f, i)]))])),
        Law::MomentBalance => {
            let levers = Tree::Sum(vec![(false, com()), (true, p(i, Point::Origin(prev)))]);
            let inner = Tree::Sum(vec![
                (false, v(N, i)),
                (false, v(n, i)),
                (false, cross(paren(levers), prod([down(), v(f, prev)]))),
                (true, cross(com(), v(f, i))),
            ]);
            (v(n, prev), prod([r(prev, i), Tree::Bracket(Box::new(inner))]))
        }
        Law::TauRevolute => torque(i, n, prev),
        Law::TauPrismatic => torque(i, f, prev),
    }
}

/// (19) and Craig's N: N = ^{ci}I ω̇ + ω × ^{ci}I ω.
fn euler(i: usize) -> (Tree, Tree) {
    let inertia = || leaf(Operand::Inertia(i));
    let (w, wd) = (v(Quantity::Omega, i), v(Quantity::OmegaDot, i));
    (v(Quantity::N, i), sum([prod([inertia(), wd]), cross(w.clone(), prod([inertia(), w]))]))
}

/// τᵢ = ^a qᵀ ^aẐ_a.
fn torque(i: usize, q: Quantity, a: usize) -> (Tree, Tree) {
    (leaf(Operand::Tau(i)), prod([Tree::Transpose(Box::new(v(q, a))), z(a)]))
}

/// Craig's iterative algorithm (§6.5, modified DH) for iteration i.
fn modified_dh(eq: Law, i: usize) -> (Tree, Tree) {
    use Quantity::{F, N, Omega, OmegaDot, VDot, VcDot, f, n};
    let prev = i.saturating_sub(1);
    let down = || r(i, prev);
    let up = || r(i, i + 1);
    let com = || p(i, Point::Com(i));
    let (w, wd) = (v(Omega, i), v(OmegaDot, i));
    let outward_v = || {
        let [a, b] = rotating(&v(Omega, prev), &v(OmegaDot, prev), &p(prev, Point::Origin(i)));
        prod([down(), paren(sum([a, b, v(VDot, prev)]))])
    };
    match eq {
        Law::OmegaRevolute => {
            (v(Omega, i), sum([prod([down(), v(Omega, prev)]), prod([rate(Rate::Velocity, i, false), z(i)])]))
        }
        Law::OmegaPrismatic => (v(Omega, i), prod([down(), v(Omega, prev)])),
        Law::OmegaDotRevolute => (
            v(OmegaDot, i),
            sum([
                prod([down(), v(OmegaDot, prev)]),
                cross(prod([down(), v(Omega, prev)]), prod([rate(Rate::Velocity, i, false), z(i)])),
                prod([rate(Rate::Acceleration, i, false), z(i)]),
            ]),
        ),
        Law::OmegaDotPrismatic => (v(OmegaDot, i), prod([down(), v(OmegaDot, prev)])),
        Law::VDotRevolute => (v(VDot, i), outward_v()),
        Law::VDotPrismatic => (
            v(VDot, i),
            sum([
                outward_v(),
                cross(prod([Tree::Number(2), w.clone()]), prod([rate(Rate::Velocity, i, true), z(i)])),
                prod([rate(Rate::Acceleration, i, true), z(i)]),
            ]),
        ),
        Law::VcDot => {
            let [a, b] = rotating(&w, &wd, &com());
            (v(VcDot, i), sum([a, b, v(VDot, i)]))
        }
        Law::Force => (v(F, i), prod([leaf(Operand::Mass(i)), v(VcDot, i)])),
        Law::Moment => euler(i),
        Law::ForceBalance => (v(f, i), sum([prod([up(), v(f, i + 1)]), v(F, i)])),
        Law::MomentBalance => (
            v(n, i),
            sum([
                v(N, i),
                prod([up(), v(n, i + 1)]),
                cross(com(), v(F, i)),
                cross(p(i, Point::Origin(i + 1)), prod([up(), v(f, i + 1)])),
            ]),
        ),
        Law::TauRevolute => torque(i, n, i),
        Law::TauPrismatic => torque(i, f, i),
    }
}
