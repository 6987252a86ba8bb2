//! The closed-form τ of the planar 2R arm (Craig, Example 6.6) in textbook form, and its value
//! at a state (`cargo run --example closed_form`).

use nelab::derive::{tau_newton_euler, textbook};
use nelab::robot::resolve;
use nelab::symbolic::Symbol;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = resolve("planar2r")?;
    let joints = model.joint_kinds();
    let tau = tau_newton_euler(&model);
    for (i, t) in tau.iter().enumerate() {
        println!("τ{} = {}", i + 1, textbook(t).unicode(&joints));
    }
    // Evaluate τ₂ at q = (0, π/2), at rest: only gravity, m₂ l₂ g cos(q₁ + q₂) = 0.
    let value = |s: &Symbol| match s {
        Symbol::Q(2) => Some(std::f64::consts::FRAC_PI_2),
        Symbol::Param(p) => model.parameter(p),
        _ => Some(0.0),
    };
    println!("τ₂(q = (0, π/2), at rest) = {:.3e}", tau[1].eval(&value)?);
    Ok(())
}
