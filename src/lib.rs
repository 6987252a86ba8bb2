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
//! # Quick start
//!
//! ```
//! use nelab::derive::{tau_newton_euler, textbook};
//! use nelab::dynamics::{JointState, tau};
//!
//! let model = nelab::robot::resolve("planar2r")?; // a bundled robot, or a .toml path
//!
//! // τ at one state, numerically: at rest with the arm horizontal, gravity alone,
//! // τ₁ = (m₁ + m₂) l₁ g + m₂ l₂ g with Craig's Ex. 6.6 data (l = 1, 0.8; m = 2, 1.5).
//! let rest = JointState { q: vec![0.0, 0.0], qd: vec![0.0, 0.0], qdd: vec![0.0, 0.0] };
//! let t = tau(&model.numeric(), &rest);
//! assert!((t[0] - (3.5 * 1.0 * 9.81 + 1.5 * 0.8 * 9.81)).abs() < 1e-12);
//!
//! // The same τ as closed forms, in textbook form.
//! let closed = tau_newton_euler(&model);
//! assert_eq!(
//!     textbook(&closed[1]).unicode(&model.joint_kinds()),
//!     "m₂ l₁ l₂ c₂ θ̈₁ + m₂ l₂² (θ̈₁ + θ̈₂) + m₂ l₁ l₂ s₂ θ̇₁² + m₂ l₂ g c₁₂"
//! );
//! # Ok::<(), nelab::robot::RobotError>(())
//! ```
//!
//! More in `examples/`: `numeric_tau`, `closed_form`, `custom_robot` (a robot from a TOML string).
//!
//! | module | what it holds |
//! |---|---|
//! | [`derive`](mod@derive) | closed forms: τ by Newton–Euler or Lagrange, the textbook layout, M/V/G, C, code |
//! | [`dynamics`] | scalar trait, DH transforms, the recursion, trace, kinematics and energy |
//! | [`symbolic`] | expressions: exact numbers, parser, printers, evaluation |
//! | [`robot`] | robot files (TOML) → validated model; the bundled robots |
//! | [`batch`] | the recursion over many rows (CSV / JSON lines), streaming and in parallel |
//! | [`plot`] | τᵢ(t) and its M q̈ / V / G parts as an SVG or PNG figure |
//! | [`report`] | a trace as a table, JSON, Markdown, LaTeX |
//! | [`worked`] | a worked step: the equation's formula as a tree of typed operands, their values, the result |
//! | [`teach`] | lessons, the homework checker, exercises |
//! | [`scripts`] | Unicode super- and subscripts, both ways (`2` ↔ `²` ↔ `₂`) |
//! | [`suggest`] | "did you mean …?" by edit distance |
//! | [`cli`] | the command line |
//! | [`i18n`] | the words of the interface in pt-BR and en; the language from --lang, LC_ALL, LC_MESSAGES, LANG |
//! | [`tui`] | the interactive stepper: app state, `update(Action)`, pure rendering |
//! | [`words`] | counts that agree with their noun |
//! | [`workbench`] | model + overrides + state → numeric and symbolic arm, trace, poses; numbers typed by a person |

pub mod batch;
pub mod cli;
pub mod derive;
pub mod dynamics;
pub mod i18n;
pub mod plot;
pub mod report;
pub mod robot;
pub mod scripts;
pub mod suggest;
pub mod symbolic;
pub mod teach;
pub mod tui;
pub mod words;
pub mod workbench;
pub mod worked;
