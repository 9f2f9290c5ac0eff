//! GLUT's font handles, exported as data symbols with freeglut's names.
//!
//! freeglut's headers on Linux declare `extern void *glutBitmap9By15;` and define
//! `GLUT_BITMAP_9_BY_15` as `((void *)&glutBitmap9By15)`: a font is the *address* of a data
//! symbol. A program compiled against those headers (or glint's, which do the same) therefore
//! links to these symbols, and they must be 8 bytes like freeglut's `void *`.
//!
//! A position-independent executable usually takes such a symbol by copy relocation: the
//! dynamic linker gives the executable its own copy, and the address the program passes is that
//! copy's, not the one inside libglint. [`font_from_handle`] therefore accepts both addresses,
//! finding the program's through the global symbol scope.
#![allow(non_upper_case_globals)]

use std::ffi::{c_void, CStr};
use std::sync::OnceLock;

/// The fonts of freeglut.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Font {
    StrokeRoman,
    StrokeMonoRoman,
    Bitmap9By15,
    Bitmap8By13,
    BitmapTimesRoman10,
    BitmapTimesRoman24,
    BitmapHelvetica10,
    BitmapHelvetica12,
    BitmapHelvetica18,
}

/// One exported font symbol: pointer-sized, holding its font's index (only its address matters).
#[repr(C)]
pub struct FontHandle {
    index: usize,
}

impl FontHandle {
    const fn new(font: Font) -> FontHandle {
        FontHandle { index: font as usize }
    }
}

#[no_mangle]
pub static glutStrokeRoman: FontHandle = FontHandle::new(Font::StrokeRoman);
#[no_mangle]
pub static glutStrokeMonoRoman: FontHandle = FontHandle::new(Font::StrokeMonoRoman);
#[no_mangle]
pub static glutBitmap9By15: FontHandle = FontHandle::new(Font::Bitmap9By15);
#[no_mangle]
pub static glutBitmap8By13: FontHandle = FontHandle::new(Font::Bitmap8By13);
#[no_mangle]
pub static glutBitmapTimesRoman10: FontHandle = FontHandle::new(Font::BitmapTimesRoman10);
#[no_mangle]
pub static glutBitmapTimesRoman24: FontHandle = FontHandle::new(Font::BitmapTimesRoman24);
#[no_mangle]
pub static glutBitmapHelvetica10: FontHandle = FontHandle::new(Font::BitmapHelvetica10);
#[no_mangle]
pub static glutBitmapHelvetica12: FontHandle = FontHandle::new(Font::BitmapHelvetica12);
#[no_mangle]
pub static glutBitmapHelvetica18: FontHandle = FontHandle::new(Font::BitmapHelvetica18);

/// Each font with its symbol inside libglint and the symbol's name.
fn font_symbols() -> [(Font, &'static FontHandle, &'static CStr); 9] {
    [
        (Font::StrokeRoman, &glutStrokeRoman, c"glutStrokeRoman"),
        (Font::StrokeMonoRoman, &glutStrokeMonoRoman, c"glutStrokeMonoRoman"),
        (Font::Bitmap9By15, &glutBitmap9By15, c"glutBitmap9By15"),
        (Font::Bitmap8By13, &glutBitmap8By13, c"glutBitmap8By13"),
        (Font::BitmapTimesRoman10, &glutBitmapTimesRoman10, c"glutBitmapTimesRoman10"),
        (Font::BitmapTimesRoman24, &glutBitmapTimesRoman24, c"glutBitmapTimesRoman24"),
        (Font::BitmapHelvetica10, &glutBitmapHelvetica10, c"glutBitmapHelvetica10"),
        (Font::BitmapHelvetica12, &glutBitmapHelvetica12, c"glutBitmapHelvetica12"),
        (Font::BitmapHelvetica18, &glutBitmapHelvetica18, c"glutBitmapHelvetica18"),
    ]
}

/// The addresses a program may pass for each font: libglint's own symbol, and the one the
/// global scope resolves the name to (the program's copy, if it took one).
fn font_addresses() -> &'static [(Font, usize, usize); 9] {
    static ADDRESSES: OnceLock<[(Font, usize, usize); 9]> = OnceLock::new();
    ADDRESSES.get_or_init(|| {
        font_symbols().map(|(font, own, name)| {
            // A null result just never matches a handle.
            let global = crate::dynlib::global_symbol(name) as usize;
            (font, own as *const FontHandle as usize, global)
        })
    })
}

/// The font a GLUT font handle (e.g. `GLUT_BITMAP_9_BY_15`) stands for, or None if it is not
/// one. Only compares addresses: the handle is never dereferenced.
pub fn font_from_handle(handle: *const c_void) -> Option<Font> {
    let address = handle as usize;
    if address == 0 {
        return None;
    }
    font_addresses()
        .iter()
        .find(|(_, own, global)| address == *own || address == *global)
        .map(|(font, _, _)| *font)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_font_symbol_is_found_by_its_own_address() {
        for (font, handle, _) in font_symbols() {
            let ptr = handle as *const FontHandle as *const c_void;
            assert_eq!(font_from_handle(ptr), Some(font));
        }
    }

    #[test]
    fn other_pointers_are_not_fonts() {
        assert_eq!(font_from_handle(std::ptr::null()), None);
        let not_a_font = 0u64;
        assert_eq!(font_from_handle(&not_a_font as *const u64 as *const c_void), None);
    }

    #[test]
    fn handles_are_pointer_sized_like_freeglut() {
        assert_eq!(std::mem::size_of::<FontHandle>(), std::mem::size_of::<*const c_void>());
    }
}
