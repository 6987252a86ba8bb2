//! Embeds every lesson file (lessons/*/*.md) into the binary, so `nelab lesson` works
//! from any folder, and refuses to build with a lesson whose steps name no phase or
//! quantity of the recursion (the names `dynamics::Phase` and `dynamics::Quantity` read;
//! tests/lessons.rs checks that these lists are theirs).

use std::fmt::Write;
use std::path::Path;

/// The phases a lesson step may name.
const PHASES: [&str; 3] = ["init", "forward", "backward"];
/// The quantities a lesson step may name.
const QUANTITIES: [&str; 9] = ["omega", "omega_dot", "v_dot", "v_c_dot", "F", "N", "f", "n", "tau"];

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
        let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", relative.display()));
        if let Err(why) = check_steps(&text) {
            panic!("{}: {why}", relative.display());
        }
        let _ = write!(out, "({:?}, include_str!({:?})),", relative.display().to_string(), path.display().to_string());
    }
    out.push(']');
    let dest = Path::new(&std::env::var("OUT_DIR").unwrap_or_else(|_| ".".into())).join("lessons.rs");
    std::fs::write(dest, out).unwrap_or_else(|e| panic!("cannot write lessons.rs: {e}"));
}

/// Every `[[steps]]` of the front matter names a phase and a quantity of the recursion.
/// (A front matter that is not TOML is left to the loader, whose message says where.)
fn check_steps(text: &str) -> Result<(), String> {
    let Some(front) = text.trim_start().strip_prefix("+++").and_then(|rest| rest.split_once("\n+++")) else {
        return Ok(());
    };
    let Ok(table) = front.0.parse::<toml::Table>() else { return Ok(()) };
    let steps = table.get("steps").and_then(toml::Value::as_array).map_or(&[][..], Vec::as_slice);
    for (k, step) in steps.iter().enumerate() {
        for (key, allowed) in [("phase", &PHASES[..]), ("quantity", &QUANTITIES[..])] {
            let name = step.get(key).and_then(toml::Value::as_str).unwrap_or("");
            if !allowed.contains(&name) {
                return Err(format!("step {}: {key} `{name}` is none of {}", k + 1, allowed.join(", ")));
            }
        }
    }
    Ok(())
}
