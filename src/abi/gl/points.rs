//! glPointParameterfv and glPointParameteriv: the values `pname` takes, read when the call is
//! made.

use crate::context::command::Params;
use crate::gl::enums::GL_POINT_DISTANCE_ATTENUATION;
use crate::gl::types::*;

/// As many values as `pname` takes (3 for the attenuation, else 1), converted by value; none
/// for a null pointer (the context then raises the error GL names).
pub(super) unsafe fn read_point_params<T: Copy + Into<f64>>(pname: GLenum, params: *const T) -> Params {
    if params.is_null() {
        return Params::new(&[]);
    }
    let count = if pname == GL_POINT_DISTANCE_ATTENUATION { 3 } else { 1 };
    let mut values = [0.0f32; 3];
    for (i, slot) in values.iter_mut().enumerate().take(count) {
        *slot = params.add(i).read_unaligned().into() as f32;
    }
    Params::new(&values[..count])
}
