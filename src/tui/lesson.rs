//! A lesson's steps as places in the stepper: the (phase, link, quantity) a step names, the
//! joint state it asks for (read like the editor reads a field: a number or an expression
//! over `pi` and the parameters), and the step of the trace that matches.

use super::app::evaluate;
use crate::dynamics::{JointState, Phase, Quantity, Trace};
use crate::i18n::{Lang, Msg};
use crate::robot::RobotModel;
use crate::teach::lesson::LessonStep;

/// What a lesson step points at: phase, link i and quantity.
pub type Target = (Phase, usize, Quantity);

/// The phase, link and quantity a lesson step names (checked when the lesson was read).
pub fn target(step: &LessonStep) -> Target {
    (step.phase, step.link, step.quantity)
}

/// The joint state a lesson step asks for on `model`: its q, q̇, q̈ where given, the robot's
/// default state (its `[state]`, else rest) where not.
///
/// # Errors
/// A list of the wrong length or a value that does not read, naming which.
pub fn state(step: &LessonStep, model: &RobotModel, lang: Lang) -> Result<JointState<f64>, String> {
    let mut state = model.default_state();
    let n = model.dof();
    for (name, given, into) in
        [("q", &step.q, &mut state.q), ("qd", &step.qd, &mut state.qd), ("qdd", &step.qdd, &mut state.qdd)]
    {
        let Some(values) = given else { continue };
        if values.len() != n {
            return Err(Msg::WrongLength { name, count: values.len(), robot: &model.id, n }.text(lang));
        }
        for (k, v) in values.iter().enumerate() {
            let text = match v {
                toml::Value::String(s) => s.clone(),
                toml::Value::Integer(_) | toml::Value::Float(_) => v.to_string(),
                other => {
                    return Err(Msg::NotAValue { name, k: k + 1, value: &other.to_string() }.text(lang));
                }
            };
            into[k] = evaluate(&text, model, lang).map_err(|e| format!("{name}[{}]: {e}", k + 1))?;
        }
    }
    Ok(state)
}

/// The index of the step of `trace` that `target` names. The initialization's steps are
/// found by their quantity alone (their link is 0 for the base values, n for the tip load).
pub fn find<T>(trace: &Trace<T>, (phase, link, quantity): Target) -> Option<usize> {
    let exact = trace.steps.iter().position(|s| s.phase == phase && s.link == link && s.quantity == quantity);
    exact.or_else(|| {
        (phase == Phase::Init).then(|| trace.steps.iter().position(|s| s.phase == phase && s.quantity == quantity))?
    })
}
