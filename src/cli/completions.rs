//! `nelab completions SHELL` and `nelab man`: shell completion scripts (clap_complete) and the
//! manual page (clap_mangen), both generated from the one clap definition, with the bundled
//! robot ids and lesson ids offered where a robot or a lesson is asked for.

use super::{Cli, CliError, Failure};
use clap::builder::PossibleValuesParser;
use clap::{Arg, CommandFactory};
use clap_complete::Shell;
use std::io::Write;
use std::path::Path;

/// Where a positional argument takes a known set of values: the subcommand (`None`: nelab
/// itself), what the values are, and the values.
struct Positional {
    command: Option<String>,
    what: &'static str,
    values: Vec<String>,
}

/// The bundled robot ids wherever a `ROBOT` is asked for, the lesson ids for `nelab lesson`.
fn positionals() -> Vec<Positional> {
    let robots: Vec<String> = crate::robot::BUNDLED.iter().map(|(id, _)| (*id).to_string()).collect();
    let mut lessons: Vec<String> =
        crate::teach::lesson::lessons().map(|all| all.into_iter().map(|l| l.id).collect()).unwrap_or_default();
    lessons.sort();
    lessons.dedup();
    let mut list = vec![Positional { command: None, what: "robot", values: robots.clone() }];
    for sub in Cli::command().get_subcommands() {
        let has = |id: &str| sub.get_arguments().any(|a| a.get_id() == id);
        let name = sub.get_name();
        let command = Some(name.to_string());
        if has("robot") {
            list.push(Positional { command, what: "robot", values: robots.clone() });
        } else if name == "lesson" {
            list.push(Positional { command, what: "lesson", values: lessons.clone() });
        }
    }
    list
}

/// The clap command as completion and the manual see it: every `ROBOT` argument offers the
/// bundled robot ids and the lesson's `ID` the lesson ids. (The parser itself still accepts
/// any path to a robot file.)
fn documented_command() -> clap::Command {
    let offer = |values: &[String]| {
        let values = values.to_vec();
        move |arg: Arg| arg.value_parser(PossibleValuesParser::new(values))
    };
    let mut command = Cli::command();
    for p in positionals() {
        command = match &p.command {
            None => command.mut_arg("robots", offer(&p.values)),
            Some(name) => command.mut_subcommand(name, |sub| {
                let id = if p.what == "robot" { "robot" } else { "id" };
                sub.mut_arg(id, offer(&p.values))
            }),
        };
    }
    command
}

/// clap_complete's fish, PowerShell and Elvish scripts complete options and subcommands but
/// not the values of positional arguments: add those, in each shell's own form.
fn add_positional_values(shell: Shell, script: &str) -> String {
    let mut script = script.to_string();
    for p in positionals() {
        let path = p.command.as_ref().map_or_else(|| "nelab".to_string(), |c| format!("nelab;{c}"));
        match shell {
            Shell::Fish => {
                let condition = p.command.as_ref().map_or_else(
                    || "__fish_nelab_needs_command".to_string(),
                    |c| format!("__fish_nelab_using_subcommand {c}"),
                );
                script +=
                    &format!("complete -c nelab -n \"{condition}\" -f -a \"{}\" -d '{}'\n", p.values.join(" "), p.what);
            }
            Shell::PowerShell | Shell::Elvish => {
                let (header, line): (String, fn(&str, &str) -> String) = if shell == Shell::PowerShell {
                    (format!("'{path}' {{\n"), |v, what| {
                        format!(
                            "            [CompletionResult]::new('{v}', '{v}', [CompletionResultType]::ParameterValue, '{what}')\n"
                        )
                    })
                } else {
                    (format!("&'{path}'= {{\n"), |v, what| format!("            cand {v} '{what}'\n"))
                };
                if let Some(at) = script.find(&header) {
                    let lines: String = p.values.iter().map(|v| line(v, p.what)).collect();
                    script.insert_str(at + header.len(), &lines);
                }
            }
            _ => {}
        }
    }
    script
}

pub(crate) fn completions(shell: Shell, out: &mut dyn Write) -> Result<(), Failure> {
    let mut command = documented_command();
    let mut script = Vec::new();
    clap_complete::generate(shell, &mut command, "nelab", &mut script);
    out.write_all(add_positional_values(shell, &String::from_utf8_lossy(&script)).as_bytes())?;
    Ok(())
}

/// nelab(1), or the page of one subcommand (nelab-trace(1)), to `out`; with `dir`, every page
/// written as files there.
pub(crate) fn man(page: Option<&str>, dir: Option<&Path>, out: &mut dyn Write) -> Result<(), Failure> {
    let command = documented_command();
    if let Some(dir) = dir {
        std::fs::create_dir_all(dir)
            .and_then(|()| clap_mangen::generate_to(command, dir))
            .map_err(|e| CliError::new(format!("cannot write the manual pages into {}: {e}", dir.display())))?;
        return Ok(writeln!(out, "wrote the manual pages into {}", dir.display())?);
    }
    let command = match page {
        None => command,
        Some(name) => {
            let names: Vec<String> = command.get_subcommands().map(|s| s.get_name().to_string()).collect();
            let Some(sub) = command.find_subcommand(name) else {
                let near = crate::suggest::nearest(name, names.iter().map(String::as_str))
                    .map(|n| format!("did you mean `{n}`? "))
                    .unwrap_or_default();
                return Err(CliError::new(format!("no subcommand `{name}`"))
                    .hint(format!("{near}pages: {}", names.join(", ")))
                    .into());
            };
            sub.clone().name(format!("nelab-{name}"))
        }
    };
    let mut roff = Vec::new();
    clap_mangen::Man::new(command).render(&mut roff)?;
    out.write_all(&roff)?;
    Ok(())
}
