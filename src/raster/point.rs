//! Square points, in raster space, placed as softpipe places them.

use super::fragment_loop::FragmentSink;
use super::planes::{Interpolants, Plane};
use super::triangle::RasterPoint;
use super::{FragmentShader, Shading, MAX_VARYINGS};

/// Every value of a point is constant. Smooth shading still premultiplies by 1/w and divides
/// again per fragment, as softpipe does, which can move a value by an ulp.
fn point_interpolants(p: &RasterPoint, shading: Shading, count: usize) -> Interpolants {
    let z = Plane::constant(p.z);
    let w = Plane::constant(p.w);
    match shading {
        Shading::Flat => Interpolants::flat(z, w, p.varyings, count),
        Shading::Smooth => {
            let mut varyings = [Plane::default(); MAX_VARYINGS];
            for (plane, &v) in varyings.iter_mut().zip(p.varyings.iter()).take(count) {
                *plane = Plane::constant(v * p.w);
            }
            Interpolants { z, w, varyings, count, perspective: true }
        }
    }
}

/// The pixel range `[min, min + size)` along one axis. softpipe rounds x and y differently:
/// the start is truncated from `coord + 0.75 - size/2` for x and `coord + 0.25 - size/2` for
/// (raster, downward) y, computed in double precision.
fn extent(coord: f32, bias: f64, size: f32) -> (i32, i32) {
    let half = 0.5 * size;
    let min = (coord as f64 + bias - half as f64) as i32;
    (min, min.saturating_add(size as i32))
}

/// A square point of `size` pixels; sizes up to 1 cover the single pixel containing the point.
pub(crate) fn draw_square_point<S: FragmentShader>(
    p: &RasterPoint,
    size: f32,
    shading: Shading,
    count: usize,
    sink: &mut FragmentSink<S>,
) {
    let interp = point_interpolants(p, shading, count);
    if 0.5 * size <= 0.5 {
        sink.pixel(&interp, p.x as i32, p.y as i32);
        return;
    }
    let (x0, x1) = extent(p.x, 0.75, size);
    let (y0, y1) = extent(p.y, 0.25, size);
    let clip = sink.clip;
    let (x0, x1) = (x0.max(clip.min_x), x1.min(clip.max_x));
    if x0 >= x1 {
        return;
    }
    for row in y0.max(clip.min_y)..y1.min(clip.max_y) {
        sink.span(&interp, row, x0, x1);
    }
}
