//! Blending, the alpha test, the stencil test and the logical operation.

use super::submit;
use crate::context::command::Command;
use crate::gl::types::*;

#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    submit!(Command::BlendFunc { src: sfactor, dst: dfactor })
}

#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    submit!(Command::BlendEquation { mode })
}

#[no_mangle]
pub extern "C" fn glBlendColor(red: GLclampf, green: GLclampf, blue: GLclampf, alpha: GLclampf) {
    submit!(Command::BlendColor { rgba: [red, green, blue, alpha] })
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, ref_: GLclampf) {
    submit!(Command::AlphaFunc { func, reference: ref_ })
}

#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, ref_: GLint, mask: GLuint) {
    submit!(Command::StencilFunc { func, reference: ref_, mask })
}

#[no_mangle]
pub extern "C" fn glStencilOp(fail: GLenum, zfail: GLenum, zpass: GLenum) {
    submit!(Command::StencilOp { fail, zfail, zpass })
}

#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    submit!(Command::StencilMask { mask })
}

#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    submit!(Command::LogicOp { opcode })
}
