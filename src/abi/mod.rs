//! The C ABI: every exported entry point, the types and enum values of the headers, and the one
//! place (`dispatch`) where a C call enters Rust.

pub mod dispatch;
pub mod enums;
pub mod gl;
pub mod glut;
pub mod glut_shapes;
pub mod glut_text;
pub mod types;
pub mod glut_enums;
pub mod glut_fonts;
pub mod glut_unimplemented;
