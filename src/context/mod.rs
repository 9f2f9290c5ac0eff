//! GL state (skeleton).
pub struct Context {}
