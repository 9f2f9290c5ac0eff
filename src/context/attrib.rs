//! glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib.
//!
//! A push copies the state structs the attribute groups live in; a pop puts back, group by group,
//! only what the pushed mask named. Each group is one entry of [`SERVER_GROUPS`]: the fields it
//! restores and the capabilities (glEnable flags) that belong to it besides GL_ENABLE_BIT.
//! New state joins a group by adding its struct to [`ServerSnapshot`] (if it is not in one
//! already) and a line to that group's restore function.

use super::arrays::VertexArrays;
use super::caps::Caps;
use super::draw_pixels::PixelTransfer;
use super::eval::Grid;
use super::plans::Derived;
use super::polygon::PolygonState;
use super::raster_pos::RasterPos;
use super::matrix::MatrixMode;
use super::pixels::PixelStore;
use super::state::ClientArrays;
use super::{Context, CurrentAttribs, RenderState};
use crate::gl::enums::*;
use crate::gl::types::{GLbitfield, GLenum, GLuint};
use super::fog::FogParams;
use super::texture::TextureSnapshot;
use super::fragment::FragmentState;
use crate::raster::StipplePattern;
use super::lighting::LightingState;
use crate::vertex::user_clip::MAX_USER_PLANES;
use glam::Vec4;

/// GL_MAX_ATTRIB_STACK_DEPTH and GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (Mesa's values too).
pub const MAX_ATTRIB_STACK_DEPTH: usize = 16;

/// The server state glPushAttrib can save.
#[derive(Clone, Debug)]
struct ServerSnapshot {
    state: RenderState,
    caps: Caps,
    current: CurrentAttribs,
    lighting: LightingState,
    fragment: FragmentState,
    fog: FogParams,
    polygon_stipple: StipplePattern,
    eye_clip_planes: [Vec4; MAX_USER_PLANES],
    matrix_mode: MatrixMode,
    list_base: GLuint,
    polygon: PolygonState,
    raster: RasterPos,
    pixel_transfer: PixelTransfer,
    accum_clear_value: [f32; 4],
    eval_grids: [Grid; 2],
    textures: TextureSnapshot,
    points: super::points::PointParams,
}

/// The client state glPushClientAttrib can save.
#[derive(Clone, Debug)]
struct ClientSnapshot {
    pixel_store: PixelStore,
    client_arrays: ClientArrays,
    arrays: VertexArrays,
}

#[derive(Debug)]
struct Frame<T> {
    mask: GLbitfield,
    saved: T,
}

/// Both attribute stacks.
#[derive(Debug, Default)]
pub struct AttribStacks {
    server: Vec<Frame<ServerSnapshot>>,
    client: Vec<Frame<ClientSnapshot>>,
}

impl AttribStacks {
    pub fn server_depth(&self) -> usize {
        self.server.len()
    }

    pub fn client_depth(&self) -> usize {
        self.client.len()
    }
}

/// One attribute group: its bit, the capabilities it saves, and how it restores its fields.
struct Group {
    bit: GLbitfield,
    caps: &'static [GLenum],
    restore: fn(&mut Context, &ServerSnapshot),
}

const LIGHT_CAPS: &[GLenum] = &[
    GL_LIGHTING, GL_COLOR_MATERIAL, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4, GL_LIGHT5, GL_LIGHT6, GL_LIGHT7,
];
const CLIP_PLANE_CAPS: &[GLenum] =
    &[GL_NORMALIZE, GL_RESCALE_NORMAL, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5];
const POLYGON_CAPS: &[GLenum] =
    &[GL_CULL_FACE, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL, GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT];
const EVAL_CAPS: &[GLenum] = &[
    GL_AUTO_NORMAL,
    GL_MAP1_COLOR_4, GL_MAP1_INDEX, GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3, GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4,
    GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL, GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4, GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4,
];
const COLOR_BUFFER_CAPS: &[GLenum] = &[GL_ALPHA_TEST, GL_BLEND, GL_DITHER, GL_COLOR_LOGIC_OP, GL_INDEX_LOGIC_OP];

