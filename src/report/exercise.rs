//! An exercise as a problem sheet to print (LaTeX) or read (Markdown): the statement, the DH
//! table and the drawing of the arm at the given state, the data, the state, what to
//! compute and room to answer; then, after a page break, the key: τ at the state, τ in
//! closed form (textbook form, decimals as the data have them, as `derive` prints them) and
//! the last link's ω and v̇.

use super::display::{Row, align, latex_width};
use super::handout::{arm, constant, latex_text, number, parameters, word};
use super::latex::{column, document, small_column, state_line};
use super::{compact, compact_list, html_safe, state_units, tau_units};
use crate::dynamics::{JointKind, Quantity, Value, trace};
use crate::i18n::document::DocMsg;
use crate::i18n::{Lang, Message};
use crate::robot::RobotModel;
use std::fmt::Write;

/// What an exercise sheet is about: the arm (loaded from the generated file) and its number.
pub struct Exercise<'a> {
    /// The generated arm.
    pub model: &'a RobotModel,
    /// The seed it was generated from.
    pub seed: u64,
    /// With the key (after a page break), or the students' sheet alone.
    pub key: bool,
    /// The sheet's language.
    pub lang: Lang,
}

/// The widest term of a closed form in the key, in points (wider terms are multiplied out).
const KEY_TERM_PT: f64 = 220.0;

/// τ in closed form, textbook layout, one `(LaTeX, Unicode)` pair per joint.
fn closed_forms(model: &RobotModel) -> Vec<(String, String)> {
    let joints = model.joint_kinds();
    crate::derive::tau_newton_euler(model)
        .iter()
        .map(|t| {
            let f = crate::derive::textbook(t);
            let latex = f.clone().fit(KEY_TERM_PT, &|t| latex_width(&t.latex(&joints))).latex(&joints);
            (latex, f.unicode(&joints))
        })
        .collect()
}

/// The last link's ω and v̇ at the state, in its frame.
fn last_link(result: &crate::dynamics::Trace<f64>, n: usize) -> Vec<(Quantity, Vec<f64>)> {
    [Quantity::Omega, Quantity::VDot]
        .into_iter()
        .filter_map(|q| match result.get(q, n).map(|s| &s.value) {
            Some(Value::Vector(v)) => Some((q, v.iter().copied().collect())),
            _ => None,
        })
        .collect()
}

/// The LaTeX symbol of ω or v̇ in frame n.
fn latex_symbol(q: Quantity, n: usize) -> String {
    let symbol = if q == Quantity::Omega { r"\omega" } else { r"\dot{v}" };
    format!("{{}}^{{{n}}}{symbol}_{{{n}}}")
}

