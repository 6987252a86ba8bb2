//! `nelab derive ROBOT`: closed forms — τ, M/V/G, or every step — symbolically.

use super::{CliError, Failure, bounded, document_lang};
use crate::derive::emit::{record_expressions, record_tau};
use crate::derive::{
    Mvg, christoffel, coriolis, evaluate_constants, skew_defects, split, tau_lagrange, tau_newton_euler, textbook,
    with_parameter_values,
};
use crate::dynamics::{JointKind, Step, Value, trace};
use crate::i18n::document::DocMsg;
use crate::report::display::{self, Row, TERMINAL_COLUMNS, latex_width};
use crate::report::latex::escape;
use crate::report::latex::{named_latex, put_in};
use crate::robot::{Floats, RobotModel, resolve_with};
use crate::symbolic::{Expr, Form, Language, Numbers, budget};
use crate::workbench::apply_overrides;
use std::cell::Cell;
use std::fmt::Write as _;
use std::io::Write;

#[expect(missing_docs, reason = "clap reads doc comments as help text: the variants' docs are the help")]
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeriveForm {
    /// The joint torques τ.
    Tau,
    /// τ = M(q) q̈ + V(q, q̇) + G(q).
    Mvg,
    /// Every quantity of every step of the recursion.
    Trace,
}

#[expect(missing_docs, reason = "clap reads doc comments as help text: the variants' docs are the help")]
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The recursion of the notes (Craig's for modified DH).
    NewtonEuler,
    /// Euler–Lagrange equations from the energies, independently.
    Lagrange,
}

#[expect(missing_docs, reason = "clap reads doc comments as help text: the format names need none")]
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeriveFormat {
    Unicode,
    Latex,
    Markdown,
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
    /// Significant digits of the numbers in Unicode and LaTeX (default 4; the header says
    /// when numbers are rounded). Plain and JSON stay exact.
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(1..=30), conflicts_with = "exact")]
    pub digits: Option<u32>,
    /// Exact rationals in every format (12428185949/8000000000), and with --numeric the
    /// functions of constants kept (cos(3/10)).
    #[arg(long)]
    pub exact: bool,
    /// Override a parameter: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Keep every number of the robot file as written: without it, a float that is the
    /// nearest double to kπ/m or to a short decimal (1.5707963267948966, 0.43180000000000002)
    /// is read as that exact value (π/2, 0.4318), with a notice.
    #[arg(long)]
    pub literal: bool,
}

/// How closed forms are laid out for one output: the textbook form, with its numbers
/// written for people (rounded), exactly (decimals that read back), or as fractions (`--exact`).
struct Layout {
    numbers: Option<Numbers>,
    /// Whether a number has been rounded so far.
    rounded: Cell<bool>,
}

impl Layout {
    fn new(args: &DeriveArgs, for_people: bool) -> Layout {
        // With --numeric every number is data: no fraction is a formula's own.
        let fractions_up_to = if args.numeric { 1 } else { Numbers::FRACTIONS_UP_TO };
        let numbers = (!args.exact).then(|| {
            if for_people {
                Numbers::rounded(args.digits.unwrap_or(Numbers::DIGITS), fractions_up_to)
            } else {
                Numbers::exact(fractions_up_to)
            }
        });
        Layout { numbers, rounded: Cell::new(false) }
    }

    fn form(&self, e: &Expr) -> Form {
        let form = textbook(e);
        let Some(numbers) = self.numbers else { return form };
        let (form, rounded) = form.with_numbers(numbers);
        if rounded {
            self.rounded.set(true);
        }
        form
    }

    /// The digits numbers were rounded to, if any was.
    fn rounded_to(&self) -> Option<u32> {
        self.numbers.and_then(|n| n.digits).filter(|_| self.rounded.get())
    }
}

/// What a closed form's numbers are with `--numeric`: the parameters' values put in and,
/// unless `--exact`, the functions of constants evaluated (cos(3/10) → 0.9553…).
fn values(model: &RobotModel, args: &DeriveArgs, e: &Expr) -> Expr {
    match (args.numeric, args.exact) {
        (false, _) => e.clone(),
        (true, true) => with_parameter_values(model, e),
        (true, false) => evaluate_constants(&with_parameter_values(model, e)),
    }
}

/// A named value to print (one expression, or a vector of three): its name in plain,
/// Unicode and LaTeX.
struct Item {
    plain: String,
    unicode: String,
    latex: String,
    values: Vec<Expr>,
    /// For a step of the recursion: the worked step as a LaTeX display (formula, values put
    /// in, result).
    substituted: Option<String>,
    /// For a step of the recursion: what JSON says of it.
    step: Option<StepFacts>,
}

