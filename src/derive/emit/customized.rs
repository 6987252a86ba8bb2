//! The customized Newton–Euler recursion (Khalil & Dombre, *Modeling, identification and
//! control of robots*, the customized Newton–Euler model and the base inertial
//! parameters), written for code generation: the same τ as the recursion of the notes and
//! Craig, with fewer operations once zeros and ones fold away.
//!
//! A standard-DH arm is first rewritten in modified DH (each link in a frame whose z is its
//! joint axis). Each link carries its first moment MSⱼ = mⱼ pcⱼ and its inertia about the
//! origin of its frame, Jⱼ = Icⱼ + mⱼ (pcⱼᵀpcⱼ 1 − pcⱼ pcⱼᵀ) (symmetric: six entries),
//! grouped into the base parameters (see `grouped`). With Uⱼ = ω̂̇ⱼ + ω̂ⱼ ω̂ⱼ (so that
//! Uⱼ r = ω̇ⱼ × r + ωⱼ × (ωⱼ × r)):
//!
//! - v̇ⱼ = ʲRⱼ₋₁ (v̇ⱼ₋₁ + Uⱼ₋₁ Pⱼ): the next origin's acceleration reuses Uⱼ₋₁;
//! - Fⱼ = mⱼ v̇ⱼ + Uⱼ MSⱼ, Nⱼ = Jⱼ ω̇ⱼ + ωⱼ × (Jⱼ ωⱼ) + MSⱼ × v̇ⱼ (about the origin of {j});
//! - fⱼ = Fⱼ + ʲRⱼ₊₁ fⱼ₊₁, nⱼ = Nⱼ + ʲRⱼ₊₁ nⱼ₊₁ + Pⱼ₊₁ × ʲRⱼ₊₁ fⱼ₊₁: no v̇cⱼ, no pcⱼ × Fⱼ.
//!
//! Written densely: on the recording scalar every product with an exact zero and every
//! factor of one folds away, so what is recorded is the customized recursion of this arm.

use crate::dynamics::{Convention, JointKind, JointState, Link, LinkFrame, Robot, Scalar, Tip};
use nalgebra::{Matrix3, Vector3};

/// A link's inertial data about the origin of its frame: m, MS = m pc, J (xx, xy, xz, yy, yz, zz).
struct AboutOrigin<T> {
    mass: T,
    first_moment: Vector3<T>,
    inertia: [T; 6],
}

impl<T: Scalar> AboutOrigin<T> {
    /// MS = m pc and J = Ic + m (pcᵀpc 1 − pc pcᵀ).
    fn of(link: &Link<T>) -> Self {
        let (m, pc, ic) = (link.mass(), link.p_c(), link.inertia());
        let first_moment = pc * m.clone();
        let square = |a: usize, b: usize| first_moment[a].clone() * pc[b].clone();
        let diagonal = |a: usize, b: usize, c: usize| ic[(a, a)].clone() + square(b, b) + square(c, c);
        let off = |a: usize, b: usize| ic[(a, b)].clone() - square(a, b);
        let inertia = [diagonal(0, 1, 2), off(0, 1), off(0, 2), diagonal(1, 0, 2), off(1, 2), diagonal(2, 0, 1)];
        AboutOrigin { mass: m.clone(), first_moment, inertia }
    }

    /// J as a matrix.
    fn matrix(&self) -> Matrix3<T> {
        let [xx, xy, xz, yy, yz, zz] = self.inertia.clone();
        Matrix3::new(xx, xy.clone(), xz.clone(), xy, yy, yz.clone(), xz, yz, zz)
    }

