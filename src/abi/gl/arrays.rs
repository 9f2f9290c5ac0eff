//! What the vertex-array entry points need besides the context's own methods.

use crate::context::command::Command;
use crate::context::Context;
use crate::gl::enums::{GL_INVALID_ENUM, GL_INVALID_VALUE, GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT};
use crate::gl::types::*;
use crate::vertex::assemble::Mode;

/// glDrawRangeElements (GL 1.2): the range is only a promise about the indices, so this draws
/// exactly what glDrawElements would, once the range itself is valid.
pub(super) unsafe fn draw_range_elements(ctx: &mut Context, mode: GLenum, [start, end]: [GLuint; 2], count: GLsizei, ty: GLenum, indices: *const GLvoid) {
    if end < start {
        return ctx.submit(Command::Error { error: GL_INVALID_VALUE });
    }
    ctx.draw_elements(mode, count, ty, indices)
}

/// The error a glMultiDraw call raises before drawing anything, in Mesa's order: the draw
/// count, each count, then the mode (and for glMultiDrawElements the index type).
unsafe fn multi_draw_error(mode: GLenum, counts: *const GLsizei, drawcount: GLsizei) -> Option<GLenum> {
    let negative = |i: usize| counts.add(i).read_unaligned() < 0;
    if drawcount < 0 || (!counts.is_null() && (0..drawcount as usize).any(negative)) {
        return Some(GL_INVALID_VALUE);
    }
    Mode::from_gl(mode).is_none().then_some(GL_INVALID_ENUM)
}

/// glMultiDrawArrays (GL 1.4): glDrawArrays for each of the `drawcount` ranges, which a list
/// records as those draws.
pub(super) unsafe fn multi_draw_arrays(ctx: &mut Context, mode: GLenum, first: *const GLint, count: *const GLsizei, drawcount: GLsizei) {
    if ctx.refuse_inside_begin_end() {
        return;
    }
    if let Some(error) = multi_draw_error(mode, count, drawcount) {
        return ctx.submit(Command::Error { error });
    }
    if first.is_null() || count.is_null() {
        return null_arrays("glMultiDrawArrays");
    }
    for i in 0..drawcount as usize {
        ctx.draw_arrays(mode, first.add(i).read_unaligned(), count.add(i).read_unaligned());
    }
}

/// glMultiDrawElements (GL 1.4): glDrawElements for each of the `drawcount` index lists.
pub(super) unsafe fn multi_draw_elements(ctx: &mut Context, mode: GLenum, count: *const GLsizei, ty: GLenum, indices: *const *const GLvoid, drawcount: GLsizei) {
    if ctx.refuse_inside_begin_end() {
        return;
    }
    let bad_type = !matches!(ty, GL_UNSIGNED_BYTE | GL_UNSIGNED_SHORT | GL_UNSIGNED_INT);
    if let Some(error) = multi_draw_error(mode, count, drawcount).or(bad_type.then_some(GL_INVALID_ENUM)) {
        return ctx.submit(Command::Error { error });
    }
    if count.is_null() || indices.is_null() {
        return null_arrays("glMultiDrawElements");
    }
    for i in 0..drawcount as usize {
        ctx.draw_elements(mode, count.add(i).read_unaligned(), ty, indices.add(i).read_unaligned());
    }
}

/// GL leaves a glMultiDraw call with NULL arrays undefined (Mesa crashes): glint draws nothing
/// and says so once.
fn null_arrays(call: &str) {
    crate::gl::report_once(&format!("{call} was given a NULL array: nothing is drawn"));
}
