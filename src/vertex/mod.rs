//! The vertex stages (skeleton).
