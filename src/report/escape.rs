//! Text from a reader's files and answers, made safe for where it is shown: a terminal
//! (control characters — escape sequences that clear the screen or set the window title, a
//! carriage return that overwrites a line, bidirectional overrides — are written as `\u{1b}`)
//! and HTML in Markdown (`<`, `>`, `&`, quotes as entities).

/// Whether `c` changes what a terminal shows instead of being shown.
fn is_hidden(c: char) -> bool {
    (c.is_control() && c != '\n' && c != '\t')
        || ('\u{202a}'..='\u{202e}').contains(&c)
        || ('\u{2066}'..='\u{2069}').contains(&c)
}

/// `text` with every control character written out as `\u{…}` (line breaks and tabs kept).
pub fn terminal_safe(text: &str) -> String {
    if !text.chars().any(is_hidden) {
        return text.to_string();
    }
    text.chars().map(|c| if is_hidden(c) { format!("\\u{{{:x}}}", u32::from(c)) } else { c.to_string() }).collect()
}

/// `text` for Markdown that a browser renders: HTML's special characters as entities, and
/// control characters as in [`terminal_safe`].
pub fn html_safe(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in terminal_safe(text).chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// Writes `error: …` to stderr, control characters shown rather than obeyed. A stderr that
/// cannot be written (`2>/dev/full`, closed) is no reason to panic: the exit status still says it.
pub fn print_error(e: &dyn std::fmt::Display) {
    let text = terminal_safe(&format!("error: {e}\n"));
    let _ = std::io::Write::write_all(&mut std::io::stderr(), text.as_bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_shown_not_obeyed() {
        assert_eq!(terminal_safe("arm\u{1b}[2J\u{1b}]0;owned\u{7}"), "arm\\u{1b}[2J\\u{1b}]0;owned\\u{7}");
        assert_eq!(terminal_safe("a\rb\u{202e}c"), "a\\u{d}b\\u{202e}c");
        assert_eq!(terminal_safe("two\nlines\tand θ̇₁"), "two\nlines\tand θ̇₁");
    }

    #[test]
    fn html_is_escaped() {
        assert_eq!(
            html_safe("<script>alert('x')</script> & \"y\""),
            "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;y&quot;"
        );
    }
}
