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
        _ => {
            for (v, provoking) in triangles(mode, count) {
                emit(Triangle { v, provoking });
            }
        }
    }
}

/// The triangles (vertex indices and the provoking vertex) that `count` vertices of `mode`
/// make, in drawing order; none for a mode of points or lines. An iterator rather than a
/// callback, so that the loop over a batch's triangles is compiled (and inlined) with its body.
#[inline(always)]
pub fn triangles(mode: Mode, count: usize) -> Triangles {
    let made = match mode {
        Mode::Triangles => count / 3,
        Mode::TriangleStrip | Mode::TriangleFan | Mode::Polygon => count.saturating_sub(2),
        Mode::Quads => count / 4 * 2,
        Mode::QuadStrip => (count / 2).saturating_sub(1) * 2,
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => 0,
    };
    Triangles { mode, next: 0, made }
}

/// The iterator [`triangles`] returns: a named type whose `next` is always inlined (a closure
/// in `map` was left as a call, per triangle, whenever the loop around it grew).
pub struct Triangles {
    mode: Mode,
    next: usize,
    made: usize,
}

impl Iterator for Triangles {
    type Item = ([usize; 3], usize);

    #[inline(always)]
    fn next(&mut self) -> Option<Self::Item> {
        let t = self.next;
        if t >= self.made {
            return None;
        }
        self.next = t + 1;
        Some(triangle(self.mode, t))
    }
}

/// Triangle `t` of a batch of a triangle-making `mode`.
#[inline(always)]
fn triangle(mode: Mode, t: usize) -> ([usize; 3], usize) {
    match mode {
        Mode::TriangleStrip => {
            // Odd triangles swap their first two vertices to keep the strip's winding.
            let v = if t % 2 == 0 { [t, t + 1, t + 2] } else { [t + 1, t, t + 2] };
            (v, t + 2)
        }
        Mode::TriangleFan => ([0, t + 1, t + 2], t + 2),
        Mode::Polygon => ([0, t + 1, t + 2], 0),
        Mode::Quads => {
            let b = 4 * (t / 2);
            half_of_quad([b, b + 1, b + 2, b + 3], t % 2)
        }
        Mode::QuadStrip => {
            // Quad q of a strip has vertices 2q, 2q+1 on one side and 2q+2, 2q+3 on the other;
            // softpipe splits it as the quad (2q+2, 2q, 2q+1, 2q+3), so 2q+3 (the provoking
            // vertex GL names) comes last in both halves (measured on OSMesa 22.3.6).
            let b = 2 * (t / 2);
            half_of_quad([b + 2, b, b + 1, b + 3], t % 2)
        }
        // GL_TRIANGLES (the other modes make no triangles).
        _ => ([3 * t, 3 * t + 1, 3 * t + 2], 3 * t + 2),
    }
}

/// Half `half` of quad v0 v1 v2 v3 split along the v1-v3 diagonal into (v0, v1, v3) and
/// (v1, v2, v3), the split softpipe makes (measured on OSMesa 22.3.6); the last vertex provokes
/// both halves.
#[inline(always)]
fn half_of_quad(q: [usize; 4], half: usize) -> ([usize; 3], usize) {
    let v = if half == 0 { [q[0], q[1], q[3]] } else { [q[1], q[2], q[3]] };
    (v, q[3])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// In strips and lists of triangles and quads every triangle's provoking vertex is its
    /// last (flat meshes rely on it: see `PrimitiveStages::meshed_triangles`).
    #[test]
    fn strips_and_lists_provoke_with_their_last_vertex() {
        for mode in [Mode::Triangles, Mode::TriangleStrip, Mode::Quads, Mode::QuadStrip] {
            for (v, provoking) in triangles(mode, 40) {
                assert_eq!(provoking, v[2], "{mode:?}: {v:?}");
            }
        }
    }

    /// `triangles` names only vertices below its count (the primitive stages read the
    /// batch's vertices unchecked on that promise), and as many triangles as `assemble`.
    #[test]
    fn triangles_index_only_the_vertices_given() {
        let modes = [Mode::Points, Mode::Lines, Mode::LineLoop, Mode::LineStrip, Mode::Triangles, Mode::TriangleStrip, Mode::TriangleFan, Mode::Quads, Mode::QuadStrip, Mode::Polygon];
        for mode in modes {
            for count in 0..40 {
                let mut made = 0;
                for (v, provoking) in triangles(mode, count) {
                    assert!(v.iter().all(|&i| i < count) && provoking < count, "{mode:?} of {count}: {v:?}, {provoking}");
                    made += 1;
                }
                let assembled = collect(mode, count).iter().filter(|a| matches!(a, Assembled::Triangle { .. })).count();
                assert_eq!(made, if mode.makes_triangles() { assembled } else { 0 }, "{mode:?} of {count}");
            }
        }
    }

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
