//! Build script: names the library like the system's libGL, turns the API descriptions
//! (src/glut/glut.api) into the exported functions, and writes the C headers from them.
//! The format of a description is explained at the top of src/glut/glut.api; build/ holds the
//! reader (api.rs), the Rust writer (rust_gen.rs) and the header writer (headers.rs).

#[path = "build/api.rs"]
mod api;
#[path = "build/headers.rs"]
mod headers;
#[path = "build/rust_gen.rs"]
mod rust_gen;

use headers::HeaderSpec;
use std::fs;
use std::path::{Path, PathBuf};

fn main() {
    // Programs linked against the system GL record NEEDED libGL.so.1; with this SONAME, one
    // libglint.so loaded under its several names (see src/cli/libdir.rs) is one object.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");

    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into()));
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    for watched in ["build.rs", "build", "src/abi", "src/gl", "src/glut/glut.api", "src/glut/enums.rs", "cbindgen-gl.toml", "cbindgen-glut.toml"] {
        println!("cargo:rerun-if-changed={watched}");
    }
    if let Err(e) = generate(&root, &out_dir) {
        // The crate cannot build without these files; say why as plainly as possible.
        eprintln!("{e}");
        std::process::exit(1);
    }
}

fn generate(root: &Path, out_dir: &Path) -> Result<(), String> {
    let glut = read_api(root, "src/glut/glut.api")?;
    let glut_entry_points = out_dir.join("glut_entry_points.rs");
    write(&glut_entry_points, &rust_gen::entry_points(&glut, "src/glut/glut.api", |_| true)?)?;

    headers::write_header(&gl_header(root));
    headers::write_header(&HeaderSpec {
        config: root.join("cbindgen-glut.toml"),
        output: root.join("include/GL/glut.h"),
        sources: vec![root.join("src/glut/enums.rs"), glut_entry_points],
        extra_items: Vec::new(),
        defines: String::new(),
    });
    Ok(())
}

fn read_api(root: &Path, file: &str) -> Result<api::Api, String> {
    let text = fs::read_to_string(root.join(file)).map_err(|e| format!("{file}: {e}"))?;
    api::parse(file, &text)
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    // Rewritten only when changed, so that cargo does not rebuild what includes it for nothing.
    if fs::read_to_string(path).ok().as_deref() == Some(text) {
        return Ok(());
    }
    fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn gl_header(root: &Path) -> HeaderSpec {
    let abi = root.join("src/abi");
    // cbindgen follows `mod` declarations, so gl/mod.rs brings in every file of gl/ that is built.
    let vocabulary = root.join("src/gl");
    let sources = vec![vocabulary.join("types.rs"), vocabulary.join("enums.rs"), abi.join("gl/mod.rs")];
    let extra_items = headers::rust_files_in(&abi.join("gl")).iter().flat_map(|file| proc_type_names(file)).collect();
    HeaderSpec { config: root.join("cbindgen-gl.toml"), output: root.join("include/GL/gl.h"), sources, extra_items, defines: String::new() }
}

/// The names of `pub type PFN...PROC` aliases in a source file.
fn proc_type_names(source: &Path) -> Vec<String> {
    let text = fs::read_to_string(source).unwrap_or_default();
    text.lines()
        .filter_map(|line| line.strip_prefix("pub type PFN"))
        .filter_map(|rest| rest.split_whitespace().next())
        .map(|name| format!("PFN{name}"))
        .collect()
}
