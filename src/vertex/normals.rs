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
        // A singular modelview has no inverse; its "inverse" is all non-finite. Fall back to the
        // matrix itself so that normals stay finite (GL leaves the result undefined).
        let inverse = if inverse.is_finite() { inverse } else { *modelview };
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
                // As Mesa's vertex program: times 1/sqrt of the squared length. A zero normal
                // stays zero rather than becoming NaN.
                let len2 = e.x * e.x + e.y * e.y + e.z * e.z;
                if len2 > 0.0 && len2.is_finite() { e * (1.0 / len2.sqrt()) } else { e }
            }
            NormalFixup::Rescale(f) => e * f,
        }
    }
}
