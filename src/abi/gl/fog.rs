//! glFogfv and glFogiv: the values `pname` takes, read when the call is made.

use crate::context::command::Params;
use crate::gl::enums::GL_FOG_COLOR;
use crate::gl::types::*;

/// A C scalar of glFog*v.
pub(super) trait FogScalar: Copy {
    /// `self`, given for `pname`, as the float the context takes.
    fn fog_value(self, pname: GLenum) -> f32;
}

impl FogScalar for GLfloat {
    fn fog_value(self, _pname: GLenum) -> f32 {
        self
    }
}

impl FogScalar for GLint {
    /// Integer colours map [-2^31, 2^31-1] linearly onto [-1, 1], as GL says for glFogiv;
    /// other values convert by value.
    fn fog_value(self, pname: GLenum) -> f32 {
        if pname == GL_FOG_COLOR { ((2.0 * self as f64 + 1.0) / 4_294_967_295.0) as f32 } else { self as f32 }
    }
}

/// As many values as `pname` takes (4 for the colour, else 1), none for a null pointer (the
/// context then raises the error GL names).
pub(super) unsafe fn read_fog_params<T: FogScalar>(pname: GLenum, params: *const T) -> Params {
    if params.is_null() {
        return Params::new(&[]);
    }
    let count = if pname == GL_FOG_COLOR { 4 } else { 1 };
    let mut values = [0.0f32; 4];
    for (i, slot) in values.iter_mut().enumerate().take(count) {
        *slot = params.add(i).read_unaligned().fog_value(pname);
    }
    Params::new(&values[..count])
}
