//! The process's dynamic symbol lookup: every dlopen, dlsym and dladdr glint makes is here.
//!
//! Three kinds of lookup: a name in the global scope (what the program's own calls resolve
//! to); a name in one library opened by path (Mesa's libOSMesa for the reference backend); and
//! which loaded file an address lies in. Mesa's libOSMesa is always found by path and its
//! symbols are always looked up in its own handle, because glint answers to the name
//! libOSMesa.so.8 too: a lookup by that name, or in the global scope, could find glint's own
//! OSMesa and make a comparison with Mesa compare glint with itself.

use std::ffi::{c_void, CStr, CString};
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::MetadataExt;
use std::path::{Path, PathBuf};

/// The file name of Mesa's OSMesa library (Debian: libosmesa6), which glint's alias directory
/// also provides.
pub const OSMESA_FILE_NAME: &str = "libOSMesa.so.8";

/// A library opened with dlopen. Never closed: unloading Mesa (and the LLVM inside it) is not
/// safe while anything it started may still run.
pub struct Library {
    handle: *mut c_void,
    path: PathBuf,
}

// SAFETY: a dlopen handle may be used from any thread.
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

impl Library {
    /// Loads `path` with its symbols kept out of the global scope (RTLD_LOCAL).
    pub fn open_private(path: &Path) -> Result<Library, String> {
        Self::open_with(path, libc::RTLD_NOW | libc::RTLD_LOCAL)
            .map_err(|e| format!("cannot load {}: {e}", path.display()))
    }

    /// `path` if the process has already loaded it (preloaded, or a dependency), else `None`.
    pub fn already_loaded(path: &Path) -> Option<Library> {
        Self::open_with(path, libc::RTLD_NOW | libc::RTLD_NOLOAD).ok()
    }

