//! User clip planes (glClipPlane): up to six planes in clip coordinates, each keeping the side
//! where `plane . clip >= 0`. They extend the view volume's outcodes with bits 6..12, and the
//! clipper cuts against them after the six view planes, as gallium's draw module does.

use glam::Vec4;

pub const MAX_USER_PLANES: usize = 6;

/// The first outcode bit of the user planes (after the six view planes).
pub const FIRST_USER_BIT: usize = 6;

/// The enabled user planes, already in clip coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct UserPlanes {
    planes: [Vec4; MAX_USER_PLANES],
    /// Bit i: plane i is enabled.
    enabled: u8,
}

impl UserPlanes {
    pub fn new(planes: [Vec4; MAX_USER_PLANES], enabled: u8) -> Self {
        UserPlanes { planes, enabled }
    }

    /// Whether any plane is enabled (else every outcode is 0).
    #[inline]
    pub fn any_enabled(&self) -> bool {
        self.enabled != 0
    }

    /// Outcode bits `FIRST_USER_BIT + i` for the enabled planes the point is outside of.
    #[inline]
    pub fn outcode(&self, clip: Vec4) -> u16 {
        if self.enabled == 0 {
            return 0;
        }
        let mut code = 0;
        for (i, p) in self.planes.iter().enumerate() {
            // NaN distances count as outside, as for the view planes.
            if self.enabled & (1 << i) != 0 && !(p.dot(clip) >= 0.0) {
                code |= 1 << (FIRST_USER_BIT + i);
            }
        }
        code
    }

    /// User plane `i`.
    pub fn plane(&self, i: usize) -> Vec4 {
        self.planes[i.min(MAX_USER_PLANES - 1)]
    }
}
