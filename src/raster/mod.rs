//! The rasterizer: a device layer that knows nothing of GL.
//!
//! It takes primitives in window coordinates with a small array of per-vertex varyings, decides
//! which pixels they cover, interpolates the varyings perspective-correctly, asks a
//! [`FragmentShader`] for each fragment's colour, and applies the per-fragment operations of
//! [`FragmentOps`] to the [`Framebuffer`]. The GL layer translates its state into these types.

mod clear;
mod coverage;
mod deferred;
mod fragment_ops;
mod fragment_queue;
mod fragment_loop;
mod fragments;
mod framebuffer;
mod line;
mod memory;
mod pixels;
mod line_stipple;
mod planes;
mod point;
mod presented;
mod primitives;
mod samples;
mod resources;
mod simd;
mod small_triangles;
mod texture;
mod triangle;

#[cfg(test)]
mod bench;
#[cfg(test)]
mod tests;

pub use deferred::{BandJob, MeshTriangle, RasterState, ShaderProgram, StateId, BAND_ROWS, MESH_VERTICES};
pub use fragment_ops::{BlendEquation, BlendFactor, BlendState, FogMode, FogState, LogicOp, StencilOp, StencilState, StipplePattern};
pub use coverage::Coverage;
pub use fragments::Fragments;
pub use framebuffer::Framebuffer;
pub use memory::{try_filled, OutOfMemory};
pub use presented::PresentedFrame;
pub use resources::{Image, SharedImage};
pub use texture::{CubeQuadCoords, DepthMode, DepthSampling, Filter, MipFilter, QuadCoords, SamplerState, Texture, Wrap, CUBE_FACES};
pub use line_stipple::{LineStipple, StippleCounter};
pub use pixels::{write_pixel_fragment, write_pixel_stencil, PixelFragment};
pub use samples::SampleCounter;
pub use fragment_loop::{Lanes, LANES};
pub(crate) use fragment_loop::has_avx2;
#[cfg(test)]
pub use primitives::Rasterizer;

/// How many varyings a vertex carries at most: room for the largest layout the vertex stages
/// make (two colours for each face, eight units' texture coordinates, the fog coordinate and
/// a point size; `vertex/layout.rs` checks that it fits). A primitive's own count is usually
/// far smaller, and every copy and plane is bounded by that count, not by this.
pub const MAX_VARYINGS: usize = 50;

/// Copies the first `count` of `from` into `to` as one fixed-size move: the smallest of a few
/// sizes that holds them (the floats past `count` that it copies too mean nothing). A copy of
/// exactly `count` floats would be a loop or a call, for every vertex.
#[inline(always)]
pub fn copy_varyings(to: &mut [f32; MAX_VARYINGS], from: &[f32; MAX_VARYINGS], count: usize) {
    #[inline(always)]
    fn first<const N: usize>(to: &mut [f32; MAX_VARYINGS], from: &[f32; MAX_VARYINGS]) {
        to[..N].copy_from_slice(&from[..N]);
    }
    match count {
        0..=4 => first::<4>(to, from),
        5..=8 => first::<8>(to, from),
        9..=16 => first::<16>(to, from),
        17..=32 => first::<32>(to, from),
        _ => *to = *from,
    }
}

/// Clamps to [0, 1], a NaN to 0 and -0 to +0: the clamp GL applies to colours, depths and
/// colour-like parameters. Written as `max(v, 0)` then `min(v, 1)` with SSE's `maxps`/`minps`
/// semantics (a NaN operand gives the other one, equal operands the second), so that glam's
/// vector `max`/`min` (see `vertex::transform::clamp_color`) give the same bits.
#[inline(always)]
pub fn clamp01<T: PartialOrd + From<f32>>(v: T) -> T {
    let (zero, one) = (T::from(0.0), T::from(1.0));
    let v = if v > zero { v } else { zero };
    if v < one { v } else { one }
}

/// A vertex ready for rasterization. `repr(C)`: x, y, z and inv_w are adjacent, so that the
/// window transform stores them as one vector (see `vertex/window.rs`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct RasterVertex {
    /// Window x in pixels, origin at the lower left; pixel (i, j) has its centre at (i+0.5, j+0.5).
    pub x: f32,
    /// Window y in pixels.
    pub y: f32,
    /// Window depth in [0, 1].
    pub z: f32,
    /// 1 / w of the clip coordinates, for perspective-correct interpolation.
    pub inv_w: f32,
    /// The attributes to interpolate; only the first `Primitive::varying_count` matter.
    pub varyings: [f32; MAX_VARYINGS],
}

