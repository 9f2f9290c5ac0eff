//! The C types of the OpenGL 1.x ABI, as `<GL/gl.h>` spells them.
#![allow(non_camel_case_types)]

use std::os::raw::{c_char, c_double, c_float, c_int, c_long, c_schar, c_short, c_uchar, c_uint, c_ushort, c_void};

pub type GLenum = c_uint;
pub type GLboolean = c_uchar;
pub type GLbitfield = c_uint;
pub type GLvoid = c_void;
pub type GLbyte = c_schar;
pub type GLshort = c_short;
pub type GLint = c_int;
pub type GLubyte = c_uchar;
pub type GLushort = c_ushort;
pub type GLuint = c_uint;
pub type GLsizei = c_int;
pub type GLfloat = c_float;
pub type GLclampf = c_float;
pub type GLdouble = c_double;
pub type GLclampd = c_double;
pub type GLchar = c_char;
// glext.h's khronos_intptr_t and khronos_ssize_t: `signed long int` wherever long has the
// width of a pointer (every Linux target), and `long` is what cbindgen writes for c_long (isize
// would be intptr_t, which gl.h cannot name without <stdint.h>).
pub type GLintptr = c_long;
pub type GLsizeiptr = c_long;
