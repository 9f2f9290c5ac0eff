//! `glint diff`: render one program with glint and with OSMesa, and compare the frames.
//!
//! ```text
//! glint diff [--driver softpipe|llvmpipe] [--out-dir DIR] [--max-off1 P] [--max-off8 P]
//!            [--timeout SECS] [--input FILE] [--json] -- PROG ARGS...
//! glint diff [--out-dir DIR] [--max-off1 P] [--max-off8 P] [--json] A.png B.png
//! glint diff --batch LIST [-j N] [--shard K/N] [OPTIONS]   (see super::batch)
//! glint diff --merge DIR... [--out-dir DIR]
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

use super::batch::{self, list::Shard};
use crate::image::diff::{compare, heat_map, Comparison, Tolerance};
use crate::image::RgbaImage;
use serde::{Deserialize, Serialize};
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
pub(crate) fn diff_with(args: &[String], glint_exe: &Path) -> i32 {
    let options = match DiffOptions::parse(args) {
        Ok(options) => options,
        Err(error) => {
            eprintln!("glint diff: {error}\n{}", super::help::usage("diff"));
            return EXIT_ERROR;
        }
    };
    match &options.input {
        DiffInput::One(compared) => diff_one(&options.settings, compared, glint_exe),
        DiffInput::Batch(request) => batch::run_batch(&options.settings, request, glint_exe),
        DiffInput::Merge(dirs) => batch::merge(dirs, &options.settings.out_dir),
    }
}

/// One program, or two images: the summary line (or JSON) and the exit status.
fn diff_one(options: &DiffSettings, compared: &Compared, glint_exe: &Path) -> i32 {
    match run_diff(options, compared, glint_exe) {
        Ok(outcome) => {
            println!("{}", outcome.report(options));
            outcome.verdict(&options.tolerance).exit_status()
        }
        Err(error) => {
            if options.json {
                println!("{}", serde_json::json!({"status": Verdict::Error, "error": error}));
            }
            eprintln!("glint diff: {error}");
            EXIT_ERROR
        }
    }
}

/// What the command line asks for.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum DiffInput {
    One(Compared),
    /// Every program of a list (`--batch`).
    Batch(BatchRequest),
    /// The reports of earlier batches, to join (`--merge`).
    Merge(Vec<PathBuf>),
}

/// What one comparison compares.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Compared {
    /// Two image files: the one under test, then the reference.
    Images(PathBuf, PathBuf),
    /// A program to render with both backends.
    Program(ProgramRun),
}

/// One program as both backends run it.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct ProgramRun {
    /// The program and its arguments.
    pub command: Vec<String>,
    /// The input script, passed to both runs as `glint run --input FILE`.
    pub input_script: Option<PathBuf>,
    /// Where the runs start (default: this process's working directory).
    pub working_dir: Option<PathBuf>,
}

/// `--batch LIST [-j N] [--shard K/N]`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BatchRequest {
    pub list: PathBuf,
    /// How many programs render at once.
    pub jobs: usize,
    /// The part of the list to run (default: all of it).
    pub shard: Option<Shard>,
}

/// How comparisons are made and reported, whatever is compared.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct DiffSettings {
    pub driver: String,
    pub out_dir: PathBuf,
    pub tolerance: Tolerance,
    pub timeout: Duration,
    pub json: bool,
}

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct DiffOptions {
    pub settings: DiffSettings,
    pub input: DiffInput,
}

/// The options that choose and shape a mode, gathered before the mode is known.
#[derive(Default)]
struct ModeFlags {
    batch_list: Option<PathBuf>,
    merge: bool,
    jobs: Option<usize>,
    shard: Option<Shard>,
    input_script: Option<PathBuf>,
    /// What follows `--`.
    program: Option<Vec<String>>,
    positional: Vec<String>,
    /// Options that set how programs render, which a merge cannot change.
    render_flags: Vec<&'static str>,
}

