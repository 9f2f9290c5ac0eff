//! The exported gl* entry points. build.rs writes one `extern "C"` function for each line of
//! src/abi/gl.api into OUT_DIR/gl_entry_points.rs, included here, so the Rust expressions of
//! those lines see this module's imports; the files below hold what they call to turn C
//! arguments into the values the context takes. Plain items, so cbindgen writes each one into
//! include/GL/gl.h.

mod arrays;
mod eval;
mod fog;
mod get;
mod immediate;
mod lighting;
mod matrix;

use self::arrays::draw_range_elements;
use self::eval::read_control_points;
use self::fog::read_fog_params;
use self::get::{get_string, write_array, write_floats, write_pointer, write_state, write_values};
use self::immediate::{corners, gl_bool, normal3, read, rgba, values, xyzw};
use self::lighting::read_params;
use self::matrix::read_matrix;
use crate::abi::dispatch::{finish_current, try_with_context, with_context};
use crate::context::arrays::ArrayKind;
use crate::context::command::{Command, Params};
use crate::context::lighting::{light_model_param, light_param, material_param};
use crate::context::lists::read_list_offsets;
use crate::gl::enums::*;
use crate::gl::report_once;
use crate::gl::types::*;
use glam::{Mat4, Vec3};
use std::sync::Arc;

include!(concat!(env!("OUT_DIR"), "/gl_entry_points.rs"));

/// What every `stub` line of gl.api does: says once that the call is missing, and records the
/// error GL gives for a call it cannot carry out.
fn not_implemented<R: Default>(name: &str) -> R {
    report_once(&format!("{name} is not implemented yet"));
    with_context(|ctx| ctx.record_error(GL_INVALID_OPERATION));
    R::default()
}

/// The way of a per-vertex call that its fast path does not take (a list being compiled, a
/// full batch, no batch, no context, a call in flight): out of line, so that the fast path
/// saves no registers for it.
#[cold]
#[inline(never)]
fn submit_slowly(command: Command) {
    with_context(|ctx| ctx.submit(command))
}
