//! GLUT's geometric shapes, built exactly as freeglut 3.4 builds them.
//!
//! Programs written against freeglut expect its meshes: the same tessellation, vertex order,
//! winding and float values, so that lighting and rasterization land on the same pixels. freeglut
//! precomputes vertex and normal arrays in single precision (with the C library's double `sincos`
//! for its circle tables) and draws them with client arrays. glint builds the same arrays here,
//! as a [`Mesh`] (arrays plus the list of draw calls freeglut makes over them), and replays each
//! draw call in immediate mode through the GL function table, which Mesa turns into the same
//! primitives. [`draw`] also reproduces the GL state freeglut's array drawing leaves behind.
//!
//! The round shapes (sphere, cone, cylinder, torus) live here; the polyhedra are in
//! `shapes_polyhedra`, the teapot, teacup and teaspoon in `teapot`.

use crate::gl::report_once;
use crate::gl::enums::*;
use crate::gl::types::*;
use crate::glut::gl_api::{gl, GlApi};

/// One draw call of freeglut's: `len` entries of [`Mesh::indices`] from `start`, drawn as `mode`.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    pub mode: GLenum,
    pub start: usize,
    pub len: usize,
}

/// Per-vertex arrays and the draw calls freeglut issues over them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    /// Empty unless freeglut enables a texture coordinate array for the shape (solid teaset).
    pub tex_coords: Vec<[f32; 2]>,
    pub indices: Vec<u32>,
    pub parts: Vec<Part>,
}

/// Receives a mesh as immediate-mode primitives.
pub trait PrimitiveSink {
    fn begin(&mut self, mode: GLenum);
    fn vertex(&mut self, normal: &[f32; 3], tex_coord: Option<&[f32; 2]>, position: &[f32; 3]);
    fn end(&mut self);
}

/// The most vertices glint builds for one shape call. freeglut would fail its allocation (and
/// exit) or wrap its 16-bit indices long before a student's program gets here; glint draws
/// nothing and says so rather than exhausting memory.
pub const MAX_VERTICES: i64 = 1 << 22;

impl Mesh {
    /// Adds a vertex with its normal.
    pub fn push(&mut self, position: [f32; 3], normal: [f32; 3]) {
        self.positions.push(position);
        self.normals.push(normal);
    }

    /// Adds a draw call over the indices pushed since the previous one.
    pub fn close_part(&mut self, mode: GLenum) {
        let start = self.parts.last().map_or(0, |p| p.start + p.len);
        self.parts.push(Part {
            mode,
            start,
            len: self.indices.len() - start,
        });
    }

    /// Adds a draw call over `count` consecutive vertices from `first`, as glDrawArrays does.
    pub fn push_array_part(&mut self, mode: GLenum, first: usize, count: usize) {
        self.indices
            .extend((first..first + count).map(|i| i as u32));
        self.close_part(mode);
    }

    /// Adds an element index as freeglut stores it: in a GLushort, so it wraps past 65535.
    pub fn push_index(&mut self, index: i64) {
        self.indices.push(index as u16 as u32);
    }

    /// Replays every draw call as begin/vertex.../end.
    pub fn emit(&self, sink: &mut dyn PrimitiveSink) {
        for part in &self.parts {
            sink.begin(part.mode);
            for &index in &self.indices[part.start..part.start + part.len] {
                let i = index as usize;
                let tex_coord = self.tex_coords.get(i);
                sink.vertex(&self.normals[i], tex_coord, &self.positions[i]);
            }
            sink.end();
        }
    }
}

/// Replays a mesh into a GL.
struct GlSink<'a>(&'a GlApi);