/// The groups of GL 1.3's table 6.x that glint keeps state for. GL_ENABLE_BIT restores every
/// capability; the others restore their own fields and the capabilities listed with them.
const SERVER_GROUPS: &[Group] = &[
    Group { bit: GL_CURRENT_BIT, caps: &[], restore: restore_current },
    Group { bit: GL_POINT_BIT, caps: &[GL_POINT_SMOOTH, GL_POINT_SPRITE], restore: restore_point },
    Group { bit: GL_LINE_BIT, caps: &[GL_LINE_SMOOTH, GL_LINE_STIPPLE], restore: restore_line },
    Group { bit: GL_POLYGON_BIT, caps: POLYGON_CAPS, restore: restore_polygon },
    Group { bit: GL_LIGHTING_BIT, caps: LIGHT_CAPS, restore: restore_lighting },
    Group { bit: GL_POLYGON_STIPPLE_BIT, caps: &[], restore: |c, s| c.polygon_stipple = s.polygon_stipple },
    Group { bit: GL_FOG_BIT, caps: &[GL_FOG, GL_COLOR_SUM], restore: |c, s| c.fog = s.fog.clone() },
    Group { bit: GL_DEPTH_BUFFER_BIT, caps: &[GL_DEPTH_TEST], restore: restore_depth_buffer },
    Group { bit: GL_STENCIL_BUFFER_BIT, caps: &[GL_STENCIL_TEST], restore: restore_stencil_buffer },
    Group { bit: GL_VIEWPORT_BIT, caps: &[], restore: restore_viewport },
    Group { bit: GL_TRANSFORM_BIT, caps: CLIP_PLANE_CAPS, restore: restore_transform },
    Group { bit: GL_ENABLE_BIT, caps: &[], restore: |c, s| c.caps = s.caps.clone() },
    Group { bit: GL_COLOR_BUFFER_BIT, caps: COLOR_BUFFER_CAPS, restore: restore_color_buffer },
    Group { bit: GL_HINT_BIT, caps: &[], restore: |c, s| c.state.hints = s.state.hints.clone() },
    Group { bit: GL_LIST_BIT, caps: &[], restore: |c, s| c.lists.base = s.list_base },
    Group { bit: GL_SCISSOR_BIT, caps: &[GL_SCISSOR_TEST], restore: |c, s| c.state.scissor = s.state.scissor },
    Group { bit: GL_PIXEL_MODE_BIT, caps: &[], restore: restore_pixel_mode },
    Group { bit: GL_EVAL_BIT, caps: EVAL_CAPS, restore: restore_eval },
    Group { bit: GL_TEXTURE_BIT, caps: &[], restore: restore_texture },
    Group { bit: GL_ACCUM_BUFFER_BIT, caps: &[], restore: |c, s| c.accum.clear_value = s.accum_clear_value },
    Group { bit: GL_MULTISAMPLE_BIT, caps: &[GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE], restore: |_, _| {} },
];

/// The current values, edge flag included, and the raster position with its colour and validity.
fn restore_current(c: &mut Context, s: &ServerSnapshot) {
    c.current = s.current;
    c.raster = s.raster;
}

fn restore_line(c: &mut Context, s: &ServerSnapshot) {
    c.state.line_width = s.state.line_width;
    c.polygon.line_stipple_pattern = s.polygon.line_stipple_pattern;
    c.polygon.line_stipple_repeat = s.polygon.line_stipple_repeat;
}

fn restore_polygon(c: &mut Context, s: &ServerSnapshot) {
    c.state.cull_face = s.state.cull_face;
    c.state.front_face = s.state.front_face;
    let (to, from) = (&mut c.polygon, &s.polygon);
    to.front_mode = from.front_mode;
    to.back_mode = from.back_mode;
    to.offset_factor = from.offset_factor;
    to.offset_units = from.offset_units;
}

/// The grids and (as caps) the map enables and GL_AUTO_NORMAL. The maps' control points,
/// orders and domains belong to no attribute group (GL 1.5 table 6.27 gives them "-"; Mesa,
/// measured with c_tests/attrib_more.c, keeps the map defined inside the push).
fn restore_pixel_mode(c: &mut Context, s: &ServerSnapshot) {
    c.pixel_transfer = s.pixel_transfer;
    c.state.read_buffer = s.state.read_buffer;
}

fn restore_eval(c: &mut Context, s: &ServerSnapshot) {
    c.evaluators.grids = s.eval_grids;
}

fn restore_lighting(c: &mut Context, s: &ServerSnapshot) {
    c.lighting = s.lighting.clone();
    c.state.shade_model = s.state.shade_model;
}

fn restore_depth_buffer(c: &mut Context, s: &ServerSnapshot) {
    c.state.depth_func = s.state.depth_func;
    c.state.clear_depth = s.state.clear_depth;
    c.state.depth_mask = s.state.depth_mask;
}

