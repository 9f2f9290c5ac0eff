//! glTexGen and glGetTexGen: the texture coordinate generation state of the active unit, and
//! the generation the vertex stages are given of each unit's (`crate::vertex::texgen`).

use crate::context::get::Values;
use crate::context::lighting::ParamShape;
use crate::context::plans::Derived;
use crate::context::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::vertex::texgen::{TexGen, TexGenFunction};
use super::MAX_TEXTURE_UNITS;
use crate::vertex::normals::NormalTransform;
use crate::vertex::ObjectVertex;
use glam::{Mat4, Vec4};

/// The capability that enables each of s, t, r and q.
const ENABLES: [GLenum; 4] = [GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q];

/// One coordinate's generation state (GL 1.5 table 6.19).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoordinateGen {
    pub mode: GLenum,
    pub object_plane: [f32; 4],
    /// In eye space: the plane as given, times the inverse of the modelview of that moment.
    pub eye_plane: [f32; 4],
}

/// The generation state of s, t, r and q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenState {
    pub coordinates: [CoordinateGen; 4],
}

impl Default for TexGenState {
    /// GL's initial state: eye-linear everywhere, s and t planes picking x and y, the others 0.
    fn default() -> Self {
        let coordinate = |plane| CoordinateGen { mode: GL_EYE_LINEAR, object_plane: plane, eye_plane: plane };
        let (x, y, zero) = ([1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0; 4]);
        TexGenState { coordinates: [coordinate(x), coordinate(y), coordinate(zero), coordinate(zero)] }
    }
}

/// How many values glTexGen{i,f,d}v reads for `pname` (by value, never as colours).
pub fn tex_gen_param_shape(pname: GLenum) -> Option<ParamShape> {
    match pname {
        GL_TEXTURE_GEN_MODE => Some(ParamShape { count: 1, color: false }),
        GL_OBJECT_PLANE | GL_EYE_PLANE => Some(ParamShape { count: 4, color: false }),
        _ => None,
    }
}

/// The index of s, t, r or q.
fn coordinate_index(coord: GLenum) -> Option<usize> {
    [GL_S, GL_T, GL_R, GL_Q].iter().position(|&c| c == coord)
}

/// Whether coordinate `index` may take `mode`: the sphere map gives s and t only, the
/// reflection and normal maps s, t and r.
fn mode_allowed(index: usize, mode: GLenum) -> bool {
    match mode {
        GL_OBJECT_LINEAR | GL_EYE_LINEAR => true,
        GL_SPHERE_MAP => index < 2,
        GL_REFLECTION_MAP | GL_NORMAL_MAP => index < 3,
        _ => false,
    }
}

/// `plane` times `inverse` on the left (a row vector times the matrix), which takes a plane
/// to the space `inverse` inverts the transform of.
fn transformed_plane(plane: [f32; 4], inverse: &Mat4) -> [f32; 4] {
    (inverse.transpose() * Vec4::from_array(plane)).to_array()
}

/// The inverse of `modelview`; the identity for a singular one, as Mesa takes it.
fn modelview_inverse(modelview: &Mat4) -> Mat4 {
    let inverse = modelview.inverse();
    if inverse.is_finite() {
        inverse
    } else {
        Mat4::IDENTITY
    }
}

impl Context {
    /// glTexGen{i,f,d}{,v}: `params` as floats. The scalar forms give one value, so a plane
    /// given to them is refused, as GL says.
    pub fn tex_gen(&mut self, coord: GLenum, pname: GLenum, params: &[f32]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        let Some(index) = coordinate_index(coord) else { return self.record_error(GL_INVALID_ENUM) };
        let coordinates = &mut self.textures.units[self.textures.active].texgen.coordinates;
        let accepted = match (pname, params) {
            (GL_TEXTURE_GEN_MODE, &[value]) if mode_allowed(index, value as GLenum) => {
                coordinates[index].mode = value as GLenum;
                true
            }
            (GL_OBJECT_PLANE, &[a, b, c, d]) => {
                coordinates[index].object_plane = [a, b, c, d];
                true
            }
            (GL_EYE_PLANE, &[a, b, c, d]) => {
                let plane = transformed_plane([a, b, c, d], &modelview_inverse(self.matrices.modelview.top()));
                self.textures.unit_mut().texgen.coordinates[index].eye_plane = plane;
                true
            }
            _ => false,
        };
        if !accepted {
            return self.record_error(GL_INVALID_ENUM);
        }
        self.invalidate(Derived::VertexStages);
    }

