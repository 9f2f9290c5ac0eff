//! Every GL call that a display list records, declared once.
//!
//! The `commands!` table below names each recordable call with its fields and the context method
//! that carries it out. From it come the [`Command`] enum (what a display list stores) and
//! [`Command::execute`] (what both immediate mode and list playback run). An exported `glFoo`
//! only converts its C arguments into a `Command` and hands it to [`Context::submit`], which
//! records it while a list is being compiled and executes it otherwise (or both, under
//! GL_COMPILE_AND_EXECUTE). So a call's immediate form and its recorded form are one piece of
//! code and cannot drift apart.
//!
//! Arguments given by pointer are read when the call is made, as GL says (a list keeps the
//! values, not the pointer). Argument errors are raised when the command executes, which is when
//! GL raises them for a compiled call too.
//!
//! To make a new call recordable: add a line to the table, and make its entry point
//! `submit(Command::Name { .. })`. Calls GL never records (glGet*, glReadPixels, glPixelStore,
//! glFinish, list management, client state...) keep calling the context directly. The vertex
//! array draws (glArrayElement, glDrawArrays, glDrawElements) have no line of their own: GL
//! compiles them as the glColor/glNormal/glTexCoord/glEdgeFlag/glVertex calls they stand for,
//! with the array data read at compile time, and so does glint (see context::arrays).

use super::draw_pixels::{BitmapImage, PixelImage};
use super::eval::NewMap;
use super::Context;
use crate::gl::types::{GLbitfield, GLenum, GLuint};
use glam::{Mat4, Vec3, Vec4};
use std::sync::Arc;

/// Up to four float parameters of a glLight/glLightModel/glMaterial call, already converted.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    values: [f32; 4],
    len: u8,
}

impl Params {
    pub fn new(values: &[f32]) -> Params {
        let mut p = Params::default();
        for (slot, &v) in p.values.iter_mut().zip(values) {
            *slot = v;
            p.len += 1;
        }
        p
    }

    pub fn as_slice(&self) -> &[f32] {
        &self.values[..self.len as usize]
    }
}

/// glCallLists' names as offsets from the list base (converted from the C type when the call is
/// made), or the error that the call raises when it executes.
pub type ListOffsets = Result<Arc<[GLuint]>, GLenum>;

