//! Text from a reader's files and answers, made safe for where it is shown: a terminal
//! (control characters — escape sequences that clear the screen or set the window title, a
//! carriage return that overwrites a line, bidirectional overrides — are written as `\u{1b}`)
//! and HTML in Markdown (`<`, `>`, `&`, quotes as entities); Markdown text whose links,
//! emphasis and code marks stay text ([`markdown_text`]); LaTeX text ([`latex_text`]).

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

/// HTML's entity for `c`, if it has to be written as one.
fn entity(c: char) -> Option<&'static str> {
    match c {
        '<' => Some("&lt;"),
        '>' => Some("&gt;"),
        '&' => Some("&amp;"),
        '"' => Some("&quot;"),
        '\'' => Some("&#39;"),
        _ => None,
    }
}

/// `text` for Markdown that a browser renders: HTML's special characters as entities, and
/// control characters as in [`terminal_safe`].
pub fn html_safe(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in terminal_safe(text).chars() {
        match entity(c) {
            Some(e) => out.push_str(e),
            None => out.push(c),
        }
    }
    out
}

/// `text` as Markdown text inside a line: as [`html_safe`], and every mark that starts a
/// construct there (`[` of a link, `*` `_` `~` of emphasis, `` ` `` of code, `|` of a table
/// cell, `#`, `\\`) escaped by a backslash, so a name is shown as written and never becomes
/// a link (`[x](javascript:…)`), emphasis, code or a cell.
pub fn markdown_text(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in terminal_safe(text).chars() {
        match entity(c) {
            Some(e) => out.push_str(e),
            None if "\\`*_[]#|~".contains(c) => {
                out.push('\\');
                out.push(c);
            }
            None => out.push(c),
        }
    }
    out
}

/// `text` as LaTeX text: control characters shown as in [`terminal_safe`] (`\u{1b}`, its
/// backslash and braces then escaped), LaTeX's special characters escaped.
pub fn latex_text(text: &str) -> String {
    crate::report::latex::escape(&terminal_safe(text))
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
    fn markdown_links_and_latex_commands_stay_text() {
        assert_eq!(markdown_text("[x](javascript:alert(1))"), "\\[x\\](javascript:alert(1))");
        assert_eq!(markdown_text("*a* <b> `c` 'd'"), "\\*a\\* &lt;b&gt; \\`c\\` &#39;d&#39;");
        assert_eq!(
            latex_text("arm\u{1b}]0;x\u{7} 50% $\\"),
            "arm\\textbackslash{}u\\{1b\\}]0;x\\textbackslash{}u\\{7\\} 50\\% \\$\\textbackslash{}"
        );
    }

    #[test]
    fn html_is_escaped() {
        assert_eq!(
            html_safe("<script>alert('x')</script> & \"y\""),
            "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt; &amp; &quot;y&quot;"
        );
    }
}
