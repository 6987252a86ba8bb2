//! Robot file text → [`RobotModel`]: parse (serde, keeping spans), then validate every
//! value, each error naming file:line:column and key, with a hint of what would be right.

use super::error::{Place, RobotError};
use super::model::{LinkModel, Parameter, RobotModel, StateModel, TipModel};
use super::raw::{self, RawLink, RawRobot, RawValue, Value, Vector};
use crate::dynamics::{Convention, JointKind};
use crate::suggest;
use crate::symbolic::{Expr, ParseContext, parse};

/// Loads a robot from the text of a TOML file; `file` names it in messages, `id` in lists.
///
/// # Errors
/// The first problem found, with its place.
pub fn load(id: &str, file: &str, source: &str) -> Result<RobotModel, RobotError> {
    let raw: RawRobot = toml::from_str(source).map_err(|e| toml_error(file, source, &e))?;
    let ctx = Loader { file, source };
    ctx.model(id, raw)
}

/// Turns a TOML or serde error into ours, with the key path and a near-name hint.
fn toml_error(file: &str, source: &str, e: &toml::de::Error) -> RobotError {
    let offset = e.span().map_or(0, |s| s.start);
    let place = Place::of(file, source, offset);
    let key = key_path_at(source, offset);
    let message = e.message().trim().to_string();
    let mut error = RobotError::new(place, key.clone(), message.clone());
    if let Some((unknown, _)) = message.strip_prefix("unknown field `").and_then(|m| m.split_once('`')) {
        let allowed = allowed_keys(&key);
        error.message = format!("unknown key `{unknown}`");
        let near = suggest::nearest(unknown, allowed.iter().copied());
        let list = allowed.join(", ");
        error = match near {
            Some(near) => error.hint(format!("did you mean `{near}`? (allowed here: {list})")),
            None => error.hint(format!("allowed here: {list}")),
        };
    } else if let Some(field) = message.strip_prefix("missing field `").and_then(|m| m.split('`').next()) {
        error = error.hint(format!("add `{field} = …` to this table ({})", field_help(field)));
    }
    error
}

fn allowed_keys(key: &str) -> &'static [&'static str] {
    let table = key.rsplit('.').nth(1).unwrap_or("");
    let last = key.rsplit('.').next().unwrap_or("");
    let in_table = |t: &str| table.starts_with(t) || last.starts_with(t);
    if key.contains("inertia") {
        raw::INERTIA_KEYS
    } else if in_table("links") {
        raw::LINK_KEYS
    } else if in_table("state") {
        raw::STATE_KEYS
    } else if in_table("tip") {
        raw::TIP_KEYS
    } else {
        raw::TOP_KEYS
    }
}

fn field_help(field: &str) -> &'static str {
    match field {
        "joint" => "\"revolute\" or \"prismatic\"",
        "theta" | "d" | "a" | "alpha" => "a DH constant: a number or an expression such as \"l1\" or \"-pi/2\"",
        "mass" => "the link's mass, e.g. 1.5 or \"m1\"",
        "convention" => "\"standard\" (the notes) or \"modified\" (Craig)",
        "name" => "a name to show in lists",
        "links" => "one [[links]] table per joint",
        _ => "see SPEC §1",
    }
}

/// The key path of the entry at byte `offset`: `links[2].mass`, `state.q`, `gravity`.
fn key_path_at(source: &str, offset: usize) -> String {
    let before = &source[..source.floor_char_boundary(offset.min(source.len()))];
    let mut table = String::new();
    let mut link_count = 0;
    for line in before.lines() {
        let t = line.trim();
        if t.starts_with("[[links]]") {
            link_count += 1;
            table = format!("links[{link_count}]");
        } else if let Some(name) = t.strip_prefix('[').and_then(|r| r.split(']').next()) {
            table = name.trim().to_string();
        }
    }
    let line = before.rsplit('\n').next().unwrap_or("");
    let whole_line = source[before.len() - line.len()..].lines().next().unwrap_or("");
    let key = whole_line.split('=').next().unwrap_or("").trim();
    let key = if key.starts_with('[') || key.is_empty() || !whole_line.contains('=') { "" } else { key };
    match (table.is_empty(), key.is_empty()) {
        (true, _) => key.to_string(),
        (false, true) => table,
        (false, false) => format!("{table}.{key}"),
    }
}

struct Loader<'a> {
    file: &'a str,
    source: &'a str,
}

