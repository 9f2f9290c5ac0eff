//! GL state: everything a context remembers between calls, the error flag, and the derivation
//! of the vertex and primitive stages from that state (done once per state change).

pub mod accum;
pub mod arrays;
pub mod attrib;
pub mod caps;
pub mod command;
pub mod draw_pixels;
pub mod eval;
pub mod fog;
pub mod fragment;
pub mod get;
pub mod immediate;
pub mod lighting;
pub mod lists;
pub mod matrix;
pub mod pixel_formats;
pub mod pixels;
pub mod polygon;
pub mod raster_pos;
pub mod select;
pub mod state;
pub mod texture;
pub mod user_clip;

use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{DepthFunc, FragmentOps, Framebuffer, PixelRect, Rasterizer};
use crate::vertex::assemble::Mode;
use crate::vertex::draw::{CullFace, DrawState, PrimitiveStages, ShadeModel, ViewportTransform};
use crate::vertex::fragment::{FragmentPrograms, FragmentStages};
use crate::vertex::layout::MAX_TEXTURE_SETS;
use crate::vertex::lighting::{LightingPlan, LightingState};
use crate::vertex::normals::NormalTransform;
use crate::vertex::transform::{ColorStage, ExtraOutputs, VertexPlan};
use crate::vertex::{ClipVertices, ObjectVertex};
use caps::Caps;
use glam::{Vec3, Vec4};
use matrix::Matrices;

/// The attributes glVertex copies into each vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub normal: Vec3,
    pub texcoord: Vec4,
    pub edge_flag: bool,
}

impl CurrentAttribs {
    /// The vertex glVertex(position) emits.
    #[inline(always)]
    pub fn vertex_at(&self, position: Vec4) -> ObjectVertex {
        ObjectVertex { position, normal: self.normal, color: self.color, texcoord: self.texcoord, edge_flag: self.edge_flag }
    }
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        CurrentAttribs { color: Vec4::ONE, normal: Vec3::Z, texcoord: Vec4::W, edge_flag: true }
    }
}

/// State that only glGet reads back (glint draws the same whatever its value).
#[derive(Clone, Debug, PartialEq)]
pub struct Hints {
    pub perspective_correction: GLenum,
    pub point_smooth: GLenum,
    pub line_smooth: GLenum,
    pub polygon_smooth: GLenum,
    pub fog: GLenum,
    pub phong: GLenum,
}

impl Default for Hints {
    fn default() -> Self {
        Hints {
            perspective_correction: GL_DONT_CARE,
            point_smooth: GL_DONT_CARE,
            line_smooth: GL_DONT_CARE,
            polygon_smooth: GL_DONT_CARE,
            fog: GL_DONT_CARE,
            phong: GL_DONT_CARE,
        }
    }
}

/// The fixed-function state set by the simple state calls.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderState {
    pub viewport: [i32; 4],
    pub depth_range: [f64; 2],
    pub clear_color: [f32; 4],
    pub clear_depth: f64,
    pub clear_stencil: i32,
    pub depth_func: GLenum,
    pub depth_mask: bool,
    pub color_mask: [bool; 4],
    pub cull_face: GLenum,
    pub front_face: GLenum,
    pub shade_model: GLenum,
    pub line_width: f32,
    pub point_size: f32,
    pub scissor: [i32; 4],
    pub hints: Hints,
    /// glDrawBuffer and glReadBuffer: glint has one colour buffer, so these only remember.
    pub draw_buffer: GLenum,
    pub read_buffer: GLenum,
}

impl RenderState {
    fn new(width: i32, height: i32) -> Self {
        RenderState {
            viewport: [0, 0, width, height],
            depth_range: [0.0, 1.0],
            clear_color: [0.0; 4],
            clear_depth: 1.0,
            clear_stencil: 0,
            depth_func: GL_LESS,
            depth_mask: true,
            color_mask: [true; 4],
            cull_face: GL_BACK,
            front_face: GL_CCW,
            shade_model: GL_SMOOTH,
            line_width: 1.0,
            point_size: 1.0,
            scissor: [0, 0, width, height],
            hints: Hints::default(),
            draw_buffer: GL_FRONT,
            read_buffer: GL_FRONT,
        }
    }
}

