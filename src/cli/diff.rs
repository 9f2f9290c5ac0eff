//! `glint diff`: render one program with glint and with OSMesa, and compare the frames.
//!
//! ```text
//! glint diff [--driver softpipe|llvmpipe] [--out-dir DIR] [--max-off1 P] [--max-off8 P]
//!            [--timeout SECS] [--json] -- PROG ARGS...
//! glint diff [--out-dir DIR] [--max-off1 P] [--max-off8 P] [--json] A.png B.png
//! ```
//!
//! The program is run twice by the glint executable itself (`glint run --backend glint` and
//! `glint run --backend osmesa --driver D`), writing DIR/glint.png and DIR/osmesa.png, each
//! run's stdout and stderr to DIR/<backend>.stdout and .stderr, and the heat map to
//! DIR/heat.png (colours: see [`crate::image::diff`]). One summary line goes to stdout:
//!
//! ```text
//! identical 99.71%  within1 99.98%  beyond8 0.00%  max 3  PSNR 58.2 dB  (glint vs osmesa softpipe, 640x480)
//! ```
//!
//! Exit status: 0 within tolerance, 1 beyond it, 2 when a side could not render, the images
//! differ in size, or the command line is wrong. `--max-off1 P` is the largest percentage of
//! pixels that may be off by more than 1, `--max-off8 P` the same for more than 8 (both 0.1).

use crate::image::diff::{compare, heat_map, Comparison, Tolerance};
use crate::image::RgbaImage;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// Exit status: the images agree within the tolerance.
pub const EXIT_WITHIN: i32 = 0;
/// Exit status: the images differ beyond the tolerance.
pub const EXIT_BEYOND: i32 = 1;
/// Exit status: nothing to compare (a side failed, sizes differ, bad arguments).
pub const EXIT_ERROR: i32 = 2;

const DEFAULT_OUT_DIR: &str = "glint-diff";
const DEFAULT_DRIVER: &str = "softpipe";
const DEFAULT_TIMEOUT_SECS: u64 = 300;

/// Runs `glint diff` with the arguments that follow `diff`; returns the exit status.
pub fn main_diff(args: &[String]) -> i32 {
    match std::env::current_exe() {
        Ok(glint_exe) => diff_with(args, &glint_exe),
        Err(error) => {
            eprintln!("glint diff: cannot find the glint executable: {error}");
            EXIT_ERROR
        }
    }
}

/// `main_diff`, rendering through `glint_exe run`.
fn diff_with(args: &[String], glint_exe: &Path) -> i32 {
    let options = match DiffOptions::parse(args) {
        Ok(options) => options,
        Err(error) => {
            eprintln!("glint diff: {error}\n{}", super::help::usage("diff"));
            return EXIT_ERROR;
        }
    };
    match run_diff(&options, glint_exe) {
        Ok(outcome) => {
            println!("{}", outcome.report(&options));
            if outcome.comparison.is_within(&options.tolerance) {
                EXIT_WITHIN
            } else {
                EXIT_BEYOND
            }
        }
        Err(error) => {
            if options.json {
                println!("{{\"status\": \"error\", \"error\": {}}}", json_string(&error));
            }
            eprintln!("glint diff: {error}");
            EXIT_ERROR
        }
    }
}

/// What to compare.
#[derive(Clone, Debug, PartialEq)]
enum DiffInput {
    /// Two image files: the one under test, then the reference.
    Images(PathBuf, PathBuf),
    /// A program (and its arguments) to render with both backends.
    Program(Vec<String>),
}

#[derive(Clone, Debug, PartialEq)]
struct DiffOptions {
    driver: String,
    out_dir: PathBuf,
    tolerance: Tolerance,
    timeout: Duration,
    json: bool,
    input: DiffInput,
}

