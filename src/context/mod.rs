//! GL state: everything a context remembers between calls, by topic, and the error flag; the
//! stage plans derived from that state once per change are in `plans.rs`.

pub mod accum;
pub mod arrays;
pub mod attrib;
pub mod buffers;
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
pub mod plans;
pub mod points;
pub mod polygon;
pub mod queries;
pub mod raster_pos;
pub mod select;
pub mod state;
pub mod texture;
pub mod user_clip;

use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{Framebuffer, OutOfMemory, PixelRect};
use crate::vertex::assemble::{Mode, Part};
use crate::vertex::draw::PrimitiveStages;
use crate::vertex::{ClipVertices, MoreAttribs, ObjectVertex};
use caps::Caps;
use glam::{Vec3, Vec4};
use matrix::Matrices;

/// The attributes glVertex copies into each vertex.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentAttribs {
    pub color: Vec4,
    pub normal: Vec3,
    /// Each texture unit's coordinates.
    pub texcoords: [Vec4; texture::MAX_TEXTURE_UNITS],
    /// glSecondaryColor's red, green and blue (its alpha is always 1).
    pub secondary: [f32; 3],
    pub fog_coord: f32,
    pub edge_flag: bool,
}

impl CurrentAttribs {
    /// The vertex glVertex(position) emits.
    #[inline(always)]
    pub fn vertex_at(&self, position: Vec4) -> ObjectVertex {
        ObjectVertex { position, normal: self.normal, color: self.color, texcoord: self.texcoords[0], edge_flag: self.edge_flag }
    }

    /// What a vertex carries beside it.
    pub fn more(&self) -> MoreAttribs {
        MoreAttribs { texcoords: std::array::from_fn(|i| self.texcoords[i + 1]), secondary: self.secondary, fog_coord: self.fog_coord }
    }
}

impl Default for CurrentAttribs {
    fn default() -> Self {
        let initial = MoreAttribs::INITIAL;
        CurrentAttribs {
            color: Vec4::ONE,
            normal: Vec3::Z,
            texcoords: [Vec4::W; texture::MAX_TEXTURE_UNITS],
            secondary: initial.secondary,
            fog_coord: initial.fog_coord,
            edge_flag: true,
        }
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
    pub generate_mipmap: GLenum,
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
            generate_mipmap: GL_DONT_CARE,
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

/// A glBegin in progress: the vertices of the part of its primitive not drawn yet.
#[derive(Debug)]
pub struct Batch {
    pub mode: Mode,
    pub vertices: Vec<ObjectVertex>,
    /// What each vertex carries beside it, while `carries_more` (else empty).
    pub more: Vec<MoreAttribs>,
    pub carries_more: bool,
    pub part: Part,
    /// How many of `vertices` the part drawn before shares with this one: their clip
    /// vertices, computed then, are the first in `Context::clip_vertices`.
    pub carried: usize,
}

/// One GL context with its framebuffer.
pub struct Context {
    error: GLenum,
    pub matrices: Matrices,
    pub state: RenderState,
    pub caps: Caps,
    pub current: CurrentAttribs,
    pub lighting: lighting::LightingState,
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
    /// Where each vertex array lives (glVertexPointer and friends), and the buffer bindings.
    pub arrays: arrays::VertexArrays,
    /// Buffer objects (glGenBuffers, glBufferData...).
    pub buffers: buffers::BufferObjects,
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
    spare_more: Vec<MoreAttribs>,
    /// Whether a vertex's [`MoreAttribs`] may differ from their initial values: set for good
    /// by the first call or array that gives one, after which batches carry them per vertex.
    carry_more: bool,
    clip_vertices: ClipVertices,
    plans: plans::Plans,
    pub framebuffer: Framebuffer,
    stages: PrimitiveStages,
    /// GL_RENDER, GL_SELECT or GL_FEEDBACK, with the selection and feedback state.
    pub render_modes: select::RenderModes,
    pub accum: accum::AccumBuffer,
    pub evaluators: eval::Evaluators,
    /// Texture objects and unit 0's bindings and environment.
    pub textures: texture::TextureState,
    /// Occlusion queries.
    pub queries: queries::Queries,
    /// glPointParameter's state.
    pub points: points::PointParams,
}

impl Context {
    /// A context with GL's initial state and a `width` x `height` framebuffer, of a size known
    /// to be small (tests, glint's own scenes).
    pub fn new(width: usize, height: usize) -> Self {
        Self::try_new(width, height).expect("a small framebuffer")
    }

    /// A context with GL's initial state and the `width` x `height` framebuffer a program asked
    /// for, or [`OutOfMemory`] when the machine cannot give its pixels.
    pub fn try_new(width: usize, height: usize) -> Result<Self, OutOfMemory> {
        Ok(Context {
            error: GL_NO_ERROR,
            matrices: Matrices::default(),
            state: RenderState::new(width as i32, height as i32),
            caps: Caps::default(),
            current: CurrentAttribs::default(),
            lighting: lighting::LightingState::default(),
            fragment: fragment::FragmentState::default(),
            fog: fog::FogParams::default(),
            polygon_stipple: [u32::MAX; 32],
            polygon: polygon::PolygonState::default(),
            eye_clip_planes: [Vec4::ZERO; crate::vertex::user_clip::MAX_USER_PLANES],
            pixel_store: pixels::PixelStore::default(),
            client_arrays: state::ClientArrays::default(),
            arrays: arrays::VertexArrays::default(),
            buffers: buffers::BufferObjects::default(),
            raster: raster_pos::RasterPos::default(),
            pixel_transfer: draw_pixels::PixelTransfer::default(),
            lists: lists::DisplayLists::default(),
            attrib_stacks: attrib::AttribStacks::default(),
            batch: None,
            material_segments: Vec::new(),
            spare_vertices: Vec::new(),
            spare_more: Vec::new(),
            carry_more: false,
            clip_vertices: ClipVertices::default(),
            plans: plans::Plans::default(),
            framebuffer: Framebuffer::try_new(width, height)?,
            stages: PrimitiveStages::default(),
            render_modes: select::RenderModes::default(),
            accum: accum::AccumBuffer::default(),
            evaluators: eval::Evaluators::default(),
            textures: texture::TextureState::default(),
            queries: queries::Queries::default(),
            points: points::PointParams::default(),
        })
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

    /// Whether a call GL forbids between glBegin and glEnd is made there, to be refused: it
    /// then reads none of the program's memory, also while a list is compiled and executed
    /// (Mesa refuses it at compile time there). glutBitmapString between glBegin and glEnd
    /// leaves the unpack state as the program had it (its glPixelStorei calls are refused
    /// too), which its glyphs do not fit.
    pub fn refuses_here(&self) -> bool {
        self.in_begin_end()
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

    /// Gives the framebuffer a new size (a resized window), or keeps it as it was when the
    /// memory cannot be had. The viewport is the caller's business, as in GL.
    pub fn resize(&mut self, width: usize, height: usize) -> Result<(), OutOfMemory> {
        self.framebuffer.try_resize(width, height)
    }

    /// The scissor box as a pixel rectangle, when the scissor test is on.
    pub fn scissor_rect(&self) -> Option<PixelRect> {
        self.caps.is_on(GL_SCISSOR_TEST).then(|| {
            let [x, y, w, h] = self.state.scissor;
            PixelRect { x0: x, y0: y, x1: x.saturating_add(w), y1: y.saturating_add(h) }
        })
    }
}
