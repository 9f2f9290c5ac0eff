//! Render modes: glRenderMode, selection (glSelectBuffer and the name stack) and feedback
//! (glFeedbackBuffer, glPassThrough). In GL_SELECT and GL_FEEDBACK a finished batch runs the
//! vertex stages and the primitive walk of [`crate::vertex::feedback`] instead of the rasterizer.
//!
//! Where GL leaves details open, glint does what Mesa does (OSMesa is the reference): hit depths
//! are the window z times (float)(2^32 - 1) truncated through a 64-bit integer, so a depth of
//! exactly 1.0 wraps to 0; name-stack calls outside GL_SELECT are ignored without an error; and
//! entering a mode whose buffer was never given records GL_INVALID_OPERATION but still switches.

use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::get::Values;
use crate::vertex::assemble::{Mode, Part};
use crate::vertex::feedback::{walk, FeedbackVertex, PrimitiveSink, WalkState, WindowVertex};
use crate::vertex::draw::{DrawState, ShadeModel};
use crate::vertex::ObjectVertex;
use glam::Vec4;

/// GL_MAX_NAME_STACK_DEPTH.
pub const MAX_NAME_STACK_DEPTH: usize = 64;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum RenderMode {
    #[default]
    Render,
    Select,
    Feedback,
}

impl RenderMode {
    fn from_gl(mode: GLenum) -> Option<RenderMode> {
        match mode {
            GL_RENDER => Some(RenderMode::Render),
            GL_SELECT => Some(RenderMode::Select),
            GL_FEEDBACK => Some(RenderMode::Feedback),
            _ => None,
        }
    }

    fn to_gl(self) -> GLenum {
        match self {
            RenderMode::Render => GL_RENDER,
            RenderMode::Select => GL_SELECT,
            RenderMode::Feedback => GL_FEEDBACK,
        }
    }
}

/// An array the application owns and GL writes into later (as glSelectBuffer and
/// glFeedbackBuffer specify). Writes past its length are counted, not made.
#[derive(Debug)]
struct ClientArray<T> {
    ptr: *mut T,
    len: usize,
    /// How many values have been produced since the mode was entered (may exceed `len`).
    count: usize,
}

// SAFETY: the pointer is only written from GL calls on the context's thread; GL makes keeping
// the array valid while the mode is active the application's contract.
unsafe impl<T> Send for ClientArray<T> {}

impl<T: Copy> ClientArray<T> {
    fn empty() -> Self {
        ClientArray { ptr: std::ptr::null_mut(), len: 0, count: 0 }
    }

    fn push(&mut self, value: T) {
        if self.count < self.len && !self.ptr.is_null() {
            // SAFETY: count < len, and the application promised `len` writable values.
            unsafe { self.ptr.add(self.count).write_unaligned(value) };
        }
        self.count += 1;
    }

    fn overflowed(&self) -> bool {
        self.count > self.len
    }
}

/// The values per vertex of each glFeedbackBuffer type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct FeedbackType {
    gl: GLenum,
    z: bool,
    w: bool,
    color: bool,
    texture: bool,
}

impl FeedbackType {
    fn from_gl(gl: GLenum) -> Option<FeedbackType> {
        let (z, w, color, texture) = match gl {
            GL_2D => (false, false, false, false),
            GL_3D => (true, false, false, false),
            GL_3D_COLOR => (true, false, true, false),
            GL_3D_COLOR_TEXTURE => (true, false, true, true),
            GL_4D_COLOR_TEXTURE => (true, true, true, true),
            _ => return None,
        };
        Some(FeedbackType { gl, z, w, color, texture })
    }
}

/// What the selection and feedback modes remember.
#[derive(Debug)]
pub struct RenderModes {
    mode: RenderMode,
    select: ClientArray<u32>,
    hits: i32,
    /// The least and greatest window z since the last hit record, when anything was hit.
    hit_range: Option<(f32, f32)>,
    names: Vec<u32>,
    feedback: ClientArray<f32>,
    feedback_type: FeedbackType,
    /// Scratch for the vertices of a batch.
    vertices: Vec<FeedbackVertex>,
}

