//! Words for people: counts that agree with their noun ("1 value", "3 values"). English and
//! Portuguese both use the singular for exactly one and the plural otherwise (0 included).

/// `n` and the noun in the form that agrees with it: `count(1, "value", "values")` is
/// `1 value`, `count(2, "termo", "termos")` is `2 termos`.
#[must_use]
pub fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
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
    }
}
