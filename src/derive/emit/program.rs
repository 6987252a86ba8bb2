//! `Program`: a recorded straight-line program, its operation count and its interpreter.

use super::builder::{Binary, Id, Node, Unary, live};
use super::listing::Listing;
use crate::symbolic::Language;
use std::fmt;

/// How many operations of each kind a program performs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OperationCount {
    /// Additions a + b.
    pub adds: usize,
    /// Subtractions a − b.
    pub subs: usize,
    /// Multiplications a · b.
    pub muls: usize,
    /// Divisions a / b.
    pub divs: usize,
    /// Negations −a.
    pub negs: usize,
    /// Sines sin a.
    pub sins: usize,
    /// Cosines cos a.
    pub coss: usize,
    /// Square roots √a.
    pub sqrts: usize,
}

impl OperationCount {
    /// Every operation, negations and functions included.
    pub fn total(&self) -> usize {
        self.flops() + self.negs + self.sins + self.coss + self.sqrts
    }

    /// The floating-point arithmetic: additions, subtractions, multiplications, divisions.
    pub fn flops(&self) -> usize {
        self.adds + self.subs + self.muls + self.divs
    }
}

impl fmt::Display for OperationCount {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} operations: {} +, {} −, {} ×", self.total(), self.adds, self.subs, self.muls)?;
        let rest = [(self.divs, "/"), (self.negs, "neg"), (self.sins, "sin"), (self.coss, "cos"), (self.sqrts, "sqrt")];
        for (count, name) in rest.into_iter().filter(|(count, _)| *count > 0) {
            write!(f, ", {count} {name}")?;
        }
        Ok(())
    }
}

/// A straight-line program computing its outputs (τ_1 … τ_n, or any list of closed forms)
/// from q, q̇, q̈ (and the parameters, unless folded in): only live operations, each
/// distinct one once.
#[derive(Clone, Debug, PartialEq)]
pub struct Program {
    /// What it computes, for the header of emitted code (``τ of `puma560` …``).
    pub(super) about: String,
    pub(super) dof: usize,
    pub(super) parameters: Vec<String>,
    pub(super) nodes: Vec<Node>,
    pub(super) outputs: Vec<Id>,
    /// The outputs' names (`tau1`, `M11`, …).
    pub(super) names: Vec<String>,
}

impl Program {
    /// The program the outputs of a recording reach (dead code dropped).
    #[expect(clippy::needless_pass_by_value, reason = "the recording is used up: the program keeps only its live part")]
    pub(super) fn new(
        about: String,
        dof: usize,
        parameters: Vec<String>,
        recorded: (Vec<Node>, Vec<Id>),
        names: Vec<String>,
    ) -> Program {
        let (nodes, outputs) = live(&recorded.0, &recorded.1);
        Program { about, dof, parameters, nodes, outputs, names }
    }

    /// The number of joints n (the length of q, q̇, q̈).
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// The outputs' names, in order (`tau1` … for τ).
    pub fn output_names(&self) -> &[String] {
        &self.names
    }

    /// The parameters the program takes after q, q̇, q̈, in order (empty when folded in).
    pub fn parameters(&self) -> &[String] {
        &self.parameters
    }

    /// The operations, by kind.
    pub fn operation_count(&self) -> OperationCount {
        let mut count = OperationCount::default();
        for node in &self.nodes {
            let slot = match node {
                Node::Const(_) | Node::Input(_) => continue,
                Node::Binary(Binary::Add, ..) => &mut count.adds,
                Node::Binary(Binary::Sub, ..) => &mut count.subs,
                Node::Binary(Binary::Mul, ..) => &mut count.muls,
                Node::Binary(Binary::Div, ..) => &mut count.divs,
                Node::Unary(Unary::Neg, _) => &mut count.negs,
                Node::Unary(Unary::Sin, _) => &mut count.sins,
                Node::Unary(Unary::Cos, _) => &mut count.coss,
                Node::Unary(Unary::Sqrt, _) => &mut count.sqrts,
            };
            *slot += 1;
        }
        count
    }

    /// The outputs at (q, q̇, q̈) with `parameters` (in the order of [`Program::parameters`];
    /// ignored when folded in), by interpreting the program.
    ///
    /// # Panics
    /// When q, q̇, q̈ have fewer than n entries or `parameters` fewer than the program takes.
    pub fn eval(&self, q: &[f64], qd: &[f64], qdd: &[f64], parameters: &[f64]) -> Vec<f64> {
        let mut values: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let v = match *node {
                Node::Const(c) => c,
                Node::Input(i) => i.value(q, qd, qdd, parameters),
                Node::Unary(op, a) => op.apply(values[a as usize]),
                Node::Binary(op, a, b) => op.apply(values[a as usize], values[b as usize]),
            };
            values.push(v);
        }
        self.outputs.iter().map(|&o| values[o as usize]).collect()
    }

    /// A Rust function `name(q: &[f64; n], qd: &[f64; n], qdd: &[f64; n], p: f64, …) -> [f64; m]`.
    pub fn to_rust(&self, name: &str) -> String {
        self.to_code(name, Language::Rust)
    }

    /// A C function `void name(const double q[n], …, double p, …, double out[m])`.
    pub fn to_c(&self, name: &str) -> String {
        self.to_code(name, Language::C)
    }

    /// A Python function `def name(q, qd, qdd, p, …)` returning the list of outputs.
    pub fn to_python(&self, name: &str) -> String {
        self.to_code(name, Language::Python)
    }

    /// The function `name` in `language`: one temporary per operation, then the outputs.
    pub fn to_code(&self, name: &str, language: Language) -> String {
        Listing::new(self, language).function(name)
    }
}
