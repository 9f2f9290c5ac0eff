//! The per-fragment operations beyond the depth test, in GL's order: polygon stipple, fog (the
//! end of the fixed-function fragment stage), the coverage of smooth points and lines, alpha
//! test, stencil test with the depth test, then blending or the logical operation, and the
//! colour mask.
//!
//! Fragments only come here when one of these is on ([`FragmentOps::needs_full_path`]); the
//! plain depth-tested write stays in `fragment_loop.rs`. The arithmetic follows softpipe's: blending in
//! f32 on colours clamped to [0, 1], with the destination read back as `byte * (1/255)`, and
//! the logical operation on colours converted to bytes.

use super::fragments::{Fragments, Place};
use super::fragment_loop::{planes_read, FragmentSink};
use super::planes::Interpolants;
use super::{channel_to_u8, clamp01, fragment_depth_to_u24, DepthFunc, FragmentOps, FragmentShader, MAX_VARYINGS};

/// What glStencilOp does to the stored stencil value.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum StencilOp {
    #[default]
    Keep,
    Zero,
    Replace,
    /// Increments, saturating at 255.
    Incr,
    /// Decrements, saturating at 0.
    Decr,
    Invert,
    IncrWrap,
    DecrWrap,
}

impl StencilOp {
    fn apply(self, stored: u8, reference: u8) -> u8 {
        match self {
            StencilOp::Keep => stored,
            StencilOp::Zero => 0,
            StencilOp::Replace => reference,
            StencilOp::Incr => stored.saturating_add(1),
            StencilOp::Decr => stored.saturating_sub(1),
            StencilOp::Invert => !stored,
            StencilOp::IncrWrap => stored.wrapping_add(1),
            StencilOp::DecrWrap => stored.wrapping_sub(1),
        }
    }
}

/// The stencil test and what it writes (glStencilFunc, glStencilOp, glStencilMask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilState {
    /// Passes when `(reference & value_mask) FUNC (stored & value_mask)`.
    pub func: DepthFunc,
    pub reference: u8,
    pub value_mask: u8,
    pub write_mask: u8,
    pub fail: StencilOp,
    pub depth_fail: StencilOp,
    pub depth_pass: StencilOp,
}

impl StencilState {
    fn update(&self, stored: &mut u8, op: StencilOp) {
        let new = op.apply(*stored, self.reference);
        *stored = (*stored & !self.write_mask) | (new & self.write_mask);
    }
}

/// A blend factor of glBlendFunc (and the constant-colour factors of GL_ARB_imaging).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    SrcAlphaSaturate,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
}

/// How the two blend terms combine (glBlendEquation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendEquation {
    Add,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BlendState {
    /// `[source, destination]` for red, green and blue (glBlendFuncSeparate's first pair).
    pub rgb: [BlendFactor; 2],
    /// `[source, destination]` for alpha.
    pub alpha: [BlendFactor; 2],
    pub equation: BlendEquation,
    /// glBlendColor, clamped to [0, 1].
    pub color: [f32; 4],
}

/// The sixteen glLogicOp operations, in the order of their GL enums (GL_CLEAR = 0x1500 ...).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogicOp {
    Clear,
    And,
    AndReverse,
    Copy,
    AndInverted,
    Noop,
    Xor,
    Or,
    Nor,
    Equiv,
    Invert,
    OrReverse,
    CopyInverted,
    OrInverted,
    Nand,
    Set,
}

impl LogicOp {
    pub const ALL: [LogicOp; 16] = {
        use LogicOp::*;
        [Clear, And, AndReverse, Copy, AndInverted, Noop, Xor, Or, Nor, Equiv, Invert, OrReverse, CopyInverted, OrInverted, Nand, Set]
    };