macro_rules! commands {
    ($( $(#[$doc:meta])* $name:ident { $($field:ident : $ty:ty),* $(,)? } => |$ctx:ident| $body:expr; )*) => {
        /// One recordable GL call with its arguments.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Command {
            $( $(#[$doc])* $name { $($field: $ty),* }, )*
        }

        impl Command {
            /// Carries out the call on `ctx`. Always inlined: an entry point builds one known
            /// variant, so the match folds away and immediate mode pays nothing for it.
            #[inline(always)]
            pub fn execute(self, ctx: &mut Context) {
                match self {
                    $( Command::$name { $($field),* } => { let $ctx = ctx; $body; } )*
                }
            }
        }
    };
}

commands! {
    // Immediate mode
    Begin { mode: GLenum } => |c| c.begin(mode);
    End {} => |c| c.end();
    Vertex { position: Vec4 } => |c| c.vertex(position);
    Color { rgba: Vec4 } => |c| c.color(rgba);
    Normal { normal: Vec3 } => |c| c.normal(normal);
    TexCoord { coords: Vec4 } => |c| c.texcoord(coords);
    Rect { x1: f32, y1: f32, x2: f32, y2: f32 } => |c| c.rect(x1, y1, x2, y2);

    // Matrices
    MatrixMode { mode: GLenum } => |c| c.matrix_mode(mode);
    LoadMatrix { m: Mat4 } => |c| c.load_matrix(m);
    MultMatrix { m: Mat4 } => |c| c.mult_matrix(m);
    Translate { v: Vec3 } => |c| c.translate(v);
    Scale { v: Vec3 } => |c| c.scale(v);
    Rotate { degrees: f32, axis: Vec3 } => |c| c.rotate(degrees, axis);
    /// glFrustum: left, right, bottom, top, near, far.
    Frustum { planes: [f64; 6] } => |c| { let [l, r, b, t, n, f] = planes; c.frustum(l, r, b, t, n, f) };
    /// glOrtho: left, right, bottom, top, near, far.
    Ortho { planes: [f64; 6] } => |c| { let [l, r, b, t, n, f] = planes; c.ortho(l, r, b, t, n, f) };
    PushMatrix {} => |c| c.push_matrix();
    PopMatrix {} => |c| c.pop_matrix();

    // State
    /// glEnable (`on`) and glDisable.
    SetCapability { cap: GLenum, on: bool } => |c| c.set_capability(cap, on);
    Viewport { x: i32, y: i32, width: i32, height: i32 } => |c| c.viewport(x, y, width, height);
    DepthRange { near: f64, far: f64 } => |c| c.depth_range(near, far);
    ClearColor { rgba: [f32; 4] } => |c| c.clear_color(rgba);
    ClearDepth { depth: f64 } => |c| c.clear_depth(depth);
    ClearStencil { s: i32 } => |c| c.clear_stencil(s);
    Clear { mask: GLbitfield } => |c| c.clear(mask);
    DepthFunc { func: GLenum } => |c| c.depth_func(func);
    DepthMask { on: bool } => |c| c.depth_mask(on);
    ColorMask { mask: [bool; 4] } => |c| c.color_mask(mask);
    CullFace { mode: GLenum } => |c| c.cull_face(mode);
    FrontFace { mode: GLenum } => |c| c.front_face(mode);
    ShadeModel { mode: GLenum } => |c| c.shade_model(mode);
    LineWidth { width: f32 } => |c| c.line_width(width);
    PointSize { size: f32 } => |c| c.point_size(size);
    Scissor { x: i32, y: i32, width: i32, height: i32 } => |c| c.scissor(x, y, width, height);
    Hint { target: GLenum, mode: GLenum } => |c| c.hint(target, mode);
    /// glDrawBuffer (`for_drawing`) and glReadBuffer.
    SelectBuffer { buffer: GLenum, for_drawing: bool } => |c| c.select_buffer_name(buffer, for_drawing);

    // Lighting
    Light { light: GLenum, pname: GLenum, params: Params } => |c| c.light(light, pname, params.as_slice());
    LightModel { pname: GLenum, params: Params } => |c| c.light_model(pname, params.as_slice());
    Material { face: GLenum, pname: GLenum, params: Params } => |c| c.material(face, pname, params.as_slice());
    ColorMaterial { face: GLenum, mode: GLenum } => |c| c.color_material(face, mode);

    // Per-fragment operations, fog, clip planes, polygon stipple
    BlendFunc { src: GLenum, dst: GLenum } => |c| c.blend_func(src, dst);
    BlendEquation { mode: GLenum } => |c| c.blend_equation(mode);
    BlendColor { rgba: [f32; 4] } => |c| c.blend_color(rgba);
    AlphaFunc { func: GLenum, reference: f32 } => |c| c.alpha_func(func, reference);
    StencilFunc { func: GLenum, reference: i32, mask: GLuint } => |c| c.stencil_func(func, reference, mask);
    StencilOp { fail: GLenum, zfail: GLenum, zpass: GLenum } => |c| c.stencil_op(fail, zfail, zpass);
    StencilMask { mask: GLuint } => |c| c.stencil_mask(mask);
    LogicOp { opcode: GLenum } => |c| c.logic_op(opcode);
    Fog { pname: GLenum, params: Params } => |c| c.fog(pname, params.as_slice());
    ClipPlane { plane: GLenum, equation: [f64; 4] } => |c| c.clip_plane(plane, equation);
    /// The 32x32 pattern as glPolygonStipple's 128 bytes (unpacked when the call is made).
    PolygonStipple { mask: Arc<[u8; 128]> } => |c| c.polygon_stipple(&mask[..]);
    PolygonMode { face: GLenum, mode: GLenum } => |c| c.polygon_mode(face, mode);
    PolygonOffset { factor: f32, units: f32 } => |c| c.polygon_offset(factor, units);
    LineStipple { factor: i32, pattern: u16 } => |c| c.line_stipple_pattern(factor, pattern);
    EdgeFlag { flag: bool } => |c| c.edge_flag(flag);

    // Raster position and pixel rectangles (images are read from client memory when the call
    // is made, under the unpack state of that moment)
    RasterPos { position: Vec4 } => |c| c.set_raster_pos(position);
    Bitmap { image: BitmapImage } => |c| c.bitmap(image);
    DrawPixels { image: PixelImage } => |c| c.draw_pixels(image);
    CopyPixels { x: i32, y: i32, width: i32, height: i32, ty: GLenum } => |c| c.copy_pixels(x, y, width, height, ty);
    PixelZoom { x: f32, y: f32 } => |c| c.pixel_zoom(x, y);
    PixelTransfer { pname: GLenum, value: f32 } => |c| c.set_pixel_transfer(pname, value);

    // Accumulation buffer, selection and feedback, evaluators
    Accum { op: GLenum, value: f32 } => |c| c.accum(op, value);
    ClearAccum { rgba: [f32; 4] } => |c| c.clear_accum(rgba);
    PassThrough { token: f32 } => |c| c.pass_through(token);
    InitNames {} => |c| c.init_names();
    LoadName { name: GLuint } => |c| c.load_name(name);
    PushName { name: GLuint } => |c| c.push_name(name);
    PopName {} => |c| c.pop_name();
    /// glMap1 and glMap2, with the control points copied when the call is made.
    Map { map: NewMap } => |c| c.map(map);
    EvalCoord1 { u: f32 } => |c| c.eval_coord1(u);
    EvalCoord2 { u: f32, v: f32 } => |c| c.eval_coord2(u, v);
    /// glMapGrid1 (`dims` 0) and glMapGrid2 (`dims` 1).
    MapGrid { dims: usize, n: [i32; 2], from: [f32; 2], to: [f32; 2] } => |c| c.map_grid(dims, n, from, to);
    EvalMesh1 { mode: GLenum, i1: i32, i2: i32 } => |c| c.eval_mesh1(mode, i1, i2);
    EvalMesh2 { mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32 } => |c| c.eval_mesh2(mode, i1, i2, j1, j2);
    EvalPoint1 { i: i32 } => |c| c.eval_point1(i);
    EvalPoint2 { i: i32, j: i32 } => |c| c.eval_point2(i, j);

    // Display lists and attribute stacks
    CallList { list: GLuint } => |c| c.call_list(list);
    CallLists { offsets: ListOffsets } => |c| c.call_lists(offsets);
    ListBase { base: GLuint } => |c| c.list_base(base);
    PushAttrib { mask: GLbitfield } => |c| c.push_attrib(mask);
    PopAttrib {} => |c| c.pop_attrib();

    /// An error found while converting a call's arguments, raised when the call executes (as GL
    /// raises a compiled call's errors).
    Error { error: GLenum } => |c| c.record_error(error);
}
