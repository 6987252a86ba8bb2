//! The Portuguese catalogue: one file per area, each an `impl Pt` with one
//! exhaustive `match` over that area's messages.

mod limits;
mod lessons;
mod check;
mod verify;
mod tui;
mod cli;
mod file;
mod input;
mod report;
mod stepper;
mod document;
