//! A step's formula with the values put in, for worked solutions: the notes' formula (in
//! LaTeX) has each known operand replaced by its value from the trace — vectors of earlier
//! steps, joint rates, masses, the unit axis — while rotations, inertias and positions keep
//! their names and are written out below ("where …"). The same text serves LaTeX and, through
//! `latex_to_unicode`, Markdown.

use crate::dynamics::{Convention, JointState, Quantity, Robot, Scalar, Step, Trace, Value};
use nalgebra::{Matrix3, Vector3};

/// What a substitution reads: the arm, the state and the trace, and how to write a value.
pub struct Operands<'a, T> {
    pub robot: &'a Robot<T>,
    pub state: &'a JointState<T>,
    pub trace: &'a Trace<T>,
    /// A scalar in LaTeX: a number, or a closed form.
    pub show: &'a dyn Fn(&T) -> String,
}

/// A 3×3 matrix's entries as text, row by row.
pub type Rows = [[String; 3]; 3];

/// The value of an operand kept by name and written out below ("where …").
#[derive(Clone, Debug, PartialEq)]
pub enum Named {
    Matrix(Rows),
    Vector([String; 3]),
}

/// The substituted right-hand side and the named matrices (and, when vectors are kept by
/// name, vectors) it uses.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Substitution {
    /// `= …` with the values in, or empty when it would repeat the formula.
    pub rhs: String,
    /// Named operands: (name in LaTeX, e.g. `{}^{2}R_{1}`, its value as written).
    pub where_: Vec<(String, Named)>,
}

/// Vector quantities by their LaTeX symbol (`\dot{v}_{c2}` is v̇c of frame 2).
const VECTOR_SYMBOLS: [(&str, Quantity); 7] = [
    (r"\dot{\omega}", Quantity::OmegaDot),
    (r"\omega", Quantity::Omega),
    (r"\dot{v}", Quantity::VDot),
    ("F", Quantity::F),
    ("N", Quantity::N),
    ("f", Quantity::f),
    ("n", Quantity::n),
];

impl<T: Scalar> Operands<'_, T> {
    fn row(&self, v: &Vector3<T>) -> String {
        let [x, y, z] = self.components(v);
        format!(r"\left[{x}, {y}, {z}\right]")
    }

    fn components(&self, v: &Vector3<T>) -> [String; 3] {
        [(self.show)(&v.x), (self.show)(&v.y), (self.show)(&v.z)]
    }

    /// A matrix's entries as text.
    pub fn rows(&self, m: &Matrix3<T>) -> Rows {
        std::array::from_fn(|r| std::array::from_fn(|c| (self.show)(&m[(r, c)])))
    }

    /// The value of `quantity` in `frame` (unique in a trace).
    fn vector(&self, quantity: Quantity, frame: usize) -> Option<&Value<T>> {
        self.trace.steps.iter().find(|s| s.quantity == quantity && s.frame == frame).map(|s| &s.value)
    }

    /// A vector put in: its value in place, or (`named`) its name and a "where" entry.
    fn put<'s>(&self, v: &Vector3<T>, name: &str, rest: &'s str, named: bool) -> Replaced<'s> {
        if named {
            (name.to_string(), rest, Some((name.to_string(), Named::Vector(self.components(v)))))
        } else {
            (self.row(v), rest, None)
        }
    }

    /// ^aR_b for neighbouring frames, from the trace's geometry.
    fn rotation(&self, a: usize, b: usize) -> Option<Matrix3<T>> {
        if b == a + 1 {
            self.trace.geometry.get(a).map(|(r, _)| r.clone())
        } else if a == b + 1 {
            self.trace.geometry.get(b).map(|(r, _)| r.transpose())
        } else {
            None
        }
    }

    /// ^aP_b: the origin of {b} in frame {a} (neighbours), the centre of mass, the tip.
    fn position(&self, a: usize, b: &str) -> Option<Vector3<T>> {
        let n = self.robot.dof();
        if let Some(link) = b.strip_prefix('c') {
            let i: usize = link.parse().ok()?;
            return self.robot.links.get(i.checked_sub(1)?).map(|l| l.p_c().clone());
        }
        if b == "tip" {
            return Some(self.robot.tip.position.clone());
        }
        let b: usize = b.parse().ok()?;
        if b == a + 1 {
            // Craig's ^nP_{n+1} is the tip position.
            return match self.trace.geometry.get(a) {
                Some((_, p)) => Some(p.clone()),
                None if a == n && self.robot.convention == Convention::Modified => {
                    Some(self.robot.tip.position.clone())
                }
                None => None,
            };
        }
        if a == b + 1 {
            let (r, p) = self.trace.geometry.get(b)?;
            return Some(-(r.transpose() * p));
        }
        None
    }

    fn joint_rate(&self, accent: &str, i: usize) -> Option<String> {
        let k = i.checked_sub(1)?;
        match accent {
            "dot" => self.state.qd.get(k).map(|x| (self.show)(x)),
            _ => self.state.qdd.get(k).map(|x| (self.show)(x)),
        }
    }
}