    /// The six entries of a symmetric matrix.
    fn entries(j: &Matrix3<T>) -> [T; 6] {
        [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)].map(|rc| j[rc].clone())
    }

    fn add(&mut self, other: &Self) {
        self.mass = self.mass.clone() + other.mass.clone();
        self.first_moment += &other.first_moment;
        for (a, b) in self.inertia.iter_mut().zip(&other.inertia) {
            *a = a.clone() + b.clone();
        }
    }

    fn subtract(&mut self, other: &Self) {
        self.mass = self.mass.clone() - other.mass.clone();
        self.first_moment -= &other.first_moment;
        for (a, b) in self.inertia.iter_mut().zip(&other.inertia) {
            *a = a.clone() - b.clone();
        }
    }

    /// The same body in a frame turned by `r` whose origin sees the old one at `p`:
    /// MS′ = R MS + m p, J′ = R J Rᵀ + m (pᵀp 1 − p pᵀ) + 2 (pᵀs) 1 − p sᵀ − s pᵀ with s = R MS.
    fn moved(&self, r: &dyn Fn(&Vector3<T>) -> Vector3<T>, p: &Vector3<T>) -> Self {
        let m = &self.mass;
        let s = r(&self.first_moment);
        let first_moment = &s + p * m.clone();
        let shift = (Matrix3::identity() * p.dot(p) - p * p.transpose()) * m.clone()
            + Matrix3::identity() * (p.dot(&s) * T::from_i32(2))
            - p * s.transpose()
            - &s * p.transpose();
        let j = rotated(r, &self.matrix()) + shift;
        AboutOrigin { mass: m.clone(), first_moment, inertia: Self::entries(&j) }
    }

    /// J v.
    fn inertia_times(&self, v: &Vector3<T>) -> Vector3<T> {
        let [xx, xy, xz, yy, yz, zz] = &self.inertia;
        let row = |a: &T, b: &T, c: &T| a.clone() * v.x.clone() + b.clone() * v.y.clone() + c.clone() * v.z.clone();
        Vector3::new(row(xx, xy, xz), row(xy, yy, yz), row(xz, yz, zz))
    }

    /// F = m v̇ + U MS and N = J ω̇ + ω × (J ω) + MS × v̇.
    fn wrench(&self, u: &Spin<T>, omega: &Vector3<T>, omega_dot: &Vector3<T>, v_dot: &Vector3<T>) -> [Vector3<T>; 2] {
        let force = v_dot * self.mass.clone() + u.times(&self.first_moment);
        let moment =
            self.inertia_times(omega_dot) + omega.cross(&self.inertia_times(omega)) + self.first_moment.cross(v_dot);
        [force, moment]
    }
}

/// U = ω̂̇ + ω̂ ω̂, from the six products ωₐω_b.
struct Spin<T>([[T; 3]; 3]);

impl<T: Scalar> Spin<T> {
    fn new(w: &Vector3<T>, wd: &Vector3<T>) -> Self {
        let p = |a: usize, b: usize| w[a].clone() * w[b].clone();
        let (xx, yy, zz, xy, xz, yz) = (p(0, 0), p(1, 1), p(2, 2), p(0, 1), p(0, 2), p(1, 2));
        let (dx, dy, dz) = (wd.x.clone(), wd.y.clone(), wd.z.clone());
        Spin([
            [-(yy.clone() + zz.clone()), xy.clone() - dz.clone(), xz.clone() + dy.clone()],
            [xy + dz, -(xx.clone() + zz), yz.clone() - dx.clone()],
            [xz - dy, yz + dx, -(xx + yy)],
        ])
    }

    fn zero() -> Self {
        Spin(std::array::from_fn(|_| std::array::from_fn(|_| T::zero())))
    }

    /// U r = ω̇ × r + ω × (ω × r).
    fn times(&self, r: &Vector3<T>) -> Vector3<T> {
        let row = |k: usize| {
            let u = &self.0[k];
            u[0].clone() * r.x.clone() + u[1].clone() * r.y.clone() + u[2].clone() * r.z.clone()
        };
        Vector3::new(row(0), row(1), row(2))
    }
}

fn z<T: Scalar>(s: &T) -> Vector3<T> {
    Vector3::new(T::zero(), T::zero(), s.clone())
}

/// τ of `robot` at `state` by the customized recursion with grouped inertial parameters
/// (both DH conventions: a standard-DH arm is first written in modified DH).
pub(super) fn tau<T: Scalar>(robot: &Robot<T>, state: &JointState<T>) -> Vec<T> {
    let chain = match robot.convention {
        Convention::Standard => modified_chain(robot),
        Convention::Modified => robot.clone(),
    };
    let inertials = grouped(&chain);
    modified(&chain, &inertials, state)
}

/// Rx(α) v for (sin α, cos α).
fn rx<T: Scalar>((s, c): &(T, T), v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        v.x.clone(),
        c.clone() * v.y.clone() - s.clone() * v.z.clone(),
        s.clone() * v.y.clone() + c.clone() * v.z.clone(),
    )
}

/// Rz(θ) v for (sin θ, cos θ).
fn rz<T: Scalar>((s, c): &(T, T), v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        c.clone() * v.x.clone() - s.clone() * v.y.clone(),
        s.clone() * v.x.clone() + c.clone() * v.y.clone(),
        v.z.clone(),
    )
}

