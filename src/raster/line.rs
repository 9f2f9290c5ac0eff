//! Lines, in raster space, the way softpipe draws them: thin lines with a Bresenham walk from
//! the truncated start point (the last pixel left out), wide lines as a rectangle made of two
//! triangles by softpipe's draw module.

use super::fragment_loop::FragmentSink;
use super::planes::{Interpolants, Plane};
use super::triangle::RasterPoint;
use super::{FragmentShader, Shading, MAX_VARYINGS};

/// softpipe widens a line into triangles only when its width rounds to more than one pixel.
pub(crate) fn is_wide(width: f32) -> bool {
    width.round() > 1.0
}

/// The planes of a thin line: each value varies along the line direction only.
fn line_interpolants(ends: &[RasterPoint; 2], shading: Shading, count: usize) -> Option<Interpolants> {
    let (a, b) = (&ends[0], &ends[1]);
    let dx = b.x - a.x;
    let dy = b.y - a.y;
    // Not an area: the squared length, which turns a difference into slopes along the line.
    let length2 = dx * dx + dy * dy;
    if length2 == 0.0 || !length2.is_finite() {
        return None;
    }
    let one_over = 1.0 / length2;
    let plane = |v0: f32, v1: f32| {
        let da = v1 - v0;
        let dadx = da * dx * one_over;
        let dady = da * dy * one_over;
        Plane { a0: v0 - (dadx * (a.x - 0.5) + dady * (a.y - 0.5)), dadx, dady }
    };
    let z = plane(a.z, b.z);
    let w = plane(a.w, b.w);
    Some(match shading {
        Shading::Flat => Interpolants::flat(z, w, a.varyings, count),
        Shading::Smooth => {
            let mut varyings = [Plane::default(); MAX_VARYINGS];
            for (i, p) in varyings.iter_mut().enumerate().take(count) {
                *p = plane(a.varyings[i] * a.w, b.varyings[i] * b.w);
            }
            Interpolants { z, w, varyings, count, perspective: true }
        }
    })
}

/// A one-pixel-wide line: starting at the pixel containing the first end point, one pixel per
/// step along the major axis for `|major delta|` steps (counted between truncated end points),
/// so the pixel of the last end point is not drawn.
pub(crate) fn draw_thin_line<S: FragmentShader>(
    ends: &[RasterPoint; 2],
    shading: Shading,
    count: usize,
    sink: &mut FragmentSink<S>,
) {
    let (mut x, mut y) = (ends[0].x as i32, ends[0].y as i32);
    let (x1, y1) = (ends[1].x as i32, ends[1].y as i32);
    let (dx, dy) = (x1.saturating_sub(x), y1.saturating_sub(y));
    if dx == 0 && dy == 0 {
        return;
    }
    let Some(interp) = line_interpolants(ends, shading, count) else { return };
    let (x_step, y_step) = (dx.signum(), dy.signum());
    let (dx, dy) = (dx.saturating_abs(), dy.saturating_abs());
    // Bresenham's decision variable, in the integer form softpipe uses (in i64 so that the
    // doubled deltas of absurd coordinates cannot overflow; real ones fit in i32 either way).
    let (major, minor) = if dx > dy { (dx as i64, dy as i64) } else { (dy as i64, dx as i64) };
    let increment = minor + minor;
    let mut error = increment - major;
    let decrement = error - major;
    let clip = sink.clip;
    // A line starting far outside the clip rectangle along its major axis (an end point near
    // i32::MAX after clipping overflowed f32) would walk billions of pixels to reach it: jump
    // there in one step instead, to the very state the walk would reach.
    let (pos, step, lo, hi) = if dx > dy { (x, x_step, clip.min_x, clip.max_x) } else { (y, y_step, clip.min_y, clip.max_y) };
    let skip = steps_to_enter(pos, step, lo, hi);
    if skip >= major {
        return;
    }
    if skip > 0 {
        let minor_steps = bresenham_minor_steps(skip, increment, major);
        error += skip * increment - 2 * major * minor_steps;
        let (major_moved, minor_moved) = (skip as i32 * (if dx > dy { x_step } else { y_step }), minor_steps as i32);
        if dx > dy {
            x = x.saturating_add(major_moved);
            y = y.saturating_add(minor_moved * y_step);
        } else {
            y = y.saturating_add(major_moved);
            x = x.saturating_add(minor_moved * x_step);
        }
    }
    for _ in skip..major {
        // Past the clip rectangle along the major axis nothing more can be drawn.
        let (pos, step, lo, hi) = if dx > dy { (x, x_step, clip.min_x, clip.max_x) } else { (y, y_step, clip.min_y, clip.max_y) };
        if (step > 0 && pos >= hi) || (step < 0 && pos < lo) {
            break;
        }
        sink.pixel(&interp, x, y);
        let step_minor = error >= 0;
        error += if step_minor { decrement } else { increment };
        if dx > dy {
            x += x_step;
            if step_minor {
                y += y_step;
            }
        } else {
            y += y_step;
            if step_minor {
                x += x_step;
            }
        }
    }
}

