//! Every LaTeX document nelab writes fits its page: for every bundled robot, `trace` and
//! `derive` (and, for arms of at most three links, `derive --form mvg` and `--form trace`),
//! and the exercise sheets, compile with pdflatex into a PDF whose log has no `Overfull \hbox`
//! over 1 pt, with the DH table and the drawing of the arm, no `=` alone on a line, and the
//! handouts within their page budgets on A4 and on letter paper (`pdfinfo`). The drawing's
//! frame origins agree with ⁰Pᵢ chained from the trace's own ⁱ⁻¹Rᵢ and ⁱ⁻¹Pᵢ (its JSON).

mod common;

use std::path::Path;
use std::process::Command;

/// The overfull boxes of a pdflatex log wider than 1 pt: (points, the log's line).
fn overfull(log: &str) -> Vec<(f64, String)> {
    log.lines()
        .filter_map(|l| {
            let rest = l.strip_prefix("Overfull \\hbox (")?;
            let points: f64 = rest.split("pt too wide").next()?.parse().ok()?;
            (points > 1.0).then(|| (points, l.to_string()))
        })
        .collect()
}

/// The pages of a PDF, as `pdfinfo` counts them.
fn pages(pdf: &Path) -> Result<usize, String> {
    let out = Command::new("pdfinfo").arg(pdf).output().map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    text.lines()
        .find_map(|l| l.strip_prefix("Pages:").and_then(|n| n.trim().parse().ok()))
        .ok_or_else(|| format!("pdfinfo gives no page count: {text}"))
}

/// The lines of a LaTeX source where an `=` stands alone: a row that is only `=`, or one that
/// ends in `=` before its continuation.
fn lonely_equals(tex: &str) -> Vec<&str> {
    tex.lines()
        .filter(|l| {
            let row = l.trim().trim_end_matches(r"\\").trim_end();
            row.trim_start_matches('&').trim() == "=" || row.ends_with('=') || row.ends_with("&=")
        })
        .collect()
}

/// At most how many pages a document may take (issue 23), if it has a budget.
fn budget(args: &[&str]) -> Option<usize> {
    match args {
        ["trace", "planar2r", ..] => Some(3),
        ["trace", "stanford" | "puma560", ..] => Some(8),
        ["derive", "planar2r", "--form", "trace", ..] => Some(4),
        ["derive", "planar3r", "--form", "trace", ..] => Some(8),
        _ => None,
    }
}

/// Compiles `tex` as `name.tex` in `dir`: the PDF's size and the overfull boxes, or pdflatex's complaint.
fn compile(dir: &Path, name: &str, tex: &str) -> Result<(u64, Vec<(f64, String)>), String> {
    std::fs::write(dir.join(format!("{name}.tex")), tex).map_err(|e| e.to_string())?;
    let run = Command::new("pdflatex")
        .args(["-interaction=nonstopmode", "-halt-on-error", &format!("{name}.tex")])
        .current_dir(dir)
        .output()
        .map_err(|e| e.to_string())?;
    let log = std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap_or_default();
    if !run.status.success() {
        let error: Vec<&str> = log.lines().filter(|l| l.starts_with('!')).take(3).collect();
        return Err(format!("pdflatex failed: {}", error.join(" / ")));
    }
    let pdf = std::fs::metadata(dir.join(format!("{name}.pdf"))).map_err(|e| format!("no PDF: {e}"))?.len();
    Ok((pdf, overfull(&log)))
}

#[test]
fn overfull_lines_are_read_from_the_log() {
    let log = "Overfull \\hbox (17.43633pt too wide) in paragraph at lines 6--6\nOverfull \\hbox (0.28647pt too wide) detected at line 544\nUnderfull \\hbox (badness 10000)";
    let found = overfull(log);
    assert_eq!(found.len(), 1);
    assert!((found[0].0 - 17.43633).abs() < 1e-9);
}

#[test]
fn lonely_equals_are_found() {
    assert_eq!(lonely_equals("a &= b \\\\\n &= \\\\\nx &=\\\\\n"), vec![" &= \\\\", "x &=\\\\"]);
}

