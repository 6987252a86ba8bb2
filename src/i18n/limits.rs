//! What the bounds and the exact reading of numbers say: a flag past its limit, an output
//! that is no regular file, a move or a row whose numbers overflow, the algebra stopped by the
//! machine's slowness rather than by its work limit, a float read as the exact value it means.

use super::Lang;

/// The language of these messages where a command has no `--lang` of its own yet: the
/// environment's (`LC_ALL`, `LC_MESSAGES`, `LANG`).
pub fn lang() -> Lang {
    Lang::detect(None)
}

/// A message about a limit or an exact reading.
#[derive(Clone, Debug, PartialEq)]
pub enum LimitsMsg<'a> {
    /// `flag` (`--steps`, `--jobs`) was given `given`, more than `max`.
    TooMany {
        /// The flag.
        flag: &'a str,
        /// What was given.
        given: usize,
        /// The largest value allowed.
        max: usize,
        /// What the limit protects (`samples in a figure`).
        what: LimitWhat,
    },
    /// The hint for a flag past its limit.
    TooManyHint {
        /// The flag.
        flag: &'a str,
        /// The largest value allowed.
        max: usize,
    },
    /// An output path that exists and is no regular file (a FIFO, a device, a folder).
    NotRegularOutput {
        /// The path, escaped.
        path: &'a str,
    },
    /// The hint for an output that is no regular file.
    NotRegularOutputHint,
    /// The algebra ran past its wall-clock guard, far beyond what its work limit takes.
    TooSlow {
        /// What was being worked out.
        what: &'a str,
        /// The guard, in seconds.
        seconds: f64,
    },
    /// The hint when the machine was too slow.
    TooSlowHint,
    /// The algebra reached its work limit: `what` is too large.
    TooLarge {
        /// What was being worked out.
        what: &'a str,
        /// The limit, in units of work.
        units: u64,
    },
    /// A float read as the exact value it is the nearest double to.
    ReadAs {
        /// The key (`links[1].alpha`).
        key: &'a str,
        /// The number as written.
        written: &'a str,
        /// The exact value (`π/2`, `0.4318`).
        exact: &'a str,
    },
    /// How to keep the numbers as written.
    KeepLiteral,
    /// A trajectory's start and end have different lengths.
    MoveLengths {
        /// Values at the start.
        from: usize,
        /// Values at the end.
        to: usize,
    },
    /// T is not a positive finite number of seconds.
    MoveDuration {
        /// T as given.
        value: f64,
    },
    /// A joint value of the move is not finite.
    MoveNotFinite,
    /// The move's q, q̇ or q̈ would overflow a double.
    MoveOverflows,
    /// The hint for a move whose numbers overflow.
    MoveOverflowsHint,
    /// τ of a row is not a finite number.
    TauNotFinite {
        /// The joint whose τ overflowed (1-based).
        joint: usize,
    },
    /// The hint for a row whose τ overflowed.
    TauNotFiniteHint,
    /// The pager failed: the text is printed instead.
    PagerFailed {
        /// The pager's command, escaped.
        pager: &'a str,
    },
}

/// What a count limit protects, for its message.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitWhat {
    /// Samples drawn in one figure.
    FigureSamples,
    /// Rows of one trajectory.
    TrajectoryRows,
    /// Threads of one batch.
    Threads,
}
