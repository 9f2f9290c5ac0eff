//! The exported gl* entry points: thin wrappers that convert C arguments and call the current
//! context. Plain `extern "C"` items, so cbindgen writes each one into include/GL/gl.h.

pub mod get;
pub mod immediate;
pub mod lighting;
pub mod matrix;
pub mod state;
