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
mod points;
mod texture;

use self::arrays::{draw_range_elements, multi_draw_arrays, multi_draw_elements};
use self::eval::read_control_points;
use self::fog::read_fog_params;
use self::get::{get_string, write_array, write_buffer_pointer, write_floats, write_pointer, write_state, write_values};
use self::immediate::{corners, gl_bool, normal3, read, rgba, values, xyzw};
use self::lighting::read_params;
use self::matrix::read_matrix;
use self::points::read_point_params;
use self::texture::{read_n, write_names};
use crate::abi::dispatch::{finish_current, try_with_context, with_context};
use crate::context::arrays::ArrayKind;
use crate::context::command::{Command, Params};
use crate::context::lighting::{light_model_param, light_param, material_param};
use crate::context::lists::read_list_offsets;
use crate::context::texture::env::env_param_shape;
use crate::context::texture::texgen::tex_gen_param_shape;
use crate::context::texture::params::tex_param_shape;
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

/// What every `ignored` line of gl.api does: says once that the call is missing, and records
/// no error, as GL records none for it and carrying it out would change nothing glint draws.
fn ignored<R: Default>(name: &str) -> R {
    report_once(&format!("{name} is not implemented yet; ignored"));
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abi::dispatch::make_current;
    use crate::context::Context;

    include!(concat!(env!("OUT_DIR"), "/gl_stub_calls.rs"));

    #[test]
    fn every_stub_records_the_error_its_line_says_and_nothing_else() {
        make_current(Some(Context::new(4, 4)));
        // The table is generated from gl.api's stub lines; it must have found them (its
        // size falls as calls are implemented).
        assert!(!STUB_CALLS.is_empty(), "no stub calls were generated");
        let mut wrong = Vec::new();
        for &(name, call, refused) in STUB_CALLS {
            call();
            let expected = if refused { GL_INVALID_OPERATION } else { GL_NO_ERROR };
            let recorded = glGetError();
            if recorded != expected || glGetError() != GL_NO_ERROR {
                wrong.push(format!("{name}: {recorded:#x}, not {expected:#x}"));
            }
        }
        make_current(None);
        assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    }

    fn lock_range() -> [GLint; 2] {
        let mut range = [-1; 2];
        // SAFETY: one GLint each.
        unsafe {
            glGetIntegerv(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT, &mut range[0]);
            glGetIntegerv(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT, &mut range[1]);
        }
        range
    }

    /// The errors and glGet answers of Mesa 11.2's softpipe for the same calls (measured with
    /// a C program on libOSMesa): the extension's own text lists no errors.
    #[test]
    fn lock_arrays_errors_and_state_as_mesa_gives_them() {
        make_current(Some(Context::new(4, 4)));
        let after = |call: &dyn Fn()| {
            call();
            glGetError()
        };
        assert_eq!(after(&|| glUnlockArraysEXT()), GL_INVALID_OPERATION, "nothing locked");
        assert_eq!(after(&|| glLockArraysEXT(-1, 3)), GL_INVALID_VALUE);
        assert_eq!(after(&|| glLockArraysEXT(0, 0)), GL_INVALID_VALUE);
        assert_eq!(after(&|| glLockArraysEXT(0, -1)), GL_INVALID_VALUE);
        assert_eq!(lock_range(), [0, 0]);
        assert_eq!(after(&|| glLockArraysEXT(2, 3)), GL_NO_ERROR);
        assert_eq!(lock_range(), [2, 3]);
        assert_eq!(after(&|| glLockArraysEXT(2, 3)), GL_INVALID_OPERATION, "locked twice");
        // Client vertex-array state: popping restores the lock undone inside.
        glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        assert_eq!(after(&|| glUnlockArraysEXT()), GL_NO_ERROR);
        glPopClientAttrib();
        assert_eq!(lock_range(), [2, 3]);
        assert_eq!(after(&|| glUnlockArraysEXT()), GL_NO_ERROR);
        glBegin(GL_POINTS);
        glLockArraysEXT(0, 1);
        glEnd();
        assert_eq!(glGetError(), GL_INVALID_OPERATION, "inside glBegin/glEnd");
        // Not compiled into a list: it takes effect as the list is built.
        glNewList(1, GL_COMPILE);
        glLockArraysEXT(0, 4);
        glEndList();
        assert_eq!((lock_range(), glGetError()), ([0, 4], GL_NO_ERROR));
        make_current(None);
    }
}
