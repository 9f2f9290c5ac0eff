//! `glint tradeoff --textures`: what each texture filter costs and how far it is from the
//! exact picture of a textured plane receding to the horizon.
//!
//! glint draws one quad, a floor out to the horizon, textured with a 256x256 image repeated
//! every two units (GL_REPLACE, so the picture is the texture alone), once per minification
//! filter. The reference is the same scene sampled 16x16 times in every pixel and box-filtered:
//! each sample's ray meets the plane exactly (f64) and reads the texture there by bilinear
//! interpolation of its base level, the texture as GL_LINEAR magnification shows it up close.
//! So near the viewer the reference is what GL_LINEAR draws, and towards the horizon, where a
//! pixel covers many texels, it is their average over the pixel's footprint: what mipmapping
//! approximates. The reference is computed a pixel at a time, so its memory is the final
//! image's whatever the sample count.

use super::plot::{self, Legend, Point};
use super::tradeoff::{error_stats, figures, mark_pareto_by, ErrorStats};
use crate::abi::gl;
use crate::gl::enums::*;
use crate::gl::types::*;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// One filter compared: a minification filter and, for the anisotropic rows, its
/// GL_TEXTURE_MAX_ANISOTROPY_EXT (1 is none).
pub struct FilterChoice {
    pub min: GLenum,
    pub anisotropy: f32,
    pub name: &'static str,
    pub short: &'static str,
}

const fn choice(min: GLenum, anisotropy: f32, name: &'static str, short: &'static str) -> FilterChoice {
    FilterChoice { min, anisotropy, name, short }
}

/// The filters compared; the magnification filter is GL_LINEAR but in the first row, where
/// both are GL_NEAREST (as a program that sets the one sets the other). Anisotropy applies to
/// GL_LINEAR_MIPMAP_LINEAR, the one filter under which softpipe (and so glint) uses it.
pub const FILTERS: [FilterChoice; 10] = [
    choice(GL_NEAREST, 1.0, "NEAREST", "N"),
    choice(GL_LINEAR, 1.0, "LINEAR", "L"),
    choice(GL_NEAREST_MIPMAP_NEAREST, 1.0, "NEAREST_MIPMAP_NEAREST", "NMN"),
    choice(GL_LINEAR_MIPMAP_NEAREST, 1.0, "LINEAR_MIPMAP_NEAREST", "LMN"),
    choice(GL_NEAREST_MIPMAP_LINEAR, 1.0, "NEAREST_MIPMAP_LINEAR", "NML"),
    choice(GL_LINEAR_MIPMAP_LINEAR, 1.0, "LINEAR_MIPMAP_LINEAR", "LML"),
    choice(GL_LINEAR_MIPMAP_LINEAR, 2.0, "ANISOTROPIC_2", "A2"),
    choice(GL_LINEAR_MIPMAP_LINEAR, 4.0, "ANISOTROPIC_4", "A4"),
    choice(GL_LINEAR_MIPMAP_LINEAR, 8.0, "ANISOTROPIC_8", "A8"),
    choice(GL_LINEAR_MIPMAP_LINEAR, 16.0, "ANISOTROPIC_16", "A16"),
];

/// The texture: TEXELS x TEXELS, repeated every PERIOD units of the floor.
const TEXELS: usize = 256;
const PERIOD: f64 = 2.0;
/// The floor: y = FLOOR_Y in eye space, |x| <= HALF_WIDTH, NEAR_EDGE <= -z <= FAR_EDGE (the
/// near edge below the view, the sides outside it, the far edge a hair under the horizon).
const FLOOR_Y: f64 = -1.0;
const HALF_WIDTH: f64 = 800.0;
const NEAR_EDGE: f64 = 0.5;
const FAR_EDGE: f64 = 1000.0;
/// glFrustum(-HX·NEAR, HX·NEAR, -HY·NEAR, HY·NEAR, NEAR, FAR): 4:3, a 45° vertical field.
const NEAR: f64 = 0.1;
const FAR: f64 = 2000.0;
const HY: f64 = 0.414_213_562_373_095_1;
const HX: f64 = HY * 4.0 / 3.0;
/// The clear colour, which the reference shows where no sample meets the floor.
const SKY: [f32; 4] = [0.55, 0.7, 0.9, 1.0];
/// Samples per pixel side in the reference.
const SUPERSAMPLES: usize = 16;

