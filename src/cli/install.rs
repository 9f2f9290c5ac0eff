//! `glint install [--prefix DIR]` and `glint uninstall [--prefix DIR]`.
//!
//! Under PREFIX (default `~/.local`):
//!
//! ```text
//! bin/glint
//! include/glint/GL/*.h                      gl.h, glut.h, osmesa.h, freeglut*.h
//! lib/glint/libglint.so
//! lib/glint/glint-lib/libGL.so.1 ...        every name glint answers to (libdir::ALIASES)
//! lib/glint/pkgconfig/{gl,glut,osmesa}.pc   glint-only: gl, glut and osmesa meaning glint
//! lib/glint/install-manifest                what install wrote, for uninstall
//! lib/pkgconfig/glint.pc
//! ```
//!
//! The libraries live in a private directory, off the linker's search path, so that installing
//! glint never makes it the system's libGL: a program gets glint when it is built for it (the
//! pkg-config files, `glint cc`) or run through `glint run`. Programs find the private directory
//! through an rpath to its installed path.
//!
//! The manifest lists every file, link and directory install created. `glint uninstall` removes
//! those and nothing else (a directory only when it is empty then), and install refuses to
//! overwrite a file that an earlier glint install did not write.

use super::libdir::{self, ALIASES, ALIAS_DIR, INSTALLED_DIR, LIBRARY_FILE};
use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// glint.pc links what `glint cc` links by default: glint (GL and GLUT), the system's GLU, libm.
const GLINT_PC_LIBRARIES: [&str; 3] = ["-lGL", "-lGLU", "-lm"];

const MANIFEST_HEADER: &str = "# glint install manifest: what `glint install` wrote; `glint uninstall` removes it";

/// Entry point of `glint install ARGS...`.
pub fn main_install(args: &[String]) -> i32 {
    report("install", parse_prefix(args).and_then(|prefix| install(&Sources::of_this_glint()?, &Layout::new(prefix)?)))
}

/// Entry point of `glint uninstall ARGS...`.
pub fn main_uninstall(args: &[String]) -> i32 {
    report("uninstall", parse_prefix(args).and_then(|prefix| uninstall(&Layout::new(prefix)?)))
}

fn report(command: &str, outcome: Result<Vec<String>, String>) -> i32 {
    match outcome {
        Ok(lines) => {
            for line in lines {
                println!("{line}");
            }
            0
        }
        Err(error) => {
            eprintln!("glint {command}: {error}");
            2
        }
    }
}

/// `--prefix DIR` (or `--prefix=DIR`), else `~/.local`.
fn parse_prefix(args: &[String]) -> Result<PathBuf, String> {
    let mut prefix = None;
    let mut rest = args.iter();
    while let Some(arg) = rest.next() {
        match arg.split_once('=') {
            Some(("--prefix", value)) => prefix = Some(PathBuf::from(value)),
            _ if arg == "--prefix" => prefix = Some(PathBuf::from(rest.next().ok_or("--prefix needs a directory")?)),
            _ => return Err(format!("unexpected {arg:?}\n{}", super::help::usage("install"))),
        }
    }
    match prefix {
        Some(prefix) if prefix.as_os_str().is_empty() => Err("--prefix needs a directory".to_string()),
        Some(prefix) => Ok(prefix),
        None => std::env::var_os("HOME")
            .filter(|home| !home.is_empty())
            .map(|home| Path::new(&home).join(".local"))
            .ok_or_else(|| "HOME is not set: give --prefix DIR".to_string()),
    }
}

/// Where everything goes under one prefix.
#[derive(Clone, Debug)]
pub struct Layout {
    pub prefix: PathBuf,
}