    fn apply(self, s: u8, d: u8) -> u8 {
        match self {
            LogicOp::Clear => 0,
            LogicOp::And => s & d,
            LogicOp::AndReverse => s & !d,
            LogicOp::Copy => s,
            LogicOp::AndInverted => !s & d,
            LogicOp::Noop => d,
            LogicOp::Xor => s ^ d,
            LogicOp::Or => s | d,
            LogicOp::Nor => !(s | d),
            LogicOp::Equiv => !(s ^ d),
            LogicOp::Invert => !d,
            LogicOp::OrReverse => s | !d,
            LogicOp::CopyInverted => !s,
            LogicOp::OrInverted => !s | d,
            LogicOp::Nand => !(s & d),
            LogicOp::Set => 0xFF,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogMode {
    Linear,
    Exp,
    Exp2,
}

/// Fog as Mesa's fixed-function fragment stage applies it, with its precomputed parameters:
/// linear `f = c * scale + bias` (scale = -1/(end-start), bias = end/(end-start)), exp
/// `f = 2^-(c * density/ln 2)`, exp2 `f = 2^-((c * density/sqrt(ln 2))^2)`, f clamped to [0, 1]
/// and `rgb = color * f + fog_color * (1 - f)`, alpha unchanged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FogState {
    pub mode: FogMode,
    /// Which varying holds the fog coordinate (the eye-space distance).
    pub coord_varying: usize,
    pub color: [f32; 3],
    pub linear_scale: f32,
    pub linear_bias: f32,
    pub exp_scale: f32,
    pub exp2_scale: f32,
}

impl FogState {
    #[inline]
    pub fn apply(&self, rgba: [f32; 4], coord: f32) -> [f32; 4] {
        let f = match self.mode {
            FogMode::Linear => coord * self.linear_scale + self.linear_bias,
            FogMode::Exp => (-(coord * self.exp_scale)).exp2(),
            FogMode::Exp2 => {
                let t = coord * self.exp2_scale;
                (-(t * t)).exp2()
            }
        };
        let f = if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) };
        let keep = 1.0 - f;
        let mix = |c: usize| rgba[c] * f + self.color[c] * keep;
        [mix(0), mix(1), mix(2), rgba[3]]
    }
}

/// The 32x32 polygon stipple: row `y % 32` (from the bottom of the window), bit 31 is x % 32 == 0.
pub type StipplePattern = [u32; 32];

#[inline]
fn stipple_passes(pattern: &StipplePattern, x: i32, window_y: i32) -> bool {
    let row = pattern[(window_y & 31) as usize];
    row & (0x8000_0000u32 >> (x & 31)) != 0
}

impl FragmentOps {
    /// Whether fragments need the full path of this module rather than the plain write.
    #[inline]
    pub fn needs_full_path(&self) -> bool {
        self.alpha_test.is_some()
            || self.stencil.is_some()
            || self.blend.is_some()
            || self.logic_op.is_some()
            || self.fog.is_some()
            || self.polygon_stipple.is_some()
            || self.coverage.is_some()
            || self.count_samples
    }
}

pub(crate) fn compare_alpha(func: DepthFunc, alpha: f32, reference: f32) -> bool {
    match func {
        DepthFunc::Never => false,
        DepthFunc::Less => alpha < reference,
        DepthFunc::Equal => alpha == reference,
        DepthFunc::LessEqual => alpha <= reference,
        DepthFunc::Greater => alpha > reference,
        DepthFunc::NotEqual => alpha != reference,
        DepthFunc::GreaterEqual => alpha >= reference,
        DepthFunc::Always => true,
    }
}

