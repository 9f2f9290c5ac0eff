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
        let e = self.inverse_transpose * n;
        match self.fixup {
            NormalFixup::None => e,
            NormalFixup::Normalize => {
                // As Mesa's vertex program: times 1/sqrt of the squared length, whenever the
                // squared length is an ordinary float (the same bits as softpipe).
                let len2 = e.x * e.x + e.y * e.y + e.z * e.z;
                if len2 >= f32::MIN_POSITIVE && len2.is_finite() { e * (1.0 / len2.sqrt()) } else { normalize_extreme(e) }
            }
            NormalFixup::Rescale(f) => e * f,
        }
    }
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
    fn a_singular_modelview_leaves_normals_untransformed() {
        let n = Vec3::new(0.6, 0.0, 0.8);
        let t = NormalTransform::new(&Mat4::from_scale(Vec3::new(1.0, 1.0, 0.0)), false, false);
        assert_eq!(t.apply(n), n);
    }
}
