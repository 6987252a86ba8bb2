//! The plain expression syntax of SPEC §4, with the shortcuts students type.
//!
//! Grammar (juxtaposition is multiplication, at the level of `*` and `/`):
//! ```text
//! sum     = product (("+" | "-") product)*
//! product = unary (("*" | "/" | <juxtaposition>) unary)*
//! unary   = ("-" | "+") unary | power
//! power   = atom (("^" | "**") unary)?
//! atom    = number | name | name "(" sum ")" | "(" sum ")"
//! ```
//! Names resolve in this order: a robot parameter, `pi`, a joint variable
//! (`q1`, `qd1`, `qdd1` and the aliases `theta1 th1 θ1`, `d3`, `dq1 thd1 θ̇1`,
//! `ddq1 thdd1 θ̈1`), Craig's abbreviations (`c1`, `s12` = sin(q1+q2)).

use super::budget::{self, Limits};
use super::input::{Plain, to_plain};
use super::{Expr, MAX_DECIMAL_DIGITS, Rational, Symbol};
use crate::dynamics::JointKind;
use crate::suggest;
use std::fmt;

/// What names mean while parsing: the robot's parameters and joints.
#[derive(Clone, Debug, Default)]
pub struct ParseContext {
    /// The names that are parameters (a parameter of the same name wins over a shortcut).
    pub parameters: Vec<String>,
    /// Empty where joint variables may not appear (robot files).
    pub joints: Vec<JointKind>,
}

/// A syntax or name error, with the place (a character index into the input).
#[derive(Clone, Debug, PartialEq)]
pub struct ParseError {
    /// The input as given.
    pub input: String,
    /// Index of the offending character (in characters, not bytes).
    pub at: usize,
    /// What is wrong.
    pub message: String,
    /// What would be right, if there is something to say.
    pub hint: Option<String>,
}

impl std::error::Error for ParseError {}

impl fmt::Display for ParseError {
    /// The message, then the input with a caret under the offending character.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{} (at character {})", self.message, self.at + 1)?;
        writeln!(f, "  {}", self.input)?;
        write!(f, "  {}^", " ".repeat(self.at))?;
        if let Some(hint) = &self.hint {
            write!(f, "\n  hint: {hint}")?;
        }
        Ok(())
    }
}

/// Deeper nesting than this is refused rather than risk the stack.
const MAX_DEPTH: usize = 200;
/// Larger integer exponents are refused: nothing in robot dynamics needs them.
pub const MAX_EXPONENT: i64 = 64;

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(Rational),
    Name(String),
    Op(char),
    End,
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    at: usize,
}

/// Parses `input` in the plain syntax.
///
/// # Errors
/// A [`ParseError`] pointing at the first character that cannot be read, or at a
/// name that is not known in `ctx` (with the known names and a near one).
pub fn parse(input: &str, ctx: &ParseContext) -> Result<Expr, ParseError> {
    let plain = to_plain(input);
    parse_plain(&plain.text, ctx).map_err(|e| relocated(e, input, &plain))
}

/// A parse error in the plain spelling, pointed into what was typed.
fn relocated(e: ParseError, input: &str, plain: &Plain) -> ParseError {
    ParseError { input: input.to_string(), at: plain.input_index(e.at), ..e }
}

fn parse_plain(input: &str, ctx: &ParseContext) -> Result<Expr, ParseError> {
    let tokens = lex(input)?;
    let mut parser = Parser { input, tokens, pos: 0, ctx, depth: 0 };
    // Every product, power and sine of a sum is expanded as it is read: that work is bounded.
    // An error placed where the budget ran out comes first; else a stop is placed at the end.
    let mut parsed = None;
    let stop = budget::within(Limits::PARSE, || parsed = Some(parser.sum())).err();
    let expr = match (parsed, stop) {
        (Some(Err(e)), _) => return Err(e),
        (Some(Ok(expr)), None) => expr,
        (_, stop) => {
            return Err(too_large(input, parser.peek().at, stop.unwrap_or(budget::Stop::Work(Limits::PARSE.work))));
        }
    };
    match parser.peek().tok {
        Tok::End => Ok(expr),
        Tok::Op(')') => Err(parser.error_here("unmatched `)`", None)),
        _ => Err(parser.error_here("expected an operator or the end of the expression", None)),
    }
}

