//! The teapot, teacup and teaspoon, evaluated as freeglut 3.4 evaluates them.
//!
//! Each object is a set of bicubic Bézier patches, evaluated on a fixed grid (8×8 points per
//! patch solid, 10×10 wire) in single precision with the Bernstein sums in freeglut's order.
//! Teapot and teacup patches are copied (rotated into the four quadrants, or mirrored across
//! the xy plane) after evaluation. Solids are drawn as one GL_TRIANGLES call with texture
//! coordinates, wires as a GL_LINE_STRIP along each grid row and column. The old GLUT's
//! glFrontFace(GL_CW) is gone: freeglut's patches wind counter-clockwise.
//!
//! freeglut computes normals only on an object's first call and keeps them when later calls
//! change the size; since they come from the scaled control points they differ from a fresh
//! computation in the last bits, so glint keeps the first call's size for normals too.

use super::shapes::Mesh;
use super::shapes_teaset_data::*;
use crate::gl::enums::*;
use std::sync::OnceLock;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Teaset {
    Teapot,
    Teacup,
    Teaspoon,
}

/// How an evaluated patch is replicated.
#[derive(Clone, Copy, PartialEq)]
enum Copies {
    /// Also rotated into the other three quadrants about the y axis.
    FourQuadrants,
    /// Also mirrored across the xy plane.
    Mirrored,
    Single,
}

struct TeasetData {
    patches: &'static [[u8; 16]],
    points: &'static [[f32; 3]],
    /// Lifts the object so it is centred on the origin (in the data's z, which becomes y).
    z_offset: f32,
    /// Patches copied into four quadrants (the first ones) before the mirrored ones; None for
    /// the teaspoon, whose patches are used as they are.
    rotated_patches: Option<usize>,
    /// Whether the first grid row of the lid top (patch 3) and bottom (patch 5) gets a fixed
    /// up / down normal: those rows collapse to a point where the cross product vanishes.
    fix_pole_normals: bool,
}

impl Teaset {
    fn data(self) -> TeasetData {
        match self {
            Teaset::Teapot => TeasetData {
                patches: &TEAPOT_PATCHES,
                points: &TEAPOT_POINTS,
                z_offset: 1.575,
                rotated_patches: Some(6),
                fix_pole_normals: true,
            },
            Teaset::Teacup => TeasetData {
                patches: &TEACUP_PATCHES,
                points: &TEACUP_POINTS,
                z_offset: 1.5121,
                rotated_patches: Some(6),
                fix_pole_normals: false,
            },
            Teaset::Teaspoon => TeasetData {
                patches: &TEASPOON_PATCHES,
                points: &TEASPOON_POINTS,
                z_offset: -0.0315,
                rotated_patches: None,
                fix_pole_normals: false,
            },
        }
    }

    /// The scale freeglut applies to the size argument: the cup and spoon data are 2.5× big.
    pub fn scale_for_size(self, size: f64) -> f32 {
        match self {
            Teaset::Teapot => size as f32,
            Teaset::Teacup | Teaset::Teaspoon => size as f32 / 2.5,
        }
    }
}

/// Grid points per patch side.
fn subdivisions(wire: bool) -> usize {
    if wire {
        10
    } else {
        8
    }
}

/// Bernstein weights of a cubic at `x` and of its derivative, in freeglut's operation order.
fn bernstein3(i: usize, x: f32) -> (f32, f32) {
    let inv = 1.0 - x;
    match i {
        0 => {
            let t = inv * inv;
            (inv * t, -3.0 * t)
        }
        1 => {
            let t = inv * inv;
            (3.0 * x * t, 3.0 * t - 6.0 * x * inv)
        }
        2 => {
            let t = x * x;
            (3.0 * t * inv, 6.0 * x * inv - 3.0 * t)
        }
        _ => {
            let t = x * x;
            (x * t, 3.0 * t)
        }
    }
}

/// Weights at each grid step: `(value[step][i], derivative[step][i])`.
fn bernstein_table(n: usize) -> (Vec<[f32; 4]>, Vec<[f32; 4]>) {
    let mut values = vec![[0.0; 4]; n];
    let mut slopes = vec![[0.0; 4]; n];
    for s in 0..n {
        let x = s as f32 / (n as f32 - 1.0);
        for i in 0..4 {
            (values[s][i], slopes[s][i]) = bernstein3(i, x);
        }
    }
    (values, slopes)
}

type ControlPoints = [[[f32; 3]; 4]; 4];

/// A patch's control points turned upright (data z becomes y) and scaled, as freeglut folds
/// its old glRotate/glScale/glTranslate into them.
fn control_points(data: &TeasetData, patch: &[u8; 16], scale: f32) -> ControlPoints {
    let mut cp = [[[0.0; 3]; 4]; 4];
    for (i, &index) in patch.iter().enumerate() {
        let p = data.points[usize::from(index)];
        cp[i / 4][i % 4] = [
            p[0] * scale / 2.0,
            (p[2] - data.z_offset) * scale / 2.0,
            -p[1] * scale / 2.0,
        ];
    }
    cp
}

fn add_scaled(sum: &mut [f32; 3], weight: f32, v: &[f32; 3]) {
    for k in 0..3 {
        sum[k] += weight * v[k];
    }
}

