//! The recursive Newton–Euler iterations, written once for every scalar and recorder.
//!
//! Standard DH follows the notes (§4.4, eqs 11–23); modified DH follows Craig's
//! iterative algorithm (§6.5), with F and N computed outward. Both start from
//! ω_0 = ω̇_0 = 0 and v̇_0 = −g, and both take the tip load from [`Tip`](super::Tip).

use super::dh::LinkFrame;
use super::equation::{Craig, Init};
use super::{
    Convention, Equation, JointKind, JointState, Phase, Quantity, Recorder, Robot, Scalar, Step, Trace, Value,
};
use nalgebra::Vector3;

/// What the forward iterations leave for the backward ones, per link.
#[derive(Clone, Debug)]
struct LinkKinematics<T> {
    /// ^{i-1}T_i at this state.
    frame: LinkFrame<T>,
    /// Standard: ^iR_{i-1} ^{i-1}P_i (= −^iP_{i-1}), in {i}. Modified: ^{i-1}P_i, in {i-1}.
    position: Vector3<T>,
    omega: Vector3<T>,
    omega_dot: Vector3<T>,
    v_c_dot: Vector3<T>,
    /// Modified DH only: F and N, computed outward.
    force: Vector3<T>,
    moment: Vector3<T>,
}

/// Reusable storage for the recursion: one allocation per robot, none per call.
#[derive(Clone, Debug)]
pub struct Workspace<T> {
    links: Vec<LinkKinematics<T>>,
    tau: Vec<T>,
}

impl<T: Scalar> Workspace<T> {
    pub fn new(n: usize) -> Self {
        let identity = LinkFrame {
            convention: super::Convention::Standard,
            cos_theta: T::one(),
            sin_theta: T::zero(),
            cos_alpha: T::one(),
            sin_alpha: T::zero(),
            a: T::zero(),
            d: T::zero(),
            twist: super::model::Twist::Zero,
        };
        let zero = LinkKinematics {
            frame: identity,
            position: Vector3::zeros(),
            omega: Vector3::zeros(),
            omega_dot: Vector3::zeros(),
            v_c_dot: Vector3::zeros(),
            force: Vector3::zeros(),
            moment: Vector3::zeros(),
        };
        Workspace { links: vec![zero; n], tau: vec![T::zero(); n] }
    }
}

/// The joint torques τ (forces for prismatic joints) for `state`.
///
/// # Panics
/// When `state` or `ws` is not sized for the robot's n joints (callers validate input first).
pub fn inverse_dynamics<'w, T: Scalar, R: Recorder<T>>(
    robot: &Robot<T>,
    state: &JointState<T>,
    ws: &'w mut Workspace<T>,
    rec: &mut R,
) -> &'w [T] {
    let n = robot.dof();
    assert!(
        state.q.len() == n && state.qd.len() == n && state.qdd.len() == n && ws.links.len() == n,
        "state and workspace must have one entry per joint ({n})"
    );
    match robot.convention {
        Convention::Standard => notes(robot, state, ws, rec),
        Convention::Modified => craig(robot, state, ws, rec),
    }
    &ws.tau
}

/// τ with a fresh workspace.
pub fn tau<T: Scalar>(robot: &Robot<T>, state: &JointState<T>) -> Vec<T> {
    let mut ws = Workspace::new(robot.dof());
    inverse_dynamics(robot, state, &mut ws, &mut ()).to_vec()
}

/// τ and every step that led to it.
pub fn trace<T: Scalar>(robot: &Robot<T>, state: &JointState<T>) -> Trace<T> {
    let mut ws = Workspace::new(robot.dof());
    let mut trace = Trace::with_capacity(robot.dof());
    trace.tau = inverse_dynamics(robot, state, &mut ws, &mut trace).to_vec();
    trace
}

/// v + s·Ẑ: only the z component changes.
fn plus_z<T: Scalar>(v: &Vector3<T>, s: &T) -> Vector3<T> {
    Vector3::new(v.x.clone(), v.y.clone(), v.z.clone() + s.clone())
}

