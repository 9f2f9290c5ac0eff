//! glGet{Boolean,Integer,Float,Double}v: every piece of state glint keeps, with GL's type
//! conversions (section 6.1.2 of the specification).

use super::attrib::MAX_ATTRIB_STACK_DEPTH;
use super::lists::MAX_LIST_NESTING;
use super::matrix::{self, MatrixMode};
use super::state::MAX_VIEWPORT_DIM;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;

/// GL_POINT_SIZE_RANGE and GL_LINE_WIDTH_RANGE (and their aliased forms): Mesa's softpipe values.
pub const SIZE_RANGE: [f32; 2] = [1.0, 255.0];

/// How a state value is stored, which decides how it converts to the other types.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueKind {
    Boolean,
    Integer,
    Float,
    /// A colour, normal or depth in [-1, 1] or [0, 1]: converts to integers linearly over the
    /// whole integer range, not by rounding.
    Normalized,
}

/// Up to 16 values of one kind.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Values {
    pub kind: ValueKind,
    pub len: usize,
    pub data: [f64; 16],
}

impl Values {
    pub fn new(kind: ValueKind, values: &[f64]) -> Values {
        let mut data = [0.0; 16];
        let len = values.len().min(16);
        data[..len].copy_from_slice(&values[..len]);
        Values { kind, len, data }
    }

    pub fn ints(v: &[i32]) -> Values {
        let f: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        Values::new(ValueKind::Integer, &f)
    }

    pub fn bools(v: &[bool]) -> Values {
        let f: Vec<f64> = v.iter().map(|&x| if x { 1.0 } else { 0.0 }).collect();
        Values::new(ValueKind::Boolean, &f)
    }

    pub fn floats(v: &[f32]) -> Values {
        let f: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        Values::new(ValueKind::Float, &f)
    }

    pub fn normalized(v: &[f64]) -> Values {
        Values::new(ValueKind::Normalized, v)
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.data[..self.len]
    }

    pub fn to_bool(&self, i: usize) -> bool {
        self.data[i] != 0.0
    }

    pub fn to_int(&self, i: usize) -> i32 {
        let v = self.data[i];
        match self.kind {
            // GL: c * (2^32 - 1) - 1) / 2, the linear map of [-1, 1] onto the integer range.
            ValueKind::Normalized => ((4_294_967_295.0 * v - 1.0) / 2.0).round().clamp(i32::MIN as f64, i32::MAX as f64) as i32,
            ValueKind::Float => v.round().clamp(i32::MIN as f64, i32::MAX as f64) as i32,
            _ => v as i32,
        }
    }
}

fn enum_value(e: GLenum) -> Values {
    Values::new(ValueKind::Integer, &[e as f64])
}

