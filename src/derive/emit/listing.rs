//! A `Program` written out as a Rust, C or Python function: one temporary per operation.

use super::builder::{Id, Input, Node, Unary};
use super::program::Program;
use crate::symbolic::{Language, comment, identifier, parameter_identifiers};
use std::fmt::Write;

/// A program being written out in one language.
pub(super) struct Listing<'a> {
    program: &'a Program,
    language: Language,
    /// Each node's temporary (operations only).
    names: Vec<Option<String>>,
    /// The parameters' identifiers in this language.
    parameters: Vec<String>,
}

impl<'a> Listing<'a> {
    /// `program` in `language`, with its parameters' identifiers and its temporaries' names.
    pub(super) fn new(program: &'a Program, language: Language) -> Listing<'a> {
        let parameters = parameter_identifiers(&program.parameters, language);
        Listing { program, language, names: temporaries(program, &parameters), parameters }
    }

    /// A number as a literal that reads back to the same double; negative ones in parentheses.
    fn literal(&self, c: f64) -> String {
        let text = match (c.is_finite(), self.language) {
            (true, _) => format!("{c:?}"),
            (false, Language::Rust) if c.is_nan() => "f64::NAN".into(),
            (false, Language::Rust) => format!("{}f64::INFINITY", if c < 0.0 { "-" } else { "" }),
            (false, Language::C) if c.is_nan() => "NAN".into(),
            (false, Language::C) => format!("{}INFINITY", if c < 0.0 { "-" } else { "" }),
            (false, Language::Python) if c.is_nan() => "math.nan".into(),
            (false, Language::Python) => format!("{}math.inf", if c < 0.0 { "-" } else { "" }),
        };
        if c < 0.0 { format!("({text})") } else { text }
    }

    /// Node `a` where it is read: a literal, an input or a temporary.
    fn operand(&self, a: Id) -> String {
        match self.program.nodes[a as usize] {
            Node::Const(c) => self.literal(c),
            Node::Input(Input::Q(k)) => format!("q[{k}]"),
            Node::Input(Input::Qd(k)) => format!("qd[{k}]"),
            Node::Input(Input::Qdd(k)) => format!("qdd[{k}]"),
            Node::Input(Input::Parameter(k)) => self.parameters[k].clone(),
            Node::Unary(..) | Node::Binary(..) => self.names[a as usize].clone().unwrap_or_default(),
        }
    }

    /// The right-hand side of an operation's temporary.
    fn operation(&self, node: Node) -> String {
        match node {
            Node::Binary(op, a, b) => format!("{} {} {}", self.operand(a), op.symbol(), self.operand(b)),
            Node::Unary(Unary::Neg, a) => format!("-{}", self.operand(a)),
            Node::Unary(op, a) => {
                let f = match op {
                    Unary::Sin => "sin",
                    Unary::Cos => "cos",
                    _ => "sqrt",
                };
                let x = self.operand(a);
                match self.language {
                    Language::Rust => format!("{x}.{f}()"),
                    Language::C => format!("{f}({x})"),
                    Language::Python => format!("math.{f}({x})"),
                }
            }
            Node::Const(_) | Node::Input(_) => String::new(),
        }
    }

    /// (temporary, right-hand side) of every operation, in order.
    fn assignments(&self) -> impl Iterator<Item = (String, String)> + '_ {
        self.program
            .nodes
            .iter()
            .zip(&self.names)
            .filter_map(|(node, name)| name.as_ref().map(|name| (name.clone(), self.operation(*node))))
    }

    /// The arguments τ does not depend on (q, qd, qdd or a parameter), in signature order.
    fn unused_arguments(&self) -> Vec<String> {
        let p = self.program;
        let read = |used: fn(Input) -> bool| p.nodes.iter().any(|n| matches!(*n, Node::Input(i) if used(i)));
        let joints = [
            ("q", read(|i| matches!(i, Input::Q(_)))),
            ("qd", read(|i| matches!(i, Input::Qd(_)))),
            ("qdd", read(|i| matches!(i, Input::Qdd(_)))),
        ];
        let mut unused: Vec<String> = joints.iter().filter(|(_, r)| !r).map(|(name, _)| (*name).to_string()).collect();
        let parameter_read = |k: usize| p.nodes.contains(&Node::Input(Input::Parameter(k)));
        unused.extend(
            self.parameters.iter().enumerate().filter(|(k, _)| !parameter_read(*k)).map(|(_, name)| name.clone()),
        );
        unused
    }

