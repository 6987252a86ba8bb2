//! The Denavit–Hartenberg link transform ^{i-1}T_i = (^{i-1}R_i, ^{i-1}P_i) at a joint value q_i.
//!
//! Standard: R = Rz(θ)Rx(α) = [[cθ, −sθcα, sθsα], [sθ, cθcα, −cθsα], [0, sα, cα]], P = [a cθ, a sθ, d].
//! Modified: R = Rx(α)Rz(θ) = [[cθ, −sθ, 0], [sθcα, cθcα, −sα], [sθsα, cθsα, cα]], P = [a, −sα d, cα d].
//!
//! The recursion never builds R: it rotates through the two elementary rotations, which
//! costs less and, in symbolic mode, never creates a cos² + sin² to simplify.

use super::model::Twist;
use super::{Convention, JointKind, Link, Scalar};
use nalgebra::{Matrix3, Vector3};

/// One link's transform at a joint value, kept as its factors cθ, sθ, cα, sα, a, d.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkFrame<T> {
    /// Which DH convention the constants follow.
    pub convention: Convention,
    /// cos θᵢ (θᵢ = the constant θ plus qᵢ for a revolute joint).
    pub cos_theta: T,
    /// sin θᵢ.
    pub sin_theta: T,
    /// cos α (αᵢ standard, αᵢ₋₁ modified).
    pub cos_alpha: T,
    /// sin α.
    pub sin_alpha: T,
    /// The link length a (aᵢ standard, aᵢ₋₁ modified).
    pub a: T,
    /// The link offset dᵢ (the constant d plus qᵢ for a prismatic joint).
    pub d: T,
    pub(crate) twist: Twist,
}

impl<T: Scalar> LinkFrame<T> {
    /// The transform of `link` at joint value `q`.
    #[inline]
    pub fn new(convention: Convention, link: &Link<T>, q: &T) -> Self {
        let ((sin_theta, cos_theta), d) = match link.joint() {
            JointKind::Revolute => ((link.theta().clone() + q.clone()).sin_cos(), link.d().clone()),
            JointKind::Prismatic => (link.sin_cos_theta.clone(), link.d().clone() + q.clone()),
        };
        let (sin_alpha, cos_alpha) = link.sin_cos_alpha.clone();
        LinkFrame { convention, cos_theta, sin_theta, cos_alpha, sin_alpha, a: link.a().clone(), d, twist: link.twist }
    }

    /// Rz(θ)ᵀ v.
    #[inline]
    fn rz_t(&self, v: &Vector3<T>) -> Vector3<T> {
        let (c, s) = (&self.cos_theta, &self.sin_theta);
        Vector3::new(
            c.clone() * v.x.clone() + s.clone() * v.y.clone(),
            c.clone() * v.y.clone() - s.clone() * v.x.clone(),
            v.z.clone(),
        )
    }

    /// Rz(θ) v.
    #[inline]
    fn rz(&self, v: &Vector3<T>) -> Vector3<T> {
        let (c, s) = (&self.cos_theta, &self.sin_theta);
        Vector3::new(
            c.clone() * v.x.clone() - s.clone() * v.y.clone(),
            s.clone() * v.x.clone() + c.clone() * v.y.clone(),
            v.z.clone(),
        )
    }

    /// Rx(α)ᵀ v.
    #[inline]
    fn rx_t(&self, v: &Vector3<T>) -> Vector3<T> {
        match self.twist {
            Twist::Zero => return v.clone(),
            Twist::PlusHalfPi => return Vector3::new(v.x.clone(), v.z.clone(), -v.y.clone()),
            Twist::MinusHalfPi => return Vector3::new(v.x.clone(), -v.z.clone(), v.y.clone()),
            Twist::General => {}
        }
        let (c, s) = (&self.cos_alpha, &self.sin_alpha);
        Vector3::new(
            v.x.clone(),
            c.clone() * v.y.clone() + s.clone() * v.z.clone(),
            c.clone() * v.z.clone() - s.clone() * v.y.clone(),
        )
    }

