//! The key path at a byte of a robot file (`links[2].mass`, `links[1].inertia.xx`, `state.q`),
//! followed through the events of `toml_parser`, the toml crate's own parser. The parser
//! recovers from errors, so the path is known in a file that does not parse as well as in one
//! that does, and strings, comments, escapes and dotted keys are read as TOML reads them.

use toml_parser::decoder::Encoding;
use toml_parser::parser::{EventReceiver, RecursionGuard, parse_document};
use toml_parser::{ErrorSink, Raw, Source, Span};

use crate::report::truncate;
use std::collections::HashMap;

/// Inline tables and arrays nested deeper than this are skipped whole, as toml itself does.
const MAX_DEPTH: u32 = 80;
/// A key path longer than this many keys is shown as its first and last three.
const PATH_KEYS: usize = 8;
/// A key wider than this many columns is shown as its first 40 and `…`.
const KEY_WIDTH: usize = 41;

/// The key path of the entry at byte `offset` of `source`: the table header above it (the
/// tables of `[[links]]` numbered from 1, `links[2]`), then the keys that lead to the byte
/// through dotted keys and inline tables. At a key, the path ends with that key.
pub(super) fn key_path_at(source: &str, offset: usize) -> String {
    let tokens = Source::new(source).lex().into_vec();
    let mut walk = Walk::new(source, offset);
    parse_document(&tokens, &mut RecursionGuard::new(&mut walk, MAX_DEPTH), &mut ());
    walk.path()
}

/// What the events up to the byte have said.
struct Walk<'s> {
    source: &'s str,
    offset: usize,
    /// The header being read (`[[links]]`: its keys so far), and whether it opens an array table.
    header: Option<(Vec<String>, bool)>,
    /// The table the entries below the last header belong to, as shown: `links[2]`, `state`.
    table: Vec<String>,
    /// How many `[[name]]` tables each top-level name has had so far.
    arrays: HashMap<String, usize>,
    /// The key being written in the table, and in each inline table open at the byte.
    top: Level,
    inline: Vec<Level>,
}

/// The key being written in a table, whether its `=` came, and how many arrays are open since.
#[derive(Default)]
struct Level {
    key: Vec<String>,
    assigned: bool,
    arrays: usize,
}

impl<'s> Walk<'s> {
    fn new(source: &'s str, offset: usize) -> Self {
        Walk {
            source,
            offset,
            header: None,
            table: Vec::new(),
            arrays: HashMap::new(),
            top: Level::default(),
            inline: Vec::new(),
        }
    }

    /// Events after the byte say nothing of it, except the rest of a header it is in.
    fn heeds(&self, span: Span) -> bool {
        span.start() <= self.offset || self.header.is_some()
    }

    /// The innermost table open at the byte.
    fn level(&mut self) -> &mut Level {
        self.inline.last_mut().unwrap_or(&mut self.top)
    }

    /// A header is over: its entries belong to the table it names.
    fn close_header(&mut self) {
        let Some((keys, is_array)) = self.header.take() else { return };
        if let [name] = keys.as_slice()
            && is_array
        {
            *self.arrays.entry(name.clone()).or_default() += 1;
        }
        self.table = self.shown(&keys);
        (self.top, self.inline) = (Level::default(), Vec::new());
    }

    /// `links.inertia` → `links[2].inertia`: a header below an array table names its last
    /// table. (Robot files have one array table, `[[links]]`; deeper ones are not numbered.)
    fn shown(&self, keys: &[String]) -> Vec<String> {
        let mut shown = keys.to_vec();
        if let Some(first) = shown.first_mut()
            && let Some(count) = self.arrays.get(first.as_str())
        {
            *first = format!("{first}[{count}]");
        }
        shown
    }

    /// The path as a message shows it: each key [`shortened`], and a path of more than [`PATH_KEYS`] keys as its first and last three.
    fn path(mut self) -> String {
        self.close_header();
        let keys = std::iter::once(&self.top).chain(&self.inline).flat_map(|level| level.key.iter());
        let mut parts: Vec<String> = self.table.iter().chain(keys).map(|key| shortened(key)).collect();
        if parts.len() > PATH_KEYS {
            parts.splice(3..parts.len() - 3, ["…".to_string()]);
        }
        parts.join(".")
    }
}

