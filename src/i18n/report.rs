//! The words of the reports nelab writes for a terminal or a figure: `trace`'s table, `robots`,
//! `show`, `plot`. Texts in `pt/report.rs` and `en/report.rs`.

use crate::dynamics::{Convention, JointKind, Phase};
use crate::i18n::{Lang, Message};

/// A word of a report. Numbers come formatted.
#[expect(missing_docs, reason = "a message's documentation is its texts, in `pt/report.rs` and `en/report.rs`")]
#[derive(Clone, Debug, PartialEq)]
pub enum ReportMsg<'a> {
    // ---- trace's table -------------------------------------------------------------------------
    /// `2 joints RR, standard DH (the notes, eqs 11–23)`.
    Joints {
        n: usize,
        kinds: &'a str,
        convention: Convention,
    },
    Step,
    Equation,
    Quantity,
    Frame,
    Unit,
    /// A run of steps: `initialization`, `forward iteration, i = 1`.
    Iteration {
        phase: Phase,
        link: usize,
    },
    // ---- robots --------------------------------------------------------------------------------
    Id,
    Name,
    JointsColumn,
    ConventionColumn,
    Source,
    /// `standard`, `modified`: the convention in a list.
    ConventionWord(Convention),
    // ---- show ----------------------------------------------------------------------------------
    LongExpression {
        size: u64,
        value: &'a str,
    },
    ConventionLine(Convention),
    GravityLine {
        g: &'a str,
    },
    Parameters,
    None,
    DhTable,
    Joint,
    Range,
    JointKind(JointKind),
    InertialData,
    Link {
        i: usize,
        name: &'a str,
        mass: &'a str,
    },
    DefaultState {
        q: &'a str,
        qd: &'a str,
        qdd: &'a str,
    },
    TipLoad {
        force: &'a str,
        moment: &'a str,
        at: &'a str,
    },
    Warnings,
    Warning {
        text: &'a str,
    },
    // ---- plot ----------------------------------------------------------------------------------
    PlotTitle {
        robot: &'a str,
        seconds: &'a str,
    },
    CannotDraw {
        file: &'a str,
        why: &'a str,
    },
    DrawHint,
    NothingToDraw,
    FigureFormat {
        file: &'a str,
    },
    Wrote {
        file: &'a str,
        samples: usize,
        joints: usize,
    },
}

impl ReportMsg<'_> {
    /// The message in `lang` ([`Message::text`], callable without the trait in scope).
    pub fn text(&self, lang: Lang) -> String {
        Message::text(self, lang)
    }
}
