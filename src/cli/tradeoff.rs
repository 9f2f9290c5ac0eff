//! `glint tradeoff`: what each shading model and tessellation costs and how far it is from the
//! exact picture.
//!
//! A lit sphere and a lit teapot are drawn by glint in this process (a glint context made
//! current, glint's gl* functions called directly, as a C program would call them) at six
//! tessellations, each in GL_FLAT, GL_SMOOTH and GL_PHONG_WIN. The time of a frame is the median
//! over several frames of glClear, the immediate-mode submission of the (precomputed)
//! tessellation and the glReadPixels that ends it. The error compares the frame with the exact
//! rendering of [`super::tradeoff_scene`]: per colour channel, |glint's byte − 255·exact| over
//! every pixel that either image covers (a pixel one covers and the other does not counts against
//! the background, black). Even a perfect 8-bit picture has a mean error of about 0.25 there, so
//! PSNR tops out near 59 dB.

use super::plot::{self, Point};
use super::tradeoff_scene::{self as scene, Mesh, Shape};
use crate::gl::enums::*;
use crate::abi::gl;
use crate::gl::types::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The shading models compared.
pub const SHADINGS: [(GLenum, &str); 3] = [(GL_FLAT, "flat"), (GL_SMOOTH, "smooth"), (GL_PHONG_WIN, "phong")];

/// Sphere tessellations (slices; stacks are half). The teapot's row k has the same number of
/// triangles: slices/8 quads per patch side over its 32 patches.
const LEVELS: [usize; 6] = [8, 16, 32, 64, 128, 256];
const QUICK_LEVELS: [usize; 3] = [8, 16, 32];

pub struct TradeoffOptions {
    pub quick: bool,
    /// The texture filters' trade instead of the shading models'.
    pub textures: bool,
    pub out_dir: PathBuf,
}

pub fn parse(args: &[String]) -> Result<TradeoffOptions, String> {
    let mut options = TradeoffOptions { quick: false, textures: false, out_dir: PathBuf::from(".") };
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--quick" => options.quick = true,
            "--textures" => options.textures = true,
            "--out-dir" => {
                options.out_dir = PathBuf::from(args.get(i + 1).ok_or("--out-dir needs a value")?);
                i += 1;
            }
            other => return Err(format!("unknown argument {other}")),
        }
        i += 1;
    }
    Ok(options)
}

/// One measured configuration.
#[derive(Clone, Debug)]
pub struct Row {
    pub shape: Shape,
    /// The tessellation as it reads: "32x16" for the sphere, "4x4/patch" for the teapot.
    pub tessellation: String,
    pub triangles: usize,
    pub shading: &'static str,
    pub ms: f64,
    pub error: ErrorStats,
    pub pareto: bool,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ErrorStats {
    pub mean: f64,
    pub max: f64,
    pub psnr_db: f64,
}

pub fn main(args: &[String]) -> i32 {
    let options = match parse(args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("glint tradeoff: {e}\n{}", super::help::usage("tradeoff"));
            return 2;
        }
    };
    let report = if options.textures { super::tradeoff_textures::tradeoff(options.quick, &options.out_dir) } else { tradeoff(&options) };
    match report {
        Ok(report) => {
            print!("{report}");
            0
        }
        Err(e) => {
            eprintln!("glint tradeoff: {e}");
            1
        }
    }
}

/// How much `glint tradeoff` renders and times.
#[derive(Clone, Copy)]
struct Settings {
    size: usize,
    levels: &'static [usize],
    /// Interleaved rounds over all configurations; a row's time is the median over rounds.
    rounds: usize,
    /// Per round and configuration: at least this many frames, and `min_ms` in all.
    frames: usize,
    min_ms: f64,
}

const FULL: Settings = Settings { size: 400, levels: &LEVELS, rounds: 3, frames: 5, min_ms: 60.0 };
const QUICK: Settings = Settings { size: 160, levels: &QUICK_LEVELS, rounds: 1, frames: 2, min_ms: 5.0 };

