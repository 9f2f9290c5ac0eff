//! glint's C test suite: every c_tests/NAME.c is built with `glint cc` and rendered with both
//! glint and OSMesa through `glint diff`; the frames must agree within the tolerance of
//! c_tests/tolerances.tsv (default: at least 99.9% of pixels within 1, at most 0.1% off by
//! more than 8, against softpipe).
//!
//! Per program, in c_tests/:
//! - NAME.c: the program (required);
//! - NAME.args: command-line arguments, separated by whitespace (optional);
//! - NAME.libs: the libraries to link, as a user would name them (`-lGLEW -lglut -lGLU -lGL`),
//!   separated by whitespace (optional; `glint cc` links glint's GL, GLUT and GLU without);
//! - NAME.input: an input script (`glint help run`), given to both backends (optional);
//! - NAME.expected: text mode (optional). The program's stdout under glint must equal its stdout
//!   under OSMesa, instead of comparing images; when the file is not empty, both must also
//!   equal its content (which must have been measured from OSMesa softpipe).
//!
//! Everything a run leaves is kept in target/c_tests/NAME/: the executable, build.log,
//! glint.png, osmesa.png, heat.png and each backend's stdout and stderr. `GLINT_C_TESTS=a,b`
//! runs only the named programs. The table of figures is printed to stdout (uncaptured, so CI
//! logs show it) and written to target/c_tests/results.txt.

mod common;

use glint::cli::diff::run_with_timeout;
use glint::image::diff::{compare, format_percent, format_psnr, Comparison};
use glint::image::RgbaImage;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Duration;

/// How many programs render at once (the machines have two cores).
const PARALLEL_PROGRAMS: usize = 2;
const BUILD_TIMEOUT: Duration = Duration::from_secs(120);
/// Per backend run; `glint diff` runs two.
const RUN_TIMEOUT: Duration = Duration::from_secs(300);

fn glint_exe() -> &'static Path {
    Path::new(env!("CARGO_BIN_EXE_glint"))
}

fn sources_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("c_tests")
}

/// target/c_tests/, next to the profile directories.
fn results_dir() -> PathBuf {
    common::cargo_output_dir().parent().expect("target dir").join("c_tests")
}

/// One row of tolerances.tsv.
#[derive(Clone, Debug, PartialEq)]
struct Tolerance {
    max_off1_pct: f64,
    max_off8_pct: f64,
    driver: String,
    why: String,
}

impl Tolerance {
    fn is_looser_than(&self, default: &Tolerance) -> bool {
        self.max_off1_pct > default.max_off1_pct
            || self.max_off8_pct > default.max_off8_pct
            || self.driver != default.driver
    }
}

struct ToleranceTable {
    default: Tolerance,
    rows: BTreeMap<String, Tolerance>,
}

const TOLERANCE_HEADER: [&str; 5] = ["name", "max_off1_pct", "max_off8_pct", "driver", "why"];

/// Reads tolerances.tsv: a header, a `*` default row, then rows by program name. Columns are
/// separated by tabs or spaces; `why` is the rest of the line. `#` starts a comment line.
fn parse_tolerances(text: &str) -> Result<ToleranceTable, Vec<String>> {
    let mut errors = Vec::new();
    let mut rows = BTreeMap::new();
    let mut lines = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    match lines.next() {
        Some((_, header)) if header.split_whitespace().eq(TOLERANCE_HEADER) => {}
        _ => errors.push(format!("tolerances.tsv must start with the header {}", TOLERANCE_HEADER.join("\t"))),
    }
    for (index, line) in lines {
        match parse_tolerance_row(line) {
            Ok((name, row)) => {
                if rows.insert(name.clone(), row).is_some() {
                    errors.push(format!("tolerances.tsv line {}: {name} appears twice", index + 1));
                }
            }
            Err(error) => errors.push(format!("tolerances.tsv line {}: {error}", index + 1)),
        }
    }
    let default = rows.remove("*");
    if default.is_none() {
        errors.push("tolerances.tsv has no default row `*`".to_string());
    }
    let default = default.unwrap_or(Tolerance {
        max_off1_pct: 0.1,
        max_off8_pct: 0.1,
        driver: "softpipe".to_string(),
        why: String::new(),
    });
    for (name, row) in &rows {
        if row.is_looser_than(&default) && row.why.is_empty() {
            errors.push(format!("tolerances.tsv: {name} is looser than the default but says no why"));
        }
    }
    if errors.is_empty() {
        Ok(ToleranceTable { default, rows })
    } else {
        Err(errors)
    }
}