/// Parses a vector `[a, b, c]` or `(a, b, c)`, a scalar times a vector `m2 [a, b, c]`, or a
/// single expression `a` (a list of one). A space-separated `[a b c]` is refused as ambiguous.
///
/// # Errors
/// As [`parse`], with the place counted in the whole input.
pub fn parse_list(input: &str, ctx: &ParseContext) -> Result<Vec<Expr>, ParseError> {
    let plain = to_plain(input);
    parse_list_plain(&plain.text, ctx).map_err(|e| relocated(e, input, &plain))
}

/// Where a vector's brackets are: (open, close) of a top-level `[ … ]`, or of a `( … )` spanning
/// the whole input with a comma inside.
fn vector_brackets(chars: &[char], first: usize, last: usize) -> Option<(usize, usize)> {
    if let Some(open) = top_level(chars, '[') {
        return Some((open, last));
    }
    let (mut depth, mut comma) = (0i32, false);
    for (k, c) in chars.iter().enumerate().take(last + 1).skip(first) {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => {
                depth -= 1;
                if depth == 0 && k != last {
                    return None;
                }
            }
            ',' if depth == 1 => comma = true,
            _ => {}
        }
    }
    (chars.get(first) == Some(&'(') && chars.get(last) == Some(&')') && comma).then_some((first, last))
}

/// The first `c` outside every parenthesis.
fn top_level(chars: &[char], c: char) -> Option<usize> {
    let mut depth = 0i32;
    for (k, x) in chars.iter().enumerate() {
        if *x == c && depth == 0 {
            return Some(k);
        }
        match x {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            _ => {}
        }
    }
    None
}

/// `[0 0 qd1]`: two operands side by side at the top level of a vector without commas.
fn space_separated(chars: &[char]) -> Option<usize> {
    let operand_end = |c: char| c.is_alphanumeric() || c == ')' || c == '.' || ('\u{300}'..='\u{36f}').contains(&c);
    let operand_start = |c: char| c.is_alphanumeric() || c == '(' || c == '.';
    let mut depth = 0i32;
    for k in 0..chars.len() {
        match chars[k] {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ' ' if depth == 0 => {
                let before = chars[..k].iter().rev().find(|c| !c.is_whitespace());
                let after = chars[k..].iter().position(|c| !c.is_whitespace()).map(|j| k + j);
                if let (Some(b), Some(a)) = (before, after)
                    && operand_end(*b)
                    && operand_start(chars[a])
                {
                    return Some(a);
                }
            }
            _ => {}
        }
    }
    None
}

/// The component of a list that most looks like two run together by a forgotten comma
/// (`g c1 0` in `[g s1, g c1 0]`): operands side by side with a space between, a number after
/// a space first. `None` when no component has operands side by side.
pub fn run_together(input: &str) -> Option<String> {
    let plain = to_plain(input).text;
    let chars: Vec<char> = plain.chars().collect();
    let first = chars.iter().position(|c| !c.is_whitespace())?;
    let last = chars.iter().rposition(|c| !c.is_whitespace())?;
    let (start, end) =
        vector_brackets(&chars, first, last).map_or((first, last + 1), |(open, close)| (open + 1, close));
    let mut pieces = Vec::new();
    let (mut depth, mut from) = (0i32, start);
    for (k, c) in chars.iter().enumerate().take(end.min(chars.len())).skip(start) {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                pieces.push(&chars[from..k]);
                from = k + 1;
            }
            _ => {}
        }
    }
    pieces.push(&chars[from..end.min(chars.len())]);
    pieces
        .into_iter()
        .filter_map(|piece| {
            let at = space_separated(piece)?;
            let number_after = piece[at..].iter().any(char::is_ascii_digit)
                && piece.windows(2).any(|w| w[0] == ' ' && w[1].is_ascii_digit());
            Some((number_after, piece.iter().filter(|c| **c == ' ').count(), piece))
        })
        .max_by_key(|(number, spaces, _)| (*number, *spaces))
        .map(|(_, _, piece)| piece.iter().collect::<String>().trim().to_string())
}

