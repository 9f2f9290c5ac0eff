//! The conversions GL defines between C scalars and floats.
//!
//! Integer colours and normals are normalised as GL says (unsigned: x / max; signed:
//! (2x + 1) / (2^b - 1)), with Mesa's float expressions so values match it bit for bit.
//! Positions and texture coordinates convert by value.

use super::types::*;

pub fn byte_to_float(b: GLbyte) -> f32 { (2.0 * b as f32 + 1.0) * (1.0 / 255.0) }
pub fn ubyte_to_float(b: GLubyte) -> f32 { b as f32 / 255.0 }
pub fn short_to_float(s: GLshort) -> f32 { (2.0 * s as f32 + 1.0) * (1.0 / 65535.0) }
pub fn ushort_to_float(s: GLushort) -> f32 { s as f32 * (1.0 / 65535.0) }
pub fn int_to_float(i: GLint) -> f32 { ((2.0 * i as f64 + 1.0) * (1.0 / 4294967295.0)) as f32 }
pub fn uint_to_float(i: GLuint) -> f32 { (i as f64 / 4294967295.0) as f32 }

/// A C scalar that converts by value (positions, texture coordinates, rectangles).
pub trait ByValue: Copy {
    fn value(self) -> f32;
}
macro_rules! by_value { ($($t:ty),*) => { $(impl ByValue for $t { #[inline] fn value(self) -> f32 { self as f32 } })* } }
by_value!(GLshort, GLint, GLfloat, GLdouble);

/// A C scalar as a colour or normal component.
pub trait Normalized: Copy {
    fn normalized(self) -> f32;
}
macro_rules! normalized { ($($t:ty => $f:expr),*) => { $(impl Normalized for $t { #[inline] fn normalized(self) -> f32 { $f(self) } })* } }
normalized!(GLbyte => byte_to_float, GLubyte => ubyte_to_float, GLshort => short_to_float, GLushort => ushort_to_float,
    GLint => int_to_float, GLuint => uint_to_float, GLfloat => |f: f32| f, GLdouble => |d: f64| d as f32);