/// Evaluates one patch on the n×n grid (row u, column v): positions and unit normals (the
/// normalised cross product of the two partial derivatives).
fn evaluate_patch(
    cp: &ControlPoints,
    values: &[[f32; 4]],
    slopes: &[[f32; 4]],
) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let n = values.len();
    let mut positions = Vec::with_capacity(n * n);
    let mut normals = Vec::with_capacity(n * n);
    for u in 0..n {
        for v in 0..n {
            let (mut position, mut du, mut dv) = ([0.0f32; 3], [0.0f32; 3], [0.0f32; 3]);
            for i in 0..4 {
                let (mut row, mut row_slope) = ([0.0f32; 3], [0.0f32; 3]);
                for j in 0..4 {
                    add_scaled(&mut row, values[v][j], &cp[i][j]);
                    add_scaled(&mut row_slope, slopes[v][j], &cp[i][j]);
                }
                add_scaled(&mut position, values[u][i], &row);
                add_scaled(&mut du, values[u][i], &row_slope);
                add_scaled(&mut dv, slopes[u][i], &row);
            }
            let cross = [
                du[1] * dv[2] - du[2] * dv[1],
                du[2] * dv[0] - du[0] * dv[2],
                du[0] * dv[1] - du[1] * dv[0],
            ];
            let length = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
            positions.push(position);
            normals.push([cross[0] / length, cross[1] / length, cross[2] / length]);
        }
    }
    (positions, normals)
}

/// Maps a point of the first quadrant into another one.
type Turn = fn(&[f32; 3]) -> [f32; 3];

/// Appends `grid` (one evaluated patch of `n`×`n` points) to `out` with its copies.
fn push_with_copies(out: &mut Vec<[f32; 3]>, grid: &[[f32; 3]], n: usize, copies: Copies) {
    out.extend_from_slice(grid);
    match copies {
        Copies::FourQuadrants => {
            let turns: [Turn; 3] = [
                |p| [p[2], p[1], -p[0]],
                |p| [-p[0], p[1], -p[2]],
                |p| [-p[2], p[1], p[0]],
            ];
            for turn in turns {
                out.extend(grid.iter().map(turn));
            }
        }
        // Rows in reverse order keep the mirrored patch counter-clockwise.
        Copies::Mirrored => {
            for row in grid.chunks(n).rev() {
                out.extend(row.iter().map(|p| [p[0], p[1], -p[2]]));
            }
        }
        Copies::Single => {}
    }
}

/// The object's positions and normals, the normals evaluated at `normal_scale`.
fn evaluate(
    set: Teaset,
    wire: bool,
    scale: f32,
    normal_scale: f32,
) -> (Vec<[f32; 3]>, Vec<[f32; 3]>) {
    let data = set.data();
    let n = subdivisions(wire);
    let (values, slopes) = bernstein_table(n);
    let (mut positions, mut normals) = (Vec::new(), Vec::new());
    for (p, patch) in data.patches.iter().enumerate() {
        let copies = match data.rotated_patches {
            Some(rotated) if p < rotated => Copies::FourQuadrants,
            Some(_) => Copies::Mirrored,
            None => Copies::Single,
        };
        let (grid, mut grid_normals) = evaluate_patch(
            &control_points(&data, patch, normal_scale),
            &values,
            &slopes,
        );
        let grid = if scale == normal_scale {
            grid
        } else {
            evaluate_patch(&control_points(&data, patch, scale), &values, &slopes).0
        };
        if data.fix_pole_normals && (p == 3 || p == 5) {
            let up = if p == 3 { 1.0 } else { -1.0 };
            grid_normals[..n].fill([0.0, up, 0.0]);
        }
        push_with_copies(&mut positions, &grid, n, copies);
        push_with_copies(&mut normals, &grid_normals, n, copies);
    }
    (positions, normals)
}

/// The mesh of `set` at `scale` (see [`Teaset::scale_for_size`]), with normals as freeglut
/// computed them at `normal_scale`, the scale of the object's first call.
pub fn teaset_mesh(set: Teaset, wire: bool, scale: f32, normal_scale: f32) -> Mesh {
    let (positions, normals) = evaluate(set, wire, scale, normal_scale);
    let n = subdivisions(wire);
    let patch_count = positions.len() / (n * n);
    let mut mesh = Mesh {
        positions,
        normals,
        ..Mesh::default()
    };
    if wire {
        // Strips along each grid column of every patch, then along each row.
        for p in 0..patch_count {
            for c in 0..n {
                for r in 0..n {
                    mesh.push_index((n * n * p + r * n + c) as i64);
                }
                mesh.close_part(GL_LINE_STRIP);
            }
        }
        for p in 0..patch_count {
            for r in 0..n {
                mesh.push_array_part(GL_LINE_STRIP, n * n * p + r * n, n);
            }
        }
        return mesh;
    }
    let grid_coords = (0..n).flat_map(|r| {
        (0..n).map(move |c| [r as f32 / (n as f32 - 1.0), c as f32 / (n as f32 - 1.0)])
    });
    let grid_coords: Vec<[f32; 2]> = grid_coords.collect();
    for _ in 0..patch_count {
        mesh.tex_coords.extend_from_slice(&grid_coords);
    }
    // Two triangles per grid square, corner A, the two below it, then A again.
    for p in 0..patch_count {
        for r in 0..n - 1 {
            for c in 0..n - 1 {
                let a = (n * n * p + r * n + c) as i64;
                let b = a + n as i64;
                for index in [a, b, b + 1, a, b + 1, a + 1] {
                    mesh.push_index(index);
                }
            }
        }
    }
    mesh.close_part(GL_TRIANGLES);
    mesh
}

/// The mesh a program's call draws: normals keep the scale of the object's first call.
pub fn teaset_mesh_for_call(set: Teaset, wire: bool, size: f64) -> Mesh {
    static FIRST_SCALES: [OnceLock<f32>; 6] = [const { OnceLock::new() }; 6];
    let scale = set.scale_for_size(size);
    let slot = set as usize * 2 + usize::from(wire);
    let normal_scale = *FIRST_SCALES[slot].get_or_init(|| scale);
    teaset_mesh(set, wire, scale, normal_scale)
}
