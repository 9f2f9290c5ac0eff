//! GLUT's bitmap and stroke fonts, built from glint's own 5 x 7 glyph design
//! ([`super::fonts_glyphs`]): each bitmap font is that design at its own scale, weight and
//! spacing; the stroke fonts join neighbouring pixels of the design with line segments.
//! Everything is drawn through the GL the program uses ([`super::gl_api::gl`]), so the OSMesa
//! reference draws exactly the same glyphs.

use super::fonts_glyphs::{DESCENDERS, GLYPHS};
use super::font_handles::Font;
use std::sync::OnceLock;

/// Rows of the glyph design; the last sits on the baseline.
const ROWS: usize = 7;
/// How many rows a descender glyph is drawn below the others.
const DESCENT_ROWS: usize = 2;

/// The design of `c`, or None outside printable ASCII.
fn design(c: u8) -> Option<&'static [u8; ROWS]> {
    GLYPHS.get(c.checked_sub(32)? as usize)
}

fn descends(c: u8) -> bool {
    DESCENDERS.contains(&c)
}

/// The leftmost and rightmost inked columns (0 = left) of a design, None for a blank one.
fn ink_columns(rows: &[u8; ROWS], cell_width: u32) -> Option<(u32, u32)> {
    let all = rows.iter().fold(0u32, |acc, &r| acc | r as u32);
    (all != 0).then(|| {
        let left = (0..cell_width).find(|&c| all & (1 << (cell_width - 1 - c)) != 0).unwrap_or(0);
        let right = (0..cell_width).rev().find(|&c| all & (1 << (cell_width - 1 - c)) != 0).unwrap_or(0);
        (left, right)
    })
}

/// How a bitmap font renders the design.
struct BitmapStyle {
    scale_x: u32,
    scale_y: u32,
    /// Each row ORed with itself shifted right by one pixel: a bolder, one pixel wider glyph.
    bold: bool,
    /// The advance of every character of a fixed-width font; None for a proportional one.
    fixed_advance: Option<u32>,
    /// Design pixels between proportional characters.
    spacing: u32,
    /// What glutBitmapHeight answers: the distance between lines.
    line_height: u32,
}

fn bitmap_style(font: Font) -> Option<BitmapStyle> {
    let style = |scale_x, scale_y, bold, fixed_advance, spacing, line_height| BitmapStyle { scale_x, scale_y, bold, fixed_advance, spacing, line_height };
    Some(match font {
        Font::Bitmap8By13 => style(1, 1, false, Some(8), 0, 13),
        Font::Bitmap9By15 => style(1, 1, true, Some(9), 0, 15),
        Font::BitmapTimesRoman10 => style(1, 1, false, None, 1, 10),
        Font::BitmapTimesRoman24 => style(3, 3, false, None, 1, 28),
        Font::BitmapHelvetica10 => style(1, 1, false, None, 2, 10),
        Font::BitmapHelvetica12 => style(1, 1, true, None, 1, 12),
        Font::BitmapHelvetica18 => style(2, 2, true, None, 1, 18),
        Font::StrokeRoman | Font::StrokeMonoRoman => return None,
    })
}

/// One character of a bitmap font, ready for glBitmap.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BitmapGlyph {
    pub width: i32,
    pub height: i32,
    pub x_origin: f32,
    pub y_origin: f32,
    pub advance: f32,
    /// Rows bottom first, each padded to whole bytes, most significant bit leftmost (unpack
    /// alignment 1).
    pub bits: Vec<u8>,
}

/// A bitmap font: its line height and a glyph for each of the 256 character codes (blank
/// outside printable ASCII).
pub struct BitmapFont {
    pub line_height: i32,
    pub glyphs: Vec<BitmapGlyph>,
}

impl BitmapFont {
    pub fn glyph(&self, c: i32) -> Option<&BitmapGlyph> {
        usize::try_from(c).ok().and_then(|i| self.glyphs.get(i))
    }
}

