//! The stepper's messages written since the catalogue became one folder per language (the
//! older ones are [`super::Msg`]'s). Portuguese in `pt/tui.rs`, English in `en/tui.rs`.

/// A message of the stepper. Fields are what the text puts in; numbers come formatted.
#[expect(missing_docs, reason = "a message's documentation is its texts, in pt/tui.rs and en/tui.rs")]
#[derive(Clone, Debug, PartialEq)]
pub enum TuiMsg<'a> {
    /// The editor's field holds its most characters; what is typed beyond is refused.
    FieldFull { max: usize },
    /// The table's title when not every frame fits: the frames shown, the keys that scroll it.
    QuantitiesScrolled { a: usize, b: usize, last: usize },
    /// The help's line for the keys that scroll the table sideways (`<` `>`).
    HelpTableScroll,
    /// A lesson's robots in the lesson list: `planar2r → stanford`.
    LessonRobots { robots: &'a str, steps: usize },
}
