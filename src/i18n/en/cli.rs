//! The command line's words in English.

use crate::i18n::CliMsg;

impl crate::i18n::En for CliMsg<'_> {
    fn en(&self) -> String {
        match *self {
            CliMsg::About { english, .. } | CliMsg::Help { english, .. } | CliMsg::ValueName(english) => {
                english.to_string()
            }
            CliMsg::UsageHeading => "Usage".to_string(),
            CliMsg::CommandsHeading => "Commands".to_string(),
            CliMsg::ArgumentsHeading => "Arguments".to_string(),
            CliMsg::OptionsHeading => "Options".to_string(),
            CliMsg::OptionsWord => "[OPTIONS]".to_string(),
            CliMsg::CommandWord => "<COMMAND>".to_string(),
            CliMsg::Values { list } => format!("[possible values: {list}]"),
            CliMsg::Default { value } => format!("[default: {value}]"),
            CliMsg::HelpFlag => "Print help".to_string(),
            CliMsg::VersionFlag => "Print version".to_string(),
            CliMsg::HelpCommand => "Print this message or the help of the given subcommand(s)".to_string(),
            CliMsg::HelpCommandArg => "The subcommand whose help to print".to_string(),
            CliMsg::UnknownArgument { arg } => format!("unexpected argument `{arg}`"),
            CliMsg::UnknownCommand { command } => format!("unrecognized subcommand `{command}`"),
            CliMsg::DidYouMean { suggestion } => format!("did you mean `{suggestion}`?"),
            CliMsg::InvalidValue { value, arg } => format!("invalid value `{value}` for `{arg}`"),
            CliMsg::PossibleValues { list } => format!("possible values: {list}"),
            CliMsg::MissingValue { arg } => format!("`{arg}` needs a value, and none was given"),
            CliMsg::MissingRequired { args } => format!("these arguments are required and were not given: {args}"),
            CliMsg::Conflict { arg, other } => format!("`{arg}` cannot be used with `{other}`"),
            CliMsg::TooMany { value } => format!("unexpected value `{value}`: no more arguments are expected"),
            CliMsg::MissingCommand { commands } => format!("a subcommand is required: {commands}"),
            CliMsg::Unexpected => "the command line does not read".to_string(),
            CliMsg::SeeHelp { command } => format!("for more, try `{command} --help`"),
            CliMsg::Hint => "hint".to_string(),
            CliMsg::Warning => "warning".to_string(),
            CliMsg::NoCommand { word } => format!("no subcommand, bundled robot or file `{word}`"),
            CliMsg::MistypedCommand { near, names } => {
                format!("did you mean `nelab {near}`? (commands: {names}; robots: `nelab robots`)")
            }
            CliMsg::TooLarge { what, stop } => format!("{what} is too large to work out symbolically: {stop}"),
            CliMsg::CannotWrite { why } => format!("cannot write the output: {why}"),
        }
    }
}