/// A step of the recursion as `--form trace --format json` gives it besides its value.
struct StepFacts {
    phase: String,
    link: usize,
    quantity: &'static str,
    frame: usize,
    equation: String,
    formula_unicode: String,
    formula_latex: String,
    /// The formula's right-hand side with the values put in, and the matrices it names (LaTeX).
    substituted: Option<(String, Vec<(String, String)>)>,
}

/// `i` as subscript digits: ₁₂.
fn sub(i: usize) -> String {
    crate::scripts::lowered(&i.to_string())
}

fn item(plain: String, unicode: String, latex: String, value: Expr) -> Item {
    Item { plain, unicode, latex, values: vec![value], substituted: None, step: None }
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

/// The widest term of a LaTeX display line, in points: wider terms are multiplied out.
const LATEX_TERM_PT: f64 = 220.0;

/// A closed form in LaTeX, its terms no wider than [`LATEX_TERM_PT`].
fn latex_fitted(f: Form, joints: &[JointKind]) -> String {
    f.fit(LATEX_TERM_PT, &|t: &Form| latex_width(&t.latex(joints))).latex(joints)
}

/// A closed form in Unicode, its terms no wider than `columns`.
fn unicode_fitted(f: Form, joints: &[JointKind], columns: usize) -> String {
    f.fit(columns as f64, &|t: &Form| crate::report::display_width(&t.unicode(joints)) as f64).unicode(joints)
}

fn trace_items(model: &RobotModel, args: &DeriveArgs, layout: &Layout) -> Vec<Item> {
    let robot = model.symbolic();
    let state = model.symbolic_state();
    let result = trace(&robot, &state);
    let joints = model.joint_kinds();
    let latex = args.format == DeriveFormat::Latex;
    // Parentheses come from precedence where a value is put in (`report::latex::factor`).
    let show = |e: &Expr| latex_fitted(layout.form(&values(model, args, e)), &joints);
    result
        .steps
        .iter()
        .map(|step| {
            let values: Vec<Expr> = match &step.value {
                Value::Vector(v) => v.iter().map(|x| values(model, args, x)).collect(),
                Value::Scalar(x) => vec![values(model, args, x)],
            };
            let label = step.equation.label();
            let w = crate::worked::worked(&robot, &state, &result, step);
            let put = Some(put_in(&w, &show, false, crate::worked::Spelling::LATEX)).filter(|(rhs, _)| !rhs.is_empty());
            // The LaTeX document lays the steps out in blocks (`trace_blocks`).
            let substituted = latex.then(String::new);
            Item {
                plain: format!("{}_{}_{}", step.quantity.name(), step.frame, step.link),
                unicode: format!("{label:<8} {}", step.notation()),
                latex: format!(r"\text{{{}}}\quad {}", escape(&label), latex_notation(step)),
                values,
                substituted,
                step: Some(StepFacts {
                    phase: step.phase.to_string(),
                    link: step.link,
                    quantity: step.quantity.name(),
                    frame: step.frame,
                    equation: label,
                    formula_unicode: w.unicode(),
                    formula_latex: w.latex(),
                    substituted: put.map(|(rhs, where_)| {
                        (rhs, where_.iter().map(|(name, value)| (name.clone(), named_latex(value))).collect())
                    }),
                }),
            }
        })
        .collect()
}

/// Every step of the symbolic recursion laid out as the numeric handout is: one block per
/// iteration and link, rotations and inertias said once, the values put in.
fn trace_blocks(model: &RobotModel, args: &DeriveArgs, layout: &Layout, lang: crate::i18n::Lang) -> String {
    use crate::report::handout::{Item, block, block_title, groups, word};
    let robot = model.symbolic();
    let state = model.symbolic_state();
    let result = trace(&robot, &state);
    let joints = model.joint_kinds();
    let show = |e: &Expr| latex_fitted(layout.form(&values(model, args, e)), &joints);
    let mut out = String::new();
    let mut said = Vec::new();
    for (phase, link, range) in groups(&result.steps) {
        let _ = writeln!(out, r"\subsection*{{{}}}", word(lang, &block_title(phase, link)));
        let items: Vec<Item<Expr>> = result.steps[range]
            .iter()
            .map(|step| Item {
                worked: crate::worked::worked(&robot, &state, &result, step),
                label: step.equation.label(),
                values: match &step.value {
                    Value::Vector(v) => v.iter().map(&show).collect(),
                    Value::Scalar(x) => vec![show(x)],
                },
                unit: "",
            })
            .collect();
        out.push_str(&block(&items, &show, &mut said, lang));
    }
    out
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
    let floats = if args.literal { Floats::Literal } else { Floats::Exact };
    let mut model = resolve_with(&args.robot, floats)?;
    super::notice_readings(&model);
    apply_overrides(&mut model, &args.set)?;
    for (flag, set) in [("--christoffel", args.christoffel), ("--coriolis", args.coriolis)] {
        if set && args.form != DeriveForm::Mvg {
            return Err(CliError::new(format!("{flag} goes with --form mvg"))
                .hint(format!("nelab derive ROBOT --form mvg {flag}"))
                .into());
        }
    }
    if args.digits.is_some()
        && !matches!(args.format, DeriveFormat::Unicode | DeriveFormat::Latex | DeriveFormat::Markdown)
    {
        return Err(CliError::new("--digits rounds the numbers people read (--format unicode or latex)")
            .hint("plain, json and code stay exact so that they read back: drop --digits")
            .into());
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
    let tau: Vec<Expr> = tau.iter().map(|t| values(model, args, t)).collect();
    let layout =
        Layout::new(args, matches!(args.format, DeriveFormat::Unicode | DeriveFormat::Latex | DeriveFormat::Markdown));
    let items = match args.form {
        DeriveForm::Tau => tau_items(&tau),
        DeriveForm::Mvg => mvg_items(&split(&tau), args.christoffel, args.coriolis),
        DeriveForm::Trace => trace_items(model, args, &layout),
    };
    if budget::exhausted() {
        return Ok(String::new());
    }
    let joints = model.joint_kinds();
    let result = match (args.format, language) {
        (_, Some(language)) => {
            // Code for machines: the closed forms as one straight-line program (each shared
            // operation once), as `derive --format rust|c|python` writes τ.
            let mut names = Vec::new();
            for i in &items {
                match i.values.len() {
                    1 => names.push(i.plain.clone()),
                    _ => names.extend(["x", "y", "z"].iter().map(|c| format!("{}.{c}", i.plain))),
                }
            }
            let outputs: Vec<Expr> = items.iter().flat_map(|i| i.values.iter().cloned()).collect();
            let about = format!("{} ({} closed forms)", form_title(args.form), method_word(args.method));
            let program = record_expressions(model, &about, &outputs, names, args.numeric);
            program.to_code(&format!("{}_{}", model.id, form_word(args.form)), language)
        }
        (DeriveFormat::Unicode, _) => unicode(model, args, &tau, &items, &joints, &layout),
        (DeriveFormat::Latex, _) => latex(model, args, &tau, &items, &joints, &layout),
        (DeriveFormat::Markdown, _) => markdown(model, args, &items, &joints, &layout),
        (DeriveFormat::Json, _) => json(model, args, &tau, &items, &layout),
        _ => items
            .iter()
            .map(|i| {
                format!(
                    "{} = {}\n",
                    i.plain,
                    join(i.values.iter().map(|v| layout.form(v).plain()).collect(), "[", ", ", "]")
                )
            })
            .collect(),
    };
    Ok(result)
}

/// What a form's program computes, for the header of the code.
fn form_title(form: DeriveForm) -> &'static str {
    match form {
        DeriveForm::Tau => "τ",
        DeriveForm::Mvg => "M, V, G",
        DeriveForm::Trace => "every step of the recursion",
    }
}

fn method_word(method: Method) -> &'static str {
    match method {
        Method::NewtonEuler => "Newton–Euler",
        Method::Lagrange => "Euler–Lagrange",
    }
}