/// How much is rendered and timed.
#[derive(Clone, Copy)]
pub struct Settings {
    pub width: usize,
    pub height: usize,
    rounds: usize,
    frames: usize,
    min_ms: f64,
}

pub const FULL: Settings = Settings { width: 400, height: 300, rounds: 3, frames: 5, min_ms: 60.0 };
pub const QUICK: Settings = Settings { width: 160, height: 120, rounds: 1, frames: 2, min_ms: 5.0 };

/// One filter's figures.
#[derive(Clone, Debug)]
pub struct Row {
    pub filter: &'static str,
    pub short: &'static str,
    pub ms: f64,
    pub error: ErrorStats,
    pub pareto: bool,
}

/// Measures every filter; the report printed, with the plot and the README text written to
/// `out_dir`.
pub fn tradeoff(quick: bool, out_dir: &Path) -> Result<String, String> {
    let settings = if quick { QUICK } else { FULL };
    let rows = measure(&settings);
    std::fs::create_dir_all(out_dir).map_err(|e| format!("cannot create {}: {e}", out_dir.display()))?;
    let plot_path = out_dir.join("tradeoff_textures.png");
    plot::error_against_time(&plot_points(&rows), &LEGEND).save(&plot_path)?;
    let md_path = out_dir.join("tradeoff_textures.md");
    std::fs::write(&md_path, markdown(&rows, &settings, &plot_path)).map_err(|e| format!("cannot write {}: {e}", md_path.display()))?;
    Ok(format!(
        "glint tradeoff --textures: {}x{}; {}; error against a {SUPERSAMPLES}x{SUPERSAMPLES}-supersampled exact rendering\n\n{}\n* = on the Pareto frontier (no other filter is both faster and more accurate)\nplot: {}\nREADME text: {}\n",
        settings.width,
        settings.height,
        how_timed(&settings),
        table(&rows),
        plot_path.display(),
        md_path.display()
    ))
}

/// Every filter timed and compared with the reference.
pub fn measure(settings: &Settings) -> Vec<Row> {
    eprintln!("glint tradeoff: reference floor at {}x{}, {SUPERSAMPLES}x{SUPERSAMPLES} samples a pixel", settings.width, settings.height);
    let levels = mipmaps(&texture());
    let exact = reference(&levels[0], settings.width, settings.height);
    let mut times = vec![Vec::new(); FILTERS.len()];
    let mut errors = vec![ErrorStats::default(); FILTERS.len()];
    for round in 0..settings.rounds {
        eprintln!("glint tradeoff: timing round {} of {}", round + 1, settings.rounds);
        for (i, filter) in FILTERS.iter().enumerate() {
            let (ms, frame) = render(&levels, filter, settings);
            times[i].push(ms);
            if round == 0 {
                errors[i] = compare(&frame, &exact);
            }
        }
    }
    let mut rows: Vec<Row> = FILTERS
        .iter()
        .zip(times.iter().zip(errors))
        .map(|(filter, (t, error))| Row { filter: filter.name, short: filter.short, ms: super::bench::median(t), error, pareto: false })
        .collect();
    let marks = mark_pareto_by(&rows.iter().map(|r| (0, r.ms, r.error.mean)).collect::<Vec<_>>());
    rows.iter_mut().zip(marks).for_each(|(row, mark)| row.pareto = mark);
    rows
}

fn how_timed(settings: &Settings) -> String {
    format!(
        "ms/frame is the median over {} interleaved round(s) of all filters, each round's figure the median of at least {} frames and {} ms after a warm-up frame",
        settings.rounds, settings.frames, settings.min_ms
    )
}

/// A level: its side and RGB texels, row by row from the bottom.
pub struct Level {
    side: usize,
    texels: Vec<[u8; 3]>,
}

/// The base level: a checkerboard of 32-texel squares in two colours, each square crossed by
/// thin dark lines, so that it holds detail at every scale a mipmap level removes.
fn texture() -> Level {
    let texel = |i: usize| {
        let (x, y) = (i % TEXELS, i / TEXELS);
        let light = (x / 32 + y / 32) % 2 == 0;
        let line = x % 16 == 0 || y % 16 == 0;
        match (light, line) {
            (_, true) => [30, 30, 40],
            (true, false) => [235, 220, 180],
            (false, false) => [170, 40, 50],
        }
    };
    Level { side: TEXELS, texels: (0..TEXELS * TEXELS).map(texel).collect() }
}