/// A glBegin in progress.
#[derive(Debug)]
pub struct Batch {
    pub mode: Mode,
    pub vertices: Vec<ObjectVertex>,
}

/// The stages derived from state; rebuilt lazily after any state change.
struct Plans {
    vertex: VertexPlan,
    draw: DrawState,
}

/// One GL context with its framebuffer.
pub struct Context {
    error: GLenum,
    pub matrices: Matrices,
    pub state: RenderState,
    pub caps: Caps,
    pub current: CurrentAttribs,
    pub lighting: LightingState,
    pub fragment: fragment::FragmentState,
    pub fog: fog::FogParams,
    /// glPolygonStipple's pattern (all ones initially).
    pub polygon_stipple: crate::raster::StipplePattern,
    /// glPolygonMode, glPolygonOffset and glLineStipple.
    pub polygon: polygon::PolygonState,
    /// glClipPlane's planes, in eye coordinates.
    pub eye_clip_planes: [Vec4; crate::vertex::user_clip::MAX_USER_PLANES],
    pub pixel_store: pixels::PixelStore,
    /// The client-side arrays glEnableClientState turned on (vertex arrays come with them).
    pub client_arrays: state::ClientArrays,
    /// Where each vertex array lives (glVertexPointer and friends).
    pub arrays: arrays::VertexArrays,
    /// The current raster position (glRasterPos).
    pub raster: raster_pos::RasterPos,
    /// glPixelTransfer and glPixelZoom.
    pub pixel_transfer: draw_pixels::PixelTransfer,
    /// Display lists and the one being compiled.
    pub lists: lists::DisplayLists,
    /// glPushAttrib's and glPushClientAttrib's stacks.
    pub attrib_stacks: attrib::AttribStacks,
    batch: Option<Batch>,
    /// glMaterial calls inside the open glBegin/glEnd.
    material_segments: Vec<lighting::MaterialSegment>,
    /// Vertices kept between batches so that immediate mode allocates nothing in steady state.
    spare_vertices: Vec<ObjectVertex>,
    clip_vertices: ClipVertices,
    plans: Option<Plans>,
    /// The last fragment stages planned and their programs (kept across state changes).
    fragment_programs: Option<(FragmentStages, FragmentPrograms)>,
    pub framebuffer: Framebuffer,
    rasterizer: Rasterizer,
    stages: PrimitiveStages,
    /// GL_RENDER, GL_SELECT or GL_FEEDBACK, with the selection and feedback state.
    pub render_modes: select::RenderModes,
    pub accum: accum::AccumBuffer,
    pub evaluators: eval::Evaluators,
    /// Texture objects and unit 0's bindings and environment.
    pub textures: texture::TextureState,
}

impl Context {
    /// A context with GL's initial state and a `width` x `height` framebuffer.
    pub fn new(width: usize, height: usize) -> Self {
        Context {
            error: GL_NO_ERROR,
            matrices: Matrices::default(),
            state: RenderState::new(width as i32, height as i32),
            caps: Caps::default(),
            current: CurrentAttribs::default(),
            lighting: LightingState::default(),
            fragment: fragment::FragmentState::default(),
            fog: fog::FogParams::default(),
            polygon_stipple: [u32::MAX; 32],
            polygon: polygon::PolygonState::default(),
            eye_clip_planes: [Vec4::ZERO; crate::vertex::user_clip::MAX_USER_PLANES],
            pixel_store: pixels::PixelStore::default(),
            client_arrays: state::ClientArrays::default(),
            arrays: arrays::VertexArrays::default(),
            raster: raster_pos::RasterPos::default(),
            pixel_transfer: draw_pixels::PixelTransfer::default(),
            lists: lists::DisplayLists::default(),
            attrib_stacks: attrib::AttribStacks::default(),
            batch: None,
            material_segments: Vec::new(),
            spare_vertices: Vec::new(),
            clip_vertices: ClipVertices::default(),
            plans: None,
            fragment_programs: None,
            framebuffer: Framebuffer::new(width, height),
            rasterizer: Rasterizer::new(),
            stages: PrimitiveStages::default(),
            render_modes: select::RenderModes::default(),
            accum: accum::AccumBuffer::default(),
            evaluators: eval::Evaluators::default(),
            textures: texture::TextureState::default(),
        }
    }

