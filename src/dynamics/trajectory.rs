//! Quintic rest-to-rest trajectories: q(t) = q₀ + (q₁ − q₀) s(t/T) with
//! s(u) = 10u³ − 15u⁴ + 6u⁵, so q̇ and q̈ are zero at both ends.
//!
//! ṡ = (30u² − 60u³ + 30u⁴)/T and s̈ = (60u − 180u² + 120u³)/T², at most 15/8 /T and
//! 10/√3 /T² (at u = 1/2 and u = 1/2 ∓ √3/6). At t = T the move is exactly at its target and
//! at rest: q(T) = q₁, q̇(T) = q̈(T) = 0, not the rounding of the polynomial there.

use super::JointState;

/// Why a rest-to-rest path cannot be made.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum TrajectoryError {
    /// The start and the end have different numbers of joints.
    #[error("the start has {from} joint values and the end {to}")]
    Lengths {
        /// Joint values at the start.
        from: usize,
        /// Joint values at the end.
        to: usize,
    },
    /// T is not a positive finite number of seconds.
    #[error("the duration is {0}; it must be a positive number of seconds")]
    Duration(f64),
    /// A joint value is infinite or NaN.
    #[error("every joint value must be a finite number")]
    NotFinite,
    /// q₁ − q₀, the peak q̇ or the peak q̈ is beyond a double's range.
    #[error("the move's positions, velocities or accelerations are too large for a double")]
    Overflows,
}

/// A quintic move from `from` to `to` in `duration` seconds, at rest at both ends.
///
/// # Examples
/// ```
/// use nelab::dynamics::Quintic;
/// let path = Quintic::new(vec![0.0, 1.0], vec![1.0, -1.0], 2.0).unwrap();
/// let middle = path.at(1.0);
/// assert_eq!(middle.q, vec![0.5, 0.0]);
/// assert_eq!(path.at(0.0).qd, vec![0.0, 0.0]);
/// assert_eq!(path.samples(5).count(), 5);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Quintic {
    from: Vec<f64>,
    to: Vec<f64>,
    duration: f64,
}

impl Quintic {
    /// # Errors
    /// `from` and `to` differ in length, a value is not finite, `duration` is not a positive
    /// finite number, or a joint's q₁ − q₀, peak q̇ or peak q̈ would overflow.
    pub fn new(from: Vec<f64>, to: Vec<f64>, duration: f64) -> Result<Quintic, TrajectoryError> {
        if from.len() != to.len() {
            return Err(TrajectoryError::Lengths { from: from.len(), to: to.len() });
        }
        if !(duration.is_finite() && duration > 0.0) {
            return Err(TrajectoryError::Duration(duration));
        }
        if from.iter().chain(&to).any(|x| !x.is_finite()) {
            return Err(TrajectoryError::NotFinite);
        }
        // The peaks of |q̇| and |q̈| (with room for the rounding of the polynomials).
        let peaks = |d: f64| [d, 2.0 * d / duration, 6.0 * (d / duration) / duration];
        let overflows = from.iter().zip(&to).any(|(a, b)| peaks((b - a).abs()).iter().any(|p| !p.is_finite()));
        if overflows {
            return Err(TrajectoryError::Overflows);
        }
        Ok(Quintic { from, to, duration })
    }

    /// T, in seconds.
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// q, q̇, q̈ at time `t` (clamped to [0, T]); from t = T on, exactly the target at rest.
    pub fn at(&self, t: f64) -> JointState<f64> {
        let big_t = self.duration;
        if t >= big_t {
            let n = self.to.len();
            return JointState { q: self.to.clone(), qd: vec![0.0; n], qdd: vec![0.0; n] };
        }
        let u = (t / big_t).clamp(0.0, 1.0);
        let s = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
        let sd = u * u * (30.0 + u * (-60.0 + 30.0 * u)) / big_t;
        let sdd = u * (60.0 + u * (-180.0 + 120.0 * u)) / (big_t * big_t);
        let delta = self.from.iter().zip(&self.to).map(|(a, b)| b - a);
        let q = self.from.iter().zip(delta.clone()).map(|(a, d)| a + d * s).collect();
        // `+ 0.0` turns the −0 of a backward move at rest into 0.
        let qd = delta.clone().map(|d| d * sd + 0.0).collect();
        JointState { q, qd, qdd: delta.map(|d| d * sdd + 0.0).collect() }
    }

    /// The time of sample k of `steps` evenly spaced ones from 0 to T (both ends included,
    /// the last exactly T: T · (k / (N − 1)), whose fraction is exactly 1 there).
    pub fn time(&self, k: usize, steps: usize) -> f64 {
        if steps < 2 { 0.0 } else { self.duration * (k as f64 / (steps - 1) as f64) }
    }

    /// `steps` samples (t, state) evenly spaced from t = 0 to t = T, both ends included.
    pub fn samples(&self, steps: usize) -> impl Iterator<Item = (f64, JointState<f64>)> + '_ {
        (0..steps).map(move |k| {
            let t = self.time(k, steps);
            (t, self.at(t))
        })
    }
}
