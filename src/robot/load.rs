//! Robot file text → [`RobotModel`]: check the TOML syntax, read the file's shape (serde,
//! keeping spans), then validate every value. Each error names file:line:column and the
//! key, with a hint of what would be right.

use super::error::{Place, RobotError, joined};
use super::key_path::{key_path_at, shortened};
use super::model::{Floats, LinkModel, Parameter, Reading, RobotModel, StateModel, TipModel};
use super::raw::{self, RawLink, RawRobot, RawValue, SpannedValue, Vector};
use crate::dynamics::{Convention, JointKind};
use crate::i18n::FileMsg;
use crate::suggest;
use crate::symbolic::{Expr, ParseContext, ParseError, Rational, Symbol, parse};
use std::cell::RefCell;

/// Loads a robot from the text of a TOML file; `file` names it in messages, `id` in lists.
///
/// # Errors
/// The first problem found, with its place.
pub fn load(id: &str, file: &str, source: &str) -> Result<RobotModel, RobotError> {
    load_with(id, file, source, Floats::Exact)
}

/// [`load`], with the file's floats read as `floats` says.
///
/// # Errors
/// The first problem found, with its place.
pub fn load_with(id: &str, file: &str, source: &str, floats: Floats) -> Result<RobotModel, RobotError> {
    // Syntax first, so that a broken line is reported as such and not as a missing key.
    toml::from_str::<toml::Table>(source).map_err(|e| syntax_error(file, source, &e))?;
    let raw: RawRobot = toml::from_str(source).map_err(|e| shape_error(file, source, &e))?;
    let mut loader = Loader { file, source, parameters: Vec::new(), floats, readings: RefCell::default() };
    loader.parameters = loader.parameters(&raw)?;
    let mut model = loader.model(id, raw)?;
    model.readings = loader.readings.into_inner();
    Ok(model)
}

/// The exact value that float `x` means ([`Floats::Exact`]) and how it is shown, if it is
/// not the decimal `literal` already: kπ/m first, then the shortest decimal that reads back
/// as `x`, then a decimal of at most 10 significant digits within two units of `x`'s last place.
fn meant(x: f64, literal: &Rational) -> Option<(Expr, String)> {
    if x == 0.0 || !x.is_finite() {
        return None;
    }
    // The unit in the last place below |x| (finite even at f64::MAX).
    let ulp = x.abs() - f64::from_bits(x.abs().to_bits() - 1);
    let near = |y: f64| y.is_finite() && (x - y).abs() <= 2.0 * ulp;
    for m in 1..=12_i64 {
        let k = (x * m as f64 / std::f64::consts::PI).round();
        // In lowest terms only (2π/4 is found as π/2), and within four turns.
        if k != 0.0 && k.abs() <= 4.0 * m as f64 && near(k * std::f64::consts::PI / m as f64) {
            let k = k as i64;
            if gcd(k.unsigned_abs(), m.unsigned_abs()) == 1 {
                let sign = if k < 0 { "−" } else { "" };
                let top = if k.abs() == 1 { "π".to_string() } else { format!("{}π", k.abs()) };
                let shown = if m == 1 { format!("{sign}{top}") } else { format!("{sign}{top}/{m}") };
                return Some((Expr::ratio(k, m) * Expr::pi(), shown));
            }
        }
    }
    // The shortest decimal that reads back as x, when it is short; else a short one near it.
    let shortest = format!("{x:e}");
    let digits = shortest.split('e').next().unwrap_or_default().bytes().filter(u8::is_ascii_digit).count();
    let (text, y) = if digits <= 10 {
        (shortest, x)
    } else {
        let text = format!("{x:.9e}");
        let y: f64 = text.parse().ok()?;
        (text, y)
    };
    let exact = Rational::from_decimal(&text).filter(|r| near(y) && r != literal)?;
    Some((Expr::num(exact), format!("{y}")))
}

fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 { a } else { gcd(b, a % b) }
}

/// A file that is not TOML: where the parser stopped, and how TOML is written.
fn syntax_error(file: &str, source: &str, e: &toml::de::Error) -> RobotError {
    let offset = e.span().map_or(0, |s| s.start);
    let message = e.message().trim();
    RobotError::new(Place::of(file, source, offset), key_path_at(source, offset), &FileMsg::Syntax { toml: message })
        .hint(&FileMsg::SyntaxHint { toml: message })
}

/// A TOML file that is not a robot: an unknown or missing key, a value of the wrong type.
fn shape_error(file: &str, source: &str, e: &toml::de::Error) -> RobotError {
    let (place, key) = match e.span() {
        Some(s) if s != (0..0) => (Place::of(file, source, s.start), key_path_at(source, s.start)),
        // An error about the whole document (a missing top-level key): show its first entry.
        _ => (Place::of(file, source, first_entry(source)), String::new()),
    };
    let message = e.message().trim();
    if let Some(unknown) = quoted_after(message, "unknown field ") {
        unknown_key(place, &key, &shortened(unknown))
    } else if let Some(field) = quoted_after(message, "missing field ") {
        missing_key(place, &key, field)
    } else if let Some((found, expected)) =
        message.strip_prefix("invalid type: ").and_then(|m| m.split_once(", expected "))
    {
        wrong_type(place, &key, &shortened(found), expected)
    } else {
        RobotError::new(place, key, &FileMsg::NotARobot { serde: message })
    }
}

/// `name` in a serde message such as ``unknown field `name`, expected …``.
fn quoted_after<'m>(message: &'m str, prefix: &str) -> Option<&'m str> {
    message.strip_prefix(prefix)?.strip_prefix('`')?.split('`').next()
}

/// The byte offset of the first line that is neither blank nor a comment.
fn first_entry(source: &str) -> usize {
    let mut offset = 0;
    for line in source.split_inclusive('\n') {
        let t = line.trim();
        if !t.is_empty() && !t.starts_with('#') {
            return offset + (line.len() - line.trim_start().len());
        }
        offset += line.len();
    }
    0
}

/// `key` (say `links[1].mas`) is not allowed: the near allowed key, and all of them.
fn unknown_key(place: Place, key: &str, unknown: &str) -> RobotError {
    let allowed = allowed_keys(key);
    let list = allowed.join(", ");
    let hint = match suggest::nearest(unknown, allowed.iter().copied()) {
        Some(near) => FileMsg::NearKey { near, list: &list },
        None => FileMsg::AllowedKeys { list: &list },
    };
    let mut error = RobotError::new(place, key, &FileMsg::UnknownKey { key: unknown }).hint(&hint);
    error.hint = error.hint.map(|hint| after_misplaced(key, hint));
    error
}

/// A required key is not in the table whose header (or first entry) `place` shows.
fn missing_key(place: Place, table: &str, field: &str) -> RobotError {
    let key = if table.is_empty() { field.to_string() } else { format!("{table}.{field}") };
    let error = RobotError::new(place, key, &FileMsg::MissingKey);
    let table_is_top = table.is_empty();
    if table_is_top && field == "links" {
        return error.hint(&FileMsg::AddLinks);
    }
    let (help, table) = (field_help(field), table_name(table));
    let hint = [0, 1].map(|k| {
        let (help, table) = (&help[k], &table[k]);
        let add =
            if table_is_top { FileMsg::AddTopKey { field, help } } else { FileMsg::AddKey { field, table, help } };
        add.both()[k].clone()
    });
    RobotError { hint: Some(hint), ..error }
}