    /// glGetTexGen{i,f,d}v: `None` for an error (recorded). `integers`: the planes truncated
    /// toward zero, as Mesa's glGetTexGeniv gives them.
    pub fn get_tex_gen(&mut self, coord: GLenum, pname: GLenum, integers: bool) -> Option<Values> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let Some(index) = coordinate_index(coord) else {
            self.record_error(GL_INVALID_ENUM);
            return None;
        };
        let state = &self.textures.unit().texgen.coordinates[index];
        let plane = match pname {
            GL_TEXTURE_GEN_MODE => return Some(Values::ints(&[state.mode as i32])),
            GL_OBJECT_PLANE => state.object_plane,
            GL_EYE_PLANE => state.eye_plane,
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        };
        Some(if integers { Values::ints(&plane.map(|x| x as i32)) } else { Values::floats(&plane) })
    }

    /// The generation of unit `unit`'s coordinates: `None` when no coordinate's is enabled.
    pub fn texgen_plan(&self, unit: usize) -> Option<TexGen> {
        let coordinates = &self.textures.units[unit].texgen.coordinates;
        TexGen::new(std::array::from_fn(|i| {
            let state = &coordinates[i];
            self.caps.unit_is_on(unit, ENABLES[i]).then(|| match state.mode {
                GL_OBJECT_LINEAR => TexGenFunction::ObjectLinear(Vec4::from_array(state.object_plane)),
                GL_SPHERE_MAP => TexGenFunction::SphereMap,
                GL_REFLECTION_MAP => TexGenFunction::ReflectionMap,
                GL_NORMAL_MAP => TexGenFunction::NormalMap,
                _ => TexGenFunction::EyeLinear(Vec4::from_array(state.eye_plane)),
            })
        }))
    }
}

impl Context {
    /// The texture coordinates of each unit at a raster position set at `vertex`: generated
    /// where the unit generates, then through its texture matrix, as a vertex's are (whether
    /// the unit textures or not, as in Mesa).
    pub fn raster_texcoords(&self, vertex: &ObjectVertex, normals: &NormalTransform) -> [Vec4; MAX_TEXTURE_UNITS] {
        let modelview = self.matrices.modelview.top();
        std::array::from_fn(|unit| {
            let given = self.current.texcoords[unit];
            let generated = self.texgen_plan(unit).map_or(given, |texgen| texgen.generate(vertex, given, modelview, normals));
            *self.matrices.texture[unit].top() * generated
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    #[test]
    fn an_eye_plane_is_fixed_in_eye_space_when_it_is_given() {
        let mut c = Context::new(8, 8);
        c.translate(Vec3::new(0.0, 0.0, -5.0));
        c.tex_gen(GL_S, GL_EYE_PLANE, &[0.0, 0.0, 1.0, 0.0]);
        // z = 0 in object space is z = -5 in eye space: the plane z + 5 = 0.
        let plane = c.get_tex_gen(GL_S, GL_EYE_PLANE, false).unwrap();
        assert_eq!(&plane.data[..4], &[0.0, 0.0, 1.0, 5.0]);
        assert_eq!(c.take_error(), GL_NO_ERROR);
    }

    #[test]
    fn the_scalar_forms_take_no_plane_and_each_mode_its_coordinates() {
        let mut c = Context::new(8, 8);
        for (coord, pname, params) in [
            (GL_S, GL_OBJECT_PLANE, &[2.0][..]),
            (GL_R, GL_TEXTURE_GEN_MODE, &[GL_SPHERE_MAP as f32][..]),
            (GL_Q, GL_TEXTURE_GEN_MODE, &[GL_NORMAL_MAP as f32][..]),
            (GL_S + 4, GL_TEXTURE_GEN_MODE, &[GL_OBJECT_LINEAR as f32][..]),
        ] {
            c.tex_gen(coord, pname, params);
            assert_eq!(c.take_error(), GL_INVALID_ENUM, "{coord:#x} {pname:#x} {params:?}");
        }
        assert_eq!(c.textures.unit().texgen, TexGenState::default());
        c.tex_gen(GL_R, GL_TEXTURE_GEN_MODE, &[GL_REFLECTION_MAP as f32]);
        assert_eq!(c.take_error(), GL_NO_ERROR);
        assert!(c.texgen_plan(0).is_none(), "nothing enabled");
        c.set_capability(GL_TEXTURE_GEN_R, true);
        assert!(c.texgen_plan(0).is_some());
    }
}