fn restore_stencil_buffer(c: &mut Context, s: &ServerSnapshot) {
    let (to, from) = (&mut c.fragment, &s.fragment);
    to.stencil_func = from.stencil_func;
    to.stencil_ref = from.stencil_ref;
    to.stencil_value_mask = from.stencil_value_mask;
    to.stencil_write_mask = from.stencil_write_mask;
    to.stencil_fail = from.stencil_fail;
    to.stencil_depth_fail = from.stencil_depth_fail;
    to.stencil_depth_pass = from.stencil_depth_pass;
    c.state.clear_stencil = s.state.clear_stencil;
}

fn restore_transform(c: &mut Context, s: &ServerSnapshot) {
    c.matrices.mode = s.matrix_mode;
    c.eye_clip_planes = s.eye_clip_planes;
}

fn restore_point(c: &mut Context, s: &ServerSnapshot) {
    c.state.point_size = s.state.point_size;
    c.points = s.points.clone();
}

fn restore_viewport(c: &mut Context, s: &ServerSnapshot) {
    c.state.viewport = s.state.viewport;
    c.state.depth_range = s.state.depth_range;
}

/// Every unit's texture state and enables (`caps.rs`'s unit capabilities), and the active unit.
fn restore_texture(c: &mut Context, s: &ServerSnapshot) {
    c.textures.restore(&s.textures);
    c.caps.units = s.caps.units;
}

fn restore_color_buffer(c: &mut Context, s: &ServerSnapshot) {
    c.state.clear_color = s.state.clear_color;
    c.state.draw_buffer = s.state.draw_buffer;
    c.state.color_mask = s.state.color_mask;
    let (to, from) = (&mut c.fragment, &s.fragment);
    to.blend_src = from.blend_src;
    to.blend_dst = from.blend_dst;
    to.blend_src_alpha = from.blend_src_alpha;
    to.blend_dst_alpha = from.blend_dst_alpha;
    to.blend_equation = from.blend_equation;
    to.blend_color = from.blend_color;
    to.alpha_func = from.alpha_func;
    to.alpha_ref = from.alpha_ref;
    to.logic_op = from.logic_op;
}

