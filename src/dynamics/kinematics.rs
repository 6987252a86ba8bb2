//! Forward kinematics, Jacobians and energies — the arm's geometry without the recursion.
//!
//! ^0T_i = ^0T_1 ^1T_2 ⋯ ^{i-1}T_i. Joint i moves about or along z_{i-1} (standard DH) or
//! z_i (modified DH). These are the independent side of the dynamics tests (∂V/∂q,
//! M = Σ m J_vᵀJ_v + J_ωᵀ R I Rᵀ J_ω, τ = Jᵀw) and of the Lagrange derivation.

use super::{Convention, JointKind, Robot, Scalar, link_transform};
use nalgebra::{DMatrix, Matrix3, Vector3};

/// A frame in the base frame: ^0R_i and ^0P_{i,org}.
#[derive(Clone, Debug, PartialEq)]
pub struct Pose<T> {
    /// ⁰Rᵢ: the frame's axes in the base frame.
    pub rotation: Matrix3<T>,
    /// ⁰pᵢ: the frame's origin in the base frame.
    pub origin: Vector3<T>,
}

/// Frames {0} … {n} in the base frame at joint values `q`.
pub fn frames<T: Scalar>(robot: &Robot<T>, q: &[T]) -> Vec<Pose<T>> {
    let mut poses = vec![Pose { rotation: Matrix3::identity(), origin: Vector3::zeros() }];
    for (link, qi) in robot.links.iter().zip(q) {
        let (r, p) = link_transform(robot.convention, link, qi);
        let last = &poses[poses.len() - 1];
        let pose = Pose { origin: &last.origin + &last.rotation * p, rotation: &last.rotation * r };
        poses.push(pose);
    }
    poses
}

/// Joint j's axis and a point on it (base frame), j = 1 … n.
pub fn joint_axis<T: Scalar>(robot: &Robot<T>, poses: &[Pose<T>], j: usize) -> (Vector3<T>, Vector3<T>) {
    let pose = match robot.convention {
        Convention::Standard => &poses[j - 1],
        Convention::Modified => &poses[j],
    };
    (pose.rotation.column(2).into_owned(), pose.origin.clone())
}

/// The centre of mass of link i (1-based) in the base frame: ^0P_i + ^0R_i ^iP_ci.
pub fn com_position<T: Scalar>(robot: &Robot<T>, poses: &[Pose<T>], i: usize) -> Vector3<T> {
    &poses[i].origin + &poses[i].rotation * robot.links[i - 1].p_c()
}

/// The geometric Jacobian (J_v, J_ω) of a `point` (base frame) carried by link i: column j is
/// (z_j × (point − o_j), z_j) for a revolute joint j ≤ i, (z_j, 0) for a prismatic one, 0 beyond i.
pub fn jacobian<T: Scalar>(
    robot: &Robot<T>,
    poses: &[Pose<T>],
    i: usize,
    point: &Vector3<T>,
) -> (DMatrix<T>, DMatrix<T>) {
    let n = robot.dof();
    let mut linear = DMatrix::zeros(3, n);
    let mut angular = DMatrix::zeros(3, n);
    for j in 1..=i {
        let (z, o) = joint_axis(robot, poses, j);
        let (v, w) = match robot.links[j - 1].joint() {
            JointKind::Revolute => (z.cross(&(point - o)), z),
            JointKind::Prismatic => (z, Vector3::zeros()),
        };
        linear.set_column(j - 1, &v);
        angular.set_column(j - 1, &w);
    }
    (linear, angular)
}

/// The potential energy V = −Σ m_i gᵀ ^0P_ci.
pub fn potential_energy<T: Scalar>(robot: &Robot<T>, q: &[T]) -> T {
    let poses = frames(robot, q);
    (1..=robot.dof()).fold(T::zero(), |v, i| {
        v - robot.gravity.dot(&com_position(robot, &poses, i)) * robot.links[i - 1].mass().clone()
    })
}

/// The mass matrix M(q) = Σ m_i J_viᵀ J_vi + J_ωiᵀ (^0R_i I_i ^0R_iᵀ) J_ωi.
pub fn mass_matrix<T: Scalar>(robot: &Robot<T>, q: &[T]) -> DMatrix<T> {
    let poses = frames(robot, q);
    let n = robot.dof();
    let mut m = DMatrix::zeros(n, n);
    for i in 1..=n {
        let link = &robot.links[i - 1];
        let (jv, jw) = jacobian(robot, &poses, i, &com_position(robot, &poses, i));
        let rotation = &poses[i].rotation;
        let inertia_base = rotation * link.inertia() * rotation.transpose();
        let inertia_base = DMatrix::from_iterator(3, 3, inertia_base.iter().cloned());
        m += jv.transpose() * &jv * link.mass().clone() + jw.transpose() * inertia_base * &jw;
    }
    m
}

/// The kinetic energy K = ½ q̇ᵀ M(q) q̇.
pub fn kinetic_energy<T: Scalar>(robot: &Robot<T>, q: &[T], qd: &[T]) -> T {
    let m = mass_matrix(robot, q);
    let v = nalgebra::DVector::from_column_slice(qd);
    (v.transpose() * m * &v)[(0, 0)].clone() * T::from_ratio(1, 2)
}
