//! The recursive Newton–Euler iterations, written once for every scalar and recorder.
//!
//! Standard DH follows the notes (§4.4, eqs 11–23); modified DH follows Craig's
//! iterative algorithm (§6.5), with F and N computed outward. Both start from
//! ω_0 = ω̇_0 = 0 and v̇_0 = −g, and both take the tip load from [`Tip`](super::Tip).

use super::dh::LinkFrame;
use super::equation::{Init, Law};
use super::mistake::Mistake;
use super::{
    Convention, Equation, JointKind, JointState, Phase, Quantity, Recorder, Robot, Scalar, Step, Trace, Value,
};
use nalgebra::{Matrix3, Vector3};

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
    /// Room for an `n`-link arm, allocated once.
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
    run::<T, R, { Mistake::None as u8 }>(robot, state, ws, rec)
}

/// [`inverse_dynamics`] with `mistake` made on purpose (the checker names misconceptions
/// by comparing an answer with these runs). `Mistake::None` is the right recursion.
///
/// # Panics
/// As [`inverse_dynamics`].
pub fn inverse_dynamics_with<'w, T: Scalar, R: Recorder<T>>(
    robot: &Robot<T>,
    state: &JointState<T>,
    ws: &'w mut Workspace<T>,
    rec: &mut R,
    mistake: Mistake,
) -> &'w [T] {
    match mistake {
        Mistake::None => run::<T, R, { Mistake::None as u8 }>(robot, state, ws, rec),
        Mistake::BaseAxis => run::<T, R, { Mistake::BaseAxis as u8 }>(robot, state, ws, rec),
        Mistake::MixedFrames => run::<T, R, { Mistake::MixedFrames as u8 }>(robot, state, ws, rec),
        Mistake::OmegaZeroInEuler => run::<T, R, { Mistake::OmegaZeroInEuler as u8 }>(robot, state, ws, rec),
        Mistake::TipSign => run::<T, R, { Mistake::TipSign as u8 }>(robot, state, ws, rec),
        Mistake::NoPrismaticCoriolis => run::<T, R, { Mistake::NoPrismaticCoriolis as u8 }>(robot, state, ws, rec),
        Mistake::GravitySign => run::<T, R, { Mistake::GravitySign as u8 }>(robot, state, ws, rec),
        Mistake::NoGravity => run::<T, R, { Mistake::NoGravity as u8 }>(robot, state, ws, rec),
        Mistake::ComFrame => run::<T, R, { Mistake::ComFrame as u8 }>(robot, state, ws, rec),
        Mistake::InertiaAboutJoint => run::<T, R, { Mistake::InertiaAboutJoint as u8 }>(robot, state, ws, rec),
        Mistake::NoOmegaCrossAxis => run::<T, R, { Mistake::NoOmegaCrossAxis as u8 }>(robot, state, ws, rec),
    }
}

/// The recursion with the mistake whose code is `M` (`Mistake::None as u8`: none).
fn run<'w, T: Scalar, R: Recorder<T>, const M: u8>(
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
        Convention::Standard => standard_dh::<T, R, M>(robot, state, ws, rec),
        Convention::Modified => modified_dh::<T, R, M>(robot, state, ws, rec),
    }
    &ws.tau
}

/// τ with a fresh workspace.
pub fn tau<T: Scalar>(robot: &Robot<T>, state: &JointState<T>) -> Vec<T> {
    tau_with(robot, state, Mistake::None)
}

/// τ with a fresh workspace and `mistake` made.
pub fn tau_with<T: Scalar>(robot: &Robot<T>, state: &JointState<T>, mistake: Mistake) -> Vec<T> {
    let mut ws = Workspace::new(robot.dof());
    inverse_dynamics_with(robot, state, &mut ws, &mut (), mistake).to_vec()
}

/// τ and every step that led to it.
pub fn trace<T: Scalar>(robot: &Robot<T>, state: &JointState<T>) -> Trace<T> {
    trace_with(robot, state, Mistake::None)
}