/// The mipmap levels down to 1x1, each texel the rounded mean of the four under it (what
/// gluBuild2DMipmaps makes of a power-of-two image).
fn mipmaps(base: &Level) -> Vec<Level> {
    let mut levels = vec![Level { side: base.side, texels: base.texels.clone() }];
    while levels.last().is_some_and(|l| l.side > 1) {
        let above = levels.last().expect("a level");
        let side = above.side / 2;
        let at = |x: usize, y: usize| above.texels[y * above.side + x];
        let texel = |i: usize| {
            let (x, y) = (2 * (i % side), 2 * (i / side));
            let four = [at(x, y), at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)];
            std::array::from_fn(|c| ((four.iter().map(|t| u32::from(t[c])).sum::<u32>() + 2) / 4) as u8)
        };
        levels.push(Level { side, texels: (0..side * side).map(texel).collect() });
    }
    levels
}

/// The base level read by bilinear interpolation, repeated, at texture coordinates (s, t):
/// GL_LINEAR's formula in f64.
fn bilinear(level: &Level, s: f64, t: f64) -> [f64; 3] {
    let n = level.side as f64;
    let (u, v) = (s * n - 0.5, t * n - 0.5);
    let (fu, fv) = (u.floor(), v.floor());
    let (a, b) = (u - fu, v - fv);
    let wrap = |i: f64| (i as i64).rem_euclid(level.side as i64) as usize;
    let (x0, y0) = (wrap(fu), wrap(fv));
    let (x1, y1) = ((x0 + 1) % level.side, (y0 + 1) % level.side);
    let at = |x: usize, y: usize| level.texels[y * level.side + x].map(|c| f64::from(c) / 255.0);
    let (t00, t10, t01, t11) = (at(x0, y0), at(x1, y0), at(x0, y1), at(x1, y1));
    std::array::from_fn(|c| (1.0 - b) * ((1.0 - a) * t00[c] + a * t10[c]) + b * ((1.0 - a) * t01[c] + a * t11[c]))
}

/// Where the ray through window point (x, y) (y up, in a width x height viewport) meets the
/// floor, as texture coordinates; None when it misses.
fn floor_texcoords(x: f64, y: f64, width: usize, height: usize) -> Option<(f64, f64)> {
    let dir = [(2.0 * x / width as f64 - 1.0) * HX, (2.0 * y / height as f64 - 1.0) * HY, -1.0];
    if dir[1] >= 0.0 {
        return None;
    }
    let distance = FLOOR_Y / dir[1];
    let (px, pz) = (dir[0] * distance, dir[2] * distance);
    (px.abs() <= HALF_WIDTH && (NEAR_EDGE..=FAR_EDGE).contains(&-pz) && -pz <= FAR).then(|| (px / PERIOD, -pz / PERIOD))
}

/// The reference: per pixel (bottom row first) the mean colour of its samples and whether any
/// of them met the floor.
pub type Reference = Vec<([f64; 3], bool)>;

fn reference(base: &Level, width: usize, height: usize) -> Reference {
    let n = SUPERSAMPLES;
    let sky = SKY.map(f64::from);
    let mut image = Vec::with_capacity(width * height);
    for py in 0..height {
        for px in 0..width {
            let (mut sum, mut hit) = ([0.0; 3], false);
            for j in 0..n {
                for i in 0..n {
                    let (x, y) = (px as f64 + (i as f64 + 0.5) / n as f64, py as f64 + (j as f64 + 0.5) / n as f64);
                    let colour = match floor_texcoords(x, y, width, height) {
                        Some((s, t)) => {
                            hit = true;
                            bilinear(base, s, t)
                        }
                        None => [sky[0], sky[1], sky[2]],
                    };
                    (0..3).for_each(|c| sum[c] += colour[c]);
                }
            }
            image.push((sum.map(|c| c / (n * n) as f64), hit));
        }
    }
    image
}

