//! The limits' messages in English.

use crate::i18n::En;
use crate::i18n::limits::{LimitWhat, LimitsMsg};

impl En for LimitsMsg<'_> {
    fn en(&self) -> String {
        match self {
            LimitsMsg::TooMany { flag, given, max, what } => {
                let what = match what {
                    LimitWhat::FigureSamples => "samples a figure draws",
                    LimitWhat::TrajectoryRows => "rows a trajectory writes",
                    LimitWhat::Threads => "threads (4 per core)",
                };
                format!("{flag} {given} is more than the {max} {what}")
            }
            LimitsMsg::TooManyHint { flag, max } => format!("give {flag} {max} or fewer"),
            LimitsMsg::NotRegularOutput { path } => {
                format!("{path} is not a regular file: a figure is written only to a regular file")
            }
            LimitsMsg::NotRegularOutputHint => "give a new or existing file, e.g. -o tau.svg".into(),
            LimitsMsg::TooSlow { what, seconds } => format!(
                "the machine was too slow: {what} was still being worked out after {seconds:.0} s, far longer than its work limit takes (the input is not too large)"
            ),
            LimitsMsg::TooSlowHint => "run it again when the machine is less busy".into(),
            LimitsMsg::TooLarge { what, units } => {
                format!("{what} is too large to work out symbolically: the algebra needed more than {units} steps")
            }
            LimitsMsg::ReadAs { key, written, exact } => format!("notice: {key} = {written} read as {exact}"),
            LimitsMsg::KeepLiteral => "hint: --literal keeps every number as written".into(),
            LimitsMsg::MoveLengths { from, to } => format!("the start has {from} joint values and the end {to}"),
            LimitsMsg::MoveDuration { value } => {
                format!("--time: the duration is {value}; it must be a positive number of seconds")
            }
            LimitsMsg::MoveNotFinite => "every joint value must be a finite number".into(),
            LimitsMsg::MoveOverflows => {
                "the move's positions, velocities or accelerations are too large for a double (beyond 1e308)".into()
            }
            LimitsMsg::MoveOverflowsHint => "give closer poses or a longer --time".into(),
            LimitsMsg::TauNotFinite { joint } => format!("τ{joint} is not a finite number: the row's values overflow"),
            LimitsMsg::TauNotFiniteHint => "every q, q̇ and q̈ must be small enough that τ stays below 1e308".into(),
            LimitsMsg::PagerFailed { pager } => format!("the pager `{pager}` failed; the lesson follows as text"),
        }
    }
}
