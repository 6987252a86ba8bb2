//! A lesson's steps as places in the stepper: the step id (phase, link, quantity) a step
//! names and the joint state it asks for (read like the editor reads a field: a number or an
//! expression over `pi` and the parameters).

use super::app::{Written, evaluate};
use crate::dynamics::{JointState, StepId};
use crate::i18n::{Lang, Msg};
use crate::robot::RobotModel;
use crate::teach::lesson::LessonStep;

/// The step a lesson step names (its phase and quantity were checked when the lesson was read).
pub fn target(step: &LessonStep) -> StepId {
    StepId { phase: step.phase, link: step.link, quantity: step.quantity }
}

/// The joint state a lesson step asks for on `model`: its q, q̇, q̈ where given, the robot's
/// default state (its `[state]`, else rest) where not. The values' texts go in `written`.
///
/// # Errors
/// A list of the wrong length or a value that does not read, naming which.
pub(super) fn state(
    step: &LessonStep,
    model: &RobotModel,
    lang: Lang,
    written: &mut Written,
) -> Result<JointState<f64>, String> {
    let mut state = model.default_state();
    let n = model.dof();
    for (which, (name, given, into)) in
        [("q", &step.q, &mut state.q), ("qd", &step.qd, &mut state.qd), ("qdd", &step.qdd, &mut state.qdd)]
            .into_iter()
            .enumerate()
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
            written.set(which, k, &text);
        }
    }
    Ok(state)
}
