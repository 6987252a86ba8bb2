//! The robot model the recursion reads: DH parameters, inertial data, gravity, tip load.

use super::Scalar;
use nalgebra::{Matrix3, Vector3};

/// How joint i moves.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum JointKind {
    /// About z: q_i is the angle θ_i.
    Revolute,
    /// Along z: q_i is the offset d_i.
    Prismatic,
}

/// `revolute` or `prismatic`, as in a robot file.
impl std::fmt::Display for JointKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        })
    }
}

impl JointKind {
    /// `R` or `P`, as in a joint string like `RRP`.
    pub fn letter(self) -> char {
        match self {
            JointKind::Revolute => 'R',
            JointKind::Prismatic => 'P',
        }
    }
}

/// Which Denavit–Hartenberg convention places the frames.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Convention {
    /// ^{i-1}T_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i); frame {i} at the distal end of link i (the notes).
    Standard,
    /// ^{i-1}T_i = Rx(α_{i-1}) Tx(a_{i-1}) Rz(θ_i) Tz(d_i); frame {i} at joint i (Craig).
    Modified,
}

/// `standard` or `modified`, as in a robot file.
impl std::fmt::Display for Convention {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Convention::Standard => "standard",
            Convention::Modified => "modified",
        })
    }
}

/// One link: its joint, DH constants and inertial data.
///
/// For a revolute joint θ = `theta` + q_i, for a prismatic one d = `d` + q_i.
/// `a` and `alpha` are a_i, α_i (standard) or a_{i-1}, α_{i-1} (modified).
#[derive(Clone, Debug, PartialEq)]
pub struct Link<T> {
    joint: JointKind,
    theta: T,
    d: T,
    a: T,
    alpha: T,
    mass: T,
    p_c: Vector3<T>,
    inertia: Matrix3<T>,
    /// (sin α, cos α), and (sin θ, cos θ) of a prismatic joint's constant θ: kept with α and
    /// θ, which is why the fields are private (a changed α would leave them stale).
    pub(crate) sin_cos_alpha: (T, T),
    pub(crate) sin_cos_theta: (T, T),
    /// α = 0 or ±π/2 exactly, so that rotations about x skip their multiplications.
    pub(crate) twist: Twist,
    /// The shape of the mass distribution, so that products with zeros are skipped.
    pub(crate) shape: Shape,
}

impl<T> Link<T> {
    /// Revolute (qᵢ = θ offset) or prismatic (qᵢ = d offset).
    pub fn joint(&self) -> JointKind {
        self.joint
    }

    /// The constant part of θ (the whole θ of a prismatic joint).
    pub fn theta(&self) -> &T {
        &self.theta
    }

    /// The constant part of d (the whole d of a revolute joint).
    pub fn d(&self) -> &T {
        &self.d
    }

    /// a: aᵢ (standard) or aᵢ₋₁ (modified).
    pub fn a(&self) -> &T {
        &self.a
    }

    /// α: αᵢ (standard) or αᵢ₋₁ (modified).
    pub fn alpha(&self) -> &T {
        &self.alpha
    }

    /// mᵢ, in kg.
    pub fn mass(&self) -> &T {
        &self.mass
    }

    /// ⁱPcᵢ: the centre of mass in frame {i}.
    pub fn p_c(&self) -> &Vector3<T> {
        &self.p_c
    }

    /// ᶜⁱIᵢ: the inertia tensor about the centre of mass, axes of frame {i}.
    pub fn inertia(&self) -> &Matrix3<T> {
        &self.inertia
    }
}

/// Which entries of ^iP_ci and ^{ci}I_i are exactly zero (point masses, principal axes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// ^iP_ci = 0: the centre of mass at the frame origin.
    pub com_at_origin: bool,
    /// ^{ci}I_i diagonal (all the bundled robots), or zero (point masses).
    pub inertia: InertiaShape,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InertiaShape {
    Zero,
    Diagonal,
    Full,
}

impl Shape {
    fn of<T: Scalar>(p_c: &Vector3<T>, inertia: &Matrix3<T>) -> Shape {
        let zero = T::zero();
        let off_diagonal_zero = (0..3).all(|r| (0..3).all(|c| r == c || inertia[(r, c)] == zero));
        let inertia = match (off_diagonal_zero, inertia.iter().all(|x| *x == zero)) {
            (_, true) => InertiaShape::Zero,
            (true, false) => InertiaShape::Diagonal,
            (false, false) => InertiaShape::Full,
        };
        Shape { com_at_origin: p_c.iter().all(|x| *x == zero), inertia }
    }
}

impl<T: Scalar> Link<T> {
    /// ^{ci}I_i v, skipping the zero entries.
    #[inline]
    pub fn inertia_times(&self, v: &Vector3<T>) -> Vector3<T> {
        let i = &self.inertia;
        match self.shape.inertia {
            InertiaShape::Zero => Vector3::zeros(),
            InertiaShape::Diagonal => Vector3::new(
                i[(0, 0)].clone() * v.x.clone(),
                i[(1, 1)].clone() * v.y.clone(),
                i[(2, 2)].clone() * v.z.clone(),
            ),
            InertiaShape::Full => i * v,
        }
    }