/// The exercise as a LaTeX document.
pub fn latex(e: &Exercise) -> String {
    let Exercise { model, seed, key, lang } = *e;
    let robot = model.numeric();
    let state = model.default_state();
    let kinds = model.joints();
    let n = model.dof();
    let mut out = String::new();
    let _ = writeln!(out, "{}\\par\\smallskip", word(lang, &DocMsg::Statement { links: n, joints: &kinds }));
    let _ = writeln!(out, "{}\\par", word(lang, &DocMsg::Convention(model.convention)));
    out.push_str(&arm(model, &robot, &state.q, lang, &DocMsg::Drawing { links: n }));
    let _ = writeln!(out, r"\subsection*{{{}}}", word(lang, &DocMsg::Data));
    let _ = writeln!(out, "{}\\par", parameters(model, lang));
    let _ = writeln!(
        out,
        "{}\\par",
        latex_text(lang, &[r"{}^{i}P_{ci}", r"{}^{ci}I_{i}"], |m| DocMsg::InertialData { p_c: m[0], inertia: m[1] })
    );
    let rows: Vec<Row> = model
        .links
        .iter()
        .enumerate()
        .map(|(k, l)| {
            let i = k + 1;
            let p_c: Vec<String> = l.p_c.iter().map(constant).collect();
            let diagonal: Vec<String> = (0..3).map(|r| constant(&l.inertia[r][r])).collect();
            // The mass is said only when it is not the parameter `m_i` of the list above.
            let mass = constant(&l.mass);
            let head = if mass == format!("m_{{{i}}}") { String::new() } else { format!(r"m_{{{i}}} = {mass},\quad ") };
            Row::new(
                format!("{{}}^{{{i}}}P_{{c{i}}}"),
                format!(
                    r"= {},\quad {head}{{}}^{{c{i}}}I_{{{i}}} = \operatorname{{diag}}\left({}\right)",
                    small_column(&p_c),
                    diagonal.join(", ")
                ),
            )
        })
        .collect();
    let _ = write!(out, "\\begin{{align*}}\n{}\\end{{align*}}\n", align(&rows));
    out.push_str(&state_line(&robot, &state, lang));
    let _ = writeln!(out, r"\subsection*{{{}}}", word(lang, &DocMsg::Tasks));
    let forward = r"{}^{i}\omega_{i},\ {}^{i}\dot{\omega}_{i},\ {}^{i}\dot{v}_{i},\ {}^{i}\dot{v}_{ci}";
    let backward = r"{}^{i}F_{i},\ {}^{i}N_{i},\ f,\ n,\ \tau_{i}";
    let _ = writeln!(out, "\\begin{{enumerate}}");
    let _ = writeln!(
        out,
        "\\item {}",
        latex_text(lang, &[forward], |m| DocMsg::TaskForward { links: n, quantities: m[0] })
    );
    let _ = writeln!(
        out,
        "\\item {}",
        latex_text(lang, &[backward], |m| DocMsg::TaskBackward { links: n, quantities: m[0] })
    );
    let _ = writeln!(out, "\\item {}", latex_text(lang, &[], |_| DocMsg::TaskClosedForm));
    let _ = writeln!(out, "\\end{{enumerate}}");
    let _ = writeln!(
        out,
        "\\vfill\\noindent\\fbox{{\\parbox[t][0.3\\textheight]{{\\dimexpr\\linewidth-2\\fboxsep-2\\fboxrule}}{{\\textbf{{{}}}}}}}",
        word(lang, &DocMsg::Answer)
    );
    if key {
        let result = trace(&robot, &state);
        let _ = writeln!(out, "\\newpage\\section*{{{}}}", word(lang, &DocMsg::Key { seed }));
        let tau: Vec<String> =
            result.tau.iter().zip(tau_units(&robot)).map(|(x, u)| format!(r"{}\,{}", number(*x), u.latex)).collect();
        let _ = writeln!(out, "{}: \\[ \\tau = {} \\]", word(lang, &DocMsg::KeyNumeric), column(&tau));
        let symbols: Vec<String> = last_link(&result, n).iter().map(|(q, _)| latex_symbol(*q, n)).collect();
        let values: Vec<String> = last_link(&result, n)
            .iter()
            .map(|(q, v)| {
                let entries: Vec<String> = v.iter().map(|x| number(*x)).collect();
                format!("{} = {}", latex_symbol(*q, n), column(&entries))
            })
            .collect();
        let both = symbols.join(r"\text{, }");
        let _ = writeln!(
            out,
            "{}: \\[ {} \\]",
            latex_text(lang, &[&both], |m| DocMsg::KeyLastLink { quantities: m[0] }),
            values.join(r",\qquad ")
        );
        let _ = writeln!(out, "{}:", word(lang, &DocMsg::KeyClosedForm));
        let rows: Vec<Row> = closed_forms(model)
            .into_iter()
            .enumerate()
            .map(|(k, (latex, _))| Row::new(format!(r"\tau_{{{}}}", k + 1), format!("= {latex}")))
            .collect();
        let _ = write!(out, "\\begin{{align*}}\n{}\\end{{align*}}\n", align(&rows));
    }
    document(lang, &word(lang, &DocMsg::ExerciseHeading { seed, joints: &kinds }), &out)
}

