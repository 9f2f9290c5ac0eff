//! Clearing a rectangle of one of the framebuffer's arrays.
//!
//! A clear is queued like a primitive and done band by band (see `deferred.rs`), so that it
//! needs no drawing to finish first, is shared by the drawing threads, and leaves each band's
//! rows in cache for the primitives drawn into them next.

use super::PixelRect;

/// What one clear writes into every pixel of its rectangle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clear {
    /// The colour channels whose mask is set.
    Color { value: [u8; 4], mask: [bool; 4] },
    Depth(u32),
    /// The stencil bits whose mask is set.
    Stencil { value: u8, mask: u8 },
}

/// Rows of the three arrays, `width` pixels each, the first of which is framebuffer row
/// `first_row`.
pub struct ClearTarget<'a> {
    pub color: &'a mut [[u8; 4]],
    pub depth: &'a mut [u32],
    pub stencil: &'a mut [u8],
    pub width: usize,
    pub first_row: usize,
}

impl Clear {
    /// Clears the part of `rect` (framebuffer rows and columns, inside the framebuffer)
    /// that lies in `target`'s rows.
    pub fn apply(self, target: ClearTarget, rect: PixelRect) {
        let rows = target.color.len() / target.width.max(1);
        let (y0, y1) = (rect.y0.max(0) as usize, rect.y1.max(0) as usize);
        let (y0, y1) = (y0.max(target.first_row) - target.first_row, y1.min(target.first_row + rows).saturating_sub(target.first_row));
        let (x0, x1) = (rect.x0.max(0) as usize, (rect.x1.max(0) as usize).min(target.width));
        if y0 >= y1 || x0 >= x1 {
            return;
        }
        let span = Span { width: target.width, rows: y0..y1, columns: x0..x1 };
        match self {
            Clear::Color { value, mask: [true, true, true, true] } => span.fill(target.color, value),
            Clear::Color { value, mask } => span.update(target.color, |px| {
                for c in 0..4 {
                    if mask[c] {
                        px[c] = value[c];
                    }
                }
            }),
            Clear::Depth(value) => span.fill(target.depth, value),
            Clear::Stencil { value, mask: 0xFF } => span.fill(target.stencil, value),
            Clear::Stencil { value, mask } => span.update(target.stencil, |s| *s = (*s & !mask) | (value & mask)),
        }
    }
}

/// A rectangle of rows and columns in an array of `width`-pixel rows.
struct Span {
    width: usize,
    rows: std::ops::Range<usize>,
    columns: std::ops::Range<usize>,
}

impl Span {
    /// Sets every element to `value`, all rows at once when they are whole.
    fn fill<T: Copy>(&self, buf: &mut [T], value: T) {
        if self.columns == (0..self.width) {
            if let Some(part) = buf.get_mut(self.rows.start * self.width..self.rows.end * self.width) {
                part.fill(value);
            }
            return;
        }
        self.update(buf, |element| *element = value);
    }

    fn update<T>(&self, buf: &mut [T], mut f: impl FnMut(&mut T)) {
        for y in self.rows.clone() {
            let row = y * self.width;
            if let Some(part) = buf.get_mut(row + self.columns.start..row + self.columns.end) {
                part.iter_mut().for_each(&mut f);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 5 x 7 framebuffer's arrays with distinct values.
    fn arrays() -> (Vec<[u8; 4]>, Vec<u32>, Vec<u8>) {
        ((0..35).map(|i| [i as u8, 1, 2, 3]).collect(), (0..35).collect(), (0..35).map(|i| i as u8).collect())
    }

    #[test]
    fn a_clear_split_into_bands_equals_one_over_the_whole_buffer() {
        let rect = PixelRect { x0: 1, y0: 2, x1: 4, y1: 6 };
        let clears = [
            Clear::Color { value: [9, 8, 7, 6], mask: [true; 4] },
            Clear::Color { value: [9, 8, 7, 6], mask: [false, true, false, true] },
            Clear::Depth(77),
            Clear::Stencil { value: 0b1010_1010, mask: 0xFF },
            Clear::Stencil { value: 0b1010_1010, mask: 0b0000_1111 },
        ];
        for clear in clears {
            for rect in [rect, PixelRect { x0: 0, y0: 1, x1: 5, y1: 7 }] {
                let (mut c1, mut d1, mut s1) = arrays();
                clear.apply(ClearTarget { color: &mut c1, depth: &mut d1, stencil: &mut s1, width: 5, first_row: 0 }, rect);
                let (mut c2, mut d2, mut s2) = arrays();
                // Bands of 3, 3 and 1 rows.
                for ((c, d), (s, first)) in c2.chunks_mut(15).zip(d2.chunks_mut(15)).zip(s2.chunks_mut(15).zip([0, 3, 6])) {
                    clear.apply(ClearTarget { color: c, depth: d, stencil: s, width: 5, first_row: first }, rect);
                }
                assert_eq!((&c1, &d1, &s1), (&c2, &d2, &s2), "{clear:?} {rect:?}");
                let touched = |y: usize, x: usize| (rect.y0 as usize..rect.y1 as usize).contains(&y) && (rect.x0 as usize..rect.x1 as usize).contains(&x);
                let (c0, d0, s0) = arrays();
                for i in 0..35 {
                    if !touched(i / 5, i % 5) {
                        assert!(c1[i] == c0[i] && d1[i] == d0[i] && s1[i] == s0[i], "{clear:?} wrote outside {rect:?} at {i}");
                    }
                }
            }
        }
        let (mut c, mut d, mut s) = arrays();
        Clear::Stencil { value: 0b1010_1010, mask: 0b0000_1111 }.apply(ClearTarget { color: &mut c, depth: &mut d, stencil: &mut s, width: 5, first_row: 0 }, rect);
        assert_eq!(s[2 * 5 + 1], (11 & 0b1111_0000) | 0b1010, "only the masked bits change");
        Clear::Color { value: [9, 8, 7, 6], mask: [false, true, false, true] }.apply(ClearTarget { color: &mut c, depth: &mut d, stencil: &mut s, width: 5, first_row: 0 }, rect);
        assert_eq!(c[2 * 5 + 1], [11, 8, 2, 6]);
    }
}