/// Draws the floor with `filter` in a fresh glint context; the median frame time in ms and
/// the last frame's RGBA bytes (bottom row first).
fn render(levels: &[Level], filter: &FilterChoice, settings: &Settings) -> (f64, Vec<u8>) {
    let (width, height) = (settings.width, settings.height);
    crate::abi::dispatch::make_current(Some(crate::context::Context::new(width, height)));
    let mut rgba = vec![0u8; width * height * 4];
    // SAFETY: pointers to live arrays of the sizes GL reads and writes.
    unsafe {
        gl::glViewport(0, 0, width as GLsizei, height as GLsizei);
        gl::glMatrixMode(GL_PROJECTION);
        gl::glLoadIdentity();
        gl::glFrustum(-HX * NEAR, HX * NEAR, -HY * NEAR, HY * NEAR, NEAR, FAR);
        gl::glMatrixMode(GL_MODELVIEW);
        gl::glLoadIdentity();
        gl::glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        for (level, image) in levels.iter().enumerate() {
            let side = image.side as GLsizei;
            gl::glTexImage2D(GL_TEXTURE_2D, level as GLint, GL_RGB as GLint, side, side, 0, GL_RGB, GL_UNSIGNED_BYTE, image.texels.as_ptr().cast());
        }
        gl::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter.min as GLint);
        gl::glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, filter.anisotropy);
        let magnification = if filter.min == GL_NEAREST { GL_NEAREST } else { GL_LINEAR };
        gl::glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magnification as GLint);
        gl::glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE as GLint);
        gl::glEnable(GL_TEXTURE_2D);
        gl::glClearColor(SKY[0], SKY[1], SKY[2], SKY[3]);
    }
    let mut times = Vec::with_capacity(settings.frames + 1);
    let started_all = Instant::now();
    while times.len() <= settings.frames || started_all.elapsed().as_secs_f64() * 1000.0 < settings.min_ms {
        let started = Instant::now();
        // SAFETY: as above.
        unsafe {
            gl::glClear(GL_COLOR_BUFFER_BIT);
            draw_floor();
            gl::glReadPixels(0, 0, width as GLsizei, height as GLsizei, GL_RGBA, GL_UNSIGNED_BYTE, rgba.as_mut_ptr().cast());
        }
        times.push(started.elapsed().as_secs_f64() * 1000.0);
    }
    times.remove(0);
    crate::abi::dispatch::make_current(None);
    (super::bench::median(&times), rgba)
}

/// The floor as one quad, its texture coordinates the plane's x and -z over the period.
unsafe fn draw_floor() {
    gl::glBegin(GL_QUADS);
    for (x, z) in [(-HALF_WIDTH, -NEAR_EDGE), (HALF_WIDTH, -NEAR_EDGE), (HALF_WIDTH, -FAR_EDGE), (-HALF_WIDTH, -FAR_EDGE)] {
        gl::glTexCoord2f((x / PERIOD) as f32, (-z / PERIOD) as f32);
        gl::glVertex3f(x as f32, FLOOR_Y as f32, z as f32);
    }
    gl::glEnd();
}

/// Channel errors of glint's frame against the reference, over the pixels the floor covers
/// in the reference (elsewhere both show the clear colour).
pub fn compare(frame: &[u8], exact: &Reference) -> ErrorStats {
    error_stats(frame.chunks_exact(4).zip(exact).filter(|(_, (_, hit))| *hit).map(|(pixel, (want, _))| (pixel, *want)))
}

const SERIES: [&str; 10] = [
    "NEAREST",
    "LINEAR",
    "NEAREST MIP NEAREST",
    "LINEAR MIP NEAREST",
    "NEAREST MIP LINEAR",
    "LINEAR MIP LINEAR",
    "ANISOTROPIC 2",
    "ANISOTROPIC 4",
    "ANISOTROPIC 8",
    "ANISOTROPIC 16",
];

const LEGEND: Legend = Legend { title: "GLINT TRADEOFF --TEXTURES: ERROR AGAINST TIME (LOG-LOG)", series: &SERIES, groups: &[], frontiers: &["PARETO"] };

fn plot_points(rows: &[Row]) -> Vec<Point> {
    rows.iter()
        .enumerate()
        .map(|(i, r)| Point { x: r.ms, y: r.error.mean, series: i, group: 0, frontier: r.pareto, label: r.short.to_string() })
        .collect()
}

/// The plain-text table.
pub fn table(rows: &[Row]) -> String {
    let mut out = format!("{:<22} {:>9} {:>9} {:>8} {:>9}\n", "filter", "ms/frame", "mean err", "max err", "PSNR dB");
    for r in rows {
        let _ = writeln!(out, "{:<22} {}", r.filter, figures(r.ms, &r.error, r.pareto));
    }
    out
}

