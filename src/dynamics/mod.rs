//! The numeric core: the robot model, DH transforms, the Newton–Euler recursion and its trace.
//!
//! Everything here is generic over [`Scalar`]: `f64` for numbers, the symbolic `Expr`
//! for closed forms. Nothing here knows about files, terminals or the command line.

mod dh;
mod equation;
pub mod kinematics;
mod mistake;
mod model;
mod newton_euler;
mod scalar;
pub mod spelling;
mod trace;
mod trajectory;

pub use dh::{LinkFrame, link_transform};
pub use equation::{Equation, Init, Law};
pub use mistake::Mistake;
pub use model::{Convention, JointKind, JointState, Link, Robot, Tip};
pub use newton_euler::{Workspace, inverse_dynamics, inverse_dynamics_with, tau, tau_with, trace, trace_with};
pub use scalar::Scalar;
pub use trace::{Phase, Quantity, Recorder, Step, StepId, Trace, Unit, Value};
pub use trajectory::{Quintic, TrajectoryError};