/// τ and every step, with `mistake` made.
pub fn trace_with<T: Scalar>(robot: &Robot<T>, state: &JointState<T>, mistake: Mistake) -> Trace<T> {
    let mut ws = Workspace::new(robot.dof());
    let mut trace = Trace::with_capacity(robot.dof());
    trace.tau = inverse_dynamics_with(robot, state, &mut ws, &mut trace, mistake).to_vec();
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
#[expect(clippy::type_complexity, reason = "the four initial vectors, named at the one call")]
fn initialize<T: Scalar, R: Recorder<T>, const M: u8>(
    robot: &Robot<T>,
    tip: (Vector3<T>, Vector3<T>),
    tip_frame: usize,
    rec: &mut R,
) -> ([Vector3<T>; 3], (Vector3<T>, Vector3<T>)) {
    let v_dot = if Mistake::GravitySign.is(M) {
        robot.gravity.clone()
    } else if Mistake::NoGravity.is(M) {
        Vector3::zeros()
    } else {
        -robot.gravity.clone()
    };
    let tip = if Mistake::TipSign.is(M) { (-tip.0, -tip.1) } else { tip };
    let (omega, omega_dot) = (Vector3::zeros(), Vector3::zeros());
    let n = robot.dof();
    rec.record(vector(Phase::Init, 0, Quantity::Omega, 0, Equation::Init(Init::Omega), &omega));
    rec.record(vector(Phase::Init, 0, Quantity::OmegaDot, 0, Equation::Init(Init::OmegaDot), &omega_dot));
    rec.record(vector(Phase::Init, 0, Quantity::VDot, 0, Equation::Init(Init::VDot), &v_dot));
    rec.record(vector(Phase::Init, n, Quantity::f, tip_frame, Equation::Init(Init::TipForce), &tip.0));
    rec.record(vector(Phase::Init, n, Quantity::n, tip_frame, Equation::Init(Init::TipMoment), &tip.1));
    ([omega, omega_dot, v_dot], tip)
}

/// Mistaken runs only: the base axis ⁰Ẑ₀ carried into the frame of the joint.
struct Slips<T> {
    /// ⁰Ẑ₀ written in the current frame ({i−1} standard before link i, {i} modified after).
    base_axis: Vector3<T>,
}

impl<T: Scalar> Slips<T> {
    fn new() -> Self {
        Slips { base_axis: z_times(&T::one()) }
    }
}

/// ⁰Rᵢ v for a vector of {i}: through every frame of links i, i−1, …, 1.
fn to_base<T: Scalar>(links: &[LinkKinematics<T>], last: &LinkFrame<T>, v: &Vector3<T>) -> Vector3<T> {
    links.iter().rev().fold(last.to_parent(v), |acc, l| l.frame.to_parent(&acc))
}

/// c + m (r·r E − r rᵀ): an inertia about the centre of mass moved to a point at −r from it.
fn parallel_axes<T: Scalar>(inertia: &Matrix3<T>, mass: &T, r: &Vector3<T>) -> Matrix3<T> {
    let r2 = r.dot(r);
    inertia + (Matrix3::identity() * r2 - r * r.transpose()) * mass.clone()
}

/// ω̇ × p_c + ω × (ω × p_c) for a centre of mass at `p_c`.
fn com_acceleration_at<T: Scalar>(p_c: &Vector3<T>, omega: &Vector3<T>, omega_dot: &Vector3<T>) -> Vector3<T> {
    omega_dot.cross(p_c) + omega.cross(&omega.cross(p_c))
}

/// The notes, §4.4: standard DH, eqs 11–23.
fn standard_dh<T: Scalar, R: Recorder<T>, const M: u8>(
    robot: &Robot<T>,
    s: &JointState<T>,
    ws: &mut Workspace<T>,
    rec: &mut R,
) {
    use Phase::{Backward, Forward};
    // ^n f_n, ^n n_n: what the last link exerts on the environment, about the origin of {n}.
    let tip = &robot.tip;
    let load = (tip.force.clone(), &tip.moment + tip.position.cross(&tip.force));
    let ([mut omega, mut omega_dot, mut v_dot], (mut f, mut moment)) =
        initialize::<T, R, M>(robot, load, robot.dof(), rec);
    let mut slips = (M != Mistake::None as u8).then(Slips::new);
    for (k, link) in robot.links.iter().enumerate() {
        let i = k + 1;
        let frame = LinkFrame::new(robot.convention, link, &s.q[k]);
        rec.geometry(i, || (frame.rotation(), frame.origin_in_parent()));
        // ^iR_{i-1} ^{i-1}P_i: the origin of {i} seen from {i-1}, in {i}.
        let p = frame.origin_in_child();
        let (omega_i, omega_dot_i) = match (link.joint(), &mut slips) {
            (JointKind::Revolute, Some(slips)) if Mistake::BaseAxis.is(M) => {
                // θ̇ᵢ ⁰Ẑ₀ written in {i−1}: the slip of (11), (12).
                let axis = slips.base_axis.clone();
                let (rate, acceleration) = (&axis * s.qd[k].clone(), &axis * s.qdd[k].clone());
                (frame.to_child(&(&omega + &rate)), frame.to_child(&(&omega_dot + acceleration + omega.cross(&rate))))
            }
            (JointKind::Revolute, _) => {
                // θ̇ᵢ ⁱ⁻¹Ẑᵢ₋₁ and θ̈ᵢ ⁱ⁻¹Ẑᵢ₋₁ only touch z; ω × θ̇ Ẑ has no z.
                let (rate, acceleration) = (&s.qd[k], &s.qdd[k]);
                let spin = if Mistake::NoOmegaCrossAxis.is(M) { z_times(&T::zero()) } else { cross_z(&omega, rate) };
                (frame.to_child(&plus_z(&omega, rate)), frame.to_child(&(plus_z(&omega_dot, acceleration) + spin)))
            }
            (JointKind::Prismatic, _) => (frame.to_child(&omega), frame.to_child(&omega_dot)),
        };
        if let Some(slips) = &mut slips {
            slips.base_axis = frame.to_child(&slips.base_axis);
        }
        let (eq_w, eq_wd, eq_v) = match link.joint() {
            JointKind::Revolute => (Law::OmegaRevolute, Law::OmegaDotRevolute, Law::VDotRevolute),
            JointKind::Prismatic => (Law::OmegaPrismatic, Law::OmegaDotPrismatic, Law::VDotPrismatic),
        };
        rec.record(vector(Forward, i, Quantity::Omega, i, Equation::Notes(eq_w), &omega_i));
        rec.record(vector(Forward, i, Quantity::OmegaDot, i, Equation::Notes(eq_wd), &omega_dot_i));
        let mut v_dot_i = if Mistake::MixedFrames.is(M) {
            // ⁱ⁻¹ω̇ᵢ × ⁱRᵢ₋₁ ⁱ⁻¹Pᵢ + ⁱ⁻¹ωᵢ × (ⁱ⁻¹ωᵢ × ⁱRᵢ₋₁ ⁱ⁻¹Pᵢ), then into {i}.
            let (w, wd) = (frame.to_parent(&omega_i), frame.to_parent(&omega_dot_i));
            frame.to_child(&(&v_dot + com_acceleration_at(&p, &w, &wd)))
        } else {
            frame.to_child(&v_dot) + omega_dot_i.cross(&p) + omega_i.cross(&omega_i.cross(&p))
        };
        if link.joint() == JointKind::Prismatic {
            // ⁱRᵢ₋₁ ⁱ⁻¹Ẑᵢ₋₁, the joint axis seen from {i}.
            let axis = frame.to_child(&z_times(&T::one()));
            if !Mistake::NoPrismaticCoriolis.is(M) {
                let slide = &axis * s.qd[k].clone();
                v_dot_i += omega_i.cross(&slide) * T::from_i32(2);
            }
            v_dot_i += axis * s.qdd[k].clone();
        }
        rec.record(vector(Forward, i, Quantity::VDot, i, Equation::Notes(eq_v), &v_dot_i));
        let v_c_dot = if Mistake::ComFrame.is(M) {
            &v_dot_i + com_acceleration_at(&(link.p_c() + &p), &omega_i, &omega_dot_i)
        } else {
            &v_dot_i + link.com_acceleration(&omega_i, &omega_dot_i)
        };
        rec.record(vector(Forward, i, Quantity::VcDot, i, Equation::Notes(Law::VcDot), &v_c_dot));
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
        let force = &kin.v_c_dot * link.mass().clone();
        let moment_i = if Mistake::OmegaZeroInEuler.is(M) {
            let omega_0 = to_base(&ws.links[..k], &kin.frame, &kin.omega);
            link.inertia_times(&kin.omega_dot) + omega_0.cross(&link.inertia_times(&kin.omega))
        } else if Mistake::InertiaAboutJoint.is(M) {
            let about_joint = parallel_axes(link.inertia(), link.mass(), &(link.p_c() + &kin.position));
            &about_joint * &kin.omega_dot + kin.omega.cross(&(&about_joint * &kin.omega))
        } else {
            link.inertia_times(&kin.omega_dot) + kin.omega.cross(&link.inertia_times(&kin.omega))
        };
        rec.record(vector(Backward, i, Quantity::F, i, Equation::Notes(Law::Force), &force));
        rec.record(vector(Backward, i, Quantity::N, i, Equation::Notes(Law::Moment), &moment_i));
        // ^iR_{i-1} ^{i-1}f_{i-1} = ^iF_i + ^if_i by (20); ^iP_{i-1} = −position.
        let f_prev_in_i = force + &f;
        // (^iP_ci − ^iP_{i-1}) × f' − ^iP_ci × ^if_i, with ^iP_{i-1} = −position.
        let com_lever = if Mistake::ComFrame.is(M) {
            (link.p_c() + &kin.position).cross(&(&f_prev_in_i - &f))
        } else {
            link.com_cross(&(&f_prev_in_i - &f))
        };
        let levers = kin.position.cross(&f_prev_in_i) + com_lever;
        let n_prev_in_i = moment_i + &moment + levers;
        f = kin.frame.to_parent(&f_prev_in_i);
        moment = kin.frame.to_parent(&n_prev_in_i);
        rec.record(vector(Backward, i, Quantity::f, k, Equation::Notes(Law::ForceBalance), &f));
        rec.record(vector(Backward, i, Quantity::n, k, Equation::Notes(Law::MomentBalance), &moment));
        let (tau, eq) = match link.joint() {
            JointKind::Revolute => (moment[2].clone(), Law::TauRevolute),
            JointKind::Prismatic => (f[2].clone(), Law::TauPrismatic),
        };
        rec.record(torque(i, k, Equation::Notes(eq), &tau));
        ws.tau[k] = tau;
    }
}

/// Craig §6.5: modified DH, F and N outward, f and n inward.
fn modified_dh<T: Scalar, R: Recorder<T>, const M: u8>(
    robot: &Robot<T>,
    s: &JointState<T>,
    ws: &mut Workspace<T>,
    rec: &mut R,
) {
    use Phase::{Backward, Forward};
    // ^{n+1}f_{n+1}, ^{n+1}n_{n+1}: the tip load, in a frame {n+1} parallel to {n} at the tip position.
    let tip = &robot.tip;
    let load = (tip.force.clone(), tip.moment.clone());
    let ([mut omega, mut omega_dot, mut v_dot], (mut f, mut moment)) =
        initialize::<T, R, M>(robot, load, robot.dof() + 1, rec);
    let mut slips = (M != Mistake::None as u8).then(Slips::new);
    for (k, link) in robot.links.iter().enumerate() {
        let i = k + 1;
        let frame = LinkFrame::new(robot.convention, link, &s.q[k]);
        let p = frame.origin_in_parent();
        rec.geometry(i, || (frame.rotation(), p.clone()));
        let carried = frame.to_child(&omega);
        if let Some(slips) = &mut slips {
            slips.base_axis = frame.to_child(&slips.base_axis);
        }
        let (omega_i, omega_dot_i, eqs) = match (link.joint(), &slips) {
            (JointKind::Revolute, Some(slips)) if Mistake::BaseAxis.is(M) => {
                // θ̇ᵢ ⁰Ẑ₀ written in {i} in place of θ̇ᵢ ⁱẐᵢ.
                let rate = &slips.base_axis * s.qd[k].clone();
                let wd = frame.to_child(&omega_dot) + carried.cross(&rate) + &slips.base_axis * s.qdd[k].clone();
                (carried + rate, wd, [Law::OmegaRevolute, Law::OmegaDotRevolute, Law::VDotRevolute])
            }
            (JointKind::Revolute, _) => {
                let (rate, acceleration) = (&s.qd[k], &s.qdd[k]);
                let spin = if Mistake::NoOmegaCrossAxis.is(M) { z_times(&T::zero()) } else { cross_z(&carried, rate) };
                let wd = plus_z(&(frame.to_child(&omega_dot) + spin), acceleration);
                (plus_z(&carried, rate), wd, [Law::OmegaRevolute, Law::OmegaDotRevolute, Law::VDotRevolute])
            }
            (JointKind::Prismatic, _) => {
                (carried, frame.to_child(&omega_dot), [Law::OmegaPrismatic, Law::OmegaDotPrismatic, Law::VDotPrismatic])
            }
        };
        rec.record(vector(Forward, i, Quantity::Omega, i, Equation::Craig(eqs[0]), &omega_i));
        rec.record(vector(Forward, i, Quantity::OmegaDot, i, Equation::Craig(eqs[1]), &omega_dot_i));
        // The lever ⁱ⁻¹Pᵢ, or (slip) its components in {i} read as if in {i−1}.
        let lever = if Mistake::MixedFrames.is(M) { frame.to_child(&p) } else { p.clone() };
        let mut v_dot_i = frame.to_child(&(omega_dot.cross(&lever) + omega.cross(&omega.cross(&lever)) + &v_dot));
        if link.joint() == JointKind::Prismatic {
            if !Mistake::NoPrismaticCoriolis.is(M) {
                v_dot_i += cross_z(&omega_i, &s.qd[k]) * T::from_i32(2);
            }
            v_dot_i += z_times(&s.qdd[k]);
        }
        rec.record(vector(Forward, i, Quantity::VDot, i, Equation::Craig(eqs[2]), &v_dot_i));
        // The centre of mass, or (slip) measured from the next joint: ⁱP_ci − ⁱP_{i+1}.
        let misplaced_com = || {
            let next = robot.links.get(k + 1).map_or_else(
                || robot.tip.position.clone(),
                |l| LinkFrame::new(robot.convention, l, &s.q[k + 1]).origin_in_parent(),
            );
            link.p_c() - next
        };
        let v_c_dot = if Mistake::ComFrame.is(M) {
            com_acceleration_at(&misplaced_com(), &omega_i, &omega_dot_i) + &v_dot_i
        } else {
            link.com_acceleration(&omega_i, &omega_dot_i) + &v_dot_i
        };
        rec.record(vector(Forward, i, Quantity::VcDot, i, Equation::Craig(Law::VcDot), &v_c_dot));
        let force = &v_c_dot * link.mass().clone();
        let moment = if Mistake::OmegaZeroInEuler.is(M) {
            let omega_0 = to_base(&ws.links[..k], &frame, &omega_i);
            link.inertia_times(&omega_dot_i) + omega_0.cross(&link.inertia_times(&omega_i))
        } else if Mistake::InertiaAboutJoint.is(M) {
            let about_joint = parallel_axes(link.inertia(), link.mass(), link.p_c());
            &about_joint * &omega_dot_i + omega_i.cross(&(&about_joint * &omega_i))
        } else {
            link.inertia_times(&omega_dot_i) + omega_i.cross(&link.inertia_times(&omega_i))
        };
        rec.record(vector(Forward, i, Quantity::F, i, Equation::Craig(Law::Force), &force));
        rec.record(vector(Forward, i, Quantity::N, i, Equation::Craig(Law::Moment), &moment));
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
        // ⁱP_ci × ⁱFᵢ (slip: ⁱP_ci − ⁱP_{i+1}, the centre of mass measured from the next joint).
        let com_lever = if Mistake::ComFrame.is(M) {
            (link.p_c() - &next_position).cross(&kin.force)
        } else {
            link.com_cross(&kin.force)
        };
        moment = &kin.moment + n_next + com_lever + next_position.cross(&f_next);
        rec.record(vector(Backward, i, Quantity::f, i, Equation::Craig(Law::ForceBalance), &f));
        rec.record(vector(Backward, i, Quantity::n, i, Equation::Craig(Law::MomentBalance), &moment));
        let (tau, eq) = match link.joint() {
            JointKind::Revolute => (moment[2].clone(), Law::TauRevolute),
            JointKind::Prismatic => (f[2].clone(), Law::TauPrismatic),
        };
        rec.record(torque(i, i, Equation::Craig(eq), &tau));
        ws.tau[k] = tau;
        next_position.clone_from(&kin.position);
    }
}