impl Default for RenderModes {
    fn default() -> Self {
        RenderModes {
            mode: RenderMode::Render,
            select: ClientArray::empty(),
            hits: 0,
            hit_range: None,
            names: Vec::with_capacity(MAX_NAME_STACK_DEPTH),
            feedback: ClientArray::empty(),
            feedback_type: FeedbackType { gl: GL_2D, z: false, w: false, color: false, texture: false },
            vertices: Vec::new(),
        }
    }
}

/// A window depth in [0, 1] as a hit record stores it. Mesa multiplies by (float)0xFFFFFFFF
/// (= 2^32) in single precision and converts through a 64-bit integer (what x86-64 C does for a
/// float to unsigned conversion), so 1.0 becomes 2^32 and wraps to 0 (measured on OSMesa 22.3.6).
fn hit_depth(z: f32) -> u32 {
    let scaled = u32::MAX as f32 * z;
    scaled as i64 as u32
}

impl RenderModes {
    pub fn mode(&self) -> RenderMode {
        self.mode
    }

    fn record_depth(&mut self, z: f32) {
        let (lo, hi) = self.hit_range.unwrap_or((1.0, 0.0));
        self.hit_range = Some((lo.min(z), hi.max(z)));
    }

    /// Writes the hit record of the name stack as it stands, if anything was hit since the last.
    fn write_hit_record(&mut self) {
        let Some((lo, hi)) = self.hit_range.take() else { return };
        self.select.push(self.names.len() as u32);
        self.select.push(hit_depth(lo));
        self.select.push(hit_depth(hi));
        for i in 0..self.names.len() {
            let name = self.names[i];
            self.select.push(name);
        }
        self.hits += 1;
    }

    fn feedback_vertex(&mut self, v: &WindowVertex) {
        let t = self.feedback_type;
        let fb = &mut self.feedback;
        fb.push(v.window.x);
        fb.push(v.window.y);
        if t.z {
            fb.push(v.window.z);
        }
        if t.w {
            fb.push(v.window.w);
        }
        if t.color {
            v.color.to_array().into_iter().for_each(|c| fb.push(c));
        }
        if t.texture {
            v.texcoord.to_array().into_iter().for_each(|c| fb.push(c));
        }
    }

    fn token(&mut self, token: GLenum) {
        self.feedback.push(token as f32);
    }
}

/// Selection: every vertex of every primitive that survives clipping and culling is a hit.
struct SelectSink<'a>(&'a mut RenderModes);

impl PrimitiveSink for SelectSink<'_> {
    fn point(&mut self, v: &WindowVertex) {
        self.0.record_depth(v.window.z);
    }
    fn line(&mut self, v: [&WindowVertex; 2]) {
        v.iter().for_each(|x| self.0.record_depth(x.window.z));
    }
    fn triangle(&mut self, v: [&WindowVertex; 3]) {
        v.iter().for_each(|x| self.0.record_depth(x.window.z));
    }
}

struct FeedbackSink<'a>(&'a mut RenderModes);

impl PrimitiveSink for FeedbackSink<'_> {
    fn point(&mut self, v: &WindowVertex) {
        self.0.token(GL_POINT_TOKEN);
        self.0.feedback_vertex(v);
    }
    fn line(&mut self, v: [&WindowVertex; 2]) {
        self.0.token(GL_LINE_TOKEN);
        v.iter().for_each(|x| self.0.feedback_vertex(x));
    }
    fn triangle(&mut self, v: [&WindowVertex; 3]) {
        self.0.token(GL_POLYGON_TOKEN);
        self.0.feedback.push(3.0);
        v.iter().for_each(|x| self.0.feedback_vertex(x));
    }
}

