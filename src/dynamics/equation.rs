//! The equations a trace step comes from: their numbers in the notes (or names in
//! Craig) and their formulas, written once in LaTeX and rendered to Unicode.
//!
//! Formulas use `i`, `i-1`, `i+1`, `ci`, `n`, `n+1` as indices; [`Equation::formula_latex`]
//! and [`Equation::formula_unicode`] put in the link number.

/// Where a step's formula comes from.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Equation {
    /// The initialization of §4.4: ω_0, ω̇_0, v̇_0 (with gravity) and the tip load.
    Init(Init),
    /// An equation of the notes, by its number (11–23).
    Notes(u8),
    /// A step of Craig's iterative Newton–Euler algorithm (modified DH).
    Craig(Craig),
}

/// The initial values.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Init {
    Omega,
    OmegaDot,
    VDot,
    /// Notes: ^n f_n (the notes write f_{n+1}); Craig: ^{n+1}f_{n+1}.
    TipForce,
    TipMoment,
}

/// Craig's steps, named as in his summary of the algorithm (§6.5).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Craig {
    OmegaRevolute,
    OmegaPrismatic,
    OmegaDotRevolute,
    OmegaDotPrismatic,
    VDotRevolute,
    VDotPrismatic,
    VcDot,
    Force,
    Moment,
    ForceBalance,
    MomentBalance,
    TauRevolute,
    TauPrismatic,
}

const V13: &str = r"{}^{i}\dot{v}_{i} = {}^{i}R_{i-1}\,{}^{i-1}\dot{v}_{i-1} + {}^{i}\dot{\omega}_{i} \times {}^{i}R_{i-1}\,{}^{i-1}P_{i} + {}^{i}\omega_{i} \times \left({}^{i}\omega_{i} \times {}^{i}R_{i-1}\,{}^{i-1}P_{i}\right)";
const V_CRAIG: &str = r"{}^{i}\dot{v}_{i} = {}^{i}R_{i-1}\left({}^{i-1}\dot{\omega}_{i-1} \times {}^{i-1}P_{i} + {}^{i-1}\omega_{i-1} \times \left({}^{i-1}\omega_{i-1} \times {}^{i-1}P_{i}\right) + {}^{i-1}\dot{v}_{i-1}\right)";

impl Equation {
    /// A short citation: `(11)` for the notes, `Craig: outward ω̇ (revolute)` for Craig.
    pub fn label(self) -> String {
        match self {
            Equation::Init(_) => "§4.4".into(),
            Equation::Notes(k) => format!("({k})"),
            Equation::Craig(c) => format!("Craig: {}", c.name()),
        }
    }

    /// The formula in LaTeX (math mode, no delimiters) for iteration `i` of an `n`-link arm.
    pub fn formula_latex(self, i: usize, n: usize) -> String {
        fill_indices(&self.template(), i, n)
    }

    /// The formula in Unicode, as on the board: `²ω₂ = ²R₁ (¹ω₁ + θ̇₂ ¹Ẑ₁)`.
    pub fn formula_unicode(self, i: usize, n: usize) -> String {
        latex_to_unicode(&self.formula_latex(i, n))
    }

