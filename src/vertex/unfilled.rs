//! glPolygonMode(GL_LINE / GL_POINT) and edge flags, after softpipe's draw module ("unfilled"
//! stage): a triangle that survives clipping and culling is drawn as its boundary edges or
//! their start vertices. Which edges are boundary edges is decided when the batch is split
//! into triangles: the diagonals that split GL_QUADS, GL_QUAD_STRIP and GL_POLYGON are not,
//! the interior edges of strips and fans are (they are triangles of their own). glEdgeFlag
//! turns off the edge that starts at a vertex of GL_TRIANGLES, GL_QUADS and GL_POLYGON.

use super::assemble::{Mode, Part};
use super::offset::PolygonOffset;
use crate::raster::RasterVertex;

/// How one face of a polygon is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum FillMode {
    #[default]
    Fill,
    Line,
    Point,
}

/// glPolygonMode for front and back faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct PolygonModes {
    pub front: FillMode,
    pub back: FillMode,
}

impl PolygonModes {
    pub fn for_face(&self, front: bool) -> FillMode {
        if front { self.front } else { self.back }
    }

    pub fn all_filled(&self) -> bool {
        self.front == FillMode::Fill && self.back == FillMode::Fill
    }
}

/// The edges of one assembled triangle (v0, v1, v2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TriangleEdges {
    /// Edge k (from vertex k to vertex k+1, cyclically) is a boundary edge to draw.
    pub drawn: [bool; 3],
    /// The order in which the draw module holds the vertices: it decides which line is
    /// drawn first and the rounding of the polygon offset slopes.
    pub order: [usize; 3],
    /// The triangle starts a primitive: the line stipple starts over.
    pub starts_primitive: bool,
}

impl TriangleEdges {
    /// What the edges of a filled triangle are taken to be when nothing reads them.
    pub const FILLED: TriangleEdges = TriangleEdges { drawn: [true; 3], order: [0, 1, 2], starts_primitive: false };
}

/// The edges of triangle number `index` (counted from 0 in the part) that [`super::assemble`]
/// makes of `count` vertices of `mode` in `part`, with vertices `v`. `edge_flags` holds
/// glEdgeFlag per vertex (empty: all on).
pub fn triangle_edges(mode: Mode, index: usize, count: usize, part: Part, v: [usize; 3], edge_flags: &[bool]) -> TriangleEdges {
    let flag = |i: usize| edge_flags.get(i).copied().unwrap_or(true);
    let first = part.first && index == 0;
    let plain = TriangleEdges { drawn: [true; 3], order: [0, 1, 2], starts_primitive: first };
    match mode {
        Mode::Triangles => TriangleEdges { drawn: v.map(flag), starts_primitive: true, ..plain },
        // A quad is split into (q0, q1, q3) and (q1, q2, q3): the edge q1-q3 is inside.
        Mode::Quads | Mode::QuadStrip => {
            let keeps_flags = mode == Mode::Quads;
            let f = |i: usize| !keeps_flags || flag(v[i]);
            let first_half = index % 2 == 0;
            let drawn = if first_half { [f(0), false, f(2)] } else { [f(0), f(1), false] };
            TriangleEdges { drawn, starts_primitive: first_half, ..plain }
        }
        // The fan (0, i, i+1): only the first has edge 0-1 and only the last has edge i+1-0.
        Mode::Polygon => {
            let last = part.last && index + 3 == count;
            TriangleEdges { drawn: [first && flag(v[0]), flag(v[1]), last && flag(v[2])], order: [1, 2, 0], starts_primitive: first }
        }
        _ => plain,
    }
}

/// What the unfilled stage hands on, in drawing order.
#[derive(Clone, Copy, Debug)]
pub enum Piece {
    /// The line stipple starts over.
    RestartStipple,
    Line([RasterVertex; 2]),
    Point(RasterVertex),
}