impl PrimitiveSink for GlSink<'_> {
    fn begin(&mut self, mode: GLenum) {
        // SAFETY: plain GL calls with valid arguments; pointers point at live arrays of 2/3 floats.
        unsafe { (self.0.begin)(mode) }
    }
    fn vertex(&mut self, normal: &[f32; 3], tex_coord: Option<&[f32; 2]>, position: &[f32; 3]) {
        unsafe {
            if let Some(t) = tex_coord {
                (self.0.tex_coord2fv)(t.as_ptr());
            }
            (self.0.normal3fv)(normal.as_ptr());
            (self.0.vertex3fv)(position.as_ptr());
        }
    }
    fn end(&mut self) {
        unsafe { (self.0.end)() }
    }
}

/// Draws `mesh` with the GL the program is using, or reports once why it can't.
pub fn draw(mesh: Option<Mesh>) {
    let Some(mesh) = mesh else { return };
    match gl() {
        Ok(api) => draw_with(api, &mesh),
        Err(message) => report_once(&format!("GLUT shapes cannot draw: {message}")),
    }
}

/// Draws `mesh` through `api`, leaving the GL state as freeglut's array drawing leaves it:
/// drawing from arrays does not change the current normal or texture coordinate (Mesa keeps
/// them, as measured with OSMesa: glNormal3f(0,0,7) survives a glDrawArrays with a normal array),
/// so the ones immediate mode sets are put back; and freeglut disables the vertex, normal (and
/// texture coordinate) arrays it enabled, whatever the program had enabled before.
pub fn draw_with(api: &GlApi, mesh: &Mesh) {
    let has_tex_coords = !mesh.tex_coords.is_empty();
    let mut normal = [0.0f32; 4];
    let mut tex_coord = [0.0f32; 4];
    // SAFETY: GL calls with valid enums; the out-arrays hold the 3 and 4 floats GL writes.
    unsafe {
        (api.get_floatv)(GL_CURRENT_NORMAL, normal.as_mut_ptr());
        if has_tex_coords {
            (api.get_floatv)(GL_CURRENT_TEXTURE_COORDS, tex_coord.as_mut_ptr());
        }
    }
    mesh.emit(&mut GlSink(api));
    unsafe {
        (api.normal3fv)(normal.as_ptr());
        if has_tex_coords {
            (api.tex_coord4fv)(tex_coord.as_ptr());
        }
        (api.disable_client_state)(GL_VERTEX_ARRAY);
        (api.disable_client_state)(GL_NORMAL_ARRAY);
        if has_tex_coords {
            (api.disable_client_state)(GL_TEXTURE_COORD_ARRAY);
        }
    }
}

/// Says once that a shape call asked for more geometry than glint builds, and returns whether
/// `vertices` is within [`MAX_VERTICES`].
pub fn within_limit(shape: &str, vertices: i64) -> bool {
    if vertices <= MAX_VERTICES {
        return true;
    }
    report_once(&format!(
        "{shape}: too many subdivisions requested; nothing drawn"
    ));
    false
}

extern "C" {
    // The C library's sincos, which freeglut's circle tables call (its compiler merges their
    // sin and cos calls into sincos): calling it directly gives bit-identical values.
    fn sincos(x: f64, sin: *mut f64, cos: *mut f64);
}

/// `(sin x, cos x)` from the C library.
fn c_sincos(x: f64) -> (f64, f64) {
    let (mut s, mut c) = (0.0, 0.0);
    // SAFETY: sincos writes one double through each valid pointer.
    unsafe { sincos(x, &mut s, &mut c) };
    (s, c)
}

/// freeglut's circle table: `|n| + 1` samples of sin and cos, stepping by 2π/n (π/n for a half
/// circle) in single precision, the sign of `n` choosing the direction. The last sample closes
/// the loop (or is exactly (0, -1) for a half circle).
pub fn circle_table(n: i32, half_circle: bool) -> (Vec<f32>, Vec<f32>) {
    let size = n.unsigned_abs() as usize;
    let turn: f32 = if half_circle { 1.0 } else { 2.0 };
    let angle = turn * std::f32::consts::PI / (if n == 0 { 1 } else { n }) as f32;
    let mut sin = vec![0.0f32; size + 1];
    let mut cos = vec![1.0f32; size + 1];
    for i in 1..size {
        let (s, c) = c_sincos(f64::from(angle * i as f32));
        sin[i] = s as f32;
        cos[i] = c as f32;
    }
    if half_circle {
        sin[size] = 0.0;
        cos[size] = -1.0;
    } else {
        sin[size] = sin[0];
        cos[size] = cos[0];
    }
    (sin, cos)
}