/// The index group `{…}` at the start of `s`, and the rest.
fn group(s: &str) -> Option<(&str, &str)> {
    let rest = s.strip_prefix('{')?;
    let end = rest.find('}')?;
    Some((&rest[..end], &rest[end + 1..]))
}

/// The substitution of `step` (see the module docs).
pub fn substitute<T: Scalar>(ops: &Operands<T>, step: &Step<T>) -> Substitution {
    substitution(ops, step, false)
}

/// The substitution of `step` with its vectors kept by name and written out below, for a
/// formula too wide with every value in place.
pub fn substitute_named<T: Scalar>(ops: &Operands<T>, step: &Step<T>) -> Substitution {
    substitution(ops, step, true)
}

fn substitution<T: Scalar>(ops: &Operands<T>, step: &Step<T>, named: bool) -> Substitution {
    let formula = step.equation.formula_latex(step.link, ops.robot.dof());
    let Some((_, rhs)) = formula.split_once(" = ") else { return Substitution::default() };
    let mut out = String::new();
    let mut where_: Vec<(String, Named)> = Vec::new();
    let mut rest = rhs;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("{}^")
            && let Some((frame, tail)) = group(after)
            && let Some((text, consumed, entry)) = operand(ops, rest, frame, tail, named)
        {
            out.push_str(&text);
            if let Some(entry) = entry
                && !where_.contains(&entry)
            {
                where_.push(entry);
            }
            rest = consumed;
            continue;
        }
        if let Some((text, consumed)) = scalar_operand(ops, rest) {
            out.push_str(&text);
            rest = consumed;
            continue;
        }
        let c = rest.chars().next().unwrap_or(' ');
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    if out == rhs {
        return Substitution { rhs: String::new(), where_ };
    }
    Substitution { rhs: out, where_ }
}

/// An operand's text, the input after it, and the matrix it names (if any).
type Replaced<'s> = (String, &'s str, Option<(String, Named)>);