impl DiffOptions {
    fn parse(args: &[String]) -> Result<DiffOptions, String> {
        let mut options = DiffOptions {
            driver: DEFAULT_DRIVER.to_string(),
            out_dir: PathBuf::from(DEFAULT_OUT_DIR),
            tolerance: Tolerance::default(),
            timeout: Duration::from_secs(DEFAULT_TIMEOUT_SECS),
            json: false,
            input: DiffInput::Images(PathBuf::new(), PathBuf::new()),
        };
        let mut positional = Vec::new();
        let mut rest = args.iter();
        while let Some(arg) = rest.next() {
            if arg == "--" {
                let program: Vec<String> = rest.cloned().collect();
                if program.is_empty() {
                    return Err("no program after --".to_string());
                }
                options.input = DiffInput::Program(program);
                return options.with_no_images(&positional);
            }
            let (flag, inline_value) = match arg.split_once('=') {
                Some((flag, value)) if flag.starts_with("--") => (flag, Some(value.to_string())),
                _ => (arg.as_str(), None),
            };
            let mut value = || inline_value.clone().or_else(|| rest.next().cloned()).ok_or(format!("{flag} needs a value"));
            match flag {
                "--driver" => options.driver = parse_driver(&value()?)?,
                "--out-dir" => options.out_dir = PathBuf::from(value()?),
                "--max-off1" => options.tolerance.max_beyond1_pct = parse_percent(flag, &value()?)?,
                "--max-off8" => options.tolerance.max_beyond8_pct = parse_percent(flag, &value()?)?,
                "--timeout" => options.timeout = Duration::from_secs(parse_seconds(&value()?)?),
                "--json" => options.json = true,
                _ if flag.starts_with('-') && flag.len() > 1 => return Err(format!("unknown option {flag}")),
                _ => positional.push(arg.clone()),
            }
        }
        match positional.as_slice() {
            [a, b] => {
                options.input = DiffInput::Images(PathBuf::from(a), PathBuf::from(b));
                Ok(options)
            }
            _ => Err("give a program after --, or two image files".to_string()),
        }
    }

    fn with_no_images(self, positional: &[String]) -> Result<DiffOptions, String> {
        match positional.first() {
            Some(extra) => Err(format!("unexpected {extra:?} before --")),
            None => Ok(self),
        }
    }
}

fn parse_driver(driver: &str) -> Result<String, String> {
    match driver {
        "softpipe" | "llvmpipe" => Ok(driver.to_string()),
        _ => Err(format!("--driver {driver}: use softpipe or llvmpipe")),
    }
}

fn parse_percent(flag: &str, text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(p) if (0.0..=100.0).contains(&p) => Ok(p),
        _ => Err(format!("{flag} {text}: give a percentage between 0 and 100")),
    }
}

fn parse_seconds(text: &str) -> Result<u64, String> {
    match text.parse::<u64>() {
        Ok(s) if s > 0 => Ok(s),
        _ => Err(format!("--timeout {text}: give a whole number of seconds")),
    }
}

/// A finished comparison and where its files are.
struct Outcome {
    comparison: Comparison,
    /// What was compared with what, e.g. "glint vs osmesa softpipe".
    label: String,
    glint_image: PathBuf,
    reference_image: PathBuf,
    heat_map: PathBuf,
}

fn run_diff(options: &DiffOptions, glint_exe: &Path) -> Result<Outcome, String> {
    std::fs::create_dir_all(&options.out_dir)
        .map_err(|e| format!("cannot create {}: {}", options.out_dir.display(), e))?;
    let (glint_image, reference_image, label) = match &options.input {
        DiffInput::Images(a, b) => (a.clone(), b.clone(), format!("{} vs {}", a.display(), b.display())),
        DiffInput::Program(program) => render_both(glint_exe, program, options)?,
    };
    let glint = RgbaImage::load(&glint_image)?;
    let reference = RgbaImage::load(&reference_image)?;
    let comparison = compare(&glint, &reference)?;
    let heat_map_path = options.out_dir.join("heat.png");
    heat_map(&glint, &reference)?.save(&heat_map_path)?;
    Ok(Outcome { comparison, label, glint_image, reference_image, heat_map: heat_map_path })
}

/// Renders `program` with glint and with OSMesa; returns both image paths and the label.
fn render_both(
    glint_exe: &Path,
    program: &[String],
    options: &DiffOptions,
) -> Result<(PathBuf, PathBuf, String), String> {
    let glint = Render { backend: "glint", driver: None };
    let osmesa = Render { backend: "osmesa", driver: Some(&options.driver) };
    // Both sides run even when the first fails: knowing whether the reference fails too tells
    // a glint bug from a broken program.
    let results = [glint, osmesa].map(|side| side.run(glint_exe, program, options));
    let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
    if !failures.is_empty() {
        return Err(failures.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("; "));
    }
    let [glint_image, reference_image] = results.map(|r| r.unwrap_or_default());
    Ok((glint_image, reference_image, format!("glint vs osmesa {}", options.driver)))
}

