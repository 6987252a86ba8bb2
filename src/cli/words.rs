//! The command line in the reader's language: the clap definition with every about, argument
//! help, placeholder and heading rewritten from [`CliMsg`], and clap's errors written from
//! their kind and context through the same catalogue. `error:` opens every error line in
//! every language (SPEC §2: scripts read it).

use super::Cli;
use crate::i18n::{CliMsg, Lang};
use clap::error::{ContextKind, ContextValue, ErrorKind};
use clap::{Arg, CommandFactory};
use std::ffi::OsString;

/// `--lang X` (or `--lang=X`) read out of `args` before they are parsed, so that the parser's
/// own words are in that language: its value, and the arguments without it (`nelab --lang pt
/// trace` is then `nelab trace`, which the stepper's positional robots would otherwise
/// swallow). A value that is no language stays, for the parser to refuse; `--` ends the search.
pub fn lang_flag(args: &[OsString]) -> (Option<String>, Vec<OsString>) {
    let mut rest = Vec::with_capacity(args.len());
    let mut flag = None;
    let mut words = args.iter();
    while let Some(word) = words.next() {
        let text = word.to_string_lossy();
        if text == "--" {
            rest.push(word.clone());
            rest.extend(words.cloned());
            break;
        }
        let value = match text.strip_prefix("--lang=") {
            Some(value) => Some((value.to_string(), None)),
            None if text == "--lang" => words.next().map(|v| (v.to_string_lossy().into_owned(), Some(v.clone()))),
            None => None,
        };
        match value {
            Some((value, _)) if Lang::from_code(&value).is_some() => flag = Some(value),
            Some((_, next)) => rest.extend(std::iter::once(word.clone()).chain(next)),
            None => rest.push(word.clone()),
        }
    }
    (flag, rest)
}

/// The whole command line, its words in `lang`.
pub fn command(lang: Lang) -> clap::Command {
    let mut cmd = Cli::command();
    cmd.build();
    localize(cmd, "", lang)
}

/// Every command's path (`""`, `"trace"`, …, `"help"`) with its English about, and every
/// argument's (command path, id, English help): what a catalogue must write.
pub fn ids() -> Vec<(String, Option<String>, String)> {
    let mut cmd = Cli::command();
    cmd.build();
    let mut out = Vec::new();
    walk(&cmd, "", &mut out);
    out
}

fn walk(cmd: &clap::Command, path: &str, out: &mut Vec<(String, Option<String>, String)>) {
    out.push((path.to_string(), None, cmd.get_about().map(ToString::to_string).unwrap_or_default()));
    for arg in cmd.get_arguments() {
        let help = arg.get_help().map(ToString::to_string).unwrap_or_default();
        out.push((path.to_string(), Some(arg.get_id().to_string()), help));
    }
    for sub in cmd.get_subcommands() {
        walk(sub, sub.get_name(), out);
    }
}

fn localize(cmd: clap::Command, path: &str, lang: Lang) -> clap::Command {
    let english = cmd.get_about().map(ToString::to_string).unwrap_or_default();
    let about = if path == "help" {
        CliMsg::HelpCommand.text(lang)
    } else {
        CliMsg::About { command: path, english: &english }.text(lang)
    };
    let names: Vec<String> = cmd.get_subcommands().map(|s| s.get_name().to_string()).collect();
    let mut cmd = cmd
        .about(about)
        .long_about(None)
        .mut_args(|arg| localize_arg(arg, path, lang))
        .subcommand_help_heading(CliMsg::CommandsHeading.text(lang))
        .help_template(format!(
            "{{about-with-newline}}\n{}: {{usage}}\n\n{{all-args}}{{after-help}}\n",
            CliMsg::UsageHeading.text(lang)
        ));
    for name in names {
        cmd = cmd.mut_subcommand(&name, |sub| localize(sub, &name, lang));
    }
    let usage = cmd.render_usage().to_string();
    let usage = usage.strip_prefix("Usage: ").unwrap_or(&usage);
    let usage = usage
        .replace("[OPTIONS]", &CliMsg::OptionsWord.text(lang))
        .replace("<COMMAND>", &CliMsg::CommandWord.text(lang));
    cmd.override_usage(usage)
}

