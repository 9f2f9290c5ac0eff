//! The polyhedra (cube, the other Platonic solids, the rhombic dodecahedron) and the Sierpinski
//! sponge, with freeglut 3.4's vertex, face-normal and face tables.
//!
//! freeglut gives every face its own copies of its corners (so each carries the face normal),
//! draws triangle-faced solids with one glDrawArrays(GL_TRIANGLES), splits square and pentagonal
//! faces into triangles with fixed corner patterns, and draws wire solids as one GL_LINE_LOOP per
//! face.

// The constants keep freeglut's decimal digits; they round to the same floats.
#![allow(clippy::excessive_precision, clippy::approx_constant)]

use super::shapes::{within_limit, Mesh};
use crate::gl::enums::*;

/// A polyhedron: corner positions, one unit normal per face, and each face's corners
/// counter-clockwise seen from outside.
pub struct Polyhedron {
    pub vertices: &'static [[f32; 3]],
    pub face_normals: &'static [[f32; 3]],
    pub corners_per_face: usize,
    pub faces: &'static [u8],
}

/// How freeglut splits a quad (0,1,2 0,2,3) and a pentagon (0,1,2 0,2,4 4,2,3) into triangles.
const QUAD_TRIANGLES: [usize; 6] = [0, 1, 2, 0, 2, 3];
const PENTAGON_TRIANGLES: [usize; 9] = [0, 1, 2, 0, 2, 4, 4, 2, 3];

impl Polyhedron {
    /// The mesh freeglut draws, its corners scaled by `size` (only the cube has a size).
    pub fn mesh(&self, size: Option<f32>, wire: bool) -> Mesh {
        let mut mesh = Mesh::default();
        for (face, corners) in self.faces.chunks(self.corners_per_face).enumerate() {
            for &corner in corners {
                let v = self.vertices[usize::from(corner)];
                let position = match size {
                    Some(s) => [s * v[0], s * v[1], s * v[2]],
                    None => v,
                };
                mesh.push(position, self.face_normals[face]);
            }
        }
        let n = self.corners_per_face;
        let face_count = self.faces.len() / n;
        if wire {
            for face in 0..face_count {
                mesh.push_array_part(GL_LINE_LOOP, face * n, n);
            }
            return mesh;
        }
        let split: &[usize] = match n {
            4 => &QUAD_TRIANGLES,
            5 => &PENTAGON_TRIANGLES,
            _ => {
                mesh.push_array_part(GL_TRIANGLES, 0, mesh.positions.len());
                return mesh;
            }
        };
        for face in 0..face_count {
            for &k in split {
                mesh.push_index((face * n + k) as i64);
            }
        }
        mesh.close_part(GL_TRIANGLES);
        mesh
    }
}

pub const CUBE: Polyhedron = Polyhedron {
    vertices: &[
        [0.5, 0.5, 0.5],
        [-0.5, 0.5, 0.5],
        [-0.5, -0.5, 0.5],
        [0.5, -0.5, 0.5],
        [0.5, -0.5, -0.5],
        [0.5, 0.5, -0.5],
        [-0.5, 0.5, -0.5],
        [-0.5, -0.5, -0.5],
    ],
    face_normals: &[
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    corners_per_face: 4,
    faces: &[
        0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1, 1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5,
    ],
};

/// The golden-ratio numbers freeglut's dodecahedron is built from, as it spells them.
const PHI: f32 = 1.61803398875;
const PHI_INV: f32 = 0.61803398875;
/// Components of the dodecahedron's face normals.
const DN_A: f32 = 0.525731112119;
const DN_B: f32 = 0.850650808354;

pub const DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, PHI, PHI_INV],
        [-1.0, 1.0, 1.0],
        [-PHI_INV, 0.0, PHI],
        [PHI_INV, 0.0, PHI],
        [1.0, 1.0, 1.0],
        [0.0, PHI, -PHI_INV],
        [1.0, 1.0, -1.0],
        [PHI_INV, 0.0, -PHI],
        [-PHI_INV, 0.0, -PHI],
        [-1.0, 1.0, -1.0],
        [0.0, -PHI, PHI_INV],
        [1.0, -1.0, 1.0],
        [-1.0, -1.0, 1.0],
        [0.0, -PHI, -PHI_INV],
        [-1.0, -1.0, -1.0],
        [1.0, -1.0, -1.0],
        [PHI, -PHI_INV, 0.0],
        [PHI, PHI_INV, 0.0],
        [-PHI, PHI_INV, 0.0],
        [-PHI, -PHI_INV, 0.0],
    ],
    face_normals: &[
        [0.0, DN_A, DN_B],
        [0.0, DN_A, -DN_B],
        [0.0, -DN_A, DN_B],
        [0.0, -DN_A, -DN_B],
        [DN_B, 0.0, DN_A],
        [-DN_B, 0.0, DN_A],
        [DN_B, 0.0, -DN_A],
        [-DN_B, 0.0, -DN_A],
        [DN_A, DN_B, 0.0],
        [DN_A, -DN_B, 0.0],
        [-DN_A, DN_B, 0.0],
        [-DN_A, -DN_B, 0.0],
    ],
    corners_per_face: 5,
    faces: &[
        0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 3, 2, 12, 13, 14, 8, 7, 15, //
        3, 11, 16, 17, 4, 2, 1, 18, 19, 12, 7, 6, 17, 16, 15, 8, 14, 19, 18, 9, //
        17, 6, 5, 0, 4, 16, 11, 10, 13, 15, 18, 1, 0, 5, 9, 19, 14, 13, 10, 12,
    ],
};

