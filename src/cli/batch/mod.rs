//! `glint diff --batch LIST`: many programs, each rendered with glint and with OSMesa and
//! compared exactly as `glint diff -- PROGRAM` compares one, several at once (`-j`).
//!
//! LIST has one program a line ([`list`] gives the format). Into `--out-dir` go a directory
//! per program (`0007-spin/`: glint.png, osmesa.png, heat.png and each side's stdout and
//! stderr), report.json ([`report`]) and report.html ([`html`]), a page with one row a
//! program that opens from the disk in any browser. The exit status is the worst program's,
//! as `glint diff` gives it for one: 0 all within tolerance, 1 some beyond, 2 some could not
//! render (or the list is wrong).
//!
//! For lists too long for one machine, `--shard K/N` runs the Kth of N parts, and
//! `glint diff --merge DIR...` joins the parts' reports: any job runner that can start N
//! commands and copy N directories back (a Slurm array, GNU parallel over ssh, a CI matrix)
//! spreads the work, and glint needs no runner of its own.

pub mod html;
pub mod list;
mod progress;
pub mod report;

use crate::cli::diff::{run_diff, BatchRequest, Compared, DiffSettings, Figures, ProgramRun, Verdict, EXIT_ERROR};
use list::{CommandList, ListEntry};
use progress::Progress;
use report::{Part, Report, Row, REPORT_HTML};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// Runs `glint diff --batch`; returns the exit status.
pub(crate) fn run_batch(settings: &DiffSettings, request: &BatchRequest, glint_exe: &Path) -> i32 {
    let (report, out_dir) = match render_list(settings, request, glint_exe) {
        Ok(done) => done,
        Err(error) => {
            eprintln!("glint diff: {error}");
            return EXIT_ERROR;
        }
    };
    let shard = request.shard.map(|s| format!("shard {s} of {}: ", request.list.display())).unwrap_or_default();
    println!("{shard}{}; report: {}", report.summary.line(), out_dir.join(REPORT_HTML).display());
    report.exit_status()
}

/// Runs `glint diff --merge`; returns the exit status.
pub(crate) fn merge(dirs: &[PathBuf], out_dir: &Path) -> i32 {
    let merged = std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("cannot create {}: {e}", out_dir.display()))
        .and_then(|()| report::merge(dirs, out_dir))
        .and_then(|merged| merged.report.save(out_dir).map(|()| merged));
    match merged {
        Ok(merged) => {
            for gap in &merged.gaps {
                eprintln!("glint diff: {gap}");
            }
            let report = &merged.report;
            println!("{}; report: {}", report.summary.line(), out_dir.join(REPORT_HTML).display());
            if merged.gaps.is_empty() {
                report.exit_status()
            } else {
                EXIT_ERROR
            }
        }
        Err(error) => {
            eprintln!("glint diff: {error}");
            EXIT_ERROR
        }
    }
}

/// Renders the request's part of the list and saves the report; returns it and where it is.
fn render_list(settings: &DiffSettings, request: &BatchRequest, glint_exe: &Path) -> Result<(Report, PathBuf), String> {
    let list = CommandList::read(&request.list)?;
    std::fs::create_dir_all(&settings.out_dir).map_err(|e| format!("cannot create {}: {e}", settings.out_dir.display()))?;
    // Absolute, as the programs run in the list's directory.
    let out_dir = std::path::absolute(&settings.out_dir).map_err(|e| format!("{}: {e}", settings.out_dir.display()))?;
    let batch = Batch { settings, list_dir: list.dir()?, out_dir: out_dir.clone(), glint_exe, list_digest: &list.digest };
    let rows = batch.render_all(&list.shard(request.shard), request.jobs);
    let part = Part {
        list: list.path.to_string_lossy().into_owned(),
        list_digest: list.digest.clone(),
        programs_in_list: list.entries.len(),
        shard: request.shard,
        driver: settings.driver.clone(),
        max_off1_pct: settings.tolerance.max_beyond1_pct,
        max_off8_pct: settings.tolerance.max_beyond8_pct,
    };
    let report = Report::new(vec![part], rows);
    report.save(&out_dir)?;
    Ok((report, out_dir))
}

