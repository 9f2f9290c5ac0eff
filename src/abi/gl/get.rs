//! What the query calls write back: glGet{Boolean,Integer,Float,Double}v and the other glGet
//! calls, glGetString and glGetPointerv. Each value converts to the C type asked for as GL
//! section 6.1.2 says ([`Values`]); a null output pointer makes the call write nothing.

use crate::abi::dispatch::{has_context, with_context};
use crate::context::get::Values;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::*;

/// A C type the glGet calls write.
pub(super) trait QueryType: Copy {
    /// Value `i` of a state answer.
    fn from_values(values: &Values, i: usize) -> Self;
    /// A float state value (glGetMap's control points and domains).
    fn from_float(value: f64) -> Self;
}

impl QueryType for GLboolean {
    fn from_values(values: &Values, i: usize) -> Self { values.to_bool(i) as GLboolean }
    fn from_float(value: f64) -> Self { (value != 0.0) as GLboolean }
}

impl QueryType for GLint {
    fn from_values(values: &Values, i: usize) -> Self { values.to_int(i) }
    fn from_float(value: f64) -> Self { value.round() as GLint }
}

impl QueryType for GLfloat {
    fn from_values(values: &Values, i: usize) -> Self { values.data[i] as f32 }
    fn from_float(value: f64) -> Self { value as f32 }
}

impl QueryType for GLdouble {
    fn from_values(values: &Values, i: usize) -> Self { values.data[i] }
    fn from_float(value: f64) -> Self { value }
}

/// glGet{Boolean,Integer,Float,Double}v: the value of `pname`; an unknown pname records
/// GL_INVALID_ENUM and writes nothing.
pub(super) unsafe fn write_state<T: QueryType>(ctx: &mut Context, pname: GLenum, out: *mut T) {
    if ctx.refuse_inside_begin_end() {
        return;
    }
    match ctx.get(pname) {
        None => ctx.record_error(GL_INVALID_ENUM),
        values => write_values(values, out),
    }
}

/// Writes a state answer (the context has recorded the error when there is none).
pub(super) unsafe fn write_values<T: QueryType>(values: Option<Values>, out: *mut T) {
    if let (Some(values), false) = (values, out.is_null()) {
        for i in 0..values.len {
            out.add(i).write_unaligned(T::from_values(&values, i));
        }
    }
}

/// Writes float state values of any number (glGetMap's).
pub(super) unsafe fn write_floats<T: QueryType>(values: Option<Vec<f64>>, out: *mut T) {
    if let (Some(values), false) = (values, out.is_null()) {
        for (i, v) in values.into_iter().enumerate() {
            out.add(i).write_unaligned(T::from_float(v));
        }
    }
}

/// Copies an answer of a fixed size as it is (glGetClipPlane's equation, glGetPolygonStipple's
/// bytes).
pub(super) unsafe fn write_array<T: Copy, const N: usize>(values: Option<[T; N]>, out: *mut T) {
    if let (Some(values), false) = (values, out.is_null()) {
        std::ptr::write_unaligned(out as *mut [T; N], values);
    }
}

/// glGetPointerv: the pointer a client array was given.
pub(super) unsafe fn write_pointer(ctx: &mut Context, pname: GLenum, out: *mut *mut GLvoid) {
    match ctx.array_pointer_value(pname) {
        None => ctx.record_error(GL_INVALID_ENUM),
        Some(_) if out.is_null() => {}
        Some(p) => out.write_unaligned(p as *mut GLvoid),
    }
}

/// glGetBufferPointerv: the mapped pointer (the context has recorded the error when there is
/// none).
pub(super) unsafe fn write_buffer_pointer(pointer: Option<*mut GLvoid>, out: *mut *mut GLvoid) {
    if let (Some(pointer), false) = (pointer, out.is_null()) {
        out.write_unaligned(pointer);
    }
}

/// What glGetString answers. The extensions are those whose every call and enum glint has:
/// the GL 1.2-1.5 ones Mesa lists that glint draws, the older ones they build on, and glint's
/// own per-pixel lighting.
const VENDOR: &[u8] = b"glint\0";
const RENDERER: &[u8] = b"glint CPU rasterizer\0";
const VERSION: &[u8] = b"1.5 glint 0.1.0\0";
const EXTENSIONS: &[u8] = concat!(
    "GL_ARB_depth_texture GL_ARB_multitexture GL_ARB_occlusion_query GL_ARB_point_parameters GL_ARB_point_sprite GL_ARB_shadow ",
    "GL_ARB_texture_border_clamp GL_ARB_texture_cube_map GL_ARB_texture_env_add GL_ARB_texture_env_combine ",
    "GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_mirrored_repeat ",
    "GL_ARB_transpose_matrix GL_ARB_vertex_buffer_object GL_ARB_window_pos ",
    "GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_func_separate GL_EXT_blend_minmax GL_EXT_blend_subtract ",
    "GL_EXT_compiled_vertex_array GL_EXT_draw_range_elements GL_EXT_fog_coord GL_EXT_multi_draw_arrays ",
    "GL_EXT_packed_pixels GL_EXT_point_parameters GL_EXT_polygon_offset GL_EXT_rescale_normal ",
    "GL_EXT_secondary_color GL_EXT_separate_specular_color ",
    "GL_EXT_shadow_funcs GL_EXT_stencil_wrap GL_EXT_subtexture GL_EXT_texture3D GL_EXT_texture_cube_map GL_EXT_texture_edge_clamp ",
    "GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_filter_anisotropic GL_EXT_texture_lod_bias ",
    "GL_EXT_texture_object GL_EXT_vertex_array GL_NV_blend_square GL_SGIS_generate_mipmap ",
    "GL_SGIS_texture_edge_clamp GL_MESA_window_pos GL_SGIS_texture_lod GL_WIN_phong_shading\0"
)
.as_bytes();

/// glGetString. With no current context GL has no strings to give (Mesa returns NULL too),
/// and says nothing on stderr: loaders ask before they make a context.
pub(super) fn get_string(name: GLenum) -> *const GLubyte {
    if !has_context() {
        return std::ptr::null();
    }
    let s: &[u8] = match name {
        GL_VENDOR => VENDOR,
        GL_RENDERER => RENDERER,
        GL_VERSION => VERSION,
        GL_EXTENSIONS => EXTENSIONS,
        _ => {
            with_context(|ctx| ctx.record_error(GL_INVALID_ENUM));
            return std::ptr::null();
        }
    };
    if with_context(|ctx| ctx.refuse_inside_begin_end()) {
        return std::ptr::null();
    }
    s.as_ptr()
}
