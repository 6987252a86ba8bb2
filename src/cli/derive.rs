//! `nelab derive ROBOT`: closed forms — τ, M/V/G, or every step — symbolically.

use super::{CliError, Failure, bounded, state::apply_overrides};
use crate::derive::emit::record_tau;
use crate::derive::{
    Mvg, christoffel, coriolis, skew_defects, split, tau_lagrange, tau_newton_euler, textbook, with_parameter_values,
};
use crate::dynamics::{JointKind, Step, Value, trace};
use crate::report::latex::escape;
use crate::report::substitute::{Operands, bmatrix, substitute};
use crate::robot::{RobotModel, resolve};
use crate::symbolic::{Expr, Form, Language, budget, code};
use std::fmt::Write as _;
use std::io::Write;

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeriveForm {
    /// The joint torques τ.
    Tau,
    /// τ = M(q) q̈ + V(q, q̇) + G(q).
    Mvg,
    /// Every quantity of every step of the recursion.
    Trace,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The recursion of the notes (Craig's for modified DH).
    NewtonEuler,
    /// Euler–Lagrange equations from the energies, independently.
    Lagrange,
}

#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeriveFormat {
    Unicode,
    Latex,
    Plain,
    Json,
    Rust,
    C,
    Python,
}

/// What `derive` was asked for.
#[derive(clap::Args, Debug, Clone)]
pub struct DeriveArgs {
    /// A bundled robot id or a path to a .toml file.
    pub robot: String,
    /// What to derive.
    #[arg(long, value_enum, default_value_t = DeriveForm::Tau)]
    pub form: DeriveForm,
    /// How to derive it (the closed forms agree exactly).
    #[arg(long, value_enum, default_value_t = Method::NewtonEuler)]
    pub method: Method,
    /// Output format.
    #[arg(long, value_enum, default_value_t = DeriveFormat::Unicode)]
    pub format: DeriveFormat,
    /// Substitute the parameters' values (after --set).
    #[arg(long)]
    pub numeric: bool,
    /// With --form mvg: also V in Christoffel form (the index convention is printed with it).
    #[arg(long)]
    pub christoffel: bool,
    /// With --form mvg: also the Coriolis matrix C(q, q̇), V = C q̇, with the exact check that
    /// Ṁ − 2C is skew-symmetric.
    #[arg(long)]
    pub coriolis: bool,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

/// A named value to print (one expression, or a vector of three): its name in plain,
/// Unicode and LaTeX.
struct Item {
    plain: String,
    unicode: String,
    latex: String,
    values: Vec<Expr>,
    /// For a step of the recursion: its formula with the symbolic values put in (LaTeX).
    substituted: Option<String>,
}

/// `i` as subscript digits: ₁₂.
fn sub(i: usize) -> String {
    crate::dynamics::latex_to_unicode(&format!("_{{{i}}}"))
}

fn item(plain: String, unicode: String, latex: String, value: Expr) -> Item {
    Item { plain, unicode, latex, values: vec![value], substituted: None }
}

/// `[a, b, c]` for a vector, `a` for one value.
fn join(parts: Vec<String>, open: &str, separator: &str, close: &str) -> String {
    if parts.len() == 1 {
        parts.into_iter().next().unwrap_or_default()
    } else {
        format!("{open}{}{close}", parts.join(separator))
    }
}

fn tau_items(tau: &[Expr]) -> Vec<Item> {
    tau.iter()
        .enumerate()
        .map(|(k, t)| {
            item(format!("tau{}", k + 1), format!("τ{}", sub(k + 1)), format!(r"\tau_{{{}}}", k + 1), t.clone())
        })
        .collect()
}

fn mvg_items(mvg: &Mvg, with_christoffel: bool, with_coriolis: bool) -> Vec<Item> {
    let n = mvg.g.len();
    let mut items = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let (a, b) = (i + 1, j + 1);
            items.push(item(
                format!("M{a}{b}"),
                format!("M{}{}", sub(a), sub(b)),
                format!("M_{{{a}{b}}}"),
                mvg.m[i][j].clone(),
            ));
        }
    }
    for (i, v) in mvg.v.iter().enumerate() {
        items.push(item(format!("V{}", i + 1), format!("V{}", sub(i + 1)), format!("V_{{{}}}", i + 1), v.clone()));
    }
    for (i, g) in mvg.g.iter().enumerate() {
        items.push(item(format!("G{}", i + 1), format!("G{}", sub(i + 1)), format!("G_{{{}}}", i + 1), g.clone()));
    }
    if with_coriolis {
        for (i, row) in coriolis(&christoffel(&mvg.m)).iter().enumerate() {
            for (j, c) in row.iter().enumerate() {
                let (a, b) = (i + 1, j + 1);
                items.push(item(
                    format!("C{a}{b}"),
                    format!("C{}{}", sub(a), sub(b)),
                    format!("C_{{{a}{b}}}"),
                    c.clone(),
                ));
            }
        }
    }
    if with_christoffel {
        let gamma = christoffel(&mvg.m);
        for (i, row) in gamma.iter().enumerate() {
            for (j, col) in row.iter().enumerate() {
                for (k, c) in col.iter().enumerate().filter(|(k, c)| !c.is_zero() && *k >= j) {
                    let (a, b, d) = (i + 1, j + 1, k + 1);
                    let (name, uni, tex) = (
                        format!("Gamma{a}{b}{d}"),
                        format!("Γ{}{}{}", sub(a), sub(b), sub(d)),
                        format!(r"\Gamma_{{{a}{b}{d}}}"),
                    );
                    // Γᵢⱼₖ = Γᵢₖⱼ: list each pair once, noting the symmetry.
                    items.push(item(name, uni, tex, c.clone()));
                }
            }
        }
    }
    items
}

