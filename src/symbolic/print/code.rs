//! Code for machines: a Rust, C or Python function computing a list of expressions, with
//! common subexpressions computed once (every repeated sum, product, power or call
//! becomes a temporary; every sin/cos becomes one named like Craig's s₁, c₁₂).

use super::{Form, abbreviation, identifier, parameter_identifiers};
use crate::dynamics::JointKind;
use crate::symbolic::{Func, Rational, Symbol};
use num_bigint::BigInt;
use std::collections::HashMap;
use std::fmt::Write;

/// The target language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    Rust,
    C,
    Python,
}

struct Emitter<'a> {
    language: Language,
    joints: &'a [JointKind],
    /// A parameter's name → its identifier in the code.
    parameters: HashMap<String, String>,
    /// Plain text of a subtree → how often it occurs.
    uses: HashMap<String, usize>,
    /// Plain text of a subtree → its temporary's name.
    names: HashMap<String, String>,
    /// The temporaries, in order: (name, code).
    lines: Vec<(String, String)>,
}

fn is_compound(f: &Form) -> bool {
    matches!(f, Form::Sum(_) | Form::Product(_) | Form::Power(..) | Form::Call(..) | Form::Neg(_))
}

fn count(f: &Form, uses: &mut HashMap<String, usize>) {
    if is_compound(f) {
        *uses.entry(f.plain()).or_insert(0) += 1;
    }
    match f {
        Form::Sum(xs) | Form::Product(xs) => xs.iter().for_each(|x| count(x, uses)),
        Form::Power(x, _) | Form::Neg(x) | Form::Call(_, x) => count(x, uses),
        _ => {}
    }
}

impl Emitter<'_> {
    fn number(&self, r: &Rational) -> String {
        let float = |n: BigInt| format!("{n}.0");
        match (r.is_integer(), self.language) {
            (true, Language::Python) => r.numer().to_string(),
            (true, _) => float(r.numer()),
            (false, Language::Python) => format!("({}/{})", r.numer(), r.denom()),
            (false, _) => format!("({}/{})", float(r.numer()), float(r.denom())),
        }
    }

    fn symbol(&self, s: &Symbol) -> String {
        match s {
            Symbol::Param(p) => self.parameters.get(&**p).cloned().unwrap_or_else(|| identifier(p, self.language)),
            Symbol::Q(i) => format!("q[{}]", i - 1),
            Symbol::Qd(i) => format!("qd[{}]", i - 1),
            Symbol::Qdd(i) => format!("qdd[{}]", i - 1),
        }
    }

    fn call(&self, func: Func, arg: &str) -> String {
        match self.language {
            Language::Rust => format!("({arg}).{}()", func.name()),
            Language::C => format!("{}({arg})", func.name()),
            Language::Python => format!("math.{}({arg})", func.name()),
        }
    }

    fn power(&self, base: &str, n: i64) -> String {
        match (self.language, n) {
            (_, 2) => format!("{base} * {base}"),
            (Language::Rust, n) => format!("{base}.powi({n})"),
            (Language::C, n) => format!("pow({base}, {n})"),
            (Language::Python, n) => format!("{base} ** {n}"),
        }
    }

    /// The code of `f`, using (and creating) temporaries for shared subtrees.
    fn emit(&mut self, f: &Form) -> String {
        let key = f.plain();
        if let Some(name) = self.names.get(&key) {
            return name.clone();
        }
        let code = match f {
            Form::Num(r) => self.number(r),
            Form::Sym(s) => self.symbol(s),
            Form::Pi => match self.language {
                Language::Rust => "std::f64::consts::PI".into(),
                Language::C => "M_PI".into(),
                Language::Python => "math.pi".into(),
            },
            Form::Undefined => "f64::NAN".into(),
            Form::Decimal(text) => text.clone(),
            Form::Call(func, arg) => {
                let inner = self.emit(arg);
                self.call(*func, &inner)
            }
            Form::Neg(x) => format!("-{}", self.operand(x)),
            Form::Sum(terms) => {
                let mut s = String::new();
                for (k, t) in terms.iter().enumerate() {
                    match (k, t) {
                        (0, t) => s.push_str(&self.emit(t)),
                        (_, Form::Neg(x)) => {
                            let x = self.operand(x);
                            let _ = write!(s, " - {x}");
                        }
                        (_, t) => {
                            let t = self.emit(t);
                            let _ = write!(s, " + {t}");
                        }
                    }
                }
                s
            }
            Form::Product(factors) => {
                let parts: Vec<String> = factors.iter().map(|x| self.operand(x)).collect();
                parts.join(" * ")
            }
            Form::Power(base, n) if *n < 0 => {
                let b = self.operand(base);
                let p = if *n == -1 { b } else { format!("({})", self.power(&b, -n)) };
                format!("{} / {p}", self.number(&Rational::ONE))
            }
            Form::Power(base, n) => {
                let b = self.operand(base);
                self.power(&b, *n)
            }
        };
        let shared = self.uses.get(&key).copied().unwrap_or(0) > 1 || matches!(f, Form::Call(..));
        if shared && is_compound(f) {
            let name = match f {
                Form::Call(func, arg) => match abbreviation(*func, arg, self.joints) {
                    Some(d) => format!("{}{d}", if *func == Func::Cos { 'c' } else { 's' }),
                    None => format!("x{}", self.lines.len()),
                },
                _ => format!("x{}", self.lines.len()),
            };
            self.lines.push((name.clone(), code));
            self.names.insert(key, name.clone());
            return name;
        }
        code
    }

    /// `f` as an operand of `*` or `-`: parenthesized unless atomic.
    fn operand(&mut self, f: &Form) -> String {
        let code = self.emit(f);
        let atomic = code.chars().all(|c| c.is_alphanumeric() || "_[].".contains(c));
        if atomic { code } else { format!("({code})") }
    }
}

