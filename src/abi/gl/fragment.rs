//! Blending, the alpha test, the stencil test and the logical operation.

use super::super::dispatch::with_context;
use super::super::types::*;

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    with_context(|c| c.blend_func(sfactor, dfactor))
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    with_context(|c| c.blend_equation(mode))
}

#[no_mangle]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    with_context(|c| c.blend_color([red, green, blue, alpha]))
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, ref_: GLclampf) {
    with_context(|c| c.alpha_func(func, ref_))
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) {
    with_context(|c| c.stencil_func(func, ref_, mask))
}

#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    with_context(|c| c.stencil_op(fail, zfail, zpass))
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    with_context(|c| c.stencil_mask(mask))
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    with_context(|c| c.logic_op(opcode))
}
