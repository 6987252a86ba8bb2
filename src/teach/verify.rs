//! Verifying a student's own implementation: the quantities their program printed for some
//! states against the recursion's, in the order of the recursion, with the misconception
//! (a [`Mistake`] of the one recursion) that explains the first difference.
//!
//! A field is one quantity of one link, keyed as in `trace --format json` (`w`, `wd`, `vd`,
//! `vcd`, `F`, `N`, `f`, `n`, `tau`, and `R`, `p` for ^{i-1}T_i); a CSV column names it as the
//! notes do ([`spelling`]: `w2_x` = ²ω₂ x, `f0_x` = ⁰f₀ x of link 1 in standard DH, `tau_3`). A field differs when one of its given components is off by more
//! than `tol · max(‖expected‖∞, 10⁻³ K)`, K = max(1, the largest ‖·‖∞ of that quantity over
//! the links in that state): relative to its own size, with a small floor for what should be zero.

use crate::batch::rows::{RowError, state_columns, without_place};
use crate::batch::{LINK_FIELDS, components, link_field};
use crate::dynamics::spelling::{self, ColumnError};
use crate::dynamics::{Convention, JointState, Mistake, Phase, Robot, Trace, trace, trace_with};
use crate::i18n::verify::VerifyMsg;
use crate::i18n::{Lang, Message};
use serde_json::Value as Json;

/// One quantity of one link: its `trace --format json` key and the link i.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct DumpField {
    /// The link i (first: comparisons mostly differ here, before the key's text).
    pub link: usize,
    /// The `trace --format json` key: `w`, `wd`, `vd`, `tau`, …
    pub key: &'static str,
}

impl DumpField {
    /// The notes' name (`w2`, `f1` for link 2's ¹f₁ in standard DH, `tau1`, `R3`).
    pub fn name(&self, convention: Convention) -> String {
        spelling::name(self.key, self.link, convention)
    }
}

/// What a student's program printed for one state: per field, the components it gave.
#[derive(Clone, Debug, PartialEq)]
pub struct Answer {
    /// The line of the file the state starts on.
    pub line: usize,
    /// q, q̇, q̈ of the state.
    pub state: JointState<f64>,
    /// Each field given, with its components (`None` where a component is missing).
    pub given: Vec<(DumpField, Vec<Option<f64>>)>,
}

/// The first field that differs, with both values and the equation that computes it.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// The field.
    pub field: DumpField,
    /// `(11)`, `Craig 6.45`, `DH`.
    pub equation: String,
    /// The quantity as on the board: `²ω̇₂`, `⁰f₀`, `τ₁`.
    pub notation: String,
    /// What the recursion computes.
    pub expected: Vec<f64>,
    /// What the program printed.
    pub given: Vec<Option<f64>>,
    /// The mistaken recursions whose every given value up to this one matches the answer.
    pub mistakes: Vec<Mistake>,
    /// The frame {k} in which the right value reads as the one given (a vector written in the
    /// neighbouring frame), if it does.
    pub written_in: Option<usize>,
}

/// The verdict on one state.
#[derive(Clone, Debug, PartialEq)]
pub struct DumpVerdict {
    /// The line of the file the state starts on.
    pub line: usize,
    /// The state.
    pub state: JointState<f64>,
    /// How many fields were compared (up to the difference, if any).
    pub compared: usize,
    /// The first field that differs, if any.
    pub difference: Option<Difference>,
}

/// The order of the recursion: per link ^{i-1}T_i (`R`, `p`) before its forward step, then
/// every step as the trace has it (the initialization left out).
fn recursion_order(trace: &Trace<f64>) -> Vec<(DumpField, String, String)> {
    let mut order = Vec::new();
    let mut placed = 0;
    for step in trace.steps.iter().filter(|s| s.phase != Phase::Init) {
        if step.phase == Phase::Forward && step.link > placed {
            placed = step.link;
            for key in ["R", "p"] {
                let notation = if key == "R" { "ⁱ⁻¹Rᵢ" } else { "ⁱ⁻¹Pᵢ" };
                order.push((
                    DumpField { key, link: step.link },
                    "DH".to_string(),
                    format!("{notation} (i = {})", step.link),
                ));
            }
        }
        let key = key_of(step.quantity.json_key());
        order.push((DumpField { key, link: step.link }, step.equation.label(), step.notation()));
    }
    order
}

