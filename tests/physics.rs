//! The Newton–Euler recursion checked against sources that do not use it:
//!
//! - textbook closed forms (Craig Ex. 6.6, Spong's planar elbow arm, a gantry and a
//!   vertical slider derived by hand from first principles);
//! - the same arm written in the other DH convention (planar2r / puma560 twins);
//! - Lagrangian mechanics built from `kinematics` (forward kinematics, geometric
//!   Jacobians, energies — no recursion there): τ(q,0,0) = ∂V/∂q, M(q) column by column,
//!   the Euler–Lagrange equations, the power balance τ·q̇ = dE/dt, statics τ = Jᵀw.
//!   The Jacobians and the kinetic energy are themselves checked against finite
//!   differences of the forward kinematics, so that the reference is trustworthy.
//!
//! Inputs are random but deterministic (a seeded SplitMix64, `common::Rng`): every
//! bundled robot, and random arms of 1–6 links with prismatic joints anywhere, in both
//! conventions. Derivatives are five-point central differences (error ~h⁴, rounding
//! ~ε|f|/h; h = 1e-3 gives about 1e-11 relative), so the finite-difference tolerances
//! (1e-8) sit three orders of magnitude above the noise and far below any real mistake.
//! Comparisons are per component, relative to max(|actual|, |expected|, 1).
//! Run with `--nocapture` to see the worst error/tolerance ratio of each check.

mod common;

use common::{
    Case, Rng, Worst, assert_close, assert_close_floor, bundled_cases, craig_example_6_6, derivative, nudged,
    random_cases, random_q, random_state, show_state, spong_planar_elbow, vee,
};
use nalgebra::{DVector, Matrix3, Vector3};
use nelab::dynamics::kinematics::{
    Pose, com_position, frames, jacobian, kinetic_energy, mass_matrix, potential_energy,
};
use nelab::dynamics::{Convention, JointKind, JointState, Link, Robot, Tip, tau};
use nelab::robot::{RobotModel, resolve};
use std::f64::consts::PI;

/// Finite-difference step (rad or m, and s for time derivatives).
const H: f64 = 1e-3;
/// Tolerance of checks whose reference is a finite difference.
const FD_REL: f64 = 1e-8;
/// Tolerance of checks between two exact computations (closed forms, twins, M(q)).
const EXACT_REL: f64 = 1e-10;

/// States per bundled robot, random robots per convention and states per random robot.
const BUNDLED_STATES: usize = 50;
const RANDOM_ROBOTS: usize = 80;
const RANDOM_STATES: usize = 2;

fn model(id: &str) -> RobotModel {
    resolve(id).unwrap_or_else(|e| panic!("bundled robot {id} does not load: {e:?}"))
}

fn set(model: &mut RobotModel, name: &str, value: f64) {
    model.set_parameter(name, value).unwrap_or_else(|e| panic!("{e}"));
}

fn at_rest(q: &[f64]) -> JointState<f64> {
    JointState { q: q.to_vec(), qd: vec![0.0; q.len()], qdd: vec![0.0; q.len()] }
}