fn parse_list_plain(input: &str, ctx: &ParseContext) -> Result<Vec<Expr>, ParseError> {
    let chars: Vec<char> = input.chars().collect();
    let first = chars.iter().position(|c| !c.is_whitespace()).unwrap_or(0);
    let last = chars.iter().rposition(|c| !c.is_whitespace()).unwrap_or(0);
    let Some((open, close)) = vector_brackets(&chars, first, last) else {
        return Ok(vec![parse_plain(input, ctx)?]);
    };
    if chars.get(open) == Some(&'[') && chars.get(close) != Some(&']') {
        return Err(error(
            input,
            chars.len(),
            "expected `]` to close the vector",
            Some("write a vector as [x, y, z]; a scalar may stand before it: m2 [x, y, z]".into()),
        ));
    }
    // A scalar before the vector: `m2 [ … ]`, `m2 * [ … ]`.
    let scalar: String = chars[..open].iter().collect();
    let scalar = scalar.trim().trim_end_matches(['*', '·']).trim_end();
    let factor = if scalar.is_empty() {
        None
    } else {
        Some(parse_plain(scalar, ctx).map_err(|e| ParseError { input: input.to_string(), ..e })?)
    };
    let (start, end) = (open + 1, close);
    let mut pieces = Vec::new();
    let (mut depth, mut from) = (0i32, start);
    for (k, c) in chars.iter().enumerate().take(end).skip(start) {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ',' if depth == 0 => {
                pieces.push((from, k));
                from = k + 1;
            }
            _ => {}
        }
    }
    pieces.push((from, end));
    if pieces.len() == 1
        && let Some(at) = space_separated(&chars[start..end])
    {
        return Err(error(
            input,
            start + at,
            "a vector written with spaces, [a b c], is ambiguous: a space also multiplies",
            Some("separate the components with commas: [a, b, c]".into()),
        ));
    }
    pieces
        .into_iter()
        .map(|(a, b)| {
            let piece: String = chars[a..b].iter().collect();
            let e = parse_plain(&piece, ctx).map_err(|e| ParseError { input: input.to_string(), at: a + e.at, ..e })?;
            Ok(match &factor {
                Some(k) => k.clone() * e,
                None => e,
            })
        })
        .collect()
}

fn error(input: &str, at: usize, message: impl Into<String>, hint: Option<String>) -> ParseError {
    ParseError { input: input.to_string(), at, message: message.into(), hint }
}

/// The algebra's budget ran out at `at` (or its clock guard fired: the machine was too slow).
fn too_large(input: &str, at: usize, stop: budget::Stop) -> ParseError {
    if let budget::Stop::Time(_) = stop {
        return error(input, at, format!("this could not be expanded: {stop}"), Some("run it again".into()));
    }
    let message = format!("this is too large to expand ({stop})");
    let hint = Some("every product, power and sine of a sum is expanded: use fewer terms or a lower power".into());
    error(input, at, message, hint)
}

fn is_name_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_' || ('\u{300}'..='\u{36f}').contains(&c)
}

/// ₀…₉ → 0…9, so that `θ̇₁` reads as `θ̇1`.
fn normalize_subscript(c: char) -> char {
    match c {
        '\u{2080}'..='\u{2089}' => char::from_digit(c as u32 - 0x2080, 10).unwrap_or(c),
        _ => c,
    }
}

