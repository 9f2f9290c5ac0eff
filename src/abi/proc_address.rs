//! The lookup table behind glXGetProcAddress, glutGetProcAddress and OSMesaGetProcAddress:
//! every gl* and glX* function of src/abi/gl.api by name (OUT_DIR/gl_procs.rs, sorted by
//! build.rs), so a loader finds exactly what glint exports, and NULL for any other name.

use super::gl::*;
use super::glx::*;
use std::ffi::{c_char, c_void, CStr};

/// A function's address. Function addresses never change and may be read from any thread.
struct Proc(*const c_void);

// SAFETY: an immutable address, never written through.
unsafe impl Sync for Proc {}

include!(concat!(env!("OUT_DIR"), "/gl_procs.rs"));

/// The address of the exported function `name`, or null when glint has none of that name.
pub fn lookup(name: &CStr) -> *const c_void {
    let name = name.to_bytes();
    match PROCS.binary_search_by(|(entry, _)| entry.as_bytes().cmp(name)) {
        Ok(i) => PROCS[i].1 .0,
        Err(_) => std::ptr::null(),
    }
}

/// [`lookup`] for a C string, as a function pointer the caller casts; None for NULL or an
/// unknown name.
///
/// # Safety
/// `name` is NULL or a NUL-terminated string.
pub unsafe fn address_of(name: *const c_char) -> Option<unsafe extern "C" fn()> {
    if name.is_null() {
        return None;
    }
    let address = lookup(CStr::from_ptr(name));
    // SAFETY: a non-null entry is the address of an exported `extern "C"` function; the caller
    // casts it to that function's type before calling it, as with any GetProcAddress.
    (!address.is_null()).then(|| std::mem::transmute::<*const c_void, unsafe extern "C" fn()>(address))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_every_kind_of_entry_point_and_nothing_else() {
        assert_eq!(lookup(c"glVertex3f"), glVertex3f as *const c_void);
        assert_eq!(lookup(c"glActiveTextureARB"), glActiveTextureARB as *const c_void);
        assert_eq!(lookup(c"glXGetProcAddressARB"), glXGetProcAddressARB as *const c_void);
        for unknown in [c"", c"glVertex3", c"glVertex3fx", c"glutInit", c"glNotAFunction", c"OSMesaCreateContext"] {
            assert!(lookup(unknown).is_null(), "{unknown:?}");
        }
        // SAFETY: NULL and a C string literal.
        unsafe {
            assert!(address_of(std::ptr::null()).is_none());
            assert!(address_of(c"glBegin".as_ptr()).is_some());
        }
    }

    #[test]
    fn the_table_is_sorted_and_has_no_name_twice() {
        assert!(PROCS.windows(2).all(|pair| pair[0].0 < pair[1].0));
    }
}