    /// ω̇ × ^iP_ci + ω × (ω × ^iP_ci): how far the centre of mass accelerates from the origin.
    #[inline]
    pub fn com_acceleration(&self, omega: &Vector3<T>, omega_dot: &Vector3<T>) -> Vector3<T> {
        if self.shape.com_at_origin {
            return Vector3::zeros();
        }
        omega_dot.cross(&self.p_c) + omega.cross(&omega.cross(&self.p_c))
    }

    /// ^iP_ci × v (zero for a centre of mass at the origin).
    #[inline]
    pub fn com_cross(&self, v: &Vector3<T>) -> Vector3<T> {
        if self.shape.com_at_origin { Vector3::zeros() } else { self.p_c.cross(v) }
    }
}

/// The link twist α when it is one of the values most arms use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Twist {
    Zero,
    PlusHalfPi,
    MinusHalfPi,
    General,
}

impl Twist {
    fn of<T: Scalar>((s, c): &(T, T)) -> Twist {
        let (zero, one) = (T::zero(), T::one());
        match (s, c) {
            (s, c) if *s == zero && *c == one => Twist::Zero,
            (s, c) if *s == one && *c == zero => Twist::PlusHalfPi,
            (s, c) if *s == -one.clone() && *c == zero => Twist::MinusHalfPi,
            _ => Twist::General,
        }
    }
}

impl<T: Scalar> Link<T> {
    /// A link from its joint, [θ, d, a, α], mass, ⁱPcᵢ and ᶜⁱIᵢ; sin and cos of α (and of a prismatic joint's θ) computed once.
    pub fn new(joint: JointKind, [theta, d, a, alpha]: [T; 4], mass: T, p_c: Vector3<T>, inertia: Matrix3<T>) -> Self {
        let sin_cos_alpha = alpha.sin_cos();
        let sin_cos_theta = theta.sin_cos();
        let twist = Twist::of(&sin_cos_alpha);
        let shape = Shape::of(&p_c, &inertia);
        Link { joint, theta, d, a, alpha, mass, p_c, inertia, sin_cos_alpha, sin_cos_theta, twist, shape }
    }

    /// The same link with (sin α, cos α) and a prismatic joint's (sin θ, cos θ) given exactly
    /// (from exact expressions, so that cos(π/2) is 0 rather than 6e-17).
    pub fn with_exact_trig(mut self, sin_cos_alpha: (T, T), sin_cos_theta: (T, T)) -> Self {
        self.twist = Twist::of(&sin_cos_alpha);
        self.sin_cos_alpha = sin_cos_alpha;
        self.sin_cos_theta = sin_cos_theta;
        self
    }
}

/// The load at the tip: the force and moment the last link exerts on the environment,
/// in frame {n}, applied at `position` (in {n}; the origin of {n} by default).
#[derive(Clone, Debug, PartialEq)]
pub struct Tip<T> {
    /// f_tip: the force the last link exerts on the environment, in frame {n}.
    pub force: Vector3<T>,
    /// n_tip: the moment it exerts, in frame {n}.
    pub moment: Vector3<T>,
    /// ⁿP_tip: where the load acts, in frame {n}.
    pub position: Vector3<T>,
}

impl<T: Scalar> Default for Tip<T> {
    fn default() -> Self {
        Tip { force: Vector3::zeros(), moment: Vector3::zeros(), position: Vector3::zeros() }
    }
}

/// A serial arm, ready for the recursion.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot<T> {
    /// Standard (the notes) or modified (Craig) DH.
    pub convention: Convention,
    /// The gravity acceleration g in the base frame {0}; the recursion starts from v̇_0 = −g.
    pub gravity: Vector3<T>,
    /// Links 1 … n, from the base.
    pub links: Vec<Link<T>>,
    /// The load at the tip (zero by default).
    pub tip: Tip<T>,
}

impl<T> Robot<T> {
    /// The number of joints n.
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// The joint string, e.g. `RRP`.
    pub fn joints(&self) -> String {
        self.links.iter().map(|l| l.joint.letter()).collect()
    }

    /// Each joint's kind, from the base.
    pub fn joint_kinds(&self) -> Vec<JointKind> {
        self.links.iter().map(|l| l.joint).collect()
    }
}

/// Joint positions q, velocities q̇ and accelerations q̈ (one entry per joint).
#[derive(Clone, Debug, PartialEq)]
pub struct JointState<T> {
    /// Joint positions q (rad, or m for a prismatic joint).
    pub q: Vec<T>,
    /// Joint velocities q̇.
    pub qd: Vec<T>,
    /// Joint accelerations q̈.
    pub qdd: Vec<T>,
}

impl<T: Scalar> JointState<T> {
    /// All zero: the arm at rest at q = 0.
    pub fn zeros(n: usize) -> Self {
        JointState { q: vec![T::zero(); n], qd: vec![T::zero(); n], qdd: vec![T::zero(); n] }
    }
}
