//! Plain ASCII: `2*m2*l1*l2*cos(q2) - m2*l2^2/3`; it parses back to the same expression.

use super::Form;
use crate::symbolic::{Func, MAX_EXPONENT, Rational};
use num_traits::One;

pub fn print(f: &Form) -> String {
    let mut out = String::new();
    write(&mut out, f);
    out
}

fn write(out: &mut String, f: &Form) {
    // Printing draws on the algebra's budget like the layout it prints (nothing once it is out).
    if !crate::symbolic::budget::charge(1) {
        return;
    }
    match f {
        Form::Num(r) => write_num(out, r),
        Form::Sym(s) => out.push_str(&s.to_string()),
        Form::Pi => out.push_str("pi"),
        Form::Undefined => out.push_str("undefined"),
        Form::Decimal(text) => out.push_str(text),
        Form::Call(func, arg) => {
            out.push_str(func.name());
            out.push('(');
            write(out, arg);
            out.push(')');
        }
        Form::Sum(terms) => super::write_sum(out, terms, "-", &|o, t| write(o, t), &|o, t| write_factor(o, t)),
        Form::Neg(inner) => {
            out.push('-');
            write_factor(out, inner);
        }
        // (a + b)^-2, not 1/(a + b)^2: that reads back as 1/(a^2 + 2*a*b + b^2), another expression.
        Form::Power(base, n) if *n < 0 && !invertible(base, *n) => write_power(out, base, *n),
        Form::Power(base, n) if *n < 0 => {
            out.push_str("1/");
            write_power(out, base, -n);
        }
        Form::Power(base, n) => write_power(out, base, *n),
        Form::Product(factors) => write_product(out, factors),
    }
}

fn write_num(out: &mut String, r: &Rational) {
    out.push_str(&r.to_string());
}

/// A term's magnitude inside a sum: a product needs no parentheses, a sum does.
fn write_factor(out: &mut String, f: &Form) {
    match f {
        Form::Sum(_) => {
            out.push('(');
            write(out, f);
            out.push(')');
        }
        other => write(out, other),
    }
}

fn is_atomic(f: &Form) -> bool {
    match f {
        Form::Sym(_) | Form::Pi | Form::Call(..) | Form::Undefined => true,
        Form::Num(r) => r.is_integer(),
        _ => false,
    }
}

/// Whether base^n (n < 0) may be written 1/base^-n: reading base^-n back must give that very
/// power, but (a + b)^2 is expanded and sin(x)^2 becomes 1 - cos(x)^2.
fn invertible(base: &Form, n: i64) -> bool {
    n == -1 || !matches!(base, Form::Sum(_) | Form::Call(Func::Sin, _))
}

fn write_power(out: &mut String, base: &Form, n: i64) {
    if n.unsigned_abs() > MAX_EXPONENT.unsigned_abs() {
        // The parser takes exponents up to 64: q1^4097 reads back from ((q1^64)^64*q1).
        let (high, low) = (n / MAX_EXPONENT, n % MAX_EXPONENT);
        out.push_str("((");
        write_power(out, base, high);
        out.push_str(&format!(")^{MAX_EXPONENT}"));
        if low != 0 {
            out.push('*');
            write_power(out, base, low);
        }
        out.push(')');
        return;
    }
    if is_atomic(base) {
        write(out, base);
    } else {
        out.push('(');
        write(out, base);
        out.push(')');
    }
    if n != 1 {
        out.push_str(&format!("^{n}"));
    }
}

/// Numerator factors joined by `*`, then `/` and the denominator.
fn write_product(out: &mut String, factors: &[Form]) {
    let mut numerator: Vec<String> = Vec::new();
    let mut denominator: Vec<String> = Vec::new();
    let below = factors.iter().filter(|f| matches!(f, Form::Power(_, n) if *n < 0)).count();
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
            // A sum goes below the line only alone and to the first power: x/((a + b)*c) and
            // x/(a + b)^2 would read back as x/(a*c + b*c) and x/(a^2 + 2*a*b + b^2).
            Form::Power(base, n)
                if *n < 0 && invertible(base, *n) && (!matches!(**base, Form::Sum(_)) || below == 1) =>
            {
                write_power(&mut s, base, -n);
                denominator.push(s);
                continue;
            }
            Form::Power(base, n) if *n < 0 => write_power(&mut s, base, *n),
            Form::Sum(_) | Form::Neg(_) => {
                s.push('(');
                write(&mut s, f);
                s.push(')');
            }
            other => write(&mut s, other),
        }
        numerator.push(s);
    }
    if numerator.is_empty() {
        numerator.push("1".into());
    }
    out.push_str(&numerator.join("*"));
    match denominator.len() {
        0 => {}
        1 => out.push_str(&format!("/{}", denominator[0])),
        _ => out.push_str(&format!("/({})", denominator.join("*"))),
    }
}
