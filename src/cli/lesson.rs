//! `nelab lesson [ID] [--lang pt|en]`: the course's lessons, as text.

use super::terminal_markdown::render;
use super::{CliError, Failure};
use crate::i18n::lessons::LessonMsg;
use crate::i18n::{Lang, Message, Msg};
use crate::teach::lesson::{Lesson, lessons_in};
use std::io::{IsTerminal, Write};
use std::process::{Command, Stdio};

pub(crate) fn run(id: Option<&str>, lang: Option<&str>, out: &mut dyn Write) -> Result<(), Failure> {
    let lang = Lang::detect(lang);
    let all = lessons_in(lang.code()).map_err(CliError::new)?;
    let Some(id) = id else {
        writeln!(out, "{}", Msg::LessonsList { lang }.text(lang))?;
        for l in &all {
            writeln!(out, "  {:<22} {:<10} {}", l.id, l.label().text(lang), l.title)?;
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
    let text = markdown(lesson, lang);
    let terminal = std::io::stdout().is_terminal();
    if !terminal {
        return Ok(out.write_all(text.as_bytes())?);
    }
    let (columns, rows) = ratatui::crossterm::terminal::size().unwrap_or((80, 24));
    let colour = std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty());
    let shown = render(&text, usize::from(columns).min(100), colour);
    if shown.lines().count() < usize::from(rows) {
        return Ok(out.write_all(shown.as_bytes())?);
    }
    if let Err(pager) = page(&shown) {
        use crate::i18n::Message;
        let notice = crate::i18n::limits::LimitsMsg::PagerFailed { pager: &crate::report::terminal_safe(&pager) };
        let _ = writeln!(std::io::stderr(), "{}", notice.text(lang));
        out.write_all(shown.as_bytes())?;
    }
    Ok(())
}

/// The lesson as Markdown: its text, the stepper steps it walks, its exercises.
fn markdown(lesson: &Lesson, lang: Lang) -> String {
    let mut text = String::new();
    if !lesson.body.trim_start().starts_with("# ") {
        text += &format!("# {} ({})\n\n", lesson.title, lesson.label().text(lang));
    }
    text += lesson.body.trim_end();
    text.push('\n');
    if !lesson.steps.is_empty() {
        text += &format!("\n## {}\n\n", LessonMsg::StepsHeading.text(lang));
        for (k, s) in lesson.steps.iter().enumerate() {
            let (phase, link, quantity, robot) = (s.phase, s.link, s.quantity, lesson.robot_of(s));
            text +=
                &format!("{}. [{}] {}\n", k + 1, LessonMsg::Step { phase, link, quantity, robot }.text(lang), s.text);
        }
    }
    if !lesson.exercises.is_empty() {
        text += &format!("\n## {}\n\n", LessonMsg::Exercises.text(lang));
        for e in &lesson.exercises {
            let robot = e.robot.as_deref().unwrap_or(&lesson.robot);
            let check = LessonMsg::Check.text(lang);
            text +=
                &format!("- ({}) {}\n  {check}: `nelab check {robot} --quantity {} '…'`\n", e.id, e.prompt, e.quantity);
        }
    }
    text
}

/// Shows `text` through `$PAGER` (default `less -R`, run by `sh -c` as git does); the pager's
/// command when it could not be started, or it failed or was killed (`false`, not found, a
/// signal), so the caller prints the text instead: a pager that failed showed nothing.
fn page(text: &str) -> Result<(), String> {
    let pager = std::env::var("PAGER").ok().filter(|p| !p.trim().is_empty()).unwrap_or_else(|| "less -R".into());
    let Ok(mut child) = Command::new("sh").args(["-c", &pager]).stdin(Stdio::piped()).spawn() else {
        return Err(pager);
    };
    if let Some(mut stdin) = child.stdin.take() {
        // A pager that quits early closes its input: that is not an error.
        let _ = stdin.write_all(text.as_bytes());
    }
    match child.wait() {
        Ok(status) if status.success() => Ok(()),
        _ => Err(pager),
    }
}