/// One configuration to render.
struct Config {
    shape: Shape,
    tessellation: String,
    mesh: std::rc::Rc<Mesh>,
    model: GLenum,
    shading: &'static str,
}

fn configs(settings: &Settings) -> Vec<Config> {
    let mut out = Vec::new();
    for shape in [Shape::Sphere, Shape::Teapot] {
        for &level in settings.levels {
            let (mesh, tessellation) = match shape {
                Shape::Sphere => (scene::sphere_mesh(level, level / 2), format!("{level}x{}", level / 2)),
                Shape::Teapot => (scene::teapot_mesh(level / 8), format!("{0}x{0}/patch", level / 8)),
            };
            let mesh = std::rc::Rc::new(mesh);
            for (model, shading) in SHADINGS {
                out.push(Config { shape, tessellation: tessellation.clone(), mesh: mesh.clone(), model, shading });
            }
        }
    }
    out
}

fn tradeoff(options: &TradeoffOptions) -> Result<String, String> {
    let settings = if options.quick { QUICK } else { FULL };
    let size = settings.size;
    let configs = configs(&settings);
    let exact: Vec<(Shape, scene::ExactImage)> = [Shape::Sphere, Shape::Teapot]
        .into_iter()
        .map(|shape| {
            eprintln!("glint tradeoff: exact {} at {size}x{size}", shape.name());
            (shape, scene::exact_image(shape, size))
        })
        .collect();
    let mut times = vec![Vec::new(); configs.len()];
    let mut errors = vec![ErrorStats::default(); configs.len()];
    for round in 0..settings.rounds {
        eprintln!("glint tradeoff: timing round {} of {}", round + 1, settings.rounds);
        for (i, c) in configs.iter().enumerate() {
            let (ms, frame) = render(c.shape, &c.mesh, c.model, &settings);
            times[i].push(ms);
            if round == 0 {
                let reference = &exact.iter().find(|(s, _)| *s == c.shape).ok_or("no reference")?.1;
                errors[i] = compare(&frame, reference);
            }
        }
    }
    let mut rows: Vec<Row> = configs
        .iter()
        .zip(times.iter().zip(errors))
        .map(|(c, (t, error))| Row {
            shape: c.shape,
            tessellation: c.tessellation.clone(),
            triangles: c.mesh.triangles(),
            shading: c.shading,
            ms: super::bench::median(t),
            error,
            pareto: false,
        })
        .collect();
    mark_pareto(&mut rows);
    std::fs::create_dir_all(&options.out_dir).map_err(|e| format!("cannot create {}: {e}", options.out_dir.display()))?;
    let plot_path = options.out_dir.join("tradeoff.png");
    plot::error_against_time(&plot_points(&rows), &plot::SHADING).save(&plot_path)?;
    let md_path = options.out_dir.join("tradeoff.md");
    std::fs::write(&md_path, markdown(&rows, &settings, &plot_path)).map_err(|e| format!("cannot write {}: {e}", md_path.display()))?;
    Ok(format!(
        "glint tradeoff: {size}x{size}; {}; error against the exact f64 rendering\n\n{}\n* = on the Pareto frontier (no other row of the same object is both faster and more accurate)\nplot: {}\nREADME text: {}\n",
        how_timed(&settings),
        table(&rows),
        plot_path.display(),
        md_path.display()
    ))
}

fn how_timed(settings: &Settings) -> String {
    format!(
        "ms/frame is the median over {} interleaved round(s) of all configurations, each round's figure the median of at least {} frames and {} ms after a warm-up frame",
        settings.rounds, settings.frames, settings.min_ms
    )
}