fn trace_items(model: &RobotModel, numeric: bool) -> Vec<Item> {
    let robot = model.symbolic();
    let state = model.symbolic_state();
    let result = trace(&robot, &state);
    let joints = model.joint_kinds();
    let show = |e: &Expr| {
        let e = if numeric { with_parameter_values(model, e) } else { e.clone() };
        let f = if numeric { textbook(&e).with_decimals() } else { textbook(&e) };
        let text = f.latex(&joints);
        if matches!(f, Form::Sum(_)) { format!(r"\left({text}\right)") } else { text }
    };
    let operands = Operands { robot: &robot, state: &state, trace: &result, show: &show };
    result
        .steps
        .iter()
        .map(|step| {
            let values: Vec<Expr> = match &step.value {
                Value::Vector(v) => v.iter().cloned().collect(),
                Value::Scalar(x) => vec![x.clone()],
            };
            let values =
                values.into_iter().map(|v| if numeric { with_parameter_values(model, &v) } else { v }).collect();
            let label = step.equation.label();
            Item {
                plain: format!("{}_{}_{}", step.quantity.name(), step.frame, step.link),
                unicode: format!("{label:<8} {}", step.notation()),
                latex: format!(r"\text{{{}}}\quad {}", escape(&label), latex_notation(step)),
                values,
                substituted: Some(substitute(&operands, step)).filter(|w| !w.rhs.is_empty()).map(|w| {
                    let formula = step.equation.formula_latex(step.link, model.dof());
                    let rhs = formula.split_once(" = ").map_or(formula.clone(), |(_, r)| r.to_string());
                    let mut text = format!(r"&= {rhs} \\ &= {} \\", w.rhs);
                    for (name, rows) in &w.where_ {
                        text.push_str(&format!(r" &\qquad\text{{where }} {name} = {} \\", bmatrix(rows)));
                    }
                    text
                }),
            }
        })
        .collect()
}

fn latex_notation(step: &Step<Expr>) -> String {
    use crate::dynamics::Quantity;
    let f = step.frame;
    let (symbol, subscript) = match step.quantity {
        Quantity::Tau => return format!(r"\tau_{{{}}}", step.link),
        Quantity::Omega => (r"\omega".to_string(), f.to_string()),
        Quantity::OmegaDot => (r"\dot{\omega}".to_string(), f.to_string()),
        Quantity::VDot => (r"\dot{v}".to_string(), f.to_string()),
        Quantity::VcDot => (r"\dot{v}".to_string(), format!("c{f}")),
        other => (other.name().to_string(), f.to_string()),
    };
    format!("{{}}^{{{f}}}{symbol}_{{{subscript}}}")
}

