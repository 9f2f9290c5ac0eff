//! `glint bench`: lecture-style scenes timed on glint, on OSMesa's llvmpipe and softpipe, and on
//! a GL that does nothing (the floor).
//!
//! The scenes are C programs (bench/*.c, built into the `glint` binary) compiled with `glint cc`
//! into a scratch directory. Each run sets GLINT_TIMING, so glint's GLUT writes the time of every
//! frame (display callback through the read-back of glutSwapBuffers) to a file; the first frame
//! of each run (start-up: llvmpipe compiles its shaders there) is dropped and the median of the
//! rest is the run's figure. Backends take turns (glint, llvmpipe, softpipe, null GL, glint, ...)
//! so that a slow spell of the machine hits all of them alike; the reported figure is the median
//! over repetitions.
//!
//! The floor: a shared library, generated from include/GL/gl.h and built here, whose every gl*
//! function returns at once, is preloaded (LD_PRELOAD) in front of glint. The program, libGLU and
//! glint's GLUT (which looks its GL calls up by name) then all reach the empty functions, so the
//! floor is what the program itself costs: its loops and sin/cos, the calls, GLUT's frame copy.
//!
//! `--against LIB` adds another build of libglint.so (an earlier commit, say) as a fifth target,
//! so that a change's effect on speed is measured side by side in one run, like the peers.

use super::{cc, libdir, run};
use crate::image::{diff, RgbaImage};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

const SPHERES_C: &str = include_str!("../../bench/spheres.c");
const FILL_C: &str = include_str!("../../bench/fill.c");
const TEXMIP_C: &str = include_str!("../../bench/texmip.c");

/// A built-in scene: one of the bench programs with its compile-time settings.
pub struct Scene {
    pub name: &'static str,
    source: &'static str,
    defines: &'static [&'static str],
    pub triangles: u32,
    /// Part of `--quick`.
    quick: bool,
}

pub const SCENES: [Scene; 8] = [
    Scene { name: "spheres", source: SPHERES_C, defines: &[], triangles: 25_600, quick: true },
    Scene { name: "fine", source: SPHERES_C, defines: &["-DSLICES=128", "-DSTACKS=64"], triangles: 409_600, quick: false },
    Scene { name: "flat", source: SPHERES_C, defines: &["-DSHADE=GL_FLAT"], triangles: 25_600, quick: true },
    Scene { name: "lights8", source: SPHERES_C, defines: &["-DLIGHTS=8"], triangles: 25_600, quick: true },
    Scene { name: "fill", source: FILL_C, defines: &[], triangles: 40, quick: false },
    Scene { name: "phong", source: SPHERES_C, defines: &["-DSHADE=GL_PHONG_WIN"], triangles: 25_600, quick: true },
    Scene { name: "texfill", source: FILL_C, defines: &["-DTEXTURED"], triangles: 40, quick: false },
    Scene { name: "texmip", source: TEXMIP_C, defines: &[], triangles: 25_602, quick: true },
];

/// Where a scene's GL calls go.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    Glint,
    Llvmpipe,
    Softpipe,
    NullGl,
    /// Another build of libglint.so, given by `--against`.
    Against,
}

pub const TARGETS: [Target; 4] = [Target::Glint, Target::Llvmpipe, Target::Softpipe, Target::NullGl];

/// The targets a run times, in the order they take turns.
fn targets(options: &BenchOptions) -> Vec<Target> {
    let mut list = TARGETS.to_vec();
    if options.against.is_some() {
        list.push(Target::Against);
    }
    list
}

impl Target {
    pub fn name(self) -> &'static str {
        match self {
            Target::Glint => "glint",
            Target::Llvmpipe => "llvmpipe",
            Target::Softpipe => "softpipe",
            Target::NullGl => "null-gl",
            Target::Against => "against",
        }
    }
}

