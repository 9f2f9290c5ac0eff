//! The lookup table behind glXGetProcAddress, glutGetProcAddress and OSMesaGetProcAddress:
//! every gl* and glX* function of src/abi/gl.api by name (OUT_DIR/gl_procs.rs, sorted by
//! build.rs), so a loader finds exactly what glint exports, and NULL for any other name.

use super::gl::*;
use super::glx::*;
use std::ffi::{c_char, c_void, CStr};

/// A function's address as GetProcAddress gives it: the caller casts it to the function's own
/// type before calling it.
pub type ProcAddress = unsafe extern "C" fn();

/// A table entry's address. Function addresses never change and may be read from any thread.
pub struct Proc(pub *const c_void);

// SAFETY: an immutable address, never written through.
unsafe impl Sync for Proc {}

include!(concat!(env!("OUT_DIR"), "/gl_procs.rs"));

/// `name` in `table`, a table build.rs wrote sorted by name.
pub fn find(table: &[(&str, Proc)], name: &CStr) -> Option<ProcAddress> {
    let name = name.to_bytes();
    let i = table.binary_search_by(|(entry, _)| entry.as_bytes().cmp(name)).ok()?;
    // SAFETY: every entry of a generated table is the address of an exported `extern "C"`
    // function; turning it into a function pointer of another type is what every
    // GetProcAddress does, and the caller casts it back before calling.
    Some(unsafe { std::mem::transmute::<*const c_void, ProcAddress>(table[i].1 .0) })
}

/// The exported gl* or glX* function `name`, or None when glint has none of that name.
pub fn lookup(name: &CStr) -> Option<ProcAddress> {
    find(&PROCS, name)
}

/// [`lookup`] for a C string; None for NULL.
///
/// # Safety
/// `name` is NULL or a NUL-terminated string.
pub unsafe fn lookup_c(name: *const c_char) -> Option<ProcAddress> {
    if name.is_null() {
        return None;
    }
    lookup(CStr::from_ptr(name))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn address(name: &CStr) -> *const c_void {
        lookup(name).map_or(std::ptr::null(), |f| f as *const c_void)
    }

    #[test]
    fn finds_every_kind_of_entry_point_and_nothing_else() {
        assert_eq!(address(c"glVertex3f"), glVertex3f as *const c_void);
        assert_eq!(address(c"glActiveTextureARB"), glActiveTextureARB as *const c_void);
        assert_eq!(address(c"glXGetProcAddressARB"), glXGetProcAddressARB as *const c_void);
        for unknown in [c"", c"glVertex3", c"glVertex3fx", c"glutInit", c"glNotAFunction", c"OSMesaCreateContext"] {
            assert!(lookup(unknown).is_none(), "{unknown:?}");
        }
        // SAFETY: NULL and a C string literal.
        unsafe {
            assert!(lookup_c(std::ptr::null()).is_none());
            assert!(lookup_c(c"glBegin".as_ptr()).is_some());
        }
    }

    #[test]
    fn the_table_is_sorted_and_has_no_name_twice() {
        assert!(PROCS.windows(2).all(|pair| pair[0].0 < pair[1].0));
    }
}