    fn template(self) -> String {
        let s = match self {
            Equation::Init(Init::Omega) => r"{}^{0}\omega_{0} = 0",
            Equation::Init(Init::OmegaDot) => r"{}^{0}\dot{\omega}_{0} = 0",
            Equation::Init(Init::VDot) => r"{}^{0}\dot{v}_{0} = -{}^{0}g",
            Equation::Init(Init::TipForce) => r"{}^{n}f_{n} = f_{tip}",
            Equation::Init(Init::TipMoment) => r"{}^{n}n_{n} = n_{tip} + {}^{n}P_{tip} \times f_{tip}",
            Equation::Notes(11) => {
                r"{}^{i}\omega_{i} = {}^{i}R_{i-1}\left({}^{i-1}\omega_{i-1} + \dot{\theta}_{i}\,{}^{i-1}\hat{Z}_{i-1}\right)"
            }
            Equation::Notes(12) => {
                r"{}^{i}\dot{\omega}_{i} = {}^{i}R_{i-1}\left({}^{i-1}\dot{\omega}_{i-1} + \ddot{\theta}_{i}\,{}^{i-1}\hat{Z}_{i-1} + {}^{i-1}\omega_{i-1} \times \dot{\theta}_{i}\,{}^{i-1}\hat{Z}_{i-1}\right)"
            }
            Equation::Notes(13) => V13,
            Equation::Notes(14) | Equation::Craig(Craig::OmegaPrismatic) => {
                r"{}^{i}\omega_{i} = {}^{i}R_{i-1}\,{}^{i-1}\omega_{i-1}"
            }
            Equation::Notes(15) | Equation::Craig(Craig::OmegaDotPrismatic) => {
                r"{}^{i}\dot{\omega}_{i} = {}^{i}R_{i-1}\,{}^{i-1}\dot{\omega}_{i-1}"
            }
            Equation::Notes(16) => {
                return format!(
                    r"{V13} + 2\,{{}}^{{i}}\omega_{{i}} \times {{}}^{{i}}R_{{i-1}}\,\dot{{d}}_{{i}}\,{{}}^{{i-1}}\hat{{Z}}_{{i-1}} + {{}}^{{i}}R_{{i-1}}\,\ddot{{d}}_{{i}}\,{{}}^{{i-1}}\hat{{Z}}_{{i-1}}"
                );
            }
            Equation::Notes(17) => {
                r"{}^{i}\dot{v}_{ci} = {}^{i}\dot{v}_{i} + {}^{i}\dot{\omega}_{i} \times {}^{i}P_{ci} + {}^{i}\omega_{i} \times \left({}^{i}\omega_{i} \times {}^{i}P_{ci}\right)"
            }
            Equation::Notes(18) | Equation::Craig(Craig::Force) => r"{}^{i}F_{i} = m_{i}\,{}^{i}\dot{v}_{ci}",
            Equation::Notes(19) | Equation::Craig(Craig::Moment) => {
                r"{}^{i}N_{i} = {}^{ci}I_{i}\,{}^{i}\dot{\omega}_{i} + {}^{i}\omega_{i} \times {}^{ci}I_{i}\,{}^{i}\omega_{i}"
            }
            Equation::Notes(20) => r"{}^{i-1}f_{i-1} = {}^{i-1}R_{i}\left({}^{i}F_{i} + {}^{i}f_{i}\right)",
            Equation::Notes(21) => {
                r"{}^{i-1}n_{i-1} = {}^{i-1}R_{i}\left[{}^{i}N_{i} + {}^{i}n_{i} + \left({}^{i}P_{ci} - {}^{i}P_{i-1}\right) \times {}^{i}R_{i-1}\,{}^{i-1}f_{i-1} - {}^{i}P_{ci} \times {}^{i}f_{i}\right]"
            }
            Equation::Notes(22) => r"\tau_{i} = {}^{i-1}n_{i-1}^{T}\,{}^{i-1}\hat{Z}_{i-1}",
            Equation::Notes(23) => r"\tau_{i} = {}^{i-1}f_{i-1}^{T}\,{}^{i-1}\hat{Z}_{i-1}",
            Equation::Notes(_) => r"\text{(no such equation)}",
            Equation::Craig(Craig::OmegaRevolute) => {
                r"{}^{i}\omega_{i} = {}^{i}R_{i-1}\,{}^{i-1}\omega_{i-1} + \dot{\theta}_{i}\,{}^{i}\hat{Z}_{i}"
            }
            Equation::Craig(Craig::OmegaDotRevolute) => {
                r"{}^{i}\dot{\omega}_{i} = {}^{i}R_{i-1}\,{}^{i-1}\dot{\omega}_{i-1} + {}^{i}R_{i-1}\,{}^{i-1}\omega_{i-1} \times \dot{\theta}_{i}\,{}^{i}\hat{Z}_{i} + \ddot{\theta}_{i}\,{}^{i}\hat{Z}_{i}"
            }
            Equation::Craig(Craig::VDotRevolute) => V_CRAIG,
            Equation::Craig(Craig::VDotPrismatic) => {
                return format!(
                    r"{V_CRAIG} + 2\,{{}}^{{i}}\omega_{{i}} \times \dot{{d}}_{{i}}\,{{}}^{{i}}\hat{{Z}}_{{i}} + \ddot{{d}}_{{i}}\,{{}}^{{i}}\hat{{Z}}_{{i}}"
                );
            }
            Equation::Craig(Craig::VcDot) => {
                r"{}^{i}\dot{v}_{ci} = {}^{i}\dot{\omega}_{i} \times {}^{i}P_{ci} + {}^{i}\omega_{i} \times \left({}^{i}\omega_{i} \times {}^{i}P_{ci}\right) + {}^{i}\dot{v}_{i}"
            }
            Equation::Craig(Craig::ForceBalance) => r"{}^{i}f_{i} = {}^{i}R_{i+1}\,{}^{i+1}f_{i+1} + {}^{i}F_{i}",
            Equation::Craig(Craig::MomentBalance) => {
                r"{}^{i}n_{i} = {}^{i}N_{i} + {}^{i}R_{i+1}\,{}^{i+1}n_{i+1} + {}^{i}P_{ci} \times {}^{i}F_{i} + {}^{i}P_{i+1} \times {}^{i}R_{i+1}\,{}^{i+1}f_{i+1}"
            }
            Equation::Craig(Craig::TauRevolute) => r"\tau_{i} = {}^{i}n_{i}^{T}\,{}^{i}\hat{Z}_{i}",
            Equation::Craig(Craig::TauPrismatic) => r"\tau_{i} = {}^{i}f_{i}^{T}\,{}^{i}\hat{Z}_{i}",
        };
        s.to_string()
    }
}

