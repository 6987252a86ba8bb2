//! The Denavit–Hartenberg link transform ^{i-1}T_i = (^{i-1}R_i, ^{i-1}P_i) at a joint value q_i.

use super::{Convention, JointKind, Link, Scalar};
use nalgebra::{Matrix3, Vector3};

/// ^{i-1}R_i and ^{i-1}P_{i,org} of `link` at joint value `q`.
///
/// Standard: R = Rz(θ)Rx(α) = [[cθ, −sθcα, sθsα], [sθ, cθcα, −cθsα], [0, sα, cα]], P = [a cθ, a sθ, d].
/// Modified: R = Rx(α)Rz(θ) = [[cθ, −sθ, 0], [sθcα, cθcα, −sα], [sθsα, cθsα, cα]], P = [a, −sα d, cα d].
#[inline]
pub fn link_transform<T: Scalar>(convention: Convention, link: &Link<T>, q: &T) -> (Matrix3<T>, Vector3<T>) {
    let (st, ct) = match link.joint {
        JointKind::Revolute => (link.theta.clone() + q.clone()).sin_cos(),
        JointKind::Prismatic => link.sin_cos_theta.clone(),
    };
    let d = match link.joint {
        JointKind::Revolute => link.d.clone(),
        JointKind::Prismatic => link.d.clone() + q.clone(),
    };
    let (sa, ca) = link.sin_cos_alpha.clone();
    let a = link.a.clone();
    let zero = T::zero();
    match convention {
        Convention::Standard => (
            Matrix3::new(
                ct.clone(),
                -(st.clone() * ca.clone()),
                st.clone() * sa.clone(),
                st.clone(),
                ct.clone() * ca.clone(),
                -(ct.clone() * sa.clone()),
                zero,
                sa,
                ca,
            ),
            Vector3::new(a.clone() * ct, a * st, d),
        ),
        Convention::Modified => (
            Matrix3::new(
                ct.clone(),
                -st.clone(),
                zero,
                st.clone() * ca.clone(),
                ct.clone() * ca.clone(),
                -sa.clone(),
                st * sa.clone(),
                ct * sa.clone(),
                ca.clone(),
            ),
            Vector3::new(a, -(sa * d.clone()), ca * d),
        ),
    }
}
