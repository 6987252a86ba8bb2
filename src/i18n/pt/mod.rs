//! The Portuguese catalogue: one file per area, each an `impl Pt` with one
//! exhaustive `match` over that area's messages.

mod check;
mod cli;
mod document;
mod file;
mod input;
mod lessons;
mod limits;
mod report;
mod stepper;
mod tui;
mod verify;