/// Shades pixels `x0 <= x < x1` of raster row `row` through every enabled operation.
pub(crate) fn span_with_ops<S: FragmentShader>(sink: &mut FragmentSink<S>, interp: &Interpolants, row: i32, x0: i32, x1: i32) {
    let quad_y = (row & !1) as f32;
    let bottom = row & 1 != 0;
    let window_y = (sink.target.height - 1 - row as usize) as i32;
    let row_start = sink.target.row_start(row);
    let z_row = interp.z.row_term(quad_y);
    let w_row = interp.w.row_term(quad_y);
    let n = interp.count;
    // The varyings the set-up made planes for; the others stay zero.
    let read = planes_read(sink.shader, sink.ops);
    let reads = |i: usize| read & (1 << i) != 0;
    let mut varying_rows = [0.0f32; MAX_VARYINGS];
    for (t, p) in varying_rows.iter_mut().zip(interp.varyings.iter()).take(n) {
        *t = p.row_term(quad_y);
    }
    let ops = *sink.ops;
    // One lane: the shader sees one fragment at a time here.
    let mut values = [[0.0f32; 1]; MAX_VARYINGS];
    for x in x0..x1 {
        if let Some(pattern) = &ops.polygon_stipple {
            if !stipple_passes(pattern, x, window_y) {
                continue;
            }
        }
        if interp.perspective {
            let w = interp.w.at(x, w_row, bottom);
            for i in (0..n).filter(|&i| reads(i)) {
                values[i] = [interp.varyings[i].at(x, varying_rows[i], bottom) / w];
            }
        } else {
            for i in (0..n).filter(|&i| reads(i)) {
                values[i] = [interp.varyings[i].at(x, varying_rows[i], bottom)];
            }
        }
        let mut lanes = [[0.0f32; 1]; 4];
        let fragment = Fragments::for_shader::<S>(n, Place::Row { x, row }, Some(interp), sink.target.height);
        sink.shader.shade::<1>(&values, &fragment, &mut lanes);
        let mut rgba = lanes.map(|[c]| c);
        if let Some(fog) = &ops.fog {
            rgba = fog.apply(rgba, values[fog.coord_varying.min(MAX_VARYINGS - 1)][0]);
        }
        if let Some(coverage) = &ops.coverage {
            let Some(covered) = coverage.of(&|i| values.get(i).map_or(0.0, |v| v[0])) else { continue };
            rgba[3] *= covered;
        }
        if let Some((func, reference)) = ops.alpha_test {
            if !compare_alpha(func, rgba[3], reference) {
                continue;
            }
        }
        let idx = row_start + x as usize;
        let z = fragment_depth_to_u24(interp.z.at(x, z_row, bottom));
        if !stencil_and_depth(sink.target.stencil, sink.target.depth, &ops, idx, z) {
            continue;
        }
        sink.samples_passed += ops.count_samples as u64;
        write_fragment(&mut sink.target.color[idx], rgba, &ops);
    }
}

/// The stencil test, the depth test and their writes; true when the fragment survives both.
#[inline]
pub(crate) fn stencil_and_depth(stencil_buffer: &mut [u8], depth: &mut [u32], ops: &FragmentOps, idx: usize, z: u32) -> bool {
    if let Some(stencil) = &ops.stencil {
        let stored = &mut stencil_buffer[idx];
        let masked_ref = stencil.reference & stencil.value_mask;
        if !stencil.func.passes(masked_ref as u32, (*stored & stencil.value_mask) as u32) {
            stencil.update(stored, stencil.fail);
            return false;
        }
    }
    let depth_passes = match ops.depth_test {
        None => true,
        Some(func) => {
            let stored = &mut depth[idx];
            let passes = func.passes(z, *stored);
            if passes && ops.depth_write {
                *stored = z;
            }
            passes
        }
    };
    if let Some(stencil) = &ops.stencil {
        let op = if depth_passes { stencil.depth_pass } else { stencil.depth_fail };
        stencil.update(&mut stencil_buffer[idx], op);
    }
    depth_passes
}

/// Blends or combines the fragment with the pixel and writes the unmasked channels.
#[inline]
pub(crate) fn write_fragment(px: &mut [u8; 4], rgba: [f32; 4], ops: &FragmentOps) {
    let src = rgba.map(clamp01);
    let out: [u8; 4] = if let Some(op) = ops.logic_op {
        [0, 1, 2, 3].map(|c| op.apply(channel_to_u8(src[c]), px[c]))
    } else if let Some(blend) = &ops.blend {
        const BYTE_TO_FLOAT: f32 = 1.0 / 255.0;
        let dst = px.map(|b| b as f32 * BYTE_TO_FLOAT);
        blend_pixel(blend, src, dst).map(channel_to_u8)
    } else {
        src.map(channel_to_u8)
    };
    for c in 0..4 {
        if ops.color_mask[c] {
            px[c] = out[c];
        }
    }
}

