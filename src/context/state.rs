//! The simple state calls: enables, viewport, depth, masks, faces, shading, sizes, hints (the
//! matrix calls are in `matrix.rs`).
//! Each validates its arguments as GL does and has no effect when it records an error.

use super::plans::Derived;
use super::Context;
use crate::gl::report_once;
use crate::raster::clamp01;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::caps::Caps;

/// GL_MAX_VIEWPORT_DIMS: the largest viewport glint accepts in each direction.
pub const MAX_VIEWPORT_DIM: i32 = 16384;

impl Context {
    pub fn set_capability(&mut self, cap: GLenum, on: bool) {
        if self.refuse_inside_begin_end() {
            return;
        }
        // The client arrays' names are capabilities too, in Mesa's compatibility contexts.
        if self.client_arrays.set(cap, on, self.arrays.client_active) {
            return;
        }
        if !self.caps.set(cap, on, self.textures.active) {
            return self.record_error(GL_INVALID_ENUM);
        }
        if on && !Caps::is_drawn(cap) {
            report_once(&format!("capability {} is accepted but not drawn yet", crate::gl::enums::name(cap)));
        }
        if cap == GL_COLOR_MATERIAL {
            self.color_material_changed();
        }
        self.invalidate(Derived::by_capability(cap));
    }

    pub fn is_enabled(&mut self, cap: GLenum) -> bool {
        if self.refuse_inside_begin_end() {
            return false;
        }
        if let Some(on) = self.client_arrays.get(cap, self.arrays.client_active) {
            return on;
        }
        match self.caps.get(cap, self.textures.active) {
            Some(on) => on,
            None => {
                self.record_error(GL_INVALID_ENUM);
                false
            }
        }
    }

