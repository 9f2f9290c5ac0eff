//! glGet*, glGetString, glPixelStore and glReadPixels.

use super::super::dispatch::with_context;
use crate::gl::enums::*;
use crate::gl::types::*;
use crate::context::get::Values;
use std::ffi::c_void;

/// Writes the value of `pname` through `out`, converted by `convert`; an unknown pname records
/// GL_INVALID_ENUM and writes nothing.
unsafe fn get_into<T>(pname: GLenum, out: *mut T, convert: impl Fn(&Values, usize) -> T) {
    with_context(|c| {
        if c.refuse_inside_begin_end() {
            return;
        }
        match c.get(pname) {
            None => c.record_error(GL_INVALID_ENUM),
            Some(v) if !out.is_null() => {
                for i in 0..v.len {
                    out.add(i).write_unaligned(convert(&v, i));
                }
            }
            Some(_) => {}
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn glGetBooleanv(pname: GLenum, params: *mut GLboolean) {
    get_into(pname, params, |v, i| v.to_bool(i) as GLboolean)
}

#[no_mangle]
pub unsafe extern "C" fn glGetIntegerv(pname: GLenum, params: *mut GLint) {
    get_into(pname, params, |v, i| v.to_int(i))
}

#[no_mangle]
pub unsafe extern "C" fn glGetFloatv(pname: GLenum, params: *mut GLfloat) {
    get_into(pname, params, |v, i| v.data[i] as f32)
}

#[no_mangle]
pub unsafe extern "C" fn glGetDoublev(pname: GLenum, params: *mut GLdouble) {
    get_into(pname, params, |v, i| v.data[i])
}

/// What glGetString answers. The version says 1.1 because that is the level glint aims at; the
/// renderer string says that texturing is not there yet.
const VENDOR: &[u8] = b"glint\0";
const RENDERER: &[u8] = b"glint CPU rasterizer (OpenGL 1.1 subset: no texturing yet)\0";
const VERSION: &[u8] = b"1.1 glint 0.1.0\0";
const EXTENSIONS: &[u8] = b"GL_WIN_phong_shading\0";

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    // With no current context GL has no strings to give (Mesa returns NULL too).
    if !super::super::dispatch::has_context() {
        return std::ptr::null();
    }
    let s: &[u8] = match name {
        GL_VENDOR => VENDOR,
        GL_RENDERER => RENDERER,
        GL_VERSION => VERSION,
        GL_EXTENSIONS => EXTENSIONS,
        _ => {
            with_context(|c| c.record_error(GL_INVALID_ENUM));
            return std::ptr::null();
        }
    };
    if with_context(|c| c.refuse_inside_begin_end()) {
        return std::ptr::null();
    }
    s.as_ptr()
}

#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    with_context(|c| c.pixel_store(pname, param))
}

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    with_context(|c| c.pixel_store(pname, param.round() as GLint))
}

#[no_mangle]
pub unsafe extern "C" fn glReadPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum, pixels: *mut c_void) {
    with_context(|c| c.read_pixels(x, y, width, height, format, ty, pixels))
}