/// The `'static` key of a field name (one of [`LINK_FIELDS`] or `tau`).
fn key_of(name: &str) -> &'static str {
    LINK_FIELDS.into_iter().chain(["tau"]).find(|k| *k == name).unwrap_or("tau")
}

fn values(trace: &Trace<f64>, field: &DumpField) -> Vec<f64> {
    link_field(trace, field.link, field.key).unwrap_or_default()
}

fn infinity_norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Whether `given` agrees with `expected` component by component (missing ones are not compared).
fn agrees(expected: &[f64], given: &[Option<f64>], kind_scale: f64, tol: f64) -> bool {
    let allowed = tol * infinity_norm(expected).max(1e-3 * kind_scale);
    expected.iter().zip(given).all(|(e, g)| g.is_none_or(|g| (g - e).abs() <= allowed))
}

/// K of the module docs: max(1, the largest ‖·‖∞ of `key` over the links).
fn kind_scale(trace: &Trace<f64>, key: &str, n: usize) -> f64 {
    (1..=n).map(|i| infinity_norm(&link_field(trace, i, key).unwrap_or_default())).fold(1.0, f64::max)
}

/// The verdict on each answer: the first field, in the order of the recursion, that differs
/// beyond `tol`, and the mistakes that explain it.
///
/// # Examples
/// ```
/// use nelab::dynamics::{JointState, Mistake, tau_with};
/// use nelab::teach::verify::{Answer, DumpField, verify};
/// let robot = nelab::robot::resolve("planar2r").unwrap().numeric();
/// let state = JointState { q: vec![0.3, 0.5], qd: vec![1.0, -2.0], qdd: vec![0.5, 0.1] };
/// // A student who wrote v̇₀ = +g:
/// let wrong = tau_with(&robot, &state, Mistake::GravitySign);
/// let given = (1..=2).map(|i| (DumpField { key: "tau", link: i }, vec![Some(wrong[i - 1])])).collect();
/// let verdicts = verify(&robot, &[Answer { line: 2, state, given }], 1e-6);
/// let difference = verdicts[0].difference.as_ref().unwrap();
/// assert_eq!(difference.field, DumpField { key: "tau", link: 2 });
/// assert_eq!(difference.mistakes, vec![Mistake::GravitySign]);
/// ```
pub fn verify(robot: &Robot<f64>, answers: &[Answer], tol: f64) -> Vec<DumpVerdict> {
    // The order of the steps is the same at every state: worked out once.
    let Some(first) = answers.first() else { return Vec::new() };
    let order = recursion_order(&trace(robot, &first.state));
    answers.iter().map(|answer| verify_one(robot, answer, &order, tol)).collect()
}

fn verify_one(robot: &Robot<f64>, answer: &Answer, order: &[(DumpField, String, String)], tol: f64) -> DumpVerdict {
    let n = robot.dof();
    let right = trace(robot, &answer.state);
    let given = |field: &DumpField| answer.given.iter().find(|(f, _)| f == field).map(|(_, v)| v);
    let mut compared = 0;
    let asked: Vec<_> = order.iter().filter(|(f, ..)| given(f).is_some()).collect();
    // K of each kind, once per state.
    let mut scales: Vec<(&str, f64)> = Vec::new();
    for (k, (field, equation, notation)) in asked.iter().enumerate() {
        let given_values = given(field).cloned().unwrap_or_default();
        let expected = values(&right, field);
        compared += 1;
        let scale = if let Some((_, scale)) = scales.iter().find(|(key, _)| *key == field.key) {
            *scale
        } else {
            let scale = kind_scale(&right, field.key, n);
            scales.push((field.key, scale));
            scale
        };
        if agrees(&expected, &given_values, scale, tol) {
            continue;
        }
        let explains = |mistake: &Mistake| {
            let wrong = trace_with(robot, &answer.state, *mistake);
            asked[..=k].iter().all(|&(f, ..)| {
                agrees(&values(&wrong, f), given(f).map_or(&[][..], |v| v), kind_scale(&wrong, f.key, n), tol)
            })
        };
        let mistakes = Mistake::ALL.into_iter().filter(explains).collect();
        let written_in = neighbour_frame(robot, &right, field, &given_values, kind_scale(&right, field.key, n), tol);
        let difference = Difference {
            field: field.clone(),
            equation: equation.clone(),
            notation: notation.clone(),
            expected,
            given: given_values,
            mistakes,
            written_in,
        };
        return DumpVerdict { line: answer.line, state: answer.state.clone(), compared, difference: Some(difference) };
    }
    DumpVerdict { line: answer.line, state: answer.state.clone(), compared, difference: None }
}