    pub fn set_client_state(&mut self, array: GLenum, on: bool) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !self.client_arrays.set(array, on, self.arrays.client_active) {
            self.record_error(GL_INVALID_ENUM);
        }
    }

    pub fn viewport(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        self.state.viewport = [x, y, width.min(MAX_VIEWPORT_DIM), height.min(MAX_VIEWPORT_DIM)];
        self.invalidate(Derived::DrawState);
    }

    pub fn depth_range(&mut self, near: f64, far: f64) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.state.depth_range = [clamp01(near), clamp01(far)];
        self.invalidate(Derived::DrawState);
    }

    pub fn clear_color(&mut self, rgba: [f32; 4]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.state.clear_color = rgba.map(|c| clamp01(c as f64) as f32);
    }

    pub fn clear_depth(&mut self, depth: f64) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.state.clear_depth = clamp01(depth);
    }

    pub fn clear_stencil(&mut self, s: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.state.clear_stencil = s;
    }

    pub fn depth_func(&mut self, func: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !(GL_NEVER..=GL_ALWAYS).contains(&func) {
            return self.record_error(GL_INVALID_ENUM);
        }
        self.state.depth_func = func;
        self.invalidate(Derived::DrawState);
    }

    pub fn depth_mask(&mut self, on: bool) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.state.depth_mask = on;
        self.invalidate(Derived::DrawState);
    }

    pub fn color_mask(&mut self, mask: [bool; 4]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        self.state.color_mask = mask;
        self.invalidate(Derived::DrawState);
    }

    pub fn cull_face(&mut self, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !matches!(mode, GL_FRONT | GL_BACK | GL_FRONT_AND_BACK) {
            return self.record_error(GL_INVALID_ENUM);
        }
        self.state.cull_face = mode;
        self.invalidate(Derived::DrawState);
    }

    pub fn front_face(&mut self, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !matches!(mode, GL_CW | GL_CCW) {
            return self.record_error(GL_INVALID_ENUM);
        }
        self.state.front_face = mode;
        self.invalidate(Derived::DrawState);
    }

    pub fn shade_model(&mut self, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !matches!(mode, GL_FLAT | GL_SMOOTH | GL_PHONG_WIN) {
            return self.record_error(GL_INVALID_ENUM);
        }
        self.state.shade_model = mode;
        self.invalidate(Derived::All);
    }

    pub fn line_width(&mut self, width: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        // NaN is kept, as Mesa keeps it, and drawn as the smallest width.
        if width <= 0.0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        self.state.line_width = width;
        self.invalidate(Derived::DrawState);
    }

    pub fn point_size(&mut self, size: f32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if size <= 0.0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        self.state.point_size = size;
        // Attenuated sizes are the vertex stages' (point parameters).
        self.invalidate(if self.point_size_stage().is_some() { Derived::All } else { Derived::DrawState });
    }

    pub fn scissor(&mut self, x: i32, y: i32, width: i32, height: i32) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if width < 0 || height < 0 {
            return self.record_error(GL_INVALID_VALUE);
        }
        self.state.scissor = [x, y, width, height];
        self.invalidate(Derived::DrawState);
    }

    pub fn hint(&mut self, target: GLenum, mode: GLenum) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !matches!(mode, GL_FASTEST | GL_NICEST | GL_DONT_CARE) {
            return self.record_error(GL_INVALID_ENUM);
        }
        let hints = &mut self.state.hints;
        let slot = match target {
            GL_PERSPECTIVE_CORRECTION_HINT => &mut hints.perspective_correction,
            GL_POINT_SMOOTH_HINT => &mut hints.point_smooth,
            GL_LINE_SMOOTH_HINT => &mut hints.line_smooth,
            GL_POLYGON_SMOOTH_HINT => &mut hints.polygon_smooth,
            GL_FOG_HINT => &mut hints.fog,
            GL_PHONG_HINT_WIN => &mut hints.phong,
            GL_GENERATE_MIPMAP_HINT => &mut hints.generate_mipmap,
            _ => return self.record_error(GL_INVALID_ENUM),
        };
        *slot = mode;
    }

    /// glDrawBuffer (`for_drawing`) / glReadBuffer: every colour buffer name is accepted and
    /// remembered; glint draws to and reads from its one colour buffer whatever the name.
    pub fn set_color_buffer(&mut self, buffer: GLenum, for_drawing: bool) {
        if self.refuse_inside_begin_end() {
            return;
        }
        const NAMES: [GLenum; 9] =
            [GL_NONE, GL_FRONT, GL_BACK, GL_LEFT, GL_RIGHT, GL_FRONT_LEFT, GL_FRONT_RIGHT, GL_BACK_LEFT, GL_BACK_RIGHT];
        let valid = NAMES.contains(&buffer) || (for_drawing && buffer == GL_FRONT_AND_BACK);
        if !valid {
            return self.record_error(GL_INVALID_ENUM);
        }
        if for_drawing {
            self.state.draw_buffer = buffer;
        } else {
            self.state.read_buffer = buffer;
        }
    }

    /// glFlush and glFinish: everything queued is drawn before they return, so a program that
    /// times itself with glFinish measures the rasterization too.
    pub fn finish(&mut self) {
        if !self.refuse_inside_begin_end() {
            self.framebuffer.finish();
        }
    }
}

/// The client arrays, on or off: the five of GL 1.1 but texture coordinates, the two of GL 1.4
/// and each texture unit's texture-coordinate array.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ClientArrays {
    /// Bit `i`: `ARRAYS[i]`; bit 8 + `u`: unit `u`'s GL_TEXTURE_COORD_ARRAY.
    bits: u16,
}

impl ClientArrays {
    const ARRAYS: [GLenum; 7] = [
        GL_VERTEX_ARRAY,
        GL_NORMAL_ARRAY,
        GL_COLOR_ARRAY,
        GL_INDEX_ARRAY,
        GL_EDGE_FLAG_ARRAY,
        GL_SECONDARY_COLOR_ARRAY,
        GL_FOG_COORDINATE_ARRAY,
    ];

    /// The bit of `array`, GL_TEXTURE_COORD_ARRAY's being client-active unit `unit`'s.
    fn bit(array: GLenum, unit: usize) -> Option<u16> {
        if array == GL_TEXTURE_COORD_ARRAY {
            return Some(1 << (8 + unit));
        }
        Self::ARRAYS.iter().position(|&a| a == array).map(|i| 1 << i)
    }

    /// Sets `array` (unit `unit`'s, for texture coordinates); false when it is not a client array.
    pub fn set(&mut self, array: GLenum, on: bool, unit: usize) -> bool {
        let Some(bit) = Self::bit(array, unit) else { return false };
        if on { self.bits |= bit } else { self.bits &= !bit }
        true
    }

    pub fn get(&self, array: GLenum, unit: usize) -> Option<bool> {
        Self::bit(array, unit).map(|bit| self.bits & bit != 0)
    }
}
