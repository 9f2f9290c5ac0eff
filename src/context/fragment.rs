//! Per-fragment state: blending, the alpha test, the stencil test and the logical operation
//! (glBlendFunc, glBlendFuncSeparate, glBlendEquation, glBlendColor, glAlphaFunc, glStencilFunc, glStencilOp,
//! glStencilMask, glLogicOp), its glGet values and its translation into the rasterizer's types.

use super::get::Values;
use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{clamp01, BlendEquation, BlendFactor, BlendState, DepthFunc, FragmentOps, LogicOp, StencilOp, StencilState};

/// The GL values, as glGet returns them.
#[derive(Clone, Debug, PartialEq)]
pub struct FragmentState {
    /// The colour factors (GL_BLEND_SRC_RGB is GL_BLEND_SRC) and the alpha factors.
    pub blend_src: GLenum,
    pub blend_dst: GLenum,
    pub blend_src_alpha: GLenum,
    pub blend_dst_alpha: GLenum,
    pub blend_equation: GLenum,
    pub blend_color: [f32; 4],
    pub alpha_func: GLenum,
    pub alpha_ref: f32,
    pub stencil_func: GLenum,
    pub stencil_ref: i32,
    pub stencil_value_mask: u32,
    pub stencil_write_mask: u32,
    pub stencil_fail: GLenum,
    pub stencil_depth_fail: GLenum,
    pub stencil_depth_pass: GLenum,
    pub logic_op: GLenum,
}

impl Default for FragmentState {
    fn default() -> Self {
        FragmentState {
            blend_src: GL_ONE,
            blend_dst: GL_ZERO,
            blend_src_alpha: GL_ONE,
            blend_dst_alpha: GL_ZERO,
            blend_equation: GL_FUNC_ADD,
            blend_color: [0.0; 4],
            alpha_func: GL_ALWAYS,
            alpha_ref: 0.0,
            stencil_func: GL_ALWAYS,
            stencil_ref: 0,
            stencil_value_mask: u32::MAX,
            stencil_write_mask: u32::MAX,
            stencil_fail: GL_KEEP,
            stencil_depth_fail: GL_KEEP,
            stencil_depth_pass: GL_KEEP,
            logic_op: GL_COPY,
        }
    }
}

/// GL 1.4's wrapping stencil operations (Mesa accepts them in every context); values from glext.h.
const GL_INCR_WRAP: GLenum = 0x8507;
const GL_DECR_WRAP: GLenum = 0x8508;

/// The stencil buffer's bit depth.
const STENCIL_MAX: i32 = 255;

fn blend_factor(f: GLenum, is_source: bool) -> Option<BlendFactor> {
    Some(match f {
        GL_ZERO => BlendFactor::Zero,
        GL_ONE => BlendFactor::One,
        GL_SRC_COLOR => BlendFactor::SrcColor,
        GL_ONE_MINUS_SRC_COLOR => BlendFactor::OneMinusSrcColor,
        GL_DST_COLOR => BlendFactor::DstColor,
        GL_ONE_MINUS_DST_COLOR => BlendFactor::OneMinusDstColor,
        GL_SRC_ALPHA => BlendFactor::SrcAlpha,
        GL_ONE_MINUS_SRC_ALPHA => BlendFactor::OneMinusSrcAlpha,
        GL_DST_ALPHA => BlendFactor::DstAlpha,
        GL_ONE_MINUS_DST_ALPHA => BlendFactor::OneMinusDstAlpha,
        // GL 1.x allows the saturate factor for the source only.
        GL_SRC_ALPHA_SATURATE if is_source => BlendFactor::SrcAlphaSaturate,
        GL_CONSTANT_COLOR => BlendFactor::ConstantColor,
        GL_ONE_MINUS_CONSTANT_COLOR => BlendFactor::OneMinusConstantColor,
        GL_CONSTANT_ALPHA => BlendFactor::ConstantAlpha,
        GL_ONE_MINUS_CONSTANT_ALPHA => BlendFactor::OneMinusConstantAlpha,
        _ => return None,
    })
}