/// A function `name(q, qd, qdd, parameters…)` returning `outputs`, in `language`.
pub fn code(name: &str, outputs: &[Form], parameters: &[String], joints: &[JointKind], language: Language) -> String {
    let mut uses = HashMap::new();
    outputs.iter().for_each(|f| count(f, &mut uses));
    let name = identifier(name, language);
    let safe = parameter_identifiers(parameters, language);
    let map = parameters.iter().cloned().zip(safe.iter().cloned()).collect();
    let parameters: &[String] = &safe;
    let mut emitter = Emitter { language, joints, parameters: map, uses, names: HashMap::new(), lines: Vec::new() };
    let results: Vec<String> = outputs.iter().map(|f| emitter.emit(f)).collect();
    let n = joints.len();
    let mut out = String::new();
    match language {
        Language::Rust => {
            let params: String = parameters.iter().map(|p| format!(", {p}: f64")).collect();
            let _ = writeln!(out, "/// Generated by nelab.");
            let _ = writeln!(out, "#[allow(unused_variables, clippy::all)]");
            let _ = writeln!(
                out,
                "pub fn {name}(q: &[f64; {n}], qd: &[f64; {n}], qdd: &[f64; {n}]{params}) -> [f64; {}] {{",
                outputs.len()
            );
            for (v, c) in &emitter.lines {
                let _ = writeln!(out, "    let {v} = {c};");
            }
            let _ = writeln!(out, "    [{}]", results.join(", "));
            let _ = writeln!(out, "}}");
        }
        Language::C => {
            let params: String = parameters.iter().map(|p| format!(", double {p}")).collect();
            let _ = writeln!(out, "/* Generated by nelab. */");
            let _ = writeln!(out, "#include <math.h>");
            let _ = writeln!(
                out,
                "void {name}(const double q[{n}], const double qd[{n}], const double qdd[{n}]{params}, double out[{}]) {{",
                outputs.len()
            );
            for (v, c) in &emitter.lines {
                let _ = writeln!(out, "    const double {v} = {c};");
            }
            for (k, r) in results.iter().enumerate() {
                let _ = writeln!(out, "    out[{k}] = {r};");
            }
            let _ = writeln!(out, "}}");
        }
        Language::Python => {
            let params: String = parameters.iter().map(|p| format!(", {p}")).collect();
            let _ = writeln!(out, "# Generated by nelab.");
            let _ = writeln!(out, "import math\n");
            let _ = writeln!(out, "def {name}(q, qd, qdd{params}):");
            for (v, c) in &emitter.lines {
                let _ = writeln!(out, "    {v} = {c}");
            }
            let _ = writeln!(out, "    return [{}]", results.join(", "));
        }
    }
    out
}