impl Layout {
    /// The layout under `prefix`, made absolute (the pkg-config files and rpaths name it).
    pub fn new(prefix: PathBuf) -> Result<Layout, String> {
        let prefix = std::path::absolute(&prefix).map_err(|e| format!("{}: {e}", prefix.display()))?;
        let text = prefix.to_str().ok_or_else(|| format!("{}: the prefix must be UTF-8", prefix.display()))?;
        // pkg-config splits its flags at blanks, so such a prefix would give broken flags.
        if text.chars().any(|c| c.is_whitespace() || matches!(c, '"' | '\'' | '\\' | '$')) {
            return Err(format!("{text}: pkg-config files cannot name a prefix with blanks, quotes, \\ or $"));
        }
        Ok(Layout { prefix })
    }

    pub fn bin(&self) -> PathBuf {
        self.prefix.join("bin")
    }
    pub fn include(&self) -> PathBuf {
        self.prefix.join("include/glint")
    }
    pub fn private_lib(&self) -> PathBuf {
        self.prefix.join(INSTALLED_DIR)
    }
    pub fn alias_dir(&self) -> PathBuf {
        self.private_lib().join(ALIAS_DIR)
    }
    /// Where pkg-config looks for glint.pc (with PKG_CONFIG_PATH for a prefix of one's own).
    pub fn pkgconfig(&self) -> PathBuf {
        self.prefix.join("lib/pkgconfig")
    }
    /// gl.pc, glut.pc and osmesa.pc, which only a PKG_CONFIG_PATH naming them lets stand in for
    /// the system's.
    pub fn private_pkgconfig(&self) -> PathBuf {
        self.private_lib().join("pkgconfig")
    }
    fn manifest(&self) -> PathBuf {
        self.private_lib().join("install-manifest")
    }
}

/// What is installed: this glint's executable, library and headers.
pub struct Sources {
    pub exe: PathBuf,
    pub library: PathBuf,
    /// The directory holding GL/*.h.
    pub include: PathBuf,
}

impl Sources {
    fn of_this_glint() -> Result<Sources, String> {
        let exe = std::env::current_exe().map_err(|e| format!("cannot locate the glint executable: {e}"))?;
        Ok(Sources { exe, library: libdir::find_library()?, include: super::cc::include_dir() })
    }
}

/// One thing install writes.
#[derive(Clone, Debug, PartialEq)]
enum Item {
    Dir(PathBuf),
    /// A copy of a file, executable or not.
    Copy { from: PathBuf, to: PathBuf, executable: bool },
    Text { text: String, to: PathBuf },
    Link { target: PathBuf, to: PathBuf },
}

impl Item {
    fn path(&self) -> &Path {
        match self {
            Item::Dir(path) => path,
            Item::Copy { to, .. } | Item::Text { to, .. } | Item::Link { to, .. } => to,
        }
    }
}

/// Everything an install into `layout` writes, each directory before what it holds.
fn plan(sources: &Sources, layout: &Layout) -> Result<Vec<Item>, String> {
    let mut items = Vec::new();
    let dirs = |dir: PathBuf, items: &mut Vec<Item>| {
        // Every directory from the prefix down, so that uninstall can take away the ones
        // install created.
        let mut chain: Vec<PathBuf> = dir.ancestors().take_while(|d| d.starts_with(&layout.prefix)).map(Path::to_path_buf).collect();
        chain.reverse();
        for dir in chain {
            if !items.contains(&Item::Dir(dir.clone())) {
                items.push(Item::Dir(dir));
            }
        }
    };
    dirs(layout.bin(), &mut items);
    items.push(Item::Copy { from: sources.exe.clone(), to: layout.bin().join("glint"), executable: true });
    dirs(layout.alias_dir(), &mut items);
    items.push(Item::Copy { from: sources.library.clone(), to: layout.private_lib().join(LIBRARY_FILE), executable: true });
    for alias in ALIASES {
        items.push(Item::Link { target: Path::new("..").join(LIBRARY_FILE), to: layout.alias_dir().join(alias) });
    }
    dirs(layout.include().join("GL"), &mut items);
    for header in headers(&sources.include)? {
        let to = layout.include().join("GL").join(header.file_name().unwrap_or_default());
        items.push(Item::Copy { from: header, to, executable: false });
    }
    dirs(layout.pkgconfig(), &mut items);
    items.push(Item::Text { text: pkg_config_file(layout, "glint", "OpenGL 1.x, GLU (the system's) and GLUT on glint", &GLINT_PC_LIBRARIES.map(String::from)), to: layout.pkgconfig().join("glint.pc") });
    dirs(layout.private_pkgconfig(), &mut items);
    for (name, library, what) in [("gl", "GL", "OpenGL 1.x"), ("glut", "glut", "GLUT"), ("osmesa", "OSMesa", "the OSMesa API")] {
        let text = pkg_config_file(layout, name, &format!("{what} on glint"), &[format!("-l{library}")]);
        items.push(Item::Text { text, to: layout.private_pkgconfig().join(format!("{name}.pc")) });
    }
    Ok(items)
}

