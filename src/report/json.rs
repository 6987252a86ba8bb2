//! `trace --format json`: the stable fields of SPEC §2, plus every step.

use super::{Run, vec3, vector_values};
use crate::dynamics::Value;
use serde_json::{Map, Value as Json, json};

/// The trace as JSON text (pretty-printed).
pub fn json(run: &Run) -> String {
    let Run { model, robot, state, trace } = run;
    let parameters: Map<String, Json> = model.parameters.iter().map(|p| (p.name.clone(), json!(p.value))).collect();
    let links = crate::batch::links_json(robot, trace);
    let steps: Vec<Json> = trace
        .steps
        .iter()
        .map(|s| {
            let value = match &s.value {
                Value::Vector(_) => json!(vector_values(&s.value)),
                Value::Scalar(x) => json!(x),
            };
            json!({
                "phase": s.phase.to_string(), "i": s.link, "quantity": s.quantity.name(), "frame": s.frame,
                "equation": s.equation.label(), "formula": crate::worked::formula_of(s).unicode(), "value": value,
            })
        })
        .collect();
    let document = json!({
        "robot": model.id, "convention": robot.convention.to_string(), "dof": robot.dof(),
        "parameters": parameters, "gravity": vec3(&robot.gravity),
        "q": state.q, "qd": state.qd, "qdd": state.qdd, "tau": trace.tau,
        "links": links, "steps": steps,
    });
    let mut document = document;
    positive_zeros(&mut document);
    serde_json::to_string_pretty(&document).unwrap_or_default()
}

/// Every −0.0 in `value` made 0.0: `[-0.0, -0.0, 9.81]` reads as a sign where there is none.
pub fn positive_zeros(value: &mut Json) {
    match value {
        Json::Number(x) if x.as_f64() == Some(0.0) && x.is_f64() => *value = json!(0.0),
        Json::Array(items) => items.iter_mut().for_each(positive_zeros),
        Json::Object(fields) => fields.values_mut().for_each(positive_zeros),
        _ => {}
    }
}
