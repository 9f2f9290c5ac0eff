//! The `glint` command. (Placeholder for the cli owner's module: only `diff` lives here so far.)
pub mod diff;
