//! glint and softpipe against the exact answer, where one exists.
//!
//! The extreme_lit_* programs of c_tests/ (extreme_lighting, extreme_normals,
//! extreme_float_overflow) draw lit spheres as one point per pixel and print every panel's
//! light, material and normal handling (see c_tests/extreme_lit_panels.h). This test runs each
//! under glint and under OSMesa softpipe, evaluates GL's lighting equation (OpenGL 1.5 section
//! 2.14.1) in f64 for every pixel from the printed parameters, and compares both frames with
//! that exact frame, panel by panel. The inputs the equation sees are the f32 values the C
//! program passes (normals and positions are rounded to f32 as glNormal3f/glVertex3f do); what
//! is exact is everything after.
//!
//! Asserted: on every panel where GL defines the answer, glint is at least as close to it as
//! softpipe (no more pixels off by more than 1, and no larger worst error). The figures are
//! printed and written to target/extremes_exact/results.txt.

mod common;

use glint::cli::diff::run_with_timeout;
use glint::image::RgbaImage;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

const PROGRAMS: &[&str] = &["extreme_lighting", "extreme_normals", "extreme_float_overflow"];
const TIMEOUT: Duration = Duration::from_secs(120);

/// Panels where GL does not define the result, with the reason: compared with softpipe only.
const UNDEFINED: &[(&str, &str)] = &[
    ("attenuation_all_0", "1 / (0 + 0 d + 0 d^2) is a division by zero"),
    ("zero_normal_normalize", "a zero normal has no direction to normalize to"),
    ("singular_modelview", "a singular modelview has no inverse transpose"),
    ("singular_modelview_normalize", "a singular modelview has no inverse transpose"),
];

/// The clear colour of the programs (0.2 grey), as a byte.
const BACKGROUND: [u8; 4] = [51, 51, 51, 255];

type V3 = [f64; 3];
type V4 = [f64; 4];

/// One `panel` line of the program's stdout (fields in the order extreme_lit_panels.h prints).
#[derive(Debug)]
struct Panel {
    name: String,
    x0: u32,
    y0: u32,
    size: u32,
    radius: f64,
    light_ambient: V4,
    light_diffuse: V4,
    light_specular: V4,
    light_position: V4,
    spot_direction: V3,
    spot_exponent: f64,
    spot_cutoff: f64,
    attenuation: V3,
    mat_ambient: V4,
    mat_diffuse: V4,
    mat_specular: V4,
    mat_emission: V4,
    shininess: f64,
    model_ambient: V4,
    normal_scale: f64,
    normalize: bool,
    z_scale: f64,
}

