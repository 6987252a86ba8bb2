//! # nelab — Newton–Euler lab
//!
//! A teaching and verification workbench for the recursive Newton–Euler formulation of
//! serial-arm inverse dynamics, following the notes "Formulação de Newton-Euler"
//! (W. F. Lages, UFRGS) and Craig's modified-DH form of the same algorithm.
//!
//! One recursion, two number systems, one trace: [`dynamics`] runs the iterations once,
//! generic over a scalar (`f64`, or the symbolic [`symbolic::Expr`]) and a recorder
//! (`()` for speed, [`dynamics::Trace`] for every step). Everything that shows a result
//! reads a trace.
//!
//! | module | what it holds |
//! |---|---|
//! | [`dynamics`] | scalar trait, DH transforms, the recursion, trace, kinematics and energy |
//! | [`symbolic`] | expressions: exact numbers, parser, printers, evaluation |
//! | [`robot`] | robot files (TOML) → validated model; the bundled robots |
//! | [`batch`] | the recursion over many rows (CSV / JSON lines), streaming and in parallel |
//! | [`plot`] | τᵢ(t) and its M q̈ / V / G parts as an SVG or PNG figure |
//! | [`report`] | a trace as a table, JSON, Markdown, LaTeX |
//! | [`cli`] | the command line |
//! | [`tui`] | the interactive stepper: app state, `update(Action)`, pure rendering |

pub mod batch;
pub mod cli;
pub mod derive;
pub mod dynamics;
pub mod plot;
pub mod report;
pub mod robot;
pub mod suggest;
pub mod symbolic;
pub mod teach;
pub mod tui;
