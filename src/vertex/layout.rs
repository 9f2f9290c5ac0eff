//! Where each attribute the vertex stages interpolate sits in a vertex's varyings.
//!
//! The layout is chosen once per state change from what the state asks for (a
//! [`VaryingRequest`]): the colours, per-pixel lighting's inputs instead of them, texture
//! coordinates, the fog coordinate, a point size, the back colours of two-sided lighting. Each
//! attribute present gets its own floats, in this order:
//!
//! 1. the colours: the primary colour, then the secondary colour when there is one; or, for
//!    per-pixel lighting, the eye position, the eye normal and the vertex colour (at the fixed
//!    places of [`pixel_lighting`], which the per-pixel shader reads as constants);
//! 2. the texture coordinates of each unit that has them, four floats a unit, in unit order;
//! 3. the fog coordinate;
//! 4. the point size;
//! 5. the back colours (primary, then secondary), last: the rasterizer gets every varying but
//!    these (`rasterized` of the `carried`), and a back-facing polygon has them copied over
//!    the front ones, so that nothing else moves when facing is known.
//!
//! Every legal GL 1.5 state fits in [`MAX_VARYINGS`]: the largest layout is checked against
//! it below, at compile time, and the tests build every request there is.

use crate::raster::MAX_VARYINGS;

/// The texture units whose coordinates a layout can hold (GL_MAX_TEXTURE_UNITS, as softpipe).
pub const MAX_TEXTURE_SETS: usize = 8;

/// The primary colour's place, when the colours are colours (not per-pixel lighting's inputs).
pub const PRIMARY: usize = 0;

/// Floats of a colour (RGBA) and of a set of texture coordinates (STRQ).
const COLOR: usize = 4;
const TEXCOORD: usize = 4;

/// The fixed places of per-pixel lighting's inputs, first in the layout.
pub mod pixel_lighting {
    /// The eye-space position (x, y, z).
    pub const EYE_POSITION: usize = 0;
    /// The eye-space normal (x, y, z), renormalised per fragment.
    pub const EYE_NORMAL: usize = 3;
    /// The vertex colour (for GL_COLOR_MATERIAL).
    pub const VERTEX_COLOR: usize = 6;
    /// The floats they take.
    pub const END: usize = VERTEX_COLOR + 4;
}

/// Which colour varyings the vertex stages produce.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorVaryings {
    /// A primary colour (the current colour, or lit per vertex); a secondary colour with a
    /// separate specular colour; each of them again for the back face under two-sided
    /// lighting.
    Colors { secondary: bool, two_sided: bool },
    /// Per-pixel lighting's inputs (see [`pixel_lighting`]): the shader lights both faces.
    PixelLighting,
}

/// What a state asks the vertex stages to hand the rasterizer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VaryingRequest {
    pub colors: ColorVaryings,
    /// Bit `u`: texture unit `u` reads coordinates.
    pub texture_sets: u8,
    pub fog: bool,
    /// A size per vertex (point parameters), which points read.
    pub point_size: bool,
}

impl VaryingRequest {
    /// A primary colour and nothing else (lighting off or lit per vertex, one-sided).
    pub const COLOR: VaryingRequest = VaryingRequest { colors: ColorVaryings::Colors { secondary: false, two_sided: false }, texture_sets: 0, fog: false, point_size: false };
}

/// The back colours of two-sided lighting, after everything the rasterizer reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BackColors {
    pub primary: usize,
    pub secondary: Option<usize>,
}

/// Where each attribute of a [`VaryingRequest`] sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VaryingLayout {
    pub colors: ColorVaryings,
    /// The primary colour, when the colours are colours (not per-pixel lighting's inputs).
    pub primary: Option<usize>,
    pub secondary: Option<usize>,
    /// Bit `u`: unit `u`'s texture coordinates are carried.
    pub texture_sets: u8,
    /// Each unit's texture coordinates (s, t, r, q), when it has them.
    pub texcoords: [Option<usize>; MAX_TEXTURE_SETS],
    pub fog: Option<usize>,
    pub point_size: Option<usize>,
    pub back: Option<BackColors>,
    /// Floats carried through clipping: all of the above.
    pub carried: usize,
    /// Floats the rasterizer interpolates: all but the back colours.
    pub rasterized: usize,
}