/// v × s·Ẑ = [s v_y, −s v_x, 0].
fn cross_z<T: Scalar>(v: &Vector3<T>, s: &T) -> Vector3<T> {
    Vector3::new(v.y.clone() * s.clone(), -(v.x.clone() * s.clone()), T::zero())
}

fn z_times<T: Scalar>(s: &T) -> Vector3<T> {
    Vector3::new(T::zero(), T::zero(), s.clone())
}

fn vector<T>(
    phase: Phase,
    link: usize,
    quantity: Quantity,
    frame: usize,
    equation: Equation,
    v: &Vector3<T>,
) -> impl FnOnce() -> Step<T>
where
    T: Scalar,
{
    move || Step { phase, link, quantity, frame, equation, value: Value::Vector(v.clone()) }
}

fn torque<T: Scalar>(link: usize, frame: usize, equation: Equation, tau: &T) -> impl FnOnce() -> Step<T> {
    move || Step {
        phase: Phase::Backward,
        link,
        quantity: Quantity::Tau,
        frame,
        equation,
        value: Value::Scalar(tau.clone()),
    }
}

/// ω_0 = ω̇_0 = 0, v̇_0 = −g; the tip load (f, n) in frame `tip_frame`, as §4.4 lists them.
#[allow(clippy::type_complexity)]
fn initialize<T: Scalar, R: Recorder<T>>(
    robot: &Robot<T>,
    tip: (Vector3<T>, Vector3<T>),
    tip_frame: usize,
    rec: &mut R,
) -> ([Vector3<T>; 3], (Vector3<T>, Vector3<T>)) {
    let (omega, omega_dot, v_dot) = (Vector3::zeros(), Vector3::zeros(), -robot.gravity.clone());
    let n = robot.dof();
    rec.record(vector(Phase::Init, 0, Quantity::Omega, 0, Equation::Init(Init::Omega), &omega));
    rec.record(vector(Phase::Init, 0, Quantity::OmegaDot, 0, Equation::Init(Init::OmegaDot), &omega_dot));
    rec.record(vector(Phase::Init, 0, Quantity::VDot, 0, Equation::Init(Init::VDot), &v_dot));
    rec.record(vector(Phase::Init, n, Quantity::f, tip_frame, Equation::Init(Init::TipForce), &tip.0));
    rec.record(vector(Phase::Init, n, Quantity::n, tip_frame, Equation::Init(Init::TipMoment), &tip.1));
    ([omega, omega_dot, v_dot], tip)
}

