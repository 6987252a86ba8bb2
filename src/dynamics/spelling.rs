//! One table of spellings: a quantity of the recursion in the frame it is written in ↔ the
//! names people type and read (sheets, `check --quantity`, `verify`'s and `batch --all`'s CSV
//! columns), as the notes name them (SPEC §2).
//!
//! A name is a stem and the frame: `w2` = ²ω₂, `vcd1` = ¹v̇c₁, `F2` = ²F₂, `tau2` = τ₂ (also
//! `tau_2`). The forces and moments at a joint follow the notes too: in standard DH link i's
//! are ⁱ⁻¹fᵢ₋₁, ⁱ⁻¹nᵢ₋₁ (`f1` = ¹f₁ is link 2's), in Craig's modified DH ⁱfᵢ, ⁱnᵢ. A vector's
//! components are `w2_x`, `w2_y`, `w2_z`; the link transform ⁱ⁻¹Tᵢ is `R2_13` (row, column)
//! and `p2_x`. The JSON of `trace` keeps its per-link keys (`w`, `f`, …, SPEC §2).

use super::Convention;

/// The JSON key of each stem people type, the notes' names first.
const STEMS: [(&str, &str); 23] = [
    ("tau", "tau"),
    ("w", "w"),
    ("wd", "wd"),
    ("vd", "vd"),
    ("vcd", "vcd"),
    ("F", "F"),
    ("N", "N"),
    ("f", "f"),
    ("n", "n"),
    ("τ", "tau"),
    ("t", "tau"),
    ("omega", "w"),
    ("ω", "w"),
    ("omega_dot", "wd"),
    ("omegadot", "wd"),
    ("wdot", "wd"),
    ("ω̇", "wd"),
    ("v_dot", "vd"),
    ("vdot", "vd"),
    ("v̇", "vd"),
    ("v_c_dot", "vcd"),
    ("vc_dot", "vcd"),
    ("vcdot", "vcd"),
];

/// The JSON key (`w`, `tau`, …) a typed stem stands for: `omega` → `w`, `τ` → `tau`.
pub fn key_of_stem(stem: &str) -> Option<&'static str> {
    let stem = if stem == "v̇c" { "vcd" } else { stem };
    STEMS.iter().find(|(s, _)| *s == stem).map(|(_, k)| *k)
}

/// Whether link i's value of `key` is written with another index than i: the joint loads
/// ⁱ⁻¹fᵢ₋₁, ⁱ⁻¹nᵢ₋₁ of standard DH.
fn shifted(key: &str, convention: Convention) -> bool {
    convention == Convention::Standard && matches!(key, "f" | "n")
}

/// The frame (the name's number) of link `link`'s `key`: `f` of link 2 in standard DH is `1`.
pub fn frame_of(key: &str, link: usize, convention: Convention) -> usize {
    if shifted(key, convention) { link - 1 } else { link }
}

/// The link whose `key` is named with `frame` on an n-link arm, if one is.
pub fn link_of(key: &str, frame: usize, convention: Convention, n: usize) -> Option<usize> {
    let link = if shifted(key, convention) { frame.checked_add(1)? } else { frame };
    (1..=n).contains(&link).then_some(link)
}

/// `w2`, `f1`, `tau2`, `R3`: the name of link `link`'s `key`.
pub fn name(key: &str, link: usize, convention: Convention) -> String {
    format!("{key}{}", frame_of(key, link, convention))
}

/// The CSV column of component `k` of link `link`'s `key`: `w2_x`, `f0_z`, `R1_23`, `tau2`.
pub fn column(key: &str, link: usize, k: usize, convention: Convention) -> String {
    let name = name(key, link, convention);
    match key {
        "R" => format!("{name}_{}{}", k / 3 + 1, k % 3 + 1),
        "tau" => name,
        _ => format!("{name}_{}", ["x", "y", "z"][k]),
    }
}

/// A column read: the JSON key, the link and the component.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColumnOf {
    /// `w`, `tau`, `R`, …
    pub key: &'static str,
    /// The link i.
    pub link: usize,
    /// The component (0 for τ).
    pub k: usize,
}