/// One `glint run` of the program.
struct Render<'a> {
    backend: &'static str,
    driver: Option<&'a str>,
}

impl Render<'_> {
    fn name(&self) -> String {
        match self.driver {
            Some(driver) => format!("{} {}", self.backend, driver),
            None => self.backend.to_string(),
        }
    }

    /// Runs `glint run` for this side; returns the image it wrote.
    fn run(&self, glint_exe: &Path, program: &[String], options: &DiffOptions) -> Result<PathBuf, String> {
        let image = options.out_dir.join(format!("{}.png", self.backend));
        // A stale image from an earlier diff must never stand in for a failed render.
        let _ = std::fs::remove_file(&image);
        let stdout_path = options.out_dir.join(format!("{}.stdout", self.backend));
        let stderr_path = options.out_dir.join(format!("{}.stderr", self.backend));
        let mut command = Command::new(glint_exe);
        command.args(["run", "--backend", self.backend]);
        if let Some(driver) = self.driver {
            command.args(["--driver", driver]);
        }
        command.arg("--out").arg(&image).arg("--").args(program);
        command
            .stdin(Stdio::null())
            .stdout(create_file(&stdout_path)?)
            .stderr(create_file(&stderr_path)?);
        let status = run_with_timeout(&mut command, options.timeout)
            .map_err(|e| format!("{} could not render: {}", self.name(), e))?;
        if !status.success() {
            return Err(format!(
                "{} could not render: glint run {} ({}; full output in {})",
                self.name(),
                describe_status(status),
                last_lines(&stderr_path, 3),
                stderr_path.display()
            ));
        }
        if !image.exists() {
            return Err(format!("{} could not render: glint run wrote no {}", self.name(), image.display()));
        }
        Ok(image)
    }
}

fn create_file(path: &Path) -> Result<File, String> {
    File::create(path).map_err(|e| format!("cannot create {}: {}", path.display(), e))
}

/// Runs `command` in its own process group; kills the whole group when `timeout` passes
/// (the group takes along whatever the command started, such as the program under test).
pub fn run_with_timeout(command: &mut Command, timeout: Duration) -> Result<ExitStatus, String> {
    use std::os::unix::process::CommandExt;
    let mut child: Child = command.process_group(0).spawn().map_err(|e| format!("cannot start glint run: {e}"))?;
    let started = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Ok(status),
            Ok(None) if started.elapsed() >= timeout => {
                // SAFETY: the group id is our own child's pid (process_group(0)); SIGKILL
                // ends it and anything it started.
                unsafe { libc::kill(-(child.id() as libc::pid_t), libc::SIGKILL) };
                let _ = child.wait();
                return Err(format!("timed out after {} s", timeout.as_secs()));
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => return Err(format!("cannot wait for glint run: {e}")),
        }
    }
}

fn describe_status(status: ExitStatus) -> String {
    use std::os::unix::process::ExitStatusExt;
    match (status.code(), status.signal()) {
        (Some(code), _) => format!("exited with status {code}"),
        (None, Some(signal)) => format!("was killed by signal {signal}"),
        (None, None) => "failed".to_string(),
    }
}

/// The last `count` non-empty lines of a text file, joined with " | " ("no output" if none).
fn last_lines(path: &Path, count: usize) -> String {
    let text = std::fs::read(path).map(|b| String::from_utf8_lossy(&b).into_owned()).unwrap_or_default();
    let lines: Vec<&str> = text.lines().map(str::trim).filter(|l| !l.is_empty()).collect();
    if lines.is_empty() {
        return "no output".to_string();
    }
    lines[lines.len().saturating_sub(count)..].join(" | ")
}

impl Outcome {
    fn report(&self, options: &DiffOptions) -> String {
        if options.json {
            self.json(&options.tolerance)
        } else {
            self.summary_line(&options.tolerance)
        }
    }