#[derive(Debug, PartialEq)]
pub struct BenchOptions {
    pub scenes: Vec<String>,
    pub reps: u32,
    pub frames: u32,
    pub json: bool,
    pub quick: bool,
    /// Another libglint.so to time alongside this one.
    pub against: Option<PathBuf>,
}

pub fn parse(args: &[String]) -> Result<BenchOptions, String> {
    let quick = args.iter().any(|a| a == "--quick");
    let mut options = BenchOptions { scenes: Vec::new(), reps: if quick { 1 } else { 5 }, frames: if quick { 4 } else { 10 }, json: false, quick, against: None };
    let mut i = 0;
    while i < args.len() {
        let value = || args.get(i + 1).ok_or_else(|| format!("{} needs a value", args[i]));
        let number = |v: &String| v.parse::<u32>().ok().filter(|&n| n > 0).ok_or_else(|| format!("{} wants a positive whole number, not {v}", args[i]));
        match args[i].as_str() {
            "--quick" => {}
            "--json" => options.json = true,
            "--scene" => {
                let name = value()?;
                if !SCENES.iter().any(|s| s.name == name) {
                    return Err(format!("no scene called {name}"));
                }
                options.scenes.push(name.clone());
                i += 1;
            }
            "--against" => {
                let library = PathBuf::from(value()?);
                if !library.is_file() {
                    return Err(format!("--against wants a libglint.so; {} is not a file", library.display()));
                }
                options.against = Some(library);
                i += 1;
            }
            "--reps" => {
                options.reps = number(value()?)?;
                i += 1;
            }
            "--frames" => {
                // The first frame is dropped, so a run needs two.
                options.frames = number(value()?)?.max(2);
                i += 1;
            }
            other => return Err(format!("unknown argument {other}")),
        }
        i += 1;
    }
    Ok(options)
}

/// The scenes `options` selects, in the built-in order.
fn selected(options: &BenchOptions) -> Vec<&'static Scene> {
    SCENES
        .iter()
        .filter(|s| if options.scenes.is_empty() { !options.quick || s.quick } else { options.scenes.iter().any(|n| n == s.name) })
        .collect()
}

/// One scene's results: per target, the median frame time of each repetition.
pub struct SceneResult {
    pub scene: &'static Scene,
    pub rep_medians: Vec<(Target, Vec<f64>)>,
    /// Percentage of pixels of glint's last frame identical to softpipe's.
    pub identical_to_softpipe_pct: Option<f64>,
}

impl SceneResult {
    pub fn median(&self, target: Target) -> f64 {
        self.rep_medians.iter().find(|(t, _)| *t == target).map_or(f64::NAN, |(_, reps)| median(reps))
    }
}

pub fn main(args: &[String]) -> i32 {
    let options = match parse(args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("glint bench: {e}\n{}", super::help::usage("bench"));
            return 2;
        }
    };
    match bench(&options) {
        Ok(results) => {
            if options.json {
                print!("{}", json(&options, &results));
            } else {
                print!("{}", table(&options, &results));
            }
            0
        }
        Err(e) => {
            eprintln!("glint bench: {e}");
            1
        }
    }
}

/// A scratch directory that is removed when dropped.
pub struct Scratch(pub PathBuf);