    fn open_with(path: &Path, flags: libc::c_int) -> Result<Library, String> {
        let name = CString::new(path.as_os_str().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen with a valid C string.
        let handle = unsafe { libc::dlopen(name.as_ptr(), flags) };
        if handle.is_null() {
            return Err(last_error());
        }
        Ok(Library { handle, path: path.to_path_buf() })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The address of `name` in this library and what it loaded (null when missing).
    pub fn symbol(&self, name: &CStr) -> *mut c_void {
        // SAFETY: dlsym with a handle from dlopen and a valid C string.
        unsafe { libc::dlsym(self.handle, name.as_ptr()) }
    }

    /// `name` as a function pointer of type `F`, or an error naming what is missing.
    ///
    /// # Safety
    /// `F` must be the C function pointer type of `name`.
    pub unsafe fn function<F: Copy>(&self, name: &CStr) -> Result<F, String> {
        let address = self.symbol(name);
        if address.is_null() {
            return Err(format!("{} has no {}", self.path.display(), name.to_string_lossy()));
        }
        assert_eq!(std::mem::size_of::<F>(), std::mem::size_of::<*mut c_void>());
        // SAFETY: the caller's contract.
        Ok(unsafe { std::mem::transmute_copy::<*mut c_void, F>(&address) })
    }
}

/// The address `name` resolves to in the global scope (null when nothing defines it), as the
/// program's own references to it do.
pub fn global_symbol(name: &CStr) -> *mut c_void {
    // SAFETY: dlsym on RTLD_DEFAULT with a valid C string.
    unsafe { libc::dlsym(libc::RTLD_DEFAULT, name.as_ptr()) }
}

/// The loaded file `address` lies in, and that file's load address.
pub fn object_of(address: *const c_void) -> Option<(PathBuf, usize)> {
    // SAFETY: dladdr only reads the loader's tables.
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    if unsafe { libc::dladdr(address, &mut info) } == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: a valid C string owned by the loader.
    let name = unsafe { CStr::from_ptr(info.dli_fname) };
    Some((PathBuf::from(std::ffi::OsStr::from_bytes(name.to_bytes())), info.dli_fbase as usize))
}

/// Whether this copy of glint's code runs inside the main executable (the `glint` command, a
/// test binary) rather than in libglint loaded by a program.
pub fn glint_is_in_main_executable() -> bool {
    // SAFETY: AT_PHDR is the address of the main executable's program headers.
    let main_headers = unsafe { libc::getauxval(libc::AT_PHDR) } as *const c_void;
    match (object_of(glint_is_in_main_executable as *const c_void), object_of(main_headers)) {
        (Some((_, ours)), Some((_, main))) => ours == main,
        _ => false,
    }
}

/// The file glint's own code was loaded from (libglint.so, or the executable it is built into).
fn glint_file() -> Option<PathBuf> {
    if glint_is_in_main_executable() {
        return std::env::current_exe().ok();
    }
    object_of(glint_file as *const c_void).map(|(path, _)| path)
}

/// Mesa's own libOSMesa, by path: the first libOSMesa.so.8 in the system's library directories
/// (the one libc came from first) that is not glint's file under another name.
/// `GLINT_MESA_OSMESA` names it explicitly where it lives elsewhere.
pub fn mesa_osmesa_path() -> Result<PathBuf, String> {
    let explicit = std::env::var_os("GLINT_MESA_OSMESA").filter(|p| !p.is_empty()).map(PathBuf::from);
    choose_mesa_osmesa(explicit, &system_library_directories())
}

fn choose_mesa_osmesa(explicit: Option<PathBuf>, directories: &[PathBuf]) -> Result<PathBuf, String> {
    if let Some(path) = explicit {
        return if is_glint(&path) {
            Err(format!("GLINT_MESA_OSMESA={} is glint itself, not Mesa's libOSMesa", path.display()))
        } else {
            Ok(path)
        };
    }
    directories
        .iter()
        .map(|dir| dir.join(OSMESA_FILE_NAME))
        .find(|path| path.is_file() && !is_glint(path))
        .ok_or_else(|| {
            let looked: Vec<String> = directories.iter().map(|d| d.display().to_string()).collect();
            format!("Mesa's {OSMESA_FILE_NAME} is not installed (looked in {}; Debian: libosmesa6)", looked.join(", "))
        })
}

/// Where the system keeps its libraries: libc's directory first, then the usual ones.
fn system_library_directories() -> Vec<PathBuf> {
    let libc_dir = object_of(libc::malloc as *const c_void).and_then(|(path, _)| path.parent().map(Path::to_path_buf));
    let usual = ["/usr/lib/x86_64-linux-gnu", "/lib/x86_64-linux-gnu", "/usr/lib/aarch64-linux-gnu", "/usr/lib64", "/lib64", "/usr/lib", "/lib"];
    let mut directories: Vec<PathBuf> = Vec::new();
    for dir in libc_dir.into_iter().chain(usual.iter().map(PathBuf::from)) {
        let canonical = dir.canonicalize().unwrap_or(dir);
        if !directories.contains(&canonical) {
            directories.push(canonical);
        }
    }
    directories
}

/// Whether `path` is the very file glint's code came from (by device and inode, so symlinks
/// such as glint-lib/libOSMesa.so.8 count).
fn is_glint(path: &Path) -> bool {
    let identity = |p: &Path| std::fs::metadata(p).ok().map(|m| (m.dev(), m.ino()));
    match (identity(path), glint_file().as_deref().and_then(identity)) {
        (Some(candidate), Some(ours)) => candidate == ours,
        _ => false,
    }
}

/// dlerror's message for the last failed call.
pub fn last_error() -> String {
    // SAFETY: dlerror returns null or a valid C string owned by libc.
    let message = unsafe { libc::dlerror() };
    if message.is_null() {
        "unknown error".to_string()
    } else {
        unsafe { CStr::from_ptr(message) }.to_string_lossy().into_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_test_binary_is_a_main_executable() {
        assert!(glint_is_in_main_executable());
    }

    #[test]
    fn mesa_osmesa_is_found_by_path_and_is_mesa() {
        let path = mesa_osmesa_path().unwrap();
        assert!(path.is_absolute(), "{}", path.display());
        let library = Library::open_private(&path).unwrap();
        assert!(!library.symbol(c"OSMesaCreateContextExt").is_null());
        assert!(library.symbol(c"glutInit").is_null(), "{} is not Mesa's", path.display());
    }

    #[test]
    fn glint_under_the_osmesa_name_is_never_taken_for_mesa() {
        let dir = std::env::temp_dir().join(format!("glint-dynlib-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let link = dir.join(OSMESA_FILE_NAME);
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink(glint_file().unwrap(), &link).unwrap();
        assert!(is_glint(&link));
        let explicit = choose_mesa_osmesa(Some(link.clone()), &[]);
        assert!(explicit.unwrap_err().contains("is glint itself"));
        // Found first in the search, it is skipped for Mesa's own.
        let mut directories = vec![dir.clone()];
        directories.extend(system_library_directories());
        let chosen = choose_mesa_osmesa(None, &directories).unwrap();
        assert_ne!(chosen, link);
        assert!(!is_glint(&chosen));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
