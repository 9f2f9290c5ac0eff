//! What the fragment stage is given besides a group of fragments' interpolated varyings: where
//! the fragments are, and the derivatives of their varyings across their 2x2 quads.
//!
//! The span loops shade groups of lanes that are quads or parts of quads: the lanes of a row
//! from an even column (each pair the top or bottom half of a quad), or both rows of a quad
//! row, or (on the full path of `fragment_ops.rs`) a single pixel. Whatever the group, a
//! fragment's window position and its quad's derivatives are worked out from its pixel and the
//! primitive's planes, the way softpipe's quad pipeline has them: every pixel of the quad is
//! evaluated as the plane gives it, covered or not, and the derivatives are differences of
//! those values. So they depend on the pixel alone, never on how the loops grouped it, and a
//! shader that picks a mipmap level per quad picks the same one in every loop.
//!
//! A shader that reads any of this says so ([`FragmentShader::READS_POSITION`],
//! [`FragmentShader::READS_DERIVATIVES`]); the others get their varyings alone: the place is
//! never worked out for them.
//!
//! [`FragmentShader::READS_POSITION`]: super::FragmentShader::READS_POSITION
//! [`FragmentShader::READS_DERIVATIVES`]: super::FragmentShader::READS_DERIVATIVES

use super::fragment_loop::Lanes;
use super::planes::{Interpolants, Plane};
use super::MAX_VARYINGS;

/// Where the lanes of a group are, in raster space (y down from the top row).
#[derive(Clone, Copy, Debug)]
pub(crate) enum Place<const L: usize> {
    /// Lane `k` is pixel (x + k, row).
    Row { x: i32, row: i32 },
    /// Lanes `k < L / 2` are pixels (x + k, top_row), the others the same columns of the row
    /// below: a quad row (`top_row` even).
    QuadRow { x: i32, top_row: i32 },
    /// Queued fragments (see `fragment_queue.rs`): lane `k` is pixel `pixels[k]` of a band of
    /// rows `width` pixels wide whose first framebuffer row (counted up) is `first_row`.
    Pixels { pixels: [u32; L], width: usize, first_row: usize },
}

/// Where `L` fragments handed to a shader are, and their quads (see the module's comment).
/// Their varyings come beside it, as an array the span loops keep in registers.
pub struct Fragments<'a, const L: usize> {
    /// How many varyings are set.
    count: usize,
    place: Place<L>,
    /// The primitive's planes, from which the quads' values are evaluated (none for queued
    /// fragments, which come from many primitives).
    planes: Option<&'a Interpolants>,
    /// The framebuffer's rows, to turn raster rows into window y.
    height: usize,
}

impl<'a, const L: usize> Fragments<'a, L> {
    #[inline(always)]
    pub(crate) fn new(count: usize, place: Place<L>, planes: Option<&'a Interpolants>, height: usize) -> Self {
        Fragments { count, place, planes, height }
    }

    /// [`Self::new`] for a shader of type `S`: nowhere in particular for one that reads
    /// neither positions nor derivatives, so that the span loops keep nothing of the place
    /// alive for it (their registers are all taken).
    #[inline(always)]
    pub(crate) fn for_shader<S: super::FragmentShader>(count: usize, place: Place<L>, planes: Option<&'a Interpolants>, height: usize) -> Self {
        if S::READS_POSITION || S::READS_DERIVATIVES {
            Fragments::new(count, place, planes, height)
        } else {
            Fragments::new(count, Place::Row { x: 0, row: 0 }, None, 0)
        }
    }

    /// Fragments nowhere in particular (no planes), `count` varyings set: for tests of shaders
    /// that read their varyings alone.
    #[cfg(test)]
    pub(crate) fn anywhere(count: usize) -> Self {
        Fragments { count, place: Place::Row { x: 0, row: 0 }, planes: None, height: 1 }
    }

    /// How many of the varyings are set (of those, only the ones the shader reads:
    /// [`super::FragmentShader::READS`], [`super::FragmentShader::FEWER_READS`]; the others are
    /// zero).
    #[inline(always)]
    pub fn count(&self) -> usize {
        self.count
    }

    /// The first [`Self::count`] of `varyings` of fragment `k` (the others zero), for shaders
    /// that shade one fragment at a time.
    #[inline(always)]
    pub fn fragment(&self, varyings: &[Lanes<L>; MAX_VARYINGS], k: usize) -> [f32; MAX_VARYINGS] {
        let mut one = [0.0; MAX_VARYINGS];
        for (v, lanes) in one.iter_mut().zip(varyings.iter()).take(self.count) {
            *v = lanes[k];
        }
        one
    }

