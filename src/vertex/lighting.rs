//! Fixed-function lighting (OpenGL 1.5 section 2.14): the values the equation reads (lights,
//! materials, the light model: GL's state as plain values, which `context/lighting.rs` sets and
//! validates) and, in `lighting_plan.rs`, the equation evaluated per vertex (Gouraud and flat)
//! or per pixel (GL_PHONG_WIN).

use glam::{Vec3, Vec4};

#[path = "lighting_plan.rs"]
mod plan;
#[cfg(test)]
pub(crate) use plan::fixtures;
pub use plan::{LightEnables, LightingPlan, PixelLightingShader, Vec3Lanes};

/// GL_MAX_LIGHTS.
pub const MAX_LIGHTS: usize = 8;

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
    /// glColorMaterial's initial mode, GL_AMBIENT_AND_DIFFUSE.
    pub const AMBIENT_AND_DIFFUSE: Tracked = Tracked { ambient: true, diffuse: true, specular: false, emission: false };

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

/// What the lighting equation reads of GL's lighting state, as plain values: the context
/// validates and stores glLight, glLightModel and glMaterial here (and keeps what only GL's
/// side needs, such as which colours glColorMaterial names).
#[derive(Clone, Debug, PartialEq)]
pub struct LightingInputs {
    pub lights: [Light; MAX_LIGHTS],
    /// Indexed by [`FRONT`] and [`BACK`].
    pub materials: [Material; 2],
    pub model: LightModel,
}

impl Default for LightingInputs {
    fn default() -> Self {
        LightingInputs { lights: std::array::from_fn(Light::initial), materials: [Material::default(); 2], model: LightModel::default() }
    }
}
