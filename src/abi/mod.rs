//! The C ABI: every exported GL and GLX entry point (over the GL vocabulary of [`crate::gl`]),
//! the lookup table behind the GetProcAddress calls, the OSMesa API (`osmesa`), and the one
//! place (`dispatch`) where a C call enters Rust. GLUT's entry points are GLUT's
//! ([`crate::glut::api`]).

pub mod dispatch;
pub mod gl;
pub mod glx;
pub mod osmesa;
pub mod proc_address;