impl Context {
    /// glRenderMode: leaves the current mode (returning its hit or value count, -1 after an
    /// overflow, 0 from GL_RENDER) and enters `mode`.
    pub fn render_mode(&mut self, mode: GLenum) -> i32 {
        if self.refuse_inside_begin_end() {
            return 0;
        }
        let Some(new) = RenderMode::from_gl(mode) else {
            self.record_error(GL_INVALID_ENUM);
            return 0;
        };
        let modes = &mut self.render_modes;
        let result = match modes.mode {
            RenderMode::Render => 0,
            RenderMode::Select => {
                modes.write_hit_record();
                let result = if modes.select.overflowed() { -1 } else { modes.hits };
                modes.select.count = 0;
                modes.hits = 0;
                modes.names.clear();
                modes.hit_range = None;
                result
            }
            RenderMode::Feedback => {
                let result = if modes.feedback.overflowed() { -1 } else { modes.feedback.count as i32 };
                modes.feedback.count = 0;
                result
            }
        };
        let missing_buffer = match new {
            RenderMode::Render => false,
            RenderMode::Select => modes.select.len == 0,
            RenderMode::Feedback => modes.feedback.len == 0,
        };
        modes.mode = new;
        if missing_buffer {
            self.record_error(GL_INVALID_OPERATION);
        }
        result
    }

    /// glSelectBuffer.
    ///
    /// # Safety
    /// `buffer` must stay valid for `size` values while selection mode uses it.
    pub unsafe fn select_buffer(&mut self, size: i32, buffer: *mut u32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if size < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        if self.render_modes.mode == RenderMode::Select {
            return self.record_error(GL_INVALID_OPERATION);
        }
        let modes = &mut self.render_modes;
        modes.select = ClientArray { ptr: buffer, len: size as usize, count: 0 };
        modes.hit_range = None;
    }

    /// glFeedbackBuffer.
    ///
    /// # Safety
    /// `buffer` must stay valid for `size` values while feedback mode uses it.
    pub unsafe fn feedback_buffer(&mut self, size: i32, ty: GLenum, buffer: *mut f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if self.render_modes.mode == RenderMode::Feedback {
            return self.record_error(GL_INVALID_OPERATION);
        }
        if size < 0 || (buffer.is_null() && size > 0) {
            return self.record_error(GL_INVALID_VALUE);
        }
        let Some(feedback_type) = FeedbackType::from_gl(ty) else {
            return self.record_error(GL_INVALID_ENUM);
        };
        let modes = &mut self.render_modes;
        modes.feedback = ClientArray { ptr: buffer, len: size as usize, count: 0 };
        modes.feedback_type = feedback_type;
    }

    /// glPassThrough: a marker in the feedback buffer; ignored in the other modes.
    pub fn pass_through(&mut self, token: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if self.render_modes.mode == RenderMode::Feedback {
            self.render_modes.token(GL_PASS_THROUGH_TOKEN);
            self.render_modes.feedback.push(token);
        }
    }

    /// Whether a name-stack call should act: only in selection mode, and never between glBegin
    /// and glEnd (GL_INVALID_OPERATION).
    fn name_stack_call_allowed(&mut self) -> bool {
        if self.render_modes.mode != RenderMode::Select {
            return false;
        }
        !self.refuse_inside_begin_end()
    }

    pub fn init_names(&mut self) {
        if self.name_stack_call_allowed() {
            self.render_modes.write_hit_record();
            self.render_modes.names.clear();
        }
    }

    pub fn load_name(&mut self, name: u32) {
        if !self.name_stack_call_allowed() {
            return;
        }
        if self.render_modes.names.is_empty() {
            return self.record_error(GL_INVALID_OPERATION);
        }
        self.render_modes.write_hit_record();
        if let Some(top) = self.render_modes.names.last_mut() {
            *top = name;
        }
    }

    pub fn push_name(&mut self, name: u32) {
        if !self.name_stack_call_allowed() {
            return;
        }
        if self.render_modes.names.len() >= MAX_NAME_STACK_DEPTH {
            return self.record_error(GL_STACK_OVERFLOW);
        }
        self.render_modes.write_hit_record();
        self.render_modes.names.push(name);
    }

