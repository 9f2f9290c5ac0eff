//! The coverage of antialiased (smooth) points and lines, multiplied into a fragment's alpha
//! after the fragment stage, as gallium's draw module has softpipe do it: the GL layer draws a
//! smooth point or line as a quad with a few varyings more, and the coverage is worked out
//! per fragment from their interpolated values.

/// Which coverage a primitive's fragments take, and where its varyings are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Coverage {
    /// A smooth point: varyings `at..at + 3` are (s, t, k), where s and t run from -1 to 1
    /// across the point's square and k is the square of the radius (in those units) inside
    /// which the point covers its pixels wholly. Fragments outside the unit circle are
    /// discarded.
    Point { at: usize },
}

impl Coverage {
    /// The most varyings a coverage reads.
    pub const MOST_VARYINGS: usize = 3;

    /// The varyings it reads beyond the primitive's own.
    pub const fn varyings(&self) -> usize {
        match self {
            Coverage::Point { .. } => 3,
        }
    }

    /// The varyings it reads, as a bit set (for the planes a set-up must make).
    pub fn read_mask(&self) -> u64 {
        let (at, n) = match *self {
            Coverage::Point { at } => (at, self.varyings()),
        };
        ((1u64 << n) - 1).checked_shl(at as u32).unwrap_or(0)
    }

    /// The coverage of a fragment with interpolated varyings `v`, or `None` when the fragment
    /// is discarded.
    #[inline]
    pub fn of(&self, v: &impl Fn(usize) -> f32) -> Option<f32> {
        match *self {
            Coverage::Point { at } => point_coverage(v(at), v(at + 1), v(at + 2)),
        }
    }
}

/// The draw module's smooth point: d = s² + t² (the squared distance from the centre, in units
/// of the radius) beyond 1 is discarded; inside k (the inner radius, squared) the coverage is
/// 1; between k and 1 it falls linearly in d to 0. Mesa 22.3's softpipe runs the NIR version
/// of this stage, which selects the two cases the wrong way round (coverage 1 from k to the
/// rim, more than 1 inside k); glint keeps GL's coverage, the area-like one of the TGSI version.
#[inline]
fn point_coverage(s: f32, t: f32, k: f32) -> Option<f32> {
    let d = s * s + t * t;
    if d > 1.0 {
        return None;
    }
    if d <= k {
        return Some(1.0);
    }
    Some((1.0 - d) * (1.0 / (1.0 - k)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(s: f32, t: f32, k: f32) -> Option<f32> {
        let v = [s, t, k];
        Coverage::Point { at: 0 }.of(&|i| v[i])
    }

    #[test]
    fn a_smooth_point_is_whole_inside_its_inner_radius_and_fades_to_its_rim() {
        // Radius 4: k = (1 - 1/4)^2.
        let k = 0.5625;
        assert_eq!(point(0.0, 0.0, k), Some(1.0));
        assert_eq!(point(0.75, 0.0, k), Some(1.0));
        let half = point(0.0, (0.5f32 + k / 2.0).sqrt(), k).unwrap();
        assert!((half - 0.5).abs() < 1e-5, "{half}");
        assert_eq!(point(1.0, 0.0, k), Some(0.0));
        assert_eq!(point(0.8, 0.8, k), None);
    }

    #[test]
    fn hostile_values_give_a_coverage_or_none_without_panicking() {
        for &k in &[f32::NAN, f32::INFINITY, 1.0, 0.0, -1.0] {
            for &s in &[f32::NAN, 0.0, 1.0, f32::INFINITY] {
                let _ = point(s, 0.0, k);
            }
        }
        // k = 1 (a radius of half a pixel): whole wherever it covers.
        assert_eq!(point(0.9, 0.0, 1.0), Some(1.0));
        assert_eq!(Coverage::Point { at: 63 }.read_mask(), 1 << 63);
    }
}