/// The headers glint ships: every .h in `include`/GL, in name order.
fn headers(include: &Path) -> Result<Vec<PathBuf>, String> {
    let dir = include.join("GL");
    let entries = fs::read_dir(&dir).map_err(|e| format!("cannot read glint's headers in {}: {e}", dir.display()))?;
    let mut headers: Vec<PathBuf> =
        entries.filter_map(|e| e.ok()).map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "h")).collect();
    headers.sort();
    if headers.is_empty() {
        return Err(format!("no headers in {}", dir.display()));
    }
    Ok(headers)
}

/// A .pc file: glint's include directory, and `libraries` linked from its private directory,
/// which the rpath names for run time.
fn pkg_config_file(layout: &Layout, name: &str, description: &str, libraries: &[String]) -> String {
    let relative = |path: PathBuf| path.strip_prefix(&layout.prefix).map(Path::to_path_buf).unwrap_or(path);
    format!(
        "# Written by `glint install`.\nprefix={}\nincludedir=${{prefix}}/{}\nlibdir=${{prefix}}/{}\n\n\
         Name: {name}\nDescription: {description}\nVersion: {}\n\
         Cflags: -I${{includedir}}\n\
         Libs: -L${{libdir}} -Wl,-rpath,${{libdir}} -Wl,--disable-new-dtags {}\n",
        layout.prefix.display(),
        relative(layout.include()).display(),
        relative(layout.alias_dir()).display(),
        env!("CARGO_PKG_VERSION"),
        libraries.join(" ")
    )
}

/// Installs; returns what to tell the user.
pub fn install(sources: &Sources, layout: &Layout) -> Result<Vec<String>, String> {
    let items = plan(sources, layout)?;
    let earlier = read_manifest(layout)?.unwrap_or_default();
    refuse_foreign_files(&items, &earlier)?;
    let mut written = Vec::new();
    let outcome = items.iter().try_for_each(|item| {
        let created = write(item)?;
        // A directory that was there already is not install's to remove.
        if created || !matches!(item, Item::Dir(_)) || earlier.contains(item.path()) {
            written.push(item.path().to_path_buf());
        }
        Ok::<(), String>(())
    });
    // What an earlier install wrote and this one does not (a header since removed) goes.
    let kept: BTreeSet<&Path> = written.iter().map(PathBuf::as_path).collect();
    let stale: Vec<PathBuf> = earlier.iter().filter(|p| !kept.contains(p.as_path())).cloned().collect();
    // The manifest is written even after a failure, so that uninstall can clean up half an install.
    write_manifest(layout, &written)?;
    outcome?;
    remove_all(&stale);
    Ok(install_notes(layout))
}