impl Context {
    /// The value of `pname`, or `None` when glint has no such state (GL_INVALID_ENUM).
    pub fn get(&mut self, pname: GLenum) -> Option<Values> {
        let on_off = |on: bool| Values::bools(&[on]);
        // Each state group answers for its own pnames; the core state below answers the rest.
        let delegated = (self.caps.get(pname, self.textures.active).map(on_off))
            .or_else(|| self.client_arrays.get(pname, self.arrays.client_active).map(on_off))
            .or_else(|| self.lighting.get(pname))
            .or_else(|| self.lists.get(pname))
            .or_else(|| self.get_selection(pname))
            .or_else(|| self.get_accum(pname))
            .or_else(|| self.get_evaluators(pname))
            .or_else(|| self.get_arrays(pname))
            .or_else(|| self.get_raster_pos(pname))
            .or_else(|| self.get_pixel_transfer(pname))
            .or_else(|| self.get_fog(pname))
            .or_else(|| self.get_point_params(pname))
            .or_else(|| self.get_fragment(pname))
            .or_else(|| self.textures.get(pname));
        if delegated.is_some() {
            return delegated;
        }
        if let Some(v) = self.get_polygon(pname) {
            return Some(v);
        }
        let s = &self.state;
        let mat = |m: &glam::Mat4| Values::floats(&m.to_cols_array());
        let texture = &self.matrices.texture[self.textures.active];
        Some(match pname {
            GL_VIEWPORT => Values::ints(&s.viewport),
            GL_MAX_VIEWPORT_DIMS => Values::ints(&[MAX_VIEWPORT_DIM, MAX_VIEWPORT_DIM]),
            GL_DEPTH_RANGE => Values::normalized(&s.depth_range),
            GL_COLOR_CLEAR_VALUE => Values::normalized(&s.clear_color.map(f64::from)),
            GL_DEPTH_CLEAR_VALUE => Values::normalized(&[s.clear_depth]),
            GL_STENCIL_CLEAR_VALUE => Values::ints(&[s.clear_stencil]),
            GL_DEPTH_FUNC => enum_value(s.depth_func),
            GL_DEPTH_WRITEMASK => Values::bools(&[s.depth_mask]),
            GL_COLOR_WRITEMASK => Values::bools(&s.color_mask),
            GL_CULL_FACE_MODE => enum_value(s.cull_face),
            GL_DRAW_BUFFER => enum_value(s.draw_buffer),
            GL_READ_BUFFER => enum_value(s.read_buffer),
            GL_FRONT_FACE => enum_value(s.front_face),
            GL_SHADE_MODEL => enum_value(s.shade_model),
            GL_LINE_WIDTH => Values::floats(&[s.line_width]),
            GL_POINT_SIZE => Values::floats(&[s.point_size]),
            GL_LINE_WIDTH_RANGE | GL_ALIASED_LINE_WIDTH_RANGE | GL_POINT_SIZE_RANGE | GL_ALIASED_POINT_SIZE_RANGE => {
                Values::floats(&SIZE_RANGE)
            }
            GL_LINE_WIDTH_GRANULARITY | GL_POINT_SIZE_GRANULARITY => Values::floats(&[1.0]),
            GL_SCISSOR_BOX => Values::ints(&s.scissor),
            GL_PERSPECTIVE_CORRECTION_HINT => enum_value(s.hints.perspective_correction),
            GL_POINT_SMOOTH_HINT => enum_value(s.hints.point_smooth),
            GL_LINE_SMOOTH_HINT => enum_value(s.hints.line_smooth),
            GL_POLYGON_SMOOTH_HINT => enum_value(s.hints.polygon_smooth),
            GL_FOG_HINT => enum_value(s.hints.fog),
            GL_PHONG_HINT_WIN => enum_value(s.hints.phong),
            GL_GENERATE_MIPMAP_HINT => enum_value(s.hints.generate_mipmap),
            GL_MATRIX_MODE => enum_value(match self.matrices.mode {
                MatrixMode::Modelview => GL_MODELVIEW,
                MatrixMode::Projection => GL_PROJECTION,
                MatrixMode::Texture => GL_TEXTURE,
            }),
            GL_MODELVIEW_MATRIX => mat(self.matrices.modelview.top()),
            GL_PROJECTION_MATRIX => mat(self.matrices.projection.top()),
            GL_TEXTURE_MATRIX => mat(texture.top()),
            GL_TRANSPOSE_MODELVIEW_MATRIX => mat(&self.matrices.modelview.top().transpose()),
            GL_TRANSPOSE_PROJECTION_MATRIX => mat(&self.matrices.projection.top().transpose()),
            GL_TRANSPOSE_TEXTURE_MATRIX => mat(&texture.top().transpose()),
            GL_MODELVIEW_STACK_DEPTH => Values::ints(&[self.matrices.modelview.depth() as i32]),
            GL_PROJECTION_STACK_DEPTH => Values::ints(&[self.matrices.projection.depth() as i32]),
            GL_TEXTURE_STACK_DEPTH => Values::ints(&[texture.depth() as i32]),
            GL_MAX_MODELVIEW_STACK_DEPTH => Values::ints(&[matrix::MODELVIEW_DEPTH as i32]),
            GL_MAX_PROJECTION_STACK_DEPTH => Values::ints(&[matrix::PROJECTION_DEPTH as i32]),
            GL_MAX_TEXTURE_STACK_DEPTH => Values::ints(&[matrix::TEXTURE_DEPTH as i32]),
            GL_CURRENT_COLOR => Values::normalized(&self.current.color.to_array().map(f64::from)),
            GL_CURRENT_SECONDARY_COLOR => {
                let [r, g, b] = self.current.secondary;
                Values::normalized(&[r, g, b, 1.0].map(f64::from))
            }
            GL_CURRENT_FOG_COORDINATE => Values::floats(&[self.current.fog_coord]),
            GL_CURRENT_NORMAL => Values::normalized(&self.current.normal.to_array().map(f64::from)),
            GL_CURRENT_TEXTURE_COORDS => Values::floats(&self.current.texcoords[self.textures.active].to_array()),
            GL_RED_BITS | GL_GREEN_BITS | GL_BLUE_BITS | GL_ALPHA_BITS => Values::ints(&[8]),
            GL_DEPTH_BITS => Values::ints(&[24]),
            GL_STENCIL_BITS => Values::ints(&[8]),
            GL_INDEX_BITS => Values::ints(&[0]),
            GL_SUBPIXEL_BITS => Values::ints(&[8]),
            GL_RGBA_MODE => Values::bools(&[true]),
            GL_INDEX_MODE => Values::bools(&[false]),
            GL_DOUBLEBUFFER | GL_STEREO => Values::bools(&[false]),
            GL_MAX_CLIP_PLANES => Values::ints(&[6]),
            GL_MAX_LIST_NESTING => Values::ints(&[MAX_LIST_NESTING as i32]),
            GL_MAX_ATTRIB_STACK_DEPTH | GL_MAX_CLIENT_ATTRIB_STACK_DEPTH => Values::ints(&[MAX_ATTRIB_STACK_DEPTH as i32]),
            GL_ATTRIB_STACK_DEPTH => Values::ints(&[self.attrib_stacks.server_depth() as i32]),
            GL_CLIENT_ATTRIB_STACK_DEPTH => Values::ints(&[self.attrib_stacks.client_depth() as i32]),
            GL_MAX_NAME_STACK_DEPTH => Values::ints(&[64]),
            GL_MAX_EVAL_ORDER => Values::ints(&[30]),
            GL_MAX_PIXEL_MAP_TABLE => Values::ints(&[256]),
            GL_PACK_ALIGNMENT => Values::ints(&[self.pixel_store.pack.alignment]),
            GL_UNPACK_ALIGNMENT => Values::ints(&[self.pixel_store.unpack.alignment]),
            GL_PACK_ROW_LENGTH => Values::ints(&[self.pixel_store.pack.row_length]),
            GL_UNPACK_ROW_LENGTH => Values::ints(&[self.pixel_store.unpack.row_length]),
            GL_PACK_SKIP_ROWS => Values::ints(&[self.pixel_store.pack.skip_rows]),
            GL_UNPACK_SKIP_ROWS => Values::ints(&[self.pixel_store.unpack.skip_rows]),
            GL_PACK_SKIP_PIXELS => Values::ints(&[self.pixel_store.pack.skip_pixels]),
            GL_UNPACK_SKIP_PIXELS => Values::ints(&[self.pixel_store.unpack.skip_pixels]),
            GL_PACK_SWAP_BYTES => Values::bools(&[self.pixel_store.pack.swap_bytes]),
            GL_UNPACK_SWAP_BYTES => Values::bools(&[self.pixel_store.unpack.swap_bytes]),
            GL_PACK_LSB_FIRST => Values::bools(&[self.pixel_store.pack.lsb_first]),
            GL_UNPACK_LSB_FIRST => Values::bools(&[self.pixel_store.unpack.lsb_first]),
            GL_PACK_IMAGE_HEIGHT => Values::ints(&[self.pixel_store.pack.image_height]),
            GL_UNPACK_IMAGE_HEIGHT => Values::ints(&[self.pixel_store.unpack.image_height]),
            GL_PACK_SKIP_IMAGES => Values::ints(&[self.pixel_store.pack.skip_images]),
            GL_UNPACK_SKIP_IMAGES => Values::ints(&[self.pixel_store.unpack.skip_images]),
            _ => return None,
        })
    }
}