/// The neighbouring frame {k} (k = frame ± 1) in which the right vector `field` reads as
/// `given`: ^{k}R_{frame} v, from the trace's link transforms.
fn neighbour_frame(
    robot: &Robot<f64>,
    right: &Trace<f64>,
    field: &DumpField,
    given: &[Option<f64>],
    scale: f64,
    tol: f64,
) -> Option<usize> {
    if matches!(field.key, "R" | "p" | "tau") {
        return None;
    }
    let v = nalgebra::Vector3::from_iterator(values(right, field));
    let frame = spelling::frame_of(field.key, field.link, robot.convention);
    let below = frame.checked_sub(1).and_then(|k| right.geometry.get(k)).map(|(r, _)| (frame - 1, r * v));
    let above = right.geometry.get(frame).map(|(r, _)| (frame + 1, r.transpose() * v));
    [below, above].into_iter().flatten().find(|(_, w)| agrees(w.as_slice(), given, scale, tol)).map(|(k, _)| k)
}

/// The answers in `text`: CSV with a header (q1…, qd1…, qdd1…, then any of `tau1`, `w2_x`, …),
/// or JSON (one document, a list of them, or JSON lines) with `q`, `qd`, `qdd` and any of
/// `tau` (a list) and `links` (objects with `i` and the fields of `trace --format json`).
///
/// # Errors
/// A malformed line (line and column), an unknown column or key, a state of the wrong size,
/// a value that is not a finite number, or no quantity to compare.
pub fn read_answers(text: &str, n: usize, convention: Convention, lang: Lang) -> Result<Vec<Answer>, RowError> {
    let start = text.find(|c: char| !c.is_whitespace());
    let answers = match start.map(|k| &text[k..=k]) {
        None => return Err(RowError::new(1, 1, VerifyMsg::Empty.text(lang))),
        Some("{" | "[") => read_json(text, n)?,
        Some(_) => read_csv(text, n, convention, lang)?,
    };
    if let Some(a) = answers.iter().find(|a| a.given.is_empty()) {
        return Err(RowError::new(a.line, 1, VerifyMsg::NothingToCompare.text(lang)));
    }
    Ok(answers)
}

/// How a header separates its columns: the first of `,` `;` tab it holds, else spaces.
#[derive(Clone, Copy)]
enum Separator {
    Char(char),
    Spaces,
}

impl Separator {
    fn of(header: &str) -> Separator {
        [',', ';', '\t'].into_iter().find(|c| header.contains(*c)).map_or(Separator::Spaces, Separator::Char)
    }

    /// The fields of `line`, each trimmed, with the column (from 1) it starts at.
    fn split(self, line: &str) -> Vec<(usize, &str)> {
        let mut fields = Vec::new();
        let mut start = None;
        let mut column = 0;
        for (byte, c) in line.char_indices().chain([(line.len(), '\n')]) {
            column += 1;
            let ends = match self {
                Separator::Char(s) => c == s || c == '\n',
                Separator::Spaces => c.is_whitespace(),
            };
            if ends {
                let (at, from) = start.take().unwrap_or((column, byte));
                if matches!(self, Separator::Char(_)) || from < byte {
                    let field = &line[from..byte];
                    let lead = field.chars().take_while(|c| c.is_whitespace()).count();
                    fields.push((at + lead, field.trim()));
                }
            } else if start.is_none() {
                start = Some((column, byte));
            }
        }
        fields
    }
}

/// What a CSV column fills: the state (q, q̇ or q̈ of joint j), the time, or a quantity.
#[derive(Clone, Copy, PartialEq)]
enum Slot {
    Time,
    State(usize, usize),
    Field(spelling::ColumnOf),
}

