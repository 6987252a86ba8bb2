//! Embeds every lesson file (lessons/*/*.md) into the binary, so `nelab lesson` works
//! from any folder.

use std::fmt::Write;
use std::path::Path;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("lessons");
    println!("cargo:rerun-if-changed={}", root.display());
    let mut files = Vec::new();
    for lang in std::fs::read_dir(&root).into_iter().flatten().flatten() {
        println!("cargo:rerun-if-changed={}", lang.path().display());
        for entry in std::fs::read_dir(lang.path()).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.extension().is_some_and(|e| e == "md") {
                files.push(path);
            }
        }
    }
    files.sort();
    let mut out = String::from("[");
    for path in &files {
        let relative = path.strip_prefix(env!("CARGO_MANIFEST_DIR")).unwrap_or(path);
        let _ = write!(out, "({:?}, include_str!({:?})),", relative.display().to_string(), path.display().to_string());
    }
    out.push(']');
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap_or_else(|_| ".".into())).join("lessons.rs");
    std::fs::write(dest, out).unwrap_or_else(|e| panic!("cannot write lessons.rs: {e}"));
}
