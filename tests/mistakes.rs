//! The mistaken recursions (`Mistake`), each against a derivation that does not use the switch:
//! textbook closed forms with the slip made by hand (Craig Ex. 6.6 with g → −g, Spong's elbow
//! arm with the centre of mass or the inertia moved), the right recursion on a robot whose data
//! carry the slip (tip load negated), and vectors worked out on paper (stanford-rrp's ²ω₂ about
//! ⁰Ẑ₀, planar2r's ²v̇₂ with the mixed lever arm, ⁰ω₂ from forward kinematics).

mod common;

use common::{Rng, assert_close, bundled_cases, craig_example_6_6, random_state, show_state, spong_planar_elbow};
use nalgebra::Vector3;
use nelab::dynamics::kinematics::frames;
use nelab::dynamics::{JointState, Mistake, Quantity, Robot, Trace, Value, tau, tau_with, trace, trace_with};
use nelab::robot::{RobotModel, resolve};
use std::f64::consts::PI;

const REL: f64 = 1e-10;
const STATES: usize = 40;

fn model(id: &str) -> RobotModel {
    resolve(id).unwrap_or_else(|e| panic!("bundled robot {id} does not load: {e:?}"))
}

fn states(seed: u64, n: usize) -> Vec<JointState<f64>> {
    let mut rng = Rng::new(seed);
    (0..STATES).map(|_| random_state(&mut rng, &vec![(-PI, PI); n])).collect()
}

/// The vector quantity `q` of `trace` written in frame `frame`.
fn vector(trace: &Trace<f64>, q: Quantity, frame: usize) -> Vector3<f64> {
    match trace.steps.iter().find(|s| s.quantity == q && s.frame == frame).map(|s| &s.value) {
        Some(Value::Vector(v)) => *v,
        other => panic!("no vector {q:?} in {{{frame}}}: {other:?}"),
    }
}

/// Craig Ex. 6.6 with planar2r's data and the gravity constant `g` as given.
fn craig_6_6(g: f64, s: &JointState<f64>) -> [f64; 2] {
    craig_example_6_6(1.0, 0.8, 2.0, 1.5, g, s)
}

/// Spong's planar elbow arm, (l1, lc1, lc2, m1, m2, I1, I2) and g (l2 does not enter τ).
fn spong(p: [f64; 7], g: f64, s: &JointState<f64>) -> [f64; 2] {
    let [l1, lc1, lc2, m1, m2, i1, i2] = p;
    spong_planar_elbow(&[l1, 1.0, lc1, lc2, m1, m2, i1, i2], g, s)
}

/// planar2r-rods' defaults: l1 = l2 = 1, lc = 0.5, m = 1, I = 1/12.
const RODS: [f64; 7] = [1.0, 0.5, 0.5, 1.0, 1.0, 1.0 / 12.0, 1.0 / 12.0];

#[test]
fn none_is_the_right_recursion_on_every_bundled_robot() {
    let mut rng = Rng::new(1);
    for case in bundled_cases() {
        let s = random_state(&mut rng, &case.ranges);
        assert_eq!(tau_with(&case.robot, &s, Mistake::None), tau(&case.robot, &s), "{}", case.name);
    }
}

#[test]
fn gravity_sign_and_no_gravity_are_craig_6_6_with_g_negated_and_zero() {
    for id in ["planar2r", "planar2r-mdh"] {
        let robot = model(id).numeric();
        for s in states(66, 2) {
            let what = || format!("{id}\n  {}", show_state(&s));
            assert_close(&tau_with(&robot, &s, Mistake::GravitySign), &craig_6_6(-9.81, &s), REL, what);
            assert_close(&tau_with(&robot, &s, Mistake::NoGravity), &craig_6_6(0.0, &s), REL, what);
        }
    }
}

#[test]
fn tip_sign_is_the_tip_load_negated() {
    let mut rng = Rng::new(7);
    for case in bundled_cases() {
        let mut robot: Robot<f64> = case.robot.clone();
        robot.tip.force = rng.vector3(-10.0, 10.0);
        robot.tip.moment = rng.vector3(-3.0, 3.0);
        robot.tip.position = rng.vector3(-0.5, 0.5);
        let mut negated = robot.clone();
        negated.tip.force = -robot.tip.force;
        negated.tip.moment = -robot.tip.moment;
        let s = random_state(&mut rng, &case.ranges);
        assert_close(&tau_with(&robot, &s, Mistake::TipSign), &tau(&negated, &s), REL, || case.name.clone());
    }
}

#[test]
fn tip_sign_on_the_horizontal_arm_at_rest_lowers_tau2_by_the_load() {
    // planar2r horizontal at rest, the gripper pushing 10 N up: τ₂ = m₂ l₂ g ± l₂ · 10.
    let mut robot = model("planar2r").numeric();
    robot.tip.force = Vector3::new(0.0, 10.0, 0.0);
    let s = JointState::zeros(2);
    let (right, wrong) = (tau(&robot, &s), tau_with(&robot, &s, Mistake::TipSign));
    assert_close(&[right[1], wrong[1]], &[1.5 * 0.8 * 9.81 + 8.0, 1.5 * 0.8 * 9.81 - 8.0], REL, || "τ₂".into());
}