/// A sphere around the z axis: `slices` around it, `stacks` from +z to -z.
pub fn sphere(radius: f32, slices: i32, stacks: i32, wire: bool) -> Option<Mesh> {
    // freeglut draws nothing for these; for negative slices it overruns its buffers.
    if slices <= 0 || stacks < 2 {
        return None;
    }
    let (slices_i, stacks_i) = (i64::from(slices), i64::from(stacks));
    let vertex_count = slices_i * (stacks_i - 1) + 2;
    if !within_limit("glutSphere", vertex_count) {
        return None;
    }
    let (sin1, cos1) = circle_table(-slices, false);
    let (sin2, cos2) = circle_table(stacks, true);
    let mut mesh = Mesh::default();
    mesh.push([0.0, 0.0, radius], [0.0, 0.0, 1.0]);
    for i in 1..stacks as usize {
        for j in 0..slices as usize {
            let x = cos1[j] * sin2[i];
            let y = sin1[j] * sin2[i];
            let z = cos2[i];
            mesh.push([x * radius, y * radius, z * radius], [x, y, z]);
        }
    }
    mesh.push([0.0, 0.0, -radius], [0.0, 0.0, -1.0]);
    let last = vertex_count - 1;
    if wire {
        // A line strip from pole to pole per slice, then a loop per inner stack.
        for i in 0..slices_i {
            mesh.push_index(0);
            for j in 0..stacks_i - 1 {
                mesh.push_index(1 + i + j * slices_i);
            }
            mesh.push_index(last);
            mesh.close_part(GL_LINE_STRIP);
        }
        for i in 0..stacks_i - 1 {
            for j in 0..slices_i {
                mesh.push_index(1 + i * slices_i + j);
            }
            mesh.close_part(GL_LINE_LOOP);
        }
    } else {
        // One triangle strip per stack; the first slice repeats to close each one.
        push_ring_strip(&mut mesh, slices_i, &|j| (j + 1, 0));
        for i in 0..stacks_i - 2 {
            let offset = 1 + i * slices_i;
            push_ring_strip(&mut mesh, slices_i, &|j| {
                (offset + j + slices_i, offset + j)
            });
        }
        let offset = 1 + (stacks_i - 2) * slices_i;
        push_ring_strip(&mut mesh, slices_i, &|j| (last, offset + j));
    }
    Some(mesh)
}

/// Pushes one ring of a cone or cylinder: `slices` vertices at radius `r` and height `z`, with
/// the normal `normal(cos, sin)` for each.
fn push_ring(
    mesh: &mut Mesh,
    sin: &[f32],
    cos: &[f32],
    r: f32,
    z: f32,
    normal: &dyn Fn(f32, f32) -> [f32; 3],
) {
    for (&s, &c) in sin.iter().zip(cos).take(sin.len() - 1) {
        mesh.push([c * r, s * r, z], normal(c, s));
    }
}

/// Pushes the index pairs of one closed triangle strip between two rings (or a ring and a
/// centre vertex), then closes the part.
fn push_ring_strip(mesh: &mut Mesh, slices: i64, pair: &dyn Fn(i64) -> (i64, i64)) {
    for j in 0..=slices {
        let (a, b) = pair(j % slices);
        mesh.push_index(a);
        mesh.push_index(b);
    }
    mesh.close_part(GL_TRIANGLE_STRIP);
}