/// The notes, §4.4: standard DH, eqs 11–23.
fn notes<T: Scalar, R: Recorder<T>>(robot: &Robot<T>, s: &JointState<T>, ws: &mut Workspace<T>, rec: &mut R) {
    use Phase::{Backward, Forward};
    // ^n f_n, ^n n_n: what the last link exerts on the environment, about the origin of {n}.
    let tip = &robot.tip;
    let load = (tip.force.clone(), &tip.moment + tip.position.cross(&tip.force));
    let ([mut omega, mut omega_dot, mut v_dot], (mut f, mut moment)) = initialize(robot, load, robot.dof(), rec);
    for (k, link) in robot.links.iter().enumerate() {
        let i = k + 1;
        let frame = LinkFrame::new(robot.convention, link, &s.q[k]);
        rec.geometry(i, || (frame.rotation(), frame.origin_in_parent()));
        // ^iR_{i-1} ^{i-1}P_i: the origin of {i} seen from {i-1}, in {i}.
        let p = frame.origin_in_child();
        let (omega_i, omega_dot_i) = match link.joint {
            JointKind::Revolute => {
                // θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁ and θ̈ᵢ ⁱ⁻¹Ẑᵢ₋₁ only touch z; ω × θ̇ Ẑ has no z.
                let (rate, acceleration) = (&s.qd[k], &s.qdd[k]);
                (
                    frame.to_child(&plus_z(&omega, rate)),
                    frame.to_child(&(plus_z(&omega_dot, acceleration) + cross_z(&omega, rate))),
                )
            }
            JointKind::Prismatic => (frame.to_child(&omega), frame.to_child(&omega_dot)),
        };
        let (eq_w, eq_wd, eq_v) = match link.joint {
            JointKind::Revolute => (11, 12, 13),
            JointKind::Prismatic => (14, 15, 16),
        };
        rec.record(vector(Forward, i, Quantity::Omega, i, Equation::Notes(eq_w), &omega_i));
        rec.record(vector(Forward, i, Quantity::OmegaDot, i, Equation::Notes(eq_wd), &omega_dot_i));
        let mut v_dot_i = frame.to_child(&v_dot) + omega_dot_i.cross(&p) + omega_i.cross(&omega_i.cross(&p));
        if link.joint == JointKind::Prismatic {
            // ⁱRᵢ₋₁ ⁱ⁻¹Ẑᵢ₋₁, the joint axis seen from {i}.
            let axis = frame.to_child(&z_times(&T::one()));
            let slide = &axis * s.qd[k].clone();
            v_dot_i += omega_i.cross(&slide) * T::from_i32(2) + axis * s.qdd[k].clone();
        }
        rec.record(vector(Forward, i, Quantity::VDot, i, Equation::Notes(eq_v), &v_dot_i));
        let v_c_dot = &v_dot_i + link.com_acceleration(&omega_i, &omega_dot_i);
        rec.record(vector(Forward, i, Quantity::VcDot, i, Equation::Notes(17), &v_c_dot));
        let slot = &mut ws.links[k];
        slot.frame = frame;
        slot.position = p;
        slot.omega.clone_from(&omega_i);
        slot.omega_dot.clone_from(&omega_dot_i);
        slot.v_c_dot = v_c_dot;
        (omega, omega_dot, v_dot) = (omega_i, omega_dot_i, v_dot_i);
    }

    for (k, link) in robot.links.iter().enumerate().rev() {
        let i = k + 1;
        let kin = &ws.links[k];
        let force = &kin.v_c_dot * link.mass.clone();
        let moment_i = link.inertia_times(&kin.omega_dot) + kin.omega.cross(&link.inertia_times(&kin.omega));
        rec.record(vector(Backward, i, Quantity::F, i, Equation::Notes(18), &force));
        rec.record(vector(Backward, i, Quantity::N, i, Equation::Notes(19), &moment_i));
        // ^iR_{i-1} ^{i-1}f_{i-1} = ^iF_i + ^if_i by (20); ^iP_{i-1} = −position.
        let f_prev_in_i = force + &f;
        // (^iP_ci − ^iP_{i-1}) × f' − ^iP_ci × ^if_i, with ^iP_{i-1} = −position.
        let levers = kin.position.cross(&f_prev_in_i) + link.com_cross(&(&f_prev_in_i - &f));
        let n_prev_in_i = moment_i + &moment + levers;
        f = kin.frame.to_parent(&f_prev_in_i);
        moment = kin.frame.to_parent(&n_prev_in_i);
        rec.record(vector(Backward, i, Quantity::f, k, Equation::Notes(20), &f));
        rec.record(vector(Backward, i, Quantity::n, k, Equation::Notes(21), &moment));
        let (tau, eq) = match link.joint {
            JointKind::Revolute => (moment[2].clone(), 22),
            JointKind::Prismatic => (f[2].clone(), 23),
        };
        rec.record(torque(i, k, Equation::Notes(eq), &tau));
        ws.tau[k] = tau;
    }
}

