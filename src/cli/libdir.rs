//! Where libglint.so is, and the directory that gives it the names programs look for.
//!
//! A program linked against the system's GL and freeglut records NEEDED libGL.so.1 and
//! libglut.so.3.12, the system libGLU.so.1 records libOpenGL.so.0, and an off-screen program
//! linked against Mesa's OSMesa records libOSMesa.so.8. glint answers to all of them with one
//! file: `glint-lib/`, next to libglint.so, holds symlinks to it under each name.
//! The dynamic linker recognises a file it has already loaded by device and inode, so however
//! many of these names a process asks for, it maps libglint.so once.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// The file cargo builds: target/<profile>/libglint.so.
pub const LIBRARY_FILE: &str = "libglint.so";

/// The directory of aliases, created next to the library.
pub const ALIAS_DIR: &str = "glint-lib";

/// Where an installed glint keeps its library, under the prefix (`glint install`).
pub const INSTALLED_DIR: &str = "lib/glint";

/// Every name a GL or GLUT program (or libGLU) may ask the dynamic linker for.
pub const ALIASES: [&str; 9] = [
    "libGL.so.1",
    "libGL.so",
    "libOpenGL.so.0",
    "libOpenGL.so",
    "libglut.so.3",
    "libglut.so.3.12",
    "libglut.so",
    "libOSMesa.so.8",
    "libOSMesa.so",
];

/// Finds libglint.so relative to the running `glint`: in a cargo build, the newer of the same
/// directory's copy and deps/ (`cargo test` rebuilds deps/libglint.so without copying it up);
/// then ../lib/glint (an installed layout: bin/glint, lib/glint/libglint.so).
pub fn find_library() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("cannot locate the glint executable: {e}"))?;
    let exe_dir = exe.parent().ok_or("the glint executable has no directory")?;
    let cargo_build = newest([exe_dir.join(LIBRARY_FILE), exe_dir.join("deps").join(LIBRARY_FILE)]);
    let candidates = [cargo_build, exe_dir.join("..").join(INSTALLED_DIR).join(LIBRARY_FILE)];
    candidates
        .iter()
        .find(|path| path.is_file())
        .cloned()
        .ok_or_else(|| {
            let looked: Vec<String> = candidates.iter().map(|p| p.display().to_string()).collect();
            format!("cannot find {LIBRARY_FILE} (looked at {}); build it with `cargo build`", looked.join(", "))
        })
}

/// The most recently modified of `paths` that exists (the first one when none does).
fn newest(paths: [PathBuf; 2]) -> PathBuf {
    let modified = |p: &Path| fs::metadata(p).and_then(|m| m.modified()).ok();
    let [a, b] = paths;
    match (modified(&a), modified(&b)) {
        (Some(ta), Some(tb)) if tb > ta => b,
        (None, Some(_)) => b,
        _ => a,
    }
}

/// Whether the alias directory `dir` is an installed glint's rather than a cargo build's.
pub fn is_installed(dir: &Path) -> bool {
    dir.ends_with(Path::new(INSTALLED_DIR).join(ALIAS_DIR))
}

/// The alias directory for the library `glint` finds, created if needed.
pub fn lib_dir() -> Result<PathBuf, String> {
    let library = find_library()?;
    ensure_alias_dir(&library).map_err(|e| format!("cannot create {ALIAS_DIR} next to {}: {e}", library.display()))
}

/// Makes `<library's dir>/glint-lib/` hold every alias as a symlink to `../libglint.so`, and
/// returns its path. Idempotent, and safe when several processes race: the directory is filled
/// under a temporary name and renamed into place in one step.
pub fn ensure_alias_dir(library: &Path) -> io::Result<PathBuf> {
    let parent = library.parent().ok_or_else(|| io::Error::other("library path has no directory"))?;
    let file_name = library.file_name().ok_or_else(|| io::Error::other("library path has no file name"))?;
    let target = Path::new("..").join(file_name);
    let dir = parent.join(ALIAS_DIR);
    if is_complete(&dir, &target) {
        return Ok(dir);
    }
    let staging = parent.join(unique_name(ALIAS_DIR));
    fs::create_dir(&staging)?;
    let filled = fill_aliases(&staging, &target);
    let placed = filled.and_then(|_| fs::rename(&staging, &dir));
    if placed.is_err() {
        let _ = fs::remove_dir_all(&staging);
    }
    match placed {
        Ok(()) => Ok(dir),
        // Someone else placed it first (rename onto a non-empty directory fails), or an older,
        // incomplete copy is there: complete it in place, tolerating links that appear meanwhile.
        Err(_) if dir.is_dir() => fill_aliases(&dir, &target).map(|_| dir),
        Err(e) => Err(e),
    }
}

/// Creates each missing alias in `dir` as a symlink to `target`.
fn fill_aliases(dir: &Path, target: &Path) -> io::Result<()> {
    for alias in ALIASES {
        let link = dir.join(alias);
        if fs::read_link(&link).ok().as_deref() == Some(target) {
            continue;
        }
        match std::os::unix::fs::symlink(target, &link) {
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => {
                // A stale link (or a racing process's identical one): point it at the library.
                let fresh = dir.join(unique_name(alias));
                std::os::unix::fs::symlink(target, &fresh)?;
                fs::rename(&fresh, &link)?;
            }
            other => other?,
        }
    }
    Ok(())
}

/// A hidden temporary name for `base` that no other process or thread uses.
fn unique_name(base: &str) -> String {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    format!(".{base}.{}.{n}.tmp", std::process::id())
}

fn is_complete(dir: &Path, target: &Path) -> bool {
    ALIASES.iter().all(|alias| fs::read_link(dir.join(alias)).ok().as_deref() == Some(target))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("glint-libdir-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        fs::write(dir.join(LIBRARY_FILE), b"not really a library").unwrap();
        dir
    }

    #[test]
    fn every_alias_reads_the_library() {
        let root = scratch("aliases");
        let dir = ensure_alias_dir(&root.join(LIBRARY_FILE)).unwrap();
        assert_eq!(dir, root.join(ALIAS_DIR));
        for alias in ALIASES {
            assert_eq!(fs::read(dir.join(alias)).unwrap(), b"not really a library", "{alias}");
        }
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn a_second_call_and_a_partial_directory_are_fine() {
        let root = scratch("again");
        let library = root.join(LIBRARY_FILE);
        let dir = ensure_alias_dir(&library).unwrap();
        fs::remove_file(dir.join("libOpenGL.so.0")).unwrap();
        fs::remove_file(dir.join("libGL.so")).unwrap();
        std::os::unix::fs::symlink("elsewhere.so", dir.join("libGL.so")).unwrap();
        assert_eq!(ensure_alias_dir(&library).unwrap(), dir);
        assert!(is_complete(&dir, &Path::new("..").join(LIBRARY_FILE)));
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn racing_threads_all_get_a_complete_directory() {
        let root = scratch("race");
        let library = root.join(LIBRARY_FILE);
        let threads: Vec<_> = (0..8)
            .map(|_| {
                let library = library.clone();
                std::thread::spawn(move || ensure_alias_dir(&library))
            })
            .collect();
        for t in threads {
            let dir = t.join().unwrap().unwrap();
            assert!(is_complete(&dir, &Path::new("..").join(LIBRARY_FILE)));
        }
        fs::remove_dir_all(&root).unwrap();
    }
}