/// Draws the window-space polygon `poly` (a triangle, or what clipping made of one) as lines or
/// points. `drawn[k]` says whether edge k (from vertex k to k+1) and vertex k are drawn;
/// `order` is the draw module's vertex order of an unclipped triangle. The polygon is split as
/// the draw module's clipper splits it, into (k, k+1, 0) triangles, each offset on its own.
pub fn decompose(poly: &[RasterVertex], drawn: &[bool], order: [usize; 3], starts_primitive: bool, mode: FillMode, offset: Option<&PolygonOffset>, mut emit: impl FnMut(Piece)) {
    let len = poly.len();
    if len < 3 || mode == FillMode::Fill {
        return;
    }
    // A clipped polygon is re-split by the clipper, which starts a primitive.
    let (order, starts_primitive) = if len > 3 { ([1, 2, 0], true) } else { (order, starts_primitive) };
    if starts_primitive && mode == FillMode::Line {
        emit(Piece::RestartStipple);
    }
    let boundary = |a: usize, b: usize| (a + 1) % len == b && drawn[a];
    for k in 1..len - 1 {
        let fan = [0, k, k + 1];
        let ids = order.map(|i| fan[i]);
        let mut tri = ids.map(|i| poly[i]);
        if let Some(off) = offset.filter(|o| o.applies_to(mode)) {
            off.apply(&mut tri);
        }
        let edge_on = [0, 1, 2].map(|i| boundary(ids[i], ids[(i + 1) % 3]));
        match mode {
            FillMode::Line => {
                for i in [2, 0, 1] {
                    if edge_on[i] {
                        emit(Piece::Line([tri[i], tri[(i + 1) % 3]]));
                    }
                }
            }
            _ => {
                for i in 0..3 {
                    if edge_on[i] {
                        emit(Piece::Point(tri[i]));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vertex::assemble::{assemble, Assembled};

    fn edges_of(mode: Mode, count: usize, flags: &[bool]) -> Vec<[bool; 3]> {
        let mut out = Vec::new();
        let mut index = 0;
        assemble(mode, count, Part::WHOLE, |a| {
            if let Assembled::Triangle { v, .. } = a {
                out.push(triangle_edges(mode, index, count, Part::WHOLE, v, flags).drawn);
                index += 1;
            }
        });
        out
    }

    #[test]
    fn quad_diagonal_is_not_drawn() {
        assert_eq!(edges_of(Mode::Quads, 4, &[]), vec![[true, false, true], [true, true, false]]);
    }

    #[test]
    fn polygon_fan_draws_only_its_outline() {
        assert_eq!(edges_of(Mode::Polygon, 5, &[]), vec![[true, true, false], [false, true, false], [false, true, true]]);
    }

    #[test]
    fn edge_flag_turns_off_the_edge_leaving_its_vertex() {
        assert_eq!(edges_of(Mode::Triangles, 3, &[true, false, true]), vec![[true, false, true]]);
        // Strips and fans ignore edge flags.
        assert_eq!(edges_of(Mode::TriangleStrip, 3, &[false, false, false]), vec![[true; 3]]);
    }

    fn at(x: f32) -> RasterVertex {
        RasterVertex { x, ..Default::default() }
    }

    #[test]
    fn lines_start_with_the_closing_edge_in_draw_order() {
        let mut lines = Vec::new();
        decompose(&[at(0.0), at(1.0), at(2.0)], &[true; 3], [0, 1, 2], true, FillMode::Line, None, |p| {
            if let Piece::Line([a, b]) = p {
                lines.push((a.x, b.x));
            }
        });
        assert_eq!(lines, vec![(2.0, 0.0), (0.0, 1.0), (1.0, 2.0)]);
    }

    #[test]
    fn clipped_polygon_keeps_only_its_drawn_edges() {
        let poly = [at(0.0), at(1.0), at(2.0), at(3.0)];
        let mut lines = Vec::new();
        decompose(&poly, &[true, false, true, true], [0, 1, 2], false, FillMode::Line, None, |p| {
            if let Piece::Line([a, b]) = p {
                lines.push((a.x, b.x));
            }
        });
        assert_eq!(lines, vec![(0.0, 1.0), (2.0, 3.0), (3.0, 0.0)]);
    }
}