fn slot(
    name: &str,
    n: usize,
    convention: Convention,
    lang: Lang,
    line: usize,
    column: usize,
) -> Result<Slot, RowError> {
    if name == "t" {
        return Ok(Slot::Time);
    }
    if let Some(k) = state_columns(n).iter().position(|s| s == name) {
        return Ok(Slot::State(k / n, k % n));
    }
    let name = crate::report::terminal_safe(name);
    spelling::read_column(&name, n, convention).map(Slot::Field).map_err(|e| match e {
        ColumnError::LinkIndexed { instead } => {
            RowError::new(line, column, VerifyMsg::LinkIndexed { name: &name, instead: &instead }.text(lang))
                .hint(VerifyMsg::LinkIndexedHint.text(lang))
        }
        ColumnError::Unknown => RowError::new(line, column, VerifyMsg::UnknownColumn { name: &name }.text(lang))
            .hint(VerifyMsg::UnknownColumnHint { state: &state_columns(n).join(",") }.text(lang)),
    })
}

/// Lines that are neither blank nor comments (`#`, `%`: Octave's and MATLAB's).
fn data_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines().enumerate().map(|(k, l)| (k + 1, l)).filter(|(_, l)| {
        let l = l.trim_start();
        !(l.is_empty() || l.starts_with('#') || l.starts_with('%'))
    })
}

fn read_csv(text: &str, n: usize, convention: Convention, lang: Lang) -> Result<Vec<Answer>, RowError> {
    let mut lines = data_lines(text);
    let Some((header_line, header)) = lines.next() else { return Ok(Vec::new()) };
    let separator = Separator::of(header);
    let mut slots: Vec<Slot> = Vec::new();
    let mut names: Vec<&str> = Vec::new();
    for (column, name) in separator.split(header) {
        let s = slot(name, n, convention, lang, header_line, column)?;
        if slots.contains(&s) {
            let name = crate::report::terminal_safe(name);
            return Err(RowError::new(header_line, column, VerifyMsg::Twice { name: &name }.text(lang)));
        }
        slots.push(s);
        names.push(name);
    }
    for (k, name) in state_columns(n).iter().enumerate() {
        if !slots.contains(&Slot::State(k / n, k % n)) {
            let e = RowError::new(header_line, 1, VerifyMsg::MissingState { name }.text(lang));
            return Err(e.hint(VerifyMsg::UnknownColumnHint { state: &state_columns(n).join(",") }.text(lang)));
        }
    }
    // The fields of every row, in the header's order, and where each column goes in them.
    let mut template: Vec<(DumpField, Vec<Option<f64>>)> = Vec::new();
    let mut places: Vec<Option<(usize, usize)>> = Vec::new();
    for slot in &slots {
        places.push(match *slot {
            Slot::Field(c) => {
                let field = DumpField { key: c.key, link: c.link };
                let at = template.iter().position(|(f, _)| *f == field).unwrap_or_else(|| {
                    template.push((field, vec![None; components(c.key)]));
                    template.len() - 1
                });
                Some((at, c.k))
            }
            _ => None,
        });
    }
    let mut answers = Vec::new();
    for (line, text) in lines {
        let all = separator.split(text);
        if all.len() != slots.len() {
            let column = all.get(slots.len()).map_or(text.chars().count() + 1, |f| f.0);
            let message = VerifyMsg::FieldCount { fields: all.len(), header: slots.len() }.text(lang);
            return Err(RowError::new(line, column, message).hint(VerifyMsg::Separators.text(lang)));
        }
        let mut state = JointState::zeros(n);
        let mut given = template.clone();
        for ((((column, value), slot), name), place) in all.iter().zip(&slots).zip(&names).zip(&places) {
            let x = number(value, line, *column, name, lang)?;
            match (*slot, place) {
                (_, Some((at, k))) => given[*at].1[*k] = Some(x),
                (Slot::State(0, j), _) => state.q[j] = x,
                (Slot::State(1, j), _) => state.qd[j] = x,
                (Slot::State(_, j), _) => state.qdd[j] = x,
                _ => {}
            }
        }
        answers.push(Answer { line, state, given });
    }
    Ok(answers)
}

/// A field as a finite number.
fn number(text: &str, line: usize, column: usize, name: &str, lang: Lang) -> Result<f64, RowError> {
    match text.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => {
            let text = crate::report::terminal_safe(text);
            let name = crate::report::terminal_safe(name);
            Err(RowError::new(line, column, VerifyMsg::NotANumber { name: &name, text: &text }.text(lang))
                .hint(VerifyMsg::NotANumberHint.text(lang)))
        }
    }
}

