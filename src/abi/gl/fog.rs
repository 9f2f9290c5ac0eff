//! glFog{f,i}{,v}.

use super::submit;
use crate::context::command::{Command, Params};
use crate::gl::enums::GL_FOG_COLOR;
use crate::gl::types::*;

/// How many values glFog*v reads for `pname`.
fn value_count(pname: GLenum) -> usize {
    if pname == GL_FOG_COLOR { 4 } else { 1 }
}

#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    submit!(Command::Fog { pname, params: Params::new(&[param]) })
}

#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    submit!(Command::Fog { pname, params: Params::new(&[param as f32]) })
}

/// # Safety
/// `params` must point to as many values as `pname` takes (or be null).
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    if params.is_null() {
        return submit!(Command::Fog { pname, params: Params::new(&[]) });
    }
    let values = std::slice::from_raw_parts(params, value_count(pname));
    submit!(Command::Fog { pname, params: Params::new(values) })
}

/// Integer colours map [-2^31, 2^31-1] linearly onto [-1, 1], as GL says for glFogiv.
///
/// # Safety
/// `params` must point to as many values as `pname` takes (or be null).
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    if params.is_null() {
        return submit!(Command::Fog { pname, params: Params::new(&[]) });
    }
    let ints = std::slice::from_raw_parts(params, value_count(pname));
    let values: Vec<f32> = if pname == GL_FOG_COLOR {
        ints.iter().map(|&i| ((2.0 * i as f64 + 1.0) / 4_294_967_295.0) as f32).collect()
    } else {
        ints.iter().map(|&i| i as f32).collect()
    };
    submit!(Command::Fog { pname, params: Params::new(&values) })
}
