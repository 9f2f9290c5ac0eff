//! A stand-in for `glint run` in the unit tests of `glint diff` and its batches, so that they
//! test the comparison and the bookkeeping without building or rendering anything.

use crate::image::RgbaImage;
use std::path::PathBuf;

/// The fake: prints the input script and where it runs, copies FAKE/NAME.BACKEND.png (NAME:
/// the program's file name), else FAKE/BACKEND.png, to --out; fails or hangs when the program
/// is called `fail` or `hang`.
const SCRIPT: &str = r#"#!/bin/sh
[ "$1" = run ] || { echo "fake glint: not run: $1" >&2; exit 9; }
shift
backend=; out=
while [ $# -gt 0 ]; do
  case "$1" in
    --backend) backend=$2; shift 2;;
    --out) out=$2; shift 2;;
    --driver) shift 2;;
    --input) echo "input $2"; shift 2;;
    --) shift; break;;
    *) echo "fake glint: unexpected $1" >&2; exit 9;;
  esac
done
echo "ran $* with $backend in $(pwd)"
case "$1" in
  fail) echo "boom in $backend" >&2; exit 3;;
  hang) exec sleep 30;;
esac
image="FAKE/$(basename "$1").$backend.png"
[ -f "$image" ] || image="FAKE/$backend.png"
cp "$image" "$out"
"#;

pub struct FakeGlint {
    pub dir: PathBuf,
    pub exe: PathBuf,
}

impl FakeGlint {
    /// A fake in its own directory whose programs draw `glint` on glint and `osmesa` on OSMesa.
    pub fn new(test: &str, glint: &RgbaImage, osmesa: &RgbaImage) -> FakeGlint {
        let dir = std::env::temp_dir().join(format!("glint-fake-{}-{}", test, std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        glint.save(&dir.join("glint.png")).unwrap();
        osmesa.save(&dir.join("osmesa.png")).unwrap();
        let exe = dir.join("glint");
        // The executable is made by another process: a file this process opened for
        // writing can be held open by a child that another test thread is forking at that
        // moment, and executing it then fails with ETXTBSY ("Text file busy").
        let source = dir.join("glint.sh");
        std::fs::write(&source, SCRIPT.replace("FAKE", &dir.to_string_lossy())).unwrap();
        let installed = std::process::Command::new("install").arg("-m").arg("755").arg(&source).arg(&exe).status().unwrap();
        assert!(installed.success(), "install could not make the fake glint");
        FakeGlint { dir, exe }
    }

    /// Makes the program called `name` draw `image` on `backend`.
    pub fn draws(&self, name: &str, backend: &str, image: &RgbaImage) {
        image.save(&self.dir.join(format!("{name}.{backend}.png"))).unwrap();
    }
}

impl Drop for FakeGlint {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

pub fn args(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

pub fn uniform(width: u32, height: u32, rgba: [u8; 4]) -> RgbaImage {
    RgbaImage::from_rgba(width, height, rgba.repeat((width * height) as usize)).unwrap()
}