/// Wire cones and cylinders: one GL_LINES call for the slices' side edges from ring `first_ring`
/// to ring `last_ring`, then a loop per ring in `loop_rings` (rings count from 0 after vertex 0).
fn push_wire_rings(
    mesh: &mut Mesh,
    slices: i64,
    first_ring: i64,
    last_ring: i64,
    loop_rings: std::ops::Range<i64>,
) {
    for i in 0..slices {
        mesh.push_index(1 + i + first_ring * slices);
        mesh.push_index(1 + i + last_ring * slices);
    }
    mesh.close_part(GL_LINES);
    for ring in loop_rings {
        for j in 0..slices {
            mesh.push_index(1 + ring * slices + j);
        }
        mesh.close_part(GL_LINE_LOOP);
    }
}

/// A cone on the xy plane pointing up +z: a base disc, then `stacks + 1` side rings.
pub fn cone(base: f32, height: f32, slices: i32, stacks: i32, wire: bool) -> Option<Mesh> {
    if slices <= 0 || stacks < 1 {
        return None;
    }
    let (slices_i, stacks_i) = (i64::from(slices), i64::from(stacks));
    if !within_limit("glutCone", slices_i * (stacks_i + 2) + 1) {
        return None;
    }
    let z_step = height / stacks as f32;
    let r_step = base / stacks as f32;
    // freeglut takes this square root in double precision.
    let slant = f64::from(height * height + base * base).sqrt();
    let cos_n = (f64::from(height) / slant) as f32;
    let sin_n = (f64::from(base) / slant) as f32;
    let (sin, cos) = circle_table(-slices, false);
    let mut mesh = Mesh::default();
    let down = |_: f32, _: f32| [0.0, 0.0, -1.0];
    mesh.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    push_ring(&mut mesh, &sin, &cos, base, 0.0, &down);
    let (mut z, mut r) = (0.0f32, base);
    for _ in 0..=stacks {
        push_ring(&mut mesh, &sin, &cos, r, z, &|c, s| {
            [c * cos_n, s * cos_n, sin_n]
        });
        z += z_step;
        r -= r_step;
    }
    if wire {
        push_wire_rings(&mut mesh, slices_i, 1, stacks_i + 1, 1..stacks_i + 1);
    } else {
        push_ring_strip(&mut mesh, slices_i, &|j| (0, j + 1));
        for i in 0..stacks_i {
            let offset = 1 + (i + 1) * slices_i;
            push_ring_strip(&mut mesh, slices_i, &|j| {
                (offset + j, offset + j + slices_i)
            });
        }
    }
    Some(mesh)
}

/// A cylinder along +z from z = 0 to `height`: bottom disc, `stacks + 1` side rings, top disc.
pub fn cylinder(radius: f32, height: f32, slices: i32, stacks: i32, wire: bool) -> Option<Mesh> {
    if slices <= 0 || stacks < 1 {
        return None;
    }
    let (slices_i, stacks_i) = (i64::from(slices), i64::from(stacks));
    let vertex_count = slices_i * (stacks_i + 3) + 2;
    if !within_limit("glutCylinder", vertex_count) {
        return None;
    }
    let z_step = height / stacks as f32;
    let (sin, cos) = circle_table(-slices, false);
    let mut mesh = Mesh::default();
    mesh.push([0.0, 0.0, 0.0], [0.0, 0.0, -1.0]);
    push_ring(&mut mesh, &sin, &cos, radius, 0.0, &|_, _| [0.0, 0.0, -1.0]);
    let mut z = 0.0f32;
    for _ in 0..=stacks {
        push_ring(&mut mesh, &sin, &cos, radius, z, &|c, s| [c, s, 0.0]);
        z += z_step;
    }
    // freeglut steps back from one past the top ring rather than using `height` here.
    z -= z_step;
    push_ring(&mut mesh, &sin, &cos, radius, z, &|_, _| [0.0, 0.0, 1.0]);
    mesh.push([0.0, 0.0, height], [0.0, 0.0, 1.0]);
    if wire {
        push_wire_rings(&mut mesh, slices_i, 1, stacks_i + 1, 1..stacks_i + 2);
    } else {
        let last = vertex_count - 1;
        push_ring_strip(&mut mesh, slices_i, &|j| (0, j + 1));
        for i in 0..stacks_i {
            let offset = 1 + (i + 1) * slices_i;
            push_ring_strip(&mut mesh, slices_i, &|j| {
                (offset + j, offset + j + slices_i)
            });
        }
        let offset = 1 + (stacks_i + 2) * slices_i;
        push_ring_strip(&mut mesh, slices_i, &|j| (offset + j, last));
    }
    Some(mesh)
}