/// A row's name in the README: a GL filter's own name, or the anisotropy it adds.
fn row_name(filter: &str) -> String {
    match filter.strip_prefix("ANISOTROPIC_") {
        Some(n) => format!("GL_LINEAR_MIPMAP_LINEAR, anisotropy {n}"),
        None => format!("GL_{filter}"),
    }
}

/// The README section: how it was measured, the table, the plot.
fn markdown(rows: &[Row], settings: &Settings, plot_path: &Path) -> String {
    let mut out = String::from("### Texture filters: speed against accuracy (`glint tradeoff --textures`)\n\n");
    let _ = write!(
        out,
        "A floor receding to the horizon, {}x{}, one quad textured with a 256x256 checkerboard (GL_REPLACE) repeated every \
         two units out to 1000 units away, drawn by glint with each minification filter (magnification GL_LINEAR, GL_NEAREST \
         in the GL_NEAREST row) and with GL_LINEAR_MIPMAP_LINEAR at GL_TEXTURE_MAX_ANISOTROPY_EXT 2, 4, 8 and 16; the mipmap levels are 2x2 means, as gluBuild2DMipmaps makes them. Time: a frame is glClear, \
         the quad and glReadPixels; {}. Error: per colour channel, over the pixels the floor covers, against the same scene \
         sampled {SUPERSAMPLES}x{SUPERSAMPLES} times a pixel (each sample's ray meeting the plane exactly, the base level read \
         bilinearly) and box-filtered. **Bold** rows are on the Pareto frontier: no other filter is both faster and more \
         accurate.\n\n",
        settings.width,
        settings.height,
        how_timed(settings)
    );
    out.push_str("| filter | ms/frame | mean error | max error | PSNR (dB) |\n|---|---:|---:|---:|---:|\n");
    for r in rows {
        let bold = |s: String| if r.pareto { format!("**{s}**") } else { s };
        let _ = writeln!(
            out,
            "| {} | {} | {} | {:.1} | {:.2} |",
            bold(row_name(r.filter)),
            bold(format!("{:.2}", r.ms)),
            bold(format!("{:.3}", r.error.mean)),
            r.error.max,
            r.error.psnr_db
        );
    }
    let _ = write!(
        out,
        "\n![mean channel error against time per frame, log scales]({})\n\nIn the plot, colour is the filter; the labels \
         are its initials (LML: GL_LINEAR_MIPMAP_LINEAR; A4: that with anisotropy 4) and the line joins the Pareto frontier.\n",
        plot_path.file_name().map_or_else(|| plot_path.display().to_string(), |n| n.to_string_lossy().into_owned())
    );
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mipmaps_halve_down_to_one_texel_and_average() {
        let levels = mipmaps(&texture());
        assert_eq!(levels.iter().map(|l| l.side).collect::<Vec<_>>(), [256, 128, 64, 32, 16, 8, 4, 2, 1]);
        // The 1x1 level is the rounded mean of a mean of ...: between the two square colours.
        let last = levels.last().unwrap().texels[0];
        assert!(last[0] > 100 && last[0] < 235, "{last:?}");
    }

    #[test]
    fn rays_meet_the_floor_below_the_horizon_only() {
        let (w, h) = (160, 120);
        assert!(floor_texcoords(80.0, 100.0, w, h).is_none(), "above the horizon");
        let (s, t) = floor_texcoords(80.0, 0.5, w, h).expect("the bottom row sees the floor");
        assert!(s.abs() < 0.1 && t > 1.0, "{s} {t}");
        // At the horizon's foot the floor is far away: t grows without bound.
        let (_, far) = floor_texcoords(80.0, 59.5, w, h).expect("just below the horizon");
        assert!(far > 100.0, "{far}");
    }

    #[test]
    fn bilinear_is_exact_at_texel_centres_and_repeats() {
        let base = texture();
        let centre = |x: usize, y: usize| ((x as f64 + 0.5) / 256.0, (y as f64 + 0.5) / 256.0);
        let (s, t) = centre(40, 3);
        let want = base.texels[3 * 256 + 40].map(|c| f64::from(c) / 255.0);
        assert_eq!(bilinear(&base, s, t), want);
        assert_eq!(bilinear(&base, s + 3.0, t - 2.0), want);
    }
}