/// How many steps of `step` (+1 or -1) take `pos` into [lo, hi) (0 when already there or
/// moving away, where the walk stops at once).
fn steps_to_enter(pos: i32, step: i32, lo: i32, hi: i32) -> i64 {
    match step {
        1 if pos < lo => lo as i64 - pos as i64,
        -1 if pos >= hi => pos as i64 - (hi as i64 - 1),
        _ => 0,
    }
}

/// How many of the first `k` Bresenham steps also step along the minor axis. The decision
/// variable starts at increment - major and stays in [increment - 2 major, increment), which
/// makes the count (k increment + major) / (2 major); i128 because k and the increment can both
/// be near 2^32.
fn bresenham_minor_steps(k: i64, increment: i64, major: i64) -> i64 {
    ((k as i128 * increment as i128 + major as i128) / (2 * major as i128)) as i64
}

/// The two triangles softpipe's draw module makes of a wide line: the segment stretched by
/// half the width on both sides across its major axis, moved by 1/8 pixel across it and by half
/// a pixel back along it.
pub(crate) fn wide_line_triangles<'a>(ends: &[RasterPoint<'a>; 2], width: f32) -> [[RasterPoint<'a>; 3]; 2] {
    let half_width = 0.5 * width;
    const BIAS: f32 = 0.125;
    let (a, b) = (ends[0], ends[1]);
    let [mut a_lo, mut a_hi, mut b_lo, mut b_hi] = [a, a, b, b];
    let x_major = (a.x - b.x).abs() > (a.y - b.y).abs();
    if x_major {
        let shift = if a.x < b.x { -0.5 } else { 0.5 };
        for (p, side) in [(&mut a_lo, -1.0), (&mut a_hi, 1.0), (&mut b_lo, -1.0), (&mut b_hi, 1.0)] {
            p.y = if side < 0.0 { p.y - half_width - BIAS } else { p.y + half_width - BIAS };
            p.x += shift;
        }
    } else {
        let shift = if a.y < b.y { -0.5 } else { 0.5 };
        for (p, side) in [(&mut a_lo, -1.0), (&mut a_hi, 1.0), (&mut b_lo, -1.0), (&mut b_hi, 1.0)] {
            p.x = if side < 0.0 { p.x - half_width + BIAS } else { p.x + half_width + BIAS };
            p.y += shift;
        }
    }
    [[a_lo, b_lo, b_hi], [a_lo, b_hi, a_hi]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The walk of draw_thin_line, step by step: (minor steps taken, decision variable).
    fn walk(k: i64, major: i64, minor: i64) -> (i64, i64) {
        let increment = minor + minor;
        let mut error = increment - major;
        let decrement = error - major;
        let mut minor_steps = 0;
        for _ in 0..k {
            let step_minor = error >= 0;
            error += if step_minor { decrement } else { increment };
            minor_steps += step_minor as i64;
        }
        (minor_steps, error)
    }

    #[test]
    fn skipping_ahead_reaches_the_state_of_the_walk() {
        for major in 1..40 {
            for minor in 0..=major {
                for k in 0..=major {
                    let increment = 2 * minor;
                    let steps = bresenham_minor_steps(k, increment, major);
                    let error = increment - major + k * increment - 2 * major * steps;
                    assert_eq!((steps, error), walk(k, major, minor), "major {major} minor {minor} k {k}");
                }
            }
        }
    }

    /// A line from far beyond the framebuffer (an end point clipping left near i32::MAX) draws
    /// the pixels of the whole walk at once: before the skip it took seconds to get there.
    #[test]
    fn a_line_from_far_outside_draws_its_visible_pixels_at_once() {
        use crate::raster::{ColorShader, FragmentOps, Framebuffer, Primitive, RasterVertex, Rasterizer, Shading};
        let end = |x: f32, y: f32| RasterVertex { x, y, z: 0.5, inv_w: 1.0, varyings: [1.0; crate::raster::MAX_VARYINGS] };
        let ops = FragmentOps::default();
        let prim = Primitive { varying_count: 4, shading: Shading::Smooth, ops: &ops };
        let mut fb = Framebuffer::new(10, 10);
        let started = std::time::Instant::now();
        Rasterizer::new().line(&mut fb, &[end(2.0e9, 2.5), end(2.0, 2.5)], 1.0, &prim, &ColorShader);
        assert!(started.elapsed() < std::time::Duration::from_secs(1), "took {:?}", started.elapsed());
        // A horizontal line y = 2.5 from the right edge to x = 3 (the last pixel left out).
        let lit: Vec<usize> = (0..10).filter(|&x| fb.pixel(x, 2) == Some([255; 4])).collect();
        assert_eq!(lit, (3..10).collect::<Vec<_>>());
    }

    #[test]
    fn entering_the_clip_range() {
        assert_eq!(steps_to_enter(-5, 1, 0, 10), 5);
        assert_eq!(steps_to_enter(i32::MAX, -1, 0, 10), i32::MAX as i64 - 9);
        assert_eq!(steps_to_enter(3, 1, 0, 10), 0);
        assert_eq!(steps_to_enter(-5, -1, 0, 10), 0);
    }
}
