//! Gathering a batch's triangles into meshes for the framebuffer's queue.
//!
//! A strip's triangles share their vertices: queued one by one, each vertex is copied three
//! times, and every triangle is boxed, tested and binned on the context's thread, which in a
//! finely tessellated scene is the busier of the two. Gathered into a mesh of consecutive
//! vertices, the vertices are copied once and the mesh is binned once; the band jobs then
//! test its triangles (see `Framebuffer::queue_triangle_mesh`).

use crate::raster::{MeshTriangle, MESH_VERTICES};
use std::ops::Range;

/// The most vertices gathered into one mesh. Larger meshes cost less to queue but have larger
/// boxes, so that more band jobs go through triangles that do not reach their rows
/// (docs/performance.md).
const GATHERED_VERTICES: usize = 32;

/// The most triangles of one mesh: as many as a list of separate triangles (three vertices
/// each) or a strip can make of [`GATHERED_VERTICES`] vertices.
const GATHERED_TRIANGLES: usize = GATHERED_VERTICES - 2;

const _: () = assert!(GATHERED_VERTICES <= MESH_VERTICES);

/// Triangles of consecutive vertices of a batch, gathered in drawing order.
pub(super) struct GatheredMesh {
    /// The batch's vertices the triangles name, from the first triangle's lowest.
    vertices: Range<usize>,
    /// The bands any of the triangles touches.
    bands: Range<usize>,
    triangles: [MeshTriangle; GATHERED_TRIANGLES],
    len: usize,
}

/// What a [`GatheredMesh`] hands over to be queued.
pub(super) struct Gathered<'m> {
    /// The batch's vertices the triangles index from.
    pub vertices: Range<usize>,
    pub triangles: &'m [MeshTriangle],
    pub bands: Range<usize>,
}

impl GatheredMesh {
    pub(super) fn new() -> Self {
        GatheredMesh { vertices: 0..0, bands: 0..0, triangles: [MeshTriangle::default(); GATHERED_TRIANGLES], len: 0 }
    }

    /// Adds the triangle `v` (indices into the batch), which touches `bands` (not empty),
    /// when the mesh has room for it and for its vertices, which must not come before the
    /// first triangle's lowest; false, mesh untouched, when it has not (queue the mesh, then
    /// add the triangle again).
    #[inline(always)]
    pub(super) fn add(&mut self, v: [usize; 3], bands: &Range<usize>) -> bool {
        let (lo, hi) = (v[0].min(v[1]).min(v[2]), v[0].max(v[1]).max(v[2]));
        if self.len == 0 {
            (self.vertices, self.bands) = (lo..lo, bands.clone());
        }
        let first = self.vertices.start;
        if self.len == GATHERED_TRIANGLES || lo < first || hi - first >= GATHERED_VERTICES {
            return false;
        }
        self.vertices.end = self.vertices.end.max(hi + 1);
        self.bands = self.bands.start.min(bands.start)..self.bands.end.max(bands.end);
        // Below GATHERED_VERTICES (checked above), so each fits in a byte.
        let local = v.map(|k| (k - first) as u8);
        self.triangles[self.len] = MeshTriangle::new(local, bands);
        self.len += 1;
        true
    }

    /// What was gathered, leaving an empty mesh for what comes next; `None` when nothing was.
    pub(super) fn take(&mut self) -> Option<Gathered<'_>> {
        let len = std::mem::take(&mut self.len);
        (len > 0).then(|| Gathered { vertices: self.vertices.clone(), triangles: &self.triangles[..len], bands: self.bands.clone() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_mesh_takes_triangles_of_nearby_vertices_in_order() {
        let mut mesh = GatheredMesh::new();
        assert!(mesh.take().is_none());
        assert!(mesh.add([5, 6, 7], &(3..4)) && mesh.add([7, 6, 8], &(2..3)));
        // Before the first triangle's lowest vertex, or too far past it: not taken.
        assert!(!mesh.add([4, 6, 7], &(0..9)));
        assert!(!mesh.add([5, 6, 5 + GATHERED_VERTICES], &(0..9)));
        assert!(mesh.add([5, 6, 4 + GATHERED_VERTICES], &(3..6)));
        let gathered = mesh.take().expect("three triangles");
        assert_eq!((gathered.vertices, gathered.bands), (5..5 + GATHERED_VERTICES, 2..6));
        let last = GATHERED_VERTICES as u8 - 1;
        let expected = [([0, 1, 2], 3..4), ([2, 1, 3], 2..3), ([0, 1, last], 3..6)].map(|(v, bands)| MeshTriangle::new(v, &bands));
        assert_eq!(gathered.triangles, expected);
        assert!(mesh.take().is_none(), "taking empties it");
        // A full mesh takes no more.
        (0..GATHERED_TRIANGLES).for_each(|t| assert!(mesh.add([t, t + 1, t + 2], &(1..2))));
        assert!(!mesh.add([3, 4, 5], &(1..2)));
        let full = mesh.take().expect("a full mesh");
        assert_eq!((full.vertices, full.triangles.len(), full.bands), (0..GATHERED_VERTICES, GATHERED_TRIANGLES, 1..2));
    }
}
