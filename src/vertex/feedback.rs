//! The primitive stages of GL_FEEDBACK and GL_SELECT mode: assembly, clipping, culling and the
//! viewport transform, handing each surviving point, line and triangle (in window coordinates)
//! to a [`PrimitiveSink`] instead of the rasterizer.
//!
//! What these modes report is the clipped geometry itself, so the clipping here reproduces the
//! behaviour of the reference (Mesa's gallium draw module, which OSMesa uses for both modes),
//! measured on OSMesa 22.3.6 and read from its documented algorithm:
//! - planes are visited right, left, top, bottom, near, far; a triangle's clipped polygon starts
//!   where the vertex walk first comes back inside, and is emitted as a fan whose *last* vertex
//!   is the polygon's first (the provoking position under GL's last-vertex convention);
//! - a new vertex on an edge is interpolated from whichever end is nearer (t < 0.5);
//! - culling happens after clipping, on each emitted triangle;
//! - GL_POLYGON triangles come as (i, i+1, 0), so the first vertex is last;
//! - lines are never sent as GL_LINE_RESET_TOKEN.
//!
//! Selection needs exact window depths (hit records scale them to 32-bit integers), which is why
//! the arithmetic follows the same order of operations as the reference.

use super::assemble::{assemble, Assembled, Mode, Part};
use super::draw::{CullFace, ViewportTransform};
use glam::Vec4;

/// A vertex after the per-vertex stages, with what feedback reports of it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FeedbackVertex {
    pub clip: Vec4,
    /// The front colour, and the back colour when two-sided lighting computed one.
    pub colors: [Vec4; 2],
    pub texcoord: Vec4,
}

/// A vertex as the buffers receive it: window x, y, z and the clip w.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindowVertex {
    pub window: Vec4,
    pub color: Vec4,
    pub texcoord: Vec4,
}

/// Where the primitives go: the feedback buffer or the selection hit state.
pub trait PrimitiveSink {
    fn point(&mut self, v: &WindowVertex);
    fn line(&mut self, v: [&WindowVertex; 2]);
    fn triangle(&mut self, v: [&WindowVertex; 3]);
}

/// The state the walk needs, taken from the context's draw state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WalkState {
    pub viewport: ViewportTransform,
    pub cull: Option<CullFace>,
    pub front_face_ccw: bool,
    /// GL_FLAT: a clipped primitive's new vertices take the provoking vertex's colour.
    pub flat: bool,
    pub two_sided: bool,
}

/// The view-volume planes in the reference's order (p . clip >= 0 inside): right, left, top,
/// bottom, near, far.
const PLANES: [Vec4; 6] = [
    Vec4::new(-1.0, 0.0, 0.0, 1.0),
    Vec4::new(1.0, 0.0, 0.0, 1.0),
    Vec4::new(0.0, -1.0, 0.0, 1.0),
    Vec4::new(0.0, 1.0, 0.0, 1.0),
    Vec4::new(0.0, 0.0, 1.0, 1.0),
    Vec4::new(0.0, 0.0, -1.0, 1.0),
];

/// The most vertices clipping a triangle against six planes can make.
const MAX_POLYGON: usize = 3 + 6 + 1;

/// Distance of `clip` from plane `p`, summed left to right like a 4-component dot product in C.
#[inline]
fn distance(p: Vec4, clip: Vec4) -> f32 {
    p.x * clip.x + p.y * clip.y + p.z * clip.z + p.w * clip.w
}

fn clipmask(clip: Vec4) -> u8 {
    let mut mask = 0;
    for (i, p) in PLANES.iter().enumerate() {
        if distance(*p, clip) < 0.0 {
            mask |= 1 << i;
        }
    }
    mask
}

/// A vertex inside the walk: the per-vertex data plus its window position once known.
#[derive(Clone, Copy, Debug, Default)]
struct Staged {
    v: FeedbackVertex,
    window: Vec4,
    mask: u8,
}

impl WalkState {
    fn stage(&self, v: &FeedbackVertex) -> Staged {
        Staged { v: *v, window: self.window(v.clip), mask: clipmask(v.clip) }
    }

    /// Perspective division and viewport; w holds 1/w as the reference keeps it.
    fn window(&self, clip: Vec4) -> Vec4 {
        let oow = 1.0 / clip.w;
        let (s, t) = (self.viewport.scale, self.viewport.translate);
        Vec4::new(clip.x * oow * s.x + t.x, clip.y * oow * s.y + t.y, clip.z * oow * s.z + t.z, oow)
    }