fn parse_tolerance_row(line: &str) -> Result<(String, Tolerance), String> {
    let mut columns = line.split_whitespace();
    let mut next = |what: &str| columns.next().map(str::to_string).ok_or(format!("no {what} column"));
    let name = next("name")?;
    let percent = |text: String| match text.parse::<f64>() {
        Ok(p) if (0.0..=100.0).contains(&p) => Ok(p),
        _ => Err(format!("{text:?} is not a percentage")),
    };
    let max_off1_pct = percent(next("max_off1_pct")?)?;
    let max_off8_pct = percent(next("max_off8_pct")?)?;
    let driver = next("driver")?;
    if driver != "softpipe" && driver != "llvmpipe" {
        return Err(format!("driver {driver:?} is not softpipe or llvmpipe"));
    }
    let why = columns.collect::<Vec<_>>().join(" ");
    Ok((name, Tolerance { max_off1_pct, max_off8_pct, driver, why }))
}

/// One C program of the suite and how to judge it.
struct CTest {
    name: String,
    source: PathBuf,
    args: Vec<String>,
    /// Link flags given to `glint cc` after the source.
    libs: Vec<String>,
    /// The input script, when there is one.
    input: Option<PathBuf>,
    /// Text mode: the stdout both backends must print (empty: they need only agree).
    expected_stdout: Option<String>,
    tolerance: Tolerance,
    dir: PathBuf,
}

fn discover(table: &ToleranceTable) -> Result<Vec<CTest>, Vec<String>> {
    let mut names: Vec<String> = std::fs::read_dir(sources_dir())
        .map(|entries| {
            entries
                .filter_map(|e| e.ok())
                .filter_map(|e| e.file_name().to_str().and_then(|n| n.strip_suffix(".c")).map(str::to_string))
                .collect()
        })
        .unwrap_or_default();
    names.sort();
    let stale: Vec<String> = table
        .rows
        .keys()
        .filter(|row| !names.contains(row))
        .map(|row| format!("tolerances.tsv: {row} has no c_tests/{row}.c"))
        .collect();
    if !stale.is_empty() {
        return Err(stale);
    }
    let selected = std::env::var("GLINT_C_TESTS").ok();
    let wanted = |name: &str| selected.as_deref().is_none_or(|list| list.split(',').any(|n| n.trim() == name));
    Ok(names.into_iter().filter(|n| wanted(n)).map(|name| new_ctest(name, table)).collect())
}

fn new_ctest(name: String, table: &ToleranceTable) -> CTest {
    let read = |ext: &str| std::fs::read_to_string(sources_dir().join(format!("{name}.{ext}"))).ok();
    let words = |ext: &str| read(ext).map(|a| a.split_whitespace().map(str::to_string).collect()).unwrap_or_default();
    CTest {
        source: sources_dir().join(format!("{name}.c")),
        args: words("args"),
        libs: words("libs"),
        input: Some(sources_dir().join(format!("{name}.input"))).filter(|p| p.exists()),
        expected_stdout: read("expected"),
        tolerance: table.rows.get(&name).unwrap_or(&table.default).clone(),
        dir: results_dir().join(&name),
        name,
    }
}

/// What one program's run came to.
struct Outcome {
    name: String,
    passed: bool,
    /// The summary line of `glint diff`, or why the program failed.
    message: String,
    figures: Option<Comparison>,
    text_mode: bool,
    dir: PathBuf,
}