fn form_word(form: DeriveForm) -> &'static str {
    match form {
        DeriveForm::Tau => "tau",
        DeriveForm::Mvg => "mvg",
        DeriveForm::Trace => "trace",
    }
}

fn heading(model: &RobotModel, args: &DeriveArgs, layout: &Layout, lang: crate::i18n::Lang) -> String {
    use crate::i18n::Message;
    use crate::i18n::document::DocMsg;
    let what = match args.form {
        DeriveForm::Tau => DocMsg::DeriveTau.text(lang),
        DeriveForm::Mvg => "τ = M(q) q̈ + V(q, q̇) + G(q)".to_string(),
        DeriveForm::Trace => DocMsg::DeriveTraceSymbolic.text(lang),
    };
    let method = method_word(args.method);
    let parameters = if args.numeric {
        DocMsg::DeriveSubstituted.text(lang)
    } else {
        let names = model.parameters.iter().map(|p| p.name.as_str()).collect::<Vec<_>>().join(", ");
        DocMsg::DeriveParameters { names: &names }.text(lang)
    };
    let numbers = match layout.rounded_to() {
        Some(digits) => DocMsg::DeriveRounded { digits }.text(lang),
        None => String::new(),
    };
    let name = model.name.to_string();
    DocMsg::DeriveHeading {
        id: &model.id,
        name: &name,
        what: &what,
        method,
        parameters: &parameters,
        numbers: &numbers,
    }
    .text(lang)
}