    fn summary_line(&self, tolerance: &Tolerance) -> String {
        let c = &self.comparison;
        let mut line = format!("{}  ({}, {}x{})", c.summary(), self.label, c.width, c.height);
        if !c.is_within(tolerance) {
            line += &format!(
                "  BEYOND TOLERANCE (off by >1: {:.2}% of max {}%, off by >8: {:.2}% of max {}%)",
                c.beyond1_pct(),
                tolerance.max_beyond1_pct,
                c.beyond8_pct(),
                tolerance.max_beyond8_pct
            );
        }
        line
    }

    fn json(&self, tolerance: &Tolerance) -> String {
        let c = &self.comparison;
        let psnr = c.psnr_db();
        let fields: Vec<(&str, String)> = vec![
            ("status", json_string(if c.is_within(tolerance) { "within" } else { "beyond" })),
            ("label", json_string(&self.label)),
            ("width", c.width.to_string()),
            ("height", c.height.to_string()),
            ("pixels", c.pixel_count().to_string()),
            ("identical", c.identical.to_string()),
            ("off_by_1", c.off_by_1.to_string()),
            ("off_by_2_to_8", c.off_by_2_to_8.to_string()),
            ("off_beyond_8", c.off_beyond_8.to_string()),
            ("identical_pct", json_number(c.identical_pct())),
            ("within1_pct", json_number(c.within1_pct())),
            ("beyond1_pct", json_number(c.beyond1_pct())),
            ("beyond8_pct", json_number(c.beyond8_pct())),
            ("max_difference", c.max_difference.to_string()),
            // JSON has no infinity: identical RGB gives null.
            ("psnr_db", if psnr.is_finite() { json_number(psnr) } else { "null".to_string() }),
            ("max_off1_pct", json_number(tolerance.max_beyond1_pct)),
            ("max_off8_pct", json_number(tolerance.max_beyond8_pct)),
            ("glint_image", json_string(&self.glint_image.to_string_lossy())),
            ("reference_image", json_string(&self.reference_image.to_string_lossy())),
            ("heat_map", json_string(&self.heat_map.to_string_lossy())),
        ];
        let body: Vec<String> = fields.iter().map(|(k, v)| format!("{}: {}", json_string(k), v)).collect();
        format!("{{{}}}", body.join(", "))
    }
}

fn json_number(value: f64) -> String {
    // Rust's shortest round-trip form is valid JSON for finite values ("0.1", "99.5", "100").
    if value.is_finite() {
        format!("{value}")
    } else {
        "null".to_string()
    }
}

fn json_string(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 2);
    out.push('"');
    for ch in text.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn defaults() {
        let options = DiffOptions::parse(&args(&["--", "./prog", "-x"])).unwrap();
        assert_eq!(options.driver, "softpipe");
        assert_eq!(options.out_dir, PathBuf::from("glint-diff"));
        assert_eq!(options.tolerance, Tolerance { max_beyond1_pct: 0.1, max_beyond8_pct: 0.1 });
        assert!(!options.json);
        assert_eq!(options.input, DiffInput::Program(args(&["./prog", "-x"])));
    }

    #[test]
    fn options_in_both_spellings() {
        let options = DiffOptions::parse(&args(&[
            "--driver=llvmpipe", "--out-dir", "d", "--max-off1", "2.5", "--max-off8=0", "--json",
            "--timeout", "7", "--", "prog", "--json",
        ]))
        .unwrap();
        assert_eq!(options.driver, "llvmpipe");
        assert_eq!(options.out_dir, PathBuf::from("d"));
        assert_eq!(options.tolerance, Tolerance { max_beyond1_pct: 2.5, max_beyond8_pct: 0.0 });
        assert_eq!(options.timeout, Duration::from_secs(7));
        assert!(options.json);
        assert_eq!(options.input, DiffInput::Program(args(&["prog", "--json"])), "flags after -- are the program's");
    }

    #[test]
    fn two_images() {
        let options = DiffOptions::parse(&args(&["a.png", "--json", "b.ppm"])).unwrap();
        assert_eq!(options.input, DiffInput::Images("a.png".into(), "b.ppm".into()));
    }

    #[test]
    fn bad_command_lines() {
        for bad in [
            &["--driver", "swrast", "--", "p"][..],
            &["--max-off1", "-1", "--", "p"],
            &["--max-off8", "lots", "--", "p"],
            &["--frobnicate", "--", "p"],
            &["--"],
            &["one.png"],
            &["a.png", "--", "p"],
            &["--out-dir"],
        ] {
            assert!(DiffOptions::parse(&args(bad)).is_err(), "{bad:?} should be rejected");
        }
    }

    #[test]
    fn json_strings_are_escaped() {
        assert_eq!(json_string("a\"b\\c\nd\u{1}"), "\"a\\\"b\\\\c\\nd\\u0001\"");
        assert_eq!(json_number(0.1), "0.1");
        assert_eq!(json_number(100.0), "100");
    }

    /// A stand-in for `glint run`: copies FAKE/<backend>.png to --out, or fails or hangs when
    /// the program is called `fail` or `hang`.
    const FAKE_GLINT: &str = r#"#!/bin/sh
