//! Clipping in homogeneous clip coordinates against the view volume -w <= x, y, z <= w
//! (and, later, user planes), interpolating every carried attribute at the new vertices.
//! Geometry crossing the near plane or the eye plane keeps its visible part.

use super::user_clip::{UserPlanes, FIRST_USER_BIT, MAX_USER_PLANES};
use super::ClipVertex;
use glam::Vec4;

/// Up to 3 vertices plus one per plane (six view planes, six user planes).
pub const MAX_CLIPPED: usize = 3 + 6 + MAX_USER_PLANES;

/// Bit i set when a vertex is outside plane i: the view planes, then the user planes.
pub type ClipCode = u16;

/// Plane `i` of the outcode bits.
#[inline]
fn plane_for_bit(i: usize, user: &UserPlanes) -> Vec4 {
    if i < FIRST_USER_BIT { VIEW_PLANES[i] } else { user.plane(i - FIRST_USER_BIT) }
}

const PLANE_COUNT: usize = FIRST_USER_BIT + MAX_USER_PLANES;

/// The outcode of a vertex against the view volume and the enabled user planes.
#[inline(always)]
pub fn outcode_with(clip: Vec4, user: &UserPlanes) -> ClipCode {
    outcode(clip) as ClipCode | user.outcode(clip)
}

/// The six view-volume planes as vectors p with p . clip >= 0 inside.
pub(crate) const VIEW_PLANES: [Vec4; 6] = [
    Vec4::new(1.0, 0.0, 0.0, 1.0),
    Vec4::new(-1.0, 0.0, 0.0, 1.0),
    Vec4::new(0.0, 1.0, 0.0, 1.0),
    Vec4::new(0.0, -1.0, 0.0, 1.0),
    Vec4::new(0.0, 0.0, 1.0, 1.0),
    Vec4::new(0.0, 0.0, -1.0, 1.0),
];

/// [`VIEW_PLANES`] one plane per lane, as [px, py, pz, pw]: planes 0..4, then planes 4 and 5
/// (the other two lanes are never read).
const VIEW_PLANE_LANES: [[Vec4; 4]; 2] = [
    [Vec4::new(1.0, -1.0, 0.0, 0.0), Vec4::new(0.0, 0.0, 1.0, -1.0), Vec4::ZERO, Vec4::ONE],
    [Vec4::ZERO, Vec4::ZERO, Vec4::new(1.0, -1.0, 0.0, 0.0), Vec4::new(1.0, 1.0, 0.0, 0.0)],
];

/// Bit i set when the vertex is outside plane i. Four planes at a time, each lane computing
/// `p . clip` exactly as `Vec4::dot` does, (x px + z pz) + (y py + w pw), so the codes are
/// those of [`outcode_one_by_one`].
#[inline(always)]
pub fn outcode(clip: Vec4) -> u8 {
    let [x, y, z, w] = clip.to_array().map(Vec4::splat);
    let outside = |[px, py, pz, pw]: [Vec4; 4]| {
        let d = (x * px + z * pz) + (y * py + w * pw);
        // `!(d >= 0)` also counts NaN distances as outside, so they are clipped away.
        !d.cmpge(Vec4::ZERO).bitmask() as u8
    };
    let [first, last] = VIEW_PLANE_LANES;
    (outside(first) & 0xF) | ((outside(last) & 0x3) << 4)
}

/// Bit i set when the vertex is outside plane i, one plane after the other.
#[cfg(test)]
fn outcode_one_by_one(clip: Vec4) -> u8 {
    let mut code = 0;
    for (i, p) in VIEW_PLANES.iter().enumerate() {
        if !(p.dot(clip) >= 0.0) {
            code |= 1 << i;
        }
    }
    code
}

/// A polygon being clipped, held in fixed storage so clipping allocates nothing.
pub struct ClipPolygon {
    pub verts: [ClipVertex; MAX_CLIPPED],
    /// Whether the edge from vertex k to vertex k+1 is drawn by glPolygonMode(GL_LINE) (and
    /// vertex k by GL_POINT): as in softpipe's draw module, edges cut along a view plane are
    /// not, edges cut along a user plane are.
    pub edges: [bool; MAX_CLIPPED],
    pub len: usize,
}

impl ClipPolygon {
    pub fn new() -> Self {
        ClipPolygon { verts: [ClipVertex::default(); MAX_CLIPPED], edges: [true; MAX_CLIPPED], len: 0 }
    }