/// What every program of one batch shares.
struct Batch<'a> {
    settings: &'a DiffSettings,
    list_dir: PathBuf,
    out_dir: PathBuf,
    glint_exe: &'a Path,
    list_digest: &'a str,
}

impl Batch<'_> {
    /// Renders `entries`, `jobs` at a time; returns their rows in the list's order.
    fn render_all(&self, entries: &[&ListEntry], jobs: usize) -> Vec<Row> {
        let progress = Progress::start(entries.len());
        let next = AtomicUsize::new(0);
        let rows = Mutex::new(Vec::with_capacity(entries.len()));
        std::thread::scope(|scope| {
            for _ in 0..jobs.clamp(1, entries.len().max(1)) {
                scope.spawn(|| {
                    while let Some(entry) = entries.get(next.fetch_add(1, Ordering::Relaxed)) {
                        let row = self.render(entry);
                        progress.finished(&row, &entry.display());
                        rows.lock().unwrap_or_else(|e| e.into_inner()).push(row);
                    }
                });
            }
        });
        progress.end();
        let mut rows = rows.into_inner().unwrap_or_else(|e| e.into_inner());
        rows.sort_by_key(|row| row.line);
        rows
    }

    /// One program, as `glint diff -- PROGRAM` would compare it alone.
    fn render(&self, entry: &ListEntry) -> Row {
        let dir_name = entry.dir_name();
        let dir = self.out_dir.join(&dir_name);
        // The directory is this entry's alone; clearing it keeps an earlier batch's images
        // out of this one's row.
        let _ = std::fs::remove_dir_all(&dir);
        let settings = DiffSettings { out_dir: dir.clone(), json: false, ..self.settings.clone() };
        let program = ProgramRun {
            command: entry.command.clone(),
            input_script: entry.input_script.as_ref().map(PathBuf::from),
            working_dir: Some(self.list_dir.clone()),
        };
        let started = Instant::now();
        let outcome = run_diff(&settings, &Compared::Program(program), self.glint_exe);
        let seconds = started.elapsed().as_secs_f64();
        let written = |file: &str| dir.join(file).exists().then(|| format!("{dir_name}/{file}"));
        let (status, error, summary, figures) = match outcome {
            Ok(outcome) => {
                let tolerance = &settings.tolerance;
                let figures = Figures::of(&outcome.comparison, tolerance);
                (outcome.verdict(tolerance), None, Some(outcome.summary_line(tolerance)), Some(figures))
            }
            Err(error) => (Verdict::Error, Some(error), None, None),
        };
        Row {
            list_digest: self.list_digest.to_string(),
            line: entry.line,
            command: entry.command.clone(),
            input_script: entry.input_script.clone(),
            status,
            error,
            summary,
            figures,
            seconds,
            glint_image: written("glint.png"),
            reference_image: written("osmesa.png"),
            heat_map: if status == Verdict::Error { None } else { written("heat.png") },
            dir: dir_name,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::diff::{diff_with, EXIT_BEYOND, EXIT_WITHIN};
    use crate::cli::fake_glint::{args, uniform, FakeGlint};

    const LIST: &str = "# programs of the fake glint\n./same\n./beyond -x\n\nfail\n./same < keys.txt\n./beyond\n";

    /// A fake whose programs draw alike on both sides, but for `beyond`.
    fn fake(test: &str) -> FakeGlint {
        let image = uniform(10, 10, [0, 0, 0, 255]);
        let fake = FakeGlint::new(test, &image, &image);
        let mut marked = image.clone();
        marked.set_pixel(3, 3, [200, 0, 0, 255]);
        fake.draws("beyond", "glint", &marked);
        std::fs::write(fake.dir.join("list.txt"), LIST).unwrap();
        fake
    }

    fn glint_diff(fake: &FakeGlint, list: &[&str]) -> i32 {
        diff_with(&args(list), &fake.exe)
    }

    fn path(fake: &FakeGlint, name: &str) -> String {
        fake.dir.join(name).to_string_lossy().into_owned()
    }

    #[test]
    fn a_batch_reports_every_program_of_the_list() {
        let fake = fake("batch");
        let out = path(&fake, "out");
        assert_eq!(glint_diff(&fake, &["--batch", &path(&fake, "list.txt"), "-j", "2", "--out-dir", &out, "--timeout", "5"]), EXIT_ERROR);
        let report = Report::load(Path::new(&out)).unwrap();
        let found: Vec<(usize, Verdict)> = report.rows.iter().map(|r| (r.line, r.status)).collect();
        use Verdict::*;
        assert_eq!(found, vec![(2, Within), (3, Beyond), (5, Error), (6, Within), (7, Beyond)]);
        let beyond = &report.rows[1];
        assert_eq!(beyond.command, args(&["./beyond", "-x"]));
        assert_eq!(beyond.figures.as_ref().map(|f| f.off_beyond_8), Some(1));
        assert!(beyond.summary.as_deref().unwrap_or("").contains("BEYOND TOLERANCE"));
        assert_eq!(beyond.heat_map.as_deref(), Some("0003-beyond/heat.png"));
        assert!(report.rows[2].error.as_deref().unwrap_or("").contains("boom in glint"));
        assert_eq!(report.rows[2].heat_map, None);
        // Each program ran in the list's directory, with its input script.
        let stdout = std::fs::read_to_string(Path::new(&out).join("0006-same/glint.stdout")).unwrap();
        assert_eq!(stdout, format!("input keys.txt\nran ./same with glint in {}\n", fake.dir.display()));
        assert_eq!(report.parts[0].programs_in_list, 5);
        assert!(Path::new(&out).join("report.html").is_file());
    }

    #[test]
    fn shards_merge_into_the_whole_batch() {
        let fake = fake("shards");
        let list = path(&fake, "list.txt");
        let whole = path(&fake, "whole");
        glint_diff(&fake, &["--batch", &list, "--out-dir", &whole]);
        for k in 1..=3 {
            let shard = format!("{k}/3");
            let status = glint_diff(&fake, &["--batch", &list, "--shard", &shard, "--out-dir", &path(&fake, &format!("s{k}"))]);
            assert_eq!(status, [EXIT_WITHIN, EXIT_BEYOND, EXIT_ERROR][k - 1], "shard {shard}");
        }
        let all = path(&fake, "all");
        let shards = [path(&fake, "s3"), path(&fake, "s1"), path(&fake, "s2")];
        let mut merge = vec!["--merge", &shards[0], &shards[1], &shards[2], "--out-dir", &all];
        assert_eq!(glint_diff(&fake, &merge), EXIT_ERROR);
        let whole = Report::load(Path::new(&whole)).unwrap();
        let merged = Report::load(Path::new(&all)).unwrap();
        let comparable = |report: &Report| -> Vec<_> {
            report.rows.iter().map(|r| (r.line, r.status, r.figures.clone(), r.command.clone())).collect()
        };
        assert_eq!(comparable(&merged), comparable(&whole));
        assert_eq!(merged.summary, whole.summary);
        assert_eq!(merged.rows[0].glint_image.as_deref(), Some("../s1/0002-same/glint.png"));
        // A missing shard leaves a report of the rest, and the exit status says it is not whole.
        merge.remove(1);
        assert_eq!(glint_diff(&fake, &merge), EXIT_ERROR);
        assert_eq!(Report::load(Path::new(&all)).unwrap().rows.len(), 4);
    }

    #[test]
    fn a_bad_list_renders_nothing() {
        let fake = fake("bad-list");
        std::fs::write(fake.dir.join("list.txt"), "./same\n./beyond 'x\n").unwrap();
        let out = path(&fake, "out");
        assert_eq!(glint_diff(&fake, &["--batch", &path(&fake, "list.txt"), "--out-dir", &out]), EXIT_ERROR);
        assert!(!Path::new(&out).exists());
    }
}