impl Scratch {
    pub fn new(what: &str) -> Result<Scratch, String> {
        let dir = std::env::temp_dir().join(format!("glint-{what}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        Ok(Scratch(dir))
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn bench(options: &BenchOptions) -> Result<Vec<SceneResult>, String> {
    let scratch = Scratch::new("bench")?;
    let libraries = Libraries {
        glint: libdir::lib_dir()?.display().to_string(),
        against: options.against.as_deref().map(alias_dir).transpose()?,
        null_gl: build_null_gl(&scratch.0)?,
    };
    let targets = targets(options);
    let mut results = Vec::new();
    for scene in selected(options) {
        eprintln!("glint bench: {} ({} reps x {} frames on {} targets)", scene.name, options.reps, options.frames, targets.len());
        let program = compile(scene, &scratch.0)?;
        let against_program = libraries.against.as_deref().map(|dir| compile_against(scene, &scratch.0, dir)).transpose()?;
        let mut rep_medians: Vec<(Target, Vec<f64>)> = targets.iter().map(|&t| (t, Vec::new())).collect();
        for rep in 0..options.reps {
            for (target, medians) in rep_medians.iter_mut() {
                let program = match (*target, &against_program) {
                    (Target::Against, Some(other)) => other,
                    _ => &program,
                };
                let run = Run { program, target: *target, frames: options.frames, libraries: &libraries };
                let times = run.frame_times(&scratch.0.join(format!("{}-{}-{rep}", scene.name, target.name())))?;
                medians.push(median(&times[1..]));
            }
        }
        let image = |t: Target| scratch.0.join(format!("{}-{}-0.png", scene.name, t.name()));
        let identical = same_pixels(&image(Target::Glint), &image(Target::Softpipe));
        check_floor_drew_nothing(&image(Target::NullGl))?;
        results.push(SceneResult { scene, rep_medians, identical_to_softpipe_pct: identical });
    }
    Ok(results)
}

/// Compiles `scene` with `glint cc` (this very executable) into `dir`.
fn compile(scene: &Scene, dir: &Path) -> Result<PathBuf, String> {
    let source = dir.join(format!("{}.c", scene.name));
    std::fs::write(&source, scene.source).map_err(|e| format!("cannot write {}: {e}", source.display()))?;
    let program = dir.join(scene.name);
    let glint = std::env::current_exe().map_err(|e| format!("cannot find the glint executable: {e}"))?;
    let mut command = Command::new(glint);
    command.arg("cc").arg("-O2").args(scene.defines).arg(&source).arg("-o").arg(&program).args(["-lglut", "-lGLU", "-lGL", "-lm"]);
    check_output(&mut command, &format!("compiling {}", scene.name))?;
    Ok(program)
}

/// Compiles `scene` (its source already written by `compile`) against the `--against` build's
/// alias directory `lib_dir`: a program built by `glint cc` finds this build through its rpath,
/// which LD_LIBRARY_PATH cannot override, so the other build needs a program of its own.
fn compile_against(scene: &Scene, dir: &Path, lib_dir: &str) -> Result<PathBuf, String> {
    let source = dir.join(format!("{}.c", scene.name));
    let program = dir.join(format!("{}-against", scene.name));
    let mut args: Vec<String> = vec!["-O2".to_string()];
    args.extend(scene.defines.iter().map(|d| d.to_string()));
    args.extend([source.display().to_string(), "-o".to_string(), program.display().to_string()]);
    args.extend(["-lglut", "-lGLU", "-lGL", "-lm"].map(str::to_string));
    let mut command = Command::new("cc");
    command.args(cc::compiler_args(&args, &cc::include_dir(), Path::new(lib_dir), &[lib_dir.to_string()]));
    check_output(&mut command, &format!("compiling {} against {lib_dir}", scene.name))?;
    Ok(program)
}

/// Runs `command`; its stderr becomes the error when it fails.
fn check_output(command: &mut Command, what: &str) -> Result<Vec<u8>, String> {
    let output = command.output().map_err(|e| format!("{what}: {e}"))?;
    if !output.status.success() {
        return Err(format!("{what} failed ({}):\n{}", output.status, String::from_utf8_lossy(&output.stderr)));
    }
    Ok(output.stdout)
}

/// The queries GLU makes (gluBuild2DMipmaps reads the version, the pixel-store state and
/// whether a proxy image fits), answered as a GL would answer them: left undefined, GLU would
/// compute with whatever the stack held, and a NULL version string crashes it.
const NULL_GL_QUERIES: &str = "\
const char *glGetString(unsigned name) { (void)name; return \"1.4\"; }
void glGetIntegerv(unsigned name, int *value) { *value = name == 0x0CF5 || name == 0x0D05 ? 4 : name == 0x0D33 ? 16384 : 0; }
void glGetTexLevelParameteriv(unsigned target, int level, unsigned name, int *value) { (void)target; (void)level; (void)name; *value = 1; }
";

/// The gl* functions of glint's gl.h as empty C functions (0 for those that return a value),
/// but for the queries of [`NULL_GL_QUERIES`].
pub fn null_gl_source(gl_h: &str) -> String {
    let mut out = String::from("/* Generated by glint bench: every GL entry point, doing nothing. */\n");
    out.push_str(NULL_GL_QUERIES);
    // cbindgen breaks long declarations after GLAPI.
    let joined = gl_h.replace("GLAPI\n", "GLAPI ");
    for line in joined.lines() {
        let Some(declaration) = line.trim().strip_prefix("GLAPI ") else { continue };
        let Some(open) = declaration.find('(') else { continue };
        let head = &declaration[..open];
        let Some(name) = head.split(|c: char| c == ' ' || c == '*').next_back().filter(|n| n.starts_with("gl")) else { continue };
        if NULL_GL_QUERIES.contains(&format!("{name}(")) {
            continue;
        }
        if head.trim_start().starts_with("void ") && !head.contains('*') {
            let _ = writeln!(out, "void {name}(void) {{}}");
        } else {
            let _ = writeln!(out, "long {name}(void) {{ return 0; }}");
        }
    }
    out
}

/// Builds the null GL library in `dir`.
fn build_null_gl(dir: &Path) -> Result<PathBuf, String> {
    let gl_h_path = cc::include_dir().join("GL/gl.h");
    let gl_h = std::fs::read_to_string(&gl_h_path).map_err(|e| format!("cannot read {}: {e}", gl_h_path.display()))?;
    let source = dir.join("null_gl.c");
    std::fs::write(&source, null_gl_source(&gl_h)).map_err(|e| format!("cannot write {}: {e}", source.display()))?;
    let library = dir.join("libglint_null_gl.so");
    let mut command = Command::new("cc");
    // -fno-builtin: the declarations are deliberately not the real prototypes.
    command.args(["-shared", "-fPIC", "-O2", "-w", "-fno-builtin"]).arg(&source).arg("-o").arg(&library);
    check_output(&mut command, "building the null GL")?;
    Ok(library)
}

/// The libraries the targets load.
struct Libraries {
    /// This build's alias directory.
    glint: String,
    /// The `--against` build's alias directory.
    against: Option<String>,
    null_gl: PathBuf,
}

/// The alias directory for another build of libglint.so.
fn alias_dir(library: &Path) -> Result<String, String> {
    libdir::ensure_alias_dir(library)
        .map(|dir| dir.display().to_string())
        .map_err(|e| format!("cannot create {} next to {}: {e}", libdir::ALIAS_DIR, library.display()))
}

/// One run of a scene program.
struct Run<'a> {
    program: &'a Path,
    target: Target,
    frames: u32,
    libraries: &'a Libraries,
}

impl Run<'_> {
    /// The program's environment, as `glint run` would set it for this target.
    fn environment(&self) -> Vec<(&'static str, std::ffi::OsString)> {
        let (backend, driver) = match self.target {
            Target::Glint | Target::NullGl | Target::Against => ("glint", None),
            Target::Llvmpipe => ("osmesa", Some("llvmpipe")),
            Target::Softpipe => ("osmesa", Some("softpipe")),
        };
        let options = run::RunOptions {
            frames: Some(self.frames.to_string()),
            backend: Some(backend.to_string()),
            driver: driver.map(str::to_string),
            ..run::RunOptions::default()
        };
        let lib_dir = match (self.target, &self.libraries.against) {
            (Target::Against, Some(dir)) => dir,
            _ => &self.libraries.glint,
        };
        // The rpath decides which build a program loads; LD_LIBRARY_PATH only serves the rest.
        let mut env = run::environment(&options, lib_dir);
        if self.target == Target::NullGl {
            env.push(("LD_PRELOAD", self.libraries.null_gl.as_os_str().to_owned()));
        }
        env
    }

    /// Runs the program; the frame times it recorded, in ms. `base` names its files.
    fn frame_times(&self, base: &Path) -> Result<Vec<f64>, String> {
        let timing = base.with_extension("times");
        let mut command = Command::new(self.program);
        command.envs(self.environment()).env("GLINT_TIMING", &timing).env("GLINT_OUT", base.with_extension("png"));
        check_output(&mut command, &format!("running {} on {}", self.program.display(), self.target.name()))?;
        let text = std::fs::read_to_string(&timing).map_err(|e| format!("no timings from {} on {}: {e}", self.program.display(), self.target.name()))?;
        let times: Vec<f64> = text.lines().filter_map(|l| l.trim().parse().ok()).collect();
        if times.len() < 2 {
            return Err(format!("{} on {} timed {} frames, not {}", self.program.display(), self.target.name(), times.len(), self.frames));
        }
        Ok(times)
    }
}

/// Percentage of identical pixels, when both images exist.
fn same_pixels(glint: &Path, reference: &Path) -> Option<f64> {
    let (a, b) = (RgbaImage::load(glint).ok()?, RgbaImage::load(reference).ok()?);
    diff::compare(&a, &b).ok().map(|c| c.identical_pct())
}

/// Under the null GL, glReadPixels writes nothing, so the frame must be black (GLUT writes
/// frames opaque, so alpha says nothing); any colour means some GL call reached a real GL and
/// the floor would be wrong.
fn check_floor_drew_nothing(frame: &Path) -> Result<(), String> {
    let image = RgbaImage::load(frame).map_err(|e| format!("no frame from the null GL run: {e}"))?;
    if image.pixels().any(|p| p[..3] != [0, 0, 0]) {
        return Err(format!("the null GL run drew something ({}): the floor did not take the GL calls", frame.display()));
    }
    Ok(())
}

/// The median (the mean of the middle two for an even count); NaN for none.
pub fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    match sorted.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => sorted[n / 2],
        n => (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0,
    }
}

/// The readable report.
pub fn table(options: &BenchOptions, results: &[SceneResult]) -> String {
    let mut out = format!(
        "glint bench: median ms/frame over {} rep(s) of {} frames (first frame of each run dropped), targets interleaved\n\n",
        options.reps, options.frames
    );
    let against = options.against.is_some();
    let _ = write!(
        out,
        "{:<8} {:>9} {:>9} {:>9} {:>9} {:>9} {:>10} {:>10} {:>8} {:>10}",
        "scene", "triangles", "glint", "llvmpipe", "softpipe", "null-gl", "glint/llvm", "glint/soft", "floor%", "=softpipe"
    );
    out.push_str(if against { "   against glint/against\n" } else { "\n" });
    for r in results {
        let [g, l, s, n] = TARGETS.map(|t| r.median(t));
        let same = r.identical_to_softpipe_pct.map_or("-".to_string(), |p| format!("{p:.2}%"));
        let _ = write!(
            out,
            "{:<8} {:>9} {:>9.2} {:>9.2} {:>9.2} {:>9.2} {:>10.2} {:>10.3} {:>7.1}% {:>10}",
            r.scene.name, r.scene.triangles, g, l, s, n, g / l, g / s, 100.0 * n / g, same
        );
        if against {
            let a = r.median(Target::Against);
            let _ = write!(out, " {a:>9.2} {:>13.3}", g / a);
        }
        out.push('\n');
    }
    out.push_str(
        "\nglint/llvm, glint/soft: glint's time over the other's (below 1 = glint is faster).\n\
         floor%: the null GL's time (the program's own work, GL calls doing nothing) as a share of glint's.\n\
         =softpipe: pixels of glint's last frame identical to softpipe's (phong: OSMesa has no GL_PHONG_WIN and draws Gouraud).\n",
    );
    if let Some(library) = &options.against {
        let _ = writeln!(out, "against: {}; glint/against below 1 = this build is faster.", library.display());
    }
    out
}

/// The report as JSON.
pub fn json(options: &BenchOptions, results: &[SceneResult]) -> String {
    let list = |v: &[f64]| v.iter().map(|x| format!("{x:.4}")).collect::<Vec<_>>().join(", ");
    let mut scenes = Vec::new();
    for r in results {
        let targets: Vec<String> = r
            .rep_medians
            .iter()
            .map(|(t, reps)| format!("\"{}\": {{\"median_ms\": {:.4}, \"rep_medians_ms\": [{}]}}", t.name(), median(reps), list(reps)))
            .collect();
        let same = r.identical_to_softpipe_pct.map_or("null".to_string(), |p| format!("{p:.4}"));
        let (g, l, s) = (r.median(Target::Glint), r.median(Target::Llvmpipe), r.median(Target::Softpipe));
        let against = if options.against.is_some() { format!(", \"glint_over_against\": {:.4}", g / r.median(Target::Against)) } else { String::new() };
        scenes.push(format!(
            "    {{\"name\": \"{}\", \"triangles\": {}, {}, \"glint_over_llvmpipe\": {:.4}, \"glint_over_softpipe\": {:.4}, \"floor_share\": {:.4}, \"identical_to_softpipe_pct\": {same}{against}}}",
            r.scene.name,
            r.scene.triangles,
            targets.join(", "),
            g / l,
            g / s,
            r.median(Target::NullGl) / g
        ));
    }
    format!("{{\n  \"reps\": {},\n  \"frames\": {},\n  \"scenes\": [\n{}\n  ]\n}}\n", options.reps, options.frames, scenes.join(",\n"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn quick_selects_the_small_scenes_with_one_rep() {
        let options = parse(&args(&["--quick"])).unwrap();
        assert_eq!((options.reps, options.frames), (1, 4));
        let names: Vec<&str> = selected(&options).iter().map(|s| s.name).collect();
        assert_eq!(names, ["spheres", "flat", "lights8", "phong", "texmip"]);
        assert_eq!(targets(&options), TARGETS);
    }

    #[test]
    fn named_scenes_and_bad_arguments() {
        let options = parse(&args(&["--scene", "fill", "--scene", "fine", "--reps", "2"])).unwrap();
        let names: Vec<&str> = selected(&options).iter().map(|s| s.name).collect();
        assert_eq!(names, ["fine", "fill"]);
        assert!(parse(&args(&["--scene", "teapots"])).is_err());
        assert!(parse(&args(&["--reps", "0"])).is_err());
        assert!(parse(&args(&["--frames"])).is_err());
        assert!(parse(&args(&["--against", "/nonexistent/libglint.so"])).is_err());
        let against = parse(&args(&["--against", "Cargo.toml"])).unwrap();
        assert_eq!(targets(&against).last(), Some(&Target::Against));
    }

    #[test]
    fn null_gl_functions_return_zero_where_gl_returns_something() {
        let src = null_gl_source("GLAPI void glBegin(GLenum mode);\nGLAPI GLenum glGetError(void);\nGLAPI const GLubyte *glGetString(GLenum name);\nGLAPI GLubyte *glMapBuffer(GLenum target);\n#define X 1\nGLAPI\nvoid glCompressedTexImage2D(GLenum target,\n    GLint level);\n");
        assert!(src.contains("void glBegin(void) {}"));
        assert!(src.contains("long glGetError(void) { return 0; }"));
        assert!(src.contains("long glMapBuffer(void) { return 0; }"));
        assert!(src.contains("void glCompressedTexImage2D(void) {}"));
        assert_eq!(src.matches("glGetString(").count(), 1, "the answering glGetString alone");
        assert!(src.contains("return \"1.4\""));
    }

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), 2.5);
        assert!(median(&[]).is_nan());
    }
}
