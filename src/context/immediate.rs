//! Immediate mode: glBegin, the per-vertex attribute calls, glVertex and glEnd.

use super::{Batch, Context};
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::assemble::{split_part, triangles, Mode, Part};
use crate::vertex::{MoreAttribs, ObjectVertex};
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
        self.open_batch(mode);
    }

    /// Opens a batch of `mode` (between glBegin and glEnd, or for an array draw).
    pub(super) fn open_batch(&mut self, mode: Mode) {
        let mut vertices = std::mem::take(&mut self.spare_vertices);
        vertices.clear();
        let mut more = std::mem::take(&mut self.spare_more);
        more.clear();
        let part = Part { first: true, last: false, triangles_before: 0 };
        self.batch = Some(Batch { mode, vertices, more, carries_more: self.carry_more, part, carried: 0 });
    }

    pub fn end(&mut self) {
        let Some(mut batch) = self.batch.take() else {
            return self.record_error(GL_INVALID_OPERATION);
        };
        batch.part.last = true;
        self.draw_batch(&batch, batch.vertices.len());
        self.spare_vertices = batch.vertices;
        self.spare_more = batch.more;
    }

    /// glVertex: emits a vertex with the current attributes. Outside glBegin/glEnd GL leaves the
    /// effect undefined; glint ignores it, as Mesa does.
    #[inline]
    pub fn vertex(&mut self, position: Vec4) {
        let Some(batch) = self.batch.as_mut() else { return };
        if batch.vertices.len() == batch.vertices.capacity() {
            // Out of line, so that the current attributes are read after it, straight into
            // the new vertex, rather than kept on the stack across a call.
            self.make_room();
        }
        let Some(batch) = self.batch.as_mut() else { return };
        batch.vertices.push(self.current.vertex_at(position));
        if batch.carries_more {
            batch.more.push(self.current.more());
        }
    }

    /// Adds a vertex to the open batch (an array draw's), with its [`MoreAttribs`] when it has
    /// them.
    #[inline]
    pub(super) fn push_vertex(&mut self, vertex: ObjectVertex, more: Option<MoreAttribs>) {
        let Some(batch) = self.batch.as_mut() else { return };
        if batch.vertices.len() == batch.vertices.capacity() {
            self.make_room();
        }
        if let Some(batch) = self.batch.as_mut() {
            batch.vertices.push(vertex);
            if batch.carries_more {
                batch.more.push(more.unwrap_or_else(|| self.current.more()));
            }
        }
    }

    /// From now on, batches carry [`MoreAttribs`] per vertex; the open one starts to, its
    /// vertices so far having had the initial values there.
    pub(super) fn start_carrying_more(&mut self) {
        if self.carry_more {
            return;
        }
        self.carry_more = true;
        if let Some(batch) = self.batch.as_mut() {
            batch.carries_more = true;
            batch.more.resize(batch.vertices.len(), MoreAttribs::INITIAL);
        }
    }

    /// Room for one more vertex in the open batch: more memory while it is short, and once it
    /// is long, its complete primitives drawn, so that a primitive of any length (a polygon of
    /// millions of vertices, a draw of INT_MAX elements) is drawn in bounded memory.
    #[cold]
    #[inline(never)]
    fn make_room(&mut self) {
        let Some(batch) = self.batch.as_mut() else { return };
        let len = batch.vertices.len();
        if len < PART_VERTICES {
            return batch.vertices.reserve(len.max(64));
        }
        let Some(mut batch) = self.batch.take() else { return };
        let split = split_part(batch.mode, len);
        self.draw_batch(&batch, split.drawn);
        self.clip_vertices.keep(split.kept());
        for (to, &from) in split.kept().iter().enumerate() {
            batch.vertices[to] = batch.vertices[from];
            if batch.carries_more {
                batch.more[to] = batch.more[from];
            }
        }
        batch.vertices.truncate(split.kept().len());
        batch.more.truncate(split.kept().len());
        batch.carried = split.kept().len();
        let triangles_before = batch.part.triangles_before + triangles(batch.mode, split.drawn).len();
        batch.part = Part { first: false, last: false, triangles_before };
        self.batch = Some(batch);
    }

    /// glVertex's fast path (see `abi::dispatch::try_with_context`): emits the vertex when it
    /// is executed, not recorded, and its batch has room; false, having done nothing, when not.
    /// Never panics and calls nothing.
    #[inline(always)]
    pub fn try_vertex(&mut self, position: Vec4) -> bool {
        if self.lists.is_compiling() {
            return false;
        }
        let Some(batch) = self.batch.as_mut().filter(|b| !b.carries_more) else { return false };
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

    /// glSecondaryColor3: red, green and blue of `rgba`.
    pub fn secondary_color(&mut self, rgba: Vec4) {
        self.start_carrying_more();
        self.current.secondary = rgba.truncate().to_array();
    }

    pub fn fog_coord(&mut self, coord: f32) {
        self.start_carrying_more();
        self.current.fog_coord = coord;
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
        self.current.texcoords[0] = texcoord;
    }

    /// glMultiTexCoord: the unit is `target`'s low three bits, as in Mesa (GL names no error
    /// for a target beyond the units, and Mesa records none).
    pub fn multi_tex_coord(&mut self, target: GLenum, coords: Vec4) {
        let unit = (target & 7) as usize;
        if unit != 0 {
            self.start_carrying_more();
        }
        self.current.texcoords[unit] = coords;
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

/// How many vertices a batch holds before its complete primitives are drawn: enough that
/// drawing a part costs little next to the vertices in it.
const PART_VERTICES: usize = 4096;