fn localize_arg(arg: Arg, path: &str, lang: Lang) -> Arg {
    let id = arg.get_id().to_string();
    let english = arg.get_help().map(ToString::to_string).unwrap_or_default();
    let mut text = match (path, id.as_str()) {
        (_, "help") => CliMsg::HelpFlag.text(lang),
        (_, "version") => CliMsg::VersionFlag.text(lang),
        ("help", _) => CliMsg::HelpCommandArg.text(lang),
        _ => CliMsg::Help { command: path, arg: &id, english: &english }.text(lang),
    };
    let takes_values = arg.get_action().takes_values();
    if takes_values {
        let values: Vec<String> =
            arg.get_possible_values().iter().filter(|v| !v.is_hide_set()).map(|v| v.get_name().to_string()).collect();
        if !values.is_empty() {
            text = format!("{text} {}", CliMsg::Values { list: &values.join(", ") }.text(lang));
        }
        let defaults: Vec<String> = arg.get_default_values().iter().map(|v| v.to_string_lossy().into_owned()).collect();
        if !defaults.is_empty() {
            text = format!("{text} {}", CliMsg::Default { value: &defaults.join(",") }.text(lang));
        }
    }
    let heading = if arg.is_positional() { CliMsg::ArgumentsHeading } else { CliMsg::OptionsHeading };
    let mut arg = arg.help(text).long_help(None).hide_possible_values(true).hide_default_value(true);
    if takes_values {
        let names: Vec<String> = match arg.get_value_names() {
            Some(names) => names.iter().map(ToString::to_string).collect(),
            None => vec![id.to_uppercase()],
        };
        let names: Vec<String> = names.iter().map(|n| CliMsg::ValueName(n).text(lang)).collect();
        arg = arg.value_names(names);
    }
    arg.help_heading(heading.text(lang))
}

fn strings(e: &clap::Error, kind: ContextKind) -> Vec<String> {
    match e.get(kind) {
        Some(ContextValue::String(s)) => vec![s.clone()],
        Some(ContextValue::Strings(v)) => v.clone(),
        Some(ContextValue::StyledStr(s)) => vec![s.to_string()],
        Some(other) => vec![other.to_string()],
        None => Vec::new(),
    }
}

/// What clap's `e` prints, in `lang`: help and version as they are (their words are already
/// the catalogue's), an error as `error: …`, a hint, the usage and where to read more.
pub fn error(e: &clap::Error, lang: Lang) -> String {
    if matches!(
        e.kind(),
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand
    ) {
        return e.render().to_string();
    }
    let first = |kind| strings(e, kind).into_iter().next().unwrap_or_default();
    let quote = |v: Vec<String>| v.iter().map(|s| format!("`{s}`")).collect::<Vec<_>>().join(", ");
    let arg = first(ContextKind::InvalidArg);
    let value = first(ContextKind::InvalidValue);
    let mut hints = Vec::new();
    let message = match e.kind() {
        ErrorKind::UnknownArgument => CliMsg::UnknownArgument { arg: &arg }.text(lang),
        ErrorKind::InvalidSubcommand => {
            CliMsg::UnknownCommand { command: &first(ContextKind::InvalidSubcommand) }.text(lang)
        }
        ErrorKind::InvalidValue if value.is_empty() => CliMsg::MissingValue { arg: &arg }.text(lang),
        ErrorKind::InvalidValue | ErrorKind::ValueValidation => {
            let valid = strings(e, ContextKind::ValidValue);
            if !valid.is_empty() {
                hints.push(CliMsg::PossibleValues { list: &valid.join(", ") }.text(lang));
            }
            CliMsg::InvalidValue { value: &value, arg: &arg }.text(lang)
        }
        ErrorKind::MissingRequiredArgument => {
            CliMsg::MissingRequired { args: &quote(strings(e, ContextKind::InvalidArg)) }.text(lang)
        }
        ErrorKind::ArgumentConflict => CliMsg::Conflict { arg: &arg, other: &first(ContextKind::PriorArg) }.text(lang),
        ErrorKind::TooManyValues | ErrorKind::WrongNumberOfValues => CliMsg::TooMany { value: &value }.text(lang),
        ErrorKind::MissingSubcommand => {
            CliMsg::MissingCommand { commands: &strings(e, ContextKind::ValidSubcommand).join(", ") }.text(lang)
        }
        _ => CliMsg::Unexpected.text(lang),
    };
    for suggestion in
        strings(e, ContextKind::SuggestedArg).into_iter().chain(strings(e, ContextKind::SuggestedSubcommand))
    {
        hints.insert(0, CliMsg::DidYouMean { suggestion: &suggestion }.text(lang));
    }
    let mut out = format!("error: {message}\n");
    for hint in hints {
        out += &format!("  {}: {hint}\n", CliMsg::Hint.text(lang));
    }
    let usage = first(ContextKind::Usage);
    if let Some(usage) = usage.strip_prefix("Usage: ") {
        let path: Vec<&str> = usage.split_whitespace().take_while(|w| !w.starts_with(['[', '<', '-'])).collect();
        out += &format!(
            "\n{}: {usage}\n\n{}\n",
            CliMsg::UsageHeading.text(lang),
            CliMsg::SeeHelp { command: &path.join(" ") }.text(lang)
        );
    }
    out
}