/// Icosahedron vertex components, as freeglut spells them.
const IV_A: f32 = 0.447213595500;
const IV_B: f32 = 0.894427191000;
const IV_C: f32 = 0.276393202252;
const IV_D: f32 = 0.850650808354;
const IV_E: f32 = 0.723606797748;
const IV_F: f32 = 0.525731112119;

pub const ICOSAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [IV_A, IV_B, 0.0],
        [IV_A, IV_C, IV_D],
        [IV_A, -IV_E, IV_F],
        [IV_A, -IV_E, -IV_F],
        [IV_A, IV_C, -IV_D],
        [-IV_A, -IV_B, 0.0],
        [-IV_A, -IV_C, IV_D],
        [-IV_A, IV_E, IV_F],
        [-IV_A, IV_E, -IV_F],
        [-IV_A, -IV_C, -IV_D],
        [-1.0, 0.0, 0.0],
    ],
    // freeglut's table, whose digits differ slightly from face to face.
    face_normals: &[
        [0.760845213037948, 0.470228201835026, 0.341640786498800],
        [0.760845213036861, -0.179611190632978, 0.552786404500000],
        [0.760845213033849, -0.581234022404097, 0.0],
        [0.760845213036861, -0.179611190632978, -0.552786404500000],
        [0.760845213037948, 0.470228201835026, -0.341640786498800],
        [0.179611190628666, 0.760845213037948, 0.552786404498399],
        [0.179611190634277, -0.290617011204044, 0.894427191000000],
        [0.179611190633958, -0.940456403667806, 0.0],
        [0.179611190634278, -0.290617011204044, -0.894427191000000],
        [0.179611190628666, 0.760845213037948, -0.552786404498399],
        [-0.179611190633958, 0.940456403667806, 0.0],
        [-0.179611190634277, 0.290617011204044, 0.894427191000000],
        [-0.179611190628666, -0.760845213037948, 0.552786404498399],
        [-0.179611190628666, -0.760845213037948, -0.552786404498399],
        [-0.179611190634277, 0.290617011204044, -0.894427191000000],
        [-0.760845213036861, 0.179611190632978, -0.552786404500000],
        [-0.760845213033849, 0.581234022404097, 0.0],
        [-0.760845213036861, 0.179611190632978, 0.552786404500000],
        [-0.760845213037948, -0.470228201835026, 0.341640786498800],
        [-0.760845213037948, -0.470228201835026, -0.341640786498800],
    ],
    corners_per_face: 3,
    faces: &[
        0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5, 0, 5, 1, 1, 8, 2, 2, 7, 3, 3, 6, 4, 4, 10, 5, 5, 9,
        1, //
        1, 9, 8, 2, 8, 7, 3, 7, 6, 4, 6, 10, 5, 10, 9, 11, 9, 10, 11, 8, 9, 11, 7, 8, 11, 6, 7, 11,
        10, 6,
    ],
};

/// √(1/3), as freeglut spells it.
const INV_SQRT3: f32 = 0.577350269189;

pub const OCTAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [0.0, 0.0, -1.0],
    ],
    face_normals: &[
        [INV_SQRT3, INV_SQRT3, INV_SQRT3],
        [INV_SQRT3, INV_SQRT3, -INV_SQRT3],
        [INV_SQRT3, -INV_SQRT3, INV_SQRT3],
        [INV_SQRT3, -INV_SQRT3, -INV_SQRT3],
        [-INV_SQRT3, INV_SQRT3, INV_SQRT3],
        [-INV_SQRT3, INV_SQRT3, -INV_SQRT3],
        [-INV_SQRT3, -INV_SQRT3, INV_SQRT3],
        [-INV_SQRT3, -INV_SQRT3, -INV_SQRT3],
    ],
    corners_per_face: 3,
    faces: &[
        0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4,
    ],
};

/// √(1/2) and √(1/8), as freeglut spells them.
const SQRT_HALF: f32 = 0.707106781187;
const SQRT_EIGHTH: f32 = 0.353553390594;