    /// Rx(α) v.
    #[inline]
    fn rx(&self, v: &Vector3<T>) -> Vector3<T> {
        match self.twist {
            Twist::Zero => return v.clone(),
            Twist::PlusHalfPi => return Vector3::new(v.x.clone(), -v.z.clone(), v.y.clone()),
            Twist::MinusHalfPi => return Vector3::new(v.x.clone(), v.z.clone(), -v.y.clone()),
            Twist::General => {}
        }
        let (c, s) = (&self.cos_alpha, &self.sin_alpha);
        Vector3::new(
            v.x.clone(),
            c.clone() * v.y.clone() - s.clone() * v.z.clone(),
            s.clone() * v.y.clone() + c.clone() * v.z.clone(),
        )
    }

    /// ^iR_{i-1} v: a vector of frame {i-1} expressed in frame {i}.
    #[inline]
    pub fn to_child(&self, v: &Vector3<T>) -> Vector3<T> {
        match self.convention {
            Convention::Standard => self.rx_t(&self.rz_t(v)),
            Convention::Modified => self.rz_t(&self.rx_t(v)),
        }
    }

    /// ^{i-1}R_i v: a vector of frame {i} expressed in frame {i-1}.
    #[inline]
    pub fn to_parent(&self, v: &Vector3<T>) -> Vector3<T> {
        match self.convention {
            Convention::Standard => self.rz(&self.rx(v)),
            Convention::Modified => self.rx(&self.rz(v)),
        }
    }

    /// ^{i-1}P_{i,org}: the origin of {i} in frame {i-1}.
    pub fn origin_in_parent(&self) -> Vector3<T> {
        match self.convention {
            Convention::Standard => Vector3::new(
                self.a.clone() * self.cos_theta.clone(),
                self.a.clone() * self.sin_theta.clone(),
                self.d.clone(),
            ),
            Convention::Modified => Vector3::new(
                self.a.clone(),
                -(self.sin_alpha.clone() * self.d.clone()),
                self.cos_alpha.clone() * self.d.clone(),
            ),
        }
    }

    /// ^iR_{i-1} ^{i-1}P_{i,org} = [a, d sα, d cα] (standard): the origin of {i} seen from {i-1}, in {i}.
    #[inline]
    pub fn origin_in_child(&self) -> Vector3<T> {
        match self.convention {
            Convention::Standard => Vector3::new(
                self.a.clone(),
                self.d.clone() * self.sin_alpha.clone(),
                self.d.clone() * self.cos_alpha.clone(),
            ),
            Convention::Modified => Vector3::new(
                self.a.clone() * self.cos_theta.clone(),
                -(self.a.clone() * self.sin_theta.clone()),
                self.d.clone(),
            ),
        }
    }

    /// ^{i-1}R_i as a matrix.
    pub fn rotation(&self) -> Matrix3<T> {
        let columns = [Vector3::x(), Vector3::y(), Vector3::z()].map(|e: Vector3<T>| self.to_parent(&e));
        Matrix3::from_columns(&columns)
    }
}

/// ^{i-1}R_i and ^{i-1}P_{i,org} of `link` at joint value `q`.
pub fn link_transform<T: Scalar>(convention: Convention, link: &Link<T>, q: &T) -> (Matrix3<T>, Vector3<T>) {
    let frame = LinkFrame::new(convention, link, q);
    (frame.rotation(), frame.origin_in_parent())
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Rotation3;

    #[test]
    fn factors_agree_with_the_elementary_rotations() {
        let link = Link::new(JointKind::Revolute, [0.3, 0.7, 0.4, -1.1], 1.0, Vector3::zeros(), Matrix3::zeros());
        let q = 0.9;
        let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3 + q).into_inner();
        let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), -1.1).into_inner();
        let v = Vector3::new(0.2, -0.5, 1.3);
        for (convention, r) in [(Convention::Standard, rz * rx), (Convention::Modified, rx * rz)] {
            let frame = LinkFrame::new(convention, &link, &q);
            assert!((frame.rotation() - r).norm() < 1e-15);
            assert!((frame.to_child(&v) - r.transpose() * v).norm() < 1e-15);
            assert!((frame.origin_in_child() - r.transpose() * frame.origin_in_parent()).norm() < 1e-15);
        }
        let standard = LinkFrame::new(Convention::Standard, &link, &q).origin_in_parent();
        assert!((standard - Vector3::new(0.4 * (1.2f64).cos(), 0.4 * (1.2f64).sin(), 0.7)).norm() < 1e-15);
    }
}
