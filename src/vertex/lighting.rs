//! Fixed-function lighting (OpenGL 1.5 section 2.14): the state glLight, glLightModel,
//! glMaterial and glColorMaterial set, and (in `lighting_plan.rs`) the equation evaluated per
//! vertex (Gouraud and flat) or per pixel (GL_PHONG_WIN).

use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::get::Values;
use glam::{Vec3, Vec4};

#[path = "lighting_plan.rs"]
mod plan;
#[cfg(test)]
pub(crate) use plan::fixtures;
pub use plan::{LightEnables, LightingPlan, PixelLightingShader, Vec3Lanes};

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;
/// GL's largest shininess and spot exponent.
pub const MAX_EXPONENT: f32 = 128.0;

/// Indices of the two materials.
pub const FRONT: usize = 0;
pub const BACK: usize = 1;

/// The colours lighting produces for one vertex (or pixel), clamped to [0, 1].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LitColors {
    pub front: Vec4,
    pub front_secondary: Vec4,
    pub back: Vec4,
    pub back_secondary: Vec4,
}

/// One light source as glLight left it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    /// Eye coordinates: transformed by the modelview matrix current when glLight was called.
    pub position: Vec4,
    /// Eye coordinates, by the upper 3x3 of the modelview at the time of the call.
    pub spot_direction: Vec3,
    pub spot_exponent: f32,
    /// Degrees: 180 (no spot) or in [0, 90].
    pub spot_cutoff: f32,
    /// Constant, linear and quadratic.
    pub attenuation: Vec3,
}

impl Light {
    /// GL's initial values: light 0 is white, the others black; all shine down -z from +z.
    fn initial(index: usize) -> Self {
        let colour = if index == 0 { Vec4::ONE } else { Vec4::new(0.0, 0.0, 0.0, 1.0) };
        Light {
            ambient: Vec4::new(0.0, 0.0, 0.0, 1.0),
            diffuse: colour,
            specular: colour,
            position: Vec4::new(0.0, 0.0, 1.0, 0.0),
            spot_direction: Vec3::new(0.0, 0.0, -1.0),
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: Vec3::new(1.0, 0.0, 0.0),
        }
    }
}

/// One face's material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: Vec4,
    pub diffuse: Vec4,
    pub specular: Vec4,
    pub emission: Vec4,
    pub shininess: f32,
    /// Colour-index lighting only; kept for glGetMaterial.
    pub color_indexes: Vec3,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: Vec4::new(0.2, 0.2, 0.2, 1.0),
            diffuse: Vec4::new(0.8, 0.8, 0.8, 1.0),
            specular: Vec4::new(0.0, 0.0, 0.0, 1.0),
            emission: Vec4::new(0.0, 0.0, 0.0, 1.0),
            shininess: 0.0,
            color_indexes: Vec3::new(0.0, 1.0, 1.0),
        }
    }
}

/// glLightModel state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: Vec4,
    pub local_viewer: bool,
    pub two_side: bool,
    /// GL_LIGHT_MODEL_COLOR_CONTROL is GL_SEPARATE_SPECULAR_COLOR.
    pub separate_specular: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel { ambient: Vec4::new(0.2, 0.2, 0.2, 1.0), local_viewer: false, two_side: false, separate_specular: false }
    }
}

/// Which material colours follow the current colour under GL_COLOR_MATERIAL, for one face.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tracked {
    pub ambient: bool,
    pub diffuse: bool,
    pub specular: bool,
    pub emission: bool,
}

impl Tracked {
    pub fn any(&self) -> bool {
        self.ambient || self.diffuse || self.specular || self.emission
    }

    /// `material` with the tracked colours replaced by `color`.
    pub fn apply(&self, material: &Material, color: Vec4) -> Material {
        let pick = |tracked: bool, own: Vec4| if tracked { color } else { own };
        Material {
            ambient: pick(self.ambient, material.ambient),
            diffuse: pick(self.diffuse, material.diffuse),
            specular: pick(self.specular, material.specular),
            emission: pick(self.emission, material.emission),
            ..*material
        }
    }
}

/// glColorMaterial(face, mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ColorMaterial {
    pub face: GLenum,
    pub mode: GLenum,
}

impl Default for ColorMaterial {
    fn default() -> Self {
        ColorMaterial { face: GL_FRONT_AND_BACK, mode: GL_AMBIENT_AND_DIFFUSE }
    }
}

impl ColorMaterial {
    /// The colours that track the current colour on face `face` (FRONT or BACK).
    pub fn tracked(&self, face: usize) -> Tracked {
        let on_face = match self.face {
            GL_FRONT => face == FRONT,
            GL_BACK => face == BACK,
            _ => true,
        };
        if !on_face {
            return Tracked::default();
        }
        Tracked {
            ambient: matches!(self.mode, GL_AMBIENT | GL_AMBIENT_AND_DIFFUSE),
            diffuse: matches!(self.mode, GL_DIFFUSE | GL_AMBIENT_AND_DIFFUSE),
            specular: self.mode == GL_SPECULAR,
            emission: self.mode == GL_EMISSION,
        }
    }
}

/// Everything lighting depends on, except the enables (which live with the other capabilities).
#[derive(Clone, Debug, PartialEq)]
pub struct LightingState {
    pub lights: [Light; MAX_LIGHTS],
    /// Indexed by [`FRONT`] and [`BACK`].
    pub materials: [Material; 2],
    pub model: LightModel,
    pub color_material: ColorMaterial,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            lights: std::array::from_fn(Light::initial),
            materials: [Material::default(); 2],
            model: LightModel::default(),
            color_material: ColorMaterial::default(),
        }
    }
}

impl LightingState {
    /// GL_COLOR_MATERIAL: copies `color` into the material colours glColorMaterial names, as GL
    /// does whenever the current colour changes while it is enabled.
    pub fn track_color(&mut self, color: Vec4) {
        for face in [FRONT, BACK] {
            let tracked = self.color_material.tracked(face);
            self.materials[face] = tracked.apply(&self.materials[face], color);
        }
    }

    /// The value of a lighting pname for glGet, or `None` when it is not lighting state.
    pub fn get(&self, pname: u32) -> Option<Values> {
        let enum_value = |e: GLenum| Values::ints(&[e as i32]);
        Some(match pname {
            GL_LIGHT_MODEL_AMBIENT => Values::normalized(&self.model.ambient.to_array().map(f64::from)),
            GL_LIGHT_MODEL_LOCAL_VIEWER => Values::bools(&[self.model.local_viewer]),
            GL_LIGHT_MODEL_TWO_SIDE => Values::bools(&[self.model.two_side]),
            GL_LIGHT_MODEL_COLOR_CONTROL => {
                enum_value(if self.model.separate_specular { GL_SEPARATE_SPECULAR_COLOR } else { GL_SINGLE_COLOR })
            }
            GL_COLOR_MATERIAL_FACE => enum_value(self.color_material.face),
            GL_COLOR_MATERIAL_PARAMETER => enum_value(self.color_material.mode),
            GL_MAX_LIGHTS => Values::ints(&[MAX_LIGHTS as i32]),
            _ => return None,
        })
    }
}