/// R A Rᵀ for the rotation `r` (a map of vectors).
fn rotated<T: Scalar>(r: &dyn Fn(&Vector3<T>) -> Vector3<T>, a: &Matrix3<T>) -> Matrix3<T> {
    let ra = Matrix3::from_columns(&[0, 1, 2].map(|k| r(&a.column(k).into_owned())));
    Matrix3::from_columns(&[0, 1, 2].map(|k| r(&ra.row(k).transpose())))
}

/// A standard-DH arm in modified DH: link i in the frame i′ = {i−1} Rz(θᵢ) Tz(dᵢ), whose z
/// is the joint axis, so that ^{(i−1)′}T_{i′} = Rx(αᵢ₋₁) Tx(aᵢ₋₁) Rz(θᵢ) Tz(dᵢ) and
/// {i} = i′ Tx(aᵢ) Rx(αᵢ): the centre of mass Rx(αᵢ) pcᵢ + aᵢ x̂, the inertia Rx Ic Rxᵀ.
fn modified_chain<T: Scalar>(robot: &Robot<T>) -> Robot<T> {
    let level = (T::zero(), T::one());
    let mut previous: (T, T, (T, T)) = (T::zero(), T::zero(), level);
    let mut links = Vec::with_capacity(robot.dof());
    for link in &robot.links {
        let (a, alpha, sin_cos_alpha) = previous;
        let turn = |v: &Vector3<T>| rx(&link.sin_cos_alpha, v);
        let p_c = turn(link.p_c()) + Vector3::new(link.a().clone(), T::zero(), T::zero());
        let inertia = rotated(&turn, link.inertia());
        let chained = Link::new(
            link.joint(),
            [link.theta().clone(), link.d().clone(), a, alpha],
            link.mass().clone(),
            p_c,
            inertia,
        )
        .with_exact_trig(sin_cos_alpha, link.sin_cos_theta.clone());
        links.push(chained);
        previous = (link.a().clone(), link.alpha().clone(), link.sin_cos_alpha.clone());
    }
    let tip = &robot.tip;
    let (last_a, _, last_twist) = previous;
    let turn = |v: &Vector3<T>| rx(&last_twist, v);
    let tip = Tip {
        force: turn(&tip.force),
        moment: turn(&tip.moment),
        position: turn(&tip.position) + Vector3::new(last_a, T::zero(), T::zero()),
    };
    Robot { convention: Convention::Modified, gravity: robot.gravity.clone(), links, tip }
}

/// The grouped (base) inertial parameters of a modified-DH chain, from the last link to the
/// first (Khalil & Dombre's grouping rules, stated about bodies):
///
/// - revolute joint j: the part of link j symmetric about its axis — mass mⱼ, first moment
///   MZⱼ ẑ, inertia YYⱼ (x̂x̂ᵀ + ŷŷᵀ) — moves with link j−1 whatever qⱼ is, so it is carried
///   onto link j−1 (rotated by Rx(αⱼ₋₁), moved to the origin of {j−1}); link j keeps
///   XXⱼ − YYⱼ, XYⱼ, XZⱼ, YZⱼ, ZZⱼ, MXⱼ, MYⱼ;
/// - prismatic joint j: link j turns with link j−1, so its inertia Jⱼ (about its origin)
///   is carried onto link j−1, rotated;
/// - what reaches the fixed base has no effect and is dropped.
fn grouped<T: Scalar>(chain: &Robot<T>) -> Vec<AboutOrigin<T>> {
    let mut inertials: Vec<AboutOrigin<T>> = chain.links.iter().map(AboutOrigin::of).collect();
    for j in (0..chain.dof()).rev() {
        let link = &chain.links[j];
        let data = &mut inertials[j];
        let carried = match link.joint() {
            JointKind::Revolute => {
                let yy = data.inertia[3].clone();
                let part = AboutOrigin {
                    mass: data.mass.clone(),
                    first_moment: Vector3::new(T::zero(), T::zero(), data.first_moment.z.clone()),
                    inertia: [yy.clone(), T::zero(), T::zero(), yy, T::zero(), T::zero()],
                };
                data.subtract(&part);
                let p = LinkFrame::new(Convention::Modified, link, &T::zero()).origin_in_parent();
                part.moved(&|v| rx(&link.sin_cos_alpha, v), &p)
            }
            JointKind::Prismatic => {
                let inertia = std::mem::replace(&mut data.inertia, std::array::from_fn(|_| T::zero()));
                let part = AboutOrigin { mass: T::zero(), first_moment: Vector3::zeros(), inertia };
                part.moved(&|v| rx(&link.sin_cos_alpha, &rz(&link.sin_cos_theta, v)), &Vector3::zeros())
            }
        };
        if j > 0 {
            inertials[j - 1].add(&carried);
        }
    }
    inertials
}