impl EventReceiver for Walk<'_> {
    fn std_table_open(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        if self.heeds(span) {
            self.header = Some((Vec::new(), false));
        }
    }
    fn std_table_close(&mut self, _span: Span, _error: &mut dyn ErrorSink) {
        self.close_header();
    }
    fn array_table_open(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        if self.heeds(span) {
            self.header = Some((Vec::new(), true));
        }
    }
    fn array_table_close(&mut self, _span: Span, _error: &mut dyn ErrorSink) {
        self.close_header();
    }
    fn inline_table_open(&mut self, span: Span, _error: &mut dyn ErrorSink) -> bool {
        if self.heeds(span) {
            self.inline.push(Level::default());
        }
        true
    }
    fn inline_table_close(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        if self.heeds(span) {
            self.inline.pop();
        }
    }
    fn array_open(&mut self, span: Span, _error: &mut dyn ErrorSink) -> bool {
        if self.heeds(span) {
            self.level().arrays += 1;
        }
        true
    }
    fn array_close(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        if self.heeds(span) {
            let level = self.level();
            level.arrays = level.arrays.saturating_sub(1);
        }
    }
    fn simple_key(&mut self, span: Span, encoding: Option<Encoding>, _error: &mut dyn ErrorSink) {
        if !self.heeds(span) {
            return;
        }
        let Some(key) = decoded_key(self.source, span, encoding) else { return };
        if let Some((keys, _)) = &mut self.header {
            keys.push(key);
            return;
        }
        let level = self.level();
        if level.assigned {
            *level = Level::default();
        }
        level.key.push(key);
    }
    fn key_val_sep(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        if self.heeds(span) {
            self.level().assigned = true;
        }
    }
    fn value_sep(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        if self.heeds(span) && self.level().arrays == 0 {
            *self.level() = Level::default();
        }
    }
    fn newline(&mut self, span: Span, _error: &mut dyn ErrorSink) {
        // The byte may be the end of its line (where an unterminated string stopped).
        if !self.heeds(span) || span.start() == self.offset && self.header.is_none() {
            return;
        }
        // A header ends with its line, closed or not.
        self.close_header();
        if self.inline.is_empty() && self.top.arrays == 0 {
            self.top = Level::default();
        }
    }
}

/// `key` as a message shows it: cut with `…` when wider than [`KEY_WIDTH`].
pub(super) fn shortened(key: &str) -> String {
    truncate(key, KEY_WIDTH)
}

/// A key as TOML reads it: `mass`, `"mass"` and `'mass'` are `mass`. Text that is no key
/// (`root:x:0:0` where a key should be) is not one and is not quoted back: `None`.
fn decoded_key(source: &str, span: Span, encoding: Option<Encoding>) -> Option<String> {
    let text = source.get(span.start()..span.end())?;
    let (mut key, mut error) = (String::new(), None);
    Raw::new_unchecked(text, encoding, span).decode_key(&mut key, &mut error);
    error.is_none().then_some(key)
}

#[cfg(test)]
mod tests {
    use super::key_path_at;
    use toml::de::{DeTable, DeValue};

    /// Every value's key path as the toml crate's own tree gives it: a table's entries below
    /// its key, an array of tables numbered from 1, an array of values one path for all.
    fn paths_in_tree(table: &DeTable<'_>, prefix: &str, out: &mut Vec<(usize, String)>) {
        for (key, value) in table {
            let path =
                if prefix.is_empty() { key.get_ref().to_string() } else { format!("{prefix}.{}", key.get_ref()) };
            match value.get_ref() {
                DeValue::Table(inner) => paths_in_tree(inner, &path, out),
                DeValue::Array(items) if items.iter().all(|v| matches!(v.get_ref(), DeValue::Table(_))) => {
                    for (k, item) in items.iter().enumerate() {
                        if let DeValue::Table(inner) = item.get_ref() {
                            paths_in_tree(inner, &format!("{path}[{}]", k + 1), out);
                        }
                    }
                }
                DeValue::Array(items) => {
                    out.push((key.span().start, path.clone()));
                    out.extend(items.iter().map(|item| (item.span().start, path.clone())));
                }
                _ => {
                    out.push((key.span().start, path.clone()));
                    out.push((value.span().start, path));
                }
            }
        }
    }