impl Context {
    pub fn push_attrib(&mut self, mask: GLbitfield) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if self.attrib_stacks.server.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.record_error(GL_STACK_OVERFLOW);
        }
        let saved = ServerSnapshot {
            state: self.state.clone(),
            caps: self.caps.clone(),
            current: self.current,
            lighting: self.lighting.clone(),
            fragment: self.fragment.clone(),
            fog: self.fog.clone(),
            polygon_stipple: self.polygon_stipple,
            eye_clip_planes: self.eye_clip_planes,
            matrix_mode: self.matrices.mode,
            list_base: self.lists.base,
            polygon: self.polygon.clone(),
            raster: self.raster,
            pixel_transfer: self.pixel_transfer,
            accum_clear_value: self.accum.clear_value,
            eval_grids: self.evaluators.grids,
            textures: self.textures.snapshot(),
            points: self.points.clone(),
        };
        self.attrib_stacks.server.push(Frame { mask, saved });
    }

    pub fn pop_attrib(&mut self) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(Frame { mask, saved }) = self.attrib_stacks.server.pop() else {
            return self.record_error(GL_STACK_UNDERFLOW);
        };
        for group in SERVER_GROUPS.iter().filter(|g| mask & g.bit != 0) {
            for &cap in group.caps {
                self.caps.set(cap, saved.caps.is_on(cap), 0);
            }
            (group.restore)(self, &saved);
        }
        self.invalidate(Derived::All);
    }

    pub fn push_client_attrib(&mut self, mask: GLbitfield) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if self.attrib_stacks.client.len() >= MAX_ATTRIB_STACK_DEPTH {
            return self.record_error(GL_STACK_OVERFLOW);
        }
        let saved = ClientSnapshot { pixel_store: self.pixel_store, client_arrays: self.client_arrays, arrays: self.arrays };
        self.attrib_stacks.client.push(Frame { mask, saved });
    }

    pub fn pop_client_attrib(&mut self) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(Frame { mask, saved }) = self.attrib_stacks.client.pop() else {
            return self.record_error(GL_STACK_UNDERFLOW);
        };
        if mask & GL_CLIENT_PIXEL_STORE_BIT != 0 {
            self.pixel_store = saved.pixel_store;
        }
        if mask & GL_CLIENT_VERTEX_ARRAY_BIT != 0 {
            self.client_arrays = saved.client_arrays;
            self.arrays = saved.arrays;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_are_distinct_bits() {
        let mut seen = 0;
        for g in SERVER_GROUPS {
            assert_eq!(g.bit.count_ones(), 1);
            assert_eq!(seen & g.bit, 0, "0x{:X} twice", g.bit);
            seen |= g.bit;
        }
    }

    #[test]
    fn pop_restores_only_the_pushed_groups() {
        let mut c = Context::new(8, 8);
        c.push_attrib(GL_DEPTH_BUFFER_BIT);
        c.set_capability(GL_DEPTH_TEST, true);
        c.depth_func(GL_GREATER);
        c.set_capability(GL_CULL_FACE, true);
        c.pop_attrib();
        assert!(!c.caps.is_on(GL_DEPTH_TEST));
        assert_eq!(c.state.depth_func, GL_LESS);
        assert!(c.caps.is_on(GL_CULL_FACE), "not in GL_DEPTH_BUFFER_BIT");
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }

    #[test]
    fn newer_state_returns_with_its_group() {
        let mut c = Context::new(8, 8);
        c.push_attrib(GL_POLYGON_BIT | GL_LINE_BIT | GL_PIXEL_MODE_BIT | GL_ACCUM_BUFFER_BIT | GL_EVAL_BIT);
        c.polygon_mode(GL_FRONT_AND_BACK, GL_LINE);
        c.polygon_offset(2.0, 3.0);
        c.line_stipple_pattern(4, 0x0F0F);
        c.pixel_zoom(2.0, -1.0);
        c.clear_accum([0.5; 4]);
        c.map_grid(1, [7, 9], [0.0, 0.0], [2.0, 2.0]);
        let read = |_: usize| 1.0f32;
        let points = super::super::eval::ControlPoints { read: &read, stride: [3, 0], order: [2, 1], domain: [0.0, 1.0, 0.0, 1.0] };
        c.map(super::super::eval::read_map(GL_MAP1_VERTEX_3, &points));
        c.set_capability(GL_AUTO_NORMAL, true);
        c.pop_attrib();
        assert_eq!(c.polygon, super::super::polygon::PolygonState::default());
        assert_eq!(c.pixel_transfer, PixelTransfer::default());
        assert_eq!(c.accum.clear_value, [0.0; 4]);
        let initial = super::super::eval::Evaluators::default();
        assert_eq!(c.evaluators.grids, initial.grids, "the grids return");
        assert_ne!(c.evaluators, initial, "the map stays");
        assert!(!c.caps.is_on(GL_AUTO_NORMAL));
    }

    /// GL 1.4's table 6.10 (Mesa 22.3 restores neither; README).
    #[test]
    fn color_sum_and_fog_source_return_with_their_groups() {
        let mut c = Context::new(8, 8);
        for group in [GL_FOG_BIT, GL_ENABLE_BIT] {
            c.push_attrib(group);
            c.set_capability(GL_COLOR_SUM, true);
            c.fog(GL_FOG_COORDINATE_SOURCE, &[GL_FOG_COORDINATE as f32]);
            c.pop_attrib();
            assert!(!c.caps.is_on(GL_COLOR_SUM), "0x{group:X}");
            let source = if group == GL_FOG_BIT { GL_FRAGMENT_DEPTH } else { GL_FOG_COORDINATE };
            assert_eq!(c.fog.coord_source, source, "0x{group:X}");
            c.fog(GL_FOG_COORDINATE_SOURCE, &[GL_FRAGMENT_DEPTH as f32]);
        }
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }

    #[test]
    fn client_vertex_array_bit_restores_pointers() {
        let mut c = Context::new(8, 8);
        c.push_client_attrib(GL_CLIENT_VERTEX_ARRAY_BIT);
        c.array_pointer(super::super::arrays::ArrayKind::Vertex, 2, GL_SHORT, 8, 16 as *const std::ffi::c_void);
        c.pop_client_attrib();
        assert_eq!(c.arrays, VertexArrays::default());
    }

    #[test]
    fn stack_limits() {
        let mut c = Context::new(8, 8);
        c.pop_attrib();
        assert_eq!(c.take_error(), GL_STACK_UNDERFLOW);
        for _ in 0..MAX_ATTRIB_STACK_DEPTH {
            c.push_attrib(GL_ALL_ATTRIB_BITS);
        }
        assert_eq!(c.take_error(), GL_NO_ERROR);
        c.push_attrib(GL_ALL_ATTRIB_BITS);
        assert_eq!(c.take_error(), GL_STACK_OVERFLOW);
        assert_eq!(c.attrib_stacks.server_depth(), MAX_ATTRIB_STACK_DEPTH);
    }
}
