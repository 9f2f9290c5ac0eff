//! Lines, in raster space, the way softpipe draws them: thin lines with a Bresenham walk from
//! the truncated start point (the last pixel left out), wide lines as a rectangle made of two
//! triangles by softpipe's draw module.

use super::plane::{FragmentSink, Interpolants, Plane};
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
    for _ in 0..major {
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