fn lex(input: &str) -> Result<Vec<Token>, ParseError> {
    let chars: Vec<char> = input.chars().map(normalize_subscript).collect();
    let mut tokens = Vec::new();
    let mut k = 0;
    while k < chars.len() {
        let c = chars[k];
        let start = k;
        if c.is_whitespace() {
            k += 1;
        } else if c.is_ascii_digit() || (c == '.' && chars.get(k + 1).is_some_and(char::is_ascii_digit)) {
            k = scan_number(&chars, k);
            if chars.get(k) == Some(&'.') {
                return Err(error(
                    input,
                    k,
                    "a number has at most one decimal point",
                    Some("write decimals as 0.25".into()),
                ));
            }
            let text: String = chars[start..k].iter().collect();
            let value = Rational::from_decimal(&text).ok_or_else(|| {
                let max = MAX_DECIMAL_DIGITS;
                error(
                    input,
                    start,
                    format!("the number `{text}` has more than {max} digits or a power of ten beyond ±{max}"),
                    None,
                )
            })?;
            tokens.push(Token { tok: Tok::Num(value), at: start });
        } else if is_name_char(c) {
            while k < chars.len() && is_name_char(chars[k]) {
                k += 1;
            }
            tokens.push(Token { tok: Tok::Name(chars[start..k].iter().collect()), at: start });
        } else if c == '*' && chars.get(k + 1) == Some(&'*') {
            tokens.push(Token { tok: Tok::Op('^'), at: start });
            k += 2;
        } else if "+-*/^()'√".contains(c) {
            tokens.push(Token { tok: Tok::Op(c), at: start });
            k += 1;
        } else if c == '−' {
            tokens.push(Token { tok: Tok::Op('-'), at: start });
            k += 1;
        } else if c == '·' || c == '×' {
            tokens.push(Token { tok: Tok::Op('*'), at: start });
            k += 1;
        } else {
            return Err(error(input, start, format!("unexpected character `{c}`"), None));
        }
    }
    tokens.push(Token { tok: Tok::End, at: chars.len() });
    Ok(tokens)
}

/// The end of a number literal `digits [. digits] [e [+-] digits]` starting at `k`.
fn scan_number(chars: &[char], mut k: usize) -> usize {
    let digits = |k: &mut usize| {
        while *k < chars.len() && chars[*k].is_ascii_digit() {
            *k += 1;
        }
    };
    digits(&mut k);
    if chars.get(k) == Some(&'.') {
        k += 1;
        digits(&mut k);
    }
    if matches!(chars.get(k), Some('e' | 'E')) {
        let mut e = k + 1;
        if matches!(chars.get(e), Some('+' | '-')) {
            e += 1;
        }
        if chars.get(e).is_some_and(char::is_ascii_digit) {
            k = e;
            digits(&mut k);
        }
    }
    k
}

struct Parser<'a> {
    input: &'a str,
    tokens: Vec<Token>,
    pos: usize,
    ctx: &'a ParseContext,
    depth: usize,
}

