//! `nelab lesson [ID] [--lang pt|en]`: the course's lessons, as text.

use super::{CliError, Failure};
use crate::i18n::{Lang, Msg};
use crate::teach::lesson::lessons_in;
use std::io::Write;

pub(crate) fn run(id: Option<&str>, lang: Option<&str>, out: &mut dyn Write) -> Result<(), Failure> {
    let lang = Lang::detect(lang);
    let all = lessons_in(lang.code()).map_err(CliError::new)?;
    let Some(id) = id else {
        writeln!(out, "{}", Msg::LessonsList { lang }.text(lang))?;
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
        return Err(CliError::new(Msg::NoLesson { id }.text(lang))
            .hint(format!("{near}lessons: {}", ids.join(", ")))
            .into());
    };
    if !lesson.body.trim_start().starts_with("# ") {
        writeln!(out, "# {} (§{})\n", lesson.title, lesson.section)?;
    }
    writeln!(out, "{}", lesson.body.trim_end())?;
    if !lesson.steps.is_empty() {
        writeln!(out, "\n## {}\n", Msg::StepsInStepper { robot: &lesson.robot }.text(lang))?;
        for (k, s) in lesson.steps.iter().enumerate() {
            writeln!(out, "{}. [{} i = {}, {}] {}", k + 1, s.phase, s.link, s.quantity, s.text)?;
        }
    }
    if !lesson.exercises.is_empty() {
        let heading = Msg::Exercises.text(lang);
        writeln!(out, "\n## {heading}\n")?;
        for e in &lesson.exercises {
            let robot = e.robot.as_deref().unwrap_or(&lesson.robot);
            let check = Msg::Check.text(lang);
            writeln!(out, "- ({}) {}\n  {check}: nelab check {robot} --quantity {} '…'", e.id, e.prompt, e.quantity)?;
        }
    }
    Ok(())
}