/// Refuses to overwrite anything an earlier glint install did not write.
fn refuse_foreign_files(items: &[Item], earlier: &BTreeSet<PathBuf>) -> Result<(), String> {
    let foreign: Vec<String> = items
        .iter()
        .filter(|item| !matches!(item, Item::Dir(_)))
        .map(Item::path)
        .filter(|path| path.symlink_metadata().is_ok() && !earlier.contains(*path))
        .map(|path| path.display().to_string())
        .collect();
    match foreign.as_slice() {
        [] => Ok(()),
        _ => Err(format!(
            "not overwriting what glint did not install: {} (remove it, or give another --prefix)",
            foreign.join(", ")
        )),
    }
}

/// Writes one item; returns whether it created something that was not there.
fn write(item: &Item) -> Result<bool, String> {
    let failed = |e: std::io::Error| format!("cannot write {}: {e}", item.path().display());
    match item {
        Item::Dir(dir) if dir.is_dir() => Ok(false),
        Item::Dir(dir) => fs::create_dir(dir).map(|()| true).map_err(failed),
        Item::Copy { from, to, executable } => {
            let bytes = fs::read(from).map_err(|e| format!("cannot read {}: {e}", from.display()))?;
            replace(to, |partial| fs::write(partial, &bytes).and_then(|()| set_mode(partial, *executable))).map_err(failed)?;
            Ok(true)
        }
        Item::Text { text, to } => {
            replace(to, |partial| fs::write(partial, text).and_then(|()| set_mode(partial, false))).map_err(failed)?;
            Ok(true)
        }
        Item::Link { target, to } => replace(to, |partial| std::os::unix::fs::symlink(target, partial)).map(|()| true).map_err(failed),
    }
}

/// Makes `to` anew through a sibling and a rename: a running glint or a program holding the
/// old library keeps its copy, and no reader sees half a file.
fn replace(to: &Path, make: impl FnOnce(&Path) -> std::io::Result<()>) -> std::io::Result<()> {
    let name = to.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let partial = to.with_file_name(format!(".{name}.glint-install.{}", std::process::id()));
    let _ = fs::remove_file(&partial);
    let made = make(&partial).and_then(|()| fs::rename(&partial, to));
    if made.is_err() {
        let _ = fs::remove_file(&partial);
    }
    made
}

fn set_mode(path: &Path, executable: bool) -> std::io::Result<()> {
    use std::os::unix::fs::PermissionsExt;
    fs::set_permissions(path, fs::Permissions::from_mode(if executable { 0o755 } else { 0o644 }))
}

/// The manifest of an earlier install, if there is one.
fn read_manifest(layout: &Layout) -> Result<Option<BTreeSet<PathBuf>>, String> {
    let path = layout.manifest();
    match fs::read_to_string(&path) {
        Ok(text) if text.starts_with(MANIFEST_HEADER) => {
            Ok(Some(text.lines().skip(1).filter(|l| !l.is_empty()).map(PathBuf::from).collect()))
        }
        Ok(_) => Err(format!("{} is not a glint install manifest", path.display())),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(format!("cannot read {}: {e}", path.display())),
    }
}