impl VaryingLayout {
    pub const fn new(request: &VaryingRequest) -> VaryingLayout {
        let (primary, secondary, two_sided, mut next) = match request.colors {
            ColorVaryings::Colors { secondary: false, two_sided } => (Some(PRIMARY), None, two_sided, COLOR),
            ColorVaryings::Colors { secondary: true, two_sided } => (Some(PRIMARY), Some(COLOR), two_sided, 2 * COLOR),
            ColorVaryings::PixelLighting => (None, None, false, pixel_lighting::END),
        };
        let mut texcoords = [None; MAX_TEXTURE_SETS];
        let mut unit = 0;
        while unit < MAX_TEXTURE_SETS {
            if request.texture_sets & (1 << unit) != 0 {
                texcoords[unit] = Some(next);
                next += TEXCOORD;
            }
            unit += 1;
        }
        let fog = if request.fog { next += 1; Some(next - 1) } else { None };
        let point_size = if request.point_size { next += 1; Some(next - 1) } else { None };
        let rasterized = next;
        let back = if two_sided {
            next += COLOR;
            let secondary = if secondary.is_some() { next += COLOR; Some(next - COLOR) } else { None };
            Some(BackColors { primary: rasterized, secondary })
        } else {
            None
        };
        VaryingLayout { colors: request.colors, primary, secondary, texture_sets: request.texture_sets, texcoords, fog, point_size, back, carried: next, rasterized }
    }

    /// The floats of the colours (primary and secondary), from 0: what GL_FLAT takes from the
    /// provoking vertex, and what the back colours replace.
    pub fn color_floats(&self) -> usize {
        match self.colors {
            ColorVaryings::Colors { secondary, .. } => if secondary { 2 * COLOR } else { COLOR },
            ColorVaryings::PixelLighting => 0,
        }
    }

    /// Whether some varying is interpolated whatever the shade model (texture coordinates, the
    /// fog coordinate, a point size): then GL_FLAT copies the provoking vertex's colours onto
    /// the other vertices rather than making every varying constant.
    pub fn has_smooth_only(&self) -> bool {
        self.rasterized > self.color_floats() && self.colors != ColorVaryings::PixelLighting
    }

    pub fn two_sided(&self) -> bool {
        self.back.is_some()
    }

    pub fn per_pixel_lighting(&self) -> bool {
        self.colors == ColorVaryings::PixelLighting
    }

    /// Copies the back colours over the front ones (for a back-facing polygon).
    #[inline(always)]
    pub fn select_back_colors(&self, varyings: &mut [f32; MAX_VARYINGS]) {
        if let Some(back) = self.back {
            // The back colours lie after the front ones: two slices that do not overlap.
            let (front, rest) = varyings.split_at_mut(back.primary);
            copy_colors(front, rest, self.color_floats());
        }
    }

    /// Copies the colours of `provoking` onto `varyings` (GL_FLAT): its back colours when
    /// `back_colors`.
    #[inline(always)]
    pub fn copy_colors(&self, varyings: &mut [f32; MAX_VARYINGS], provoking: &[f32; MAX_VARYINGS], back_colors: bool) {
        let from = match self.back {
            Some(back) if back_colors => back.primary,
            _ => PRIMARY,
        };
        copy_colors(&mut varyings[PRIMARY..], &provoking[from..], self.color_floats());
    }
}

/// Copies the first `floats` of `from` (one colour or two) as one fixed-size move.
#[inline(always)]
fn copy_colors(to: &mut [f32], from: &[f32], floats: usize) {
    match floats {
        COLOR => to[..COLOR].copy_from_slice(&from[..COLOR]),
        _ if floats == 2 * COLOR => to[..2 * COLOR].copy_from_slice(&from[..2 * COLOR]),
        _ => {}
    }
}

/// The largest layout of all: two-sided lighting with a separate specular colour, every
/// texture unit, fog and a point size.
const LARGEST: VaryingLayout = VaryingLayout::new(&VaryingRequest {
    colors: ColorVaryings::Colors { secondary: true, two_sided: true },
    texture_sets: u8::MAX,
    fog: true,
    point_size: true,
});

const _: () = assert!(LARGEST.carried <= MAX_VARYINGS, "raster::MAX_VARYINGS is too small for the largest layout");

// Smooth points and lines carry their coverage's varyings after the rasterized ones (over the
// back colours, which they have taken by then).
const _: () = assert!(LARGEST.rasterized + crate::raster::Coverage::MOST_VARYINGS <= MAX_VARYINGS, "no room for a smooth primitive's coverage");

#[cfg(test)]
mod tests {
    use super::*;