#[test]
fn com_frame_is_spong_with_the_centre_of_mass_a_link_length_further() {
    // ^iP_ci read from joint i: [lc_i, 0, 0] in {i}, i.e. lc_i + l_i from the joint.
    let robot = model("planar2r-rods").numeric();
    let [l1, lc1, lc2, m1, m2, i1, i2] = RODS;
    for s in states(8, 2) {
        let expected = spong([l1, l1 + lc1, 1.0 + lc2, m1, m2, i1, i2], 9.81, &s);
        assert_close(&tau_with(&robot, &s, Mistake::ComFrame), &expected, REL, || show_state(&s));
    }
}

#[test]
fn inertia_about_the_joint_is_spong_with_i_plus_m_lc_squared() {
    let robot = model("planar2r-rods").numeric();
    let [l1, lc1, lc2, m1, m2, i1, i2] = RODS;
    for s in states(9, 2) {
        let expected = spong([l1, lc1, lc2, m1, m2, i1 + m1 * lc1 * lc1, i2 + m2 * lc2 * lc2], 9.81, &s);
        assert_close(&tau_with(&robot, &s, Mistake::InertiaAboutJoint), &expected, REL, || show_state(&s));
    }
}

#[test]
fn no_prismatic_coriolis_drops_2_m3_r_qd1_qd3_from_the_cylindrical_tau1() {
    // Link 3 slides radially at ḋ₃ while the column turns at θ̇₁: the Coriolis acceleration
    // 2 θ̇₁ ḋ₃ is tangential, so only τ₁ loses m₃ (d₃ − lc₃) · 2 θ̇₁ ḋ₃.
    let m = model("cylindrical");
    let robot = m.numeric();
    let (m3, lc3) = (m.parameter("m3").unwrap(), m.parameter("lc3").unwrap());
    for s in states(5, 3) {
        let (right, wrong) = (tau(&robot, &s), tau_with(&robot, &s, Mistake::NoPrismaticCoriolis));
        let lost = 2.0 * m3 * (s.q[2] - lc3) * s.qd[0] * s.qd[2];
        assert_close(&[right[0] - wrong[0], right[1] - wrong[1], right[2] - wrong[2]], &[lost, 0.0, 0.0], 1e-9, || {
            show_state(&s)
        });
    }
}

#[test]
fn base_axis_turns_stanford_joint_2_about_the_vertical() {
    // ²ω₂ = ²R₁ (¹ω₁ + θ̇₂ ¹R₀ ⁰Ẑ₀) = [−s₂ (θ̇₁ + θ̇₂), 0, c₂ (θ̇₁ + θ̇₂)] with ¹R₀ ⁰Ẑ₀ = [0, −1, 0].
    let robot = model("stanford-rrp").numeric();
    for s in states(11, 3) {
        let w = s.qd[0] + s.qd[1];
        let expected = [-s.q[1].sin() * w, 0.0, s.q[1].cos() * w];
        let got = vector(&trace_with(&robot, &s, Mistake::BaseAxis), Quantity::Omega, 2);
        assert_close(got.as_slice(), &expected, REL, || show_state(&s));
        let right = vector(&trace(&robot, &s), Quantity::Omega, 2);
        let expected = [-s.q[1].sin() * s.qd[0], s.qd[1], s.q[1].cos() * s.qd[0]];
        assert_close(right.as_slice(), &expected, REL, || show_state(&s));
    }
}

#[test]
fn slips_that_need_non_parallel_axes_change_nothing_on_planar_arms() {
    // Every z axis of a planar arm is ⁰Ẑ₀, and ⁰ωᵢ = ⁱωᵢ: these slips give the right τ there.
    for id in ["planar2r", "planar2r-mdh", "planar2r-rods", "planar3r"] {
        let robot = model(id).numeric();
        for s in states(12, robot.dof()) {
            for mistake in [Mistake::BaseAxis, Mistake::OmegaZeroInEuler, Mistake::NoPrismaticCoriolis] {
                assert_close(&tau_with(&robot, &s, mistake), &tau(&robot, &s), REL, || format!("{id} {mistake:?}"));
            }
        }
    }
}

/// What the mixed lever arm adds to ⁱv̇ᵢ of a planar link of length `l` turning at (w, ẇ) with
/// joint angle θ: ⁱRᵢ₋₁ (ω̇ × [l, 0, 0] + ω × (ω × [l, 0, 0])) − [−l w², l ẇ] (the right lever
/// ⁱ⁻¹Pᵢ = [l c, l s, 0] gives [−l w², l ẇ] in {i}).
fn mixed_lever_error(l: f64, w: f64, wd: f64, theta: f64) -> [f64; 2] {
    let (s, c) = theta.sin_cos();
    [l * w * w * (1.0 - c) + s * l * wd, l * wd * (c - 1.0) + s * l * w * w]
}

