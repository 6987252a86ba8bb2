//! Unicode super- and subscripts: the one table, both ways (`2` ↔ `²` ↔ `₂`), for the
//! printers (`l₂²`, `²ω₂`) and for the readers of what students type.

/// The superscripts: (plain, raised).
const SUPERSCRIPTS: [(char, char); 17] = [
    ('0', '⁰'),
    ('1', '¹'),
    ('2', '²'),
    ('3', '³'),
    ('4', '⁴'),
    ('5', '⁵'),
    ('6', '⁶'),
    ('7', '⁷'),
    ('8', '⁸'),
    ('9', '⁹'),
    ('+', '⁺'),
    ('-', '⁻'),
    ('i', 'ⁱ'),
    ('n', 'ⁿ'),
    ('c', 'ᶜ'),
    ('T', 'ᵀ'),
    ('=', '⁼'),
];

/// The subscripts: (plain, lowered).
const SUBSCRIPTS: [(char, char); 17] = [
    ('0', '₀'),
    ('1', '₁'),
    ('2', '₂'),
    ('3', '₃'),
    ('4', '₄'),
    ('5', '₅'),
    ('6', '₆'),
    ('7', '₇'),
    ('8', '₈'),
    ('9', '₉'),
    ('+', '₊'),
    ('-', '₋'),
    ('i', 'ᵢ'),
    ('n', 'ₙ'),
    ('t', 'ₜ'),
    ('p', 'ₚ'),
    ('=', '₌'),
];

/// `c` raised (`2` → `²`), if Unicode has it.
pub fn superscript(c: char) -> Option<char> {
    SUPERSCRIPTS.iter().find(|(plain, _)| *plain == c).map(|&(_, up)| up)
}

/// `c` lowered (`2` → `₂`), if Unicode has it.
pub fn subscript(c: char) -> Option<char> {
    SUBSCRIPTS.iter().find(|(plain, _)| *plain == c).map(|&(_, down)| down)
}

/// A raised character read back (`²` → `2`).
pub fn from_superscript(c: char) -> Option<char> {
    SUPERSCRIPTS.iter().find(|(_, up)| *up == c).map(|&(plain, _)| plain)
}

/// A lowered character read back (`₂` → `2`).
pub fn from_subscript(c: char) -> Option<char> {
    SUBSCRIPTS.iter().find(|(_, down)| *down == c).map(|&(plain, _)| plain)
}

/// Every character of `s` raised where Unicode has it (`-12` → `⁻¹²`).
pub fn raised(s: &str) -> String {
    s.chars().map(|c| superscript(c).unwrap_or(c)).collect()
}

/// Every character of `s` lowered where Unicode has it (`12` → `₁₂`).
pub fn lowered(s: &str) -> String {
    s.chars().map(|c| subscript(c).unwrap_or(c)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_ways_for_every_digit() {
        for (k, c) in ('0'..='9').enumerate() {
            let up = superscript(c).expect("a raised digit");
            let down = subscript(c).expect("a lowered digit");
            assert_eq!(down as u32, 0x2080 + k as u32, "U+2080…U+2089 are ₀…₉");
            assert_eq!((from_superscript(up), from_subscript(down)), (Some(c), Some(c)));
        }
        assert_eq!(raised("-12"), "⁻¹²");
        assert_eq!(lowered("12"), "₁₂");
        assert_eq!(superscript('x'), None);
    }
}
