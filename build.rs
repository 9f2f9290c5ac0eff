//! Build script: names the library like the system's libGL, turns the API descriptions
//! (src/abi/gl.api and src/glut/glut.api) into the exported functions, the display-list
//! commands and the lookup tables, writes the C headers from them, and makes the table of enum
//! names (from src/gl/enums.rs) that messages use. The format of a
//! description is explained at the top of src/abi/gl.api; build/ holds the reader (api.rs),
//! the Rust writer (rust_gen.rs) and the header writer (headers.rs).

#[path = "build/api.rs"]
mod api;
#[path = "build/headers.rs"]
mod headers;
#[path = "build/rust_gen.rs"]
mod rust_gen;

use api::{Api, Entry, SectionKind};
use headers::HeaderSpec;
use std::fs;
use std::path::{Path, PathBuf};

const GL_API: &str = "src/abi/gl.api";
const GLUT_API: &str = "src/glut/glut.api";

fn main() {
    // Programs linked against the system GL record NEEDED libGL.so.1; with this SONAME, one
    // libglint.so loaded under its several names (see src/cli/libdir.rs) is one object.
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");

    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into()));
    let out_dir = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    let watched = ["build.rs", "build", GL_API, GLUT_API, "src/gl/types.rs", "src/gl/enums.rs", "src/glut/enums.rs"];
    for path in watched.iter().chain(&["cbindgen-gl.toml", "cbindgen-glut.toml"]) {
        println!("cargo:rerun-if-changed={path}");
    }
    if let Err(e) = generate(&root, &out_dir) {
        // The crate cannot build without these files; say why as plainly as possible.
        eprintln!("{e}");
        std::process::exit(1);
    }
}

fn generate(root: &Path, out_dir: &Path) -> Result<(), String> {
    let gl = read_api(root, GL_API)?;
    let is_glx = |e: &Entry| gl.section_of(e).kind == SectionKind::Glx;
    let (pfn_types, pfn_names) = rust_gen::pfn_types(&gl);
    let gl_entry_points = out_dir.join("gl_entry_points.rs");
    write(&gl_entry_points, &(rust_gen::entry_points(&gl, GL_API, |e| !is_glx(e))? + &pfn_types))?;
    write(&out_dir.join("glx_entry_points.rs"), &rust_gen::entry_points(&gl, GL_API, is_glx)?)?;
    write(&out_dir.join("gl_procs.rs"), &rust_gen::proc_table(&gl, GL_API, |_| true))?;
    write(&out_dir.join("gl_stub_calls.rs"), &rust_gen::stub_calls(&gl, GL_API))?;
    write(&out_dir.join("commands.rs"), &rust_gen::commands(&gl, GL_API))?;

    let glut = read_api(root, GLUT_API)?;
    let glut_entry_points = out_dir.join("glut_entry_points.rs");
    write(&glut_entry_points, &rust_gen::entry_points(&glut, GLUT_API, |_| true)?)?;
    write(&out_dir.join("glut_procs.rs"), &rust_gen::proc_table(&glut, GLUT_API, |_| true))?;

    let vocabulary = root.join("src/gl");
    let enums = fs::read_to_string(vocabulary.join("enums.rs")).map_err(|e| format!("src/gl/enums.rs: {e}"))?;
    write(&out_dir.join("enum_names.rs"), &rust_gen::enum_names(&enums, "src/gl/enums.rs")?)?;
    headers::write_header(&HeaderSpec {
        config: root.join("cbindgen-gl.toml"),
        output: root.join("include/GL/gl.h"),
        sources: vec![vocabulary.join("types.rs"), vocabulary.join("enums.rs"), gl_entry_points],
        extra_items: pfn_names,
        defines: version_macros(&gl),
    });
    headers::write_header(&HeaderSpec {
        config: root.join("cbindgen-glut.toml"),
        output: root.join("include/GL/glut.h"),
        sources: vec![root.join("src/glut/enums.rs"), glut_entry_points],
        extra_items: Vec::new(),
        defines: String::new(),
    });
    Ok(())
}

/// `#define GL_VERSION_1_1 1` and the rest: one per core section, whose functions, enums and
/// PFN types gl.h supplies (so the system's glext.h skips its own blocks for them).
fn version_macros(api: &Api) -> String {
    let core = api.sections.iter().filter(|s| s.kind == SectionKind::Core);
    core.map(|s| format!("#define {} 1\n", s.name)).collect()
}

fn read_api(root: &Path, file: &str) -> Result<Api, String> {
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
