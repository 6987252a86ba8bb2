//! τ of the PUMA 560 at one joint state, by the Newton–Euler recursion (`cargo run --example numeric_tau`).

use nelab::dynamics::{JointState, tau};
use nelab::robot::resolve;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let puma = resolve("puma560")?.numeric();
    let state = JointState {
        q: vec![0.0, -std::f64::consts::FRAC_PI_4, 0.3, 0.0, 0.5, 0.0],
        qd: vec![0.2, -0.1, 0.3, 0.0, 0.4, 0.1],
        qdd: vec![0.5, 0.1, -0.2, 0.3, 0.0, 0.2],
    };
    for (i, t) in tau(&puma, &state).iter().enumerate() {
        println!("tau{} = {t:.6} N·m", i + 1);
    }
    Ok(())
}
