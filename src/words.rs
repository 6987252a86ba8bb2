//! Words for people: counts that agree with their noun ("1 value", "3 values"). English and
//! Portuguese both use the singular for exactly one and the plural otherwise (0 included).

/// `n` and the noun in the form that agrees with it: `count(1, "value", "values")` is
/// `1 value`, `count(2, "termo", "termos")` is `2 termos`.
#[must_use]
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", noun(n, one, many))
}

/// The noun alone, in the form that agrees with `n`: `… and {n} more {noun(n, "term", "terms")}`.
#[must_use]
pub fn noun<'a>(n: usize, one: &'a str, many: &'a str) -> &'a str {
    if n == 1 { one } else { many }
}

#[cfg(test)]
mod tests {
    use super::count;

    #[test]
    fn the_noun_agrees_with_the_number() {
        assert_eq!(count(0, "value", "values"), "0 values");
        assert_eq!(count(1, "value", "values"), "1 value");
        assert_eq!(count(2, "joint", "joints"), "2 joints");
        assert_eq!(count(1, "termo", "termos"), "1 termo");
        assert_eq!(super::noun(1, "term", "terms"), "term");
    }
}
