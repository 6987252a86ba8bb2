//! The parser on arbitrary bytes: it answers Ok or a placed error and never panics; what it
//! accepts prints (plain, Unicode, LaTeX) without panicking, and the plain text parses back
//! to the very same expression. Everything runs within the algebra's budgets, as every
//! command does (`Limits::PARSE` in `parse`, `Limits::COMMAND` around the rest): an input
//! that the parser accepts may still be too large to lay out, and then the printers stop.

#![no_main]

use libfuzzer_sys::fuzz_target;
use nelab::dynamics::JointKind;
use nelab::symbolic::budget::{Limits, within};
use nelab::symbolic::{ParseContext, parse};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let joints = vec![JointKind::Revolute, JointKind::Revolute, JointKind::Revolute, JointKind::Prismatic];
    let ctx = ParseContext { parameters: ["l1", "l2", "m1", "m2", "g", "a", "b"].map(String::from).to_vec(), joints };
    let _ = within(Limits::COMMAND, || one_input(text, &ctx));
});

fn one_input(text: &str, ctx: &ParseContext) {
    match parse(text, ctx) {
        Ok(e) => {
            let _ = (e.unicode(&ctx.joints), e.latex(&ctx.joints));
            if !e.is_undefined() && !nelab::symbolic::budget::exhausted() {
                let printed = e.to_string();
                // Reading back may expand more than building did (Craig's c4323… is one
                // node, its plain text a long sum): within the parser's budget or refused.
                let back = match parse(&printed, ctx) {
                    Err(err) if err.message.contains("too large to expand") => return,
                    back => back.unwrap_or_else(|err| panic!("`{printed}` (from `{text}`) does not parse:\n{err}")),
                };
                assert!(back == e, "`{text}` prints as `{printed}`, which parses to `{back}`");
            }
        }
        Err(err) => {
            assert!(err.at <= text.chars().count(), "caret beyond the input");
            let _ = err.to_string();
        }
    }
}