/// The few gl* entry points tradeoff calls, as function pointers (safe or unsafe as exported).
struct Gl {
    light_fv: unsafe extern "C" fn(GLenum, GLenum, *const GLfloat),
    material_fv: unsafe extern "C" fn(GLenum, GLenum, *const GLfloat),
    material_f: unsafe extern "C" fn(GLenum, GLenum, GLfloat),
    begin: unsafe extern "C" fn(GLenum),
    end: unsafe extern "C" fn(),
    normal: unsafe extern "C" fn(GLfloat, GLfloat, GLfloat),
    vertex: unsafe extern "C" fn(GLfloat, GLfloat, GLfloat),
    read_pixels: unsafe extern "C" fn(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, *mut std::ffi::c_void),
    load_matrix_d: unsafe extern "C" fn(*const GLdouble),
}

const GL: Gl = Gl {
    light_fv: gl::glLightfv,
    material_fv: gl::glMaterialfv,
    material_f: gl::glMaterialf,
    begin: gl::glBegin,
    end: gl::glEnd,
    normal: gl::glNormal3f,
    vertex: gl::glVertex3f,
    read_pixels: gl::glReadPixels,
    load_matrix_d: gl::glLoadMatrixd,
};

/// Draws `mesh` in a fresh glint context `frames` times; the median frame time in ms and the
/// last frame's RGBA bytes (bottom row first).
fn render(shape: Shape, mesh: &Mesh, model: GLenum, settings: &Settings) -> (f64, Vec<u8>) {
    let (size, frames) = (settings.size, settings.frames);
    crate::abi::dispatch::make_current(Some(crate::context::Context::new(size, size)));
    let s = size as GLsizei;
    let mut rgba = vec![0u8; size * size * 4];
    // SAFETY: pointers to live arrays of the sizes GL reads and writes.
    unsafe {
        gl::glViewport(0, 0, s, s);
        gl::glMatrixMode(GL_PROJECTION);
        gl::glLoadIdentity();
        let t = scene::HALF_EXTENT * scene::NEAR;
        gl::glFrustum(-t, t, -t, t, scene::NEAR, scene::FAR);
        gl::glMatrixMode(GL_MODELVIEW);
        gl::glLoadIdentity();
        (GL.light_fv)(GL_LIGHT0, GL_POSITION, scene::LIGHT_DIRECTION.as_ptr());
        (GL.light_fv)(GL_LIGHT0, GL_DIFFUSE, scene::LIGHT_DIFFUSE.as_ptr());
        (GL.light_fv)(GL_LIGHT0, GL_SPECULAR, scene::LIGHT_SPECULAR.as_ptr());
        (GL.material_fv)(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, scene::MATERIAL_DIFFUSE.as_ptr());
        (GL.material_fv)(GL_FRONT_AND_BACK, GL_SPECULAR, scene::MATERIAL_SPECULAR.as_ptr());
        (GL.material_f)(GL_FRONT_AND_BACK, GL_SHININESS, scene::SHININESS);
        gl::glEnable(GL_LIGHTING);
        gl::glEnable(GL_LIGHT0);
        gl::glEnable(GL_DEPTH_TEST);
        gl::glShadeModel(model);
        gl::glClearColor(0.0, 0.0, 0.0, 0.0);
        (GL.load_matrix_d)(shape.modelview().to_cols_array().as_ptr());
    }
    // One frame to warm up (first-touch of the framebuffer, caches), then at least `frames`
    // frames and `min_ms` in all, so that sub-millisecond frames are not one noisy sample.
    let mut times = Vec::with_capacity(frames + 1);
    let started_all = Instant::now();
    while times.len() <= frames || started_all.elapsed().as_secs_f64() * 1000.0 < settings.min_ms {
        let started = Instant::now();
        // SAFETY: as above.
        unsafe {
            gl::glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            draw(mesh);
            (GL.read_pixels)(0, 0, s, s, GL_RGBA, GL_UNSIGNED_BYTE, rgba.as_mut_ptr().cast());
        }
        times.push(started.elapsed().as_secs_f64() * 1000.0);
    }
    times.remove(0);
    crate::abi::dispatch::make_current(None);
    (super::bench::median(&times), rgba)
}