pub(crate) fn run(args: &DeriveArgs, out: &mut dyn Write) -> Result<(), Failure> {
    let mut model = resolve(&args.robot)?;
    apply_overrides(&mut model, &args.set)?;
    for (flag, set) in [("--christoffel", args.christoffel), ("--coriolis", args.coriolis)] {
        if set && args.form != DeriveForm::Mvg {
            return Err(CliError::new(format!("{flag} goes with --form mvg"))
                .hint(format!("nelab derive ROBOT --form mvg {flag}"))
                .into());
        }
    }
    if args.form == DeriveForm::Trace && args.method == Method::Lagrange {
        return Err(CliError::new("--form trace shows the steps of the Newton–Euler recursion")
            .hint("drop --method lagrange")
            .into());
    }
    let language = match args.format {
        DeriveFormat::Rust => Some(Language::Rust),
        DeriveFormat::C => Some(Language::C),
        DeriveFormat::Python => Some(Language::Python),
        _ => None,
    };
    if let Some(language) = language
        && args.form == DeriveForm::Tau
        && args.method == Method::NewtonEuler
    {
        // τ for machines: straight-line code recorded from the recursion itself (numbers,
        // nothing expanded, so any number of links).
        let program = record_tau(&model, args.numeric);
        let function = format!("{}_tau", model.id);
        let body = match language {
            Language::Rust => program.to_rust(&function),
            Language::C => program.to_c(&function),
            Language::Python => program.to_python(&function),
        };
        out.write_all(body.as_bytes())?;
        return Ok(());
    }
    let what = format!("the closed form of `{}` ({} links)", model.id, model.dof());
    let hint = "symbolic closed forms grow fast with the links and the digits of the data: `nelab trace` works out any arm numerically, and `derive --format rust|c|python` writes τ as code without expanding it";
    let text = bounded(&what, hint, || derive_text(&model, args, language))?;
    out.write_all(text.as_bytes())?;
    Ok(())
}

/// The closed forms asked for, as text.
fn derive_text(model: &RobotModel, args: &DeriveArgs, language: Option<Language>) -> Result<String, Failure> {
    let tau = match args.method {
        Method::NewtonEuler => tau_newton_euler(model),
        Method::Lagrange => tau_lagrange(model),
    };
    if budget::exhausted() {
        return Ok(String::new());
    }
    if tau.iter().any(Expr::is_undefined) {
        return Err(CliError::new(format!(
            "the closed form of `{}` is undefined: a division by zero or the root of a negative number in its values",
            model.id
        ))
        .hint("check the robot file's expressions (`nelab show ROBOT`)")
        .into());
    }
    let tau: Vec<Expr> = if args.numeric { tau.iter().map(|t| with_parameter_values(model, t)).collect() } else { tau };
    let items = match args.form {
        DeriveForm::Tau => tau_items(&tau),
        DeriveForm::Mvg => mvg_items(&split(&tau), args.christoffel, args.coriolis),
        DeriveForm::Trace => trace_items(model, args.numeric),
    };
    if budget::exhausted() {
        return Ok(String::new());
    }
    let joints = model.joint_kinds();
    let layout = |e: &Expr| if args.numeric { textbook(e).with_decimals() } else { textbook(e) };
    let result = match (args.format, language) {
        (_, Some(language)) => {
            let forms: Vec<Form> = items.iter().flat_map(|i| i.values.iter().map(layout)).collect();
            let parameters: Vec<String> =
                if args.numeric { vec![] } else { model.parameters.iter().map(|p| p.name.clone()).collect() };
            let outputs: Vec<&str> = items.iter().map(|i| i.plain.as_str()).collect();
            let mut text = format!("{} outputs: {}\n", comment(language), outputs.join(", "));
            let function = format!("{}_{}", model.id, form_word(args.form));
            text.push_str(&code(&function, &forms, &parameters, &joints, language));
            text
        }
        (DeriveFormat::Unicode, _) => unicode(model, args, &tau, &items, &joints, &layout),
        (DeriveFormat::Latex, _) => latex(model, args, &tau, &items, &joints, &layout),
        (DeriveFormat::Json, _) => json(model, args, &tau),
        _ => items
            .iter()
            .map(|i| {
                format!(
                    "{} = {}\n",
                    i.plain,
                    join(i.values.iter().map(|v| layout(v).plain()).collect(), "[", ", ", "]")
                )
            })
            .collect(),
    };
    Ok(result)
}

