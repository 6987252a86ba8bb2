//! The Euler–Lagrange equations, independent of the recursion: L = K − V from forward
//! kinematics (K = ½ q̇ᵀ M(q) q̇ with M from the link Jacobians, V = −Σ mᵢ gᵀ pᶜᵢ), then
//! τᵢ = d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ, plus Jᵀw for a tip load.

use crate::dynamics::kinematics::{frames, jacobian, kinetic_energy, potential_energy};
use crate::robot::RobotModel;
use crate::symbolic::{Expr, Symbol};

/// τ(q, q̇, q̈) with the parameters as symbols, by Lagrange's equations.
pub fn tau_lagrange(model: &RobotModel) -> Vec<Expr> {
    let robot = model.symbolic();
    let state = model.symbolic_state();
    let n = robot.dof();
    let lagrangian = kinetic_energy(&robot, &state.q, &state.qd) - potential_energy(&robot, &state.q);
    let mut tau: Vec<Expr> = (1..=n)
        .map(|i| {
            let momentum = lagrangian.diff(&Symbol::Qd(i));
            // ∂L/∂q̇ holds no q̈, so its time derivative exists.
            let rate = momentum.time_derivative().unwrap_or_else(Expr::undefined);
            rate - lagrangian.diff(&Symbol::Q(i))
        })
        .collect();
    let tip = &robot.tip;
    let loaded = tip.force.iter().chain(tip.moment.iter()).any(|x| !x.is_zero());
    if loaded {
        let poses = frames(&robot, &state.q);
        let last = &poses[n];
        let point = &last.origin + &last.rotation * &tip.position;
        let (jv, jw) = jacobian(&robot, &poses, n, &point);
        let (force, moment) = (&last.rotation * &tip.force, &last.rotation * &tip.moment);
        for (i, t) in tau.iter_mut().enumerate() {
            let load = (0..3).fold(Expr::zero(), |acc, r| {
                acc + jv[(r, i)].clone() * force[r].clone() + jw[(r, i)].clone() * moment[r].clone()
            });
            *t = t.clone() + load;
        }
    }
    tau
}