impl Loader<'_> {
    fn place(&self, offset: usize) -> Place {
        Place::of(self.file, self.source, offset)
    }

    fn error(&self, offset: usize, key: &str, message: impl Into<String>) -> RobotError {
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
                    .error(at, "convention", format!("unknown convention \"{other}\""))
                    .hint(format!("did you mean \"{near}\"? (\"standard\": the notes' DH; \"modified\": Craig's)")));
            }
        };
        let parameters = self.parameters(&raw)?;
        let names: Vec<String> = parameters.iter().map(|p| p.name.clone()).collect();
        let ctx = ParseContext { parameters: names, joints: vec![] };
        let links_span = raw.links.span();
        let raw_links = raw.links.into_inner();
        if raw_links.is_empty() {
            return Err(self
                .error(links_span.start, "links", "a robot needs at least one link")
                .hint("add a [[links]] table per joint"));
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
        let tip = match &raw.tip {
            Some(t) => TipModel {
                force: t.force.as_ref().map(|v| self.vector(v, "tip.force", &ctx)).transpose()?.unwrap_or_else(zero),
                moment: t.moment.as_ref().map(|v| self.vector(v, "tip.moment", &ctx)).transpose()?.unwrap_or_else(zero),
                position: t
                    .position
                    .as_ref()
                    .map(|v| self.vector(v, "tip.position", &ctx))
                    .transpose()?
                    .unwrap_or_else(zero),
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
            parameters,
            gravity,
            links,
            state,
            tip,
        };
        model.check_physics().map_err(|(link, message)| {
            let at = raw_links[link - 1].span().start;
            self.error(at, &format!("links[{link}]"), message)
        })?;
        Ok(model)
    }

    fn parameters(&self, raw: &RawRobot) -> Result<Vec<Parameter>, RobotError> {
        let mut parameters = Vec::new();
        let pi_only = ParseContext::default();
        for (name, value) in &raw.parameters {
            let key = format!("parameters.{}", name.get_ref());
            let at = name.span().start;
            if !is_identifier(name.get_ref()) {
                return Err(self
                    .error(at, &key, format!("`{}` is not a usable name", name.get_ref()))
                    .hint("start with a letter; use letters, digits and _"));
            }
            if ["pi", "sin", "cos", "tan", "sqrt"].contains(&name.get_ref().as_str()) {
                return Err(self
                    .error(at, &key, format!("`{}` is a built-in name", name.get_ref()))
                    .hint("choose another name"));
            }
            let expr = self.value(value, &key, &pi_only)?;
            let number = expr.eval(&|_| None).map_err(|e| self.error(value.span().start, &key, e.to_string()))?;
            parameters.push(Parameter { name: name.get_ref().clone(), value: number, offset: at });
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
                    .error(l.joint.span().start, &key("joint"), format!("unknown joint type \"{other}\""))
                    .hint(format!("did you mean \"{near}\"? (\"revolute\" or \"prismatic\")")));
            }
        };
        let zero = || [Expr::zero(), Expr::zero(), Expr::zero()];
        let com = l.com.as_ref().map(|v| self.vector(v, &key("com"), ctx)).transpose()?.unwrap_or_else(zero);
        let inertia = match &l.inertia {
            Some(t) => {
                let t = t.get_ref();
                let entry = |v: &Option<Value>, name: &str| -> Result<Expr, RobotError> {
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
                        .error(v.span().start, &key("qlim"), format!("the range [{lo}, {hi}] is empty"))
                        .hint("write [lowest, highest]"));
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
                    .error(
                        v.span().start,
                        &key,
                        format!("`{name}` has {} values, but the robot has {n} joints", v.get_ref().len()),
                    )
                    .hint(format!("give one value per joint: {n} in all")));
            }
            v.get_ref().iter().map(|x| self.value(x, &key, ctx)).collect()
        };
        Ok(StateModel { q: list(&raw.q, "q")?, qd: list(&raw.qd, "qd")?, qdd: list(&raw.qdd, "qdd")? })
    }

    fn vector(&self, v: &Vector, key: &str, ctx: &ParseContext) -> Result<[Expr; 3], RobotError> {
        let items = v.get_ref();
        if items.len() != 3 {
            return Err(self
                .error(v.span().start, key, format!("expected 3 components, found {}", items.len()))
                .hint("write [x, y, z]"));
        }
        Ok([self.value(&items[0], key, ctx)?, self.value(&items[1], key, ctx)?, self.value(&items[2], key, ctx)?])
    }

    fn numbers<const N: usize>(&self, v: &Vector, key: &str, ctx: &ParseContext) -> Result<[f64; N], RobotError> {
        let items = v.get_ref();
        if items.len() != N {
            return Err(self.error(v.span().start, key, format!("expected {N} values, found {}", items.len())));
        }
        let mut out = [0.0; N];
        for (slot, item) in out.iter_mut().zip(items) {
            let expr = self.value(item, key, ctx)?;
            *slot = expr.eval(&|_| None).map_err(|_| {
                self.error(item.span().start, key, format!("`{expr}` must be a number here"))
                    .hint("write a number, or an expression over numbers and pi")
            })?;
        }
        Ok(out)
    }

    fn value(&self, v: &Value, key: &str, ctx: &ParseContext) -> Result<Expr, RobotError> {
        match v.get_ref() {
            RawValue::Number(x) => {
                number(*x).ok_or_else(|| self.error(v.span().start, key, format!("{x} is not a finite number")))
            }
            RawValue::Text(text) => parse(text, ctx).map_err(|e| {
                // The caret goes under the character inside the quoted string.
                let offset = v.span().start + 1 + text.chars().take(e.at).map(char::len_utf8).sum::<usize>();
                let mut error = self.error(offset, key, e.message.clone());
                error.hint = e.hint.clone();
                error
            }),
        }
    }
}

fn is_identifier(s: &str) -> bool {
    s.chars().next().is_some_and(char::is_alphabetic) && s.chars().all(|c| c.is_alphanumeric() || c == '_')
}

/// A TOML float as an exact expression (its shortest decimal form, read exactly).
fn number(x: f64) -> Option<Expr> {
    if !x.is_finite() {
        return None;
    }
    let text = format!("{x:e}");
    crate::symbolic::Rational::from_decimal(&text).map(Expr::num)
}