/// The mesh as quad strips, a glNormal3f and glVertex3f per vertex.
unsafe fn draw(mesh: &Mesh) {
    for strip in &mesh.strips {
        (GL.begin)(GL_QUAD_STRIP);
        for &(p, n) in strip {
            (GL.normal)(n[0], n[1], n[2]);
            (GL.vertex)(p[0], p[1], p[2]);
        }
        (GL.end)();
    }
}

/// Channel errors of glint's frame (RGBA bytes, bottom row first; alpha > 0 where drawn)
/// against the exact image, over the pixels either covers.
pub fn compare(frame: &[u8], exact: &scene::ExactImage) -> ErrorStats {
    let compared = frame.chunks_exact(4).zip(exact).filter(|(pixel, want)| pixel[3] > 0 || want.is_some());
    error_stats(compared.map(|(pixel, want)| (pixel, want.map_or([0.0; 3], |c| c.to_array()))))
}

/// The channel errors of RGB(A) bytes against wanted colours in [0, 1].
pub fn error_stats<'a>(pixels: impl Iterator<Item = (&'a [u8], [f64; 3])>) -> ErrorStats {
    let (mut sum, mut squares, mut max, mut count) = (0.0f64, 0.0f64, 0.0f64, 0usize);
    for (pixel, want) in pixels {
        for k in 0..3 {
            let e = (f64::from(pixel[k]) - 255.0 * want[k]).abs();
            sum += e;
            squares += e * e;
            max = max.max(e);
            count += 1;
        }
    }
    if count == 0 {
        return ErrorStats::default();
    }
    let mse = squares / count as f64;
    ErrorStats { mean: sum / count as f64, max, psnr_db: 10.0 * (255.0 * 255.0 / mse).log10() }
}

/// Marks, per object, the rows no other row beats on both time and mean error.
fn mark_pareto(rows: &mut [Row]) {
    let points: Vec<(usize, f64, f64)> = rows.iter().map(|r| (r.shape as usize, r.ms, r.error.mean)).collect();
    rows.iter_mut().zip(mark_pareto_by(&points)).for_each(|(row, mark)| row.pareto = mark);
}

/// For each (group, time, error), whether no point of its group is both at least as fast and
/// at least as accurate, and better in one of the two.
pub fn mark_pareto_by(points: &[(usize, f64, f64)]) -> Vec<bool> {
    points
        .iter()
        .map(|&(group, ms, err)| !points.iter().any(|&(g, m, e)| g == group && m <= ms && e <= err && (m < ms || e < err)))
        .collect()
}

fn plot_points(rows: &[Row]) -> Vec<Point> {
    rows.iter()
        .map(|r| Point {
            x: r.ms,
            y: r.error.mean,
            series: SHADINGS.iter().position(|(_, s)| *s == r.shading).unwrap_or(0),
            group: usize::from(r.shape == Shape::Teapot),
            frontier: r.pareto,
            label: r.tessellation.split('x').next().unwrap_or("").to_string(),
        })
        .collect()
}

/// The plain-text table.
pub fn table(rows: &[Row]) -> String {
    let mut out = format!(
        "{:<7} {:<12} {:>9} {:<7} {:>9} {:>9} {:>8} {:>9}\n",
        "object", "tessellation", "triangles", "shading", "ms/frame", "mean err", "max err", "PSNR dB"
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{:<7} {:<12} {:>9} {:<7} {}",
            r.shape.name(),
            r.tessellation,
            r.triangles,
            r.shading,
            figures(r.ms, &r.error, r.pareto)
        );
    }
    out
}

/// A table row's figures: time, mean and max error, PSNR, and the frontier's star.
pub fn figures(ms: f64, error: &ErrorStats, pareto: bool) -> String {
    format!("{ms:>9.2} {:>9.3} {:>8.1} {:>9.2}{}", error.mean, error.max, error.psnr_db, if pareto { " *" } else { "" })
}

