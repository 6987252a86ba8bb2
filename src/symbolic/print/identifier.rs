//! Names and comments in generated code: what a robot file says (its file name, its
//! parameters' names) never reaches the code unchecked. An identifier keeps ASCII letters,
//! digits and `_` (anything else becomes `_`), never starts with a digit, is no keyword, no
//! name of the language's prelude (`None`, `NULL`, `len`) or name the generated code uses, and
//! differs from every other one; a comment never ends its
//! line or its block early.

/// The language of generated code.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// Rust: a `pub fn` over `&[f64]`.
    Rust,
    /// C: a function over `const double *` (`math.h`).
    C,
    /// Python: a `def` over sequences (`math`).
    Python,
}

/// Names the generated code itself uses: the joint arrays, the output, the maths library.
const GENERATED: &[&str] = &["q", "qd", "qdd", "out", "math", "sin", "cos", "tan", "sqrt", "pow", "std", "M_PI"];

const RUST: &[&str] = &[
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self",
    "Self", "static", "struct", "super", "trait", "true", "try", "type", "unsafe", "use", "where", "while", "abstract",
    "become", "box", "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "union",
    "f64", "_",
];

const C: &[&str] = &[
    "auto",
    "break",
    "case",
    "char",
    "const",
    "continue",
    "default",
    "do",
    "double",
    "else",
    "enum",
    "extern",
    "float",
    "for",
    "goto",
    "if",
    "inline",
    "int",
    "long",
    "register",
    "restrict",
    "return",
    "short",
    "signed",
    "sizeof",
    "static",
    "struct",
    "switch",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "bool",
    "true",
    "false",
    "NAN",
    "INFINITY",
    "main",
    "_Bool",
    "_Complex",
    "_Imaginary",
    "_Alignas",
    "_Alignof",
    "_Atomic",
    "_Generic",
    "_Noreturn",
    "_Static_assert",
    "_Thread_local",
];

/// Rust's prelude and primitive types: `None`, `Some`, `Ok`, `Err` are patterns, so `let None
/// = …` does not compile, and the others would shadow what a reader expects.
const RUST_PRELUDE: &[&str] = &[
    "None",
    "Some",
    "Ok",
    "Err",
    "Option",
    "Result",
    "Vec",
    "String",
    "Box",
    "Copy",
    "Clone",
    "Send",
    "Sync",
    "Sized",
    "Unpin",
    "Drop",
    "Fn",
    "FnMut",
    "FnOnce",
    "Default",
    "Eq",
    "PartialEq",
    "Ord",
    "PartialOrd",
    "Iterator",
    "IntoIterator",
    "DoubleEndedIterator",
    "ExactSizeIterator",
    "Extend",
    "FromIterator",
    "ToString",
    "ToOwned",
    "From",
    "Into",
    "TryFrom",
    "TryInto",
    "AsRef",
    "AsMut",
    "drop",
    "core",
    "alloc",
    "bool",
    "char",
    "str",
    "i8",
    "i16",
    "i32",
    "i64",
    "i128",
    "isize",
    "u8",
    "u16",
    "u32",
    "u64",
    "u128",
    "usize",
    "f32",
];

/// What `math.h` (and what it includes) defines as macros or functions: a variable of that
/// name is a syntax error (`NAN`, `M_E`, `NULL`) or hides a function.
const C_PRELUDE: &[&str] = &[
    "NULL",
    "EOF",
    "errno",
    "HUGE_VAL",
    "HUGE_VALF",
    "HUGE_VALL",
    "FP_NAN",
    "FP_INFINITE",
    "FP_ZERO",
    "FP_SUBNORMAL",
    "FP_NORMAL",
    "FP_ILOGB0",
    "FP_ILOGBNAN",
    "MATH_ERRNO",
    "MATH_ERREXCEPT",
    "math_errhandling",
    "M_E",
    "M_LOG2E",
    "M_LOG10E",
    "M_LN2",
    "M_LN10",
    "M_PI_2",
    "M_PI_4",
    "M_1_PI",
    "M_2_PI",
    "M_2_SQRTPI",
    "M_SQRT2",
    "M_SQRT1_2",
    "fpclassify",
    "isfinite",
    "isinf",
    "isnan",
    "isnormal",
    "signbit",
    "isgreater",
    "isgreaterequal",
    "isless",
    "islessequal",
    "islessgreater",
    "isunordered",
    "acos",
    "asin",
    "atan",
    "atan2",
    "cosh",
    "sinh",
    "tanh",
    "exp",
    "log",
    "log10",
    "log2",
    "fabs",
    "floor",
    "ceil",
    "fmod",
    "hypot",
    "cbrt",
    "round",
    "trunc",
    "j0",
    "j1",
    "jn",
    "y0",
    "y1",
    "yn",
    "erf",
    "erfc",
    "gamma",
    "lgamma",
    "tgamma",
    "remainder",
    "scalbn",
    "ldexp",
    "frexp",
    "modf",
    "fmin",
    "fmax",
    "fma",
    "nan",
];