    pub fn as_slice(&self) -> &[ClipVertex] {
        &self.verts[..self.len]
    }
}

impl Default for ClipPolygon {
    fn default() -> Self {
        Self::new()
    }
}

/// The vertex at `t` of the way from `inside` to `outside`. Always interpolating from the inside
/// vertex makes the edge shared by two neighbouring triangles clip to the same point.
#[inline]
fn interpolate(inside: &ClipVertex, outside: &ClipVertex, t: f32, n: usize) -> ClipVertex {
    let mut v = ClipVertex { clip: inside.clip + (outside.clip - inside.clip) * t, ..Default::default() };
    for i in 0..n {
        v.attrs[i] = inside.attrs[i] + (outside.attrs[i] - inside.attrs[i]) * t;
    }
    v
}

/// Clips triangle `tri` (carrying `n` attributes) against every plane its vertices are outside
/// of, writing the resulting convex polygon into `out` (empty when nothing is visible).
pub fn clip_triangle(tri: [&ClipVertex; 3], codes: [ClipCode; 3], n: usize, user: &UserPlanes, out: &mut ClipPolygon, scratch: &mut ClipPolygon) {
    clip_triangle_with_edges(tri, codes, [true; 3], n, user, out, scratch)
}

/// [`clip_triangle`] for a triangle whose edges (k to k+1) are drawn as `edges` says.
pub fn clip_triangle_with_edges(tri: [&ClipVertex; 3], codes: [ClipCode; 3], edges: [bool; 3], n: usize, user: &UserPlanes, out: &mut ClipPolygon, scratch: &mut ClipPolygon) {
    out.len = 3;
    out.edges[..3].copy_from_slice(&edges);
    for (k, v) in tri.iter().enumerate() {
        out.verts[k] = **v;
    }
    let planes_crossed = codes[0] | codes[1] | codes[2];
    for i in 0..PLANE_COUNT {
        if planes_crossed & (1 << i) == 0 {
            continue;
        }
        clip_against(&plane_for_bit(i, user), i >= FIRST_USER_BIT, n, out, scratch);
        std::mem::swap(out, scratch);
        if out.len < 3 {
            out.len = 0;
            return;
        }
    }
}

/// Where the edge from `inside` to `outside` crosses `plane`, with the attributes interpolated
/// from the inside vertex. The position is found in f64 and put on the plane exactly: in f32 an
/// edge reaching 1e10 finds a crossing hundreds of pixels off, and a rectangle that covers the
/// window loses part of it or all.
fn crossing(inside: &ClipVertex, outside: &ClipVertex, plane: &Vec4, n: usize) -> ClipVertex {
    let (d_in, d_out) = (plane.dot(inside.clip), plane.dot(outside.clip));
    let mut v = interpolate(inside, outside, d_in / (d_in - d_out), n);
    let (a, b, p) = (inside.clip.as_dvec4(), outside.clip.as_dvec4(), plane.as_dvec4());
    let (da, db) = (p.dot(a), p.dot(b));
    let mut at = a + (b - a) * (da / (da - db));
    // A view plane is w + s x_k >= 0 (s = +-1): on it, x_k = -s w.
    if p.w == 1.0 {
        if let Some(k) = (0..3).find(|&k| p[k] != 0.0) {
            at[k] = -p[k] * at.w;
        }
    }
    if at.is_finite() {
        v.clip = at.as_vec4();
    }
    v
}

fn clip_against(plane: &Vec4, user_plane: bool, n: usize, input: &ClipPolygon, output: &mut ClipPolygon) {
    output.len = 0;
    let count = input.len;
    for k in 0..count {
        let a = &input.verts[k];
        let b = &input.verts[(k + 1) % count];
        let (da, db) = (plane.dot(a.clip), plane.dot(b.clip));
        let (a_in, b_in) = (da >= 0.0, db >= 0.0);
        let a_edge = input.edges[k];
        if a_in {
            push(output, *a, a_edge);
        }
        if a_in != b_in {
            let v = if a_in { crossing(a, b, plane, n) } else { crossing(b, a, plane, n) };
            // Leaving, the new edge runs along the plane; coming back in, it is part of a-b.
            push(output, v, if a_in { user_plane } else { a_edge });
        }
    }
}

#[inline]
fn push(poly: &mut ClipPolygon, v: ClipVertex, edge: bool) {
    if poly.len < MAX_CLIPPED {
        poly.verts[poly.len] = v;
        poly.edges[poly.len] = edge;
        poly.len += 1;
    }
}