fn blend_equation(mode: GLenum) -> Option<BlendEquation> {
    Some(match mode {
        GL_FUNC_ADD => BlendEquation::Add,
        GL_FUNC_SUBTRACT => BlendEquation::Subtract,
        GL_FUNC_REVERSE_SUBTRACT => BlendEquation::ReverseSubtract,
        GL_MIN => BlendEquation::Min,
        GL_MAX => BlendEquation::Max,
        _ => return None,
    })
}

fn stencil_op(op: GLenum) -> Option<StencilOp> {
    Some(match op {
        GL_KEEP => StencilOp::Keep,
        GL_ZERO => StencilOp::Zero,
        GL_REPLACE => StencilOp::Replace,
        GL_INCR => StencilOp::Incr,
        GL_DECR => StencilOp::Decr,
        GL_INVERT => StencilOp::Invert,
        GL_INCR_WRAP => StencilOp::IncrWrap,
        GL_DECR_WRAP => StencilOp::DecrWrap,
        _ => return None,
    })
}

/// A comparison function (GL_NEVER ... GL_ALWAYS) as the rasterizer's; `None` if invalid.
pub fn compare_func(func: GLenum) -> Option<DepthFunc> {
    (GL_NEVER..=GL_ALWAYS).contains(&func).then(|| super::plans::depth_func(func))
}