#[test]
fn every_document_fits_the_page() {
    // pdfinfo (poppler-utils, as pdftoppm) has no `--version`: a missing one fails in `pages`.
    if !common::tool("pdflatex") {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("latex_pages");
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let mut failures = Vec::new();
    let mut documents = 0;
    let mut commands: Vec<Vec<&str>> = Vec::new();
    for (robot, _) in nelab::robot::BUNDLED {
        let links = nelab::robot::resolve(robot).expect("a bundled robot loads").dof();
        commands.push(vec!["trace", robot, "--format", "latex"]);
        commands.push(vec!["derive", robot, "--format", "latex"]);
        if links <= 3 {
            commands.push(vec!["derive", robot, "--form", "mvg", "--format", "latex"]);
            commands.push(vec!["derive", robot, "--form", "trace", "--format", "latex"]);
        }
    }
    for lang in ["pt", "en"] {
        commands.push(vec!["trace", "planar2r", "--format", "latex", "--lang", lang]);
        commands.push(vec!["derive", "planar2r", "--form", "trace", "--format", "latex", "--lang", lang]);
        for joints in ["RRP", "RR", "PRR"] {
            commands.push(vec!["exercise", "--seed", "42", "--joints", joints, "--format", "latex", "--lang", lang]);
        }
    }
    for args in commands {
        let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(&args).output().expect("nelab runs");
        let what = format!("nelab {}", args.join(" "));
        if !out.status.success() {
            failures.push(format!("{what}: exit {:?}: {}", out.status.code(), String::from_utf8_lossy(&out.stderr)));
            continue;
        }
        let tex = String::from_utf8_lossy(&out.stdout).into_owned();
        let name = args.join("_").replace("--", "");
        documents += 1;
        for (part, needle) in [("the DH table", r"\begin{tabular}{c|cccc|l}"), ("the drawing", r"\begin{tikzpicture}")]
        {
            if !tex.contains(needle) {
                failures.push(format!("{what}: no {part}"));
            }
        }
        let babel = if args.contains(&"pt") { r"\usepackage[brazil]{babel}" } else { r"\usepackage[english]{babel}" };
        if !tex.contains(babel) {
            failures.push(format!("{what}: no {babel}"));
        }
        if let Some(line) = lonely_equals(&tex).first() {
            failures.push(format!("{what}: an `=` alone on a line: {line}"));
        }
        let papers: &[&str] = if budget(&args).is_some() { &["a4paper", "letterpaper"] } else { &["a4paper"] };
        for paper in papers {
            let name = format!("{name}_{paper}");
            match compile(&dir, &name, &tex.replace("a4paper", paper)) {
                Err(e) => failures.push(format!("{what} ({paper}): {e}")),
                Ok((pdf, _)) if pdf < 1000 => failures.push(format!("{what}: a PDF of {pdf} bytes")),
                Ok((_, over)) if !over.is_empty() => {
                    let widest = over.iter().map(|(p, _)| *p).fold(0.0, f64::max);
                    failures.push(format!(
                        "{what} ({paper}): {} overfull lines, the widest by {widest} pt: {}",
                        over.len(),
                        over[0].1
                    ));
                }
                Ok(_) => {
                    if let Some(most) = budget(&args) {
                        match pages(&dir.join(format!("{name}.pdf"))) {
                            Ok(n) if n <= most => {}
                            Ok(n) => failures.push(format!("{what} ({paper}): {n} pages, at most {most}")),
                            Err(e) => failures.push(format!("{what}: {e}")),
                        }
                    }
                }
            }
        }
    }
    assert!(documents >= 40, "{documents} documents");
    assert!(failures.is_empty(), "documents that do not fit (in {}):\n{}", dir.display(), failures.join("\n"));
}

/// The `\coordinate (oK) at (x, y, z);` lines of a TikZ drawing, in order.
fn drawn_origins(tex: &str) -> Vec<[f64; 3]> {
    tex.lines()
        .filter_map(|l| {
            let rest = l.strip_prefix(r"\coordinate (o")?;
            let inside = rest.split_once(") at (")?.1.strip_suffix(");")?;
            let xyz: Vec<f64> = inside.split(',').map(|x| x.trim().parse().ok()).collect::<Option<_>>()?;
            xyz.try_into().ok()
        })
        .collect()
}

/// ⁰Pᵢ for i = 0 … n chained from the trace's `R` = ⁱ⁻¹Rᵢ and `p` = ⁱ⁻¹Pᵢ (SPEC §2):
/// ⁰Pᵢ = ⁰Pᵢ₋₁ + ⁰Rᵢ₋₁ ⁱ⁻¹Pᵢ, ⁰Rᵢ = ⁰Rᵢ₋₁ ⁱ⁻¹Rᵢ.
fn chained_origins(json: &serde_json::Value) -> Vec<[f64; 3]> {
    let number = |v: &serde_json::Value| v.as_f64().expect("a number");
    let mut rotation = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let mut origin = [0.0; 3];
    let mut out = vec![origin];
    for link in json["links"].as_array().expect("links") {
        let r: Vec<Vec<f64>> = (0..3).map(|a| (0..3).map(|b| number(&link["R"][a][b])).collect()).collect();
        let p: Vec<f64> = (0..3).map(|a| number(&link["p"][a])).collect();
        for a in 0..3 {
            origin[a] += (0..3).map(|b| rotation[a][b] * p[b]).sum::<f64>();
        }
        rotation = std::array::from_fn(|a| std::array::from_fn(|b| (0..3).map(|k| rotation[a][k] * r[k][b]).sum()));
        out.push(origin);
    }
    out
}

#[test]
fn the_drawing_puts_each_frame_where_the_trace_has_it() {
    for (robot, _) in nelab::robot::BUNDLED {
        let run = |format: &str| {
            let out = Command::new(env!("CARGO_BIN_EXE_nelab"))
                .args(["trace", robot, "--format", format])
                .output()
                .expect("nelab runs");
            assert!(out.status.success(), "{robot}: {}", String::from_utf8_lossy(&out.stderr));
            String::from_utf8(out.stdout).expect("text")
        };
        let drawn = drawn_origins(&run("latex"));
        let json: serde_json::Value = serde_json::from_str(&run("json")).expect("JSON");
        let chained = chained_origins(&json);
        assert_eq!(drawn.len(), chained.len(), "{robot}: frames {{0}} … {{n}} drawn");
        for (i, (d, c)) in drawn.iter().zip(&chained).enumerate() {
            for k in 0..3 {
                assert!((d[k] - c[k]).abs() < 1e-3, "{robot}: frame {{{i}}} drawn at {d:?}, the trace has {c:?}");
            }
        }
    }
}
