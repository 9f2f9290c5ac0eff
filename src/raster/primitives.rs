//! Triangles, lines and points. A first, straightforward implementation: edge functions in fixed
//! point over the bounding box.

use super::{channel_to_u8, depth_to_u24, FragmentShader, Framebuffer, Primitive, RasterVertex, Shading, MAX_VARYINGS};

/// Sub-pixel precision of vertex positions: 1/256 of a pixel.
const SUBPIXEL_BITS: i32 = 8;
const SUBPIXEL: f32 = (1 << SUBPIXEL_BITS) as f32;

/// Holds scratch state reused across primitives so that drawing allocates nothing.
#[derive(Default)]
pub struct Rasterizer {}

fn to_fixed(v: f32) -> i64 {
    let f = (v * SUBPIXEL).round();
    // Clipping keeps window coordinates within a guard band; clamp anyway so NaN or huge values
    // cannot overflow the edge arithmetic.
    if f.is_nan() { 0 } else { f.clamp(-(1i64 << 40) as f32, (1i64 << 40) as f32) as i64 }
}

impl Rasterizer {
    pub fn new() -> Self {
        Rasterizer {}
    }

    /// Fills a triangle. Either winding is accepted; culling is the caller's business.
    pub fn triangle<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &[RasterVertex; 3],
        prim: &Primitive,
        shader: &S,
    ) {
        let p: [(i64, i64); 3] = [0, 1, 2].map(|i| (to_fixed(v[i].x), to_fixed(v[i].y)));
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
        if area == 0 {
            return;
        }
        // Order the vertices counter-clockwise so that every edge function is positive inside.
        let (order, area) = if area > 0 { ([0usize, 1, 2], area) } else { ([0usize, 2, 1], -area) };
        let q = order.map(|i| p[i]);
        let verts = order.map(|i| &v[i]);
        let (w, h) = (fb.width() as i64, fb.height() as i64);
        let min_x = ((q.iter().map(|a| a.0).min().unwrap_or(0) >> SUBPIXEL_BITS) - 1).max(0);
        let max_x = ((q.iter().map(|a| a.0).max().unwrap_or(0) >> SUBPIXEL_BITS) + 1).min(w - 1);
        let min_y = ((q.iter().map(|a| a.1).min().unwrap_or(0) >> SUBPIXEL_BITS) - 1).max(0);
        let max_y = ((q.iter().map(|a| a.1).max().unwrap_or(0) >> SUBPIXEL_BITS) + 1).min(h - 1);
        let (mut x_lo, mut x_hi, mut y_lo, mut y_hi) = (min_x, max_x, min_y, max_y);
        if let Some(s) = prim.ops.scissor {
            x_lo = x_lo.max(s.x0 as i64);
            y_lo = y_lo.max(s.y0 as i64);
            x_hi = x_hi.min(s.x1 as i64 - 1);
            y_hi = y_hi.min(s.y1 as i64 - 1);
        }
        // Edge i runs from q[i] to q[i+1]; the vertex opposite it is q[i+2].
        let edges: [(i64, i64, i64, bool); 3] = [0, 1, 2].map(|i| {
            let (a, b) = (q[i], q[(i + 1) % 3]);
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            // Ties on an edge go to the right and top edges, as softpipe decides them.
            let owns_ties = dy > 0 || (dy == 0 && dx < 0);
            (a.0 * dy - a.1 * dx, dy, dx, owns_ties)
        });
        let half = 1i64 << (SUBPIXEL_BITS - 1);
        let area_f = area as f64;
        let mut vary = [0.0f32; MAX_VARYINGS];
        let n = prim.varying_count.min(MAX_VARYINGS);
        if prim.shading == Shading::Flat {
            vary[..n].copy_from_slice(&v[0].varyings[..n]);
        }
        for y in y_lo..=y_hi {
            let cy = (y << SUBPIXEL_BITS) + half;
            for x in x_lo..=x_hi {
                let cx = (x << SUBPIXEL_BITS) + half;
                let mut e = [0i64; 3];
                let mut inside = true;
                for (k, &(c, dy, dx, owns)) in edges.iter().enumerate() {
                    // e > 0 inside: (cx - ax) * dy - (cy - ay) * dx, negated for CCW.
                    let val = -(cx * dy - cy * dx - c);
                    e[k] = val;
                    if val < 0 || (val == 0 && !owns) {
                        inside = false;
                        break;
                    }
                }
                if !inside {
                    continue;
                }
                // Barycentric weight of vertex k is the edge function of the opposite edge.
                let l = [e[1] as f64 / area_f, e[2] as f64 / area_f, e[0] as f64 / area_f];
                let z = (l[0] * verts[0].z as f64 + l[1] * verts[1].z as f64 + l[2] * verts[2].z as f64) as f32;
                if prim.shading == Shading::Smooth {
                    let pw = [0, 1, 2].map(|k| l[k] as f32 * verts[k].inv_w);
                    let denom = pw[0] + pw[1] + pw[2];
                    for i in 0..n {
                        vary[i] = (pw[0] * verts[0].varyings[i] + pw[1] * verts[1].varyings[i] + pw[2] * verts[2].varyings[i]) / denom;
                    }
                }
                write_fragment(fb, x as usize, y as usize, z, &vary, prim, shader);
            }
        }
    }

    /// Draws a line of the given width (a parallelogram of `width` pixels across its minor axis).
    pub fn line<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &[RasterVertex; 2],
        width: f32,
        prim: &Primitive,
        shader: &S,
    ) {
        let (dx, dy) = (v[1].x - v[0].x, v[1].y - v[0].y);
        let steps = dx.abs().max(dy.abs()).ceil().max(1.0) as i64;
        let x_major = dx.abs() >= dy.abs();
        let w = width.round().max(1.0) as i64;
        let n = prim.varying_count.min(MAX_VARYINGS);
        let mut vary = [0.0f32; MAX_VARYINGS];
        if prim.shading == Shading::Flat {
            vary[..n].copy_from_slice(&v[0].varyings[..n]);
        }
        for s in 0..steps {
            let t = (s as f32 + 0.5) / steps as f32;
            let (x, y) = (v[0].x + dx * t, v[0].y + dy * t);
            let z = v[0].z + (v[1].z - v[0].z) * t;
            if prim.shading == Shading::Smooth {
                let (a, b) = ((1.0 - t) * v[0].inv_w, t * v[1].inv_w);
                for i in 0..n {
                    vary[i] = (a * v[0].varyings[i] + b * v[1].varyings[i]) / (a + b);
                }
            }
            for k in 0..w {
                let off = (k - (w - 1) / 2) as f32;
                let (px, py) = if x_major { (x, y + off) } else { (x + off, y) };
                if px >= 0.0 && py >= 0.0 && (px as usize) < fb.width() && (py as usize) < fb.height() {
                    write_fragment(fb, px as usize, py as usize, z, &vary, prim, shader);
                }
            }
        }
    }

    /// Draws a square point of `size` pixels centred on the vertex.
    pub fn point<S: FragmentShader>(
        &mut self,
        fb: &mut Framebuffer,
        v: &RasterVertex,
        size: f32,
        prim: &Primitive,
        shader: &S,
    ) {
        let s = size.round().max(1.0);
        let x0 = (v.x - s / 2.0 + 0.5).floor() as i64;
        let y0 = (v.y - s / 2.0 + 0.5).floor() as i64;
        for y in y0..y0 + s as i64 {
            for x in x0..x0 + s as i64 {
                if x >= 0 && y >= 0 && (x as usize) < fb.width() && (y as usize) < fb.height() {
                    write_fragment(fb, x as usize, y as usize, v.z, &v.varyings, prim, shader);
                }
            }
        }
    }
}

/// Runs the shader and the per-fragment operations for one covered pixel.
#[inline]
fn write_fragment<S: FragmentShader>(
    fb: &mut Framebuffer,
    x: usize,
    y: usize,
    z: f32,
    vary: &[f32; MAX_VARYINGS],
    prim: &Primitive,
    shader: &S,
) {
    let ops = prim.ops;
    if let Some(s) = ops.scissor {
        if (x as i32) < s.x0 || (x as i32) >= s.x1 || (y as i32) < s.y0 || (y as i32) >= s.y1 {
            return;
        }
    }
    let idx = y * fb.width() + x;
    if let Some(func) = ops.depth_test {
        let zi = depth_to_u24(z);
        if !func.passes(zi, fb.depth[idx]) {
            return;
        }
        if ops.depth_write {
            fb.depth[idx] = zi;
        }
    }
    let rgba = shader.shade(vary);
    let px = &mut fb.color[idx];
    for c in 0..4 {
        if ops.color_mask[c] {
            px[c] = channel_to_u8(rgba[c]);
        }
    }
}