impl Context {
    /// Validates, stores and re-plans: the common shape of every call here.
    fn set_fragment_state(&mut self, valid: bool, update: impl FnOnce(&mut FragmentState)) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if !valid {
            return self.record_error(GL_INVALID_ENUM);
        }
        update(&mut self.fragment);
        self.invalidate(Derived::DrawState);
    }

    pub fn blend_func(&mut self, src: GLenum, dst: GLenum) {
        self.blend_func_separate([src, dst], [src, dst]);
    }

    /// glBlendFuncSeparate: `[source, destination]` for the colour and for alpha.
    pub fn blend_func_separate(&mut self, rgb: [GLenum; 2], alpha: [GLenum; 2]) {
        let valid = [rgb, alpha].iter().all(|&[src, dst]| blend_factor(src, true).is_some() && blend_factor(dst, false).is_some());
        self.set_fragment_state(valid, |f| {
            [f.blend_src, f.blend_dst] = rgb;
            [f.blend_src_alpha, f.blend_dst_alpha] = alpha;
        });
    }

    pub fn blend_equation(&mut self, mode: GLenum) {
        self.set_fragment_state(blend_equation(mode).is_some(), |f| f.blend_equation = mode);
    }

    pub fn blend_color(&mut self, rgba: [f32; 4]) {
        self.set_fragment_state(true, |f| f.blend_color = rgba.map(clamp01));
    }

    pub fn alpha_func(&mut self, func: GLenum, reference: f32) {
        self.set_fragment_state(compare_func(func).is_some(), |f| {
            f.alpha_func = func;
            f.alpha_ref = clamp01(reference);
        });
    }

    pub fn stencil_func(&mut self, func: GLenum, reference: i32, mask: u32) {
        self.set_fragment_state(compare_func(func).is_some(), |f| {
            f.stencil_func = func;
            f.stencil_ref = reference;
            f.stencil_value_mask = mask;
        });
    }

    pub fn stencil_op(&mut self, fail: GLenum, depth_fail: GLenum, depth_pass: GLenum) {
        let valid = [fail, depth_fail, depth_pass].iter().all(|&op| stencil_op(op).is_some());
        self.set_fragment_state(valid, |f| {
            f.stencil_fail = fail;
            f.stencil_depth_fail = depth_fail;
            f.stencil_depth_pass = depth_pass;
        });
    }

    pub fn stencil_mask(&mut self, mask: u32) {
        self.set_fragment_state(true, |f| f.stencil_write_mask = mask);
    }

    pub fn logic_op(&mut self, op: GLenum) {
        self.set_fragment_state((GL_CLEAR..=GL_SET).contains(&op), |f| f.logic_op = op);
    }

    /// The stencil write mask as the 8-bit buffer uses it (for glClear too).
    pub fn stencil_write_mask(&self) -> u8 {
        self.fragment.stencil_write_mask as u8
    }

    /// The rasterizer's blend, alpha, stencil and logic-op settings for the enabled tests.
    pub fn fragment_test_ops(&self) -> FragmentOps {
        let f = &self.fragment;
        let alpha_test = self.caps.is_on(GL_ALPHA_TEST).then(|| (super::plans::depth_func(f.alpha_func), f.alpha_ref));
        let stencil = self.caps.is_on(GL_STENCIL_TEST).then(|| StencilState {
            func: super::plans::depth_func(f.stencil_func),
            reference: f.stencil_ref.clamp(0, STENCIL_MAX) as u8,
            value_mask: f.stencil_value_mask as u8,
            write_mask: f.stencil_write_mask as u8,
            fail: stencil_op(f.stencil_fail).unwrap_or_default(),
            depth_fail: stencil_op(f.stencil_depth_fail).unwrap_or_default(),
            depth_pass: stencil_op(f.stencil_depth_pass).unwrap_or_default(),
        });
        let factors = |src, dst| Some([blend_factor(src, true)?, blend_factor(dst, false)?]);
        let blend = match (factors(f.blend_src, f.blend_dst), factors(f.blend_src_alpha, f.blend_dst_alpha), blend_equation(f.blend_equation)) {
            (Some(rgb), Some(alpha), Some(equation)) if self.caps.is_on(GL_BLEND) => {
                Some(BlendState { rgb, alpha, equation, color: f.blend_color })
            }
            _ => None,
        };
        let logic_op = self
            .caps
            .is_on(GL_COLOR_LOGIC_OP)
            .then(|| LogicOp::ALL.get(f.logic_op.wrapping_sub(GL_CLEAR) as usize).copied())
            .flatten();
        FragmentOps { alpha_test, stencil, blend, logic_op, ..FragmentOps::default() }
    }

    /// glGet for this state; `None` when `pname` is not one of it.
    pub fn get_fragment(&self, pname: GLenum) -> Option<Values> {
        let f = &self.fragment;
        let e = |v: GLenum| Values::ints(&[v as i32]);
        Some(match pname {
            GL_BLEND_SRC => e(f.blend_src),
            GL_BLEND_DST => e(f.blend_dst),
            GL_BLEND_SRC_RGB => e(f.blend_src),
            GL_BLEND_DST_RGB => e(f.blend_dst),
            GL_BLEND_SRC_ALPHA => e(f.blend_src_alpha),
            GL_BLEND_DST_ALPHA => e(f.blend_dst_alpha),
            GL_BLEND_EQUATION => e(f.blend_equation),
            GL_BLEND_COLOR => Values::normalized(&f.blend_color.map(f64::from)),
            GL_ALPHA_TEST_FUNC => e(f.alpha_func),
            GL_ALPHA_TEST_REF => Values::normalized(&[f.alpha_ref as f64]),
            GL_STENCIL_FUNC => e(f.stencil_func),
            GL_STENCIL_REF => Values::ints(&[f.stencil_ref]),
            GL_STENCIL_VALUE_MASK => Values::ints(&[(f.stencil_value_mask & 0xFF) as i32]),
            GL_STENCIL_WRITEMASK => Values::ints(&[(f.stencil_write_mask & 0xFF) as i32]),
            GL_STENCIL_FAIL => e(f.stencil_fail),
            GL_STENCIL_PASS_DEPTH_FAIL => e(f.stencil_depth_fail),
            GL_STENCIL_PASS_DEPTH_PASS => e(f.stencil_depth_pass),
            GL_LOGIC_OP_MODE => e(f.logic_op),
            _ => return None,
        })
    }
}
