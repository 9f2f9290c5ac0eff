//! The vector forms of glLight, glLightModel and glMaterial: the values a pname takes, read
//! when the call is made (a list keeps values, not pointers).
//!
//! Integer parameters convert as GL 1.5 section 2.14.1 says: colours map linearly from the whole
//! integer range onto [-1, 1] like glColor*i; positions, directions, exponents and the rest
//! convert by value.

use crate::context::command::Params;
use crate::context::lighting::ParamShape;
use crate::gl::convert::int_to_float;
use crate::gl::types::*;

/// A C scalar given to the lighting calls.
pub(super) trait LightingScalar: Copy {
    fn as_color(self) -> f32;
    fn as_value(self) -> f32;
}

impl LightingScalar for GLfloat {
    fn as_color(self) -> f32 { self }
    fn as_value(self) -> f32 { self }
}

impl LightingScalar for GLdouble {
    fn as_color(self) -> f32 { self as f32 }
    fn as_value(self) -> f32 { self as f32 }
}

impl LightingScalar for GLint {
    fn as_color(self) -> f32 { int_to_float(self) }
    fn as_value(self) -> f32 { self as f32 }
}

/// The values `shape_of(pname)` says, converted to float: none for an unknown pname (the
/// context records the error), `None` for a null pointer (the call does nothing).
pub(super) unsafe fn read_params<T: LightingScalar>(pname: GLenum, params: *const T, shape_of: fn(GLenum) -> Option<ParamShape>) -> Option<Params> {
    if params.is_null() {
        return None;
    }
    let mut values = [0.0f32; 4];
    let Some(shape) = shape_of(pname) else { return Some(Params::new(&[])) };
    for (i, slot) in values.iter_mut().enumerate().take(shape.count) {
        let x = params.add(i).read_unaligned();
        *slot = if shape.color { x.as_color() } else { x.as_value() };
    }
    Some(Params::new(&values[..shape.count.min(4)]))
}
