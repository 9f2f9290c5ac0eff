//! Texture coordinate generation (GL 1.4 section 2.10.4): s, t, r and q computed from the
//! vertex's position or normal instead of taken from glTexCoord, before the texture matrix.
//!
//! The arithmetic follows the program Mesa's state tracker builds for fixed-function vertex
//! processing (softpipe runs it): eye positions normalized by a reciprocal square root, the
//! reflection vector as u - 2(n.u)n, the sphere map's 1/m as half the reciprocal square root
//! of |r + (0,0,1)|^2, and dot products summed in component order. Only what the plan's
//! functions read is computed: a plan of object-linear planes never transforms a normal.

use super::normals::NormalTransform;
use super::ObjectVertex;
use glam::{Mat4, Vec3, Vec4};

/// How one coordinate is generated (GL_TEXTURE_GEN_MODE, with its plane).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexGenFunction {
    /// The plane's dot product with the object position.
    ObjectLinear(Vec4),
    /// The plane's dot product with the eye position (the plane already taken to eye space
    /// when it was given).
    EyeLinear(Vec4),
    SphereMap,
    ReflectionMap,
    NormalMap,
}

impl TexGenFunction {
    fn reads_eye_position(self) -> bool {
        matches!(self, TexGenFunction::EyeLinear(_) | TexGenFunction::SphereMap | TexGenFunction::ReflectionMap)
    }

    fn reads_normal(self) -> bool {
        matches!(self, TexGenFunction::SphereMap | TexGenFunction::ReflectionMap | TexGenFunction::NormalMap)
    }
}

/// One unit's generation: the function of each of s, t, r, q that is generated; the others
/// keep the vertex's own coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGen {
    functions: [Option<TexGenFunction>; 4],
    reads_eye_position: bool,
    reads_normal: bool,
}

/// The eye-space inputs a vertex's functions read (zero where none reads them).
struct EyeInputs {
    position: Vec4,
    /// The normalized eye position as a direction from the eye (u).
    direction: Vec3,
    normal: Vec3,
}

impl TexGen {
    /// `None` when no coordinate is generated: then the texture stage has no work to add.
    pub fn new(functions: [Option<TexGenFunction>; 4]) -> Option<TexGen> {
        let any = |test: fn(TexGenFunction) -> bool| functions.iter().flatten().any(|&f| test(f));
        functions.iter().any(Option::is_some).then(|| TexGen {
            functions,
            reads_eye_position: any(TexGenFunction::reads_eye_position),
            reads_normal: any(TexGenFunction::reads_normal),
        })
    }

    /// The coordinates of vertex `v` whose unit was given `given`, under `modelview` and the
    /// normal transform `normals`.
    #[inline]
    pub fn generate(&self, v: &ObjectVertex, given: Vec4, modelview: &Mat4, normals: &NormalTransform) -> Vec4 {
        let eye = self.eye_inputs(v, modelview, normals);
        let mut coords = given.to_array();
        for (coordinate, function) in self.functions.iter().enumerate() {
            let Some(function) = function else { continue };
            coords[coordinate] = match function {
                TexGenFunction::ObjectLinear(plane) => dot4(*plane, v.position),
                TexGenFunction::EyeLinear(plane) => dot4(*plane, eye.position),
                TexGenFunction::SphereMap => sphere_map(reflection(eye.direction, eye.normal), coordinate),
                TexGenFunction::ReflectionMap => reflection(eye.direction, eye.normal)[coordinate.min(2)],
                TexGenFunction::NormalMap => eye.normal[coordinate.min(2)],
            };
        }
        Vec4::from_array(coords)
    }

    fn eye_inputs(&self, v: &ObjectVertex, modelview: &Mat4, normals: &NormalTransform) -> EyeInputs {
        let position = if self.reads_eye_position { *modelview * v.position } else { Vec4::ZERO };
        let direction = position.truncate();
        let direction = direction * reciprocal_sqrt(direction.dot(direction));
        let normal = if self.reads_normal { normals.apply(v.normal) } else { Vec3::ZERO };
        EyeInputs { position, direction, normal }
    }
}

/// The reflection of direction `u` off a surface of normal `n`: u - 2(n.u)n.
#[inline]
fn reflection(u: Vec3, n: Vec3) -> Vec3 {
    let twice = n.dot(u) + n.dot(u);
    u - twice * n
}