impl CTest {
    fn run(&self) -> Outcome {
        let result = self.prepare().and_then(|()| self.build()).and_then(|()| match &self.expected_stdout {
            Some(expected) => self.compare_stdout(expected),
            None => self.compare_images(),
        });
        let (passed, message) = match result {
            Ok(summary) => (true, summary),
            Err(reason) => (false, reason),
        };
        Outcome {
            name: self.name.clone(),
            passed,
            message,
            figures: self.figures(),
            text_mode: self.expected_stdout.is_some(),
            dir: self.dir.clone(),
        }
    }

    /// A clean directory, so no file of an earlier run can pass for this one's.
    fn prepare(&self) -> Result<(), String> {
        let _ = std::fs::remove_dir_all(&self.dir);
        std::fs::create_dir_all(&self.dir).map_err(|e| format!("cannot create {}: {e}", self.dir.display()))
    }

    fn executable(&self) -> PathBuf {
        self.dir.join(&self.name)
    }

    fn build(&self) -> Result<(), String> {
        let log_path = self.dir.join("build.log");
        let log = std::fs::File::create(&log_path).map_err(|e| e.to_string())?;
        let mut command = Command::new(glint_exe());
        command.arg("cc").arg(&self.source).arg("-o").arg(self.executable()).args(&self.libs);
        command.stdin(Stdio::null()).stdout(log.try_clone().map_err(|e| e.to_string())?).stderr(log);
        let status = run_with_timeout(&mut command, BUILD_TIMEOUT)?;
        if !status.success() {
            let log = std::fs::read_to_string(&log_path).unwrap_or_default();
            return Err(format!("glint cc failed ({status}):\n{}", log.trim_end()));
        }
        Ok(())
    }

    fn compare_images(&self) -> Result<String, String> {
        let mut command = Command::new(glint_exe());
        command
            .arg("diff")
            .arg("--out-dir")
            .arg(&self.dir)
            .args(["--driver", &self.tolerance.driver])
            .args(["--max-off1", &self.tolerance.max_off1_pct.to_string()])
            .args(["--max-off8", &self.tolerance.max_off8_pct.to_string()])
            .args(["--timeout", &RUN_TIMEOUT.as_secs().to_string()])
            .arg("--")
            .arg(self.executable())
            .args(&self.args);
        let (code, stdout, stderr) = self.run_capturing(&mut command, "diff", 2 * RUN_TIMEOUT + BUILD_TIMEOUT)?;
        let summary = stdout.lines().last().unwrap_or("").to_string();
        match code {
            Some(0) => Ok(summary),
            Some(1) => Err(summary),
            _ => Err(format!("glint diff could not compare: {}", stderr.trim_end())),
        }
    }

    /// Runs `command` in the program's directory, keeping its stdout and stderr as LABEL.stdout and LABEL.stderr.
    fn run_capturing(
        &self,
        command: &mut Command,
        label: &str,
        timeout: Duration,
    ) -> Result<(Option<i32>, String, String), String> {
        if let Some(input) = &self.input {
            // `glint diff` hands its environment to both runs of the program.
            command.env("GLINT_INPUT", input);
        }
        let stdout_path = self.dir.join(format!("{label}.stdout"));
        let stderr_path = self.dir.join(format!("{label}.stderr"));
        let create = |p: &Path| std::fs::File::create(p).map_err(|e| format!("{}: {e}", p.display()));
        command.current_dir(&self.dir).stdin(Stdio::null()).stdout(create(&stdout_path)?).stderr(create(&stderr_path)?);
        let status = run_with_timeout(command, timeout)?;
        let read = |p: &Path| std::fs::read(p).map(|b| String::from_utf8_lossy(&b).into_owned()).unwrap_or_default();
        Ok((status.code(), read(&stdout_path), read(&stderr_path)))
    }

    fn compare_stdout(&self, expected: &str) -> Result<String, String> {
        let glint = self.run_for_stdout("glint", None)?;
        let osmesa = self.run_for_stdout("osmesa", Some(&self.tolerance.driver))?;
        if glint != osmesa {
            return Err(format!("stdout differs from osmesa {}: {}", self.tolerance.driver, first_difference(&glint, &osmesa)));
        }
        if !expected.is_empty() && osmesa != expected {
            return Err(format!("stdout differs from {}.expected: {}", self.name, first_difference(&osmesa, expected)));
        }
        Ok(format!("stdout identical ({} lines, glint vs osmesa {})", glint.lines().count(), self.tolerance.driver))
    }