impl DiffOptions {
    pub(crate) fn parse(args: &[String]) -> Result<DiffOptions, String> {
        let mut options = DiffSettings {
            driver: DEFAULT_DRIVER.to_string(),
            out_dir: PathBuf::from(DEFAULT_OUT_DIR),
            tolerance: Tolerance::default(),
            timeout: Duration::from_secs(DEFAULT_TIMEOUT_SECS),
            json: false,
        };
        let mut flags = ModeFlags::default();
        let mut rest = args.iter();
        while let Some(arg) = rest.next() {
            if arg == "--" {
                flags.program = Some(rest.cloned().collect());
                break;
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
                "--input" => flags.input_script = Some(PathBuf::from(value()?)),
                "--batch" => flags.batch_list = Some(PathBuf::from(value()?)),
                "-j" | "--jobs" => flags.jobs = Some(parse_jobs(&value()?)?),
                "--shard" => flags.shard = Some(value()?.parse()?),
                "--merge" => flags.merge = true,
                _ if flag.starts_with('-') && flag.len() > 1 => return Err(format!("unknown option {flag}")),
                _ => flags.positional.push(arg.clone()),
            }
            if let Some(render_flag) = ["--driver", "--max-off1", "--max-off8", "--timeout"].into_iter().find(|f| *f == flag) {
                flags.render_flags.push(render_flag);
            }
        }
        let input = flags.into_input(options.json)?;
        Ok(DiffOptions { settings: options, input })
    }
}

impl ModeFlags {
    /// The mode the flags ask for, or why they do not fit together.
    fn into_input(self, json: bool) -> Result<DiffInput, String> {
        if let Some(list) = self.batch_list.clone() {
            return self.batch(list, json);
        }
        if self.merge {
            return self.merge(json);
        }
        if self.jobs.is_some() || self.shard.is_some() {
            return Err("-j and --shard go with --batch LIST".to_string());
        }
        match (self.program, self.positional.as_slice()) {
            (Some(command), []) if command.is_empty() => Err("no program after --".to_string()),
            (Some(command), []) => {
                let program = ProgramRun { command, input_script: self.input_script, working_dir: None };
                Ok(DiffInput::One(Compared::Program(program)))
            }
            (Some(_), [extra, ..]) => Err(format!("unexpected {extra:?} before --")),
            (None, _) if self.input_script.is_some() => Err("--input goes with a program after --".to_string()),
            (None, [a, b]) => Ok(DiffInput::One(Compared::Images(PathBuf::from(a), PathBuf::from(b)))),
            (None, _) => Err("give a program after --, or two image files".to_string()),
        }
    }

    fn batch(self, list: PathBuf, json: bool) -> Result<DiffInput, String> {
        let stray = match (&self.program, self.positional.first()) {
            (Some(_), _) => Some("a program after --".to_string()),
            (None, Some(extra)) => Some(format!("{extra:?}")),
            (None, None) if self.merge => Some("--merge".to_string()),
            (None, None) if self.input_script.is_some() => Some("--input (give each program's in the list)".to_string()),
            (None, None) if json => Some("--json (the batch writes report.json)".to_string()),
            (None, None) => None,
        };
        if let Some(stray) = stray {
            return Err(format!("--batch LIST takes no {stray}"));
        }
        let jobs = self.jobs.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
        Ok(DiffInput::Batch(BatchRequest { list, jobs, shard: self.shard }))
    }

    fn merge(self, json: bool) -> Result<DiffInput, String> {
        let stray = if self.program.is_some() {
            Some("program after --".to_string())
        } else if self.jobs.is_some() || self.shard.is_some() {
            Some("-j or --shard".to_string())
        } else if self.input_script.is_some() {
            Some("--input".to_string())
        } else if json {
            Some("--json (the merge writes report.json)".to_string())
        } else {
            self.render_flags.first().map(|flag| format!("{flag}: each report keeps how its programs were rendered"))
        };
        match stray {
            Some(stray) => Err(format!("--merge DIR... takes no {stray}")),
            None if self.positional.is_empty() => Err("--merge needs the directories of the reports to join".to_string()),
            None => Ok(DiffInput::Merge(self.positional.iter().map(PathBuf::from).collect())),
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

fn parse_jobs(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(jobs) if jobs > 0 => Ok(jobs),
        _ => Err(format!("-j {text}: give how many programs may render at once (1 or more)")),
    }
}

fn parse_seconds(text: &str) -> Result<u64, String> {
    match text.parse::<u64>() {
        Ok(s) if s > 0 => Ok(s),
        _ => Err(format!("--timeout {text}: give a whole number of seconds")),
    }
}

/// A finished comparison and where its files are.
pub(crate) struct Outcome {
    pub comparison: Comparison,
    /// What was compared with what, e.g. "glint vs osmesa softpipe".
    pub label: String,
    pub glint_image: PathBuf,
    pub reference_image: PathBuf,
    pub heat_map: PathBuf,
}

/// What one comparison came to, in the words of the JSON and the report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Within,
    Beyond,
    /// Nothing to compare: a side could not render, or the sizes differ.
    Error,
}

impl Verdict {
    pub fn exit_status(self) -> i32 {
        match self {
            Verdict::Within => EXIT_WITHIN,
            Verdict::Beyond => EXIT_BEYOND,
            Verdict::Error => EXIT_ERROR,
        }
    }
}

/// The figures of one comparison as `--json` and report.json give them.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Figures {
    pub width: u32,
    pub height: u32,
    pub pixels: u64,
    pub identical: u64,
    pub off_by_1: u64,
    pub off_by_2_to_8: u64,
    pub off_beyond_8: u64,
    pub identical_pct: f64,
    pub within1_pct: f64,
    pub beyond1_pct: f64,
    pub beyond8_pct: f64,
    pub max_difference: u8,
    /// JSON has no infinity: identical RGB gives null.
    pub psnr_db: Option<f64>,
    pub max_off1_pct: f64,
    pub max_off8_pct: f64,
}

