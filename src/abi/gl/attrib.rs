//! The attribute stacks. glPushAttrib/glPopAttrib are recorded in display lists; the client
//! stack's calls are executed at once, as GL says.

use super::super::dispatch::with_context;
use crate::gl::types::*;
use super::submit;
use crate::context::command::Command;

#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    submit!(Command::PushAttrib { mask })
}

#[no_mangle]
pub extern "C" fn glPopAttrib() {
    submit!(Command::PopAttrib {})
}

#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_context(|c| c.push_client_attrib(mask))
}

#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    with_context(|c| c.pop_client_attrib())
}