/// A value of the wrong kind (`found`, in serde's words): say what goes there.
fn wrong_type(place: Place, key: &str, found: &str, expected: &str) -> RobotError {
    let found = match found {
        "map" => "a table",
        "sequence" => "an array",
        other => other,
    };
    let (table, field) = key.rsplit_once('.').unwrap_or(("", key));
    let field = field.split('[').next().unwrap_or(field);
    // A parameter's value is a value whatever its name; elsewhere the key says what it holds.
    let help = if table == "parameters" { None } else { Some(field_help(field)).filter(|h| !h[1].is_empty()) };
    let help = help.unwrap_or_else(|| [expected.to_string(), expected.to_string()]);
    let hint = [0, 1].map(|k| FileMsg::Expected { what: &help[k] }.both()[k].clone());
    let error = RobotError::new(place, key, &FileMsg::WrongType { found });
    RobotError { hint: Some(after_misplaced(key, hint)), ..error }
}

/// The keys allowed in the table that holds `key`, for "did you mean" hints.
fn allowed_keys(key: &str) -> &'static [&'static str] {
    let table = key.rsplit_once('.').map_or("", |(table, _)| table);
    match table {
        t if t.ends_with("inertia") => raw::INERTIA_KEYS,
        t if t.starts_with("links") => raw::LINK_KEYS,
        "state" => raw::STATE_KEYS,
        "tip" => raw::TIP_KEYS,
        // Any name is a parameter's.
        "parameters" => &[],
        _ => raw::TOP_KEYS,
    }
}

/// `the [[links]] table`, `the inertia table`, `the [state] table`: a table as the file shows it.
fn table_name(table: &str) -> [String; 2] {
    FileMsg::Table { table }.both()
}

/// For a top-level key written below a table header (`parameters.gravity`), the TOML rule
/// that put it there.
fn misplaced(key: &str) -> Option<[String; 2]> {
    let (table, field) = key.rsplit_once('.')?;
    (raw::TOP_KEYS.contains(&field) && !allowed_keys(key).contains(&field)).then(|| {
        let table = table_name(table);
        [0, 1].map(|k| FileMsg::Misplaced { field, table: &table[k] }.both()[k].clone())
    })
}

/// `hint`, after the misplaced-key rule when `key` is a top-level key below a header.
fn after_misplaced(key: &str, hint: [String; 2]) -> [String; 2] {
    match misplaced(key) {
        Some(note) => joined(&note, "; ", &hint),
        None => hint,
    }
}

/// What goes in `field`, in words, for hints (`[pt, en]`; "see SPEC §1" for a key with no help).
fn field_help(field: &str) -> [String; 2] {
    let help = FileMsg::FieldHelp { field }.both();
    if help[1].is_empty() { FileMsg::SeeSpec.both() } else { help }
}

struct Loader<'a> {
    file: &'a str,
    source: &'a str,
    /// The file's `[parameters]`, once read: every other value may use them.
    parameters: Vec<Parameter>,
    /// How floats are read.
    floats: Floats,
    /// The floats read as exact values so far.
    readings: RefCell<Vec<Reading>>,
}