fn parse_panel(line: &str) -> Option<Panel> {
    let mut words = line.split_whitespace();
    if words.next()? != "panel" {
        return None;
    }
    let name = words.next()?.to_string();
    let mut next = || -> Option<f64> { words.next()?.parse::<f64>().ok() };
    // Printed with %.9g from floats: parsing as f32 gives back the very value the program used.
    let mut float = || next().map(|v| v as f32 as f64);
    let v4 = |f: &mut dyn FnMut() -> Option<f64>| Some([f()?, f()?, f()?, f()?]);
    let (x0, y0, size, radius) = (float()? as u32, float()? as u32, float()? as u32, float()?);
    Some(Panel {
        name,
        x0,
        y0,
        size,
        radius,
        light_ambient: v4(&mut float)?,
        light_diffuse: v4(&mut float)?,
        light_specular: v4(&mut float)?,
        light_position: v4(&mut float)?,
        spot_direction: [float()?, float()?, float()?],
        spot_exponent: float()?,
        spot_cutoff: float()?,
        attenuation: [float()?, float()?, float()?],
        mat_ambient: v4(&mut float)?,
        mat_diffuse: v4(&mut float)?,
        mat_specular: v4(&mut float)?,
        mat_emission: v4(&mut float)?,
        shininess: float()?,
        model_ambient: v4(&mut float)?,
        normal_scale: float()?,
        normalize: float()? != 0.0,
        z_scale: float()?,
    })
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn unit(v: V3) -> V3 {
    let len = dot(v, v).sqrt();
    [v[0] / len, v[1] / len, v[2] / len]
}

/// `factor * colour` where a zero colour gives 0 whatever the factor: the exact value of a
/// term like (n.h)^s * 0, which f64 too would make infinity times zero (NaN) for a 1e30 normal.
fn scaled(factor: f64, colour: f64) -> f64 {
    if colour == 0.0 { 0.0 } else { factor * colour }
}

impl Panel {
    /// The eye-space normal GL lights with at the sphere point (dx, dy, z): the program's f32
    /// normal through the inverse transpose of glScalef(1, 1, s), normalized when asked.
    fn eye_normal(&self, dx: f64, dy: f64, z: f64) -> V3 {
        let r = self.radius;
        let object = [dx / r * self.normal_scale, dy / r * self.normal_scale, z / r * self.normal_scale].map(|c| c as f32 as f64);
        let eye = [object[0], object[1], object[2] / self.z_scale];
        if self.normalize { unit(eye) } else { eye }
    }

    /// The eye-space position of that point: the program divides z by the scale the modelview
    /// multiplies it with again (a zero scale flattens it to 0).
    fn eye_position(&self, x: f64, y: f64, z: f64) -> V3 {
        let object_z = if self.z_scale != 0.0 { (z / self.z_scale) as f32 as f64 } else { z as f32 as f64 };
        [x as f32 as f64, y as f32 as f64, object_z * self.z_scale]
    }

    /// GL's lighting equation for one light, the infinite viewer and the front material.
    fn lit(&self, position: V3, n: V3) -> V4 {
        let p = self.light_position;
        let (to_light, attenuation) = if p[3] == 0.0 {
            (unit([p[0], p[1], p[2]]), 1.0)
        } else {
            let v = sub([p[0] / p[3], p[1] / p[3], p[2] / p[3]], position);
            let d = dot(v, v).sqrt();
            let [kc, kl, kq] = self.attenuation;
            (unit(v), 1.0 / (kc + kl * d + kq * d * d))
        };
        let spot = self.spot_factor(to_light);
        let n_dot_l = dot(n, to_light);
        let half = unit([to_light[0], to_light[1], to_light[2] + 1.0]);
        // The specular term needs the light to reach the front of the surface (n.L > 0), as
        // the LIT of every implementation; 0^0 = 1 makes shininess 0 light the whole front.
        let specular = if n_dot_l > 0.0 { dot(n, half).max(0.0).powf(self.shininess) } else { 0.0 };
        let mut c = [0.0; 4];
        for i in 0..3 {
            let ambient = self.light_ambient[i] * self.mat_ambient[i];
            let diffuse = scaled(n_dot_l.max(0.0), self.light_diffuse[i] * self.mat_diffuse[i]);
            let shine = scaled(specular, self.light_specular[i] * self.mat_specular[i]);
            let scene = self.mat_emission[i] + self.model_ambient[i] * self.mat_ambient[i];
            c[i] = scene + attenuation * spot * (ambient + diffuse + shine);
        }
        c[3] = self.mat_diffuse[3];
        c
    }

    fn spot_factor(&self, to_light: V3) -> f64 {
        if self.spot_cutoff == 180.0 {
            return 1.0;
        }
        let cos_angle = -dot(to_light, unit(self.spot_direction));
        if cos_angle < self.spot_cutoff.to_radians().cos() {
            0.0
        } else {
            cos_angle.max(0.0).powf(self.spot_exponent)
        }
    }

    /// The exact byte colour of window pixel (x, y) (bottom-up) of this panel.
    fn exact_pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let half = self.size as f64 / 2.0;
        let (cx, cy) = (self.x0 as f64 + half, self.y0 as f64 + half);
        let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
        let (dx, dy) = (px - cx, py - cy);
        let h2 = self.radius * self.radius - dx * dx - dy * dy;
        if h2 <= 0.0 {
            return BACKGROUND;
        }
        let z = h2.sqrt();
        let c = self.lit(self.eye_position(px, py, z), self.eye_normal(dx, dy, z));
        c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
    }

    fn undefined_because(&self) -> Option<&'static str> {
        UNDEFINED.iter().find(|(name, _)| *name == self.name).map(|(_, why)| *why)
    }
}

/// How far one frame is from another over one panel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Distance {
    off_by_more_than_1: usize,
    max: u8,
}

fn distance(a: &RgbaImage, b: &RgbaImage, panel: &Panel) -> Distance {
    let mut d = Distance::default();
    let height = a.height();
    for y in panel.y0..panel.y0 + panel.size {
        for x in panel.x0..panel.x0 + panel.size {
            let (pa, pb) = (a.pixel(x, height - 1 - y), b.pixel(x, height - 1 - y));
            let worst = pa.iter().zip(&pb).map(|(p, q)| p.abs_diff(*q)).max().unwrap_or(0);
            d.max = d.max.max(worst);
            if worst > 1 {
                d.off_by_more_than_1 += 1;
            }
        }
    }
    d
}