[ "$1" = run ] || { echo "fake glint: not run: $1" >&2; exit 9; }
shift
backend=; out=
while [ $# -gt 0 ]; do
  case "$1" in
    --backend) backend=$2; shift 2;;
    --out) out=$2; shift 2;;
    --driver) shift 2;;
    --) shift; break;;
    *) echo "fake glint: unexpected $1" >&2; exit 9;;
  esac
done
echo "ran $* with $backend"
case "$1" in
  fail) echo "boom in $backend" >&2; exit 3;;
  hang) exec sleep 30;;
esac
cp "FAKE/$backend.png" "$out"
"#;

    struct FakeGlint {
        dir: PathBuf,
        exe: PathBuf,
    }

    impl FakeGlint {
        fn new(test: &str, glint: &RgbaImage, osmesa: &RgbaImage) -> FakeGlint {
            let dir = std::env::temp_dir().join(format!("glint-diff-{}-{}", test, std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            glint.save(&dir.join("glint.png")).unwrap();
            osmesa.save(&dir.join("osmesa.png")).unwrap();
            let exe = dir.join("glint");
            // The executable is made by another process: a file this process opened for
            // writing can be held open by a child that another test thread is forking at that
            // moment, and executing it then fails with ETXTBSY ("Text file busy").
            let source = dir.join("glint.sh");
            std::fs::write(&source, FAKE_GLINT.replace("FAKE", &dir.to_string_lossy())).unwrap();
            let installed = std::process::Command::new("install").arg("-m").arg("755").arg(&source).arg(&exe).status().unwrap();
            assert!(installed.success(), "install could not make the fake glint");
            FakeGlint { dir, exe }
        }

        fn options(&self, program: &str) -> DiffOptions {
            let out_dir = self.dir.join("out").to_string_lossy().into_owned();
            DiffOptions::parse(&args(&["--out-dir", &out_dir, "--timeout", "2", "--", program])).unwrap()
        }
    }

    impl Drop for FakeGlint {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.dir);
        }
    }

    fn uniform(width: u32, height: u32, rgba: [u8; 4]) -> RgbaImage {
        RgbaImage::from_rgba(width, height, rgba.repeat((width * height) as usize)).unwrap()
    }

    #[test]
    fn program_mode_renders_both_sides_and_keeps_the_files() {
        let image = uniform(8, 4, [10, 20, 30, 255]);
        let fake = FakeGlint::new("same", &image, &image);
        let options = fake.options("./prog");
        let outcome = run_diff(&options, &fake.exe).unwrap();
        assert!(outcome.comparison.is_identical());
        assert_eq!(
            outcome.summary_line(&options.tolerance),
            "identical 100.00%  within1 100.00%  beyond8 0.00%  max 0  PSNR inf  (glint vs osmesa softpipe, 8x4)"
        );
        for file in ["glint.png", "osmesa.png", "heat.png"] {
            assert!(options.out_dir.join(file).exists(), "{file}");
        }
        let stdout = std::fs::read_to_string(options.out_dir.join("osmesa.stdout")).unwrap();
        assert_eq!(stdout, "ran ./prog with osmesa\n");
        let json = outcome.json(&options.tolerance);
        assert!(json.starts_with("{\"status\": \"within\", \"label\": \"glint vs osmesa softpipe\""), "{json}");
        assert!(json.contains("\"psnr_db\": null"), "{json}");
        assert_eq!(diff_with(&args(&["--out-dir", &options.out_dir.to_string_lossy(), "--", "p"]), &fake.exe), EXIT_WITHIN);
    }

    #[test]
    fn differences_beyond_tolerance_exit_1() {
        let mut osmesa = uniform(10, 10, [0, 0, 0, 255]);
        osmesa.set_pixel(3, 3, [200, 0, 0, 255]);
        let fake = FakeGlint::new("beyond", &uniform(10, 10, [0, 0, 0, 255]), &osmesa);
        let out_dir = fake.dir.join("out").to_string_lossy().into_owned();
        let run = |extra: &[&str]| {
            let mut list = vec!["--out-dir", &out_dir];
            list.extend_from_slice(extra);
            list.extend_from_slice(&["--", "p"]);
            diff_with(&args(&list), &fake.exe)
        };
        assert_eq!(run(&[]), EXIT_BEYOND, "1% of pixels off by 200");
        assert_eq!(run(&["--max-off1", "1", "--max-off8", "1"]), EXIT_WITHIN);
        assert_eq!(run(&["--max-off1", "1"]), EXIT_BEYOND, "still 1% off by >8");
    }

    #[test]
    fn failures_name_both_sides_and_the_reason() {
        let image = uniform(2, 2, [0, 0, 0, 255]);
        let fake = FakeGlint::new("fail", &image, &image);
        let error = run_diff(&fake.options("fail"), &fake.exe).err().unwrap();
        assert!(error.contains("glint could not render: glint run exited with status 3 (boom in glint;"), "{error}");
        assert!(error.contains("osmesa softpipe could not render"), "{error}");
        assert_eq!(diff_with(&args(&["--out-dir", &fake.dir.join("o").to_string_lossy(), "--", "fail"]), &fake.exe), EXIT_ERROR);
    }

    #[test]
    fn hung_programs_time_out() {
        let image = uniform(2, 2, [0, 0, 0, 255]);
        let fake = FakeGlint::new("hang", &image, &image);
        let started = Instant::now();
        let error = run_diff(&fake.options("hang"), &fake.exe).err().unwrap();
        assert!(error.contains("glint could not render: timed out after 2 s"), "{error}");
        assert!(started.elapsed() < Duration::from_secs(10));
    }

    #[test]
    fn different_sizes_cannot_be_compared() {
        let fake = FakeGlint::new("sizes", &uniform(2, 2, [0; 4]), &uniform(2, 3, [0; 4]));
        let error = run_diff(&fake.options("p"), &fake.exe).err().unwrap();
        assert!(error.contains("differ in size: 2x2 vs 2x3"), "{error}");
    }

    #[test]
    fn image_mode_compares_two_files() {
        let fake = FakeGlint::new("images", &uniform(3, 3, [1, 2, 3, 255]), &uniform(3, 3, [2, 2, 3, 255]));
        let (a, b) = (fake.dir.join("glint.png"), fake.dir.join("osmesa.png"));
        let out_dir = fake.dir.join("out");
        let options = DiffOptions::parse(&args(&[
            "--out-dir", &out_dir.to_string_lossy(), &a.to_string_lossy(), &b.to_string_lossy(),
        ]))
        .unwrap();
        let outcome = run_diff(&options, Path::new("/nonexistent/glint")).unwrap();
        assert_eq!(outcome.comparison.off_by_1, 9);
        assert!(outcome.comparison.is_within(&options.tolerance), "off by 1 is within the defaults");
        assert!(out_dir.join("heat.png").exists());
    }

    #[test]
    fn last_lines_of_stderr() {
        let path = std::env::temp_dir().join(format!("glint-diff-last-lines-{}", std::process::id()));
        std::fs::write(&path, "one\n\ntwo\nthree\n  \nfour\n").unwrap();
        assert_eq!(last_lines(&path, 3), "two | three | four");
        std::fs::write(&path, "").unwrap();
        assert_eq!(last_lines(&path, 3), "no output");
        std::fs::remove_file(&path).unwrap();
    }
}