    pub(super) fn function(&self, name: &str) -> String {
        let name = identifier(name, self.language);
        let p = self.program;
        let (n, m) = (p.dof, p.outputs.len());
        let results: Vec<String> = p.outputs.iter().map(|&o| self.operand(o)).collect();
        let about = comment(&format!("{}; {}", p.about, p.operation_count()));
        let outputs = comment(&format!("outputs: {}", p.names.join(", ")));
        let mut out = String::new();
        match self.language {
            Language::Rust => {
                let params: String = self.parameters.iter().map(|x| format!(", {x}: f64")).collect();
                let _ = writeln!(out, "/// Generated by nelab: {about}.\n/// {outputs}.");
                let _ = writeln!(out, "#[allow(unused_variables, unused_parens, non_snake_case, clippy::all)]");
                let _ = writeln!(
                    out,
                    "pub fn {name}(q: &[f64; {n}], qd: &[f64; {n}], qdd: &[f64; {n}]{params}) -> [f64; {m}] {{"
                );
                for (v, e) in self.assignments() {
                    let _ = writeln!(out, "    let {v} = {e};");
                }
                let _ = writeln!(out, "    [{}]\n}}", results.join(", "));
            }
            Language::C => {
                let params: String = self.parameters.iter().map(|x| format!(", double {x}")).collect();
                let _ = writeln!(out, "/* Generated by nelab: {about}.\n   {outputs}. */\n#include <math.h>");
                let _ = writeln!(
                    out,
                    "void {name}(const double q[{n}], const double qd[{n}], const double qdd[{n}]{params}, double out[{m}]) {{"
                );
                for unused in self.unused_arguments() {
                    let _ = writeln!(out, "    (void){unused};");
                }
                for (v, e) in self.assignments() {
                    let _ = writeln!(out, "    const double {v} = {e};");
                }
                for (k, r) in results.iter().enumerate() {
                    let _ = writeln!(out, "    out[{k}] = {r};");
                }
                let _ = writeln!(out, "}}");
            }
            Language::Python => {
                let params: String = self.parameters.iter().map(|x| format!(", {x}")).collect();
                let _ = writeln!(out, "# Generated by nelab: {about}.\n# {outputs}.\nimport math\n");
                let _ = writeln!(out, "def {name}(q, qd, qdd{params}):");
                for (v, e) in self.assignments() {
                    let _ = writeln!(out, "    {v} = {e}");
                }
                let _ = writeln!(out, "    return [{}]", results.join(", "));
            }
        }
        out
    }
}

/// Each operation's temporary: `s1`, `c1` for sin q₁, cos q₁, else `x0`, `x1`, …;
/// prefixed with `_` as often as needed to differ from every parameter's name.
fn temporaries(program: &Program, parameters: &[String]) -> Vec<Option<String>> {
    let mut next = 0;
    let mut fresh = || {
        next += 1;
        format!("x{}", next - 1)
    };
    let nodes = &program.nodes;
    let mut names: Vec<Option<String>> = nodes
        .iter()
        .map(|node| match *node {
            Node::Const(_) | Node::Input(_) => None,
            Node::Unary(op @ (Unary::Sin | Unary::Cos), a) => Some(match nodes[a as usize] {
                Node::Input(Input::Q(k)) => format!("{}{}", if op == Unary::Sin { 's' } else { 'c' }, k + 1),
                _ => fresh(),
            }),
            _ => Some(fresh()),
        })
        .collect();
    while names.iter().flatten().any(|n| parameters.contains(n)) {
        names.iter_mut().flatten().for_each(|n| n.insert(0, '_'));
    }
    names
}