fn comment(language: Language) -> &'static str {
    match language {
        Language::Python => "#",
        _ => "//",
    }
}

fn form_word(form: DeriveForm) -> &'static str {
    match form {
        DeriveForm::Tau => "tau",
        DeriveForm::Mvg => "mvg",
        DeriveForm::Trace => "trace",
    }
}

fn heading(model: &RobotModel, args: &DeriveArgs) -> String {
    let what = match args.form {
        DeriveForm::Tau => "closed-form joint torques",
        DeriveForm::Mvg => "τ = M(q) q̈ + V(q, q̇) + G(q)",
        DeriveForm::Trace => "every step of the recursion, symbolically",
    };
    let method = match args.method {
        Method::NewtonEuler => "Newton–Euler",
        Method::Lagrange => "Euler–Lagrange",
    };
    let parameters = if args.numeric {
        "parameters substituted".to_string()
    } else {
        format!("parameters: {}", model.parameters.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(", "))
    };
    format!("{} — {}: {what} ({method}, textbook form; {parameters})", model.id, model.name)
}

fn unicode(
    model: &RobotModel,
    args: &DeriveArgs,
    tau: &[Expr],
    items: &[Item],
    joints: &[JointKind],
    layout: &dyn Fn(&Expr) -> Form,
) -> String {
    let mut out = heading(model, args) + "\n\n";
    for (text, _) in definitions(args) {
        let _ = writeln!(out, "{text}");
    }
    if !definitions(args).is_empty() {
        out.push('\n');
    }
    let mut total = 0;
    let mut expanded = 0;
    for i in items {
        let forms: Vec<Form> = i.values.iter().map(layout).collect();
        total += forms.iter().map(Form::operation_count).sum::<usize>();
        expanded += i.values.iter().map(Expr::operation_count).sum::<usize>();
        let _ = writeln!(
            out,
            "{} = {}",
            i.unicode,
            join(forms.iter().map(|f| f.unicode(joints)).collect(), "[", ", ", "]")
        );
    }
    if let Some((check, _)) = skew_check(args, tau) {
        let _ = writeln!(out, "\n{check}");
    }
    if args.form != DeriveForm::Trace {
        let _ = writeln!(out, "\noperations: {total} in textbook form ({expanded} expanded)");
    }
    out
}

/// What `--christoffel` and `--coriolis` print before the entries: their definitions and
/// index conventions (Unicode, LaTeX), so that they can be compared with a textbook's.
fn definitions(args: &DeriveArgs) -> Vec<(&'static str, &'static str)> {
    let mut lines = Vec::new();
    if args.christoffel || args.coriolis {
        lines.push((
            "Γᵢⱼₖ = ½ (∂Mᵢⱼ/∂qₖ + ∂Mᵢₖ/∂qⱼ − ∂Mⱼₖ/∂qᵢ), Christoffel symbols of the first kind, i the row of τ: Vᵢ = Σⱼₖ Γᵢⱼₖ q̇ⱼ q̇ₖ.",
            r"\Gamma_{ijk} = \tfrac12 \left( \frac{\partial M_{ij}}{\partial q_k} + \frac{\partial M_{ik}}{\partial q_j} - \frac{\partial M_{jk}}{\partial q_i} \right), \quad V_i = \sum_{j,k} \Gamma_{ijk}\, \dot q_j \dot q_k",
        ));
        lines.push((
            "Γᵢⱼₖ = Γᵢₖⱼ (each pair is listed once). Spong writes the row last: his cᵢⱼₖ is Γₖᵢⱼ here (c₁₁₂ = Γ₂₁₁).",
            r"\Gamma_{ijk} = \Gamma_{ikj}; \text{ Spong's } c_{ijk} = \Gamma_{kij}",
        ));
    }
    if args.coriolis {
        lines.push((
            "Cᵢⱼ = Σₖ Γᵢⱼₖ q̇ₖ, so that V = C(q, q̇) q̇ and Ṁ − 2C is skew-symmetric.",
            r"C_{ij} = \sum_k \Gamma_{ijk}\, \dot q_k, \quad V = C(q, \dot q)\, \dot q",
        ));
    }
    lines
}

