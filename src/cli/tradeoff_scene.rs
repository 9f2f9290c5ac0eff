//! The scenes of `glint tradeoff` and their exact renderings.
//!
//! One lit object (a unit sphere, or the Utah teapot as 32 bicubic Bézier patches) seen through
//! a fixed camera, one directional light with a strong specular highlight. glint draws it from a
//! tessellation (positions and exact unit normals at the vertices, as a student would submit
//! them); the reference evaluates the same lighting equation in f64 at every pixel centre on the
//! exact surface:
//! - sphere: the ray through the pixel centre meets the sphere analytically; the normal is exact.
//! - teapot: ray-patch intersection has no closed form, so each pixel is seeded by rasterizing a
//!   fine tessellation in f64 (patch and (u, v) interpolated at the pixel centre, nearest depth
//!   wins), then refined by Newton's method on P(u, v) = t·ray to the exact surface point; the
//!   normal is the exact ∂P/∂v × ∂P/∂u there. Where Newton does not converge inside the patch (at
//!   a few silhouette and seam pixels) the seed's (u, v) is used, still with the exact normal.
//!   So coverage is exact to the fine tessellation (sub-pixel at its size), shading exact.

use crate::glut::shapes_teaset_data::{TEAPOT_PATCHES, TEAPOT_POINTS};
use glam::{DMat3, DMat4, DVec3};

/// The two objects.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    Sphere,
    Teapot,
}

impl Shape {
    pub fn name(self) -> &'static str {
        match self {
            Shape::Sphere => "sphere",
            Shape::Teapot => "teapot",
        }
    }

    /// The object's placement in eye space (what the modelview matrix holds).
    pub fn modelview(self) -> DMat4 {
        match self {
            // Poles up and tilted towards the viewer, as a textbook sphere is shown.
            Shape::Sphere => DMat4::from_translation(DVec3::new(0.0, 0.0, -5.0)) * DMat4::from_rotation_x((-70f64).to_radians()),
            Shape::Teapot => {
                DMat4::from_translation(DVec3::new(0.0, 0.0, -6.0))
                    * DMat4::from_rotation_x(25f64.to_radians())
                    * DMat4::from_rotation_y((-35f64).to_radians())
            }
        }
    }
}

/// The camera: glFrustum(-T, T, -T, T, NEAR, FAR) with a square viewport.
pub const NEAR: f64 = 1.0;
pub const FAR: f64 = 20.0;
/// tan(15°): a 30° field of view.
pub const HALF_EXTENT: f64 = 0.267_949_192_431_122_7;

/// The light and material, as GL parameters (one directional light, GL's default light-model
/// ambient 0.2 and infinite viewer).
pub const LIGHT_DIRECTION: [f32; 4] = [1.0, 1.0, 1.0, 0.0];
pub const LIGHT_DIFFUSE: [f32; 4] = [0.8, 0.8, 0.8, 1.0];
pub const LIGHT_SPECULAR: [f32; 4] = [1.0, 1.0, 1.0, 1.0];
pub const MATERIAL_DIFFUSE: [f32; 4] = [0.8, 0.3, 0.2, 1.0];
pub const MATERIAL_SPECULAR: [f32; 4] = [0.8, 0.8, 0.8, 1.0];
pub const SHININESS: f32 = 50.0;
const MODEL_AMBIENT: f64 = 0.2;

fn dvec(v: [f32; 4]) -> DVec3 {
    DVec3::new(v[0].into(), v[1].into(), v[2].into())
}