/// The README section: how it was measured, the table, the plot.
fn markdown(rows: &[Row], settings: &Settings, plot_path: &Path) -> String {
    let size = settings.size;
    let timing = how_timed(settings);
    let mut out = String::from("### Speed against accuracy (`glint tradeoff`)\n\n");
    let _ = write!(
        out,
        "A lit sphere and a lit Utah teapot, {size}x{size}, one directional light with a specular highlight, drawn by glint \
         in immediate mode (glNormal3f/glVertex3f quad strips, exact unit normals at the vertices) in GL_FLAT, GL_SMOOTH \
         (Gouraud) and GL_PHONG_WIN (per-pixel lighting). Time: a frame is glClear, the draw and glReadPixels; {timing}. \
         Error: per colour channel against an exact per-pixel evaluation of the same lighting equation in f64, over every \
         pixel either picture covers. The sphere's reference meets the true sphere analytically at each pixel centre. The \
         teapot's reference is seeded per pixel from a 96x96-per-patch tessellation rasterized in f64 and refined by Newton's \
         method onto the exact Bézier surface, with the exact patch normal there. A perfect 8-bit picture still has a mean \
         error of about 0.25 (PSNR about 59 dB). Sphere tessellations are slices x stacks; the teapot's are quads per patch \
         side over its 32 patches, chosen so each teapot row has as many triangles as the sphere row beside it. \
         **Bold** rows are on the Pareto frontier: no other row of the same object is both faster and more accurate.\n\n"
    );
    out.push_str("| object | tessellation | triangles | shading | ms/frame | mean error | max error | PSNR (dB) |\n");
    out.push_str("|---|---|---:|---|---:|---:|---:|---:|\n");
    for r in rows {
        let bold = |s: String| if r.pareto { format!("**{s}**") } else { s };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            bold(r.shape.name().to_string()),
            bold(r.tessellation.clone()),
            r.triangles,
            bold(r.shading.to_string()),
            bold(format!("{:.2}", r.ms)),
            bold(format!("{:.3}", r.error.mean)),
            format!("{:.1}", r.error.max),
            format!("{:.2}", r.error.psnr_db)
        );
    }
    let _ = write!(
        out,
        "\n![mean channel error against time per frame, log scales]({})\n\nIn the plot, colour is the shading model \
         (orange flat, blue smooth, green phong), discs are the sphere, triangles the teapot, and the lines join each \
         object's Pareto frontier (solid sphere, dashed teapot); the numbers are the tessellation.\n",
        plot_path.file_name().map_or_else(|| plot_path.display().to_string(), |n| n.to_string_lossy().into_owned())
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(shape: Shape, ms: f64, mean: f64) -> Row {
        Row { shape, tessellation: "8x4".into(), triangles: 64, shading: "flat", ms, error: ErrorStats { mean, max: 0.0, psnr_db: 0.0 }, pareto: false }
    }

    #[test]
    fn pareto_keeps_rows_nothing_beats_on_both_counts_per_object() {
        let mut rows = vec![row(Shape::Sphere, 1.0, 9.0), row(Shape::Sphere, 2.0, 3.0), row(Shape::Sphere, 3.0, 5.0), row(Shape::Teapot, 9.0, 9.0)];
        mark_pareto(&mut rows);
        let marks: Vec<bool> = rows.iter().map(|r| r.pareto).collect();
        assert_eq!(marks, [true, true, false, true]);
    }

    #[test]
    fn errors_count_pixels_either_image_covers() {
        // Pixel 0: background in both (ignored). Pixel 1: drawn 10 too bright in red.
        // Pixel 2: exact white but glint left it black.
        let frame = [0, 0, 0, 0, 138, 0, 0, 255, 0, 0, 0, 0];
        let half = glam::DVec3::new(128.0 / 255.0, 0.0, 0.0);
        let exact = vec![None, Some(half), Some(glam::DVec3::ONE)];
        let stats = compare(&frame, &exact);
        assert_eq!(stats.max, 255.0);
        assert!((stats.mean - (10.0 + 3.0 * 255.0) / 6.0).abs() < 1e-9);
    }
}