/// Modified DH (Craig, Khalil): frame {i} at joint i, the joint axis ẑᵢ.
fn modified<T: Scalar>(robot: &Robot<T>, inertials: &[AboutOrigin<T>], s: &JointState<T>) -> Vec<T> {
    let (mut omega, mut omega_dot, mut v_dot) = (Vector3::zeros(), Vector3::zeros(), -robot.gravity.clone());
    let mut u = Spin::zero();
    let mut links = Vec::with_capacity(robot.dof());
    for (k, link) in robot.links.iter().enumerate() {
        let frame = LinkFrame::new(robot.convention, link, &s.q[k]);
        let p = frame.origin_in_parent();
        let mut vd = frame.to_child(&(&v_dot + u.times(&p)));
        let carried = frame.to_child(&omega);
        let (w, wd) = match link.joint() {
            JointKind::Revolute => {
                let rate = z(&s.qd[k]);
                let wd = frame.to_child(&omega_dot) + carried.cross(&rate) + z(&s.qdd[k]);
                (carried + rate, wd)
            }
            JointKind::Prismatic => {
                vd += carried.cross(&z(&s.qd[k])) * T::from_i32(2) + z(&s.qdd[k]);
                (carried, frame.to_child(&omega_dot))
            }
        };
        u = Spin::new(&w, &wd);
        let wrench = inertials[k].wrench(&u, &w, &wd, &vd);
        links.push((frame, p, wrench));
        (omega, omega_dot, v_dot) = (w, wd, vd);
    }
    let tip = &robot.tip;
    let (mut f, mut n) = (tip.force.clone(), tip.moment.clone());
    let mut next_position = tip.position.clone();
    let mut tau = vec![T::zero(); robot.dof()];
    for k in (0..robot.dof()).rev() {
        let (f_next, n_next) = match links.get(k + 1) {
            Some((next, _, _)) => (next.to_parent(&f), next.to_parent(&n)),
            None => (f.clone(), n.clone()),
        };
        let (_, p, [force, moment]) = &links[k];
        n = moment + n_next + next_position.cross(&f_next);
        f = force + f_next;
        tau[k] = match robot.links[k].joint() {
            JointKind::Revolute => n.z.clone(),
            JointKind::Prismatic => f.z.clone(),
        };
        next_position.clone_from(p);
    }
    tau
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against the recursion of the notes and Craig, in f64, for every bundled arm.
    #[test]
    fn agrees_with_the_recursion() {
        for (id, _) in crate::robot::BUNDLED {
            let model = crate::robot::resolve(id).expect("a bundled robot");
            let robot = model.numeric();
            let n = robot.dof();
            let at = |k: usize, scale: f64| (0..n).map(|i| scale * ((i + k) as f64 * 0.7).sin()).collect::<Vec<_>>();
            for k in 0..5 {
                let state = JointState { q: at(k, 1.2), qd: at(k + 1, 0.9), qdd: at(k + 2, 1.5) };
                let (ours, theirs) = (tau(&robot, &state), crate::dynamics::tau(&robot, &state));
                for (a, b) in ours.iter().zip(&theirs) {
                    assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{id}: {a} vs {b}");
                }
            }
        }
    }

    /// Exactly the recursion's closed form, with the parameters as symbols (grouping included).
    #[test]
    fn agrees_exactly_with_the_symbolic_recursion() {
        for id in [
            "planar2r",
            "planar2r-rods",
            "planar2r-mdh",
            "planar3r",
            "stanford-rrp",
            "scara",
            "cylindrical",
            "cartesian",
        ] {
            let model = crate::robot::resolve(id).expect("a bundled robot");
            let (robot, state) = (model.symbolic(), model.symbolic_state());
            assert_eq!(tau(&robot, &state), crate::dynamics::tau(&robot, &state), "{id}");
        }
    }
}