impl Figures {
    pub fn of(c: &Comparison, tolerance: &Tolerance) -> Figures {
        Figures {
            width: c.width,
            height: c.height,
            pixels: c.pixel_count(),
            identical: c.identical,
            off_by_1: c.off_by_1,
            off_by_2_to_8: c.off_by_2_to_8,
            off_beyond_8: c.off_beyond_8,
            identical_pct: c.identical_pct(),
            within1_pct: c.within1_pct(),
            beyond1_pct: c.beyond1_pct(),
            beyond8_pct: c.beyond8_pct(),
            max_difference: c.max_difference,
            psnr_db: Some(c.psnr_db()).filter(|psnr| psnr.is_finite()),
            max_off1_pct: tolerance.max_beyond1_pct,
            max_off8_pct: tolerance.max_beyond8_pct,
        }
    }
}

/// Compares what `compared` names, writing into `options.out_dir`.
pub(crate) fn run_diff(options: &DiffSettings, compared: &Compared, glint_exe: &Path) -> Result<Outcome, String> {
    std::fs::create_dir_all(&options.out_dir)
        .map_err(|e| format!("cannot create {}: {}", options.out_dir.display(), e))?;
    let (glint_image, reference_image, label) = match compared {
        Compared::Images(a, b) => (a.clone(), b.clone(), format!("{} vs {}", a.display(), b.display())),
        Compared::Program(program) => render_both(glint_exe, program, options)?,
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
    program: &ProgramRun,
    options: &DiffSettings,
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
    fn run(&self, glint_exe: &Path, program: &ProgramRun, options: &DiffSettings) -> Result<PathBuf, String> {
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
        if let Some(script) = &program.input_script {
            command.arg("--input").arg(script);
        }
        command.arg("--out").arg(&image).arg("--").args(&program.command);
        if let Some(dir) = &program.working_dir {
            command.current_dir(dir);
        }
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
    fn report(&self, options: &DiffSettings) -> String {
        if options.json {
            self.json(&options.tolerance)
        } else {
            self.summary_line(&options.tolerance)
        }
    }

    pub fn summary_line(&self, tolerance: &Tolerance) -> String {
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

    pub fn verdict(&self, tolerance: &Tolerance) -> Verdict {
        if self.comparison.is_within(tolerance) {
            Verdict::Within
        } else {
            Verdict::Beyond
        }
    }

    fn json(&self, tolerance: &Tolerance) -> String {
        /// `--json`'s object: the figures between the label and the image paths.
        #[derive(Serialize)]
        struct OneDiff<'a> {
            status: Verdict,
            label: &'a str,
            #[serde(flatten)]
            figures: Figures,
            glint_image: String,
            reference_image: String,
            heat_map: String,
        }
        let object = OneDiff {
            status: self.verdict(tolerance),
            label: &self.label,
            figures: Figures::of(&self.comparison, tolerance),
            glint_image: self.glint_image.to_string_lossy().into_owned(),
            reference_image: self.reference_image.to_string_lossy().into_owned(),
            heat_map: self.heat_map.to_string_lossy().into_owned(),
        };
        serde_json::to_string(&object)
            .unwrap_or_else(|e| serde_json::json!({"status": Verdict::Error, "error": e.to_string()}).to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::fake_glint::{args, uniform, FakeGlint};

    fn program(command: &[&str]) -> DiffInput {
        DiffInput::One(Compared::Program(ProgramRun { command: args(command), ..ProgramRun::default() }))
    }

    #[test]
    fn defaults() {
        let options = DiffOptions::parse(&args(&["--", "./prog", "-x"])).unwrap();
        let settings = &options.settings;
        assert_eq!(settings.driver, "softpipe");
        assert_eq!(settings.out_dir, PathBuf::from("glint-diff"));
        assert_eq!(settings.tolerance, Tolerance { max_beyond1_pct: 0.1, max_beyond8_pct: 0.1 });
        assert!(!settings.json);
        assert_eq!(options.input, program(&["./prog", "-x"]));
    }

    #[test]
    fn options_in_both_spellings() {
        let options = DiffOptions::parse(&args(&[
            "--driver=llvmpipe", "--out-dir", "d", "--max-off1", "2.5", "--max-off8=0", "--json",
            "--timeout", "7", "--", "prog", "--json",
        ]))
        .unwrap();
        let settings = &options.settings;
        assert_eq!(settings.driver, "llvmpipe");
        assert_eq!(settings.out_dir, PathBuf::from("d"));
        assert_eq!(settings.tolerance, Tolerance { max_beyond1_pct: 2.5, max_beyond8_pct: 0.0 });
        assert_eq!(settings.timeout, Duration::from_secs(7));
        assert!(settings.json);
        assert_eq!(options.input, program(&["prog", "--json"]), "flags after -- are the program's");
    }

    #[test]
    fn an_input_script_goes_with_a_program() {
        let options = DiffOptions::parse(&args(&["--input", "keys.txt", "--", "./p"])).unwrap();
        let expected = ProgramRun { command: args(&["./p"]), input_script: Some("keys.txt".into()), working_dir: None };
        assert_eq!(options.input, DiffInput::One(Compared::Program(expected)));
        assert!(DiffOptions::parse(&args(&["--input", "k", "a.png", "b.png"])).is_err());
    }

    #[test]
    fn two_images() {
        let options = DiffOptions::parse(&args(&["a.png", "--json", "b.ppm"])).unwrap();
        assert_eq!(options.input, DiffInput::One(Compared::Images("a.png".into(), "b.ppm".into())));
    }

    #[test]
    fn batch_and_merge_modes() {
        let options = DiffOptions::parse(&args(&["--batch", "l.txt", "-j", "3", "--shard=2/5", "--max-off1", "1"])).unwrap();
        let shard = Some(Shard { index: 2, count: 5 });
        assert_eq!(options.input, DiffInput::Batch(BatchRequest { list: "l.txt".into(), jobs: 3, shard }));
        assert_eq!(options.settings.tolerance.max_beyond1_pct, 1.0);
        let DiffInput::Batch(request) = DiffOptions::parse(&args(&["--batch", "l.txt"])).unwrap().input else {
            panic!("not a batch")
        };
        assert_eq!(request.jobs, std::thread::available_parallelism().unwrap().get(), "-j defaults to the cores");
        let options = DiffOptions::parse(&args(&["--merge", "s1", "s2", "--out-dir", "all"])).unwrap();
        assert_eq!(options.input, DiffInput::Merge(vec!["s1".into(), "s2".into()]));
        assert_eq!(options.settings.out_dir, PathBuf::from("all"));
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
            &["--batch", "l", "--", "p"],
            &["--batch", "l", "extra"],
            &["--batch", "l", "--json"],
            &["--batch", "l", "--input", "k"],
            &["--batch", "l", "--merge", "d"],
            &["--batch", "l", "-j", "0"],
            &["--batch", "l", "--shard", "3/2"],
            &["-j", "2", "--", "p"],
            &["--shard", "1/2", "a.png", "b.png"],
            &["--merge"],
            &["--merge", "d", "--driver", "llvmpipe"],
            &["--merge", "d", "-j", "2"],
            &["--merge", "d", "--", "p"],
        ] {
            assert!(DiffOptions::parse(&args(bad)).is_err(), "{bad:?} should be rejected");
        }
        let error = DiffOptions::parse(&args(&["--merge", "d", "--max-off8", "1"])).unwrap_err();
        assert_eq!(error, "--merge DIR... takes no --max-off8: each report keeps how its programs were rendered");
    }

    fn options(fake: &FakeGlint, command: &[&str]) -> DiffSettings {
        let out_dir = fake.dir.join("out").to_string_lossy().into_owned();
        let mut list = args(&["--out-dir", &out_dir, "--timeout", "2", "--"]);
        list.extend(args(command));
        DiffOptions::parse(&list).unwrap().settings
    }

    fn run(fake: &FakeGlint, command: &[&str], input_script: Option<&str>) -> Result<Outcome, String> {
        let program = ProgramRun { command: args(command), input_script: input_script.map(PathBuf::from), working_dir: None };
        run_diff(&options(fake, command), &Compared::Program(program), &fake.exe)
    }

    #[test]
    fn program_mode_renders_both_sides_and_keeps_the_files() {
        let image = uniform(8, 4, [10, 20, 30, 255]);
        let fake = FakeGlint::new("same", &image, &image);
        let settings = options(&fake, &["./prog"]);
        let outcome = run(&fake, &["./prog"], None).unwrap();
        assert!(outcome.comparison.is_identical());
        assert_eq!(
            outcome.summary_line(&settings.tolerance),
            "identical 100.00%  within1 100.00%  beyond8 0.00%  max 0  PSNR inf  (glint vs osmesa softpipe, 8x4)"
        );
        for file in ["glint.png", "osmesa.png", "heat.png"] {
            assert!(settings.out_dir.join(file).exists(), "{file}");
        }
        let stdout = std::fs::read_to_string(settings.out_dir.join("osmesa.stdout")).unwrap();
        assert_eq!(stdout, format!("ran ./prog with osmesa in {}\n", std::env::current_dir().unwrap().display()));
        let json = outcome.json(&settings.tolerance);
        assert!(json.starts_with(r#"{"status":"within","label":"glint vs osmesa softpipe","width":8,"#), "{json}");
        assert!(json.contains(r#""psnr_db":null"#), "{json}");
        assert_eq!(diff_with(&args(&["--out-dir", &settings.out_dir.to_string_lossy(), "--", "p"]), &fake.exe), EXIT_WITHIN);
    }

    #[test]
    fn the_input_script_and_working_directory_reach_both_runs() {
        let image = uniform(2, 2, [0, 0, 0, 255]);
        let fake = FakeGlint::new("input", &image, &image);
        let mut settings = options(&fake, &["./prog"]);
        settings.out_dir = std::path::absolute(&settings.out_dir).unwrap();
        let program = ProgramRun {
            command: args(&["./prog"]),
            input_script: Some("keys.txt".into()),
            working_dir: Some(fake.dir.clone()),
        };
        run_diff(&settings, &Compared::Program(program), &fake.exe).unwrap();
        for side in ["glint", "osmesa"] {
            let stdout = std::fs::read_to_string(settings.out_dir.join(format!("{side}.stdout"))).unwrap();
            assert_eq!(stdout, format!("input keys.txt\nran ./prog with {side} in {}\n", fake.dir.display()));
        }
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
        let error = run(&fake, &["fail"], None).err().unwrap();
        assert!(error.contains("glint could not render: glint run exited with status 3 (boom in glint;"), "{error}");
        assert!(error.contains("osmesa softpipe could not render"), "{error}");
        assert_eq!(diff_with(&args(&["--out-dir", &fake.dir.join("o").to_string_lossy(), "--", "fail"]), &fake.exe), EXIT_ERROR);
    }

    #[test]
    fn hung_programs_time_out() {
        let image = uniform(2, 2, [0, 0, 0, 255]);
        let fake = FakeGlint::new("hang", &image, &image);
        let started = Instant::now();
        let error = run(&fake, &["hang"], None).err().unwrap();
        assert!(error.contains("glint could not render: timed out after 2 s"), "{error}");
        assert!(started.elapsed() < Duration::from_secs(10));
    }

    #[test]
    fn different_sizes_cannot_be_compared() {
        let fake = FakeGlint::new("sizes", &uniform(2, 2, [0; 4]), &uniform(2, 3, [0; 4]));
        let error = run(&fake, &["p"], None).err().unwrap();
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
        let DiffInput::One(compared) = &options.input else { panic!("two images are one comparison") };
        let outcome = run_diff(&options.settings, compared, Path::new("/nonexistent/glint")).unwrap();
        assert_eq!(outcome.comparison.off_by_1, 9);
        assert!(outcome.comparison.is_within(&options.settings.tolerance), "off by 1 is within the defaults");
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
