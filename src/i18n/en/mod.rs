//! The English catalogue: one file per area, each an `impl En` with one
//! exhaustive `match` over that area's messages.
mod document;