fn build_bitmap_glyph(style: &BitmapStyle, c: u8) -> BitmapGlyph {
    let Some(design) = design(c) else { return BitmapGlyph::default() };
    let cell_width = if style.bold { 6 } else { 5 };
    let rows: [u8; ROWS] = design.map(|r| if style.bold { (r << 1) | r } else { r });
    let (sx, sy) = (style.scale_x, style.scale_y);
    let (left, right) = match (style.fixed_advance, ink_columns(&rows, cell_width)) {
        (Some(_), _) => (0, cell_width - 1),
        (None, Some(ink)) => ink,
        (None, None) => {
            // A blank (the space): nothing to draw, the width of a narrow letter to advance.
            return BitmapGlyph { advance: ((3 + style.spacing) * sx) as f32, ..Default::default() };
        }
    };
    let width = (right - left + 1) * sx;
    let advance = style.fixed_advance.unwrap_or(width + style.spacing * sx);
    let x_origin = match style.fixed_advance {
        Some(cell) => -(((cell.saturating_sub(width)) / 2) as f32),
        None => 0.0,
    };
    let row_bytes = width.div_ceil(8) as usize;
    let height = ROWS as u32 * sy;
    let mut bits = vec![0u8; row_bytes * height as usize];
    for out_row in 0..height {
        let design_row = rows[ROWS - 1 - (out_row / sy) as usize];
        for out_col in 0..width {
            let design_col = left + out_col / sx;
            if design_row & (1 << (cell_width - 1 - design_col)) != 0 {
                bits[out_row as usize * row_bytes + out_col as usize / 8] |= 0x80 >> (out_col % 8);
            }
        }
    }
    let y_origin = if descends(c) { (DESCENT_ROWS as u32 * sy) as f32 } else { 0.0 };
    BitmapGlyph { width: width as i32, height: height as i32, x_origin, y_origin, advance: advance as f32, bits }
}

/// The bitmap font of a handle's font, built once; None for stroke fonts.
pub fn bitmap_font(font: Font) -> Option<&'static BitmapFont> {
    static FONTS: [OnceLock<Option<BitmapFont>>; 9] = [const { OnceLock::new() }; 9];
    FONTS[font as usize]
        .get_or_init(|| {
            let style = bitmap_style(font)?;
            let glyphs = (0..=255u8).map(|c| build_bitmap_glyph(&style, c)).collect();
            Some(BitmapFont { line_height: style.line_height as i32, glyphs })
        })
        .as_ref()
}

/// One character of a stroke font: line segments in font units, and the advance.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StrokeGlyph {
    pub segments: Vec<[[f32; 2]; 2]>,
    pub advance: f32,
}

pub struct StrokeFont {
    /// What glutStrokeHeight answers (freeglut's value for both Roman fonts).
    pub height: f32,
    pub glyphs: Vec<StrokeGlyph>,
}

impl StrokeFont {
    pub fn glyph(&self, c: i32) -> Option<&StrokeGlyph> {
        usize::try_from(c).ok().and_then(|i| self.glyphs.get(i))
    }
}

/// Font units between neighbouring design pixels: the seven rows span 100 units, as the capitals
/// of GLUT's Roman fonts do.
const STROKE_UNIT: f32 = 100.0 / 6.0;
/// freeglut's glutStrokeHeight for the Roman fonts, and the advance of GLUT_STROKE_MONO_ROMAN.
const STROKE_HEIGHT: f32 = 119.05;
const MONO_ADVANCE: f32 = 104.76;

/// The segments that join the inked pixels of a design: to the right and downward neighbours,
/// diagonally where no orthogonal path joins the two already; a lone pixel becomes a short dash.
fn design_segments(rows: &[u8; ROWS]) -> Vec<[(i32, i32); 2]> {
    let on = |r: i32, c: i32| (0..ROWS as i32).contains(&r) && (0..5).contains(&c) && rows[r as usize] & (1 << (4 - c)) != 0;
    let mut segments = Vec::new();
    for r in 0..ROWS as i32 {
        for c in 0..5 {
            if !on(r, c) {
                continue;
            }
            let mut joined = false;
            let mut join = |to: (i32, i32), segments: &mut Vec<_>| {
                segments.push([(r, c), to]);
                joined = true;
            };
            if on(r, c + 1) {
                join((r, c + 1), &mut segments);
            }
            if on(r + 1, c) {
                join((r + 1, c), &mut segments);
            }
            if on(r + 1, c + 1) && !on(r, c + 1) && !on(r + 1, c) {
                join((r + 1, c + 1), &mut segments);
            }
            if on(r + 1, c - 1) && !on(r, c - 1) && !on(r + 1, c) {
                join((r + 1, c - 1), &mut segments);
            }
            let has_neighbour = (-1..=1).any(|dr| (-1..=1).any(|dc| (dr, dc) != (0, 0) && on(r + dr, c + dc)));
            if !joined && !has_neighbour {
                segments.push([(r, c), (r, c)]);
            }
        }
    }
    segments
}