    /// Each fragment's pixel: its column and its raster row.
    #[inline(always)]
    pub(crate) fn pixels(&self) -> [[i32; L]; 2] {
        let mut at = [[0; L]; 2];
        for k in 0..L {
            let (column, row) = match self.place {
                Place::Row { x, row } => (x + k as i32, row),
                Place::QuadRow { x, top_row } => {
                    let half = L / 2;
                    (x + (k % half) as i32, top_row + (k / half) as i32)
                }
                Place::Pixels { pixels, width, first_row } => {
                    let width = width.max(1);
                    let window_row = pixels[k] as usize / width + first_row;
                    ((pixels[k] as usize % width) as i32, self.height as i32 - 1 - window_row as i32)
                }
            };
            (at[0][k], at[1][k]) = (column, row);
        }
        at
    }

    /// Each fragment's window position: its pixel's centre, x to the right and y up from the
    /// bottom row, as GL's window coordinates have it.
    #[inline(always)]
    pub fn window_position(&self) -> [Lanes<L>; 2] {
        let [columns, rows] = self.pixels();
        let bottom_row = self.height as i32 - 1;
        [columns.map(|x| x as f32 + 0.5), rows.map(|row| (bottom_row - row) as f32 + 0.5)]
    }

    /// The derivatives of varying `i` at each fragment, d/dx and d/dy in window coordinates:
    /// those of its quad, as softpipe takes them, the bottom-right pixel's value less the
    /// bottom-left's and the top-left's less the bottom-left's (see [`Self::quad_values`]).
    /// Every fragment of a quad gets the same. Queued fragments have no planes, and get zeros: a
    /// shader that reads these is never queued ([`super::FragmentShader::READS_DERIVATIVES`]).
    #[inline(always)]
    pub fn derivatives(&self, i: usize) -> [Lanes<L>; 2] {
        let [top_left, bottom_left, bottom_right] = self.quad_values(i);
        let mut d = [[0.0; L]; 2];
        for k in 0..L {
            d[0][k] = bottom_right[k] - bottom_left[k];
            d[1][k] = top_left[k] - bottom_left[k];
        }
        d
    }

    /// The values of varying `i` at the top-left, bottom-left and bottom-right pixels of each
    /// fragment's quad, each the plane's at that pixel (covered or not) divided by the
    /// interpolated 1/w where the primitive is perspective-correct: what softpipe's quad holds
    /// there. A texture sampler takes its level of detail from these after dividing by q.
    /// Zeros for queued fragments, as [`Self::derivatives`].
    #[inline(always)]
    pub fn quad_values(&self, i: usize) -> [Lanes<L>; 3] {
        let mut values = [[0.0; L]; 3];
        let Some(planes) = self.planes else { return values };
        let Some(plane) = planes.varyings.get(i) else { return values };
        let [columns, rows] = self.pixels();
        for k in 0..L {
            let quad = [(columns[k] & !1) as f32, (rows[k] & !1) as f32];
            let mut corners = quad_values(plane, quad);
            if planes.perspective {
                let w = quad_values(&planes.w, quad);
                corners = [corners[0] / w[0], corners[1] / w[1], corners[2] / w[2]];
            }
            for (value, corner) in values.iter_mut().zip(corners) {
                value[k] = corner;
            }
        }
        values
    }
}

