//! Evaluators: glMap1/glMap2 control points, glEvalCoord, glMapGrid with glEvalMesh and
//! glEvalPoint, GL_AUTO_NORMAL, and glGetMap.
//!
//! The arithmetic follows Mesa's (the reference), in single precision: a parameter maps to
//! [0, 1] as (u - u1) * (1 / (u2 - u1)); points come from the Horner form of the Bernstein
//! polynomial with binomial coefficients built up as c * (n - i) * (1 / i); with GL_AUTO_NORMAL
//! the point and both partial derivatives come from de Casteljau steps and the normal is their
//! normalised cross product; mesh parameters advance by repeated addition of the grid step.
//! Evaluated colours, normals and texture coordinates go to the emitted vertex only: the current
//! values are restored afterwards, as Mesa does.

use super::Context;
use crate::gl::enums::*;
use crate::gl::types::GLenum;
use crate::context::get::Values;
use glam::{Vec3, Vec4};
use std::sync::Arc;

/// GL_MAX_EVAL_ORDER.
pub const MAX_EVAL_ORDER: usize = 30;

/// The nine map kinds in GL enum order (GL_MAP1_COLOR_4 = 0x0D90 ... GL_MAP1_VERTEX_4 = 0x0D98,
/// and the same from GL_MAP2_COLOR_4 = 0x0DB0).
const KINDS: usize = 9;
const COLOR_4: usize = 0;
const NORMAL: usize = 2;
const TEXTURE_COORD_1: usize = 3;
const VERTEX_3: usize = 7;
const VERTEX_4: usize = 8;

/// Values per control point of each kind.
const COMPONENTS: [usize; KINDS] = [4, 1, 3, 1, 2, 3, 4, 3, 4];

