//! Every LaTeX document nelab writes fits its page: for every bundled robot, `trace` and
//! `derive` (and, for arms of at most three links, `derive --form mvg` and `--form trace`)
//! compile with pdflatex into a PDF whose log has no `Overfull \hbox` over 1 pt.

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
fn every_document_fits_the_page() {
    if !common::tool("pdflatex") {
        return;
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("latex_pages");
    std::fs::create_dir_all(&dir).expect("a scratch folder");
    let mut failures = Vec::new();
    let mut documents = 0;
    for (robot, _) in nelab::robot::BUNDLED {
        let links = nelab::robot::resolve(robot).expect("a bundled robot loads").dof();
        let mut commands = vec![vec!["trace", robot, "--format", "latex"], vec!["derive", robot, "--format", "latex"]];
        if links <= 3 {
            commands.push(vec!["derive", robot, "--form", "mvg", "--format", "latex"]);
            commands.push(vec!["derive", robot, "--form", "trace", "--format", "latex"]);
        }
        for args in commands {
            let out = Command::new(env!("CARGO_BIN_EXE_nelab")).args(&args).output().expect("nelab runs");
            let what = format!("nelab {}", args.join(" "));
            if !out.status.success() {
                failures.push(format!(
                    "{what}: exit {:?}: {}",
                    out.status.code(),
                    String::from_utf8_lossy(&out.stderr)
                ));
                continue;
            }
            let name = args.join("_").replace("--", "");
            documents += 1;
            match compile(&dir, &name, &String::from_utf8_lossy(&out.stdout)) {
                Err(e) => failures.push(format!("{what}: {e}")),
                Ok((pdf, _)) if pdf < 1000 => failures.push(format!("{what}: a PDF of {pdf} bytes")),
                Ok((_, over)) if !over.is_empty() => {
                    let widest = over.iter().map(|(p, _)| *p).fold(0.0, f64::max);
                    failures.push(format!(
                        "{what}: {} overfull lines, the widest by {widest} pt: {}",
                        over.len(),
                        over[0].1
                    ));
                }
                Ok(_) => {}
            }
        }
    }
    assert!(documents >= 30, "{documents} documents");
    assert!(failures.is_empty(), "documents that do not fit (in {}):\n{}", dir.display(), failures.join("\n"));
}
