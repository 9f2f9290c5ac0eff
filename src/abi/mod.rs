//! The C ABI: every exported entry point (over the GL vocabulary of [`crate::gl`]), and the one
//! place (`dispatch`) where a C call enters Rust.

pub mod dispatch;
pub mod gl;
pub mod glut;
pub mod glut_shapes;
pub mod glut_text;
pub mod glut_enums;
pub mod glut_fonts;
pub mod glut_unimplemented;