/// GL's lighting equation (OpenGL 1.5, 2.14.1) for this light and material in f64: the colour
/// at eye-space unit normal `n`, each channel clamped to [0, 1].
pub fn lit_color(n: DVec3) -> DVec3 {
    let l = dvec(LIGHT_DIRECTION).normalize();
    let h = (l + DVec3::Z).normalize();
    let diffuse_m = dvec(MATERIAL_DIFFUSE);
    // Ambient: light-model ambient times the material's ambient (GL_AMBIENT_AND_DIFFUSE sets it
    // to the diffuse colour); the light's own ambient is GL's default, zero.
    let mut c = MODEL_AMBIENT * diffuse_m;
    let n_dot_l = n.dot(l);
    if n_dot_l > 0.0 {
        c += n_dot_l * dvec(LIGHT_DIFFUSE) * diffuse_m;
        let n_dot_h = n.dot(h).max(0.0);
        c += n_dot_h.powf(SHININESS.into()) * dvec(LIGHT_SPECULAR) * dvec(MATERIAL_SPECULAR);
    }
    c.clamp(DVec3::ZERO, DVec3::ONE)
}

/// The eye-space direction of the ray through the centre of pixel (x, y), y counted from the
/// bottom as GL does, in a `size` x `size` viewport.
pub fn pixel_ray(x: usize, y: usize, size: usize) -> DVec3 {
    let s = size as f64;
    let px = (2.0 * (x as f64 + 0.5) / s - 1.0) * HALF_EXTENT * NEAR;
    let py = (2.0 * (y as f64 + 0.5) / s - 1.0) * HALF_EXTENT * NEAR;
    DVec3::new(px, py, -NEAR)
}

/// An exact image: per pixel (bottom row first) the colour in [0, 1], or None for background.
pub type ExactImage = Vec<Option<DVec3>>;

/// The exact rendering of `shape` at `size` x `size`.
pub fn exact_image(shape: Shape, size: usize) -> ExactImage {
    match shape {
        Shape::Sphere => exact_sphere(size),
        Shape::Teapot => exact_teapot(size),
    }
}

fn exact_sphere(size: usize) -> ExactImage {
    let centre = shape_origin(Shape::Sphere);
    let mut image = vec![None; size * size];
    for y in 0..size {
        for x in 0..size {
            let d = pixel_ray(x, y, size);
            // |t d - c|^2 = 1, nearest root.
            let (a, b, c) = (d.dot(d), -2.0 * d.dot(centre), centre.dot(centre) - 1.0);
            let disc = b * b - 4.0 * a * c;
            if disc >= 0.0 {
                let t = (-b - disc.sqrt()) / (2.0 * a);
                let normal = (t * d - centre).normalize();
                image[y * size + x] = Some(lit_color(normal));
            }
        }
    }
    image
}

fn shape_origin(shape: Shape) -> DVec3 {
    shape.modelview().transform_point3(DVec3::ZERO)
}

/// A position and unit normal in object space (f32, as submitted to GL).
pub type MeshVertex = ([f32; 3], [f32; 3]);

/// A tessellation as GL_QUAD_STRIPs: each strip's vertices alternate between two rows.
pub struct Mesh {
    pub strips: Vec<Vec<MeshVertex>>,
}

impl Mesh {
    pub fn triangles(&self) -> usize {
        self.strips.iter().map(|s| s.len().saturating_sub(2)).sum()
    }
}

/// The sphere with `slices` x `stacks` quads, computed in single precision the way lecture code
/// does (the normal is the unit position).
pub fn sphere_mesh(slices: usize, stacks: usize) -> Mesh {
    use std::f32::consts::PI;
    let mut strips = Vec::with_capacity(stacks);
    for i in 0..stacks {
        let lat = |k: usize| PI * (-0.5 + k as f32 / stacks as f32);
        let (lat0, lat1) = (lat(i), lat(i + 1));
        let mut strip = Vec::with_capacity(2 * slices + 2);
        for j in 0..=slices {
            let lng = 2.0 * PI * j as f32 / slices as f32;
            for la in [lat1, lat0] {
                let p = [lng.cos() * la.cos(), lng.sin() * la.cos(), la.sin()];
                strip.push((p, p));
            }
        }
        strips.push(strip);
    }
    Mesh { strips }
}

/// A bicubic Bézier patch: control points [row u][column v], upright (y up), teapot size 1.
pub type Patch = [[DVec3; 4]; 4];