    fn run_for_stdout(&self, backend: &str, driver: Option<&str>) -> Result<String, String> {
        let mut command = Command::new(glint_exe());
        command.args(["run", "--backend", backend]);
        if let Some(driver) = driver {
            command.args(["--driver", driver]);
        }
        command.arg("--").arg(self.executable()).args(&self.args);
        let (code, stdout, stderr) = self.run_capturing(&mut command, backend, RUN_TIMEOUT)?;
        if code != Some(0) {
            return Err(format!("{backend} run failed ({code:?}): {}", stderr.trim_end()));
        }
        Ok(stdout)
    }

    /// The figures of the two frames, when both exist.
    fn figures(&self) -> Option<Comparison> {
        let glint = RgbaImage::load(&self.dir.join("glint.png")).ok()?;
        let osmesa = RgbaImage::load(&self.dir.join("osmesa.png")).ok()?;
        compare(&glint, &osmesa).ok()
    }
}

/// "line N: glint said X, osmesa said Y" for the first line that differs.
fn first_difference(ours: &str, theirs: &str) -> String {
    let (mut a, mut b) = (ours.lines(), theirs.lines());
    for line in 1.. {
        match (a.next(), b.next()) {
            (Some(x), Some(y)) if x == y => continue,
            (None, None) => break,
            (x, y) => return format!("line {line}: {:?} vs {:?}", x.unwrap_or("<end>"), y.unwrap_or("<end>")),
        }
    }
    "only in line endings".to_string()
}

fn run_all(tests: &[CTest]) -> Vec<Outcome> {
    let next = AtomicUsize::new(0);
    let outcomes = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..PARALLEL_PROGRAMS {
            scope.spawn(|| {
                while let Some(test) = tests.get(next.fetch_add(1, Ordering::Relaxed)) {
                    let outcome = test.run();
                    outcomes.lock().unwrap_or_else(|e| e.into_inner()).push(outcome);
                }
            });
        }
    });
    let mut outcomes = outcomes.into_inner().unwrap_or_else(|e| e.into_inner());
    outcomes.sort_by(|a, b| a.name.cmp(&b.name));
    outcomes
}

fn table(outcomes: &[Outcome]) -> String {
    let width = outcomes.iter().map(|o| o.name.len()).max().unwrap_or(4).max(4);
    let mut text = format!(
        "{:<width$}  {:<6}  {:>9}  {:>9}  {:>9}  {:>4}  {:>9}\n",
        "name", "result", "identical", "within1", "beyond8", "max", "PSNR"
    );
    for outcome in outcomes {
        let result = if outcome.passed { "ok" } else { "FAIL" };
        let figures = match (&outcome.figures, outcome.text_mode) {
            (_, true) => format!("{:>9}  {:>9}  {:>9}  {:>4}  {:>9}", "text", "-", "-", "-", "-"),
            (Some(c), false) => format!(
                "{:>8}%  {:>8}%  {:>8}%  {:>4}  {:>9}",
                format_percent(c.identical, c.pixel_count()),
                format_percent(c.identical + c.off_by_1, c.pixel_count()),
                format_percent(c.off_beyond_8, c.pixel_count()),
                c.max_difference,
                format_psnr(c.psnr_db())
            ),
            (None, false) => format!("{:>9}  {:>9}  {:>9}  {:>4}  {:>9}", "-", "-", "-", "-", "-"),
        };
        text += &format!("{:<width$}  {:<6}  {}\n", outcome.name, result, figures);
    }
    let passed = outcomes.iter().filter(|o| o.passed).count();
    // Worded unlike a test runner's closing line, which CI reads.
    text += &format!("C programs matching OSMesa: {} of {}\n", passed, outcomes.len());
    text
}

