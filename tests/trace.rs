//! The numeric trace of the Stanford arm at its default state: a snapshot of every
//! quantity in every frame for the eye; its numbers asserted against forward kinematics
//! (angular velocities, the mass matrix, the gravity gradient), not against the recursion.

mod common;

use common::snapshot;
use nalgebra::DVector;
use nelab::dynamics::kinematics::{frames, jacobian, mass_matrix, potential_energy};
use nelab::dynamics::{JointState, Quantity, Value, tau, trace};
use nelab::report::{Run, table};
use nelab::robot::resolve;

#[test]
fn stanford_trace_snapshot_and_its_numbers() {
    let model = resolve("stanford").expect("bundled");
    let robot = model.numeric();
    let state = model.default_state();
    let result = trace(&robot, &state);
    let run = Run { model: &model, robot: &robot, state: &state, trace: &result };
    snapshot("trace_stanford", &table(&run, nelab::i18n::Lang::En));

    // ^iω_i = ^0R_iᵀ J_ω q̇ (Jacobian from forward kinematics).
    let poses = frames(&robot, &state.q);
    for i in 1..=robot.dof() {
        let (_, jw) = jacobian(&robot, &poses, i, &poses[i].origin);
        let omega_base = &jw * DVector::from_column_slice(&state.qd);
        let expected =
            poses[i].rotation.transpose() * nalgebra::Vector3::new(omega_base[0], omega_base[1], omega_base[2]);
        let Some(Value::Vector(shown)) = result.get(Quantity::Omega, i).map(|s| s.value.clone()) else {
            panic!("ω{i} missing")
        };
        assert!((shown - expected).norm() < 1e-12, "ω{i}: trace {shown:?} vs kinematics {expected:?}");
    }
    // τ(q, q̇, q̈) − τ(q, q̇, 0) = M(q) q̈.
    let no_acceleration = JointState { qdd: vec![0.0; 6], ..state.clone() };
    let difference: Vec<f64> = result.tau.iter().zip(tau(&robot, &no_acceleration)).map(|(a, b)| a - b).collect();
    let inertial = mass_matrix(&robot, &state.q) * DVector::from_column_slice(&state.qdd);
    for k in 0..6 {
        assert!(
            (difference[k] - inertial[k]).abs() < 1e-9 * inertial[k].abs().max(1.0),
            "joint {}: {} vs M q̈ {}",
            k + 1,
            difference[k],
            inertial[k]
        );
    }
    // τ(q, 0, 0) = ∂V/∂q by central differences.
    let at_rest = tau(&robot, &JointState { q: state.q.clone(), ..JointState::zeros(6) });
    for k in 0..6 {
        let h = 1e-6;
        let (mut plus, mut minus) = (state.q.clone(), state.q.clone());
        plus[k] += h;
        minus[k] -= h;
        let gradient = (potential_energy(&robot, &plus) - potential_energy(&robot, &minus)) / (2.0 * h);
        assert!(
            (at_rest[k] - gradient).abs() < 1e-6 * gradient.abs().max(1.0),
            "joint {}: {} vs ∂V/∂q {}",
            k + 1,
            at_rest[k],
            gradient
        );
    }
}

#[test]
fn steps_are_found_by_their_id() {
    use nelab::dynamics::{Phase, StepId};
    // Craig's form: the tip load is an initial value of link n, expressed in frame n + 1.
    let model = resolve("planar2r-mdh").expect("bundled");
    let (robot, state) = (model.numeric(), model.default_state());
    let result = trace(&robot, &state);
    let id = |phase, link, quantity| StepId { phase, link, quantity };
    let tip = result.position(id(Phase::Init, 2, Quantity::f)).expect("the tip force");
    assert_eq!(result.steps[tip].id(), id(Phase::Init, 2, Quantity::f));
    assert_eq!(result.steps[tip].value, Value::Vector(robot.tip.force));
    assert_eq!(result.position(id(Phase::Init, 0, Quantity::f)), Some(tip), "an initial value by its quantity alone");
    assert_eq!(result.position_in_frame(Quantity::f, 3), Some(tip), "³f₃ is the tip's");
    assert_eq!(result.position(id(Phase::Forward, 3, Quantity::Omega)), None, "two links: no ω₃");
    for i in 1..=2 {
        let k = result.position(id(Phase::Backward, i, Quantity::Tau)).expect("τᵢ");
        assert_eq!(result.get(Quantity::Tau, i), Some(&result.steps[k]));
        assert_eq!(result.steps[k].value, Value::Scalar(result.tau[i - 1]));
        // Just after f₁ is computed, the latest f is f₁ and the latest n is link 2's.
        let f = result.position(id(Phase::Backward, i, Quantity::f)).expect("fᵢ");
        assert_eq!(result.latest(Quantity::f, f).map(|s| s.link), Some(i));
        assert_eq!(
            result.latest(Quantity::n, f).map(|s| (s.phase, s.link)),
            Some((Phase::Backward, i + 1)).filter(|_| i < 2).or(Some((Phase::Init, 2)))
        );
    }
}