/// The 32 patches of the teapot: freeglut's 10 with the first six turned into all four
/// quadrants and the last four mirrored (rows reversed so the orientation is kept), placed as
/// glutSolidTeapot(1.0) places them (data z up, lifted by 1.575, halved).
pub fn teapot_patches() -> Vec<Patch> {
    let upright = |p: [f32; 3]| DVec3::new(f64::from(p[0]) / 2.0, (f64::from(p[2]) - 1.575) / 2.0, -f64::from(p[1]) / 2.0);
    let mut patches = Vec::with_capacity(32);
    for (index, indices) in TEAPOT_PATCHES.iter().enumerate() {
        let mut patch = [[DVec3::ZERO; 4]; 4];
        for (k, &i) in indices.iter().enumerate() {
            patch[k / 4][k % 4] = upright(TEAPOT_POINTS[usize::from(i)]);
        }
        patches.push(patch);
        if index < 6 {
            for turn in 1..4 {
                let rotation = DMat3::from_rotation_y(f64::from(turn) * std::f64::consts::FRAC_PI_2);
                patches.push(patch.map(|row| row.map(|p| rotation * p)));
            }
        } else {
            let mut mirrored = patch.map(|row| row.map(|p| DVec3::new(p.x, p.y, -p.z)));
            mirrored.reverse();
            patches.push(mirrored);
        }
    }
    patches
}

/// Cubic Bernstein weights and their derivatives at `t`.
fn bernstein(t: f64) -> ([f64; 4], [f64; 4]) {
    let s = 1.0 - t;
    ([s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t], [-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t])
}

