//! The C ABI: every exported GL entry point (over the GL vocabulary of [`crate::gl`]), the OSMesa
//! API (`osmesa`), and the one place (`dispatch`) where a C call enters Rust. GLUT's entry points
//! are GLUT's ([`crate::glut::api`]).

pub mod dispatch;
pub mod gl;
pub mod osmesa;
