//! One work budget for the algebra, as egg bounds its runs: the costly steps (a product of
//! two terms, a term merged into a sum, a node laid out for printing, a fold or factoring
//! step) each draw units where the work happens. When a run's units run out the algebra
//! stops — every further operation returns `Undefined` at once — and the run says why
//! ([`Stop`]), which becomes the user's message.
//!
//! The verdict is the units alone, so the same input gives the same answer on any machine
//! under any load (SPEC §2). A wall-clock guard stays as a last resort, set far above what
//! the units can cost even on a slow, busy machine; when it fires, the stop says the machine
//! was too slow ([`Stop::Time`]), never that the input was too large.
//!
//! Without an enclosing [`within`], work is unbounded (library callers decide). Runs nest: an
//! inner run gets the smaller of its own limits and what the outer one has left, and what it
//! spends counts against the outer one too.

use std::cell::Cell;
use std::time::{Duration, Instant};

/// How much one run may spend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Units of work (about 50 ns and at most a few hundred bytes each): the verdict.
    pub work: u64,
    /// The wall-clock guard: a last resort, far above what `work` takes, for a machine too
    /// slow to finish at all.
    pub time: Duration,
}

impl Limits {
    /// What one command may spend on algebra: 20 million steps (about 1 s idle and well
    /// under 500 MB); the guard, 60 s, is some fifty times what they take on an idle machine.
    pub const COMMAND: Limits = Limits { work: 20_000_000, time: Duration::from_secs(60) };
    /// What reading one expression may spend (parsing expands products and angle sums).
    pub const PARSE: Limits = Limits { work: 1_000_000, time: Duration::from_secs(30) };
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Stop {
    #[error("the algebra needed more than {0} steps")]
    /// The work limit (units of algebra) was reached.
    Work(u64),
    #[error("the machine was too slow: the algebra ran for more than {:.0} s", .0.as_secs_f64())]
    /// The wall-clock guard fired: the machine was too slow (not the input too large).
    Time(Duration),
}

#[derive(Clone, Copy)]
struct State {
    used: u64,
    /// `used` may reach this; one more unit stops the run.
    limit: u64,
    /// The run's own allowance, for the message.
    allowance: Limits,
    deadline: Option<Instant>,
    /// When `used` reaches this, look at the clock.
    next_clock: u64,
    stopped: Option<Stop>,
}

const UNBOUNDED: State = State {
    used: 0,
    limit: u64::MAX,
    allowance: Limits { work: u64::MAX, time: Duration::MAX },
    deadline: None,
    next_clock: u64::MAX,
    stopped: None,
};

/// Units between two looks at the clock.
const CLOCK_EVERY: u64 = 1024;

thread_local! {
    static STATE: Cell<State> = const { Cell::new(UNBOUNDED) };
}

/// Runs `f` within `limits` (and within what an enclosing run has left).
///
/// # Errors
/// The [`Stop`] if the budget ran out; what `f` returned is then not to be trusted (parts of
/// it are `Undefined`).
pub fn within<T>(limits: Limits, f: impl FnOnce() -> T) -> Result<T, Stop> {
    let outer = STATE.get();
    if let Some(stop) = outer.stopped {
        return Err(stop);
    }
    let deadline = Instant::now().checked_add(limits.time);
    let deadline = match (deadline, outer.deadline) {
        (Some(a), Some(b)) => Some(a.min(b)),
        (a, b) => a.or(b),
    };
    let limit = outer.used.saturating_add(limits.work).min(outer.limit);
    let next_clock = outer.used.saturating_add(CLOCK_EVERY).min(outer.next_clock);
    STATE.set(State { limit, allowance: limits, deadline, next_clock, stopped: None, ..outer });
    let value = f();
    let inner = STATE.get();
    // The outer run keeps what this one spent; if that exhausted the outer one too, it stops.
    let outer_stop = if inner.used > outer.limit {
        Some(Stop::Work(outer.allowance.work))
    } else if inner.stopped.is_some() && outer.deadline.is_some_and(|d| Instant::now() >= d) {
        Some(Stop::Time(outer.allowance.time))
    } else {
        None
    };
    STATE.set(State { used: inner.used, stopped: outer_stop, ..outer });
    inner.stopped.map_or(Ok(value), Err)
}

/// Draws `units`; `false` once the run has stopped (the caller returns `Undefined`). A step
/// dearer than what is left stops the run but costs only what was left (a huge power refused
/// up front stops an answer's reading, not the command around it).
pub(crate) fn charge(units: u64) -> bool {
    let mut s = STATE.get();
    if s.stopped.is_some() {
        return false;
    }
    s.used = s.used.saturating_add(units).min(s.limit.saturating_add(1));
    if s.used > s.limit {
        s.stopped = Some(Stop::Work(s.allowance.work));
    } else if s.used >= s.next_clock {
        s.next_clock = s.used.saturating_add(CLOCK_EVERY);
        if s.deadline.is_some_and(|d| Instant::now() >= d) {
            s.stopped = Some(Stop::Time(s.allowance.time));
        }
    }
    STATE.set(s);
    s.stopped.is_none()
}

/// The units spent on this thread so far (a run's cost is the difference).
pub fn spent() -> u64 {
    STATE.get().used
}

/// Whether the current run has stopped.
pub fn exhausted() -> bool {
    STATE.get().stopped.is_some()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_stops_at_its_limit_and_the_outer_run_counts_it() {
        let small = Limits { work: 10, time: Duration::from_secs(60) };
        let outer = Limits { work: 25, time: Duration::from_secs(60) };
        let result = within(outer, || {
            assert_eq!(within(small, || (0..10).all(|_| charge(1))), Ok(true));
            assert_eq!(within(small, || charge(11)), Err(Stop::Work(10)));
            // 21 spent: 4 more are allowed, the fifth exhausts the outer run.
            (0..4).all(|_| charge(1)) && !charge(1)
        });
        assert_eq!(result, Err(Stop::Work(25)));
        assert!(!exhausted(), "outside every run nothing is bounded");
        assert!(charge(u64::MAX / 2));
    }

    #[test]
    fn a_refused_step_costs_only_what_was_left() {
        let inner = Limits { work: 10, time: Duration::from_secs(60) };
        let outer = Limits { work: 100, time: Duration::from_secs(60) };
        let result = within(outer, || {
            assert_eq!(within(inner, || charge(1_000_000)), Err(Stop::Work(10)));
            // 11 spent: 89 more are allowed.
            charge(89) && !charge(1)
        });
        assert_eq!(result, Err(Stop::Work(100)));
    }

    #[test]
    fn a_run_stops_at_its_deadline() {
        let brief = Limits { work: u64::MAX, time: Duration::from_millis(20) };
        let result = within(brief, || {
            let start = Instant::now();
            while charge(1) {
                assert!(start.elapsed() < Duration::from_secs(5), "the clock is never read");
            }
        });
        assert_eq!(result, Err(Stop::Time(Duration::from_millis(20))));
        // The guard blames the machine, never the input.
        let said = Stop::Time(Limits::COMMAND.time).to_string();
        assert!(said.contains("machine was too slow") && !said.contains("large"), "{said}");
    }
}