#[test]
fn mixed_frames_put_planar2r_tangential_terms_along_the_previous_link() {
    // The slip at link 1 (carried into {2} by ²R₁ = Rz(θ₂)ᵀ) plus the slip at link 2.
    let robot = model("planar2r").numeric();
    let (l1, l2) = (1.0, 0.8);
    for s in states(13, 2) {
        let e1 = mixed_lever_error(l1, s.qd[0], s.qdd[0], s.q[0]);
        let e2 = mixed_lever_error(l2, s.qd[0] + s.qd[1], s.qdd[0] + s.qdd[1], s.q[1]);
        let (s2, c2) = s.q[1].sin_cos();
        let expected = [c2 * e1[0] + s2 * e1[1] + e2[0], c2 * e1[1] - s2 * e1[0] + e2[1], 0.0];
        let right = vector(&trace(&robot, &s), Quantity::VDot, 2);
        let wrong = vector(&trace_with(&robot, &s, Mistake::MixedFrames), Quantity::VDot, 2);
        assert_close((wrong - right).as_slice(), &expected, 1e-9, || show_state(&s));
    }
}

#[test]
fn omega0_in_euler_is_the_base_frame_angular_velocity_crossed_in_link_axes() {
    // ²N₂ = ᶜ²I₂ ²ω̇₂ + (⁰R₂ ²ω₂) × ᶜ²I₂ ²ω₂, ⁰R₂ from forward kinematics.
    for id in ["stanford-rrp", "puma560"] {
        let robot = model(id).numeric();
        for s in states(14, robot.dof()) {
            let right = trace(&robot, &s);
            let (w, wd) = (vector(&right, Quantity::Omega, 2), vector(&right, Quantity::OmegaDot, 2));
            let inertia = robot.links[1].inertia();
            let w0 = frames(&robot, &s.q)[2].rotation * w;
            let expected = inertia * wd + w0.cross(&(inertia * w));
            let got = vector(&trace_with(&robot, &s, Mistake::OmegaZeroInEuler), Quantity::N, 2);
            assert_close(got.as_slice(), expected.as_slice(), REL, || format!("{id}\n  {}", show_state(&s)));
        }
    }
}

#[test]
fn every_mistake_changes_some_torque_of_some_bundled_robot() {
    // A switch that does nothing would pass the tests above for arms where the slip is harmless.
    let mut rng = Rng::new(15);
    let cases = bundled_cases();
    for mistake in Mistake::ALL {
        let changed = cases.iter().any(|case| {
            let mut robot = case.robot.clone();
            robot.tip.force = Vector3::new(1.0, 2.0, 3.0);
            let s = random_state(&mut rng, &case.ranges);
            let (a, b) = (tau(&robot, &s), tau_with(&robot, &s, mistake));
            a.iter().zip(&b).any(|(x, y)| (x - y).abs() > 1e-6 * x.abs().max(1.0))
        });
        assert!(changed, "{mistake:?} changes no torque of any bundled robot");
    }
}

#[test]
fn modified_dh_com_and_inertia_slips_on_planar2r_mdh_are_spong_with_moved_masses() {
    // planar2r-mdh: point masses at [lᵢ, 0, 0] in {i} (at joint i). Measured from the next joint
    // (ⁱP_ci − ⁱP_{i+1}, the tip for link 2) each mass sits at its own joint: Spong with lc = 0.
    // About the joint, the point mass has I_zz = m l²: Spong with lc = l and I = m l² on top.
    let robot = model("planar2r-mdh").numeric();
    let (l1, l2, m1, m2) = (1.0, 0.8, 2.0, 1.5);
    for s in states(16, 2) {
        let com = spong([l1, 0.0, 0.0, m1, m2, 0.0, 0.0], 9.81, &s);
        assert_close(&tau_with(&robot, &s, Mistake::ComFrame), &com, REL, || show_state(&s));
        let about_joint = spong([l1, l1, l2, m1, m2, m1 * l1 * l1, m2 * l2 * l2], 9.81, &s);
        assert_close(&tau_with(&robot, &s, Mistake::InertiaAboutJoint), &about_joint, REL, || show_state(&s));
    }
}

#[test]
fn every_erratum_a_mistake_cites_is_that_section_of_the_errata_lesson() {
    // The checker says "see erratum k (`nelab lesson errata`)": section k must be that slip.
    let lesson = include_str!("../lessons/en/11-errata.md");
    let expected = [
        (Mistake::BaseAxis, "ⁱ⁻ⁱẐᵢ₋ᵢ"),
        (Mistake::OmegaZeroInEuler, "⁰ωᵢ"),
        (Mistake::TipSign, "sign"),
        (Mistake::MixedFrames, "Mixed frames"),
    ];
    for (mistake, words) in expected {
        let k = mistake.erratum().unwrap_or_else(|| panic!("{mistake:?} cites no erratum"));
        let heading =
            lesson.lines().find(|l| l.starts_with(&format!("## {k}. "))).unwrap_or_else(|| panic!("no section {k}"));
        assert!(heading.contains(words), "{mistake:?} cites erratum {k}, which is “{heading}”");
    }
    let cited = Mistake::ALL.iter().filter(|m| m.erratum().is_some()).count();
    assert_eq!(cited, expected.len(), "every mistake that cites an erratum is checked here");
}
