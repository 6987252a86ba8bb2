//! The course companion: lessons that follow the notes, the homework checker, exercises.

pub mod check;
pub mod dice;
pub mod exercise;
pub mod lesson;
pub mod verify;
