//! A robot of your own from a TOML string (SPEC §1): one pendulum of length l and mass m at
//! its tip, whose τ at rest, horizontal, is m g l (`cargo run --example custom_robot`).

use nelab::dynamics::{JointState, tau};
use nelab::robot::load;

const PENDULUM: &str = r#"
name = "Pendulum"
convention = "standard"
gravity = [0, "-g", 0]

[parameters]
l = 0.5
m = 2.0
g = 9.81

[[links]]
joint = "revolute"
theta = 0
d = 0
a = "l"
alpha = 0
mass = "m"
com = [0, 0, 0]
inertia = { xx = 0, yy = 0, zz = 0 }
"#;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = load("pendulum", "pendulum.toml", PENDULUM)?;
    let robot = model.numeric();
    let at_rest = JointState { q: vec![0.0], qd: vec![0.0], qdd: vec![0.0] };
    let torque = tau(&robot, &at_rest)[0];
    println!("τ = {torque:.4} N·m (m g l = {:.4})", 2.0 * 9.81 * 0.5);
    Ok(())
}
