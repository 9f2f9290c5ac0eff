//! What the integration tests share: where cargo put this build's outputs.

use std::path::{Path, PathBuf};

/// target/<profile>/, where cargo puts the glint executable and libglint.so.
pub fn cargo_output_dir() -> PathBuf {
    Path::new(env!("CARGO_BIN_EXE_glint")).parent().expect("glint has a directory").to_path_buf()
}

/// Makes target/<profile>/libglint.so this build's library and returns its path.
///
/// `cargo test` rebuilds the library as target/<profile>/deps/libglint.so but only `cargo build`
/// copies it up to target/<profile>/, where `glint run` looks for it; without this, tests
/// would run C programs against whatever libglint the last `cargo build` left.
pub fn fresh_libglint() -> PathBuf {
    let built = cargo_output_dir().join("deps/libglint.so");
    let uplifted = cargo_output_dir().join("libglint.so");
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    match (modified(&built), modified(&uplifted)) {
        (Some(b), Some(u)) if b <= u => {}
        (Some(_), _) => {
            // Copy, then rename: other test processes may be loading the library right now.
            let partial = cargo_output_dir().join(format!("libglint.so.{}.partial", std::process::id()));
            std::fs::copy(&built, &partial).expect("copy libglint.so");
            std::fs::rename(&partial, &uplifted).expect("replace libglint.so");
        }
        (None, Some(_)) => {}
        (None, None) => panic!("libglint.so is not built in {}", cargo_output_dir().display()),
    }
    uplifted
}