impl Loader<'_> {
    fn place(&self, offset: usize) -> Place {
        Place::of(self.file, self.source, offset)
    }

    fn error(&self, offset: usize, key: &str, message: impl Into<[String; 2]>) -> RobotError {
        RobotError::new(self.place(offset), key, message)
    }

    fn model(&self, id: &str, raw: RawRobot) -> Result<RobotModel, RobotError> {
        let convention = match raw.convention.get_ref().as_str() {
            "standard" => Convention::Standard,
            "modified" => Convention::Modified,
            other => {
                let at = raw.convention.span().start;
                let near = suggest::nearest(other, ["standard", "modified"]).unwrap_or("standard");
                return Err(self
                    .error(at, "convention", &FileMsg::UnknownConvention { written: other })
                    .hint(&FileMsg::NearConvention { near }));
            }
        };
        let names: Vec<String> = self.parameters.iter().map(|p| p.name.clone()).collect();
        let ctx = ParseContext { parameters: names, joints: vec![] };
        let links_span = raw.links.span();
        let raw_links = raw.links.into_inner();
        if raw_links.is_empty() {
            return Err(self.error(links_span.start, "links", &FileMsg::NoLinks).hint(&FileMsg::AddLinks));
        }
        let links =
            raw_links.iter().enumerate().map(|(k, l)| self.link(k + 1, l, &ctx)).collect::<Result<Vec<_>, _>>()?;
        let n = links.len();
        let zero = || [Expr::zero(), Expr::zero(), Expr::zero()];
        let gravity = match &raw.gravity {
            Some(v) => self.vector(v, "gravity", &ctx)?,
            None => zero(),
        };
        let state = raw.state.as_ref().map(|s| self.state(s, n, &ctx)).transpose()?;
        let tip_vector = |v: &Option<Vector>, key: &str| -> Result<[Expr; 3], RobotError> {
            v.as_ref().map(|v| self.vector(v, key, &ctx)).transpose().map(|v| v.unwrap_or_else(zero))
        };
        let tip = match &raw.tip {
            Some(t) => TipModel {
                force: tip_vector(&t.force, "tip.force")?,
                moment: tip_vector(&t.moment, "tip.moment")?,
                position: tip_vector(&t.position, "tip.position")?,
            },
            None => TipModel { force: zero(), moment: zero(), position: zero() },
        };
        let model = RobotModel {
            id: id.to_string(),
            file: self.file.to_string(),
            name: raw.name.into_inner(),
            summary: raw.summary.unwrap_or_default(),
            source: raw.source.unwrap_or_default(),
            convention,
            parameters: self.parameters.clone(),
            gravity,
            links,
            state,
            tip,
            readings: Vec::new(),
        };
        model
            .check_physics()
            .map_err(|(link, message)| self.physics_error(&model, &raw_links[link - 1], link, message))?;
        Ok(model)
    }

    /// A physical error of link `i`, placed at the value at fault: its mass if that is
    /// negative, else its inertia tensor.
    fn physics_error(
        &self,
        model: &RobotModel,
        raw: &toml::Spanned<RawLink>,
        i: usize,
        message: [String; 2],
    ) -> RobotError {
        let link = &model.links[i - 1];
        let mass = self.number_of(&link.mass);
        match raw.get_ref().inertia.as_ref() {
            Some(inertia) if mass >= 0.0 => {
                let mut error = self
                    .error(inertia.span().start, &format!("links[{i}].inertia"), message)
                    .hint(&FileMsg::TensorRule);
                let used: Vec<&Expr> = link.inertia.iter().flatten().collect();
                if let Some(values) = self.uses(&used) {
                    let uses = FileMsg::Uses { values: &values }.both();
                    error.hint = error.hint.map(|h| joined(&h, "; ", &uses));
                }
                error
            }
            _ => {
                let mut error =
                    self.error(raw.get_ref().mass.span().start, &format!("links[{i}].mass"), message.clone());
                error.hint = self.uses(&[&link.mass]).map(|values| FileMsg::ChangeThere { values: &values }.both());
                error
            }
        }
    }

    /// The value of `e` with the file's parameters (NaN if it names another symbol).
    fn number_of(&self, e: &Expr) -> f64 {
        let value = e.eval(&|s| match s {
            Symbol::Param(name) => self.parameters.iter().find(|p| *p.name == **name).map(|p| p.value),
            _ => None,
        });
        value.unwrap_or(f64::NAN)
    }

    /// `m1 = -2`: the parameters that `exprs` use, with their values.
    fn uses(&self, exprs: &[&Expr]) -> Option<String> {
        let mut names: Vec<String> = Vec::new();
        for symbol in exprs.iter().flat_map(|e| e.symbols()) {
            if let Symbol::Param(name) = symbol
                && !names.iter().any(|n| **n == *name)
            {
                names.push(name.to_string());
            }
        }
        let values: Vec<String> = names
            .iter()
            .filter_map(|n| self.parameters.iter().find(|p| p.name == *n))
            .map(|p| format!("{} = {}", p.name, p.value))
            .collect();
        (!values.is_empty()).then(|| values.join(", "))
    }

    fn parameters(&self, raw: &RawRobot) -> Result<Vec<Parameter>, RobotError> {
        let mut parameters = Vec::new();
        let pi_only = ParseContext::default();
        for (name, value) in &raw.parameters {
            let key = format!("parameters.{}", name.get_ref());
            let at = name.span().start;
            if !is_identifier(name.get_ref()) {
                return Err(self.error(at, &key, &FileMsg::BadName { name: name.get_ref() }).hint(&FileMsg::NameRule));
            }
            if ["pi", "π", "sin", "cos", "tan", "sqrt"].contains(&name.get_ref().as_str()) {
                return Err(self
                    .error(at, &key, &FileMsg::BuiltinName { name: name.get_ref() })
                    .hint(&FileMsg::OtherName));
            }
            let expr = self.value(value, &key, &pi_only).map_err(|mut e| {
                let rule = FileMsg::ParameterRule.both();
                e.hint = Some(misplaced(&key).unwrap_or_else(|| match &e.hint {
                    Some(hint) => joined(&rule, "; ", hint),
                    None => rule,
                }));
                e
            })?;
            parameters.push(Parameter {
                name: name.get_ref().clone(),
                value: self.number_of(&expr),
                exact: expr,
                offset: at,
            });
        }
        // The file's order, not the map's.
        parameters.sort_by_key(|p| p.offset);
        Ok(parameters)
    }

    fn link(&self, i: usize, raw: &toml::Spanned<RawLink>, ctx: &ParseContext) -> Result<LinkModel, RobotError> {
        let key = |field: &str| format!("links[{i}].{field}");
        let l = raw.get_ref();
        let joint = match l.joint.get_ref().as_str() {
            "revolute" => JointKind::Revolute,
            "prismatic" => JointKind::Prismatic,
            other => {
                let near = suggest::nearest(other, ["revolute", "prismatic"]).unwrap_or("revolute");
                return Err(self
                    .error(l.joint.span().start, &key("joint"), &FileMsg::UnknownJoint { written: other })
                    .hint(&FileMsg::NearJoint { near }));
            }
        };
        let zero = || [Expr::zero(), Expr::zero(), Expr::zero()];
        let com = l.com.as_ref().map(|v| self.vector(v, &key("com"), ctx)).transpose()?.unwrap_or_else(zero);
        let inertia = match &l.inertia {
            Some(t) => {
                let t = t.get_ref();
                let entry = |v: &Option<SpannedValue>, name: &str| -> Result<Expr, RobotError> {
                    v.as_ref().map_or(Ok(Expr::zero()), |v| self.value(v, &key(&format!("inertia.{name}")), ctx))
                };
                let (xx, yy, zz) = (
                    self.value(&t.xx, &key("inertia.xx"), ctx)?,
                    self.value(&t.yy, &key("inertia.yy"), ctx)?,
                    self.value(&t.zz, &key("inertia.zz"), ctx)?,
                );
                let (xy, xz, yz) = (entry(&t.xy, "xy")?, entry(&t.xz, "xz")?, entry(&t.yz, "yz")?);
                [[xx, xy.clone(), xz.clone()], [xy, yy, yz.clone()], [xz, yz, zz]]
            }
            None => [zero(), zero(), zero()],
        };
        let qlim = match &l.qlim {
            Some(v) => {
                let [lo, hi] = self.numbers::<2>(v, &key("qlim"), ctx)?;
                if lo >= hi {
                    return Err(self
                        .error(v.span().start, &key("qlim"), &FileMsg::EmptyRange { lo, hi })
                        .hint(&FileMsg::WriteRange));
                }
                Some((lo, hi))
            }
            None => None,
        };
        Ok(LinkModel {
            name: l.name.clone(),
            joint,
            theta: self.value(&l.theta, &key("theta"), ctx)?,
            d: self.value(&l.d, &key("d"), ctx)?,
            a: self.value(&l.a, &key("a"), ctx)?,
            alpha: self.value(&l.alpha, &key("alpha"), ctx)?,
            mass: self.value(&l.mass, &key("mass"), ctx)?,
            p_c: com,
            inertia,
            qlim,
        })
    }

    fn state(&self, raw: &raw::RawState, n: usize, ctx: &ParseContext) -> Result<StateModel, RobotError> {
        let list = |v: &Option<Vector>, name: &str| -> Result<Vec<Expr>, RobotError> {
            let Some(v) = v else { return Ok(vec![Expr::zero(); n]) };
            let key = format!("state.{name}");
            if v.get_ref().len() != n {
                return Err(self
                    .error(v.span().start, &key, &FileMsg::StateLength { name, values: v.get_ref().len(), joints: n })
                    .hint(&FileMsg::OnePerJoint { n }));
            }
            v.get_ref().iter().map(|x| self.value(x, &key, ctx)).collect()
        };
        Ok(StateModel { q: list(&raw.q, "q")?, qd: list(&raw.qd, "qd")?, qdd: list(&raw.qdd, "qdd")? })
    }

    fn vector(&self, v: &Vector, key: &str, ctx: &ParseContext) -> Result<[Expr; 3], RobotError> {
        let items = v.get_ref();
        if items.len() != 3 {
            return Err(self
                .error(v.span().start, key, &FileMsg::Components { found: items.len() })
                .hint(&FileMsg::WriteXyz));
        }
        Ok([self.value(&items[0], key, ctx)?, self.value(&items[1], key, ctx)?, self.value(&items[2], key, ctx)?])
    }

    /// `N` values that must be numbers now (a joint range): parameters take their file values.
    fn numbers<const N: usize>(&self, v: &Vector, key: &str, ctx: &ParseContext) -> Result<[f64; N], RobotError> {
        let items = v.get_ref();
        if items.len() != N {
            return Err(self
                .error(v.span().start, key, &FileMsg::Values { n: N, found: items.len() })
                .hint(&FileMsg::FieldHelp { field: key.rsplit('.').next().unwrap_or(key) }));
        }
        let mut out = [0.0; N];
        for (slot, item) in out.iter_mut().zip(items) {
            *slot = self.number_of(&self.value(item, key, ctx)?);
        }
        Ok(out)
    }

    /// A value of the file: a number, or an expression over numbers, pi and the parameters,
    /// which must evaluate to a finite number.
    fn value(&self, v: &SpannedValue, key: &str, ctx: &ParseContext) -> Result<Expr, RobotError> {
        let at = v.span().start;
        let expr = match v.get_ref() {
            // Every finite float is an exact rational: the decimal as written.
            RawValue::Number(x) => {
                let written = self.source.get(v.span()).unwrap_or_default();
                let literal = Rational::from_float_text(*x, written)
                    .ok_or_else(|| self.error(at, key, &FileMsg::Infinite { written }).hint(&FileMsg::WriteFinite))?;
                match meant(*x, &literal).filter(|_| self.floats == Floats::Exact) {
                    Some((exact, shown)) => {
                        let reading =
                            Reading { key: key.to_string(), written: written.trim().to_string(), exact: shown };
                        self.readings.borrow_mut().push(reading);
                        exact
                    }
                    None => Expr::num(literal),
                }
            }
            RawValue::Text(text) => parse(text, ctx).map_err(|e| self.parse_error(v, text, key, ctx, &e))?,
        };
        let x = self.number_of(&expr);
        if !x.is_finite() {
            let written = match v.get_ref() {
                RawValue::Text(text) => text.clone(),
                RawValue::Number(x) => x.to_string(),
            };
            let check = FileMsg::CheckUndefined.both();
            let hint = match self.uses(&[&expr]) {
                Some(values) => joined(&FileMsg::Uses { values: &values }.both(), "; ", &check),
                None => check,
            };
            let x = if x.is_nan() { "undefined".to_string() } else { x.to_string() };
            let error = self.error(at, key, &FileMsg::NotFinite { written: &written, value: &x });
            return Err(RobotError { hint: Some(hint), ..error });
        }
        Ok(expr)
    }

    /// An expression that does not parse, with the caret under the character at fault.
    fn parse_error(&self, v: &SpannedValue, text: &str, key: &str, ctx: &ParseContext, e: &ParseError) -> RobotError {
        let mut error =
            self.error(self.offset_in_string(v, text, e.at), key, &FileMsg::Unreadable { parser: &e.message });
        let names = ctx.parameters.join(", ");
        let rule = FileMsg::ValueSyntax { names: (!names.is_empty()).then_some(names.as_str()) }.both();
        // The parser's own hint speaks English: the Portuguese gets the general rule.
        error.hint = Some(e.hint.clone().map_or(rule.clone(), |hint| [rule[0].clone(), hint]));
        error
    }

    /// The byte offset of character `at` of string value `v` (which holds `text`): inside
    /// the quotes where the file writes the string as is, else the string's start.
    fn offset_in_string(&self, v: &SpannedValue, text: &str, at: usize) -> usize {
        let span = v.span();
        let written = self.source.get(span.clone()).unwrap_or("");
        let quote = if written.starts_with("\"\"\"") || written.starts_with("'''") { 3 } else { 1 };
        if written.get(quote..written.len().saturating_sub(quote)) != Some(text) {
            return span.start;
        }
        span.start + quote + text.chars().take(at).map(char::len_utf8).sum::<usize>()
    }
}

