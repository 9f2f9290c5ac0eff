//! Immediate mode: glBegin, the per-vertex attribute calls, glVertex and glEnd.

use super::{Batch, Context};
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::assemble::Mode;
use crate::vertex::ObjectVertex;
use glam::{Vec3, Vec4};

impl Context {
    pub fn begin(&mut self, mode: GLenum) {
        // A nested glBegin is GL_INVALID_OPERATION whatever its mode, as in Mesa.
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(mode) = Mode::from_gl(mode) else {
            return self.record_error(GL_INVALID_ENUM);
        };
        let mut vertices = std::mem::take(&mut self.spare_vertices);
        vertices.clear();
        self.batch = Some(Batch { mode, vertices });
    }

    pub fn end(&mut self) {
        let Some(batch) = self.batch.take() else {
            return self.record_error(GL_INVALID_OPERATION);
        };
        self.draw_batch(batch.mode, &batch.vertices);
        self.spare_vertices = batch.vertices;
    }

    /// glVertex: emits a vertex with the current attributes. Outside glBegin/glEnd GL leaves the
    /// effect undefined; glint ignores it, as Mesa does.
    #[inline]
    pub fn vertex(&mut self, position: Vec4) {
        let Some(batch) = self.batch.as_mut() else { return };
        let vertices = &mut batch.vertices;
        if vertices.len() == vertices.capacity() {
            // Out of line, so that the current attributes are read after it, straight into
            // the new vertex, rather than kept on the stack across a call.
            grow(vertices);
        }
        vertices.push(self.current.vertex_at(position));
    }

    /// glVertex's fast path (see `abi::dispatch::try_with_context`): emits the vertex when it
    /// is executed, not recorded, and its batch has room; false, having done nothing, when not.
    /// Never panics and calls nothing.
    #[inline(always)]
    pub fn try_vertex(&mut self, position: Vec4) -> bool {
        if self.lists.is_compiling() {
            return false;
        }
        let Some(batch) = self.batch.as_mut() else { return false };
        let vertices = &mut batch.vertices;
        let Some(slot) = vertices.spare_capacity_mut().first_mut() else { return false };
        slot.write(self.current.vertex_at(position));
        // SAFETY: the element past the end (within the capacity) was just written.
        unsafe { vertices.set_len(vertices.len() + 1) };
        true
    }

    /// glNormal's fast path (see [`Self::try_vertex`]).
    #[inline(always)]
    pub fn try_normal(&mut self, normal: Vec3) -> bool {
        if self.lists.is_compiling() {
            return false;
        }
        self.normal(normal);
        true
    }

    #[inline]
    pub fn color(&mut self, color: Vec4) {
        self.current.color = color;
        if self.caps.is_on(GL_COLOR_MATERIAL) {
            // The plan reads tracked colours from the vertex, so this needs no re-plan.
            self.lighting.track_color(color);
        }
    }

    #[inline]
    pub fn normal(&mut self, normal: Vec3) {
        self.current.normal = normal;
    }

    #[inline]
    pub fn texcoord(&mut self, texcoord: Vec4) {
        self.current.texcoord = texcoord;
    }

    /// glRect: a GL_POLYGON with corners (x1, y1) and (x2, y2), wound counter-clockwise when
    /// x1 < x2 and y1 < y2.
    pub fn rect(&mut self, x1: f32, y1: f32, x2: f32, y2: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.begin(GL_POLYGON);
        for (x, y) in [(x1, y1), (x2, y1), (x2, y2), (x1, y2)] {
            self.vertex(Vec4::new(x, y, 0.0, 1.0));
        }
        self.end();
    }
}

#[cold]
#[inline(never)]
fn grow(vertices: &mut Vec<ObjectVertex>) {
    vertices.reserve(vertices.len().max(64));
}