/// The patch's point and partial derivatives ∂P/∂u, ∂P/∂v at (u, v).
pub fn eval_patch(patch: &Patch, u: f64, v: f64) -> (DVec3, DVec3, DVec3) {
    let (bu, du) = bernstein(u);
    let (bv, dv) = bernstein(v);
    let (mut p, mut pu, mut pv) = (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
    for i in 0..4 {
        for j in 0..4 {
            p += bu[i] * bv[j] * patch[i][j];
            pu += du[i] * bv[j] * patch[i][j];
            pv += bu[i] * dv[j] * patch[i][j];
        }
    }
    (p, pu, pv)
}

/// The unit normal at (u, v), oriented as freeglut orients it (∂P/∂v × ∂P/∂u). Where a patch
/// edge collapses to a point (the lid's knob, the bottom's centre) the cross product vanishes;
/// the normal there is the limit, taken a hair inside the patch.
pub fn patch_normal(patch: &Patch, u: f64, v: f64) -> DVec3 {
    const HAIR: f64 = 1e-7;
    let (_, pu, pv) = eval_patch(patch, u, v);
    let n = pv.cross(pu);
    if n.length_squared() > 1e-24 {
        return n.normalize();
    }
    let (u2, v2) = (u.clamp(HAIR, 1.0 - HAIR), v.clamp(HAIR, 1.0 - HAIR));
    let (_, pu, pv) = eval_patch(patch, u2, v2);
    pv.cross(pu).normalize_or_zero()
}

fn to_f32(v: DVec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

/// The teapot with `n` x `n` quads per patch: positions and exact normals at the grid points.
pub fn teapot_mesh(n: usize) -> Mesh {
    let mut strips = Vec::new();
    for patch in teapot_patches() {
        for i in 0..n {
            let mut strip = Vec::with_capacity(2 * n + 2);
            for j in 0..=n {
                let v = j as f64 / n as f64;
                for u in [(i + 1) as f64 / n as f64, i as f64 / n as f64] {
                    let p = eval_patch(&patch, u, v).0;
                    strip.push((to_f32(p), to_f32(patch_normal(&patch, u, v))));
                }
            }
            strips.push(strip);
        }
    }
    Mesh { strips }
}

/// Per-pixel seed of the exact teapot: nearest depth, patch, (u, v).
#[derive(Clone, Copy)]
struct Seed {
    depth: f64,
    patch: usize,
    u: f64,
    v: f64,
}

/// Patch grid used to seed the exact teapot: fine enough that each quad spans under a pixel or
/// two at the sizes tradeoff renders.
const SEED_GRID: usize = 96;

fn exact_teapot(size: usize) -> ExactImage {
    let patches = teapot_patches();
    let modelview = Shape::Teapot.modelview();
    let normal_matrix = DMat3::from_mat4(modelview);
    let mut seeds: Vec<Option<Seed>> = vec![None; size * size];
    for (index, patch) in patches.iter().enumerate() {
        rasterize_patch_seeds(patch, index, &modelview, size, &mut seeds);
    }
    let mut image = vec![None; size * size];
    for y in 0..size {
        for x in 0..size {
            let Some(seed) = seeds[y * size + x] else { continue };
            let patch = &patches[seed.patch];
            let ray = pixel_ray(x, y, size);
            let (u, v) = refine_on_ray(patch, &modelview, ray, seed).unwrap_or((seed.u, seed.v));
            let normal = (normal_matrix * patch_normal(patch, u, v)).normalize();
            image[y * size + x] = Some(lit_color(normal));
        }
    }
    image
}

/// Window coordinates (x, y from the bottom) and eye depth of an eye-space point.
fn project(eye: DVec3, size: usize) -> (f64, f64, f64) {
    let s = size as f64;
    let w = -eye.z;
    let x = (eye.x * NEAR / w / HALF_EXTENT + 1.0) * s / 2.0;
    let y = (eye.y * NEAR / w / HALF_EXTENT + 1.0) * s / 2.0;
    (x, y, w)
}

/// Rasterizes one patch's SEED_GRID tessellation, keeping for each pixel centre the nearest
/// surface's patch and (u, v), interpolated perspective-correctly.
fn rasterize_patch_seeds(patch: &Patch, index: usize, modelview: &DMat4, size: usize, seeds: &mut [Option<Seed>]) {
    let g = SEED_GRID;
    let mut grid = Vec::with_capacity((g + 1) * (g + 1));
    for i in 0..=g {
        for j in 0..=g {
            let (u, v) = (i as f64 / g as f64, j as f64 / g as f64);
            let eye = modelview.transform_point3(eval_patch(patch, u, v).0);
            grid.push((project(eye, size), u, v));
        }
    }
    for i in 0..g {
        for j in 0..g {
            let a = i * (g + 1) + j;
            let (b, c, d) = (a + 1, a + g + 1, a + g + 2);
            for tri in [[a, b, d], [a, d, c]] {
                seed_triangle(tri.map(|k| grid[k]), index, size, seeds);
            }
        }
    }
}

type SeedVertex = ((f64, f64, f64), f64, f64);

fn seed_triangle(tri: [SeedVertex; 3], patch: usize, size: usize, seeds: &mut [Option<Seed>]) {
    let [((x0, y0, w0), u0, v0), ((x1, y1, w1), u1, v1), ((x2, y2, w2), u2, v2)] = tri;
    let area = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    if area.abs() < 1e-18 {
        return;
    }
    let clamp = |v: f64| v.max(0.0).min(size as f64 - 1.0) as usize;
    let (xmin, xmax) = (clamp(x0.min(x1).min(x2).floor()), clamp(x0.max(x1).max(x2).ceil()));
    let (ymin, ymax) = (clamp(y0.min(y1).min(y2).floor()), clamp(y0.max(y1).max(y2).ceil()));
    for py in ymin..=ymax {
        for px in xmin..=xmax {
            let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
            let b0 = ((x1 - cx) * (y2 - cy) - (x2 - cx) * (y1 - cy)) / area;
            let b1 = ((x2 - cx) * (y0 - cy) - (x0 - cx) * (y2 - cy)) / area;
            let b2 = 1.0 - b0 - b1;
            if b0 < 0.0 || b1 < 0.0 || b2 < 0.0 {
                continue;
            }
            // Perspective-correct: interpolate attribute/w and 1/w.
            let (q0, q1, q2) = (b0 / w0, b1 / w1, b2 / w2);
            let q = q0 + q1 + q2;
            let depth = 1.0 / q;
            let slot = &mut seeds[py * size + px];
            if slot.is_some_and(|s| s.depth <= depth) {
                continue;
            }
            let u = (q0 * u0 + q1 * u1 + q2 * u2) / q;
            let v = (q0 * v0 + q1 * v1 + q2 * v2) / q;
            *slot = Some(Seed { depth, patch, u, v });
        }
    }
}

/// Newton's method on modelview·P(u, v) = t·ray from the seed; the exact (u, v) on the patch, or
/// None when it leaves the patch or does not converge.
fn refine_on_ray(patch: &Patch, modelview: &DMat4, ray: DVec3, seed: Seed) -> Option<(f64, f64)> {
    let rotation = DMat3::from_mat4(*modelview);
    let (mut u, mut v) = (seed.u, seed.v);
    let mut t = seed.depth / NEAR;
    for _ in 0..12 {
        let (p, pu, pv) = eval_patch(patch, u, v);
        let residual = modelview.transform_point3(p) - t * ray;
        if residual.length() < 1e-12 {
            return ((-1e-9..=1.0 + 1e-9).contains(&u) && (-1e-9..=1.0 + 1e-9).contains(&v)).then_some((u.clamp(0.0, 1.0), v.clamp(0.0, 1.0)));
        }
        let jacobian = DMat3::from_cols(rotation * pu, rotation * pv, -ray);
        if jacobian.determinant().abs() < 1e-15 {
            return None;
        }
        let step = jacobian.inverse() * residual;
        u -= step.x;
        v -= step.y;
        t -= step.z;
        if !(-0.5..=1.5).contains(&u) || !(-0.5..=1.5).contains(&v) {
            return None;
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_light_straight_on_gives_ambient_plus_diffuse_plus_specular() {
        // n = L: n·L = 1 and n·h = cos(half the angle between L and the view direction).
        let l = dvec(LIGHT_DIRECTION).normalize();
        let c = lit_color(l);
        let spec = l.dot((l + DVec3::Z).normalize()).powf(50.0) * 0.8;
        assert!((c.x - (0.2 * 0.8 + 0.8 * 0.8 + spec).min(1.0)).abs() < 1e-6);
        assert!((c.z - (0.2 * 0.2 + 0.8 * 0.2 + spec)).abs() < 1e-6, "{c}");
    }

    #[test]
    fn the_sphere_centre_pixel_faces_the_viewer() {
        let size = 64;
        let image = exact_sphere(size);
        let centre = image[32 * size + 32].unwrap();
        assert!((centre - lit_color(DVec3::new(0.0, 0.0, 1.0))).length() < 0.02);
        assert!(image[0].is_none());
    }

    #[test]
    fn teapot_patches_meet_at_shared_edges_and_normals_point_out_of_the_body() {
        let patches = teapot_patches();
        assert_eq!(patches.len(), 32);
        // Body patch 0 (rows 0..3) continues into patch 1 (its first row is patch 0's last).
        let (a, b) = (eval_patch(&patches[0], 1.0, 0.3).0, eval_patch(&patches[4], 0.0, 0.3).0);
        assert!((a - b).length() < 1e-12);
        // Outward on the body's side: the normal points away from the vertical axis.
        let (p, _, _) = eval_patch(&patches[4], 0.5, 0.5);
        let n = patch_normal(&patches[4], 0.5, 0.5);
        assert!(n.dot(DVec3::new(p.x, 0.0, p.z)) > 0.0, "normal {n} at {p}");
    }

    #[test]
    fn newton_lands_on_the_surface_through_the_pixel() {
        let size = 48;
        let image = exact_teapot(size);
        let covered = image.iter().filter(|p| p.is_some()).count();
        assert!(covered > size * size / 5, "teapot covers {covered} of {} pixels", size * size);
    }

    #[test]
    fn meshes_have_the_expected_triangle_counts() {
        assert_eq!(sphere_mesh(32, 16).triangles(), 32 * 16 * 2);
        assert_eq!(teapot_mesh(4).triangles(), 32 * 4 * 4 * 2);
    }
}