    /// Records `error` unless an earlier one is still unread (GL keeps the first).
    pub fn record_error(&mut self, error: GLenum) {
        if self.error == GL_NO_ERROR {
            self.error = error;
        }
    }

    /// glGetError: returns and clears the recorded error. Between glBegin and glEnd it is itself
    /// an invalid call: it records GL_INVALID_OPERATION and returns 0, as Mesa does.
    pub fn take_error(&mut self) -> GLenum {
        if self.refuse_inside_begin_end() {
            return GL_NO_ERROR;
        }
        std::mem::replace(&mut self.error, GL_NO_ERROR)
    }

    /// Whether a glBegin is open.
    pub fn in_begin_end(&self) -> bool {
        self.batch.is_some()
    }

    /// For calls GL forbids between glBegin and glEnd: records GL_INVALID_OPERATION and returns
    /// true when inside one, so the caller can return at once.
    pub fn refuse_inside_begin_end(&mut self) -> bool {
        if self.in_begin_end() {
            self.record_error(GL_INVALID_OPERATION);
            return true;
        }
        false
    }

    /// Forgets the derived stages; the next draw rebuilds them from state.
    pub fn invalidate(&mut self) {
        self.plans = None;
    }

    /// Gives the framebuffer a new size (a resized window). The viewport is the caller's business,
    /// as in GL.
    pub fn resize(&mut self, width: usize, height: usize) {
        self.framebuffer.resize(width, height);
    }

    fn build_plans(&mut self) -> Plans {
        let modelview = *self.matrices.modelview.top();
        let projection = *self.matrices.projection.top();
        let lighting = self.caps.is_on(GL_LIGHTING);
        let phong = self.state.shade_model == GL_PHONG_WIN;
        let color = match (lighting, phong) {
            (false, _) => ColorStage::PassThrough,
            (true, false) => ColorStage::PerVertex(LightingPlan::new(&self.lighting, &self.light_enables())),
            (true, true) => ColorStage::PerPixel(LightingPlan::new(&self.lighting, &self.light_enables())),
        };
        let normals = NormalTransform::new(&modelview, self.caps.is_on(GL_NORMALIZE), self.caps.is_on(GL_RESCALE_NORMAL));
        let extra = ExtraOutputs { texture_sets: self.texture_sets(), fog: self.fog_enabled() };
        let vertex = VertexPlan::new(modelview, projection, normals, color, self.texture_matrices(), extra);
        let layout = vertex.layout;
        let texturing = self.texturing_stage(layout.texcoords[0]);
        let programs = self.fragment_programs(FragmentStages::new(&vertex.color, &layout).with_texturing(texturing));
        let ops = self.fragment_ops(layout.fog);
        let draw = DrawState {
            polygon_ops: FragmentOps { polygon_stipple: self.polygon_stipple_pattern(), ..ops },
            viewport: self.viewport_transform(),
            cull: self.cull_mode(),
            front_face_ccw: self.state.front_face == GL_CCW,
            shade: ShadeModel::new(self.state.shade_model == GL_FLAT, &layout),
            layout,
            ops,
            line_width: self.state.line_width,
            point_size: self.state.point_size,
            programs,
            user_clip: self.user_clip_planes(),
            polygon_modes: self.polygon_modes(),
            offset: self.polygon_offset_stage(),
            line_stipple: self.line_stipple(),
        };
        Plans { vertex, draw }
    }