impl Craig {
    pub fn name(self) -> &'static str {
        match self {
            Craig::OmegaRevolute => "outward ω (revolute)",
            Craig::OmegaPrismatic => "outward ω (prismatic)",
            Craig::OmegaDotRevolute => "outward ω̇ (revolute)",
            Craig::OmegaDotPrismatic => "outward ω̇ (prismatic)",
            Craig::VDotRevolute => "outward v̇ (revolute)",
            Craig::VDotPrismatic => "outward v̇ (prismatic)",
            Craig::VcDot => "outward v̇c",
            Craig::Force => "outward F = m v̇c",
            Craig::Moment => "outward N (Euler)",
            Craig::ForceBalance => "inward f",
            Craig::MomentBalance => "inward n",
            Craig::TauRevolute => "τ = nᵀẐ",
            Craig::TauPrismatic => "τ = fᵀẐ",
        }
    }
}

/// Replaces the index groups `{i}`, `{i-1}`, `{i+1}`, `{ci}`, `{n}`, `{n+1}` of a template
/// (those right after `^` or `_`) by numbers.
fn fill_indices(template: &str, i: usize, n: usize) -> String {
    let groups = [
        ("i-1", i.saturating_sub(1).to_string()),
        ("i+1", (i + 1).to_string()),
        ("i", i.to_string()),
        ("ci", format!("c{i}")),
        ("n+1", (n + 1).to_string()),
        ("n", n.to_string()),
    ];
    let mut out = template.to_string();
    for mark in ['^', '_'] {
        for (from, to) in &groups {
            out = out.replace(&format!("{mark}{{{from}}}"), &format!("{mark}{{{to}}}"));
        }
    }
    out
}

fn superscript(c: char) -> String {
    let s = match c {
        '0'..='9' => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][c as usize - '0' as usize],
        '+' => '⁺',
        '-' => '⁻',
        'i' => 'ⁱ',
        'n' => 'ⁿ',
        'c' => 'ᶜ',
        'T' => 'ᵀ',
        _ => return format!("^{c}"),
    };
    s.to_string()
}

