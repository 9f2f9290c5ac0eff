//! The normal stage: object normals to eye space by the inverse transpose of the modelview's
//! upper 3x3, then GL_NORMALIZE or GL_RESCALE_NORMAL. Without either, a non-unit normal stays
//! non-unit and lights too bright or too dark, exactly as GL specifies.

use glam::{Mat3, Mat4, Vec3};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NormalFixup {
    None,
    Normalize,
    /// Multiply by one factor taken from the modelview (exact for uniform scales only).
    Rescale(f32),
}

/// The normal transform chosen for the current modelview and enables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NormalTransform {
    inverse_transpose: Mat3,
    fixup: NormalFixup,
}

impl NormalTransform {
    pub fn new(modelview: &Mat4, normalize: bool, rescale: bool) -> Self {
        let inverse = modelview.inverse();
        // A singular modelview has no inverse; its "inverse" is all non-finite. GL leaves the
        // result undefined; Mesa falls back to the identity (normals pass through untransformed),
        // and so does glint (c_tests/extreme_normals: identical to softpipe).
        let inverse = if inverse.is_finite() { inverse } else { Mat4::IDENTITY };
        let inverse_transpose = Mat3::from_mat4(inverse).transpose();
        let fixup = if normalize {
            NormalFixup::Normalize
        } else if rescale {
            // GL 1.2: the factor is 1 / length of the third row of the inverse's upper 3x3
            // (the third column of its transpose), which undoes a uniform scale. Mesa computes
            // it as 1/sqrt of the squared length and uses 1 when that is below 1e-12.
            let z = inverse_transpose.z_axis;
            let len2 = z.x * z.x + z.y * z.y + z.z * z.z;
            NormalFixup::Rescale(if len2 >= 1e-12 && len2.is_finite() { 1.0 / len2.sqrt() } else { 1.0 })
        } else {
            NormalFixup::None
        };
        NormalTransform { inverse_transpose, fixup }
    }

    #[inline]
    pub fn apply(&self, n: Vec3) -> Vec3 {
        self.fix(self.inverse_transpose * n)
    }

    /// [`Self::apply`] for L normals (`n[axis][lane]`), each lane with the same operations in
    /// the same order (the matrix product as glam's: x, plus y, plus z), so the same bits.
    #[inline(always)]
    pub fn apply_lanes<const L: usize>(&self, n: &[[f32; L]; 3]) -> [[f32; L]; 3] {
        let m = &self.inverse_transpose;
        let (x, y, z) = (m.x_axis.to_array(), m.y_axis.to_array(), m.z_axis.to_array());
        // Plain loops: array maps are not inlined into an AVX2 caller.
        let mut e = [[0.0; L]; 3];
        for c in 0..3 {
            for k in 0..L {
                e[c][k] = x[c] * n[0][k] + y[c] * n[1][k] + z[c] * n[2][k];
            }
        }
        match self.fixup {
            NormalFixup::None => {}
            NormalFixup::Rescale(f) => {
                for axis in e.iter_mut() {
                    for v in axis.iter_mut() {
                        *v *= f;
                    }
                }
            }
            NormalFixup::Normalize => {
                let mut inv = [0.0; L];
                let mut ordinary = true;
                for k in 0..L {
                    let len2 = e[0][k] * e[0][k] + e[1][k] * e[1][k] + e[2][k] * e[2][k];
                    ordinary &= is_ordinary_length2(len2);
                    inv[k] = 1.0 / len2.sqrt();
                }
                if !ordinary {
                    return self.fix_each_lane(&e);
                }
                for axis in e.iter_mut() {
                    for k in 0..L {
                        axis[k] *= inv[k];
                    }
                }
            }
        }
        e
    }

    /// [`Self::fix`] lane by lane (a group with a zero, huge or tiny normal).
    #[cold]
    #[inline(never)]
    fn fix_each_lane<const L: usize>(&self, e: &[[f32; L]; 3]) -> [[f32; L]; 3] {
        let mut out = *e;
        for k in 0..L {
            let fixed = self.fix(Vec3::new(e[0][k], e[1][k], e[2][k])).to_array();
            (0..3).for_each(|axis| out[axis][k] = fixed[axis]);
        }
        out
    }

    /// GL_NORMALIZE or GL_RESCALE_NORMAL on an eye normal.
    #[inline]
    fn fix(&self, e: Vec3) -> Vec3 {
        match self.fixup {
            NormalFixup::None => e,
            NormalFixup::Normalize => {
                // As Mesa's vertex program: times 1/sqrt of the squared length, whenever the
                // squared length is an ordinary float (the same bits as softpipe).
                let len2 = e.x * e.x + e.y * e.y + e.z * e.z;
                if is_ordinary_length2(len2) { e * (1.0 / len2.sqrt()) } else { normalize_extreme(e) }
            }
            NormalFixup::Rescale(f) => e * f,
        }
    }
}