pub const RHOMBIC_DODECAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [0.0, 0.0, 1.0],
        [SQRT_HALF, 0.0, 0.5],
        [0.0, SQRT_HALF, 0.5],
        [-SQRT_HALF, 0.0, 0.5],
        [0.0, -SQRT_HALF, 0.5],
        [SQRT_HALF, SQRT_HALF, 0.0],
        [-SQRT_HALF, SQRT_HALF, 0.0],
        [-SQRT_HALF, -SQRT_HALF, 0.0],
        [SQRT_HALF, -SQRT_HALF, 0.0],
        [SQRT_HALF, 0.0, -0.5],
        [0.0, SQRT_HALF, -0.5],
        [-SQRT_HALF, 0.0, -0.5],
        [0.0, -SQRT_HALF, -0.5],
        [0.0, 0.0, -1.0],
    ],
    face_normals: &[
        [SQRT_EIGHTH, SQRT_EIGHTH, 0.5],
        [-SQRT_EIGHTH, SQRT_EIGHTH, 0.5],
        [-SQRT_EIGHTH, -SQRT_EIGHTH, 0.5],
        [SQRT_EIGHTH, -SQRT_EIGHTH, 0.5],
        [0.0, 1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, -1.0, 0.0],
        [1.0, 0.0, 0.0],
        [SQRT_EIGHTH, SQRT_EIGHTH, -0.5],
        [-SQRT_EIGHTH, SQRT_EIGHTH, -0.5],
        [-SQRT_EIGHTH, -SQRT_EIGHTH, -0.5],
        [SQRT_EIGHTH, -SQRT_EIGHTH, -0.5],
    ],
    corners_per_face: 4,
    faces: &[
        0, 1, 5, 2, 0, 2, 6, 3, 0, 3, 7, 4, 0, 4, 8, 1, 5, 10, 6, 2, 6, 11, 7, 3, //
        7, 12, 8, 4, 8, 9, 5, 1, 5, 9, 13, 10, 6, 10, 13, 11, 7, 11, 13, 12, 8, 12, 13, 9,
    ],
};

/// Tetrahedron numbers: 1/3, 2√2/3, √2/3 and √6/3, as freeglut spells them.
const T_THIRD: f32 = 0.333333333333;
const T_A: f32 = 0.942809041582;
const T_B: f32 = 0.471404520791;
const T_C: f32 = 0.816496580928;

pub const TETRAHEDRON: Polyhedron = Polyhedron {
    vertices: &[
        [1.0, 0.0, 0.0],
        [-T_THIRD, T_A, 0.0],
        [-T_THIRD, -T_B, T_C],
        [-T_THIRD, -T_B, -T_C],
    ],
    // Each face's normal is minus the corner it does not touch.
    face_normals: &[
        [-1.0, 0.0, 0.0],
        [T_THIRD, -T_A, 0.0],
        [T_THIRD, T_B, -T_C],
        [T_THIRD, T_B, T_C],
    ],
    corners_per_face: 3,
    faces: &[1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2],
};

/// freeglut's Sierpinski sponge: `levels` times, a tetrahedron replaced by four of half its
/// size at its corners; `levels` 0 is one tetrahedron of circumradius `scale` at `offset`.
/// Offsets are kept in double precision (as freeglut does), corners in single.
pub fn sierpinski_sponge(levels: i32, offset: [f64; 3], scale: f32, wire: bool) -> Option<Mesh> {
    if levels < 0 {
        return None;
    }
    let tetrahedra = 4i64.checked_pow(levels as u32).unwrap_or(i64::MAX);
    if !within_limit("glutSierpinskiSponge", tetrahedra.saturating_mul(12)) {
        return None;
    }
    let mut mesh = Mesh::default();
    push_sponge(&mut mesh, levels, offset, scale);
    let count = mesh.positions.len();
    if wire {
        for face in 0..count / 3 {
            mesh.push_array_part(GL_LINE_LOOP, face * 3, 3);
        }
    } else {
        mesh.push_array_part(GL_TRIANGLES, 0, count);
    }
    Some(mesh)
}

fn push_sponge(mesh: &mut Mesh, levels: i32, offset: [f64; 3], scale: f32) {
    let t = &TETRAHEDRON;
    if levels == 0 {
        for (face, corners) in t.faces.chunks(3).enumerate() {
            for &corner in corners {
                let v = t.vertices[usize::from(corner)];
                let at = |k: usize| offset[k] as f32 + scale * v[k];
                mesh.push([at(0), at(1), at(2)], t.face_normals[face]);
            }
        }
        return;
    }
    let half = (f64::from(scale) / 2.0) as f32;
    for v in t.vertices {
        let at = |k: usize| offset[k] + f64::from(half * v[k]);
        push_sponge(mesh, levels - 1, [at(0), at(1), at(2)], half);
    }
}
