//! Exported gl* entry points.

pub mod proc_types;
pub mod unimplemented;
