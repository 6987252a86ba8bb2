//! The Portuguese catalogue: one file per area, each an `impl Pt` with one
//! exhaustive `match` over that area's messages.
mod document;
