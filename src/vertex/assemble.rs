//! Primitive assembly: which vertices of a glBegin/glEnd batch form which points, lines and
//! triangles, and which vertex provokes the colour of each under GL_FLAT.

/// The ten glBegin modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Mode {
    /// The mode for a GL enum value (GL_POINTS = 0 ... GL_POLYGON = 9).
    pub fn from_gl(mode: u32) -> Option<Mode> {
        use Mode::*;
        const ALL: [Mode; 10] = [Points, Lines, LineLoop, LineStrip, Triangles, TriangleStrip, TriangleFan, Quads, QuadStrip, Polygon];
        ALL.get(mode as usize).copied()
    }

    /// Whether [`assemble`] makes only triangles of this mode.
    pub fn makes_triangles(self) -> bool {
        !matches!(self, Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip)
    }
}

/// One assembled primitive: vertex indices into the batch and the provoking vertex's index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Assembled {
    Point(usize),
    Line { v: [usize; 2], provoking: usize },
    Triangle { v: [usize; 3], provoking: usize },
}

/// Calls `emit` for each primitive that `count` vertices of `mode` make, in drawing order.
/// Incomplete trailing primitives are dropped, as GL says.
pub fn assemble(mode: Mode, count: usize, mut emit: impl FnMut(Assembled)) {
    use Assembled::*;
    let tri = |v: [usize; 3], provoking: usize| Triangle { v, provoking };
    match mode {
        Mode::Points => (0..count).for_each(|i| emit(Point(i))),
        Mode::Lines => (0..count / 2).for_each(|i| emit(Line { v: [2 * i, 2 * i + 1], provoking: 2 * i + 1 })),
        Mode::LineStrip | Mode::LineLoop => {
            for i in 1..count {
                emit(Line { v: [i - 1, i], provoking: i });
            }
            if mode == Mode::LineLoop && count >= 2 {
                emit(Line { v: [count - 1, 0], provoking: 0 });
            }
        }
        Mode::Triangles => (0..count / 3).for_each(|i| emit(tri([3 * i, 3 * i + 1, 3 * i + 2], 3 * i + 2))),
        Mode::TriangleStrip => {
            for i in 0..count.saturating_sub(2) {
                // Odd triangles swap their first two vertices to keep the strip's winding.
                let v = if i % 2 == 0 { [i, i + 1, i + 2] } else { [i + 1, i, i + 2] };
                emit(tri(v, i + 2));
            }
        }
        Mode::TriangleFan => (1..count.saturating_sub(1)).for_each(|i| emit(tri([0, i, i + 1], i + 1))),
        Mode::Polygon => (1..count.saturating_sub(1)).for_each(|i| emit(tri([0, i, i + 1], 0))),
        Mode::Quads => (0..count / 4).for_each(|q| split_quad([4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3], &mut emit)),
        Mode::QuadStrip => {
            // Quad q of a strip has vertices 2q, 2q+1 on one side and 2q+2, 2q+3 on the other;
            // softpipe splits it as the quad (2q+2, 2q, 2q+1, 2q+3), so 2q+3 (the provoking
            // vertex GL names) comes last in both halves (measured on OSMesa 22.3.6).
            for q in 0..(count / 2).saturating_sub(1) {
                let b = 2 * q;
                split_quad([b + 2, b, b + 1, b + 3], &mut emit);
            }
        }
    }
}

/// Splits quad v0 v1 v2 v3 along the v1-v3 diagonal into (v0, v1, v3) and (v1, v2, v3), the
/// split softpipe makes (measured on OSMesa 22.3.6); the last vertex provokes both halves.
fn split_quad(q: [usize; 4], emit: &mut impl FnMut(Assembled)) {
    emit(Assembled::Triangle { v: [q[0], q[1], q[3]], provoking: q[3] });
    emit(Assembled::Triangle { v: [q[1], q[2], q[3]], provoking: q[3] });
}

#[cfg(test)]
mod tests {
    use super::*;

    fn collect(mode: Mode, n: usize) -> Vec<Assembled> {
        let mut out = Vec::new();
        assemble(mode, n, |a| out.push(a));
        out
    }

    #[test]
    fn polygon_is_provoked_by_its_first_vertex() {
        let p = collect(Mode::Polygon, 5);
        assert_eq!(p.len(), 3);
        assert!(p.iter().all(|a| matches!(a, Assembled::Triangle { provoking: 0, .. })));
    }

    #[test]
    fn strip_keeps_winding_and_last_vertex_provokes() {
        let s = collect(Mode::TriangleStrip, 5);
        assert_eq!(s[1], Assembled::Triangle { v: [2, 1, 3], provoking: 3 });
    }

    #[test]
    fn line_loop_closes_back_to_first() {
        let l = collect(Mode::LineLoop, 3);
        assert_eq!(l.last(), Some(&Assembled::Line { v: [2, 0], provoking: 0 }));
    }

    #[test]
    fn quad_strip_splits_like_softpipe_and_last_vertex_provokes() {
        let q = collect(Mode::QuadStrip, 4);
        assert_eq!(q, vec![Assembled::Triangle { v: [2, 0, 3], provoking: 3 }, Assembled::Triangle { v: [0, 1, 3], provoking: 3 }]);
    }

    #[test]
    fn incomplete_primitives_are_dropped() {
        assert_eq!(collect(Mode::Triangles, 5).len(), 1);
        assert_eq!(collect(Mode::Quads, 7).len(), 2);
        assert_eq!(collect(Mode::QuadStrip, 3).len(), 0);
    }
}
