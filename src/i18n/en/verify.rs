//! `verify` in English.

use crate::i18n::verify::VerifyMsg;

impl crate::i18n::En for VerifyMsg<'_> {
    fn en(&self) -> String {
        match self {
            VerifyMsg::State { k, line, q, qd, qdd } => format!("state {k} (line {line}): q = {q}, qd = {qd}, qdd = {qdd}"),
            VerifyMsg::Matches { compared } => format!("ok: the {compared} quantities given match"),
            VerifyMsg::Differs { notation, name, equation, matched: 0 } => {
                format!("differs at {notation} ({name}, equation {equation})")
            }
            VerifyMsg::Differs { notation, name, equation, matched } => {
                format!("differs at {notation} ({name}, equation {equation}), after {matched} that match")
            }
            VerifyMsg::With { operands } => format!("with nelab's {operands}"),
            VerifyMsg::Expected { value } => format!("expected   {value}"),
            VerifyMsg::Given { value } => format!("given      {value}"),
            VerifyMsg::Difference { value } => format!("difference {value} (given − expected)"),
            VerifyMsg::Slip { mistake } => format!(
                "this is what the recursion gives with {}",
                crate::i18n::En::en(&crate::i18n::check::CheckMsg::Mistake(*mistake))
            ) + &mistake.erratum().map(|e| format!(" (`nelab lesson errata`, §{e})")).unwrap_or_default(),
            VerifyMsg::Frame { notation, other, frame } => {
                let sup = crate::scripts::raised(&frame.to_string());
                let sub = crate::scripts::lowered(&other.to_string());
                format!("this is {notation} written in {{{other}}}: multiply by {sup}R{sub}")
            }
            VerifyMsg::Same { states } => format!("the same at states {states}"),
            VerifyMsg::Summary { matching, states, tol } => {
                format!("{matching} of {states} states match (relative tolerance {tol})")
            }
            VerifyMsg::Empty => "the file is empty: there is nothing to verify".into(),
            VerifyMsg::NothingToCompare => "this state gives no quantity to compare (q, q̇, q̈ only)".into(),
            VerifyMsg::UnknownColumn { name } => format!("unknown column `{name}`"),
            VerifyMsg::UnknownColumnHint { state } => format!(
                "columns are the state ({state}) and quantities named as in the notes: tau1 (or tau_1), w2_x = ²ω₂ x, wd1_z, vcd2_y, F1_x, f0_x = ⁰f₀ x, n0_z, R1_23, p2_x"
            ),
            VerifyMsg::LinkIndexed { name, instead } => {
                format!("column `{name}` is named by link, not by frame: write `{instead}`")
            }
            VerifyMsg::LinkIndexedHint => "in the notes' names the force and moment at joint i are ⁱ⁻¹fᵢ₋₁, ⁱ⁻¹nᵢ₋₁: link 2's are f1_x…, n1_x… (standard DH)".into(),
            VerifyMsg::Twice { name } => format!("column `{name}` appears twice"),
            VerifyMsg::MissingState { name } => format!("the header has no column `{name}`"),
            VerifyMsg::FieldCount { fields, header } => format!("{fields} fields, but the header names {header}"),
            VerifyMsg::Separators => "columns are separated by commas, semicolons, tabs or spaces, the same in every line".into(),
            VerifyMsg::NotANumber { name, text } => format!("`{name}` is `{text}`, not a finite number"),
            VerifyMsg::NotANumberHint => "write numbers like 0.5, -1e-3 (NaN and infinities are refused)".into(),
            VerifyMsg::Tol { tol } => format!("--tol {tol} must be a positive number"),
            VerifyMsg::TolHint => "for example --tol 1e-6".into(),
            VerifyMsg::Digits => "--digits is between 1 and 17".into(),
            VerifyMsg::CannotRead { file, error } => format!("cannot read {file}: {error}"),
            VerifyMsg::TooLarge { file, mib } => format!("{file} is larger than {mib} MiB"),
        }
    }
}