/// The exercise in Markdown (math in `$…$`; no drawing: Markdown has no vector figure).
pub fn markdown(e: &Exercise) -> String {
    let Exercise { model, seed, key, lang } = *e;
    let robot = model.numeric();
    let state = model.default_state();
    let kinds = model.joints();
    let n = model.dof();
    let words = |m: DocMsg| html_safe(&m.text(lang));
    let math = |m: &str| format!("${m}$");
    let mut out = String::new();
    let _ = writeln!(out, "# {}\n", words(DocMsg::ExerciseHeading { seed, joints: &kinds }));
    let _ = writeln!(
        out,
        "{}\n\n{}\n",
        words(DocMsg::Statement { links: n, joints: &kinds }),
        words(DocMsg::Convention(model.convention))
    );
    let _ = writeln!(out, "## {}\n", words(DocMsg::DhTable));
    let _ = writeln!(
        out,
        "| $i$ | $\\theta_i$ | $d_i$ | $a_i$ | $\\alpha_i$ | {} |\n|---|---|---|---|---|---|",
        words(DocMsg::JointColumn)
    );
    for (k, l) in model.links.iter().enumerate() {
        let i = k + 1;
        let (theta, d) = match l.joint {
            JointKind::Revolute => (format!(r"\theta_{{{i}}} + {}", constant(&l.theta)), constant(&l.d)),
            JointKind::Prismatic => (constant(&l.theta), format!("d_{{{i}}} + {}", constant(&l.d))),
        };
        let theta = theta.trim_end_matches(" + 0").to_string();
        let d = d.trim_end_matches(" + 0").to_string();
        let _ = writeln!(
            out,
            "| {i} | {} | {} | {} | {} | {} |",
            math(&theta),
            math(&d),
            math(&constant(&l.a)),
            math(&constant(&l.alpha)),
            words(DocMsg::Joint(l.joint))
        );
    }
    let _ = writeln!(out, "\n## {}\n", words(DocMsg::Data));
    let parameters: Vec<String> =
        model.parameters.iter().map(|p| format!("{} = {}", html_safe(&p.name), p.value)).collect();
    let _ = writeln!(out, "- {}: {}", words(DocMsg::Parameters), parameters.join(", "));
    for (k, l) in model.links.iter().enumerate() {
        let i = k + 1;
        let p_c: Vec<String> = l.p_c.iter().map(constant).collect();
        let diagonal: Vec<String> = (0..3).map(|r| constant(&l.inertia[r][r])).collect();
        let _ = writeln!(
            out,
            "- $m_{{{i}}} = {}$, ${{}}^{{{i}}}P_{{c{i}}} = \\left[{}\\right]^{{T}}$, ${{}}^{{c{i}}}I_{{{i}}} = \\operatorname{{diag}}\\left({}\\right)$",
            constant(&l.mass),
            p_c.join(", "),
            diagonal.join(", ")
        );
    }
    let _ = writeln!(
        out,
        "- {}: q = {}, q̇ = {}, q̈ = {}, ⁰g = {} m/s²",
        words(DocMsg::State),
        super::with_units(&state.q, state_units(&robot, 0), compact),
        super::with_units(&state.qd, state_units(&robot, 1), compact),
        super::with_units(&state.qdd, state_units(&robot, 2), compact),
        compact_list(robot.gravity.as_slice())
    );
    let _ = writeln!(out, "\n## {}\n", words(DocMsg::Tasks));
    let _ = writeln!(out, "1. {}", words(DocMsg::TaskForward { links: n, quantities: "ⁱωᵢ, ⁱω̇ᵢ, ⁱv̇ᵢ, ⁱv̇ci" }));
    let _ = writeln!(out, "2. {}", words(DocMsg::TaskBackward { links: n, quantities: "ⁱFᵢ, ⁱNᵢ, f, n, τᵢ" }));
    let _ = writeln!(out, "3. {}", words(DocMsg::TaskClosedForm));
    if key {
        let result = trace(&robot, &state);
        let _ = writeln!(out, "\n---\n\n## {}\n", words(DocMsg::Key { seed }));
        let _ = writeln!(
            out,
            "- {}: τ = {}",
            words(DocMsg::KeyNumeric),
            super::tau_with_units(&robot, &result.tau, compact)
        );
        let quantities: Vec<String> = last_link(&result, n).iter().map(|(q, _)| q.notation(n)).collect();
        let values: Vec<String> =
            last_link(&result, n).iter().map(|(q, v)| format!("{} = {}", q.notation(n), compact_list(v))).collect();
        let _ = writeln!(
            out,
            "- {}: {}",
            words(DocMsg::KeyLastLink { quantities: &quantities.join(", ") }),
            values.join("; ")
        );
        let _ = writeln!(out, "- {}:", words(DocMsg::KeyClosedForm));
        for (k, (latex, _)) in closed_forms(model).into_iter().enumerate() {
            let _ = writeln!(out, "  - $\\tau_{{{}}} = {latex}$", k + 1);
        }
    }
    out
}