fn describe(name: &str, robot: &Robot<f64>, state: &JointState<f64>) -> String {
    format!("{name}\n  {}\n  robot: {robot:?}", show_state(state))
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Every bundled robot with `BUNDLED_STATES` states, then `RANDOM_ROBOTS` random arms per
/// convention with `RANDOM_STATES` states each. The tip load is removed (the energy checks
/// assume none). Returns the number of (robot, state) pairs checked.
fn sweep(seed: u64, mut check: impl FnMut(&Case, &JointState<f64>, &mut Rng)) -> usize {
    let mut rng = Rng::new(seed);
    let mut cases: Vec<(Case, usize)> = bundled_cases().into_iter().map(|c| (c, BUNDLED_STATES)).collect();
    for convention in [Convention::Standard, Convention::Modified] {
        cases.extend(random_cases(&mut rng, convention, RANDOM_ROBOTS).into_iter().map(|c| (c, RANDOM_STATES)));
    }
    let mut count = 0;
    for (mut case, states) in cases {
        case.robot.tip = Tip::default();
        for _ in 0..states {
            let state = random_state(&mut rng, &case.ranges);
            check(&case, &state, &mut rng);
            count += 1;
        }
    }
    count
}

fn report(what: &str, count: usize, worst: Worst) {
    println!("{what}: {count} cases, worst error/tolerance {:.3e}", worst.0);
}

// ---------------------------------------------------------------------------------------
// 1, 2. Textbook closed forms
// ---------------------------------------------------------------------------------------

#[test]
fn planar2r_matches_craig_example_6_6() {
    let mut rng = Rng::new(0x6_6);
    let mut worst = Worst::default();
    let cases = 200;
    for k in 0..cases {
        let mut m = model("planar2r");
        // The first case is the file's own data; the rest draw every parameter.
        let (l1, l2, m1, m2, g) = if k == 0 {
            (1.0, 0.8, 2.0, 1.5, 9.81)
        } else {
            (
                rng.uniform(0.2, 2.0),
                rng.uniform(0.2, 2.0),
                rng.uniform(0.1, 5.0),
                rng.uniform(0.1, 5.0),
                rng.uniform(0.0, 20.0),
            )
        };
        for (name, value) in [("l1", l1), ("l2", l2), ("m1", m1), ("m2", m2), ("g", g)] {
            set(&mut m, name, value);
        }
        let state = if k == 0 { m.default_state() } else { random_state(&mut rng, &[(-PI, PI); 2]) };
        let robot = m.numeric();
        let expected = craig_example_6_6(l1, l2, m1, m2, g, &state);
        worst.update(assert_close(&tau(&robot, &state), &expected, EXACT_REL, || {
            format!("planar2r vs Craig Ex. 6.6, l1={l1} l2={l2} m1={m1} m2={m2} g={g}\n  {}", show_state(&state))
        }));
    }
    report("planar2r vs Craig 6.6", cases, worst);
}

#[test]
fn planar2r_rods_matches_spong_planar_elbow() {
    let mut rng = Rng::new(0x5_9046);
    let mut worst = Worst::default();
    let cases = 200;
    let names = ["l1", "l2", "lc1", "lc2", "m1", "m2", "I1", "I2"];
    for k in 0..cases {
        let mut m = model("planar2r-rods");
        let (p, g) = if k == 0 {
            ([1.0, 1.0, 0.5, 0.5, 1.0, 1.0, 1.0 / 12.0, 1.0 / 12.0], 9.81)
        } else {
            let (l1, l2) = (rng.uniform(0.2, 2.0), rng.uniform(0.2, 2.0));
            let p = [
                l1,
                l2,
                rng.uniform(0.0, l1),
                rng.uniform(0.0, l2),
                rng.uniform(0.1, 5.0),
                rng.uniform(0.1, 5.0),
                rng.uniform(0.0, 1.0),
                rng.uniform(0.0, 1.0),
            ];
            (p, rng.uniform(0.0, 20.0))
        };
        for (name, value) in names.iter().zip(p) {
            set(&mut m, name, value);
        }
        set(&mut m, "g", g);
        let state = if k == 0 { m.default_state() } else { random_state(&mut rng, &[(-PI, PI); 2]) };
        let robot = m.numeric();
        let expected = spong_planar_elbow(&p, g, &state);
        worst.update(assert_close(&tau(&robot, &state), &expected, EXACT_REL, || {
            format!("planar2r-rods vs Spong, (l1 l2 lc1 lc2 m1 m2 I1 I2) = {p:?}, g = {g}\n  {}", show_state(&state))
        }));
    }
    report("planar2r-rods vs Spong", cases, worst);
}

// ---------------------------------------------------------------------------------------
// 3. Twins: the same physical arm in standard and in modified DH
// ---------------------------------------------------------------------------------------

#[test]
fn planar2r_standard_and_modified_twins_agree() {
    let mut rng = Rng::new(0x7_3105);
    let mut worst = Worst::default();
    let cases = 100;
    for k in 0..cases {
        let (mut standard, mut modified) = (model("planar2r"), model("planar2r-mdh"));
        let l2 = rng.uniform(0.2, 2.0);
        let values = [
            ("l1", rng.uniform(0.2, 2.0)),
            ("l2", l2),
            ("m1", rng.uniform(0.1, 5.0)),
            ("m2", rng.uniform(0.1, 5.0)),
            ("g", rng.uniform(0.0, 20.0)),
        ];
        for (name, value) in values {
            set(&mut standard, name, value);
            set(&mut modified, name, value);
        }
        let state = random_state(&mut rng, &[(-PI, PI); 2]);
        let (mut a, mut b) = (standard.numeric(), modified.numeric());
        // Every other case loads the hand. {2} of both files has the same axes; the
        // standard {2} sits at the hand, the modified one l2 behind it (the file's
        // [tip].position = [l2, 0, 0]).
        if k % 2 == 1 {
            let force = rng.vector3(-20.0, 20.0);
            let moment = rng.vector3(-5.0, 5.0);
            let offset = rng.vector3(-0.5, 0.5);
            a.tip = Tip { force, moment, position: offset };
            b.tip = Tip { force, moment, position: offset + Vector3::new(l2, 0.0, 0.0) };
        }
        worst.update(assert_close(&tau(&b, &state), &tau(&a, &state), EXACT_REL, || {
            format!(
                "planar2r-mdh (actual) vs planar2r (expected), {values:?}, tip {:?}\n  {}",
                a.tip,
                show_state(&state)
            )
        }));
    }
    report("planar2r twins", cases, worst);
}

#[test]
fn puma560_standard_and_modified_twins_agree() {
    let mut rng = Rng::new(0x560);
    let mut worst = Worst::default();
    let cases = 100;
    let ranges: Vec<(f64, f64)> = model("puma560").links.iter().map(|l| l.qlim.unwrap()).collect();
    for k in 0..cases {
        let (mut standard, mut modified) = (model("puma560"), model("puma560-mdh"));
        let g = rng.uniform(0.0, 20.0);
        set(&mut standard, "g", g);
        set(&mut modified, "g", g);
        let state = random_state(&mut rng, &ranges);
        let (mut a, mut b) = (standard.numeric(), modified.numeric());
        // Standard a6 = α6 = 0, so frame {6} is the same in both tables.
        if k % 2 == 1 {
            let tip = Tip {
                force: rng.vector3(-20.0, 20.0),
                moment: rng.vector3(-5.0, 5.0),
                position: rng.vector3(-0.3, 0.3),
            };
            a.tip = tip.clone();
            b.tip = tip;
        }
        worst.update(assert_close(&tau(&b, &state), &tau(&a, &state), EXACT_REL, || {
            format!("puma560-mdh (actual) vs puma560 (expected), g = {g}, tip {:?}\n  {}", a.tip, show_state(&state))
        }));
    }
    report("puma560 twins", cases, worst);
}

// ---------------------------------------------------------------------------------------
// 4. Lagrangian mechanics from the kinematics module
// ---------------------------------------------------------------------------------------

/// The reference first: the geometric Jacobian of a point fixed to link i equals the
/// finite-difference derivatives of forward kinematics (J_v: of the point, J_ω: vee(∂R R ᵀ)).
#[test]
fn jacobians_match_finite_differences_of_forward_kinematics() {
    let mut worst = Worst::default();
    let count = sweep(0x7ac0, |case, state, rng| {
        let robot = &case.robot;
        let n = robot.dof();
        let poses = frames(robot, &state.q);
        // Per link, the centre of mass and an arbitrary point of the link (like a tool tip),
        // both as offsets in the link's frame {i}.
        let offsets: Vec<[(&str, Vector3<f64>); 2]> =
            robot.links.iter().map(|l| [("com", *l.p_c()), ("point", rng.vector3(-0.5, 0.5))]).collect();
        for j in 0..n {
            // Forward kinematics at q ± h e_j, q ± 2h e_j, combined by the five-point stencil.
            let nudges: Vec<Vec<Pose<f64>>> =
                [H, -H, 2.0 * H, -2.0 * H].iter().map(|&s| frames(robot, &nudged(&state.q, j, s))).collect();
            let stencil = |f: &dyn Fn(&Pose<f64>) -> Vector3<f64>, i: usize| {
                (f(&nudges[0][i]) - f(&nudges[1][i])) * (8.0 / (12.0 * H))
                    - (f(&nudges[2][i]) - f(&nudges[3][i])) * (1.0 / (12.0 * H))
            };
            for i in 1..=n {
                let r = poses[i].rotation;
                for (label, offset) in &offsets[i - 1] {
                    let point = poses[i].origin + r * offset;
                    if *label == "com" {
                        // com_position is what the mass matrix uses: the same point.
                        let com = com_position(robot, &poses, i);
                        worst.update(assert_close(com.as_slice(), point.as_slice(), EXACT_REL, || {
                            format!("com_position of link {i}: {}", describe(&case.name, robot, state))
                        }));
                    }
                    let (jv, jw) = jacobian(robot, &poses, i, &point);
                    let dp = stencil(&|p: &Pose<f64>| p.origin + p.rotation * offset, i);
                    // ∂R/∂q_j R ᵀ = [J_ω,j]×, column by column of R.
                    let dr = Matrix3::from_columns(
                        &[0, 1, 2].map(|c| stencil(&|p: &Pose<f64>| p.rotation.column(c).into_owned(), i)),
                    );
                    let w = vee(&(dr * r.transpose()));
                    let actual: Vec<f64> = jv.column(j).iter().chain(jw.column(j).iter()).copied().collect();
                    let expected = [dp[0], dp[1], dp[2], w[0], w[1], w[2]];
                    worst.update(assert_close(&actual, &expected, FD_REL, || {
                        format!(
                            "jacobian of the {label} of link {i}, column {}: {}",
                            j + 1,
                            describe(&case.name, robot, state)
                        )
                    }));
                }
            }
        }
    });
    report("Jacobians vs finite differences", count, worst);
}

/// The reference's kinetic energy ½ q̇ᵀ M q̇ equals Σ ½ m |v_c|² + ½ ωᵀ (R I Rᵀ) ω with
/// v_c and ω taken from finite differences of forward kinematics along q + t q̇.
#[test]
fn kinetic_energy_matches_finite_difference_velocities() {
    let mut worst = Worst::default();
    let count = sweep(0x4e, |case, state, _| {
        let robot = &case.robot;
        let along = |t: f64| -> Vec<f64> { state.q.iter().zip(&state.qd).map(|(q, qd)| q + qd * t).collect() };
        let poses = frames(robot, &state.q);
        let mut expected = 0.0;
        for (k, link) in robot.links.iter().enumerate() {
            let i = k + 1;
            let v = derivative(|t| com_position(robot, &frames(robot, &along(t)), i), 0.0, H);
            let dr = derivative(|t| frames(robot, &along(t))[i].rotation, 0.0, H);
            let r = poses[i].rotation;
            let w = vee(&(dr * r.transpose()));
            expected += 0.5 * link.mass() * v.norm_squared() + 0.5 * w.dot(&(r * link.inertia() * r.transpose() * w));
        }
        let actual = kinetic_energy(robot, &state.q, &state.qd);
        worst.update(assert_close(&[actual], &[expected], FD_REL, || describe(&case.name, robot, state)));
    });
    report("kinetic energy vs finite-difference velocities", count, worst);
}

/// 4a. At rest the joints hold the arm against gravity: τ(q, 0, 0) = ∂V/∂q.
#[test]
fn gravity_torques_are_the_gradient_of_potential_energy() {
    let mut worst = Worst::default();
    let count = sweep(0x9a, |case, state, _| {
        let robot = &case.robot;
        let rest = at_rest(&state.q);
        let expected: Vec<f64> = (0..robot.dof())
            .map(|j| derivative(|s| potential_energy(robot, &nudged(&state.q, j, s)), 0.0, H))
            .collect();
        worst.update(assert_close(&tau(robot, &rest), &expected, FD_REL, || describe(&case.name, robot, &rest)));
    });
    report("gravity torques vs dV/dq", count, worst);
}

/// 4b. Without gravity, τ(q, 0, e_j) is column j of the mass matrix Σ m J_vᵀJ_v + J_ωᵀ I J_ω.
#[test]
fn mass_matrix_columns_from_the_recursion_match_the_jacobian_form() {
    let mut worst = Worst::default();
    let count = sweep(0x3a55, |case, state, _| {
        let mut robot = case.robot.clone();
        robot.gravity = Vector3::zeros();
        let n = robot.dof();
        let expected = mass_matrix(&robot, &state.q);
        for j in 0..n {
            let mut unit = at_rest(&state.q);
            unit.qdd[j] = 1.0;
            let column: Vec<f64> = expected.column(j).iter().copied().collect();
            worst.update(assert_close(&tau(&robot, &unit), &column, EXACT_REL, || {
                format!("column {} of M: {}", j + 1, describe(&case.name, &robot, &unit))
            }));
        }
    });
    report("mass matrix columns", count, worst);
}

/// 4b'. The full Euler–Lagrange equations, τ = d/dt(M q̇) − ∂K/∂q + ∂V/∂q, at random
/// states: this checks the Coriolis and centrifugal terms component by component.
/// d/dt(M q̇) is a finite difference along q(t) = q + q̇ t + ½ q̈ t², q̇(t) = q̇ + q̈ t.
#[test]
fn recursion_satisfies_the_euler_lagrange_equations() {
    let mut worst = Worst::default();
    let count = sweep(0xe1, |case, state, _| {
        let robot = &case.robot;
        let n = robot.dof();
        let momentum = |t: f64| -> DVector<f64> {
            let q: Vec<f64> = (0..n).map(|j| state.q[j] + state.qd[j] * t + 0.5 * state.qdd[j] * t * t).collect();
            let qd = DVector::from_iterator(n, (0..n).map(|j| state.qd[j] + state.qdd[j] * t));
            mass_matrix(robot, &q) * qd
        };
        let dp = derivative(momentum, 0.0, H);
        let expected: Vec<f64> = (0..n)
            .map(|j| {
                let dk = derivative(|s| kinetic_energy(robot, &nudged(&state.q, j, s), &state.qd), 0.0, H);
                let dv = derivative(|s| potential_energy(robot, &nudged(&state.q, j, s)), 0.0, H);
                dp[j] - dk + dv
            })
            .collect();
        worst.update(assert_close(&tau(robot, state), &expected, FD_REL, || describe(&case.name, robot, state)));
    });
    report("Euler-Lagrange", count, worst);
}

/// 4c. Power balance along q(t) = a + b t + c t²: the joints' power τ·q̇ is the rate of
/// change of the total energy E = K + V (no tip load, so no other work is done).
#[test]
fn joint_power_equals_the_rate_of_change_of_energy() {
    let mut worst = Worst::default();
    let mut points = 0;
    let count = sweep(0xe0, |case, state, rng| {
        let robot = &case.robot;
        let n = robot.dof();
        let a = &state.q;
        let b: Vec<f64> = (0..n).map(|_| rng.uniform(-1.5, 1.5)).collect();
        let c: Vec<f64> = (0..n).map(|_| rng.uniform(-1.5, 1.5)).collect();
        let at = |t: f64| JointState {
            q: (0..n).map(|j| a[j] + b[j] * t + c[j] * t * t).collect(),
            qd: (0..n).map(|j| b[j] + 2.0 * c[j] * t).collect(),
            qdd: c.iter().map(|c| 2.0 * c).collect(),
        };
        let energy = |t: f64| {
            let s = at(t);
            kinetic_energy(robot, &s.q, &s.qd) + potential_energy(robot, &s.q)
        };
        for t in [-0.2, 0.0, 0.15, 0.3] {
            let s = at(t);
            let torques = tau(robot, &s);
            let power = dot(&torques, &s.qd);
            let de_dt = derivative(energy, t, H);
            // Relative to the gross power Σ|τ_j q̇_j|: the sum may cancel.
            let gross: f64 = torques.iter().zip(&s.qd).map(|(t, qd)| (t * qd).abs()).sum();
            worst.update(assert_close_floor(&[power], &[de_dt], FD_REL, gross.max(1.0), || {
                format!("power at t = {t}: {}", describe(&case.name, robot, &s))
            }));
            points += 1;
        }
    });
    report(&format!("power balance ({points} trajectory points)"), count, worst);
}

// ---------------------------------------------------------------------------------------
// 5. Statics of a tip load: τ = Jᵀ w
// ---------------------------------------------------------------------------------------

fn random_tip(rng: &mut Rng, with_position: bool) -> Tip<f64> {
    let position = if with_position { rng.vector3(-0.5, 0.5) } else { Vector3::zeros() };
    Tip { force: rng.vector3(-20.0, 20.0), moment: rng.vector3(-5.0, 5.0), position }
}

/// Jᵀ w for the wrench [f; m] the tip exerts (in {0}, the moment about the tip point).
fn statics(robot: &Robot<f64>, q: &[f64]) -> Vec<f64> {
    let n = robot.dof();
    let poses = frames(robot, q);
    let rn = poses[n].rotation;
    let point = poses[n].origin + rn * robot.tip.position;
    let (jv, jw) = jacobian(robot, &poses, n, &point);
    let (f, m) = (rn * robot.tip.force, rn * robot.tip.moment);
    let f = DVector::from_column_slice(f.as_slice());
    let m = DVector::from_column_slice(m.as_slice());
    (jv.transpose() * f + jw.transpose() * m).iter().copied().collect()
}

/// At rest without gravity the joints only hold the tip load; with motion and gravity
/// the load's share, τ(load) − τ(no load), is still Jᵀw (it is linear and does not depend
/// on the motion).
fn check_tip(name: &str, robot: &Robot<f64>, ranges: &[(f64, f64)], rng: &mut Rng, worst: &mut Worst) {
    for with_position in [false, true] {
        let mut loaded = robot.clone();
        loaded.tip = random_tip(rng, with_position);
        let q = random_q(rng, ranges);
        let expected = statics(&loaded, &q);
        let mut still = loaded.clone();
        still.gravity = Vector3::zeros();
        let rest = at_rest(&q);
        worst.update(assert_close(&tau(&still, &rest), &expected, EXACT_REL, || {
            format!("tip load at rest, no gravity: {}", describe(name, &still, &rest))
        }));
        let moving = random_state(rng, ranges);
        let mut unloaded = loaded.clone();
        unloaded.tip = Tip::default();
        let share: Vec<f64> =
            tau(&loaded, &moving).iter().zip(tau(&unloaded, &moving)).map(|(with, without)| with - without).collect();
        worst.update(assert_close(&share, &statics(&loaded, &moving.q), EXACT_REL, || {
            format!("tip load's share while moving: {}", describe(name, &loaded, &moving))
        }));
    }
}

#[test]
fn tip_load_is_held_by_the_jacobian_transpose_on_random_robots() {
    let mut rng = Rng::new(0x717);
    let mut worst = Worst::default();
    let mut count = 0;
    for convention in [Convention::Standard, Convention::Modified] {
        for case in random_cases(&mut rng, convention, RANDOM_ROBOTS) {
            check_tip(&case.name, &case.robot, &case.ranges, &mut rng, &mut worst);
            count += 1;
        }
    }
    report("tip statics, random robots", count, worst);
}

#[test]
fn tip_load_is_held_by_the_jacobian_transpose_on_puma560_and_stanford() {
    let mut rng = Rng::new(0x7172);
    let mut worst = Worst::default();
    let mut count = 0;
    for id in ["puma560", "puma560-mdh", "stanford"] {
        let m = model(id);
        let ranges: Vec<(f64, f64)> = m.links.iter().map(|l| l.qlim.unwrap()).collect();
        for _ in 0..BUNDLED_STATES {
            check_tip(id, &m.numeric(), &ranges, &mut rng, &mut worst);
            count += 1;
        }
    }
    report("tip statics, puma560 and stanford", count, worst);
}

// ---------------------------------------------------------------------------------------
// 6. Prismatic joints from first principles
// ---------------------------------------------------------------------------------------

/// robots/cartesian.toml, by hand. Every joint is prismatic, so no link ever rotates
/// (ω = ω̇ = 0, inertias never matter) and ^0R_i is constant. Its DH table gives the
/// joint axes z0 = ẑ0 (rails), z1 = Rx(−π/2) ẑ = ŷ0 (bridge) and
/// z2 = Rx(−π/2) Rz(−π/2) Rx(−π/2) ẑ = x̂0 (ram, pointing down, where gravity [g, 0, 0]
/// points). Link i's centre of mass moves as
///   p_ci = const + Σ_{j ≤ i} d_j z_{j−1},   so  p̈_ci = Σ_{j ≤ i} d̈_j z_{j−1},
/// and joint j carries the links it moves: τ_j = z_{j−1} · Σ_{i ≥ j} m_i (p̈_ci − g):
///   τ1 = (m1 + m2 + m3) d̈1,  τ2 = (m2 + m3) d̈2,  τ3 = m3 (d̈3 − g),
/// for every q and q̇ (no Coriolis or centrifugal terms without rotation).
#[test]
fn cartesian_gantry_matches_the_hand_derivation() {
    // The joint axes claimed above, from forward kinematics alone.
    let robot = model("cartesian").numeric();
    let poses = frames(&robot, &[1.0, 0.6, 0.5]);
    let axes: Vec<f64> = (0..3).flat_map(|j| poses[j].rotation.column(2).iter().copied().collect::<Vec<_>>()).collect();
    assert_close(&axes, &[0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0], EXACT_REL, || "cartesian joint axes".into());

    let mut rng = Rng::new(0xca27);
    let mut worst = Worst::default();
    let cases = 100;
    for k in 0..cases {
        let mut m = model("cartesian");
        let ranges: Vec<(f64, f64)> = m.links.iter().map(|l| l.qlim.unwrap()).collect();
        let (m1, m2, m3, g) = if k == 0 {
            (25.0, 8.0, 4.0, 9.81)
        } else {
            (rng.uniform(0.1, 30.0), rng.uniform(0.1, 10.0), rng.uniform(0.1, 5.0), rng.uniform(0.0, 20.0))
        };
        for (name, value) in [("m1", m1), ("m2", m2), ("m3", m3), ("g", g)] {
            set(&mut m, name, value);
        }
        // The rest of the data must not matter: draw it too.
        for name in ["lc1", "lc3", "I1xx", "I1zz", "I2", "I3xx", "I3zz"] {
            let value = rng.uniform(0.0, 2.0);
            set(&mut m, name, value);
        }
        let state = if k == 0 { m.default_state() } else { random_state(&mut rng, &ranges) };
        let robot = m.numeric();
        let qdd = &state.qdd;
        let expected = [(m1 + m2 + m3) * qdd[0], (m2 + m3) * qdd[1], m3 * (qdd[2] - g)];
        worst.update(assert_close(&tau(&robot, &state), &expected, EXACT_REL, || {
            format!("cartesian, m = ({m1}, {m2}, {m3}), g = {g}: {}", describe("cartesian", &robot, &state))
        }));
    }
    report("cartesian gantry", cases, worst);
}

/// One prismatic joint sliding along the vertical, g = [0, 0, −g]: whatever the link's
/// other DH constants, centre of mass and inertia, the link only translates along the
/// axis, so the joint force is m (q̈ + g) (or m (q̈ − g) when the axis points down).
/// Standard DH: the axis is z0 = ẑ0 whatever the constants. Modified DH: the axis is
/// z1 = Rx(α0) ẑ0, vertical up for α0 = 0, down for α0 = π.
#[test]
fn single_vertical_prismatic_joint_lifts_its_weight() {
    let mut rng = Rng::new(0x1);
    let mut worst = Worst::default();
    let cases = 60;
    for k in 0..cases {
        let (convention, alpha, sign) = match k % 3 {
            0 => (Convention::Standard, rng.uniform(-PI, PI), 1.0),
            1 => (Convention::Modified, 0.0, 1.0),
            _ => (Convention::Modified, PI, -1.0),
        };
        let dh = [rng.uniform(-PI, PI), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), alpha];
        let (mass, g) = (rng.uniform(0.1, 10.0), rng.uniform(0.0, 20.0));
        let link = Link::new(JointKind::Prismatic, dh, mass, rng.vector3(-1.0, 1.0), common::random_inertia(&mut rng));
        let robot = Robot { convention, gravity: Vector3::new(0.0, 0.0, -g), links: vec![link], tip: Tip::default() };
        let state = random_state(&mut rng, &[(-1.0, 1.0)]);
        let expected = mass * (state.qdd[0] + sign * g);
        worst.update(assert_close(&tau(&robot, &state), &[expected], EXACT_REL, || {
            format!("vertical slider, m = {mass}, g = {g}: {}", describe("slider", &robot, &state))
        }));
    }
    report("vertical prismatic joint", cases, worst);
}

