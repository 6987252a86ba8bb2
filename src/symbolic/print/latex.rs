//! LaTeX (math mode): `m_{2} l_{1} l_{2} c_{2} \left(2 \ddot{\theta}_{1} + \ddot{\theta}_{2}\right)`.

use super::{Form, abbreviation, split_name};
use crate::dynamics::JointKind;
use crate::symbolic::{Func, Symbol};
use num_traits::One;

pub fn print(f: &Form, joints: &[JointKind]) -> String {
    let mut out = String::new();
    write(&mut out, f, joints);
    out
}

/// `\theta_{1}`, `\dot{\theta}_{1}`, `\ddot{d}_{3}`, `l_{c1}`.
pub fn symbol(s: &Symbol, joints: &[JointKind]) -> String {
    let letter = |i: usize| match joints.get(i.wrapping_sub(1)) {
        Some(JointKind::Revolute) => r"\theta",
        Some(JointKind::Prismatic) => "d",
        None => "q",
    };
    match s {
        Symbol::Param(p) => {
            let (base, rest) = split_name(p);
            let base = match base {
                "alpha" => r"\alpha",
                "theta" => r"\theta",
                b if b.chars().count() > 1 => return format!(r"\mathrm{{{}}}", p.replace('_', r"\_")),
                b => b,
            };
            if rest.is_empty() { base.to_string() } else { format!("{base}_{{{rest}}}") }
        }
        Symbol::Q(i) => format!("{}_{{{i}}}", letter(*i)),
        Symbol::Qd(i) => format!(r"\dot{{{}}}_{{{i}}}", letter(*i)),
        Symbol::Qdd(i) => format!(r"\ddot{{{}}}_{{{i}}}", letter(*i)),
    }
}

fn write(out: &mut String, f: &Form, joints: &[JointKind]) {
    // Printing draws on the algebra's budget like the layout it prints (nothing once it is out).
    if !crate::symbolic::budget::charge(1) {
        return;
    }
    match f {
        Form::Num(r) if r.is_integer() => out.push_str(&r.to_string()),
        Form::Num(r) => out.push_str(&format!(r"\frac{{{}}}{{{}}}", r.numer(), r.denom())),
        Form::Sym(s) => out.push_str(&symbol(s, joints)),
        Form::Pi => out.push_str(r"\pi"),
        Form::Undefined => out.push_str(r"\text{undefined}"),
        Form::Decimal(text) => out.push_str(text),
        Form::Call(func, arg) => match abbreviation(*func, arg, joints) {
            Some(digits) => out.push_str(&format!("{}_{{{digits}}}", if *func == Func::Cos { 'c' } else { 's' })),
            None if *func == Func::Sqrt => {
                out.push_str(r"\sqrt{");
                write(out, arg, joints);
                out.push('}');
            }
            None => {
                out.push_str(&format!(r"\{}\left(", func.name()));
                write(out, arg, joints);
                out.push_str(r"\right)");
            }
        },
        Form::Sum(terms) => {
            super::write_sum(out, terms, "-", &|o, t| write(o, t, joints), &|o, t| write_term(o, t, joints));
        }
        Form::Neg(inner) => {
            out.push('-');
            write_term(out, inner, joints);
        }
        Form::Power(base, n) if *n < 0 => {
            out.push_str(r"\frac{1}{");
            write_power(out, base, -n, joints);
            out.push('}');
        }
        Form::Power(base, n) => write_power(out, base, *n, joints),
        Form::Product(factors) => write_product(out, factors, joints),
    }
}

fn write_term(out: &mut String, f: &Form, joints: &[JointKind]) {
    if matches!(f, Form::Sum(_)) {
        out.push_str(r"\left(");
        write(out, f, joints);
        out.push_str(r"\right)");
    } else {
        write(out, f, joints);
    }
}

fn write_power(out: &mut String, base: &Form, n: i64, joints: &[JointKind]) {
    let atomic = matches!(base, Form::Sym(_) | Form::Pi) || matches!(base, Form::Num(r) if r.is_integer());
    let call = matches!(base, Form::Call(..));
    if atomic || call {
        let mut inner = String::new();
        write(&mut inner, base, joints);
        // `c_{2}^{2}` is fine; `\sin\left(x\right)^{2}` too.
        out.push_str(&inner);
    } else {
        out.push_str(r"\left(");
        write(out, base, joints);
        out.push_str(r"\right)");
    }
    if n != 1 {
        out.push_str(&format!("^{{{n}}}"));
    }
}

fn write_product(out: &mut String, factors: &[Form], joints: &[JointKind]) {
    let mut numerator: Vec<String> = Vec::new();
    let mut denominator: Vec<String> = Vec::new();
    for f in factors {
        let mut s = String::new();
        match f {
            Form::Num(r) => {
                if !r.numer().is_one() {
                    numerator.push(r.numer().to_string());
                }
                if !r.denom().is_one() {
                    denominator.push(r.denom().to_string());
                }
                continue;
            }
            Form::Power(base, n) if *n < 0 => {
                write_power(&mut s, base, -n, joints);
                denominator.push(s);
                continue;
            }
            Form::Sum(_) | Form::Neg(_) => {
                s.push_str(r"\left(");
                write(&mut s, f, joints);
                s.push_str(r"\right)");
            }
            other => write(&mut s, other, joints),
        }
        numerator.push(s);
    }
    if numerator.is_empty() {
        numerator.push("1".into());
    }
    let top = numerator.join(" ");
    if denominator.is_empty() {
        out.push_str(&top);
    } else {
        out.push_str(&format!(r"\frac{{{top}}}{{{}}}", denominator.join(" ")));
    }
}