/// The manifest: a header, then every path install wrote, one a line, in the order written.
fn write_manifest(layout: &Layout, written: &[PathBuf]) -> Result<(), String> {
    let mut text = format!("{MANIFEST_HEADER}\n");
    for path in written {
        text += &format!("{}\n", path.display());
    }
    let path = layout.manifest();
    if !layout.private_lib().is_dir() {
        // Nothing was written: there is nothing to record either.
        return Ok(());
    }
    replace(&path, |partial| fs::write(partial, &text)).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Where to go from here: the PATH and PKG_CONFIG_PATH settings the prefix needs, if any.
fn install_notes(layout: &Layout) -> Vec<String> {
    let mut notes = vec![format!("installed glint {} into {}", env!("CARGO_PKG_VERSION"), layout.prefix.display())];
    let on = |variable: &str, dir: &Path| {
        std::env::var_os(variable).is_some_and(|value| std::env::split_paths(&value).any(|entry| entry == dir))
    };
    if !on("PATH", &layout.bin()) {
        notes.push(format!("{} is not on PATH: export PATH=\"{}:$PATH\"", layout.bin().display(), layout.bin().display()));
    }
    if !on("PKG_CONFIG_PATH", &layout.pkgconfig()) && !pkg_config_searches(&layout.pkgconfig()) {
        notes.push(format!(
            "for pkg-config: export PKG_CONFIG_PATH=\"{}${{PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}}\"",
            layout.pkgconfig().display()
        ));
    }
    notes.push(format!(
        "build with `gcc prog.c $(pkg-config --cflags --libs glint)`; with PKG_CONFIG_PATH={} the names gl, glut and osmesa mean glint too",
        layout.private_pkgconfig().display()
    ));
    notes
}

/// Whether pkg-config's own search path holds `dir` (`/usr/local/lib/pkgconfig` does, often).
fn pkg_config_searches(dir: &Path) -> bool {
    let output = std::process::Command::new("pkg-config").args(["--variable", "pc_path", "pkg-config"]).output();
    output.is_ok_and(|out| std::env::split_paths(String::from_utf8_lossy(&out.stdout).trim()).any(|entry| entry == dir))
}

/// Removes what the manifest lists; returns what to tell the user.
pub fn uninstall(layout: &Layout) -> Result<Vec<String>, String> {
    let Some(listed) = read_manifest(layout)? else {
        return Err(format!("no glint install in {} (no {})", layout.prefix.display(), layout.manifest().display()));
    };
    let mut listed: Vec<PathBuf> = listed.into_iter().collect();
    listed.push(layout.manifest());
    let left = remove_all(&listed);
    let mut lines = vec![format!("removed glint from {}", layout.prefix.display())];
    lines.extend(left.iter().map(|dir| format!("kept {}: it holds files glint did not install", dir.display())));
    Ok(lines)
}

/// Removes files and links, then the directories deepest first when empty; returns the
/// directories that were not empty.
fn remove_all(paths: &[PathBuf]) -> Vec<PathBuf> {
    let (dirs, files): (Vec<&PathBuf>, Vec<&PathBuf>) =
        paths.iter().partition(|p| p.symlink_metadata().is_ok_and(|m| m.file_type().is_dir()));
    for file in files {
        let _ = fs::remove_file(file);
    }
    let mut dirs = dirs;
    dirs.sort_by_key(|dir| std::cmp::Reverse(dir.components().count()));
    dirs.into_iter().filter(|dir| fs::remove_dir(dir).is_err()).cloned().collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("glint-install-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    /// Stand-ins for the executable, library and headers, in `root`/src.
    fn sources(root: &Path) -> Sources {
        let src = root.join("src");
        fs::create_dir_all(src.join("include/GL")).unwrap();
        fs::write(src.join("glint"), "exe").unwrap();
        fs::write(src.join(LIBRARY_FILE), "library").unwrap();
        for header in ["gl.h", "glut.h"] {
            fs::write(src.join("include/GL").join(header), header).unwrap();
        }
        fs::write(src.join("include/GL/README"), "not a header").unwrap();
        Sources { exe: src.join("glint"), library: src.join(LIBRARY_FILE), include: src.join("include") }
    }

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    /// Every path under `dir`, relative to it, sorted.
    fn tree(dir: &Path) -> Vec<String> {
        let mut found = Vec::new();
        let mut pending = vec![dir.to_path_buf()];
        while let Some(next) = pending.pop() {
            for entry in fs::read_dir(&next).unwrap().map(Result::unwrap) {
                let path = entry.path();
                found.push(path.strip_prefix(dir).unwrap().display().to_string());
                if entry.file_type().unwrap().is_dir() {
                    pending.push(path);
                }
            }
        }
        found.sort();
        found
    }

    #[test]
    fn prefixes() {
        assert_eq!(parse_prefix(&args(&["--prefix", "/opt/g"])).unwrap(), PathBuf::from("/opt/g"));
        assert_eq!(parse_prefix(&args(&["--prefix=/opt/h"])).unwrap(), PathBuf::from("/opt/h"));
        let home = std::env::var_os("HOME").map(PathBuf::from);
        assert_eq!(parse_prefix(&[]).ok(), home.map(|h| h.join(".local")), "the default is ~/.local");
        for bad in [&["--prefix"][..], &["--prefix="], &["/opt/g"], &["--force"]] {
            assert!(parse_prefix(&args(bad)).is_err(), "{bad:?}");
        }
        assert!(Layout::new("/opt/my glint".into()).unwrap_err().contains("blanks"));
        assert!(Layout::new("relative".into()).unwrap().prefix.is_absolute());
    }

    #[test]
    fn install_writes_the_layout_and_uninstall_takes_exactly_it_away() {
        let root = scratch("layout");
        let sources = sources(&root);
        let prefix = root.join("prefix");
        fs::create_dir_all(prefix.join("bin")).unwrap();
        fs::write(prefix.join("bin/mine"), "the user's").unwrap();
        let layout = Layout::new(prefix.clone()).unwrap();
        install(&sources, &layout).unwrap();
        let mut expected: Vec<String> = [
            "bin", "bin/glint", "bin/mine", "include", "include/glint", "include/glint/GL", "include/glint/GL/gl.h",
            "include/glint/GL/glut.h", "lib", "lib/glint", "lib/glint/glint-lib", "lib/glint/install-manifest",
            "lib/glint/libglint.so", "lib/glint/pkgconfig", "lib/glint/pkgconfig/gl.pc", "lib/glint/pkgconfig/glut.pc",
            "lib/glint/pkgconfig/osmesa.pc", "lib/pkgconfig", "lib/pkgconfig/glint.pc",
        ]
        .iter()
        .map(|s| s.to_string())
        .chain(ALIASES.iter().map(|alias| format!("lib/glint/glint-lib/{alias}")))
        .collect();
        expected.sort();
        assert_eq!(tree(&prefix), expected);
        assert_eq!(fs::read_to_string(prefix.join("lib/glint/glint-lib/libglut.so.3")).unwrap(), "library");
        let pc = fs::read_to_string(prefix.join("lib/glint/pkgconfig/glut.pc")).unwrap();
        assert!(pc.contains(&format!("prefix={}\n", prefix.display())), "{pc}");
        assert!(pc.contains("Libs: -L${libdir} -Wl,-rpath,${libdir} -Wl,--disable-new-dtags -lglut\n"), "{pc}");
        let manifest = fs::read_to_string(layout.manifest()).unwrap();
        assert!(!manifest.contains(&format!("{}\n", prefix.join("bin").display())), "bin was there before:\n{manifest}");

        // Again over itself (an upgrade) is fine; a header gone from the sources goes too.
        fs::remove_file(sources.include.join("GL/glut.h")).unwrap();
        install(&sources, &layout).unwrap();
        assert!(!prefix.join("include/glint/GL/glut.h").exists());

        uninstall(&layout).unwrap();
        assert_eq!(tree(&prefix), ["bin", "bin/mine"], "only what was there before is left");
        assert!(uninstall(&layout).unwrap_err().contains("no glint install"));
        fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn install_overwrites_nothing_it_did_not_write() {
        let root = scratch("foreign");
        let sources = sources(&root);
        let prefix = root.join("prefix");
        fs::create_dir_all(prefix.join("lib/pkgconfig")).unwrap();
        fs::write(prefix.join("lib/pkgconfig/glint.pc"), "someone else's").unwrap();
        let error = install(&sources, &Layout::new(prefix.clone()).unwrap()).unwrap_err();
        assert!(error.contains("not overwriting") && error.contains("lib/pkgconfig/glint.pc"), "{error}");
        assert_eq!(tree(&prefix), ["lib", "lib/pkgconfig", "lib/pkgconfig/glint.pc"], "nothing written");
        fs::remove_dir_all(&root).unwrap();
    }
}
