//! The arm view's camera: where it looks from (azimuth about z₀, elevation above the XY
//! plane), the named views, the orbit a turn makes and the projection of frame {0} onto
//! the screen.

use crate::dynamics::kinematics::Pose;
use nalgebra::Vector3;

/// Where the camera looks from, in degrees: azimuth about z0, elevation above the XY plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    /// Degrees about z₀, from x₀.
    pub azimuth: f64,
    /// Degrees above the XY plane.
    pub elevation: f64,
}

/// The named views: a 3-D one and the three coordinate planes of frame {0}.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// The 3-D view: from azimuth −60°, elevation 25°.
    Oblique,
    /// The XY plane, from above: azimuth −90°, elevation 90°.
    XY,
    /// The XZ plane, edge-on: azimuth −90°, elevation 0°.
    XZ,
    /// The YZ plane, edge-on: azimuth 0°, elevation 0°.
    YZ,
}

impl Preset {
    /// Every named view, in the order of the keys `0`–`3`.
    pub const ALL: [Preset; 4] = [Preset::Oblique, Preset::XY, Preset::XZ, Preset::YZ];

    /// Where the named view looks from.
    pub fn view(self) -> View {
        let (azimuth, elevation) = match self {
            Preset::Oblique => (-60.0, 25.0),
            Preset::XY => (-90.0, 90.0),
            Preset::XZ => (-90.0, 0.0),
            Preset::YZ => (0.0, 0.0),
        };
        View { azimuth, elevation }
    }

    /// `3-D`, `XY`, `XZ` or `YZ`.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Oblique => "3-D",
            Preset::XY => "XY",
            Preset::XZ => "XZ",
            Preset::YZ => "YZ",
        }
    }

    /// A planar arm (every frame in the XY plane of {0}, every z parallel to z0) is seen from
    /// above its plane; any other from an oblique 3-D view.
    pub fn suited_to(poses: &[Pose<f64>]) -> Preset {
        let planar = poses.iter().all(|p| p.origin.z.abs() < 1e-9 && p.rotation[(2, 2)].abs() > 1.0 - 1e-9);
        if planar { Preset::XY } else { Preset::Oblique }
    }
}

impl View {
    /// The preset this view is exactly, if any.
    pub fn preset(self) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.view() == self)
    }

    /// The view turned by these degrees: the azimuth wraps to [−180°, 180°), the elevation
    /// stops at ±90°.
    pub fn turned(self, azimuth: f64, elevation: f64) -> View {
        let az = (self.azimuth + azimuth + 180.0).rem_euclid(360.0) - 180.0;
        View { azimuth: az, elevation: (self.elevation + elevation).clamp(-90.0, 90.0) }
    }

    /// (right, up) on the screen of a point p of frame {0}: right = (−sin a, cos a, 0),
    /// up = (−sin e cos a, −sin e sin a, cos e).
    pub fn project(self, p: &Vector3<f64>) -> (f64, f64) {
        let (sa, ca) = self.azimuth.to_radians().sin_cos();
        let (se, ce) = self.elevation.to_radians().sin_cos();
        let right = Vector3::new(-sa, ca, 0.0);
        let up = Vector3::new(-se * ca, -se * sa, ce);
        (right.dot(p), up.dot(p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plane_views_see_two_axes_each() {
        let p = Vector3::new(1.0, 2.0, 3.0);
        let close = |(a, b): (f64, f64), (x, y): (f64, f64)| (a - x).abs() < 1e-12 && (b - y).abs() < 1e-12;
        assert!(close(Preset::XY.view().project(&p), (1.0, 2.0)), "from above: x right, y up");
        assert!(close(Preset::XZ.view().project(&p), (1.0, 3.0)), "from −y: x right, z up");
        assert!(close(Preset::YZ.view().project(&p), (2.0, 3.0)), "from +x: y right, z up");
    }

    #[test]
    fn turns_wrap_and_stop() {
        let v = View { azimuth: 170.0, elevation: 80.0 }.turned(20.0, 20.0);
        assert_eq!((v.azimuth, v.elevation), (-170.0, 90.0));
    }
}