fn failure_report(outcomes: &[Outcome]) -> String {
    let mut report = String::new();
    for outcome in outcomes.iter().filter(|o| !o.passed) {
        report += &format!("\n{}: {}\n", outcome.name, outcome.message);
        if !outcome.text_mode {
            for image in ["glint.png", "osmesa.png", "heat.png"] {
                report += &format!("    {}\n", outcome.dir.join(image).display());
            }
        }
    }
    report
}

#[test]
fn c_programs_match_osmesa() {
    common::library();
    let tolerances = std::fs::read_to_string(sources_dir().join("tolerances.tsv")).unwrap_or_default();
    let table_rows = parse_tolerances(&tolerances).unwrap_or_else(|errors| panic!("{}", errors.join("\n")));
    let tests = discover(&table_rows).unwrap_or_else(|errors| panic!("{}", errors.join("\n")));
    let outcomes = run_all(&tests);
    let summary = table(&outcomes);
    // Straight to the file descriptor: the test harness captures print!, and CI logs should
    // show the figures of passing runs too.
    let _ = std::io::stdout().write_all(format!("\n{summary}").as_bytes());
    let _ = std::fs::create_dir_all(results_dir());
    let _ = std::fs::write(results_dir().join("results.txt"), &summary);
    let failures = failure_report(&outcomes);
    assert!(failures.is_empty(), "C programs that do not match OSMesa:\n{failures}");
}

#[cfg(test)]
mod harness_tests {
    use super::*;

    const HEADER: &str = "name\tmax_off1_pct\tmax_off8_pct\tdriver\twhy\n";

    #[test]
    fn tolerance_table_rows() {
        let text = format!(
            "# comment\n{HEADER}*\t0.1\t0.1\tsoftpipe\tdefault\n\
             wide_lines\t2.5\t0.5\tsoftpipe\tline ends differ by half a pixel\nexact 0 0 softpipe\n"
        );
        let table = parse_tolerances(&text).unwrap();
        assert_eq!(table.default.max_off1_pct, 0.1);
        assert_eq!(table.rows["wide_lines"].why, "line ends differ by half a pixel");
        assert_eq!(table.rows["exact"].max_off8_pct, 0.0, "tighter rows need no why");
    }

    #[test]
    fn looser_rows_must_say_why() {
        for looser in ["p 0.2 0.1 softpipe", "p 0.1 0.2 softpipe", "p 0.1 0.1 llvmpipe"] {
            let text = format!("{HEADER}* 0.1 0.1 softpipe\n{looser}\n");
            let errors = parse_tolerances(&text).err().unwrap_or_default();
            assert!(errors.iter().any(|e| e.contains("says no why")), "{looser}: {errors:?}");
        }
    }

    #[test]
    fn malformed_tables_are_rejected() {
        for bad in [
            "* 0.1 0.1 softpipe\n".to_string(),
            format!("{HEADER}p 0.1 0.1 softpipe\n"),
            format!("{HEADER}* 0.1 0.1 softpipe\np 101 0 softpipe why\n"),
            format!("{HEADER}* 0.1 0.1 softpipe\np 1 0 swrast why\n"),
            format!("{HEADER}* 0.1 0.1 softpipe\np 0.1\n"),
            format!("{HEADER}* 0.1 0.1 softpipe\np 0 0 softpipe\np 0 0 softpipe\n"),
        ] {
            assert!(parse_tolerances(&bad).is_err(), "{bad:?}");
        }
    }

    #[test]
    fn the_shipped_table_is_valid() {
        let text = std::fs::read_to_string(sources_dir().join("tolerances.tsv")).unwrap();
        let table = parse_tolerances(&text).unwrap_or_else(|e| panic!("{e:?}"));
        assert_eq!(
            (table.default.max_off1_pct, table.default.max_off8_pct, table.default.driver.as_str()),
            (0.1, 0.1, "softpipe")
        );
    }

    #[test]
    fn first_differing_line_is_named() {
        assert_eq!(first_difference("a\nb\n", "a\nc\n"), "line 2: \"b\" vs \"c\"");
        assert_eq!(first_difference("a\n", "a\nmore\n"), "line 2: \"<end>\" vs \"more\"");
    }
}