/// Whether a squared length is normalized by the vertex program's formula (see
/// [`normalize_extreme`] for the others).
#[inline(always)]
fn is_ordinary_length2(len2: f32) -> bool {
    len2 >= f32::MIN_POSITIVE && len2.is_finite()
}

/// Normalizes a vector whose squared length overflows or underflows f32 (components beyond
/// about 1e19 or below 1e-19, e.g. a 1e30 normal or a modelview scaled by 1e-30): dividing by
/// the largest component first brings it to a length between 1 and sqrt(3), so the result is
/// the unit vector exact arithmetic gives, where f32's x*x alone would give 0 or infinity
/// (softpipe draws such normals black or saturated). A zero vector stays zero and a non-finite
/// one is returned as it is: neither has a direction.
#[cold]
fn normalize_extreme(e: Vec3) -> Vec3 {
    let largest = e.abs().max_element();
    if !(largest > 0.0 && largest.is_finite()) {
        return e;
    }
    let s = e / largest;
    s * (1.0 / s.dot(s).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::array::from_fn;

    fn normalized(n: Vec3, modelview: Mat4) -> Vec3 {
        NormalTransform::new(&modelview, true, false).apply(n)
    }

    #[test]
    fn huge_and_tiny_normals_normalize_to_unit_length() {
        let expected = Vec3::new(0.6, 0.0, 0.8);
        for scale in [1e30f32, 1e-30, 1e-37, 3e38, 1e20, 1e-20] {
            let n = normalized(expected * scale, Mat4::IDENTITY);
            assert!((n - expected).length() < 1e-6, "scale {scale}: {n}");
        }
    }

    #[test]
    fn extreme_modelview_scales_normalize_to_unit_length() {
        // glScalef(1, 1, 1e-30): the inverse transpose multiplies z by 1e30.
        let n = normalized(Vec3::new(0.6, 0.0, 0.8), Mat4::from_scale(Vec3::new(1.0, 1.0, 1e-30)));
        assert!((n - Vec3::Z).length() < 1e-6, "{n}");
    }

    #[test]
    fn ordinary_normals_keep_the_vertex_program_formula() {
        let e = Vec3::new(0.3, -1.7, 2.2);
        let len2 = e.x * e.x + e.y * e.y + e.z * e.z;
        assert_eq!(normalized(e, Mat4::IDENTITY), e * (1.0 / len2.sqrt()));
    }

    #[test]
    fn zero_and_non_finite_normals_have_no_direction() {
        assert_eq!(normalized(Vec3::ZERO, Mat4::IDENTITY), Vec3::ZERO);
        assert!(normalized(Vec3::new(f32::INFINITY, 0.0, 0.0), Mat4::IDENTITY).x.is_infinite());
    }

    #[test]
    fn normals_in_lanes_equal_normals_one_by_one() {
        let modelview = Mat4::from_axis_angle(Vec3::new(0.3, 1.0, 0.2).normalize(), 0.7) * Mat4::from_scale(Vec3::new(1.5, 0.5, 2.0));
        let normals = [Vec3::new(0.3, -1.7, 2.2), Vec3::ZERO, Vec3::new(1e30, 0.0, 1.0), Vec3::new(1e-30, 2e-30, 0.0), Vec3::new(0.6, 0.0, 0.8), Vec3::new(f32::NAN, 1.0, 0.0), Vec3::new(-2.0, 0.5, 0.25), Vec3::new(0.0, 0.0, -1.0)];
        for (normalize, rescale) in [(false, false), (true, false), (false, true)] {
            let t = NormalTransform::new(&modelview, normalize, rescale);
            // With the extreme normals (every lane by itself) and without (all lanes at once).
            for group in [normals, [normals[0], normals[4], normals[6], normals[7], normals[0], normals[4], normals[6], normals[7]]] {
                let lanes: [[f32; 8]; 3] = from_fn(|axis| from_fn(|k| group[k].to_array()[axis]));
                let got = t.apply_lanes(&lanes);
                for (k, n) in group.iter().enumerate() {
                    let expected = t.apply(*n).to_array().map(f32::to_bits);
                    assert_eq!([0, 1, 2].map(|axis| got[axis][k].to_bits()), expected, "{n}, normalize {normalize}, rescale {rescale}");
                }
            }
        }
    }

    #[test]
    fn a_singular_modelview_leaves_normals_untransformed() {
        let n = Vec3::new(0.6, 0.0, 0.8);
        let t = NormalTransform::new(&Mat4::from_scale(Vec3::new(1.0, 1.0, 0.0)), false, false);
        assert_eq!(t.apply(n), n);
    }
}