    fn files() -> Vec<(String, String)> {
        let mut files: Vec<(String, String)> =
            crate::robot::BUNDLED.iter().map(|(id, text)| ((*id).to_string(), (*text).to_string())).collect();
        let valid = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/valid");
        for entry in std::fs::read_dir(&valid).expect("the valid fixtures") {
            let path = entry.expect("a directory entry").path();
            files.push((path.display().to_string(), std::fs::read_to_string(&path).expect("a fixture")));
        }
        files
    }

    #[test]
    fn every_key_and_value_of_every_robot_file_has_the_path_of_tomls_own_tree() {
        let mut checked = 0;
        for (name, text) in files() {
            let tree = DeTable::parse(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            let mut expected = Vec::new();
            paths_in_tree(tree.get_ref(), "", &mut expected);
            for (offset, path) in expected {
                assert_eq!(key_path_at(&text, offset), path, "{name}, byte {offset}");
                checked += 1;
            }
        }
        assert!(checked > 500, "only {checked} keys and values were checked");
    }

    #[test]
    fn the_path_holds_where_a_line_scanner_goes_wrong() {
        let cases = [
            // A header quoted inside a multi-line string is no header.
            ("s = \"\"\"\n[[links]]\n\"\"\"\n[[links]]\nmass = 1\n", "mass = 1", "links[1].mass"),
            // Dotted keys, and a multi-line inline table (TOML 1.1).
            ("[[links]]\ninertia.xx = 1\n", "1\n", "links[1].inertia.xx"),
            ("[[links]]\ninertia = {\n  xx = 1,\n  yy = 2,\n}\n", "2,", "links[1].inertia.yy"),
            // Quoted and spaced headers; a `#` inside a string.
            ("[ \"state\" ]\nq = [1, 2]\n", "2]", "state.q"),
            ("name = \"arm # 1\"\n[[links]]\n[[links]]\n[links.inertia]\nxx = 3\n", "3", "links[2].inertia.xx"),
            // A header with no `]`, and a string with no end: the line still says where it is.
            ("[[links]\nmass = 1\n", "\nmass", "links[1]"),
            ("[state]\nq = \"pi\n", "\n", "state.q"),
            // Text that is no key is not quoted back as one.
            ("[state]\nroot:x:0:0:/bin/bash\n", "\n", "state"),
        ];
        for (source, at, path) in cases {
            let offset = source.rfind(at).expect("the marker is in the source");
            assert_eq!(key_path_at(source, offset), path, "{source:?} at {at:?}");
        }
    }

    #[test]
    fn a_megabyte_of_headers_is_one_walk() {
        // 150 000 array tables, and a header of 300 000 dotted keys: no search repeats.
        let many = "[[a]]\n[[b]]\n".repeat(75_000);
        assert_eq!(key_path_at(&many, many.len() - 2), "b[75000]");
        let long = format!("[{}]\nx = 1\n", vec!["k"; 300_000].join("."));
        assert_eq!(key_path_at(&long, long.len() - 2), "k.k.k.….k.k.x");
    }

    #[test]
    fn deep_nesting_is_walked_without_recursing_into_it() {
        let source = format!("[state]\nq = {}1{}\n", "[".repeat(100_000), "]".repeat(100_000));
        assert_eq!(key_path_at(&source, source.len() - 2), "state.q");
        // Inline tables: followed as deep as toml follows them (80), the rest skipped whole.
        let source = format!("x = {}\n", "{a = ".repeat(100_000));
        let path = key_path_at(&source, source.len() / 2);
        assert!(path.starts_with("x.a.a") && path.matches(".a").count() <= 81, "{}…", &path[..path.len().min(80)]);
    }
}
