//! Fixed-function lighting (OpenGL 1.5 section 2.14): the state glLight, glLightModel,
//! glMaterial and glColorMaterial set, and the equation evaluated per vertex (Gouraud and flat)
//! or per pixel (GL_PHONG_WIN). First version: the state and a plan with the complete interface;
//! the equation is filled in with the lighting work.

use glam::{Vec3, Vec4};

/// The colours lighting produces for one vertex (or pixel).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LitColors {
    pub front: Vec4,
    pub front_secondary: Vec4,
    pub back: Vec4,
    pub back_secondary: Vec4,
}

/// Everything lighting depends on.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct LightingState {}

/// The lighting work chosen once per state change.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct LightingPlan {
    two_sided: bool,
    separate_specular: bool,
}

impl LightingPlan {
    pub fn new(_state: &LightingState) -> Self {
        LightingPlan::default()
    }

    pub fn two_sided(&self) -> bool {
        self.two_sided
    }

    pub fn separate_specular(&self) -> bool {
        self.separate_specular
    }

    /// Lights a point at eye position `eye` with eye-space normal `normal`; `color` is the
    /// current colour (used by GL_COLOR_MATERIAL).
    pub fn light(&self, _eye: Vec4, _normal: Vec3, color: Vec4, out: &mut LitColors) {
        out.front = color;
        out.back = color;
    }
}

impl LightingPlan {
    /// Per-pixel lighting (GL_PHONG_WIN) from interpolated inputs laid out as
    /// [`super::layout`] says: eye position, eye normal (renormalised here), vertex colour.
    pub fn shade_pixel(&self, v: &[f32; crate::raster::MAX_VARYINGS], back_facing: bool) -> [f32; 4] {
        use super::layout::*;
        let eye = Vec4::new(v[EYE_POSITION], v[EYE_POSITION + 1], v[EYE_POSITION + 2], 1.0);
        let normal = Vec3::new(v[EYE_NORMAL], v[EYE_NORMAL + 1], v[EYE_NORMAL + 2]).normalize_or_zero();
        let color = Vec4::new(v[VERTEX_COLOR], v[VERTEX_COLOR + 1], v[VERTEX_COLOR + 2], v[VERTEX_COLOR + 3]);
        let mut lit = LitColors::default();
        self.light(eye, normal, color, &mut lit);
        let c = if back_facing && self.two_sided { lit.back + lit.back_secondary } else { lit.front + lit.front_secondary };
        c.to_array()
    }
}

impl LightingState {
    /// The value of a lighting pname for glGet, or `None` when it is not lighting state.
    pub fn get(&self, _pname: u32) -> Option<crate::context::get::Values> {
        None
    }
}