/// The blend factor for channel `c` (3 is alpha).
#[inline]
fn factor(f: BlendFactor, c: usize, src: &[f32; 4], dst: &[f32; 4], constant: &[f32; 4]) -> f32 {
    match f {
        BlendFactor::Zero => 0.0,
        BlendFactor::One => 1.0,
        BlendFactor::SrcColor => src[c],
        BlendFactor::OneMinusSrcColor => 1.0 - src[c],
        BlendFactor::DstColor => dst[c],
        BlendFactor::OneMinusDstColor => 1.0 - dst[c],
        BlendFactor::SrcAlpha => src[3],
        BlendFactor::OneMinusSrcAlpha => 1.0 - src[3],
        BlendFactor::DstAlpha => dst[3],
        BlendFactor::OneMinusDstAlpha => 1.0 - dst[3],
        BlendFactor::SrcAlphaSaturate if c == 3 => 1.0,
        BlendFactor::SrcAlphaSaturate => src[3].min(1.0 - dst[3]),
        BlendFactor::ConstantColor => constant[c],
        BlendFactor::OneMinusConstantColor => 1.0 - constant[c],
        BlendFactor::ConstantAlpha => constant[3],
        BlendFactor::OneMinusConstantAlpha => 1.0 - constant[3],
    }
}

/// One blended pixel, clamped to [0, 1]. A factor of one or zero multiplies nothing, as in
/// softpipe, so `src * 1` keeps every bit.
#[inline]
pub fn blend_pixel(blend: &BlendState, src: [f32; 4], dst: [f32; 4]) -> [f32; 4] {
    let term = |f: BlendFactor, value: f32, c: usize| match f {
        BlendFactor::Zero => 0.0,
        BlendFactor::One => value,
        _ => value * factor(f, c, &src, &dst, &blend.color),
    };
    let mut out = [0.0; 4];
    for c in 0..4 {
        let [src_factor, dst_factor] = if c == 3 { blend.alpha } else { blend.rgb };
        let s = term(src_factor, src[c], c);
        let d = term(dst_factor, dst[c], c);
        out[c] = clamp01(match blend.equation {
            BlendEquation::Add => s + d,
            BlendEquation::Subtract => s - d,
            BlendEquation::ReverseSubtract => d - s,
            BlendEquation::Min => src[c].min(dst[c]),
            BlendEquation::Max => src[c].max(dst[c]),
        });
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stencil_incr_saturates_and_wrap_wraps() {
        assert_eq!(StencilOp::Incr.apply(255, 0), 255);
        assert_eq!(StencilOp::IncrWrap.apply(255, 0), 0);
        assert_eq!(StencilOp::Decr.apply(0, 0), 0);
    }

    #[test]
    fn stencil_write_mask_keeps_masked_bits() {
        let s = StencilState {
            func: DepthFunc::Always,
            reference: 0xFF,
            value_mask: 0xFF,
            write_mask: 0x0F,
            fail: StencilOp::Keep,
            depth_fail: StencilOp::Keep,
            depth_pass: StencilOp::Replace,
        };
        let mut v = 0x50;
        s.update(&mut v, StencilOp::Replace);
        assert_eq!(v, 0x5F);
    }

    #[test]
    fn src_alpha_blend_mixes() {
        let factors = [BlendFactor::SrcAlpha, BlendFactor::OneMinusSrcAlpha];
        let b = BlendState { rgb: factors, alpha: factors, equation: BlendEquation::Add, color: [0.0; 4] };
        let out = blend_pixel(&b, [1.0, 0.0, 0.0, 0.5], [0.0, 0.0, 1.0, 1.0]);
        assert_eq!(out, [0.5, 0.0, 0.5, 0.75]);
    }

    #[test]
    fn separate_alpha_factors_blend_alpha_alone() {
        let rgb = [BlendFactor::One, BlendFactor::Zero];
        let b = BlendState { rgb, alpha: [BlendFactor::Zero, BlendFactor::One], equation: BlendEquation::Add, color: [0.0; 4] };
        assert_eq!(blend_pixel(&b, [1.0, 0.5, 0.0, 0.5], [0.0, 0.0, 1.0, 0.25]), [1.0, 0.5, 0.0, 0.25]);
    }

    #[test]
    fn logic_ops_follow_gl_enum_order() {
        assert_eq!(LogicOp::ALL[6], LogicOp::Xor);
        assert_eq!(LogicOp::Xor.apply(0xF0, 0xFF), 0x0F);
    }
}