/// With `--coriolis`: the exact check that Ṁ − 2C is skew-symmetric, as a sentence (Unicode, LaTeX).
fn skew_check(args: &DeriveArgs, tau: &[Expr]) -> Option<(String, String)> {
    if !args.coriolis {
        return None;
    }
    let mvg = split(tau);
    let defects = skew_defects(&mvg.m, &coriolis(&christoffel(&mvg.m)));
    Some(if defects.is_empty() {
        (
            "check: Ṁ − 2C is skew-symmetric — every (Ṁ − 2C)ᵢⱼ + (Ṁ − 2C)ⱼᵢ is exactly 0.".into(),
            r"\dot M - 2C \text{ is skew-symmetric: } (\dot M - 2C) + (\dot M - 2C)^T = 0 \text{ exactly.}".into(),
        )
    } else {
        let at: Vec<String> = defects.iter().map(|(i, j)| format!("({}, {})", i + 1, j + 1)).collect();
        let text = format!("check FAILED: Ṁ − 2C is not skew-symmetric at {}", at.join(", "));
        (text.clone(), format!(r"\text{{{}}}", escape(&text)))
    })
}

fn latex(
    model: &RobotModel,
    args: &DeriveArgs,
    tau: &[Expr],
    items: &[Item],
    joints: &[JointKind],
    layout: &dyn Fn(&Expr) -> Form,
) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "\\documentclass{{article}}\n\\usepackage[utf8]{{inputenc}}\n\\usepackage{{amsmath}}\n\\allowdisplaybreaks\n\\begin{{document}}"
    );
    let _ = writeln!(out, "\\section*{{{}}}", escape(&heading(model, args)));
    for (_, definition) in definitions(args) {
        let _ = writeln!(out, "\\[ {definition} \\]");
    }
    let _ = writeln!(out, "\\begin{{align*}}");
    for i in items {
        let parts = i.values.iter().map(|v| layout(v).latex(joints)).collect();
        let value = join(parts, r"\begin{bmatrix}", r" \\ ", r"\end{bmatrix}");
        match &i.substituted {
            Some(worked) => {
                let _ = writeln!(out, "{} {worked}\n&= {value} \\\\", i.latex);
            }
            None => {
                let _ = writeln!(out, "{} &= {value} \\\\", i.latex);
            }
        }
    }
    let _ = writeln!(out, "\\end{{align*}}");
    if let Some((_, check)) = skew_check(args, tau) {
        let _ = writeln!(out, "\\[ {check} \\]");
    }
    let _ = writeln!(out, "\\end{{document}}");
    out
}

fn json(model: &RobotModel, args: &DeriveArgs, tau: &[Expr]) -> String {
    // Each closed form in the three spellings that parse back (SPEC §2).
    let joints = model.joint_kinds();
    let plain = |e: &Expr| {
        let form = textbook(e);
        serde_json::json!({"plain": form.plain(), "unicode": form.unicode(&joints), "latex": form.latex(&joints)})
    };
    let mut doc = serde_json::json!({
        "robot": model.id,
        "dof": model.dof(),
        "parameters": if args.numeric { vec![] } else { model.parameters.iter().map(|p| p.name.clone()).collect::<Vec<_>>() },
        "tau": tau.iter().map(plain).collect::<Vec<_>>(),
    });
    if args.form == DeriveForm::Mvg {
        let mvg = split(tau);
        doc["M"] =
            serde_json::json!(mvg.m.iter().map(|row| row.iter().map(plain).collect::<Vec<_>>()).collect::<Vec<_>>());
        doc["V"] = serde_json::json!(mvg.v.iter().map(plain).collect::<Vec<_>>());
        doc["G"] = serde_json::json!(mvg.g.iter().map(plain).collect::<Vec<_>>());
        let gamma = christoffel(&mvg.m);
        if args.coriolis {
            let c = coriolis(&gamma);
            doc["C"] =
                serde_json::json!(c.iter().map(|row| row.iter().map(plain).collect::<Vec<_>>()).collect::<Vec<_>>());
        }
        if args.christoffel {
            let entries = |row: &Vec<Vec<Expr>>| {
                row.iter().map(|col| col.iter().map(plain).collect::<Vec<_>>()).collect::<Vec<_>>()
            };
            doc["Gamma"] = serde_json::json!(gamma.iter().map(entries).collect::<Vec<_>>());
        }
    }
    serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n"
}
