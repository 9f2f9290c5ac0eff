//! Line stipple the way softpipe's draw module does it: a stippled line is cut into the
//! shorter lines of its "on" runs, each drawn as an ordinary (thin or wide) line.
//!
//! The pattern is walked one step per pixel of the line's length along its major axis
//! (`max(|dx|, |dy|)`, not the Euclidean length: OSMesa has no multisample lines), starting at
//! the counter, which carries on from line to line of a strip and is reset where a primitive
//! begins. The pieces' end points and varyings are interpolated linearly in window space.

use super::RasterVertex;

/// glLineStipple's pattern (bit 0 first) and repeat factor (1..=256).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStipple {
    pub pattern: u16,
    pub factor: u16,
}

/// Where along the pattern the next line starts, in pixels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StippleCounter(f32);

impl StippleCounter {
    pub fn reset(&mut self) {
        self.0 = 0.0;
    }
}

impl LineStipple {
    /// Whether pattern step `step` (counted in pixels) is on.
    fn is_on(&self, step: i32) -> bool {
        let bit = (step / self.factor.max(1) as i32) & 0xF;
        self.pattern & (1 << bit) != 0
    }

    /// Calls `emit` with each "on" piece of the line `ends`, then advances `counter` by the
    /// line's length.
    pub fn split(&self, ends: &[RasterVertex; 2], counter: &mut StippleCounter, mut emit: impl FnMut(&[RasterVertex; 2])) {
        let (a, b) = (&ends[0], &ends[1]);
        let length = (a.x - b.x).abs().max((a.y - b.y).abs());
        let steps = if length.is_finite() { length.ceil() as i32 } else { 0 };
        let start_step = counter.0 as i32;
        let mut run_start: Option<i32> = None;
        for i in 0..steps {
            let on = self.is_on(start_step.saturating_add(i));
            match (on, run_start) {
                (true, None) => run_start = Some(i),
                (false, Some(s)) => {
                    emit(&piece(ends, s as f32 / length, i as f32 / length));
                    run_start = None;
                }
                _ => {}
            }
        }
        if let Some(s) = run_start {
            if (s as f32) < length {
                emit(&piece(ends, s as f32 / length, 1.0));
            }
        }
        counter.0 += length;
    }
}

/// The part of `ends` from `t0` to `t1`; an end that is not moved stays bit for bit the same.
fn piece(ends: &[RasterVertex; 2], t0: f32, t1: f32) -> [RasterVertex; 2] {
    let start = if t0 > 0.0 { lerp(&ends[0], &ends[1], t0) } else { ends[0] };
    let end = if t1 < 1.0 { lerp(&ends[0], &ends[1], t1) } else { ends[1] };
    [start, end]
}

fn lerp(a: &RasterVertex, b: &RasterVertex, t: f32) -> RasterVertex {
    let mix = |x: f32, y: f32| x + t * (y - x);
    let mut v = RasterVertex { x: mix(a.x, b.x), y: mix(a.y, b.y), z: mix(a.z, b.z), inv_w: mix(a.inv_w, b.inv_w), ..*a };
    for (o, (&x, &y)) in v.varyings.iter_mut().zip(a.varyings.iter().zip(b.varyings.iter())) {
        *o = mix(x, y);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(x: f32, y: f32) -> RasterVertex {
        RasterVertex { x, y, ..Default::default() }
    }

    fn pieces(stipple: LineStipple, ends: [RasterVertex; 2], counter: &mut StippleCounter) -> Vec<(f32, f32)> {
        let mut out = Vec::new();
        stipple.split(&ends, counter, |p| out.push((p[0].x, p[1].x)));
        out
    }

    #[test]
    fn pattern_bits_become_pieces_from_bit_zero() {
        // 0x0F0F: 4 on, 4 off, repeated.
        let s = LineStipple { pattern: 0x0F0F, factor: 1 };
        let got = pieces(s, [at(0.5, 0.5), at(16.5, 0.5)], &mut StippleCounter::default());
        assert_eq!(got, vec![(0.5, 4.5), (8.5, 12.5)]);
    }

    #[test]
    fn counter_carries_on_and_factor_repeats_bits() {
        let s = LineStipple { pattern: 0x0001, factor: 2 };
        let mut counter = StippleCounter::default();
        assert_eq!(pieces(s, [at(0.0, 0.0), at(3.0, 0.0)], &mut counter), vec![(0.0, 2.0)]);
        // 3 pixels in: bits 1..15 are off until step 32.
        assert!(pieces(s, [at(3.0, 0.0), at(20.0, 0.0)], &mut counter).is_empty());
        counter.reset();
        assert_eq!(pieces(s, [at(3.0, 0.0), at(20.0, 0.0)], &mut counter), vec![(3.0, 5.0)]);
    }
}