impl Default for RasterVertex {
    fn default() -> Self {
        RasterVertex { x: 0.0, y: 0.0, z: 0.0, inv_w: 1.0, varyings: [0.0; MAX_VARYINGS] }
    }
}

/// The depth comparison, passing when `incoming OP stored`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum DepthFunc {
    Never,
    #[default]
    Less,
    Equal,
    LessEqual,
    Greater,
    NotEqual,
    GreaterEqual,
    Always,
}

impl DepthFunc {
    #[inline]
    pub fn passes<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            DepthFunc::Never => false,
            DepthFunc::Less => incoming < stored,
            DepthFunc::Equal => incoming == stored,
            DepthFunc::LessEqual => incoming <= stored,
            DepthFunc::Greater => incoming > stored,
            DepthFunc::NotEqual => incoming != stored,
            DepthFunc::GreaterEqual => incoming >= stored,
            DepthFunc::Always => true,
        }
    }
}

/// An axis-aligned pixel rectangle, `x0 <= x < x1`, `y0 <= y < y1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    pub x0: i32,
    pub y0: i32,
    pub x1: i32,
    pub y1: i32,
}

/// The per-fragment operations, applied in GL's order after the shader.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FragmentOps {
    /// `None` when the depth test is disabled (then depth is neither tested nor written).
    pub depth_test: Option<DepthFunc>,
    pub depth_write: bool,
    /// Which of R, G, B, A are written.
    pub color_mask: [bool; 4],
    /// Fragments outside are discarded (the scissor test); `None` when disabled.
    pub scissor: Option<PixelRect>,
    /// The operations of `fragment_ops.rs`; any of them on sends fragments down its full path.
    pub alpha_test: Option<(DepthFunc, f32)>,
    pub stencil: Option<StencilState>,
    pub blend: Option<BlendState>,
    /// Replaces blending when on (GL_COLOR_LOGIC_OP).
    pub logic_op: Option<LogicOp>,
    pub fog: Option<FogState>,
    pub polygon_stipple: Option<StipplePattern>,
    /// Smooth points and lines: their coverage multiplies alpha (after fog).
    pub coverage: Option<Coverage>,
    /// An occlusion query is active: the fragments that pass the depth and stencil tests are
    /// counted (into the state's [`SampleCounter`]).
    pub count_samples: bool,
}

impl Default for FragmentOps {
    fn default() -> Self {
        FragmentOps {
            depth_test: None,
            depth_write: true,
            color_mask: [true; 4],
            scissor: None,
            alpha_test: None,
            stencil: None,
            blend: None,
            logic_op: None,
            fog: None,
            polygon_stipple: None,
            coverage: None,
            count_samples: false,
        }
    }
}

/// How a primitive's varyings vary across it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shading {
    /// Perspective-correct interpolation between the vertices.
    Smooth,
    /// Every fragment takes the varyings of vertex 0 unchanged (the GL layer puts the provoking
    /// vertex's values there).
    Flat,
}

/// What one primitive needs besides its vertices.
#[derive(Clone, Copy, Debug)]
pub struct Primitive<'a> {
    pub varying_count: usize,
    pub shading: Shading,
    pub ops: &'a FragmentOps,
}

/// The fragment stage: computes fragments' RGBA colours from their interpolated varyings and,
/// for shaders that ask, where they are and their quads' derivatives ([`Fragments`]). Colours outside [0, 1] are clamped by the rasterizer before conversion to 8
/// bits.
pub trait FragmentShader {
    /// How many varyings the shader reads, when that is fixed (0: the primitive's count). The
    /// fast span path then interpolates exactly these, in loops of constant length. A shader
    /// that sets it is only given primitives that carry at least that many varyings.
    const READS: usize = 0;

    /// A smaller set of varyings (bit `i` for varying `i`) that [`FragmentShader::shade`] of
    /// some of the shader's instances reads, those for which [`FragmentShader::reads_fewer`]
    /// says so: for them the fast span path interpolates only these and leaves the others zero.
    const FEWER_READS: u64 = !0;