    pub fn pop_name(&mut self) {
        if !self.name_stack_call_allowed() {
            return;
        }
        if self.render_modes.names.is_empty() {
            return self.record_error(GL_STACK_UNDERFLOW);
        }
        self.render_modes.write_hit_record();
        self.render_modes.names.pop();
    }

    /// The glGet values of the render-mode state.
    pub fn get_selection(&self, pname: GLenum) -> Option<Values> {
        let modes = &self.render_modes;
        Some(match pname {
            GL_RENDER_MODE => Values::ints(&[modes.mode.to_gl() as i32]),
            GL_NAME_STACK_DEPTH => Values::ints(&[modes.names.len() as i32]),
            GL_SELECTION_BUFFER_SIZE => Values::ints(&[modes.select.len as i32]),
            GL_FEEDBACK_BUFFER_SIZE => Values::ints(&[modes.feedback.len as i32]),
            GL_FEEDBACK_BUFFER_TYPE => Values::ints(&[modes.feedback_type.gl as i32]),
            _ => return None,
        })
    }

    /// A finished batch in GL_SELECT or GL_FEEDBACK mode, through the vertex stages as when
    /// drawing (in `self.clip_vertices`): the primitive walk into the hit state or the feedback
    /// buffer.
    pub(super) fn select_or_feedback_batch(&mut self, mode: Mode, part: Part, vertices: &[ObjectVertex], draw: &DrawState) {
        let layout = &draw.layout;
        let state = WalkState {
            viewport: draw.viewport,
            cull: draw.cull,
            front_face_ccw: draw.front_face_ccw,
            flat: draw.shade != ShadeModel::Smooth,
            two_sided: layout.two_sided(),
        };
        let color_at = |attrs: &[f32], at: usize| Vec4::from_slice(&attrs[at..at + 4]);
        let modes = &mut self.render_modes;
        modes.vertices.clear();
        modes.vertices.extend(self.clip_vertices.as_slice().iter().zip(vertices).map(|(cv, ov)| {
            let front = layout.primary.map_or(ov.color, |at| color_at(&cv.attrs, at));
            let back = layout.back.map_or(front, |back| color_at(&cv.attrs, back.primary));
            FeedbackVertex { clip: cv.clip, colors: [front, back], texcoord: ov.texcoord }
        }));
        let verts = std::mem::take(&mut modes.vertices);
        match modes.mode {
            RenderMode::Select => walk(mode, part, &verts, &state, &mut SelectSink(modes)),
            RenderMode::Feedback => walk(mode, part, &verts, &state, &mut FeedbackSink(modes)),
            RenderMode::Render => {}
        }
        modes.vertices = verts;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hit_depths_match_mesa_including_the_wrap_at_one() {
        // Measured on OSMesa 22.3.6 (c_tests/select_pick.c): z 0.5 -> 2^31, z 1.0 -> 0.
        assert_eq!(hit_depth(0.0), 0);
        assert_eq!(hit_depth(0.5), 2_147_483_648);
        assert_eq!(hit_depth(1.0), 0);
    }

    #[test]
    fn name_stack_is_ignored_outside_selection_mode() {
        let mut c = Context::new(8, 8);
        c.push_name(3);
        assert_eq!(c.get_selection(GL_NAME_STACK_DEPTH).map(|v| v.data[0]), Some(0.0));
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }

    #[test]
    fn selection_counts_hits_and_reports_overflow() {
        let mut buffer = [0u32; 4];
        let mut c = Context::new(8, 8);
        unsafe { c.select_buffer(4, buffer.as_mut_ptr()) };
        c.render_mode(GL_SELECT);
        c.init_names();
        c.push_name(7);
        c.render_modes.record_depth(0.5);
        c.load_name(8);
        c.render_modes.record_depth(0.25);
        assert_eq!(c.render_mode(GL_RENDER), -1);
        assert_eq!(buffer, [1, 2_147_483_648, 2_147_483_648, 7]);
    }
}