    /// The vertex `t` of the way from `from` to `to`: every attribute linearly in clip space.
    fn interpolate(&self, from: &Staged, to: &Staged, t: f32) -> Staged {
        let lerp = |a: Vec4, b: Vec4| Vec4::new(a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z), a.w + t * (b.w - a.w));
        let (a, b) = (&from.v, &to.v);
        let v = FeedbackVertex {
            clip: lerp(a.clip, b.clip),
            colors: [lerp(a.colors[0], b.colors[0]), lerp(a.colors[1], b.colors[1])],
            texcoord: lerp(a.texcoord, b.texcoord),
        };
        Staged { v, window: self.window(v.clip), mask: 0 }
    }

    fn output(&self, s: &Staged, back: bool) -> WindowVertex {
        WindowVertex {
            window: Vec4::new(s.window.x, s.window.y, s.window.z, 1.0 / s.window.w),
            color: s.v.colors[back as usize],
            texcoord: s.v.texcoord,
        }
    }
}

/// Sends the primitives `verts`, `part` of a primitive of `mode`, make to `sink`.
pub fn walk(mode: Mode, part: Part, verts: &[FeedbackVertex], state: &WalkState, sink: &mut dyn PrimitiveSink) {
    let staged: Vec<Staged> = verts.iter().map(|v| state.stage(v)).collect();
    assemble(mode, staged.len(), part, |prim| match prim {
        Assembled::Point(i) => {
            if staged[i].mask == 0 {
                sink.point(&state.output(&staged[i], false));
            }
        }
        Assembled::Line { v, provoking } => line(&staged[v[0]], &staged[v[1]], &staged[provoking], state, sink),
        Assembled::Triangle { v, provoking } => {
            // The reference hands on each triangle with its provoking vertex last.
            let v = if provoking == v[0] { [v[1], v[2], v[0]] } else { v };
            triangle([&staged[v[0]], &staged[v[1]], &staged[v[2]]], state, sink)
        }
    });
}

fn line(a: &Staged, b: &Staged, provoking: &Staged, state: &WalkState, sink: &mut dyn PrimitiveSink) {
    if a.mask & b.mask != 0 {
        return;
    }
    let mask = a.mask | b.mask;
    let (mut t0, mut t1) = (0.0f32, 0.0f32);
    for (i, p) in PLANES.iter().enumerate() {
        if mask & (1 << i) == 0 {
            continue;
        }
        let (d0, d1) = (distance(*p, a.v.clip), distance(*p, b.v.clip));
        if !d0.is_finite() || !d1.is_finite() {
            return;
        }
        if d1 < 0.0 {
            t1 = t1.max(d1 / (d1 - d0));
        }
        if d0 < 0.0 {
            t0 = t0.max(d0 / (d0 - d1));
        }
        if t0 + t1 >= 1.0 {
            return;
        }
    }
    let end = |s: &Staged, other: &Staged, t: f32| {
        if s.mask == 0 {
            return *s;
        }
        let mut new = state.interpolate(s, other, t);
        if state.flat {
            new.v.colors = provoking.v.colors;
        }
        new
    };
    let (a, b) = (end(a, b, t0), end(b, a, t1));
    sink.line([&state.output(&a, false), &state.output(&b, false)]);
}

fn triangle(tri: [&Staged; 3], state: &WalkState, sink: &mut dyn PrimitiveSink) {
    let mask = tri[0].mask | tri[1].mask | tri[2].mask;
    if mask == 0 {
        return emit(tri, state, sink);
    }
    if tri[0].mask & tri[1].mask & tri[2].mask != 0 {
        return;
    }
    let mut polygon = ClippedPolygon { verts: [Staged::default(); MAX_POLYGON], len: 3 };
    polygon.verts[..3].copy_from_slice(&[*tri[0], *tri[1], *tri[2]]);
    for (i, p) in PLANES.iter().enumerate() {
        if mask & (1 << i) == 0 {
            continue;
        }
        if polygon.len < 3 || !polygon.clip_against(*p, state) {
            return;
        }
    }
    if polygon.len < 3 {
        return;
    }
    let first = &mut polygon.verts[0];
    if state.flat && first.v.clip != tri[2].v.clip {
        first.v.colors = tri[2].v.colors;
    }
    let poly = &polygon.verts[..polygon.len];
    for i in 2..poly.len() {
        emit([&poly[i - 1], &poly[i], &poly[0]], state, sink);
    }
}

/// A polygon during clipping, in fixed storage.
struct ClippedPolygon {
    verts: [Staged; MAX_POLYGON],
    len: usize,
}

impl ClippedPolygon {
    /// Keeps the part on the inside of plane `p`; false when a distance is not finite (the
    /// reference discards such a triangle).
    fn clip_against(&mut self, p: Vec4, state: &WalkState) -> bool {
        let input = self.verts;
        let n = self.len;
        let mut out = 0;
        let mut prev = &input[0];
        let mut d_prev = distance(p, prev.v.clip);
        if !d_prev.is_finite() {
            return false;
        }
        for i in 1..=n {
            let vert = &input[i % n];
            let d = distance(p, vert.v.clip);
            if !d.is_finite() {
                return false;
            }
            let crosses = if d_prev >= 0.0 {
                self.push(&mut out, *prev);
                d < 0.0
            } else {
                d >= 0.0
            };
            if crosses {
                let new = crossing(prev, vert, d_prev, d, state);
                self.push(&mut out, new);
            }
            prev = vert;
            d_prev = d;
        }
        self.len = out;
        true
    }

