//! Display lists. glCallList, glCallLists and glListBase are recorded like any other call;
//! glNewList, glEndList, glGenLists, glDeleteLists and glIsList are executed at once, even while
//! a list is being compiled, as GL says.

use super::super::dispatch::with_context;
use crate::gl::types::*;
use super::submit;
use crate::context::command::Command;
use crate::context::lists::read_list_offsets;

#[no_mangle]
pub extern "C" fn glNewList(list: GLuint, mode: GLenum) {
    with_context(|c| c.new_list(list, mode))
}

#[no_mangle]
pub extern "C" fn glEndList() {
    with_context(|c| c.end_list())
}

#[no_mangle]
pub extern "C" fn glCallList(list: GLuint) {
    submit!(Command::CallList { list })
}

/// The names are read now, in their C type; the list base is added when the call executes.
#[no_mangle]
pub unsafe extern "C" fn glCallLists(n: GLsizei, type_: GLenum, lists: *const GLvoid) {
    submit!(Command::CallLists { offsets: read_list_offsets(n, type_, lists as *const u8) })
}

#[no_mangle]
pub extern "C" fn glListBase(base: GLuint) {
    submit!(Command::ListBase { base })
}

#[no_mangle]
pub extern "C" fn glGenLists(range: GLsizei) -> GLuint {
    with_context(|c| c.gen_lists(range))
}

#[no_mangle]
pub extern "C" fn glDeleteLists(list: GLuint, range: GLsizei) {
    with_context(|c| c.delete_lists(list, range))
}

#[no_mangle]
pub extern "C" fn glIsList(list: GLuint) -> GLboolean {
    with_context(|c| c.is_list(list) as GLboolean)
}