/// The gravity loads stated in robots/cylindrical.toml and robots/scara.toml, from first
/// principles: their revolute axes are vertical and their other prismatic axis is
/// horizontal, so at rest only the vertical slide carries weight, that of the links it
/// carries: the cylindrical arm's lift τ2 = (m2 + m3) g (z1 points up), the SCARA quill
/// τ3 = −(m3 + m4) g (z2 points down); every other τ is zero.
#[test]
fn cylindrical_and_scara_gravity_loads() {
    let mut rng = Rng::new(0x5ca2a);
    let mut worst = Worst::default();
    let cases = 60;
    for _ in 0..cases {
        let (ma, mb, mc, g) =
            (rng.uniform(0.1, 10.0), rng.uniform(0.1, 10.0), rng.uniform(0.1, 10.0), rng.uniform(0.0, 20.0));

        let mut cyl = model("cylindrical");
        for (name, value) in [("m1", ma), ("m2", mb), ("m3", mc), ("g", g)] {
            set(&mut cyl, name, value);
        }
        let ranges: Vec<(f64, f64)> = cyl.links.iter().map(|l| l.qlim.unwrap()).collect();
        let rest = at_rest(&random_q(&mut rng, &ranges));
        let robot = cyl.numeric();
        worst.update(assert_close(&tau(&robot, &rest), &[0.0, (mb + mc) * g, 0.0], EXACT_REL, || {
            describe("cylindrical", &robot, &rest)
        }));

        let mut scara = model("scara");
        let md = rng.uniform(0.1, 5.0);
        for (name, value) in [("m1", ma), ("m2", mb), ("m3", mc), ("m4", md), ("g", g)] {
            set(&mut scara, name, value);
        }
        let ranges: Vec<(f64, f64)> = scara.links.iter().map(|l| l.qlim.unwrap()).collect();
        let rest = at_rest(&random_q(&mut rng, &ranges));
        let robot = scara.numeric();
        worst.update(assert_close(&tau(&robot, &rest), &[0.0, 0.0, -(mc + md) * g, 0.0], EXACT_REL, || {
            describe("scara", &robot, &rest)
        }));
    }
    report("cylindrical and scara gravity loads", 2 * cases, worst);
}