/// `{}^{frame}X_{…}` at the start of `tail` (after the frame group; `whole` starts at its
/// `{}^`): its value or its name.
fn operand<'s, T: Scalar>(
    ops: &Operands<T>,
    whole: &str,
    frame: &str,
    tail: &'s str,
    named: bool,
) -> Option<Replaced<'s>> {
    let name_upto = |rest: &str| whole[..whole.len() - rest.len()].to_string();
    // ^{ci}I_i: the inertia about the centre of mass, named and written out below.
    if let Some(after) = tail.strip_prefix("I_") {
        let (sub, rest) = group(after)?;
        let i: usize = sub.parse().ok()?;
        let inertia = &ops.robot.links.get(i.checked_sub(1)?)?.inertia();
        let label = format!("{{}}^{{{frame}}}I_{{{sub}}}");
        return Some((label.clone(), rest, Some((label, Named::Matrix(ops.rows(inertia))))));
    }
    let a: usize = frame.parse().ok()?;
    for (symbol, quantity) in VECTOR_SYMBOLS {
        let Some(after) = tail.strip_prefix(symbol) else { continue };
        let after = after.strip_prefix('_')?;
        let (sub, rest) = group(after)?;
        let (quantity, sub) = match sub.strip_prefix('c') {
            Some(index) if quantity == Quantity::VDot => (Quantity::VcDot, index),
            _ => (quantity, sub),
        };
        if sub.parse::<usize>().ok()? != a {
            continue;
        }
        return Some(match ops.vector(quantity, a)? {
            Value::Vector(v) => ops.put(v, &name_upto(rest), rest, named),
            Value::Scalar(x) => ((ops.show)(x), rest, None),
        });
    }
    if let Some(after) = tail.strip_prefix(r"\hat{Z}_") {
        let (_, rest) = group(after)?;
        return Some((r"\left[0, 0, 1\right]".to_string(), rest, None));
    }
    if let Some(after) = tail.strip_prefix("g") {
        return Some((ops.row(&ops.robot.gravity), after, None));
    }
    let name = |symbol: &str, sub: &str| format!("{{}}^{{{frame}}}{symbol}_{{{sub}}}");
    if let Some(after) = tail.strip_prefix("R_") {
        let (sub, rest) = group(after)?;
        let r = ops.rotation(a, sub.parse().ok()?)?;
        return Some((name("R", sub), rest, Some((name("R", sub), Named::Matrix(ops.rows(&r))))));
    }
    if let Some(after) = tail.strip_prefix("P_") {
        let (sub, rest) = group(after)?;
        let p = ops.position(a, sub)?;
        return Some(ops.put(&p, &name_upto(rest), rest, named));
    }
    None
}

/// A joint rate `\dot{\theta}_{i}`, `\ddot{d}_{i}` or a mass `m_{i}` at the start of `s`.
fn scalar_operand<'s, T: Scalar>(ops: &Operands<T>, s: &'s str) -> Option<(String, &'s str)> {
    for accent in ["ddot", "dot"] {
        for letter in [r"\theta", "d"] {
            let prefix = format!(r"\{accent}{{{letter}}}_");
            if let Some(after) = s.strip_prefix(&prefix) {
                let (sub, rest) = group(after)?;
                let value = ops.joint_rate(accent, sub.parse().ok()?)?;
                return Some((format!(r"\left({value}\right)"), rest));
            }
        }
    }
    if let Some(after) = s.strip_prefix("m_") {
        let (sub, rest) = group(after)?;
        let i: usize = sub.parse().ok()?;
        let mass = &ops.robot.links.get(i.checked_sub(1)?)?.mass();
        return Some(((ops.show)(mass), rest));
    }
    None
}

/// A matrix in LaTeX: `\begin{bmatrix} a & b & c \\ … \end{bmatrix}`.
pub fn bmatrix(rows: &Rows) -> String {
    let lines: Vec<String> = rows.iter().map(|r| r.join(" & ")).collect();
    format!(r"\begin{{bmatrix}} {} \end{{bmatrix}}", lines.join(r" \\ "))
}

/// A named value in LaTeX: a matrix by rows, a vector as a column.
pub fn named_latex(value: &Named) -> String {
    match value {
        Named::Matrix(rows) => bmatrix(rows),
        Named::Vector(v) => format!(r"\begin{{bmatrix}} {} \end{{bmatrix}}", v.join(r" \\ ")),
    }
}

/// A matrix on one line: `[[a, b, c], [d, e, f], [g, h, i]]`.
pub fn inline(rows: &Rows) -> String {
    let lines: Vec<String> = rows.iter().map(|r| format!("[{}]", r.join(", "))).collect();
    format!("[{}]", lines.join(", "))
}

/// A named value on one line: `[[a, b, c], …]` or `[a, b, c]`.
pub fn named_inline(value: &Named) -> String {
    match value {
        Named::Matrix(rows) => inline(rows),
        Named::Vector(v) => format!("[{}]", v.join(", ")),
    }
}
