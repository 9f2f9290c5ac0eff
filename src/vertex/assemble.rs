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

/// Which part of its glBegin/glEnd primitive a run of vertices is. A long primitive is drawn
/// in parts of bounded length (see [`split_part`]), each beginning with the vertices it shares
/// with the part before, so that memory follows the part and not the primitive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Part {
    /// The part holds the primitive's first vertex, where lines and outlines start over.
    pub first: bool,
    /// glEnd came: the primitive closes in this part (a loop's last segment, a polygon's last edge).
    pub last: bool,
    /// How many triangles the parts before made.
    pub triangles_before: usize,
}

impl Part {
    /// A primitive drawn in one piece.
    pub const WHOLE: Part = Part { first: true, last: true, triangles_before: 0 };
}

/// How a part that is not the last is drawn: its first `drawn` vertices, then the next part
/// begins with the vertices `kept` names (those it shares with this one, then those of its
/// incomplete primitive).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Split {
    pub drawn: usize,
    kept: [usize; 4],
    kept_len: usize,
}

impl Split {
    pub fn kept(&self) -> &[usize] {
        &self.kept[..self.kept_len]
    }
}

/// Where a part of `count` vertices of `mode` (count at least 8) is cut. Strips are cut after
/// an even number of triangles, so that the next part's triangles keep their winding; a
/// polygon keeps its last triangle for the next part, so that the part glEnd closes always
/// has one to carry the closing edge.
pub fn split_part(mode: Mode, count: usize) -> Split {
    let whole = |size: usize| count - count % size;
    let (drawn, shared): (usize, &[usize]) = match mode {
        Mode::Points => (count, &[]),
        Mode::Lines => (whole(2), &[]),
        Mode::Triangles => (whole(3), &[]),
        Mode::Quads => (whole(4), &[]),
        Mode::LineStrip => (count, &[1]),
        Mode::TriangleStrip | Mode::QuadStrip => (whole(2), &[2, 1]),
        Mode::LineLoop | Mode::TriangleFan => (count, &[0, 1]),
        Mode::Polygon => (count - 1, &[0, 1]),
    };
    let mut split = Split { drawn, kept: [0; 4], kept_len: 0 };
    // `shared` counts back from the end of what is drawn (0: the primitive's first vertex),
    // then the vertices not drawn follow.
    let from_end = |&back: &usize| if back == 0 { 0 } else { drawn - back };
    for index in shared.iter().map(from_end).chain(drawn..count) {
        split.kept[split.kept_len] = index;
        split.kept_len += 1;
    }
    split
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
pub fn assemble(mode: Mode, count: usize, part: Part, mut emit: impl FnMut(Assembled)) {
    use Assembled::*;
    match mode {
        Mode::Points => (0..count).for_each(|i| emit(Point(i))),
        Mode::Lines => (0..count / 2).for_each(|i| emit(Line { v: [2 * i, 2 * i + 1], provoking: 2 * i + 1 })),
        Mode::LineStrip | Mode::LineLoop => {
            // A later part of a loop begins with the loop's first vertex and then the last one
            // drawn: no segment joins those two.
            let from = if mode == Mode::LineLoop && !part.first { 2 } else { 1 };
            for i in from..count {
                emit(Line { v: [i - 1, i], provoking: i });
            }
            if mode == Mode::LineLoop && part.last && count >= 2 {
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

impl ExactSizeIterator for Triangles {}

impl Iterator for Triangles {
    type Item = ([usize; 3], usize);

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = self.made - self.next.min(self.made);
        (left, Some(left))
    }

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
        assemble(mode, n, Part::WHOLE, |a| out.push(a));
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

    /// Drawing a primitive in parts of every length makes the same primitives, of the same
    /// vertices, in the same order, as drawing it whole (for the triangles of strips, with the
    /// same winding).
    #[test]
    fn parts_make_what_the_whole_makes() {
        let modes = [Mode::Points, Mode::Lines, Mode::LineLoop, Mode::LineStrip, Mode::Triangles, Mode::TriangleStrip, Mode::TriangleFan, Mode::Quads, Mode::QuadStrip, Mode::Polygon];
        for mode in modes {
            for count in 0..60 {
                for part_length in 8..14 {
                    assert_eq!(in_parts(mode, count, part_length), collect(mode, count), "{mode:?} of {count} in parts of {part_length}");
                }
            }
        }
    }

    /// `assemble` over parts of `part_length` vertices, with indices into the whole batch.
    fn in_parts(mode: Mode, count: usize, part_length: usize) -> Vec<Assembled> {
        let mut out = Vec::new();
        let mut pending: Vec<usize> = Vec::new();
        let mut part = Part { first: true, last: false, triangles_before: 0 };
        for next in 0..=count {
            let ended = next == count;
            if !ended {
                pending.push(next);
            }
            if !ended && pending.len() < part_length {
                continue;
            }
            part.last = ended;
            let split = if ended { None } else { Some(split_part(mode, pending.len())) };
            let drawn = split.map_or(pending.len(), |s| s.drawn);
            let at = |i: usize| pending[i];
            assemble(mode, drawn, part, |a| {
                out.push(match a {
                    Assembled::Point(i) => Assembled::Point(at(i)),
                    Assembled::Line { v, provoking } => Assembled::Line { v: v.map(at), provoking: at(provoking) },
                    Assembled::Triangle { v, provoking } => Assembled::Triangle { v: v.map(at), provoking: at(provoking) },
                })
            });
            let Some(split) = split else { break };
            part = Part { first: false, last: false, triangles_before: part.triangles_before + triangles(mode, drawn).count() };
            pending = split.kept().iter().map(|&i| pending[i]).collect();
        }
        out
    }

    #[test]
    fn incomplete_primitives_are_dropped() {
        assert_eq!(collect(Mode::Triangles, 5).len(), 1);
        assert_eq!(collect(Mode::Quads, 7).len(), 2);
        assert_eq!(collect(Mode::QuadStrip, 3).len(), 0);
    }
}