/// Craig §6.5: modified DH, F and N outward, f and n inward.
fn craig<T: Scalar, R: Recorder<T>>(robot: &Robot<T>, s: &JointState<T>, ws: &mut Workspace<T>, rec: &mut R) {
    use Phase::{Backward, Forward};
    // ^{n+1}f_{n+1}, ^{n+1}n_{n+1}: the tip load, in a frame {n+1} parallel to {n} at the tip position.
    let tip = &robot.tip;
    let load = (tip.force.clone(), tip.moment.clone());
    let ([mut omega, mut omega_dot, mut v_dot], (mut f, mut moment)) = initialize(robot, load, robot.dof() + 1, rec);
    for (k, link) in robot.links.iter().enumerate() {
        let i = k + 1;
        let frame = LinkFrame::new(robot.convention, link, &s.q[k]);
        let p = frame.origin_in_parent();
        rec.geometry(i, || (frame.rotation(), p.clone()));
        let carried = frame.to_child(&omega);
        let (omega_i, omega_dot_i, eqs) = match link.joint {
            JointKind::Revolute => {
                let (rate, acceleration) = (&s.qd[k], &s.qdd[k]);
                let wd = plus_z(&(frame.to_child(&omega_dot) + cross_z(&carried, rate)), acceleration);
                (plus_z(&carried, rate), wd, [Craig::OmegaRevolute, Craig::OmegaDotRevolute, Craig::VDotRevolute])
            }
            JointKind::Prismatic => (
                carried,
                frame.to_child(&omega_dot),
                [Craig::OmegaPrismatic, Craig::OmegaDotPrismatic, Craig::VDotPrismatic],
            ),
        };
        rec.record(vector(Forward, i, Quantity::Omega, i, Equation::Craig(eqs[0]), &omega_i));
        rec.record(vector(Forward, i, Quantity::OmegaDot, i, Equation::Craig(eqs[1]), &omega_dot_i));
        let mut v_dot_i = frame.to_child(&(omega_dot.cross(&p) + omega.cross(&omega.cross(&p)) + &v_dot));
        if link.joint == JointKind::Prismatic {
            v_dot_i += cross_z(&omega_i, &s.qd[k]) * T::from_i32(2) + z_times(&s.qdd[k]);
        }
        rec.record(vector(Forward, i, Quantity::VDot, i, Equation::Craig(eqs[2]), &v_dot_i));
        let v_c_dot = link.com_acceleration(&omega_i, &omega_dot_i) + &v_dot_i;
        rec.record(vector(Forward, i, Quantity::VcDot, i, Equation::Craig(Craig::VcDot), &v_c_dot));
        let force = &v_c_dot * link.mass.clone();
        let moment = link.inertia_times(&omega_dot_i) + omega_i.cross(&link.inertia_times(&omega_i));
        rec.record(vector(Forward, i, Quantity::F, i, Equation::Craig(Craig::Force), &force));
        rec.record(vector(Forward, i, Quantity::N, i, Equation::Craig(Craig::Moment), &moment));
        let slot = &mut ws.links[k];
        slot.frame = frame;
        slot.position = p;
        slot.force = force;
        slot.moment = moment;
        (omega, omega_dot, v_dot) = (omega_i, omega_dot_i, v_dot_i);
    }

    let mut next_position = tip.position.clone();
    for (k, link) in robot.links.iter().enumerate().rev() {
        let i = k + 1;
        // ^iR_{i+1} ^{i+1}f_{i+1}; frame {n+1} is parallel to {n}.
        let (f_next, n_next) = match ws.links.get(k + 1) {
            Some(next) => (next.frame.to_parent(&f), next.frame.to_parent(&moment)),
            None => (f.clone(), moment.clone()),
        };
        let kin = &ws.links[k];
        f = &f_next + &kin.force;
        moment = &kin.moment + n_next + link.com_cross(&kin.force) + next_position.cross(&f_next);
        rec.record(vector(Backward, i, Quantity::f, i, Equation::Craig(Craig::ForceBalance), &f));
        rec.record(vector(Backward, i, Quantity::n, i, Equation::Craig(Craig::MomentBalance), &moment));
        let (tau, eq) = match link.joint {
            JointKind::Revolute => (moment[2].clone(), Craig::TauRevolute),
            JointKind::Prismatic => (f[2].clone(), Craig::TauPrismatic),
        };
        rec.record(torque(i, i, Equation::Craig(eq), &tau));
        ws.tau[k] = tau;
        next_position.clone_from(&kin.position);
    }
}