fn results_dir() -> PathBuf {
    common::cargo_output_dir().parent().expect("target dir").join("extremes_exact")
}

fn glint_exe() -> &'static Path {
    Path::new(env!("CARGO_BIN_EXE_glint"))
}

fn run(command: &mut Command, what: &str) -> String {
    let out = results_dir().join(format!("{what}.stdout"));
    let file = std::fs::File::create(&out).expect("stdout file");
    command.stdin(Stdio::null()).stdout(file).stderr(Stdio::null());
    let status = run_with_timeout(command, TIMEOUT).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(status.success(), "{what} failed: {status}");
    std::fs::read_to_string(out).unwrap_or_default()
}

/// Builds NAME.c and renders it with both backends: (panels, glint frame, softpipe frame).
fn render(name: &str) -> (Vec<Panel>, RgbaImage, RgbaImage) {
    let dir = results_dir();
    let exe = dir.join(name);
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("c_tests").join(format!("{name}.c"));
    run(Command::new(glint_exe()).arg("cc").arg(&source).arg("-o").arg(&exe), &format!("{name}.build"));
    let mut frames = Vec::new();
    let mut stdout = String::new();
    for (backend, driver) in [("glint", None), ("osmesa", Some("softpipe"))] {
        let png = dir.join(format!("{name}.{backend}.png"));
        let mut command = Command::new(glint_exe());
        command.args(["run", "--backend", backend, "--out"]).arg(&png);
        if let Some(driver) = driver {
            command.args(["--driver", driver]);
        }
        command.arg("--").arg(&exe);
        stdout = run(&mut command, &format!("{name}.{backend}"));
        frames.push(RgbaImage::load(&png).unwrap_or_else(|e| panic!("{name} {backend}: {e}")));
    }
    let panels: Vec<Panel> = stdout.lines().filter_map(parse_panel).collect();
    assert!(!panels.is_empty(), "{name} printed no panels");
    let softpipe = frames.pop().expect("two frames");
    let glint = frames.pop().expect("two frames");
    (panels, glint, softpipe)
}

fn exact_frame(panels: &[Panel], width: u32, height: u32) -> RgbaImage {
    let mut image = RgbaImage::new(width, height);
    for y in 0..height {
        for x in 0..width {
            image.set_pixel(x, height - 1 - y, BACKGROUND);
        }
    }
    for p in panels {
        for y in p.y0..p.y0 + p.size {
            for x in p.x0..p.x0 + p.size {
                image.set_pixel(x, height - 1 - y, p.exact_pixel(x, y));
            }
        }
    }
    image
}

fn figures(d: Distance) -> String {
    format!("{:>5} {:>4}", d.off_by_more_than_1, d.max)
}

#[test]
fn glint_is_at_least_as_close_to_exact_as_softpipe() {
    common::library();
    std::fs::create_dir_all(results_dir()).expect("results dir");
    let mut table = format!(
        "{:<27} {:<34} {:>10} {:>10} {:>10}  (pixels off by >1, max difference)\n",
        "program", "panel", "glint-sp", "glint-ex", "sp-ex"
    );
    let mut failures = Vec::new();
    for name in PROGRAMS {
        let (panels, glint, softpipe) = render(name);
        let exact = exact_frame(&panels, glint.width(), glint.height());
        exact.save(&results_dir().join(format!("{name}.exact.png"))).expect("save exact frame");
        for panel in &panels {
            let vs_softpipe = distance(&glint, &softpipe, panel);
            let (glint_exact, softpipe_exact) = (distance(&glint, &exact, panel), distance(&softpipe, &exact, panel));
            let exact_figures = match panel.undefined_because() {
                Some(why) => format!("{:>10} {:>10}  undefined: {why}", "-", "-"),
                None => {
                    let closer = glint_exact.off_by_more_than_1 <= softpipe_exact.off_by_more_than_1
                        && glint_exact.max <= softpipe_exact.max.max(1);
                    if !closer {
                        failures.push(format!("{name} {}: glint {glint_exact:?}, softpipe {softpipe_exact:?}", panel.name));
                    }
                    format!("{:>10} {:>10}", figures(glint_exact), figures(softpipe_exact))
                }
            };
            table += &format!("{:<27} {:<34} {:>10} {exact_figures}\n", name, panel.name, figures(vs_softpipe));
        }
    }
    let _ = std::io::stdout().write_all(format!("\n{table}").as_bytes());
    let _ = std::fs::write(results_dir().join("results.txt"), &table);
    assert!(failures.is_empty(), "glint is further from the exact answer than softpipe:\n{}", failures.join("\n"));
}