fn read_json(text: &str, n: usize) -> Result<Vec<Answer>, RowError> {
    let line_of = |offset: usize| text[..offset.min(text.len())].matches('\n').count() + 1;
    let mut documents = Vec::new();
    let mut stream = serde_json::Deserializer::from_str(text).into_iter::<Json>();
    loop {
        let before = stream.byte_offset();
        let start = before + text[before..].len() - text[before..].trim_start().len();
        match stream.next() {
            None => break,
            Some(Ok(Json::Array(items))) => documents.extend(items.into_iter().map(|d| (line_of(start), d))),
            Some(Ok(d)) => documents.push((line_of(start), d)),
            Some(Err(e)) => return Err(RowError::new(e.line(), e.column().max(1), without_place(&e.to_string()))),
        }
    }
    documents.into_iter().map(|(line, d)| json_answer(&d, line, n)).collect()
}

fn json_numbers(v: &Json, count: usize, what: &str, line: usize) -> Result<Vec<Option<f64>>, RowError> {
    let flat: Vec<&Json> = match v {
        Json::Array(rows) if rows.iter().all(Json::is_array) => {
            rows.iter().flat_map(|r| r.as_array().into_iter().flatten()).collect()
        }
        Json::Array(items) => items.iter().collect(),
        single => vec![single],
    };
    if flat.len() != count {
        return Err(RowError::new(line, 1, format!("`{what}` has {} numbers, it needs {count}", flat.len())));
    }
    flat.into_iter()
        .map(|x| match x.as_f64() {
            Some(x) if x.is_finite() => Ok(Some(x)),
            _ => Err(RowError::new(line, 1, format!("`{what}` holds `{x}`, not a finite number"))),
        })
        .collect()
}

fn json_answer(d: &Json, line: usize, n: usize) -> Result<Answer, RowError> {
    let Json::Object(object) = d else {
        return Err(RowError::new(line, 1, "each state is a JSON object with q, qd, qdd and the quantities"));
    };
    let known = ["robot", "convention", "dof", "parameters", "gravity", "q", "qd", "qdd", "tau", "links", "steps", "t"];
    if let Some(key) = object.keys().find(|k| !known.contains(&k.as_str())) {
        return Err(RowError::new(line, 1, format!("unknown key `{key}`")).hint(
            "the keys of `trace --format json`: q, qd, qdd, tau, links (with i, R, p, w, wd, vd, vcd, F, N, f, n, tau)",
        ));
    }
    let list = |name: &str| -> Result<Vec<f64>, RowError> {
        let v = object.get(name).ok_or_else(|| RowError::new(line, 1, format!("this state has no `{name}`")))?;
        json_numbers(v, n, name, line).map(|v| v.into_iter().flatten().collect())
    };
    let state = JointState { q: list("q")?, qd: list("qd")?, qdd: list("qdd")? };
    let mut given = Vec::new();
    if let Some(tau) = object.get("tau") {
        for (k, x) in json_numbers(tau, n, "tau", line)?.into_iter().enumerate() {
            given.push((DumpField { key: "tau", link: k + 1 }, vec![x]));
        }
    }
    for entry in object.get("links").and_then(Json::as_array).into_iter().flatten() {
        let i =
            entry.get("i").and_then(Json::as_u64).and_then(|i| usize::try_from(i).ok()).filter(|i| (1..=n).contains(i));
        let i =
            i.ok_or_else(|| RowError::new(line, 1, format!("every entry of `links` needs `i` between 1 and {n}")))?;
        let Json::Object(fields) = entry else { continue };
        for (key, value) in fields {
            if matches!(key.as_str(), "i" | "joint") {
                continue;
            }
            let Some(field) = LINK_FIELDS.into_iter().chain(["tau"]).find(|k| k == key) else {
                return Err(RowError::new(line, 1, format!("links[i = {i}] has an unknown key `{key}`")).hint(
                    format!("the link keys of `trace --format json`: i, joint, {}, tau", LINK_FIELDS.join(", ")),
                ));
            };
            let field = DumpField { key: field, link: i };
            let values = json_numbers(value, components(field.key), &format!("links[i = {i}].{key}"), line)?;
            match given.iter().find(|(f, _)| *f == field) {
                Some((_, earlier)) if *earlier != values => {
                    return Err(RowError::new(line, 1, format!("`tau[{i}]` and `links[i = {i}].tau` differ")));
                }
                Some(_) => {}
                None => given.push((field, values)),
            }
        }
    }
    Ok(Answer { line, state, given })
}