/// A torus around the z axis: `rings` around the axis, `sides` around the tube.
pub fn torus(
    inner_radius: f32,
    outer_radius: f32,
    sides: i32,
    rings: i32,
    wire: bool,
) -> Option<Mesh> {
    if sides < 2 || rings < 2 {
        return None;
    }
    let (sides_i, rings_i) = (i64::from(sides), i64::from(rings));
    if !within_limit("glutTorus", sides_i * rings_i) {
        return None;
    }
    let (sin_psi, cos_psi) = circle_table(rings, false);
    let (sin_phi, cos_phi) = circle_table(-sides, false);
    let mut mesh = Mesh::default();
    for j in 0..rings as usize {
        for i in 0..sides as usize {
            let r = outer_radius + cos_phi[i] * inner_radius;
            mesh.push(
                [cos_psi[j] * r, sin_psi[j] * r, sin_phi[i] * inner_radius],
                [cos_psi[j] * cos_phi[i], sin_psi[j] * cos_phi[i], sin_phi[i]],
            );
        }
    }
    if wire {
        for j in 0..rings_i {
            for i in 0..sides_i {
                mesh.push_index(j * sides_i + i);
            }
            mesh.close_part(GL_LINE_LOOP);
        }
        for i in 0..sides_i {
            for j in 0..rings_i {
                mesh.push_index(j * sides_i + i);
            }
            mesh.close_part(GL_LINE_LOOP);
        }
    } else {
        // One strip per side, between it and the next side (the last pairs with side 0).
        for i in 0..sides_i {
            let next = if i == sides_i - 1 { -i } else { 1 };
            for j in 0..=rings_i {
                let offset = (j % rings_i) * sides_i + i;
                mesh.push_index(offset);
                mesh.push_index(offset + next);
            }
            mesh.close_part(GL_TRIANGLE_STRIP);
        }
    }
    Some(mesh)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// freeglut draws nothing for these (digests with no primitive are in shapes_digests), or
    /// overruns its buffers (negative counts), or exhausts memory: glint draws nothing.
    #[test]
    fn degenerate_and_huge_requests_build_nothing() {
        assert_eq!(sphere(1.0, -4, 8, false), None);
        assert_eq!(sphere(1.0, 8, 1, true), None);
        assert_eq!(cone(1.0, 1.0, 0, 3, false), None);
        assert_eq!(cylinder(1.0, 1.0, 5, 0, true), None);
        assert_eq!(torus(0.2, 1.0, 1, 9, false), None);
        assert_eq!(sphere(1.0, i32::MAX, i32::MAX, false), None);
        assert_eq!(torus(0.2, 1.0, 100_000, 100_000, true), None);
        assert_eq!(
            crate::glut::shapes_polyhedra::sierpinski_sponge(40, [0.0; 3], 1.0, false),
            None
        );
    }

    /// freeglut stores element indices in GLushorts: past 65535 vertices they wrap.
    #[test]
    fn element_indices_wrap_like_glushort() {
        let mesh = sphere(1.0, 300, 300, false).unwrap();
        assert_eq!(mesh.positions.len(), 300 * 299 + 2);
        let last_strip = mesh.parts.last().unwrap();
        assert_eq!(
            mesh.indices[last_strip.start] as usize,
            (300 * 299 + 1) % 65536
        );
    }
}