/// Coordinate `coordinate` (s or t; GL allows no other) of the sphere map of reflection `r`:
/// r/m + 1/2 with m = 2 |r + (0,0,1)|.
#[inline]
fn sphere_map(r: Vec3, coordinate: usize) -> f32 {
    let shifted = r + Vec3::Z;
    let inverse_m = reciprocal_sqrt(shifted.dot(shifted)) * 0.5;
    r[coordinate.min(2)] * inverse_m + 0.5
}

#[inline]
fn reciprocal_sqrt(x: f32) -> f32 {
    1.0 / x.sqrt()
}

/// The four products summed in component order, as a vertex program's DP4 does (glam's dot
/// adds them pairwise).
#[inline]
fn dot4(a: Vec4, b: Vec4) -> f32 {
    a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vertex(position: Vec4, normal: Vec3, texcoord: Vec4) -> ObjectVertex {
        ObjectVertex { position, normal, color: Vec4::ONE, texcoord, edge_flag: true }
    }

    #[test]
    fn no_function_means_no_generation() {
        assert_eq!(TexGen::new([None; 4]), None);
    }

    #[test]
    fn linear_planes_and_kept_coordinates() {
        let plane = Vec4::new(1.0, 2.0, 0.0, 0.5);
        let generation = TexGen::new([Some(TexGenFunction::ObjectLinear(plane)), None, None, Some(TexGenFunction::EyeLinear(Vec4::Z))]).unwrap();
        let modelview = Mat4::from_translation(Vec3::new(0.0, 0.0, -5.0));
        let normals = NormalTransform::new(&modelview, false, false);
        let v = vertex(Vec4::new(1.0, 1.0, 1.0, 1.0), Vec3::Z, Vec4::new(7.0, 8.0, 9.0, 10.0));
        assert_eq!(generation.generate(&v, v.texcoord, &modelview, &normals), Vec4::new(3.5, 8.0, 9.0, -4.0));
    }

    #[test]
    fn a_surface_facing_the_eye_maps_to_the_sphere_map_centre() {
        let generation = TexGen::new([Some(TexGenFunction::SphereMap), Some(TexGenFunction::SphereMap), None, None]).unwrap();
        let modelview = Mat4::IDENTITY;
        let normals = NormalTransform::new(&modelview, true, false);
        // Seen along -z, a normal towards the eye reflects straight back: r = (0,0,1).
        let v = vertex(Vec4::new(0.0, 0.0, -3.0, 1.0), Vec3::Z, Vec4::W);
        assert_eq!(generation.generate(&v, v.texcoord, &modelview, &normals), Vec4::new(0.5, 0.5, 0.0, 1.0));
        // A normal at 45 degrees to the view reflects sideways: r = (1,0,0), m = 2 sqrt(2).
        let v = vertex(Vec4::new(0.0, 0.0, -3.0, 1.0), Vec3::new(1.0, 0.0, 1.0), Vec4::W);
        let s = generation.generate(&v, v.texcoord, &modelview, &normals).x;
        assert!((s - (0.5 + 1.0 / (2.0 * 2f32.sqrt()))).abs() < 1e-6, "{s}");
    }

    #[test]
    fn reflection_and_normal_maps_are_eye_space_vectors() {
        let three = |f| TexGen::new([Some(f), Some(f), Some(f), None]).unwrap();
        let (reflect, normal) = (three(TexGenFunction::ReflectionMap), three(TexGenFunction::NormalMap));
        let modelview = Mat4::from_rotation_y(std::f32::consts::FRAC_PI_2);
        let normals = NormalTransform::new(&modelview, false, false);
        let v = vertex(Vec4::new(3.0, 0.0, 0.0, 1.0), Vec3::NEG_X, Vec4::W);
        // The rotation takes the object's +x to the eye's -z: the vertex lies ahead, its normal faces the eye.
        let n = normal.generate(&v, v.texcoord, &modelview, &normals);
        assert!((n - Vec4::new(0.0, 0.0, 1.0, 1.0)).abs().max_element() < 1e-6, "{n}");
        let r = reflect.generate(&v, v.texcoord, &modelview, &normals);
        assert!((r - Vec4::new(0.0, 0.0, 1.0, 1.0)).abs().max_element() < 1e-6, "{r}");
    }
}
