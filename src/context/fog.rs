//! glFog{f,i}{,v}: the fog parameters, their glGet values and the rasterizer's fog stage.

use super::get::Values;
use super::plans::Derived;
use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::raster::{clamp01, FogMode, FogState};

#[derive(Clone, Debug, PartialEq)]
pub struct FogParams {
    pub mode: GLenum,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    pub color: [f32; 4],
    /// Colour-index fog; kept for glGet only.
    pub index: f32,
    /// GL_FOG_COORDINATE_SOURCE: GL_FRAGMENT_DEPTH (the eye distance) or GL_FOG_COORDINATE.
    pub coord_source: GLenum,
}

impl Default for FogParams {
    fn default() -> Self {
        FogParams { mode: GL_EXP, density: 1.0, start: 0.0, end: 1.0, color: [0.0; 4], index: 0.0, coord_source: GL_FRAGMENT_DEPTH }
    }
}

/// log2(e) and 1/sqrt(ln 2), the constants Mesa folds into its fog parameters (in double, then
/// rounded to float, as Mesa computes them).
const LOG2_E: f64 = std::f64::consts::LOG2_E;
const ONE_OVER_SQRT_LN2: f64 = 1.201_122_408_786_449_8;

impl FogParams {
    /// The fog stage for a fog coordinate in varying `coord_varying`.
    pub fn stage(&self, coord_varying: usize) -> FogState {
        let mode = match self.mode {
            GL_LINEAR => FogMode::Linear,
            GL_EXP2 => FogMode::Exp2,
            _ => FogMode::Exp,
        };
        // Mesa's precomputed parameters: a single multiply-add for linear fog.
        let linear_scale = if self.end == self.start { 1.0 } else { -1.0 / (self.end - self.start) };
        FogState {
            mode,
            coord_varying,
            color: [self.color[0], self.color[1], self.color[2]],
            linear_scale,
            linear_bias: self.end * -linear_scale,
            exp_scale: (self.density as f64 * LOG2_E) as f32,
            exp2_scale: (self.density as f64 * ONE_OVER_SQRT_LN2) as f32,
        }
    }
}

impl Context {
    /// glFog with the parameter's values (one, or four for GL_FOG_COLOR) as floats.
    pub fn fog(&mut self, pname: GLenum, values: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(&first) = values.first() else { return self.record_error(GL_INVALID_VALUE) };
        let fog = &mut self.fog;
        match pname {
            GL_FOG_MODE => match first as GLenum {
                mode @ (GL_LINEAR | GL_EXP | GL_EXP2) => fog.mode = mode,
                _ => return self.record_error(GL_INVALID_ENUM),
            },
            GL_FOG_DENSITY if first < 0.0 => return self.record_error(GL_INVALID_VALUE),
            GL_FOG_DENSITY => fog.density = first,
            GL_FOG_START => fog.start = first,
            GL_FOG_END => fog.end = first,
            GL_FOG_INDEX => fog.index = first,
            GL_FOG_COORDINATE_SOURCE => match first as GLenum {
                source @ (GL_FOG_COORDINATE | GL_FRAGMENT_DEPTH) => {
                    fog.coord_source = source;
                    // Where the vertex stages take the coordinate from.
                    return self.invalidate(Derived::All);
                }
                _ => return self.record_error(GL_INVALID_ENUM),
            },
            GL_FOG_COLOR if values.len() >= 4 => {
                for (c, &v) in fog.color.iter_mut().zip(values) {
                    *c = clamp01(v);
                }
            }
            _ => return self.record_error(GL_INVALID_ENUM),
        }
        self.invalidate(Derived::DrawState);
    }

    /// Whether fog is on (GL_FOG).
    pub fn fog_enabled(&self) -> bool {
        self.caps.is_on(GL_FOG)
    }

    pub fn get_fog(&self, pname: GLenum) -> Option<Values> {
        let f = &self.fog;
        Some(match pname {
            GL_FOG_MODE => Values::ints(&[f.mode as i32]),
            GL_FOG_DENSITY => Values::floats(&[f.density]),
            GL_FOG_START => Values::floats(&[f.start]),
            GL_FOG_END => Values::floats(&[f.end]),
            GL_FOG_INDEX => Values::floats(&[f.index]),
            GL_FOG_COORDINATE_SOURCE => Values::ints(&[f.coord_source as i32]),
            GL_FOG_COLOR => Values::normalized(&f.color.map(f64::from)),
            _ => return None,
        })
    }
}
