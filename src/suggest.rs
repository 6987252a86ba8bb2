//! "Did you mean …?": the nearest known name to a typo, by Levenshtein distance (`strsim`),
//! counted in characters.

/// The candidate closest to `typo`, if it is close enough to be what was meant
/// (at most one edit for names of up to three characters, two for longer ones).
pub fn nearest<'a>(typo: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = if typo.chars().count() >= 4 { 2 } else { 1 };
    candidates
        .into_iter()
        .map(|c| (strsim::levenshtein(&typo.to_lowercase(), &c.to_lowercase()), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_the_near_name() {
        let keys = ["mass", "com", "inertia", "joint"];
        assert_eq!(nearest("mas", keys), Some("mass"));
        assert_eq!(nearest("inertai", keys), Some("inertia"));
        assert_eq!(nearest("colour", keys), None);
    }
}