fn build_stroke_glyph(mono: bool, c: u8) -> StrokeGlyph {
    let Some(design) = design(c) else { return StrokeGlyph::default() };
    let ink = ink_columns(design, 5);
    let (left, right) = ink.unwrap_or((0, 2));
    let ink_width = (right - left) as f32 * STROKE_UNIT;
    let (x_offset, advance) = if mono {
        ((MONO_ADVANCE - ink_width) / 2.0 - left as f32 * STROKE_UNIT, MONO_ADVANCE)
    } else {
        (STROKE_UNIT * 0.8 - left as f32 * STROKE_UNIT, ink_width + 1.6 * STROKE_UNIT)
    };
    let drop = if descends(c) { DESCENT_ROWS as f32 } else { 0.0 };
    let point = |(r, col): (i32, i32)| [x_offset + col as f32 * STROKE_UNIT, ((ROWS as f32 - 1.0) - r as f32 - drop) * STROKE_UNIT];
    let segments = design_segments(design)
        .into_iter()
        .map(|[a, b]| {
            let (pa, mut pb) = (point(a), point(b));
            if a == b {
                pb[1] += STROKE_UNIT * 0.5;
            }
            [pa, pb]
        })
        .collect();
    StrokeGlyph { segments, advance }
}

/// The stroke font of a handle's font, built once; None for bitmap fonts.
pub fn stroke_font(font: Font) -> Option<&'static StrokeFont> {
    static FONTS: [OnceLock<Option<StrokeFont>>; 2] = [const { OnceLock::new() }; 2];
    let (slot, mono) = match font {
        Font::StrokeRoman => (0, false),
        Font::StrokeMonoRoman => (1, true),
        _ => return None,
    };
    FONTS[slot]
        .get_or_init(|| Some(StrokeFont { height: STROKE_HEIGHT, glyphs: (0..=255u8).map(|c| build_stroke_glyph(mono, c)).collect() }))
        .as_ref()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_width_fonts_advance_by_their_cell() {
        let font = bitmap_font(Font::Bitmap8By13).expect("a bitmap font");
        assert!((32..127).all(|c| font.glyphs[c].advance == 8.0));
        assert_eq!(bitmap_font(Font::Bitmap9By15).map(|f| f.glyphs[b'W' as usize].advance), Some(9.0));
    }

    #[test]
    fn glyph_bits_follow_the_design() {
        let font = bitmap_font(Font::BitmapHelvetica10).expect("a bitmap font");
        let l = &font.glyphs[b'L' as usize];
        // 'L' is inked in all five columns: its bottom row is full, the others hold the stem.
        assert_eq!((l.width, l.height), (5, 7));
        assert_eq!(l.bits[0], 0xF8);
        assert!(l.bits[1..].iter().all(|&b| b == 0x80));
    }

    #[test]
    fn descenders_hang_below_the_baseline() {
        let font = bitmap_font(Font::BitmapTimesRoman24).expect("a bitmap font");
        assert_eq!(font.glyphs[b'g' as usize].y_origin, 6.0);
        assert_eq!(font.glyphs[b'a' as usize].y_origin, 0.0);
    }

    #[test]
    fn stroke_fonts_have_segments_and_widths() {
        let mono = stroke_font(Font::StrokeMonoRoman).expect("a stroke font");
        assert!((32..127).all(|c| mono.glyphs[c].advance == MONO_ADVANCE));
        let roman = stroke_font(Font::StrokeRoman).expect("a stroke font");
        assert!(roman.glyphs[b'i' as usize].advance < roman.glyphs[b'W' as usize].advance);
        assert!((33..127).all(|c| !roman.glyphs[c].segments.is_empty()));
        assert!(roman.glyphs[b' ' as usize].segments.is_empty());
        assert!(bitmap_font(Font::StrokeRoman).is_none() && stroke_font(Font::Bitmap8By13).is_none());
    }
}