/// The initial single control point of each kind (GL spec, table 6.26).
const DEFAULT_POINT: [[f32; 4]; KINDS] = [
    [1.0, 1.0, 1.0, 1.0],
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
    [0.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// One map: orders (v order 1 for a curve), domain, and the control points, stored as
/// [u index][v index][component].
#[derive(Clone, Debug, PartialEq)]
struct Map {
    order: [usize; 2],
    domain: [f32; 4],
    /// 1 / (u2 - u1) and 1 / (v2 - v1).
    inv_span: [f32; 2],
    points: Vec<f32>,
}

impl Map {
    fn initial(kind: usize) -> Map {
        Map {
            order: [1, 1],
            domain: [0.0, 1.0, 0.0, 1.0],
            inv_span: [1.0, 1.0],
            points: DEFAULT_POINT[kind][..COMPONENTS[kind]].to_vec(),
        }
    }

    fn unit_u(&self, u: f32) -> f32 {
        (u - self.domain[0]) * self.inv_span[0]
    }

    fn unit_v(&self, v: f32) -> f32 {
        (v - self.domain[2]) * self.inv_span[1]
    }
}

/// A glMapGrid: `n` steps from `from` to `to` in each direction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Grid {
    n: [i32; 2],
    from: [f32; 2],
    to: [f32; 2],
}

impl Grid {
    fn step(&self, axis: usize) -> f32 {
        (self.to[axis] - self.from[axis]) / self.n[axis] as f32
    }
}

impl Default for Grid {
    fn default() -> Self {
        Grid { n: [1, 1], from: [0.0, 0.0], to: [1.0, 1.0] }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Evaluators {
    maps: [Vec<Map>; 2],
    /// glMapGrid1 and glMapGrid2 (GL_EVAL_BIT saves these, not the maps).
    pub grids: [Grid; 2],
}

impl Default for Evaluators {
    fn default() -> Self {
        let maps = || (0..KINDS).map(Map::initial).collect();
        Evaluators { maps: [maps(), maps()], grids: [Grid::default(); 2] }
    }
}

/// Which of the two map families a target names, and its kind.
fn target_of(target: GLenum) -> Option<(usize, usize)> {
    match target {
        GL_MAP1_COLOR_4..=GL_MAP1_VERTEX_4 => Some((0, (target - GL_MAP1_COLOR_4) as usize)),
        GL_MAP2_COLOR_4..=GL_MAP2_VERTEX_4 => Some((1, (target - GL_MAP2_COLOR_4) as usize)),
        _ => None,
    }
}

/// Whether each of glMap`axes`'s domains has an extent and each order is in range.
pub fn domain_and_order_valid(axes: usize, domain: [f32; 4], order: [i32; 2]) -> bool {
    (0..axes).all(|a| domain[2 * a] != domain[2 * a + 1] && (1..=MAX_EVAL_ORDER as i32).contains(&order[a]))
}

/// Whether `target` is a map of glMap`axes` (glMap1 takes only GL_MAP1_*, glMap2 GL_MAP2_*).
pub fn target_is_for(axes: usize, target: GLenum) -> bool {
    target_of(target).is_some_and(|(dims, _)| dims + 1 == axes)
}

fn target_enum(dims: usize, kind: usize) -> GLenum {
    [GL_MAP1_COLOR_4, GL_MAP2_COLOR_4][dims] + kind as GLenum
}

/// The control points of a glMap call, read through `read(index)` from the C array.
pub struct ControlPoints<'a> {
    pub read: &'a dyn Fn(usize) -> f32,
    pub stride: [i32; 2],
    pub order: [i32; 2],
    pub domain: [f32; 4],
}

/// A glMap call's map, built from its control points when the call is made (GL copies them
/// then, also into a display list), or the error the call raises when it executes.
pub type NewMap = Result<Arc<DefinedMap>, GLenum>;

/// A map and the target it is for.
#[derive(Clone, Debug, PartialEq)]
pub struct DefinedMap {
    dims: usize,
    kind: usize,
    map: Map,
}

/// Validates a glMap1 (`points.order[1]` unused) or glMap2 call and copies its control points.
pub fn read_map(target: GLenum, points: &ControlPoints) -> NewMap {
    let (dims, kind) = target_of(target).ok_or(GL_INVALID_ENUM)?;
    let axes = dims + 1;
    let dim = COMPONENTS[kind];
    if !domain_and_order_valid(axes, points.domain, points.order) || points.stride[..axes].iter().any(|&s| s < dim as i32) {
        return Err(GL_INVALID_VALUE);
    }
    let order = [points.order[0] as usize, if dims == 1 { points.order[1] as usize } else { 1 }];
    let stride = [points.stride[0] as usize, if dims == 1 { points.stride[1] as usize } else { 0 }];
    let mut values = Vec::with_capacity(order[0] * order[1] * dim);
    for i in 0..order[0] {
        for j in 0..order[1] {
            for k in 0..dim {
                values.push((points.read)(i * stride[0] + j * stride[1] + k));
            }
        }
    }
    let domain = if dims == 1 { points.domain } else { [points.domain[0], points.domain[1], 0.0, 1.0] };
    let inv_span = [1.0 / (domain[1] - domain[0]), 1.0 / (domain[3] - domain[2])];
    Ok(Arc::new(DefinedMap { dims, kind, map: Map { order, domain, inv_span, points: values } }))
}

/// Horner's scheme for a Bezier curve of `order` points of `dim` components at `t`, as Mesa
/// computes it (s = 1 - t; c(t) = ((b0 s + C1 t b1) s + C2 t^2 b2) s + ...).
fn horner_curve(points: &[f32], stride: usize, dim: usize, order: usize, t: f32, out: &mut [f32]) {
    if order < 2 {
        out[..dim].copy_from_slice(&points[..dim]);
        return;
    }
    let s = 1.0 - t;
    let mut coefficient = (order - 1) as f32;
    for k in 0..dim {
        out[k] = s * points[k] + coefficient * t * points[stride + k];
    }
    let mut power = t * t;
    for i in 2..order {
        coefficient *= (order - i) as f32;
        coefficient *= 1.0 / i as f32;
        let p = &points[i * stride..];
        for k in 0..dim {
            out[k] = s * out[k] + coefficient * power * p[k];
        }
        power *= t;
    }
}

/// A point on a tensor-product surface by Horner in one direction, then the other, choosing the
/// order of the directions as Mesa does (the lower order first).
fn horner_surface(map: &Map, dim: usize, u: f32, v: f32, out: &mut [f32]) {
    let [uorder, vorder] = map.order;
    let row = vorder * dim;
    let mut curve = vec![0.0f32; uorder.max(vorder) * dim];
    if vorder > uorder {
        if uorder < 2 {
            return horner_curve(&map.points, dim, dim, vorder, v, out);
        }
        // A curve in v whose control points are points in u of each column.
        for j in 0..vorder {
            let column: Vec<f32> = (0..uorder).flat_map(|i| map.points[i * row + j * dim..][..dim].to_vec()).collect();
            horner_curve(&column, dim, dim, uorder, u, &mut curve[j * dim..(j + 1) * dim]);
        }
        horner_curve(&curve, dim, dim, vorder, v, out);
    } else {
        if vorder < 2 {
            return horner_curve(&map.points, row, dim, uorder, u, out);
        }
        for i in 0..uorder {
            horner_curve(&map.points[i * row..], dim, dim, vorder, v, &mut curve[i * dim..(i + 1) * dim]);
        }
        horner_curve(&curve, dim, dim, uorder, u, out);
    }
}

/// de Casteljau's algorithm down to the last two points of a curve: returns (point, the
/// difference of the last two points), the derivative direction.
fn casteljau_with_tangent(mut points: Vec<f32>, dim: usize, t: f32) -> (Vec<f32>, Vec<f32>) {
    let n = points.len() / dim;
    if n < 2 {
        return (points, vec![0.0; dim]);
    }
    let s = 1.0 - t;
    for level in 1..n - 1 {
        for i in 0..n - level {
            for k in 0..dim {
                points[i * dim + k] = s * points[i * dim + k] + t * points[(i + 1) * dim + k];
            }
        }
    }
    let point = (0..dim).map(|k| s * points[k] + t * points[dim + k]).collect();
    let tangent = (0..dim).map(|k| points[dim + k] - points[k]).collect();
    (point, tangent)
}

/// The point of a surface and its partial derivative directions in u and v.
fn surface_with_derivatives(map: &Map, dim: usize, u: f32, v: f32) -> (Vec<f32>, Vec<f32>, Vec<f32>) {
    let [uorder, vorder] = map.order;
    let at = |i: usize, j: usize| &map.points[(i * vorder + j) * dim..][..dim];
    // Collapse v in each row, then run de Casteljau in u: the point and the u direction.
    let rows: Vec<f32> = (0..uorder).flat_map(|i| {
        let row: Vec<f32> = (0..vorder).flat_map(|j| at(i, j).to_vec()).collect();
        casteljau_with_tangent(row, dim, v).0
    }).collect();
    let (point, du) = casteljau_with_tangent(rows, dim, u);
    // Collapse u in each column, then de Casteljau in v for the v direction.
    let columns: Vec<f32> = (0..vorder).flat_map(|j| {
        let column: Vec<f32> = (0..uorder).flat_map(|i| at(i, j).to_vec()).collect();
        casteljau_with_tangent(column, dim, u).0
    }).collect();
    let (_, dv) = casteljau_with_tangent(columns, dim, v);
    (point, du, dv)
}

/// The first `dim` values of `v` over (0, 0, 0, 1), as Mesa fills an evaluated attribute.
fn padded(v: &[f32]) -> Vec4 {
    let mut out = [0.0, 0.0, 0.0, 1.0];
    out[..v.len().min(4)].copy_from_slice(&v[..v.len().min(4)]);
    Vec4::from_array(out)
}

/// GL's NORMALIZE as Mesa writes it: scale by 1 / sqrt(length squared) unless it is zero.
fn normalized(n: Vec3) -> Vec3 {
    let len2 = n.x * n.x + n.y * n.y + n.z * n.z;
    if len2 == 0.0 {
        return n;
    }
    n * (1.0 / len2.sqrt())
}

impl Context {
    fn map_enabled(&self, dims: usize, kind: usize) -> bool {
        self.caps.is_on(target_enum(dims, kind))
    }

    /// glMap1 and glMap2: installs a map built when the call was made.
    pub fn map(&mut self, map: NewMap) {
        if self.refuse_inside_begin_end() {
            return;
        }
        match map {
            Err(error) => self.record_error(error),
            Ok(defined) => self.evaluators.maps[defined.dims][defined.kind] = defined.map.clone(),
        }
    }

    /// glMapGrid1 and glMapGrid2: `n`, `from` and `to` per direction (one or two).
    pub fn map_grid(&mut self, dims: usize, n: [i32; 2], from: [f32; 2], to: [f32; 2]) {
        if self.refuse_inside_begin_end() {
            return;
        }
        if n[0] < 1 || (dims == 1 && n[1] < 1) {
            return self.record_error(GL_INVALID_VALUE);
        }
        let grid = &mut self.evaluators.grids[dims];
        let axes = dims + 1;
        grid.n[..axes].copy_from_slice(&n[..axes]);
        grid.from[..axes].copy_from_slice(&from[..axes]);
        grid.to[..axes].copy_from_slice(&to[..axes]);
    }

    /// Evaluates the enabled attribute maps of one family into the current attributes.
    fn evaluate_attributes(&mut self, dims: usize, u: f32, v: f32) {
        let mut value = [0.0f32; 4];
        let mut eval = |c: &Context, kind: usize| -> Option<Vec4> {
            if !c.map_enabled(dims, kind) {
                return None;
            }
            let map = &c.evaluators.maps[dims][kind];
            let dim = COMPONENTS[kind];
            if dims == 0 {
                horner_curve(&map.points, dim, dim, map.order[0], map.unit_u(u), &mut value);
            } else {
                horner_surface(map, dim, map.unit_u(u), map.unit_v(v), &mut value);
            }
            Some(padded(&value[..dim]))
        };
        if let Some(color) = eval(self, COLOR_4) {
            self.current.color = color;
        }
        // The highest enabled texture coordinate map wins.
        if let Some(tex) = (TEXTURE_COORD_1..TEXTURE_COORD_1 + 4).rev().find_map(|k| eval(self, k)) {
            self.current.texcoords[0] = tex;
        }
        if let Some(normal) = eval(self, NORMAL) {
            self.current.normal = normal.truncate();
        }
    }

    /// The vertex map of a family that is in use: VERTEX_4 over VERTEX_3.
    fn vertex_map(&self, dims: usize) -> Option<usize> {
        [VERTEX_4, VERTEX_3].into_iter().find(|&k| self.map_enabled(dims, k))
    }

    /// glEvalCoord1: emits the evaluated vertex (if the vertex map is on) with the evaluated
    /// attributes; the current attributes are left as they were.
    pub fn eval_coord1(&mut self, u: f32) {
        let saved = self.current;
        self.evaluate_attributes(0, u, 0.0);
        if let Some(kind) = self.vertex_map(0) {
            let map = &self.evaluators.maps[0][kind];
            let dim = COMPONENTS[kind];
            let mut p = [0.0f32; 4];
            horner_curve(&map.points, dim, dim, map.order[0], map.unit_u(u), &mut p);
            let position = padded(&p[..dim]);
            self.vertex(position);
        }
        self.current = saved;
    }

    /// glEvalCoord2, with GL_AUTO_NORMAL's generated normal.
    pub fn eval_coord2(&mut self, u: f32, v: f32) {
        let saved = self.current;
        self.evaluate_attributes(1, u, v);
        if let Some(kind) = self.vertex_map(1) {
            let map = &self.evaluators.maps[1][kind];
            let dim = COMPONENTS[kind];
            let (uu, vv) = (map.unit_u(u), map.unit_v(v));
            let position = if self.caps.is_on(GL_AUTO_NORMAL) {
                let (p, du, dv) = surface_with_derivatives(map, dim, uu, vv);
                let (mut du, mut dv) = (padded(&du), padded(&dv));
                let p = padded(&p);
                if dim == 4 {
                    // The derivatives of the projected point (x/w), up to a common factor.
                    du = (du.truncate() * p.w - p.truncate() * du.w).extend(0.0);
                    dv = (dv.truncate() * p.w - p.truncate() * dv.w).extend(0.0);
                }
                self.current.normal = normalized(du.truncate().cross(dv.truncate()));
                p
            } else {
                let mut p = [0.0f32; 4];
                horner_surface(map, dim, uu, vv, &mut p);
                padded(&p[..dim])
            };
            self.vertex(position);
        }
        self.current = saved;
    }

    /// glEvalPoint1.
    pub fn eval_point1(&mut self, i: i32) {
        let grid = self.evaluators.grids[0];
        self.eval_coord1(i as f32 * grid.step(0) + grid.from[0]);
    }

    /// glEvalPoint2.
    pub fn eval_point2(&mut self, i: i32, j: i32) {
        let grid = self.evaluators.grids[1];
        self.eval_coord2(i as f32 * grid.step(0) + grid.from[0], j as f32 * grid.step(1) + grid.from[1]);
    }

    /// glEvalMesh1: GL_POINT or GL_LINE over grid steps i1..=i2.
    pub fn eval_mesh1(&mut self, mode: GLenum, i1: i32, i2: i32) {
        let prim = match mode {
            GL_POINT => GL_POINTS,
            GL_LINE => GL_LINE_STRIP,
            _ => return self.record_error(GL_INVALID_ENUM),
        };
        if self.refuse_inside_begin_end() || self.vertex_map(0).is_none() {
            return;
        }
        let grid = self.evaluators.grids[0];
        let du = grid.step(0);
        let mut u = grid.from[0] + i1 as f32 * du;
        self.begin(prim);
        for _ in i1..=i2 {
            self.eval_coord1(u);
            u += du;
        }
        self.end();
    }

    /// glEvalMesh2: GL_POINT, GL_LINE (rows then columns) or GL_FILL (one triangle strip per
    /// row) over grid steps i1..=i2, j1..=j2.
    pub fn eval_mesh2(&mut self, mode: GLenum, i1: i32, i2: i32, j1: i32, j2: i32) {
        if !matches!(mode, GL_POINT | GL_LINE | GL_FILL) {
            return self.record_error(GL_INVALID_ENUM);
        }
        if self.refuse_inside_begin_end() || self.vertex_map(1).is_none() {
            return;
        }
        let grid = self.evaluators.grids[1];
        let (du, dv) = (grid.step(0), grid.step(1));
        let (u1, v1) = (grid.from[0] + i1 as f32 * du, grid.from[1] + j1 as f32 * dv);
        // The parameters of steps first..=last, advanced by repeated addition as Mesa does.
        let steps = |start: f32, delta: f32, first: i32, last: i32| {
            (first..=last).scan(start, move |x, _| {
                let here = *x;
                *x += delta;
                Some(here)
            })
        };
        match mode {
            GL_POINT => {
                self.begin(GL_POINTS);
                for v in steps(v1, dv, j1, j2) {
                    steps(u1, du, i1, i2).for_each(|u| self.eval_coord2(u, v));
                }
                self.end();
            }
            GL_LINE => {
                for v in steps(v1, dv, j1, j2) {
                    self.begin(GL_LINE_STRIP);
                    steps(u1, du, i1, i2).for_each(|u| self.eval_coord2(u, v));
                    self.end();
                }
                for u in steps(u1, du, i1, i2) {
                    self.begin(GL_LINE_STRIP);
                    steps(v1, dv, j1, j2).for_each(|v| self.eval_coord2(u, v));
                    self.end();
                }
            }
            _ => {
                for v in steps(v1, dv, j1, j2 - 1) {
                    self.begin(GL_TRIANGLE_STRIP);
                    for u in steps(u1, du, i1, i2) {
                        self.eval_coord2(u, v);
                        self.eval_coord2(u, v + dv);
                    }
                    self.end();
                }
            }
        }
    }

    /// glGetMap: the control points, orders or domain of a map.
    pub fn get_map(&mut self, target: GLenum, query: GLenum) -> Option<Vec<f64>> {
        if self.refuse_inside_begin_end() {
            return None;
        }
        let Some((dims, kind)) = target_of(target) else {
            self.record_error(GL_INVALID_ENUM);
            return None;
        };
        let map = &self.evaluators.maps[dims][kind];
        let axes = dims + 1;
        Some(match query {
            GL_COEFF => map.points.iter().map(|&p| p as f64).collect(),
            GL_ORDER => map.order[..axes].iter().map(|&o| o as f64).collect(),
            GL_DOMAIN => map.domain[..2 * axes].iter().map(|&d| d as f64).collect(),
            _ => {
                self.record_error(GL_INVALID_ENUM);
                return None;
            }
        })
    }

    /// The glGet values of the evaluator state.
    pub fn get_evaluators(&self, pname: GLenum) -> Option<Values> {
        let [g1, g2] = &self.evaluators.grids;
        Some(match pname {
            GL_MAP1_GRID_DOMAIN => Values::floats(&[g1.from[0], g1.to[0]]),
            GL_MAP1_GRID_SEGMENTS => Values::ints(&[g1.n[0]]),
            GL_MAP2_GRID_DOMAIN => Values::floats(&[g2.from[0], g2.to[0], g2.from[1], g2.to[1]]),
            GL_MAP2_GRID_SEGMENTS => Values::ints(&g2.n),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horner_matches_the_bernstein_form() {
        let points = [0.0, 0.0, 1.0, 2.0, 3.0, 2.0, 4.0, 0.0];
        let mut out = [0.0; 2];
        horner_curve(&points, 2, 2, 4, 0.25, &mut out);
        let (s, t) = (0.75f32, 0.25f32);
        let b = [s * s * s, 3.0 * s * s * t, 3.0 * s * t * t, t * t * t];
        let x: f32 = (0..4).map(|i| b[i] * points[2 * i]).sum();
        let y: f32 = (0..4).map(|i| b[i] * points[2 * i + 1]).sum();
        assert!((out[0] - x).abs() < 1e-6 && (out[1] - y).abs() < 1e-6);
    }

    #[test]
    fn casteljau_surface_agrees_with_horner_and_gives_the_plane_normal() {
        // A flat bicubic patch in z = 0 spanning [0, 3] x [0, 3].
        let mut points = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                points.extend([i as f32, j as f32, 0.0]);
            }
        }
        let map = Map { order: [4, 4], domain: [0.0, 1.0, 0.0, 1.0], inv_span: [1.0, 1.0], points };
        let (p, du, dv) = surface_with_derivatives(&map, 3, 0.3, 0.6);
        let mut h = [0.0; 3];
        horner_surface(&map, 3, 0.3, 0.6, &mut h);
        assert!((p[0] - h[0]).abs() < 1e-5 && (p[1] - h[1]).abs() < 1e-5);
        let n = normalized(Vec3::from_slice(&du).cross(Vec3::from_slice(&dv)));
        assert!((n - Vec3::Z).length() < 1e-6);
    }

    #[test]
    fn map_errors() {
        let mut c = Context::new(4, 4);
        let read = |_: usize| 0.0f32;
        let bad_order = ControlPoints { read: &read, stride: [3, 0], order: [31, 1], domain: [0.0, 1.0, 0.0, 1.0] };
        c.map(read_map(GL_MAP1_VERTEX_3, &bad_order));
        assert_eq!(c.take_error(), GL_INVALID_VALUE);
        let short_stride = ControlPoints { read: &read, stride: [2, 0], order: [2, 1], domain: [0.0, 1.0, 0.0, 1.0] };
        c.map(read_map(GL_MAP1_VERTEX_3, &short_stride));
        assert_eq!(c.take_error(), GL_INVALID_VALUE);
        c.map(read_map(GL_LINE, &short_stride));
        assert_eq!(c.take_error(), GL_INVALID_ENUM);
    }
}