/// Clips a line segment; returns the visible part or `None`.
pub fn clip_line(a: &ClipVertex, b: &ClipVertex, codes: [ClipCode; 2], n: usize, user: &UserPlanes) -> Option<[ClipVertex; 2]> {
    if codes[0] & codes[1] != 0 {
        return None;
    }
    let (mut t0, mut t1) = (0.0f32, 1.0f32);
    for i in 0..PLANE_COUNT {
        if (codes[0] | codes[1]) & (1 << i) == 0 {
            continue;
        }
        let plane = plane_for_bit(i, user);
        let (da, db) = (plane.dot(a.clip), plane.dot(b.clip));
        if da < 0.0 && db < 0.0 {
            return None;
        }
        let t = da / (da - db);
        if da < 0.0 {
            t0 = t0.max(t);
        } else if db < 0.0 {
            t1 = t1.min(t);
        }
        if !(t0 <= t1) {
            return None;
        }
    }
    let start = if t0 > 0.0 { interpolate(a, b, t0, n) } else { *a };
    let end = if t1 < 1.0 { interpolate(a, b, t1, n) } else { *b };
    Some([start, end])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn outcodes_four_planes_at_a_time_equal_one_by_one() {
        let special = [0.0, -0.0, 1.0, -1.0, 0.5, -2.0, 1e30, -1e30, 1e-30, -1e-45, f32::MAX, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        let mut pick = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            if seed % 4 == 0 { f32::from_bits((seed >> 32) as u32) } else { special[(seed >> 40) as usize % special.len()] }
        };
        for _ in 0..200_000 {
            let clip = Vec4::new(pick(), pick(), pick(), pick());
            assert_eq!(outcode(clip), outcode_one_by_one(clip), "{clip:?}");
        }
    }

    fn vertex(x: f32, y: f32, z: f32, w: f32) -> ClipVertex {
        ClipVertex { clip: Vec4::new(x, y, z, w), ..Default::default() }
    }

    #[test]
    fn triangle_through_near_plane_keeps_visible_part() {
        let tri = [vertex(0.0, 0.0, -2.0, 1.0), vertex(0.5, 0.0, 0.0, 1.0), vertex(0.0, 0.5, 0.0, 1.0)];
        let codes = tri.map(|v| outcode(v.clip) as ClipCode);
        let (mut out, mut scratch) = (ClipPolygon::new(), ClipPolygon::new());
        clip_triangle([&tri[0], &tri[1], &tri[2]], codes, 0, &UserPlanes::default(), &mut out, &mut scratch);
        assert_eq!(out.len, 4);
        assert!(out.as_slice().iter().all(|v| v.clip.z >= -v.clip.w - 1e-6));
    }

    /// A rectangle reaching far outside the view volume, as the two triangles of a fan, keeps
    /// the whole volume (the square of area 4), at any size up to the largest float: each
    /// vertex clipping makes lies on the volume, and the triangles meet along the same edge.
    #[test]
    fn huge_rectangles_clip_to_the_view_volume() {
        let area = |p: &[ClipVertex]| {
            let at = |k: usize| p[k % p.len()].clip;
            (0..p.len()).map(|k| (at(k).x as f64) * (at(k + 1).y as f64) - (at(k + 1).x as f64) * (at(k).y as f64)).sum::<f64>() / 2.0
        };
        for size in [1e6f32, 1e10, 1e30, f32::MAX] {
            let corners = [(-size, -size), (size, -size), (size, size), (-size, size)].map(|(x, y)| vertex(x, y, 0.0, 1.0));
            let mut covered = 0.0;
            for tri in [[0, 1, 2], [0, 2, 3]].map(|t| t.map(|k| &corners[k])) {
                let codes = tri.map(|v| outcode(v.clip) as ClipCode);
                let (mut out, mut scratch) = (ClipPolygon::new(), ClipPolygon::new());
                clip_triangle(tri, codes, 0, &UserPlanes::default(), &mut out, &mut scratch);
                assert!(out.as_slice().iter().all(|v| outcode(v.clip) == 0), "size {size}: {:?}", out.as_slice());
                covered += area(out.as_slice());
            }
            assert!((covered - 4.0).abs() < 1e-5, "size {size}: area {covered}");
        }
    }

    #[test]
    fn nan_vertex_is_clipped_away() {
        assert_ne!(outcode(Vec4::new(f32::NAN, 0.0, 0.0, 1.0)), 0);
    }
}