fn unicode(
    model: &RobotModel,
    args: &DeriveArgs,
    tau: &[Expr],
    items: &[Item],
    joints: &[JointKind],
    layout: &Layout,
) -> String {
    let mut out = String::new();
    for (text, _) in definitions(args) {
        let _ = writeln!(out, "{text}");
    }
    if !definitions(args).is_empty() {
        out.push('\n');
    }
    let mut total = 0;
    let mut expanded = 0;
    for i in items {
        let forms: Vec<Form> = i.values.iter().map(|v| layout.form(v)).collect();
        total += forms.iter().map(Form::operation_count).sum::<usize>();
        expanded += i.values.iter().map(Expr::operation_count).sum::<usize>();
        for line in unicode_item(&i.unicode, forms, joints) {
            let _ = writeln!(out, "{line}");
        }
    }
    if let Some((check, _)) = skew_check(args, tau) {
        let _ = writeln!(out, "\n{check}");
    }
    if args.form != DeriveForm::Trace {
        let operations = crate::i18n::document::DocMsg::DeriveOperations { total, expanded };
        let _ = writeln!(out, "\n{}", crate::i18n::Message::text(&operations, document_lang()));
    }
    // The heading last: it says whether the numbers above were rounded.
    crate::report::terminal_safe(&heading(model, args, layout, document_lang())) + "\n\n" + &out
}

/// `name = value` in at most [`TERMINAL_COLUMNS`] columns, broken between terms; a vector
/// `[a, b, c]` on one line when it fits, else one component per line.
fn unicode_item(name: &str, forms: Vec<Form>, joints: &[JointKind]) -> Vec<String> {
    let lead = format!("{name} = ");
    let indent = crate::report::display_width(&lead).min(TERMINAL_COLUMNS / 2);
    let room = TERMINAL_COLUMNS - indent - 2;
    let texts: Vec<String> = forms.into_iter().map(|f| unicode_fitted(f, joints, room)).collect();
    if texts.len() == 1 {
        return display::unicode_lines(&lead, &texts[0], TERMINAL_COLUMNS, 0);
    }
    let whole = format!("{lead}[{}]", texts.join(", "));
    if crate::report::display_width(&whole) <= TERMINAL_COLUMNS {
        return vec![whole];
    }
    let last = texts.len() - 1;
    let mut lines = Vec::new();
    for (k, t) in texts.iter().enumerate() {
        let open = if k == 0 { format!("{lead}[") } else { " ".repeat(indent + 1) };
        let close = if k == last { "]" } else { "," };
        let mut component = display::unicode_lines(&open, t, TERMINAL_COLUMNS - 1, 2);
        if let Some(end) = component.last_mut() {
            end.push_str(close);
        }
        lines.extend(component);
    }
    lines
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
    layout: &Layout,
) -> String {
    let lang = document_lang();
    let mut body = String::new();
    let robot = model.numeric();
    let q = model.default_state().q;
    let caption = DocMsg::DrawingSymbolic { links: model.dof() };
    body.push_str(&crate::report::handout::arm(model, &robot, &q, lang, &caption));
    for (_, definition) in definitions(args) {
        let _ = writeln!(body, "\\[ {definition} \\]");
    }
    let rows: Vec<Row> = items
        .iter()
        .filter(|i| i.substituted.is_none() && args.form != DeriveForm::Trace)
        .map(|i| {
            let parts: Vec<String> = i.values.iter().map(|v| latex_fitted(layout.form(v), joints)).collect();
            Row::new(i.latex.clone(), format!("= {}", join(parts, r"\begin{bmatrix}", r" \\ ", r"\end{bmatrix}")))
        })
        .collect();
    if !rows.is_empty() {
        let _ = write!(body, "\\begin{{align*}}\n{}\\end{{align*}}\n", display::align(&rows));
    }
    if args.form == DeriveForm::Trace {
        body.push_str(&trace_blocks(model, args, layout, lang));
    }
    if let Some((_, check)) = skew_check(args, tau) {
        let _ = writeln!(body, "\\[ {check} \\]");
    }
    // The heading after the body is laid out: it says whether the numbers were rounded.
    crate::report::latex::document(
        document_lang(),
        &crate::report::latex_text(&heading(model, args, layout, document_lang())),
        &body,
    )
}