fn is_identifier(s: &str) -> bool {
    s.chars().next().is_some_and(char::is_alphabetic) && s.chars().all(|c| c.is_alphanumeric() || c == '_')
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    fn shown(x: f64, written: &str) -> Option<String> {
        let literal = Rational::from_float_text(x, written).expect("finite");
        meant(x, &literal).map(|(_, shown)| shown)
    }

    #[test]
    fn doubles_of_simple_multiples_of_pi_and_of_short_decimals_are_read_exactly() {
        assert_eq!(shown(FRAC_PI_2, "1.5707963267948966").as_deref(), Some("π/2"));
        assert_eq!(shown(-FRAC_PI_4, "-0.78539816339744828").as_deref(), Some("−π/4"));
        assert_eq!(shown(PI, "3.1415926535897931").as_deref(), Some("π"));
        // NumPy's 2*pi/3, and 7π/6 one ulp off the nearest double (a computed value).
        assert_eq!(shown(2.0 * PI / 3.0, "2.0943951023931953").as_deref(), Some("2π/3"));
        let off = f64::from_bits((7.0 * PI / 6.0).to_bits() + 1);
        assert_eq!(shown(off, &format!("{off}")).as_deref(), Some("7π/6"));
        // The nearest double to 0.4318, written with 17 digits; 0.1 + 0.2, one ulp above 0.3.
        assert_eq!(shown(0.4318, "0.43180000000000002").as_deref(), Some("0.4318"));
        assert_eq!(shown(0.1 + 0.2, "0.30000000000000004").as_deref(), Some("0.3"));
        // Already exact as written, or no short value near: kept.
        assert_eq!(shown(0.4318, "0.4318"), None);
        assert_eq!(shown(0.309_296_183_947_373_26, "0.30929618394737326"), None);
        assert_eq!(shown(1.571, "1.571"), None);
        assert_eq!(shown(0.0, "0.0"), None);
        assert_eq!(shown(f64::MAX, "1.7976931348623157e308"), None);
        assert_eq!(shown(5e-324, "5e-324"), None);
    }
}
