//! What the vertex-array entry points need besides the context's own methods.

use crate::context::command::Command;
use crate::context::Context;
use crate::gl::enums::GL_INVALID_VALUE;
use crate::gl::types::*;

/// glDrawRangeElements (GL 1.2): the range is only a promise about the indices, so this draws
/// exactly what glDrawElements would, once the range itself is valid.
pub(super) unsafe fn draw_range_elements(ctx: &mut Context, mode: GLenum, [start, end]: [GLuint; 2], count: GLsizei, ty: GLenum, indices: *const GLvoid) {
    if end < start {
        return ctx.submit(Command::Error { error: GL_INVALID_VALUE });
    }
    ctx.draw_elements(mode, count, ty, indices)
}