/// The closed forms in Markdown, as `trace --format markdown` writes a trace: a heading, the
/// parameters, then a table per iteration (`--form trace`: equation, formula, closed form) or
/// one table of the closed forms, math in `$…$`.
fn markdown(model: &RobotModel, args: &DeriveArgs, items: &[Item], joints: &[JointKind], layout: &Layout) -> String {
    use crate::i18n::Message;
    use crate::report::html_safe;
    let lang = document_lang();
    let words = |m: DocMsg| html_safe(&m.text(lang));
    let mut out = format!("# {}\n\n", html_safe(&heading(model, args, layout, document_lang())));
    let parameters: Vec<String> =
        model.parameters.iter().map(|p| format!("{} = {}", html_safe(&p.name), p.value)).collect();
    let list = if parameters.is_empty() { words(DocMsg::NoParameters) } else { parameters.join(", ") };
    let _ = writeln!(out, "- {}\n- {}: {list}", words(DocMsg::Convention(model.convention)), words(DocMsg::Parameters));
    for (_, definition) in definitions(args) {
        let _ = writeln!(out, "\n${definition}$");
    }
    let value = |i: &Item| {
        let parts: Vec<String> = i.values.iter().map(|v| layout.form(v).latex(joints)).collect();
        if parts.len() == 1 { parts[0].clone() } else { format!(r"\left[{}\right]^{{T}}", parts.join(", ")) }
    };
    let mut current = None;
    for i in items {
        if let Some(step) = &i.step {
            let phase = match step.phase.as_str() {
                "init" | "initialization" => crate::dynamics::Phase::Init,
                "forward" => crate::dynamics::Phase::Forward,
                _ => crate::dynamics::Phase::Backward,
            };
            let link = if phase == crate::dynamics::Phase::Init { 0 } else { step.link };
            if current != Some((phase, link)) {
                let title = words(crate::report::handout::block_title(phase, link));
                let columns = DocMsg::Columns.text(lang).replace('|', " | ");
                let _ = writeln!(out, "\n## {title}\n\n| {columns} |\n|---|---|---|---|");
                current = Some((phase, link));
            }
            let _ = writeln!(
                out,
                "| {} | ${}$ | | ${} = {}$ |",
                step.equation,
                step.formula_latex,
                latex_notation_of(i),
                value(i)
            );
        } else {
            if current.is_none() {
                let _ = writeln!(out);
                current = Some((crate::dynamics::Phase::Init, usize::MAX));
            }
            let _ = writeln!(out, "- ${} = {}$", i.latex, value(i));
        }
    }
    out
}

/// An item's name in LaTeX without its citation.
fn latex_notation_of(i: &Item) -> &str {
    i.latex.rsplit_once(r"\quad ").map_or(i.latex.as_str(), |(_, name)| name)
}

fn json(model: &RobotModel, args: &DeriveArgs, tau: &[Expr], items: &[Item], layout: &Layout) -> String {
    // Each closed form in the three spellings, exact: every one parses back (SPEC §2).
    let joints = model.joint_kinds();
    let plain = |e: &Expr| {
        let form = layout.form(e);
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
    if args.form == DeriveForm::Trace {
        doc["steps"] = items.iter().filter_map(|i| i.step.as_ref().map(|s| step_json(s, i, &plain))).collect();
    }
    serde_json::to_string_pretty(&doc).unwrap_or_default() + "\n"
}

/// A step of `--form trace --format json`: the fields of `trace --format json`'s steps, its
/// value as one closed form or three, and the formula with the values put in (LaTeX).
fn step_json(s: &StepFacts, item: &Item, plain: &dyn Fn(&Expr) -> serde_json::Value) -> serde_json::Value {
    let mut values: Vec<serde_json::Value> = item.values.iter().map(plain).collect();
    let value = if values.len() == 1 { values.remove(0) } else { serde_json::Value::Array(values) };
    let mut step = serde_json::json!({
        "phase": s.phase, "i": s.link, "quantity": s.quantity, "frame": s.frame, "name": item.plain,
        "equation": s.equation, "formula": {"unicode": s.formula_unicode, "latex": s.formula_latex},
        "value": value,
    });
    if let Some((rhs, matrices)) = &s.substituted {
        step["substituted"] = serde_json::json!({
            "latex": rhs,
            "where": matrices.iter().map(|(name, m)| serde_json::json!({"name": name, "latex": m})).collect::<Vec<_>>(),
        });
    }
    step
}