fn subscript(c: char) -> String {
    let s = match c {
        '0'..='9' => ['₀', '₁', '₂', '₃', '₄', '₅', '₆', '₇', '₈', '₉'][c as usize - '0' as usize],
        '+' => '₊',
        '-' => '₋',
        'i' => 'ᵢ',
        'n' => 'ₙ',
        't' => 'ₜ',
        'p' => 'ₚ',
        _ => return c.to_string(),
    };
    s.to_string()
}

/// Renders the small LaTeX vocabulary of the templates as Unicode.
pub fn latex_to_unicode(latex: &str) -> String {
    let chars: Vec<char> = latex.chars().collect();
    let mut out = String::new();
    let mut k = 0;
    while k < chars.len() {
        match chars[k] {
            '\\' => {
                let start = k + 1;
                k = start;
                while k < chars.len() && chars[k].is_ascii_alphabetic() {
                    k += 1;
                }
                if k == start && k < chars.len() {
                    k += 1; // a one-character command such as `\,`
                }
                let name: String = chars[start..k].iter().collect();
                let accent = match name.as_str() {
                    "dot" => Some('\u{307}'),
                    "ddot" => Some('\u{308}'),
                    "hat" => Some('\u{302}'),
                    _ => None,
                };
                if let Some(mark) = accent {
                    let (inner, next) = group(&chars, k);
                    let inner = latex_to_unicode(&inner);
                    if inner == "Z" && mark == '\u{302}' {
                        out.push('Ẑ');
                    } else {
                        out.push_str(&inner);
                        out.push(mark);
                    }
                    k = next;
                    continue;
                }
                out.push_str(match name.as_str() {
                    "omega" => "ω",
                    "theta" => "θ",
                    "tau" => "τ",
                    "times" => "×",
                    "cdot" => "·",
                    "," | ";" => " ",
                    "text" | "mathrm" | "left" | "right" => "",
                    _ => "?",
                });
            }
            mark @ ('^' | '_') => {
                let (inner, next) = group(&chars, k + 1);
                let script = if mark == '^' { superscript } else { subscript };
                out.extend(inner.chars().map(script));
                k = next;
            }
            '{' | '}' => k += 1,
            c => {
                out.push(c);
                k += 1;
            }
        }
    }
    out
}

/// The content of the `{…}` group (or the single character) at `k`, and the index after it.
fn group(chars: &[char], k: usize) -> (String, usize) {
    if chars.get(k) != Some(&'{') {
        return (chars.get(k).map(|c| c.to_string()).unwrap_or_default(), k + 1);
    }
    let mut depth = 0;
    for (j, &c) in chars.iter().enumerate().skip(k) {
        match c {
            '{' => depth += 1,
            '}' => {
                depth -= 1;
                if depth == 0 {
                    return (chars[k + 1..j].iter().collect(), j + 1);
                }
            }
            _ => {}
        }
    }
    (chars[k + 1..].iter().collect(), chars.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formulas_read_like_the_board() {
        assert_eq!(Equation::Notes(11).formula_unicode(2, 2), "²ω₂ = ²R₁(¹ω₁ + θ̇₂ ¹Ẑ₁)");
        assert_eq!(Equation::Notes(22).formula_unicode(1, 2), "τ₁ = ⁰n₀ᵀ ⁰Ẑ₀");
        assert_eq!(Equation::Notes(18).formula_unicode(3, 3), "³F₃ = m₃ ³v̇c₃");
        assert_eq!(Equation::Init(Init::TipForce).formula_unicode(0, 6), "⁶f₆ = fₜᵢₚ");
        assert_eq!(
            Equation::Notes(20).formula_latex(2, 2),
            r"{}^{1}f_{1} = {}^{1}R_{2}\left({}^{2}F_{2} + {}^{2}f_{2}\right)"
        );
    }
}