/// A column named as no quantity of this arm has it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ColumnError {
    /// Not a quantity's column at all.
    Unknown,
    /// A stem and frame the arm has no such value for (`f2_x` of a 2-link standard arm, the
    /// load at the gripper): the link-indexed spelling, with the notes' name of what it meant.
    LinkIndexed {
        /// The column as it would be named in the notes' names.
        instead: String,
    },
}

/// Reads a column: `w2_x`, `f0_z`, `tau2`, `tau_2`, `R1_23`, `p2_y`.
///
/// # Errors
/// [`ColumnError::LinkIndexed`] for the link-indexed spelling of a joint load (`f2_x` for
/// link 2's ¹f₁ in standard DH), else [`ColumnError::Unknown`].
pub fn read_column(text: &str, n: usize, convention: Convention) -> Result<ColumnOf, ColumnError> {
    let (head, component) = text
        .rsplit_once('_')
        .filter(|(h, _)| h.ends_with(|c: char| c.is_ascii_digit()))
        .map_or((text, None), |(h, c)| (h, Some(c)));
    let split = head.find(|c: char| c.is_ascii_digit()).ok_or(ColumnError::Unknown)?;
    let (stem, digits) = head.split_at(split);
    let stem = stem.strip_suffix('_').unwrap_or(stem);
    let frame: usize = digits.parse().map_err(|_| ColumnError::Unknown)?;
    let key = match stem {
        "R" => "R",
        "p" => "p",
        _ => key_of_stem(stem).ok_or(ColumnError::Unknown)?,
    };
    let k = match (key, component) {
        ("tau", None) => 0,
        ("R", Some(rc)) => {
            let mut d = rc.chars().map(|c| c.to_digit(10).map(|d| d as usize));
            match (d.next().flatten(), d.next().flatten(), d.next()) {
                (Some(r @ 1..=3), Some(c @ 1..=3), None) => 3 * (r - 1) + (c - 1),
                _ => return Err(ColumnError::Unknown),
            }
        }
        ("tau" | "R", _) => return Err(ColumnError::Unknown),
        (_, Some("x")) => 0,
        (_, Some("y")) => 1,
        (_, Some("z")) => 2,
        _ => return Err(ColumnError::Unknown),
    };
    match link_of(key, frame, convention, n) {
        Some(link) => Ok(ColumnOf { key, link, k }),
        // The link-indexed spelling of standard DH's joint loads: link `frame`'s value.
        None if shifted(key, convention) && (1..=n).contains(&frame) => {
            Err(ColumnError::LinkIndexed { instead: column(key, frame, k, convention) })
        }
        None => Err(ColumnError::Unknown),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_notes_and_read_back() {
        let s = Convention::Standard;
        assert_eq!(column("f", 1, 0, s), "f0_x");
        assert_eq!(column("n", 2, 2, s), "n1_z");
        assert_eq!(column("w", 2, 1, s), "w2_y");
        assert_eq!(column("f", 2, 0, Convention::Modified), "f2_x");
        assert_eq!(read_column("tau_2", 2, s), Ok(ColumnOf { key: "tau", link: 2, k: 0 }));
        assert_eq!(read_column("R1_23", 2, s), Ok(ColumnOf { key: "R", link: 1, k: 5 }));
        assert_eq!(read_column("f2_x", 2, s), Err(ColumnError::LinkIndexed { instead: "f1_x".into() }));
        assert_eq!(read_column("f0_x", 2, Convention::Modified), Err(ColumnError::Unknown));
        for link in 1..=3 {
            for key in ["R", "p", "w", "wd", "vd", "vcd", "F", "N", "f", "n", "tau"] {
                let parts = match key {
                    "R" => 9,
                    "tau" => 1,
                    _ => 3,
                };
                for k in 0..parts {
                    for convention in [s, Convention::Modified] {
                        let c = column(key, link, k, convention);
                        assert_eq!(read_column(&c, 3, convention), Ok(ColumnOf { key, link, k }), "{c}");
                    }
                }
            }
        }
    }
}