    /// Every request there is: each colour kind, each set of texture units, fog and a point
    /// size on or off.
    fn every_request() -> impl Iterator<Item = VaryingRequest> {
        let colors = [
            ColorVaryings::Colors { secondary: false, two_sided: false },
            ColorVaryings::Colors { secondary: true, two_sided: false },
            ColorVaryings::Colors { secondary: false, two_sided: true },
            ColorVaryings::Colors { secondary: true, two_sided: true },
            ColorVaryings::PixelLighting,
        ];
        colors.into_iter().flat_map(|colors| {
            (0..=u8::MAX).flat_map(move |texture_sets| {
                [(false, false), (true, false), (false, true), (true, true)]
                    .map(|(fog, point_size)| VaryingRequest { colors, texture_sets, fog, point_size })
            })
        })
    }

    /// The float ranges of every attribute of `layout`, with a name for messages.
    fn ranges(layout: &VaryingLayout) -> Vec<(String, std::ops::Range<usize>)> {
        let mut out = Vec::new();
        let mut add = |name: String, at: Option<usize>, len: usize| {
            if let Some(at) = at {
                out.push((name, at..at + len));
            }
        };
        if layout.per_pixel_lighting() {
            add("eye position".into(), Some(pixel_lighting::EYE_POSITION), 3);
            add("eye normal".into(), Some(pixel_lighting::EYE_NORMAL), 3);
            add("vertex colour".into(), Some(pixel_lighting::VERTEX_COLOR), 4);
        }
        add("primary".into(), layout.primary, COLOR);
        add("secondary".into(), layout.secondary, COLOR);
        for (unit, at) in layout.texcoords.iter().enumerate() {
            add(format!("texcoord {unit}"), *at, TEXCOORD);
        }
        add("fog".into(), layout.fog, 1);
        add("point size".into(), layout.point_size, 1);
        if let Some(back) = layout.back {
            add("back primary".into(), Some(back.primary), COLOR);
            add("back secondary".into(), back.secondary, COLOR);
        }
        out
    }

    #[test]
    fn every_legal_state_fits_and_no_two_attributes_overlap() {
        let mut count = 0;
        for request in every_request() {
            let layout = VaryingLayout::new(&request);
            assert!(layout.carried <= MAX_VARYINGS, "{request:?} needs {} varyings", layout.carried);
            let ranges = ranges(&layout);
            // Each float belongs to exactly one attribute, and every float up to `carried` to one.
            let mut owner = vec![None; layout.carried];
            for (name, range) in &ranges {
                assert!(range.end <= layout.carried, "{name} of {request:?} lies past the carried floats");
                for f in range.clone() {
                    assert!(owner[f].is_none(), "{name} and {:?} share float {f} in {request:?}", owner[f]);
                    owner[f] = Some(name.clone());
                }
            }
            assert!(owner.iter().all(Option::is_some), "a float of {request:?} belongs to nothing: {owner:?}");
            // The rasterized floats are everything but the back colours, which come last.
            let back_floats = layout.back.map_or(0, |_| layout.color_floats());
            assert_eq!(layout.rasterized + back_floats, layout.carried, "{request:?}");
            for (name, range) in &ranges {
                assert_eq!(name.starts_with("back"), range.start >= layout.rasterized, "{name} of {request:?}");
            }
            // What was asked for is there, and nothing else.
            for unit in 0..MAX_TEXTURE_SETS {
                assert_eq!(layout.texcoords[unit].is_some(), request.texture_sets & (1 << unit) != 0, "{request:?}");
            }
            assert_eq!((layout.fog.is_some(), layout.point_size.is_some()), (request.fog, request.point_size), "{request:?}");
            count += 1;
        }
        assert_eq!(count, 5 * 256 * 4);
        assert_eq!(LARGEST.carried, 50);
    }

    #[test]
    fn colours_come_first_and_back_colours_replace_them() {
        let request = VaryingRequest { colors: ColorVaryings::Colors { secondary: true, two_sided: true }, texture_sets: 0b101, fog: true, point_size: false };
        let layout = VaryingLayout::new(&request);
        assert_eq!((layout.primary, layout.secondary, layout.texcoords[0], layout.texcoords[2], layout.fog), (Some(0), Some(4), Some(8), Some(12), Some(16)));
        assert_eq!(layout.back, Some(BackColors { primary: 17, secondary: Some(21) }));
        let mut v: [f32; MAX_VARYINGS] = std::array::from_fn(|i| i as f32);
        layout.select_back_colors(&mut v);
        let expected: Vec<f32> = (17..25).chain(8..25).map(|i| i as f32).collect();
        assert_eq!(&v[..25], &expected[..]);
        assert!(layout.has_smooth_only() && !VaryingLayout::new(&VaryingRequest::COLOR).has_smooth_only());
    }
}