impl Parser<'_> {
    fn peek(&self) -> &Token {
        &self.tokens[self.pos.min(self.tokens.len() - 1)]
    }

    fn advance(&mut self) -> Token {
        let t = self.peek().clone();
        self.pos += 1;
        t
    }

    fn error_here(&self, message: &str, hint: Option<String>) -> ParseError {
        error(self.input, self.peek().at, message, hint)
    }

    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.error_here(&format!("nested more than {MAX_DEPTH} levels deep"), None));
        }
        Ok(())
    }

    fn sum(&mut self) -> Result<Expr, ParseError> {
        self.enter()?;
        let mut acc = self.product()?;
        while let Tok::Op(op @ ('+' | '-')) = self.peek().tok {
            self.advance();
            let at = self.peek().at;
            let rhs = self.product()?;
            acc = self.defined(if op == '+' { acc + rhs } else { acc - rhs }, at, Undefined::Overflow)?;
        }
        self.depth -= 1;
        Ok(acc)
    }

    fn starts_atom(&self) -> bool {
        matches!(self.peek().tok, Tok::Num(_) | Tok::Name(_) | Tok::Op('(' | '√'))
    }

    fn product(&mut self) -> Result<Expr, ParseError> {
        let mut acc = self.unary()?;
        loop {
            match self.peek().tok {
                Tok::Op('*') => {
                    self.advance();
                    acc = self.times(acc)?;
                }
                Tok::Op('/') => {
                    self.advance();
                    let at = self.peek().at;
                    let divisor = self.unary()?;
                    if divisor.is_zero() {
                        return Err(error(self.input, at, "division by zero", None));
                    }
                    acc = self.defined(acc / divisor, at, Undefined::Overflow)?;
                }
                _ if self.starts_atom() => acc = self.times(acc)?,
                _ => return Ok(acc),
            }
        }
    }

    /// `acc` times the next factor.
    fn times(&mut self, acc: Expr) -> Result<Expr, ParseError> {
        let at = self.peek().at;
        let factor = self.unary()?;
        self.defined(acc * factor, at, Undefined::Overflow)
    }

    /// `value`, or the error at `at` that says why it is undefined (or too large to expand).
    fn defined(&self, value: Expr, at: usize, why: Undefined) -> Result<Expr, ParseError> {
        if budget::exhausted() {
            let stop = budget::Stop::Work(Limits::PARSE.work);
            return Err(too_large(self.input, at, stop));
        }
        if !value.is_undefined() {
            return Ok(value);
        }
        let (message, hint) = match why {
            Undefined::Overflow => ("this value is too large to work out exactly", "use smaller numbers"),
            Undefined::Root => ("the square root of a negative number is undefined", "check the sign under sqrt(…)"),
            Undefined::Tangent => ("tan is undefined here: its cosine is zero", "tan(x) = sin(x)/cos(x)"),
        };
        Err(error(self.input, at, message, Some(hint.into())))
    }

    fn unary(&mut self) -> Result<Expr, ParseError> {
        match self.peek().tok {
            Tok::Op('-') => {
                self.advance();
                self.enter()?;
                let at = self.peek().at;
                let operand = self.unary()?;
                self.depth -= 1;
                self.defined(-operand, at, Undefined::Overflow)
            }
            Tok::Op('+') => {
                self.advance();
                self.enter()?;
                let operand = self.unary()?;
                self.depth -= 1;
                Ok(operand)
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Expr, ParseError> {
        let base = self.atom()?;
        if self.peek().tok != Tok::Op('^') {
            return Ok(base);
        }
        self.advance();
        let at = self.peek().at;
        self.enter()?;
        let exponent = self.unary()?;
        self.depth -= 1;
        let fault = |message: String| error(self.input, at, message, Some("write roots with sqrt(…)".into()));
        let Some(n) = exponent.as_num() else {
            return Err(fault(format!("the exponent `{exponent}` must be a number")));
        };
        let small = n.small().and_then(|(num, den)| Some((i64::try_from(num).ok()?, den)));
        let Some((k, den)) = small.filter(|(k, _)| k.unsigned_abs() <= MAX_EXPONENT.unsigned_abs()) else {
            return Err(fault(format!("the exponent {n} is too large (at most {MAX_EXPONENT})")));
        };
        let base = match den {
            1 => base,
            2 => self.defined(base.sqrt(), at, Undefined::Root)?,
            _ => return Err(fault(format!("the exponent {n} must be a whole number or a half"))),
        };
        let value = power_of(&base, k).map_err(fault)?;
        self.defined(value, at, Undefined::Overflow)
    }

    fn atom(&mut self) -> Result<Expr, ParseError> {
        let token = self.advance();
        match token.tok {
            Tok::Num(r) => Ok(Expr::num(r)),
            Tok::Op('(') => {
                let inner = self.sum()?;
                self.expect_close(token.at)?;
                Ok(inner)
            }
            Tok::Op('√') => {
                self.enter()?;
                let at = self.peek().at;
                let operand = self.atom()?;
                self.depth -= 1;
                self.defined(operand.sqrt(), at, Undefined::Root)
            }
            Tok::Name(name) => {
                if let Some(func) = function(&name) {
                    return self.call(&name, func, token.at);
                }
                let value =
                    resolve(&name, self.ctx).map_err(|(message, hint)| error(self.input, token.at, message, hint))?;
                let value = self.primes(value, &name, token.at)?;
                self.defined(value, token.at, Undefined::Overflow)
            }
            Tok::End => {
                self.pos -= 1;
                Err(self.error_here("expected a value, found the end of the expression", None))
            }
            Tok::Op(c) => {
                self.pos -= 1;
                Err(self.error_here(&format!("expected a value, found `{c}`"), None))
            }
        }
    }

    /// `q1'` = q̇₁, `q1''` = q̈₁: each prime after a joint variable one time derivative.
    fn primes(&mut self, mut value: Expr, name: &str, at: usize) -> Result<Expr, ParseError> {
        while self.peek().tok == Tok::Op('\'') {
            let prime = self.advance().at;
            value = match value.node() {
                super::Node::Sym(Symbol::Q(i)) => Expr::sym(Symbol::Qd(*i)),
                super::Node::Sym(Symbol::Qd(i)) => Expr::sym(Symbol::Qdd(*i)),
                _ => {
                    let hint = Some(format!(
                        "a prime is a time derivative of a joint variable: q1' = qd1, q1'' = qdd1 (`{name}` is none, or is differentiated too often)"
                    ));
                    return Err(error(
                        self.input,
                        prime.max(at),
                        "a prime follows a joint variable or its rate only",
                        hint,
                    ));
                }
            };
        }
        Ok(value)
    }

    fn call(&mut self, name: &str, func: fn(&Expr) -> Expr, at: usize) -> Result<Expr, ParseError> {
        if self.peek().tok != Tok::Op('(') {
            let hint = Some(format!("write {name}(…) with parentheses"));
            return Err(self.error_here(&format!("`{name}` needs its argument in parentheses"), hint));
        }
        let open = self.advance().at;
        let arg = self.sum()?;
        self.expect_close(open)?;
        let why = match name {
            "sqrt" => Undefined::Root,
            "tan" => Undefined::Tangent,
            _ => Undefined::Overflow,
        };
        self.defined(func(&arg), at, why)
    }

    fn expect_close(&mut self, open: usize) -> Result<(), ParseError> {
        if self.peek().tok == Tok::Op(')') {
            self.advance();
            return Ok(());
        }
        let hint = Some(format!("the `(` at character {} is never closed", open + 1));
        Err(self.error_here("expected `)`", hint))
    }
}

/// Why an operation's value may be undefined.
#[derive(Clone, Copy)]
enum Undefined {
    /// A result too large to work out (an exponent beyond i64, a power beyond 2²² bits).
    Overflow,
    /// √ of a negative number.
    Root,
    /// tan where cos is zero.
    Tangent,
}

fn power_of(base: &Expr, n: i64) -> Result<Expr, String> {
    if base.is_zero() && n < 0 {
        return Err("zero to a negative power".into());
    }
    Ok(base.powi(n))
}

fn function(name: &str) -> Option<fn(&Expr) -> Expr> {
    Some(match name {
        "sin" => Expr::sin,
        "cos" => Expr::cos,
        "sqrt" => Expr::sqrt,
        "tan" => |x: &Expr| x.sin() / x.cos(),
        _ => return None,
    })
}

/// What a joint-variable spelling stands for, and which joints it may name.
#[derive(Clone, Copy)]
enum Role {
    Q,
    Qd,
    Qdd,
}

/// Prefixes of joint-variable names: (prefix, role, only for this kind of joint).
const JOINT_PREFIXES: &[(&str, Role, Option<JointKind>)] = &[
    ("qddot", Role::Qdd, None),
    ("qdotdot", Role::Qdd, None),
    ("qdot", Role::Qd, None),
    ("qdd", Role::Qdd, None),
    ("qd", Role::Qd, None),
    ("q", Role::Q, None),
    ("ddq", Role::Qdd, None),
    ("dq", Role::Qd, None),
    ("thetaddot", Role::Qdd, Some(JointKind::Revolute)),
    ("thetadotdot", Role::Qdd, Some(JointKind::Revolute)),
    ("thetadot", Role::Qd, Some(JointKind::Revolute)),
    ("thetadd", Role::Qdd, Some(JointKind::Revolute)),
    ("thetad", Role::Qd, Some(JointKind::Revolute)),
    ("theta", Role::Q, Some(JointKind::Revolute)),
    ("thdd", Role::Qdd, Some(JointKind::Revolute)),
    ("thd", Role::Qd, Some(JointKind::Revolute)),
    ("th", Role::Q, Some(JointKind::Revolute)),
    ("θ\u{308}", Role::Qdd, Some(JointKind::Revolute)),
    ("θ\u{307}", Role::Qd, Some(JointKind::Revolute)),
    ("θ", Role::Q, Some(JointKind::Revolute)),
    ("d\u{308}", Role::Qdd, Some(JointKind::Prismatic)),
    ("d\u{307}", Role::Qd, Some(JointKind::Prismatic)),
    // ḋ as one character: the NFC form of the line above, what editors and browsers keep.
    ("\u{1e0b}", Role::Qd, Some(JointKind::Prismatic)),
    ("d", Role::Q, Some(JointKind::Prismatic)),
];

type NameError = (String, Option<String>);

fn resolve(name: &str, ctx: &ParseContext) -> Result<Expr, NameError> {
    if ctx.parameters.iter().any(|p| p == name) {
        return Ok(Expr::param(name));
    }
    if name == "pi" || name == "π" {
        return Ok(Expr::pi());
    }
    if let Some(found) = joint_variable(name, ctx) {
        return found;
    }
    if let Some(abbreviation) = craig_abbreviation(name, ctx) {
        return Ok(abbreviation);
    }
    // `theta_1`, `q_1`, `qd_1`, `c_12`: the underscore of a subscript.
    if name.contains('_') {
        let joined: String = name.chars().filter(|c| *c != '_').collect();
        if let Ok(e) = resolve(&joined, ctx) {
            return Ok(e);
        }
    }
    Err(unknown_name(name, ctx))
}

/// `q2`, `θ̇1`, `d3` …: `None` when `name` is not shaped like a joint variable at all.
fn joint_variable(name: &str, ctx: &ParseContext) -> Option<Result<Expr, NameError>> {
    let n = ctx.joints.len();
    JOINT_PREFIXES.iter().find_map(|&(prefix, role, kind)| {
        let digits = name.strip_prefix(prefix)?;
        let index: usize = digits.parse().ok().filter(|_| !digits.starts_with('0') && !digits.starts_with('+'))?;
        if n == 0 {
            return Some(Err((format!("`{name}` is a joint variable, and none may appear here"), None)));
        }
        if index > n {
            return Some(Err((format!("`{name}` names joint {index}, but the robot has {n} joints"), None)));
        }
        let actual = ctx.joints[index - 1];
        if let Some(kind) = kind.filter(|k| *k != actual) {
            let hint = format!("joint {index} is {actual}: its variable is q{index}");
            return Some(Err((format!("`{name}` is a {kind} spelling"), Some(hint))));
        }
        let symbol = match role {
            Role::Q => Symbol::Q(index),
            Role::Qd => Symbol::Qd(index),
            Role::Qdd => Symbol::Qdd(index),
        };
        Some(Ok(Expr::sym(symbol)))
    })
}

/// Craig's `c1`, `s23`, `c123`: cos or sin of the sum of the named joint angles.
fn craig_abbreviation(name: &str, ctx: &ParseContext) -> Option<Expr> {
    // Paul's `C1 S12` as well (reached only when no parameter has that name).
    let (func, digits): (fn(&Expr) -> Expr, &str) = match name.split_at_checked(1)? {
        ("c" | "C", rest) => (Expr::cos, rest),
        ("s" | "S", rest) => (Expr::sin, rest),
        _ => return None,
    };
    if digits.is_empty() || ctx.joints.len() > 9 {
        return None;
    }
    let mut angle = Expr::zero();
    for d in digits.chars() {
        let index = d.to_digit(10)? as usize;
        if index == 0 || index > ctx.joints.len() {
            return None;
        }
        angle += Expr::sym(Symbol::Q(index));
    }
    Some(func(&angle))
}

fn unknown_name(name: &str, ctx: &ParseContext) -> NameError {
    let mut known: Vec<String> = ctx.parameters.clone();
    known.push("pi".into());
    for i in 1..=ctx.joints.len() {
        known.extend([format!("q{i}"), format!("qd{i}"), format!("qdd{i}"), format!("c{i}"), format!("s{i}")]);
    }
    known.extend(["sin", "cos", "tan", "sqrt"].map(String::from));
    let near = suggest::nearest(name, known.iter().map(String::as_str));
    let mut hint = format!("known names: {}", known.join(", "));
    if let Some(near) = near {
        hint = format!("did you mean `{near}`? ({hint})");
    }
    (format!("unknown name `{name}`"), Some(hint))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx() -> ParseContext {
        ParseContext {
            parameters: vec!["l1".into(), "l2".into(), "m2".into(), "g".into()],
            joints: vec![JointKind::Revolute, JointKind::Revolute, JointKind::Prismatic],
        }
    }

    fn value(input: &str) -> f64 {
        let env = |s: &Symbol| match s {
            Symbol::Param(p) => Some(match &**p {
                "l1" => 2.0,
                "l2" => 3.0,
                "m2" => 5.0,
                _ => 7.0,
            }),
            Symbol::Q(i) => Some(0.1 * *i as f64),
            Symbol::Qd(i) => Some(10.0 + *i as f64),
            Symbol::Qdd(i) => Some(20.0 + *i as f64),
        };
        parse(input, &ctx()).unwrap_or_else(|e| panic!("{e}")).eval(&env).unwrap()
    }

    fn fails(input: &str, at: usize, message: &str) {
        let e = parse(input, &ctx()).expect_err(input);
        assert_eq!(e.at, at, "{e}");
        assert!(e.message.contains(message), "{e}");
    }

    #[test]
    fn reads_what_students_type() {
        let close = |a: f64, b: f64| assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        close(value("2 m2 l1 l2 c2"), 2.0 * 5.0 * 2.0 * 3.0 * 0.2f64.cos());
        close(value("s12"), 0.3f64.sin());
        close(value("theta1 + th2 + θ1 + d3"), 0.1 + 0.2 + 0.1 + 0.3);
        close(value("θ̇₁ thd2 dq1 ddq2 θ̈1"), 11.0 * 12.0 * 11.0 * 22.0 * 21.0);
        close(value("l1**2 - l2^-1 + 1/3"), 4.0 - 1.0 / 3.0 + 1.0 / 3.0);
        close(value("-l1^2"), -4.0);
        close(value("1/2 m2 l1^2"), 0.5 * 5.0 * 4.0);
        close(value("c2 (2 qdd1 + qdd2)"), 0.2f64.cos() * (42.0 + 22.0));
        close(value("tan(pi/4)"), 1.0);
        close(value("l1^(1/2)"), 2f64.sqrt());
        close(value("1.5e-1 − 0.4318"), 0.15 - 0.4318);
    }

    #[test]
    fn a_parameter_of_the_same_name_wins() {
        let ctx = ParseContext { parameters: vec!["c1".into()], joints: vec![JointKind::Revolute] };
        assert_eq!(parse("c1", &ctx).unwrap(), Expr::param("c1"));
    }

    #[test]
    fn errors_point_at_the_fault() {
        fails("l1 + * 2", 5, "expected a value");
        fails("(l1 + l2", 8, "expected `)`");
        fails("l1 )", 3, "unmatched");
        fails("mas + 1", 0, "unknown name `mas`");
        fails("theta3", 0, "revolute spelling");
        fails("q4", 0, "the robot has 3 joints");
        fails("l1 $ 2", 3, "unexpected character");
        fails("l1 / 0", 5, "division by zero");
        fails("l1^1000", 3, "too large");
        fails("l1^l2", 3, "must be a number");
        fails("sin q1", 4, "parentheses");
        fails("", 0, "end of the expression");
        let e = parse("m3", &ctx()).unwrap_err();
        assert!(e.hint.unwrap().contains("did you mean `m2`"));
    }

    #[test]
    fn deep_nesting_is_refused_not_overflowed() {
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        assert!(parse(&deep, &ctx()).unwrap_err().message.contains("nested"));
        let minus = "-".repeat(10_000) + "1";
        assert!(parse(&minus, &ctx()).is_err());
    }

    #[test]
    fn robot_files_allow_no_joint_variables() {
        let ctx = ParseContext { parameters: vec!["l1".into()], joints: vec![] };
        let e = parse("l1 q1", &ctx).unwrap_err();
        assert!(e.message.contains("joint variable"), "{e}");
    }
}