    /// The texture units whose coordinates the vertex stages carry: those that texture (an
    /// enabled target with a complete texture; glint has unit 0 alone until glActiveTexture).
    fn texture_sets(&self) -> u8 {
        self.texturing_enabled() as u8
    }

    /// The texture matrix of each unit, `None` where it is the identity.
    fn texture_matrices(&self) -> [Option<glam::Mat4>; MAX_TEXTURE_SETS] {
        let unit0 = *self.matrices.texture.top();
        std::array::from_fn(|unit| (unit == 0 && unit0 != glam::Mat4::IDENTITY).then_some(unit0))
    }

    /// The programs of `stages`: the last plan's when its stages were the same, so that a state
    /// change that keeps the fragment stages keeps the framebuffer states made for them.
    fn fragment_programs(&mut self, stages: FragmentStages) -> FragmentPrograms {
        if let Some((last, programs)) = &self.fragment_programs {
            if *last == stages {
                return programs.clone();
            }
        }
        let programs = stages.programs();
        self.fragment_programs = Some((stages, programs.clone()));
        programs
    }

    fn viewport_transform(&self) -> ViewportTransform {
        let [x, y, w, h] = self.state.viewport;
        let [n, f] = self.state.depth_range;
        ViewportTransform::new(x, y, w, h, n, f)
    }

    fn cull_mode(&self) -> Option<CullFace> {
        if !self.caps.is_on(GL_CULL_FACE) {
            return None;
        }
        Some(match self.state.cull_face {
            GL_FRONT => CullFace::Front,
            GL_BACK => CullFace::Back,
            _ => CullFace::FrontAndBack,
        })
    }

    /// The scissor box as a pixel rectangle, when the scissor test is on.
    pub fn scissor_rect(&self) -> Option<PixelRect> {
        self.caps.is_on(GL_SCISSOR_TEST).then(|| {
            let [x, y, w, h] = self.state.scissor;
            PixelRect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }
        })
    }

    /// The per-fragment operations; the fog coordinate, when fog is on, is varying `fog`.
    fn fragment_ops(&self, fog: Option<usize>) -> FragmentOps {
        FragmentOps {
            depth_test: self.caps.is_on(GL_DEPTH_TEST).then(|| depth_func(self.state.depth_func)),
            depth_write: self.state.depth_mask,
            color_mask: self.state.color_mask,
            scissor: self.scissor_rect(),
            fog: fog.map(|coordinate| self.fog.stage(coordinate)),
            ..self.fragment_test_ops()
        }
    }

    /// Runs a finished batch through the vertex and primitive stages into the framebuffer.
    fn draw_batch(&mut self, mode: Mode, vertices: &[ObjectVertex]) {
        if self.render_modes.mode() != select::RenderMode::Render {
            return self.select_or_feedback_batch(mode, vertices);
        }
        if self.has_material_segments() {
            return self.draw_batch_with_material_segments(mode, vertices);
        }
        if self.plans.is_none() {
            self.plans = Some(self.build_plans());
        }
        let Some(plans) = self.plans.as_ref() else { return };
        plans.vertex.run(vertices, &mut self.clip_vertices);
        self.stages.capture_edge_flags(&plans.draw, vertices.iter().map(|v| v.edge_flag));
        let mut target = crate::vertex::draw::Target { fb: &mut self.framebuffer, raster: &mut self.rasterizer };
        self.stages.draw(mode, self.clip_vertices.as_slice(), &plans.draw, &mut target);
    }
}

/// The rasterizer's depth comparison for a GL depth function (validated on entry).
fn depth_func(func: GLenum) -> DepthFunc {
    match func {
        GL_NEVER => DepthFunc::Never,
        GL_LESS => DepthFunc::Less,
        GL_EQUAL => DepthFunc::Equal,
        GL_LEQUAL => DepthFunc::LessEqual,
        GL_GREATER => DepthFunc::Greater,
        GL_NOTEQUAL => DepthFunc::NotEqual,
        GL_GEQUAL => DepthFunc::GreaterEqual,
        _ => DepthFunc::Always,
    }
}