    /// Whether the shader is costly enough per fragment (per-pixel lighting) that the span
    /// loops should queue the fragments that pass the depth test and shade them a full group
    /// of lanes at a time, across primitives (see `fragment_queue.rs`), rather than shade
    /// every group a primitive touches. Such a shader must set [`FragmentShader::READS`].
    const QUEUED: bool = false;

    /// Whether [`FragmentShader::shade`] reads its fragments' window positions
    /// ([`Fragments::window_position`]), not their varyings alone: then a primitive whose
    /// varyings are constant is still shaded fragment by fragment.
    const READS_POSITION: bool = false;

    /// Whether [`FragmentShader::shade`] reads its fragments' derivatives
    /// ([`Fragments::derivatives`]): such a shader is not queued (a queued fragment's quad is
    /// gone), and a primitive whose varyings are constant is still shaded fragment by fragment.
    const READS_DERIVATIVES: bool = false;

    /// Whether the span loops are compiled once for each common depth test (none, LESS,
    /// LEQUAL) rather than once for any: for the cheap shaders, where the test is a good part
    /// of a fragment's cost. Each copy of the loops adds much to the library's compile time.
    const PER_DEPTH_TEST: bool = false;

    /// Shades `L` fragments: `varyings[i][k]` is varying `i` of fragment `k`,
    /// perspective-correct (see [`Fragments::count`] for which are set), and `rgba[c][k]`
    /// receives its channel `c`. Each lane's colour depends on that fragment alone, so that
    /// groups of 8, of 4 or a single fragment give the same bits (shaders that are plain
    /// arithmetic on the lanes become SIMD).
    fn shade<const L: usize>(&self, varyings: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]);

    /// Whether this shader reads only [`FragmentShader::FEWER_READS`].
    #[inline(always)]
    fn reads_fewer(&self) -> bool {
        false
    }
}

/// The shader of unlit and vertex-lit primitives: varyings 0..4 are the colour.
#[derive(Clone, Copy, Default)]
pub struct ColorShader;

impl FragmentShader for ColorShader {
    const PER_DEPTH_TEST: bool = true;
    const READS: usize = 4;

    #[inline(always)]
    fn shade<const L: usize>(&self, varyings: &[Lanes<L>; MAX_VARYINGS], _: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
        rgba.copy_from_slice(&varyings[..4]);
    }
}

/// Converts a colour channel to 8 bits as Mesa does: clamp to [0, 1], multiply by 255 in f32,
/// round to nearest with ties to even (0.5 -> 128, 0.3 -> 76).
#[inline]
pub fn channel_to_u8(c: f32) -> u8 {
    let c = if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) };
    // Adding and removing 2^23 rounds a value in [0, 2^23) to an integer, ties to even, in
    // plain IEEE arithmetic (the same result as `round_ties_even`, without a libm call).
    const ROUNDER: f32 = 8_388_608.0;
    ((c * 255.0 + ROUNDER) - ROUNDER) as u8
}

/// The largest value of the 24-bit depth buffer (window depth 1.0).
pub const DEPTH_MAX: u32 = 0xFF_FFFF;

/// Converts a depth in [0, 1] to the 24-bit depth buffer's integer as a clear does; see
/// [`clear_depth_to_u24`], which takes the clear depth at its full (double) precision.
#[inline]
pub fn depth_to_u24(z: f32) -> u32 {
    clear_depth_to_u24(z as f64)
}

/// Converts a clear depth in [0, 1] to the 24-bit depth buffer's integer as softpipe's clear
/// does: in double precision, rounded to nearest with ties to even (glClearDepth(0.5) stores
/// 0x800000; 0.3, whose product is the double 5033164.5, stores 5033164). Measured on 3000 clear
/// values; an f32 computation disagreed on 603 of them.
#[inline]
pub fn clear_depth_to_u24(z: f64) -> u32 {
    let z = if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) };
    (z * DEPTH_MAX as f64).round_ties_even() as u32
}

/// Converts a fragment's window depth to the 24-bit integer it is tested and stored as, the
/// way softpipe does: multiplied by 2^24-1 in f32 and truncated (z = 0.5 gives 0x7FFFFF, one
/// less than a clear to 0.5). Values outside [0, 1] are clamped.
#[inline(always)]
pub fn fragment_depth_to_u24(z: f32) -> u32 {
    let scaled = z * DEPTH_MAX as f32;
    // `as` saturates (NaN gives 0), so only the top needs clamping.
    (scaled as u32).min(DEPTH_MAX)
}