/// Python's builtins that a reader would not expect shadowed.
const PYTHON_PRELUDE: &[&str] = &[
    "abs",
    "all",
    "any",
    "bool",
    "complex",
    "dict",
    "divmod",
    "float",
    "int",
    "len",
    "list",
    "max",
    "min",
    "pow",
    "print",
    "range",
    "round",
    "set",
    "str",
    "sum",
    "tuple",
    "object",
    "Ellipsis",
    "NotImplemented",
    "__name__",
    "__file__",
    "__builtins__",
];

const PYTHON: &[&str] = &[
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue", "def", "del",
    "elif", "else", "except", "finally", "for", "from", "global", "if", "import", "in", "is", "lambda", "nonlocal",
    "not", "or", "pass", "raise", "return", "try", "while", "with", "yield", "match", "case", "type", "_",
];

fn reserved(name: &str, language: Language) -> bool {
    let (keywords, prelude) = match language {
        Language::Rust => (RUST, RUST_PRELUDE),
        Language::C => (C, C_PRELUDE),
        Language::Python => (PYTHON, PYTHON_PRELUDE),
    };
    // Temporaries are x0, x1, … and Craig's s1, c12.
    let temporary =
        name.len() > 1 && name.starts_with(['x', 's', 'c']) && name[1..].bytes().all(|b| b.is_ascii_digit());
    GENERATED.contains(&name) || keywords.contains(&name) || prelude.contains(&name) || temporary
}

/// `raw` as an identifier of `language` (see the module docs): `2link_tau` → `robot_2link_tau`,
/// `my arm` → `my_arm`, `fn` → `fn_`.
pub fn identifier(raw: &str, language: Language) -> String {
    let mut name: String = raw.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    // Not a digit first; not `_` first (C reserves `__x` and `_X`, Python hides `_x`).
    if name.is_empty() || name.starts_with(|c: char| c.is_ascii_digit() || c == '_') {
        name.insert_str(0, "robot_");
    }
    while reserved(&name, language) {
        name.push('_');
    }
    name
}

/// The parameters' identifiers, in order: each one by [`identifier`], then made distinct.
pub fn parameter_identifiers(names: &[String], language: Language) -> Vec<String> {
    let mut out: Vec<String> = Vec::with_capacity(names.len());
    for raw in names {
        let mut name = identifier(raw, language);
        while out.contains(&name) {
            name.push('_');
        }
        out.push(name);
    }
    out
}

/// `text` safe inside a line or block comment: control characters (a line break, an escape
/// sequence) written as `\u{…}`, and `*/` broken so it cannot close a C comment.
pub fn comment(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() || c == '\u{2028}' || c == '\u{2029}' {
            out.push_str(&format!("\\u{{{:x}}}", u32::from(c)));
        } else {
            out.push(c);
        }
    }
    out.replace("*/", "* /")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_names_and_keywords_become_identifiers() {
        let rust = |raw| identifier(raw, Language::Rust);
        assert_eq!(rust("2link_tau"), "robot_2link_tau");
        assert_eq!(rust("my arm_tau"), "my_arm_tau");
        assert_eq!(rust("x\nimport os; os.system('x')"), "x_import_os__os_system__x__");
        assert_eq!(rust(""), "robot_");
        assert_eq!(rust("fn"), "fn_");
        assert_eq!(identifier("int", Language::C), "int_");
        assert_eq!(identifier("def", Language::Python), "def_");
        assert_eq!(identifier("q", Language::Python), "q_");
        assert_eq!(identifier("x12", Language::C), "x12_");
        assert_eq!(identifier("θ1", Language::C), "robot__1");
        assert_eq!(identifier("__x", Language::C), "robot___x");
        assert_eq!(identifier("_", Language::Rust), "robot__");
        assert_eq!(rust("None"), "None_");
        assert_eq!(rust("Err"), "Err_");
        assert_eq!(identifier("NULL", Language::C), "NULL_");
        assert_eq!(identifier("M_E", Language::C), "M_E_");
        assert_eq!(identifier("len", Language::Python), "len_");
        let p = parameter_identifiers(&["m-1".into(), "m_1".into(), "math".into()], Language::Python);
        assert_eq!(p, ["m_1", "m_1_", "math_"]);
    }

    #[test]
    fn comments_stay_on_their_line() {
        assert_eq!(comment("a\nb\r*/c\u{1b}"), "a\\u{a}b\\u{d}* /c\\u{1b}");
    }
}
