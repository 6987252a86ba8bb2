//! `nelab lesson [ID] [--lang pt|en]`: the course's lessons, as text.

use super::{CliError, Failure};
use crate::teach::lesson::{language, lessons_in};
use std::io::Write;

pub(crate) fn run(id: Option<&str>, lang: Option<&str>, out: &mut dyn Write) -> Result<(), Failure> {
    let lang = language(lang);
    let all = lessons_in(&lang).map_err(CliError::new)?;
    let Some(id) = id else {
        writeln!(out, "lessons ({lang}); read one with `nelab lesson ID`:")?;
        for l in &all {
            writeln!(out, "  {:<22} §{:<7} {}", l.id, l.section, l.title)?;
        }
        return Ok(());
    };
    let Some(lesson) = all.iter().find(|l| l.id == id) else {
        let ids: Vec<&str> = all.iter().map(|l| l.id.as_str()).collect();
        let near = crate::suggest::nearest(id, ids.iter().copied())
            .map(|n| format!("did you mean `{n}`? "))
            .unwrap_or_default();
        return Err(CliError::new(format!("no lesson `{id}`"))
            .hint(format!("{near}lessons: {}", ids.join(", ")))
            .into());
    };
    if !lesson.body.trim_start().starts_with("# ") {
        writeln!(out, "# {} (§{})\n", lesson.title, lesson.section)?;
    }
    writeln!(out, "{}", lesson.body.trim_end())?;
    if !lesson.steps.is_empty() {
        let heading = if lang == "pt" { "Passos no stepper" } else { "Steps in the stepper" };
        writeln!(out, "\n## {heading} (nelab {}, key L)\n", lesson.robot)?;
        for (k, s) in lesson.steps.iter().enumerate() {
            writeln!(out, "{}. [{} i = {}, {}] {}", k + 1, s.phase, s.link, s.quantity, s.text)?;
        }
    }
    if !lesson.exercises.is_empty() {
        let heading = if lang == "pt" { "Exercícios" } else { "Exercises" };
        writeln!(out, "\n## {heading}\n")?;
        for e in &lesson.exercises {
            let robot = e.robot.as_deref().unwrap_or(&lesson.robot);
            writeln!(out, "- ({}) {}\n  check: nelab check {robot} --quantity {} '…'", e.id, e.prompt, e.quantity)?;
        }
    }
    Ok(())
}
