//! Unicode, as written on the board: `m₂ l₁ l₂ c₂ (2θ̈₁ + θ̈₂) − m₂ l₁ l₂ s₂ θ̇₂²`.

use super::{Form, abbreviation, split_name};
use crate::dynamics::JointKind;
use crate::symbolic::{Func, Symbol};
use num_traits::One;

pub fn print(f: &Form, joints: &[JointKind]) -> String {
    let mut out = String::new();
    write(&mut out, f, joints);
    out
}

/// Digits lowered: `12` → `₁₂` (other characters kept).
fn subscript(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_digit() { crate::scripts::subscript(c).unwrap_or(c) } else { c }).collect()
}

/// `n` raised: `-2` → `⁻²`.
fn superscript(n: i64) -> String {
    crate::scripts::raised(&n.to_string())
}

/// θ₁, θ̇₁, θ̈₁ for a revolute joint, d₃, ḋ₃, d̈₃ for a prismatic one, q₁ when unknown.
pub fn symbol(s: &Symbol, joints: &[JointKind]) -> String {
    let letter = |i: usize| match joints.get(i.wrapping_sub(1)) {
        Some(JointKind::Revolute) => "θ",
        Some(JointKind::Prismatic) => "d",
        None => "q",
    };
    match s {
        Symbol::Param(p) => {
            let (base, rest) = split_name(p);
            format!("{base}{}", subscript(rest))
        }
        Symbol::Q(i) => format!("{}{}", letter(*i), subscript(&i.to_string())),
        Symbol::Qd(i) => format!("{}\u{307}{}", letter(*i), subscript(&i.to_string())),
        Symbol::Qdd(i) => format!("{}\u{308}{}", letter(*i), subscript(&i.to_string())),
    }
}

fn write(out: &mut String, f: &Form, joints: &[JointKind]) {
    // Printing draws on the algebra's budget like the layout it prints (nothing once it is out).
    if !crate::symbolic::budget::charge(1) {
        return;
    }
    match f {
        Form::Num(r) => out.push_str(&r.to_string()),
        Form::Sym(s) => out.push_str(&symbol(s, joints)),
        Form::Pi => out.push('π'),
        Form::Undefined => out.push_str("undefined"),
        Form::Decimal(text) => out.push_str(text),
        Form::Call(func, arg) => match abbreviation(*func, arg, joints) {
            Some(digits) => {
                out.push(if *func == Func::Cos { 'c' } else { 's' });
                out.push_str(&subscript(&digits));
            }
            None if *func == Func::Sqrt && is_atomic(arg) => {
                out.push('√');
                write(out, arg, joints);
            }
            None => {
                out.push_str(if *func == Func::Sqrt { "√" } else { func.name() });
                out.push('(');
                write(out, arg, joints);
                out.push(')');
            }
        },
        Form::Sum(terms) => {
            super::write_sum(out, terms, "−", &|o, t| write(o, t, joints), &|o, t| write_term(o, t, joints));
        }
        Form::Neg(inner) => {
            out.push('−');
            write_term(out, inner, joints);
        }
        Form::Power(base, n) if *n < 0 => {
            out.push_str("1/");
            write_power(out, base, -n, joints);
        }
        Form::Power(base, n) => write_power(out, base, *n, joints),
        Form::Product(factors) => write_product(out, factors, joints),
    }
}

fn write_term(out: &mut String, f: &Form, joints: &[JointKind]) {
    if matches!(f, Form::Sum(_)) {
        out.push('(');
        write(out, f, joints);
        out.push(')');
    } else {
        write(out, f, joints);
    }
}

fn is_atomic(f: &Form) -> bool {
    match f {
        Form::Sym(_) | Form::Pi | Form::Call(..) => true,
        Form::Num(r) => r.is_integer(),
        _ => false,
    }
}

fn write_power(out: &mut String, base: &Form, n: i64, joints: &[JointKind]) {
    if is_atomic(base) {
        write(out, base, joints);
    } else {
        out.push('(');
        write(out, base, joints);
        out.push(')');
    }
    if n != 1 {
        out.push_str(&superscript(n));
    }
}

/// Factors side by side (`2 m₂ l₁`), a coefficient's denominator and negative powers after `/`.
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
                s.push('(');
                write(&mut s, f, joints);
                s.push(')');
            }
            other => write(&mut s, other, joints),
        }
        numerator.push(s);
    }
    if numerator.is_empty() {
        numerator.push("1".into());
    }
    // A number joins the next factor without a space: 2θ̈₁, as on the board.
    let mut text = String::new();
    for (k, factor) in numerator.iter().enumerate() {
        if k > 0 {
            let previous_is_number = numerator[k - 1].chars().all(|c| c.is_ascii_digit());
            if !previous_is_number || factor.starts_with(|c: char| c.is_ascii_digit()) {
                text.push(' ');
            }
        }
        text.push_str(factor);
    }
    out.push_str(&text);
    match denominator.len() {
        0 => {}
        1 => out.push_str(&format!("/{}", denominator[0])),
        _ => out.push_str(&format!("/({})", denominator.join(" "))),
    }
}