/// The values of `plane` at the top-left, bottom-left and bottom-right pixel of the quad whose
/// top-left pixel is at `quad` (raster x and y, even), exactly as the span loops evaluate
/// those pixels (see `planes.rs`: the quad's base, then `dadx` for the right column, then `dady`
/// for the bottom row).
#[inline(always)]
fn quad_values(plane: &Plane, quad: [f32; 2]) -> [f32; 3] {
    let top_left = (plane.a0 + plane.dadx * quad[0]) + plane.dady * quad[1];
    [top_left, top_left + plane.dady, (top_left + plane.dadx) + plane.dady]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::fragment_loop::{NARROW_ONLY, ROWS_ONLY};
    use crate::raster::{channel_to_u8, DepthFunc, FragmentOps, FragmentShader, Framebuffer, RasterState, RasterVertex, Shading};
    use std::collections::HashMap;
    use std::sync::atomic::Ordering;
    use std::sync::{Arc, Mutex};

    /// The ways the span loops group a primitive's pixels: quad rows (AVX2 when the CPU has
    /// it), rows one at a time, groups of 4 lanes only, and the full path one pixel at a time.
    const LOOPS: [(&str, bool, bool, bool); 4] = [("quad rows", false, false, false), ("rows", true, false, false), ("narrow", false, true, false), ("full path", false, false, true)];

    /// Draws `triangles` (each vertex's varyings from the closure) with `program`, through the
    /// loop `loops` names, each triangle drawn to the end before the next (`between` runs
    /// then), on one thread.
    fn draw(program: Arc<dyn crate::raster::ShaderProgram>, size: (usize, usize), triangles: &[[RasterVertex; 3]], loops: (bool, bool, bool), mut between: impl FnMut(&mut Framebuffer)) -> Framebuffer {
        let (rows, narrow, full) = loops;
        ROWS_ONLY.store(rows, Ordering::Relaxed);
        NARROW_ONLY.store(narrow, Ordering::Relaxed);
        let mut fb = Framebuffer::new(size.0, size.1);
        fb.set_threads(1);
        // The alpha test (always passing) sends every fragment down the full path.
        let ops = FragmentOps { alpha_test: full.then_some((DepthFunc::Always, 0.0)), ..FragmentOps::default() };
        for tri in triangles {
            let id = fb.register_state(RasterState { ops, varying_count: 4, program: program.clone(), samples: None });
            fb.queue_triangle(tri.each_ref(), Shading::Smooth, id);
            fb.finish();
            between(&mut fb);
        }
        ROWS_ONLY.store(false, Ordering::Relaxed);
        NARROW_ONLY.store(false, Ordering::Relaxed);
        fb
    }

    fn vertex(x: f32, y: f32, w: f32, varyings: [f32; 4]) -> RasterVertex {
        let mut v = RasterVertex { x, y, z: 0.5, inv_w: 1.0 / w, ..RasterVertex::default() };
        v.varyings[..4].copy_from_slice(&varyings);
        v
    }

    /// Triangles of every size over a 64 x 48 frame, perspective-correct (w from 1 to 4).
    fn triangles() -> Vec<[RasterVertex; 3]> {
        let mut seed = 0x2545_F491u32;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed >> 8) as f32 / (1 << 24) as f32
        };
        (0..60)
            .map(|i| {
                let size = [3.0, 9.0, 30.0, 90.0][i % 4];
                let (cx, cy) = (rnd() * 64.0, rnd() * 48.0);
                std::array::from_fn(|_| vertex(cx + (rnd() - 0.5) * size, cy + (rnd() - 0.5) * size, 1.0 + 3.0 * rnd(), [rnd(), rnd() * 8.0, rnd(), 1.0]))
            })
            .collect()
    }

    /// Colours each fragment by its window position: red x / 64, green y / 64.
    #[derive(Default)]
    struct Position<const QUEUED: bool>;

    impl<const Q: bool> FragmentShader for Position<Q> {
        const READS: usize = 1;
        const QUEUED: bool = Q;
        const READS_POSITION: bool = true;

        fn shade<const L: usize>(&self, _: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
            let [x, y] = fragments.window_position();
            *rgba = [x.map(|x| x / 64.0), y.map(|y| y / 64.0), [0.0; L], [1.0; L]];
        }
    }

    #[test]
    fn every_fragment_knows_its_window_position() {
        let expected = |x: usize, y: usize| [channel_to_u8((x as f32 + 0.5) / 64.0), channel_to_u8((y as f32 + 0.5) / 64.0), 0, 255];
        let programs: [Arc<dyn crate::raster::ShaderProgram>; 2] = [Arc::new(Position::<false>), Arc::new(Position::<true>)];
        for program in programs {
            for (name, rows, narrow, full) in LOOPS {
                let fb = draw(program.clone(), (64, 48), &triangles(), (rows, narrow, full), |_| {});
                let mut covered = 0;
                for y in 0..48 {
                    for x in 0..64 {
                        let pixel = fb.pixel(x, y).unwrap();
                        if pixel != [0; 4] {
                            assert_eq!(pixel, expected(x, y), "{name}: pixel ({x}, {y})");
                            covered += 1;
                        }
                    }
                }
                assert!(covered > 2000, "{name}: {covered} pixels covered");
            }
        }
    }

    /// What a shader saw of each fragment it shaded: varying 1 and its derivatives.
    #[derive(Default)]
    struct Recorder {
        /// (column, raster row) -> (value, d/dx, d/dy), of the triangle being drawn.
        seen: Mutex<HashMap<(i32, i32), [f32; 3]>>,
    }

    impl FragmentShader for Recorder {
        const READS_DERIVATIVES: bool = true;

        fn shade<const L: usize>(&self, varyings: &[Lanes<L>; MAX_VARYINGS], fragments: &Fragments<L>, rgba: &mut [Lanes<L>; 4]) {
            let [columns, rows] = fragments.pixels();
            let [ddx, ddy] = fragments.derivatives(1);
            let mut seen = self.seen.lock().unwrap();
            for k in 0..L {
                let now = [varyings[1][k], ddx[k], ddy[k]];
                // A pixel seen twice (a group's lanes reaching past its span) sees the same.
                if let Some(before) = seen.insert((columns[k], rows[k]), now) {
                    assert_eq!(before.map(f32::to_bits), now.map(f32::to_bits), "pixel ({}, {})", columns[k], rows[k]);
                }
            }
            *rgba = [[1.0; L]; 4];
        }
    }

    /// Each fragment's derivatives are those of its quad, the differences softpipe takes of the
    /// quad's pixels' own values (bottom-right less bottom-left, top-left less bottom-left), to
    /// the bit, and the same whichever loop shaded the quad.
    #[test]
    fn derivatives_are_the_differences_of_the_quad_s_values() {
        let triangles = triangles();
        let mut by_loop = Vec::new();
        for (name, rows, narrow, full) in LOOPS {
            let recorder = Arc::new(Recorder::default());
            let mut seen_per_triangle = Vec::new();
            draw(recorder.clone(), (64, 48), &triangles, (rows, narrow, full), |_| seen_per_triangle.push(std::mem::take(&mut *recorder.seen.lock().unwrap())));
            let mut checked = 0;
            for seen in &seen_per_triangle {
                for (&(x, row), &[_, ddx, ddy]) in seen {
                    let (qx, qy) = (x & !1, row & !1);
                    let value = |p: (i32, i32)| seen.get(&p).map(|v| v[0]);
                    // Where the loop evaluated the quad's pixels too (a helper or a covered one).
                    if let (Some(top_left), Some(bottom_left), Some(bottom_right)) = (value((qx, qy)), value((qx, qy + 1)), value((qx + 1, qy + 1))) {
                        assert_eq!(ddx.to_bits(), (bottom_right - bottom_left).to_bits(), "{name}: d/dx at ({x}, {row})");
                        assert_eq!(ddy.to_bits(), (top_left - bottom_left).to_bits(), "{name}: d/dy at ({x}, {row})");
                        checked += 1;
                    }
                }
            }
            assert!(checked > 5000, "{name}: {checked} fragments checked");
            by_loop.push((name, seen_per_triangle));
        }
        // Every loop saw the same derivatives wherever two saw the same pixel.
        let (_, first) = &by_loop[0];
        for (name, other) in &by_loop[1..] {
            for (a, b) in first.iter().zip(other) {
                for (pixel, seen) in b {
                    if let Some(reference) = a.get(pixel) {
                        assert_eq!(reference.map(f32::to_bits), seen.map(f32::to_bits), "{name} at {pixel:?}");
                    }
                }
            }
        }
    }

    /// On a plane without perspective, d/dx and d/dy are the plane's slopes (to rounding), y
    /// up.
    #[test]
    fn derivatives_of_a_linear_varying_are_its_slopes() {
        // Varying 1 is 0.25 x + 0.125 y in window coordinates.
        let value = |x: f32, y: f32| 0.25 * x + 0.125 * y;
        let corner = |x: f32, y: f32| vertex(x, y, 1.0, [0.0, value(x, y), 0.0, 1.0]);
        let tri = [corner(-10.0, -10.0), corner(100.0, -10.0), corner(-10.0, 100.0)];
        let recorder = Arc::new(Recorder::default());
        draw(recorder.clone(), (64, 48), &[tri], (false, false, false), |_| {});
        let seen = recorder.seen.lock().unwrap();
        assert!(seen.len() > 1000);
        for (pixel, [_, ddx, ddy]) in seen.iter() {
            assert!((ddx - 0.25).abs() < 1e-4 && (ddy - 0.125).abs() < 1e-4, "at {pixel:?}: ({ddx}, {ddy})");
        }
    }
}