    fn push(&mut self, at: &mut usize, v: Staged) {
        if *at < MAX_POLYGON {
            self.verts[*at] = v;
            *at += 1;
        }
    }
}

/// Where edge prev -> vert crosses the plane, interpolated from the nearer end as the reference
/// does (so that the shared edge of two triangles gives the same point from either side).
fn crossing(prev: &Staged, vert: &Staged, d_prev: f32, d: f32, state: &WalkState) -> Staged {
    let rcp = 1.0 / (d - d_prev);
    let (t_from_vert, t_from_prev) = (d * rcp, -d_prev * rcp);
    if d < 0.0 {
        // Going out.
        if t_from_vert < 0.5 {
            state.interpolate(vert, prev, t_from_vert)
        } else {
            state.interpolate(prev, vert, t_from_prev)
        }
    } else if t_from_prev < 0.5 {
        // Coming back in.
        state.interpolate(prev, vert, t_from_prev)
    } else {
        state.interpolate(vert, prev, t_from_vert)
    }
}

/// Culls (after clipping, as the reference does) and hands a triangle to the sink.
fn emit(tri: [&Staged; 3], state: &WalkState, sink: &mut dyn PrimitiveSink) {
    let [a, b, c] = tri.map(|s| s.window);
    let (ex, ey, fx, fy) = (a.x - c.x, a.y - c.y, b.x - c.x, b.y - c.y);
    let det = ex * fy - ey * fx;
    let front = (det > 0.0) == state.front_face_ccw;
    if let Some(cull) = state.cull {
        if !(det != 0.0) || cull == CullFace::FrontAndBack || (cull == CullFace::Front) == front {
            return;
        }
    }
    let back = state.two_sided && !front;
    let [a, b, c] = tri.map(|s| state.output(s, back));
    sink.triangle([&a, &b, &c]);
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Collect(Vec<Vec<Vec4>>);

    impl PrimitiveSink for Collect {
        fn point(&mut self, v: &WindowVertex) {
            self.0.push(vec![v.window]);
        }
        fn line(&mut self, v: [&WindowVertex; 2]) {
            self.0.push(v.iter().map(|x| x.window).collect());
        }
        fn triangle(&mut self, v: [&WindowVertex; 3]) {
            self.0.push(v.iter().map(|x| x.window).collect());
        }
    }

    fn state() -> WalkState {
        WalkState {
            viewport: ViewportTransform::new(0, 0, 100, 100, 0.0, 1.0),
            cull: None,
            front_face_ccw: true,
            flat: false,
            two_sided: false,
        }
    }

    fn at(x: f32, y: f32) -> FeedbackVertex {
        FeedbackVertex { clip: Vec4::new(x, y, 0.0, 1.0), ..Default::default() }
    }

    #[test]
    fn polygon_triangles_put_the_first_vertex_last() {
        let mut out = Collect(Vec::new());
        walk(Mode::Polygon, Part::WHOLE, &[at(0.0, 0.0), at(0.5, 0.0), at(0.5, 0.5), at(0.0, 0.5)], &state(), &mut out);
        assert_eq!(out.0.len(), 2);
        assert_eq!(out.0[0][2], Vec4::new(50.0, 50.0, 0.5, 1.0));
        assert_eq!(out.0[0][0], Vec4::new(75.0, 50.0, 0.5, 1.0));
    }

    #[test]
    fn clipped_triangle_is_a_fan_ending_where_the_walk_came_back_in() {
        // Measured on OSMesa 22.3.6: (-30,50) (40,20) (40,80) in a 100x100 ortho view gives
        // (40,20) (40,80) (0,37.14) and (40,80) (0,62.86) (0,37.14).
        let to_clip = |x: f32, y: f32| at(x / 50.0 - 1.0, y / 50.0 - 1.0);
        let mut out = Collect(Vec::new());
        walk(Mode::Triangles, Part::WHOLE, &[to_clip(-30.0, 50.0), to_clip(40.0, 20.0), to_clip(40.0, 80.0)], &state(), &mut out);
        assert_eq!(out.0.len(), 2);
        assert!((out.0[0][0].x - 40.0).abs() < 1e-4 && (out.0[0][0].y - 20.0).abs() < 1e-4);
        assert!(out.0[0][2].x.abs() < 1e-4 && (out.0[0][2].y - 37.142857).abs() < 1e-3);
        assert!(out.0[1][1].x.abs() < 1e-4 && (out.0[1][1].y - 62.857143).abs() < 1e-3);
    }

    #[test]
    fn culling_follows_clipping() {
        let mut s = state();
        s.cull = Some(CullFace::Back);
        let mut out = Collect(Vec::new());
        walk(Mode::Triangles, Part::WHOLE, &[at(0.0, 0.0), at(0.0, 0.5), at(0.5, 0.0)], &s, &mut out);
        assert!(out.0.is_empty());
    }
}
