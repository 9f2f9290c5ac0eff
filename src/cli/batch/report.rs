//! report.json: what a batch (or a merge of batches) found, one row a program. The HTML page
//! is made from it, and `--merge` reads it back.
//!
//! Paths in a report (a row's directory and images) are relative to the report's own
//! directory, so the directory can be moved or copied whole, and a merge rewrites them
//! relative to where the joined report goes.

use super::list::Shard;
use crate::cli::diff::{Figures, Verdict};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use crate::cli::paths::relative_path;
use std::path::{Path, PathBuf};

/// Bumped when a field changes meaning, so that a merge refuses reports it would misread.
pub const REPORT_FORMAT: u32 = 1;
pub const REPORT_JSON: &str = "report.json";
pub const REPORT_HTML: &str = "report.html";

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Report {
    pub report_format: u32,
    pub glint_version: String,
    pub summary: Summary,
    /// The batches the rows come from: one for a batch, one per shard for a merge.
    pub parts: Vec<Part>,
    /// In the lists' order.
    pub rows: Vec<Row>,
}

/// One batch run: a list, or one shard of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Part {
    /// The list's path as the batch was given it.
    pub list: String,
    /// See [`super::list::CommandList::digest`].
    pub list_digest: String,
    pub programs_in_list: usize,
    pub shard: Option<Shard>,
    pub driver: String,
    pub max_off1_pct: f64,
    pub max_off8_pct: f64,
}

/// How many rows came to each verdict.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    pub programs: usize,
    pub within: usize,
    pub beyond: usize,
    /// Could not render (either side), or the frames differ in size.
    pub error: usize,
}

/// One program's comparison.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub list_digest: String,
    /// Its line in the list.
    pub line: usize,
    pub command: Vec<String>,
    pub input_script: Option<String>,
    pub status: Verdict,
    /// Why there is nothing to compare, for the status `error`.
    pub error: Option<String>,
    /// The line `glint diff` prints for the program alone.
    pub summary: Option<String>,
    pub figures: Option<Figures>,
    /// Wall-clock time of both renders and the comparison.
    pub seconds: f64,
    /// The directory with the row's images and each side's stdout and stderr.
    pub dir: String,
    /// Each image that was written.
    pub glint_image: Option<String>,
    pub reference_image: Option<String>,
    pub heat_map: Option<String>,
}

impl Summary {
    pub fn of(rows: &[Row]) -> Summary {
        let count = |verdict: Verdict| rows.iter().filter(|r| r.status == verdict).count();
        Summary {
            programs: rows.len(),
            within: count(Verdict::Within),
            beyond: count(Verdict::Beyond),
            error: count(Verdict::Error),
        }
    }

    /// "12 programs: 9 within tolerance, 2 beyond, 1 could not render".
    pub fn line(&self) -> String {
        let programs = if self.programs == 1 { "program" } else { "programs" };
        format!(
            "{} {programs}: {} within tolerance, {} beyond, {} could not render",
            self.programs, self.within, self.beyond, self.error
        )
    }
}

impl Report {
    pub fn new(parts: Vec<Part>, rows: Vec<Row>) -> Report {
        Report {
            report_format: REPORT_FORMAT,
            glint_version: env!("CARGO_PKG_VERSION").to_string(),
            summary: Summary::of(&rows),
            parts,
            rows,
        }
    }

    /// `glint diff`'s exit status for the whole report: the worst row's.
    pub fn exit_status(&self) -> i32 {
        self.rows.iter().map(|row| row.status.exit_status()).max().unwrap_or(crate::cli::diff::EXIT_WITHIN)
    }

    pub fn load(dir: &Path) -> Result<Report, String> {
        let path = dir.join(REPORT_JSON);
        let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let report: Report =
            serde_json::from_str(&text).map_err(|e| format!("{} is not a glint diff report: {e}", path.display()))?;
        if report.report_format != REPORT_FORMAT {
            return Err(format!(
                "{} is in report format {}, this glint reads format {REPORT_FORMAT}",
                path.display(),
                report.report_format
            ));
        }
        Ok(report)
    }

    /// Writes report.json and report.html into `dir`, each whole or not at all.
    pub fn save(&self, dir: &Path) -> Result<(), String> {
        let json = serde_json::to_string_pretty(self).map_err(|e| format!("cannot write the report: {e}"))?;
        write_whole(&dir.join(REPORT_JSON), &(json + "\n"))?;
        write_whole(&dir.join(REPORT_HTML), &super::html::page(self))
    }
}

/// Writes through a temporary file and a rename, so that a reader (or a shard's job killed
/// half-way) never sees half a report.
fn write_whole(path: &Path, text: &str) -> Result<(), String> {
    let partial = path.with_extension("partial");
    std::fs::write(&partial, text)
        .and_then(|()| std::fs::rename(&partial, path))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// The joined report, and what keeps it from being whole (missing shards).
#[derive(Debug)]
pub struct Merged {
    pub report: Report,
    pub gaps: Vec<String>,
}

/// Joins the reports in `dirs` into one for `out_dir`; refuses a program that two of them
/// both ran, which means a shard was given twice.
pub fn merge(dirs: &[PathBuf], out_dir: &Path) -> Result<Merged, String> {
    let out = canonical(out_dir)?;
    let mut parts = Vec::new();
    let mut rows = Vec::new();
    let mut seen: BTreeMap<(String, usize), PathBuf> = BTreeMap::new();
    for dir in dirs {
        let source = canonical(dir)?;
        if source == out {
            return Err(format!("--out-dir {} is one of the reports to merge; give another", out_dir.display()));
        }
        let report = Report::load(dir)?;
        for row in report.rows {
            let key = (row.list_digest.clone(), row.line);
            if let Some(first) = seen.insert(key, dir.clone()) {
                return Err(format!(
                    "line {} of {} is in both {} and {}: was a shard given twice?",
                    row.line,
                    list_name(&report.parts, &row.list_digest),
                    first.display(),
                    dir.display()
                ));
            }
            rows.push(row.rebased(&source, &out));
        }
        parts.extend(report.parts);
    }
    let order = |digest: &str| parts.iter().position(|p: &Part| p.list_digest == digest);
    rows.sort_by_key(|row| (order(&row.list_digest), row.line));
    let gaps = gaps(&parts);
    Ok(Merged { report: Report::new(parts, rows), gaps })
}

fn list_name<'a>(parts: &'a [Part], digest: &str) -> &'a str {
    parts.iter().find(|p| p.list_digest == digest).map_or("the list", |p| p.list.as_str())
}

/// The shards that the parts of each list lack.
fn gaps(parts: &[Part]) -> Vec<String> {
    let mut by_list: BTreeMap<&str, Vec<&Part>> = BTreeMap::new();
    for part in parts {
        by_list.entry(&part.list_digest).or_default().push(part);
    }
    let mut gaps = Vec::new();
    for list_parts in by_list.values() {
        if list_parts.iter().any(|p| p.shard.is_none()) {
            continue;
        }
        let name = &list_parts[0].list;
        let counts: BTreeSet<usize> = list_parts.iter().filter_map(|p| p.shard).map(|s| s.count).collect();
        if counts.len() > 1 {
            gaps.push(format!("the shards of {name} split it in different numbers of parts: {counts:?}"));
            continue;
        }
        let count = counts.first().copied().unwrap_or(0);
        let present: BTreeSet<usize> = list_parts.iter().filter_map(|p| p.shard).map(|s| s.index).collect();
        let missing: Vec<String> = (1..=count).filter(|k| !present.contains(k)).map(|k| format!("{k}/{count}")).collect();
        if !missing.is_empty() {
            gaps.push(format!("{name} is missing shard {}", missing.join(", ")));
        }
    }
    gaps
}

fn canonical(dir: &Path) -> Result<PathBuf, String> {
    dir.canonicalize().map_err(|e| format!("cannot open {}: {e}", dir.display()))
}

impl Row {
    /// The row with its paths relative to `to` instead of `from` (both canonical).
    fn rebased(self, from: &Path, to: &Path) -> Row {
        let rebase = |path: Option<String>| path.map(|p| relative_path(&from.join(p), to));
        Row {
            dir: relative_path(&from.join(&self.dir), to),
            glint_image: rebase(self.glint_image),
            reference_image: rebase(self.reference_image),
            heat_map: rebase(self.heat_map),
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn part(digest: &str, shard: Option<(usize, usize)>) -> Part {
        Part {
            list: format!("{digest}.txt"),
            list_digest: digest.to_string(),
            programs_in_list: 4,
            shard: shard.map(|(index, count)| Shard { index, count }),
            driver: "softpipe".to_string(),
            max_off1_pct: 0.1,
            max_off8_pct: 0.1,
        }
    }

    fn row(digest: &str, line: usize, status: Verdict) -> Row {
        let dir = format!("{line:04}-p");
        Row {
            list_digest: digest.to_string(),
            line,
            command: vec!["./p".to_string()],
            input_script: None,
            status,
            error: (status == Verdict::Error).then(|| "glint could not render".to_string()),
            summary: None,
            figures: None,
            seconds: 0.5,
            glint_image: Some(format!("{dir}/glint.png")),
            reference_image: None,
            heat_map: None,
            dir,
        }
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("glint-report-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    fn save(dir: &Path, parts: Vec<Part>, rows: Vec<Row>) {
        std::fs::create_dir_all(dir).unwrap();
        Report::new(parts, rows).save(dir).unwrap();
    }

    #[test]
    fn summaries_and_exit_status() {
        let rows = vec![row("l", 1, Verdict::Within), row("l", 2, Verdict::Beyond), row("l", 3, Verdict::Within)];
        let report = Report::new(vec![part("l", None)], rows.clone());
        assert_eq!(report.summary.line(), "3 programs: 2 within tolerance, 1 beyond, 0 could not render");
        assert_eq!(report.exit_status(), 1);
        assert_eq!(Report::new(vec![], rows[..1].to_vec()).exit_status(), 0);
        assert_eq!(Report::new(vec![], vec![rows[1].clone(), row("l", 4, Verdict::Error)]).exit_status(), 2);
        assert_eq!(Report::new(vec![], vec![]).exit_status(), 0, "an empty shard found nothing wrong");
    }

    #[test]
    fn a_report_reads_back_as_written() {
        let dir = scratch("roundtrip");
        let report = Report::new(vec![part("l", Some((1, 2)))], vec![row("l", 3, Verdict::Error)]);
        report.save(&dir).unwrap();
        assert_eq!(Report::load(&dir).unwrap(), report);
        assert!(dir.join(REPORT_HTML).exists());
        std::fs::write(dir.join(REPORT_JSON), "{\"rows\": []}").unwrap();
        assert!(Report::load(&dir).unwrap_err().contains("is not a glint diff report"));
        let newer = serde_json::to_string(&Report { report_format: 99, ..report }).unwrap();
        std::fs::write(dir.join(REPORT_JSON), newer).unwrap();
        assert!(Report::load(&dir).unwrap_err().contains("report format 99"));
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn merging_shards_joins_rows_in_list_order_with_paths_from_the_new_report() {
        let root = scratch("merge");
        save(&root.join("s2"), vec![part("l", Some((2, 2)))], vec![row("l", 2, Verdict::Beyond), row("l", 4, Verdict::Within)]);
        save(&root.join("s1"), vec![part("l", Some((1, 2)))], vec![row("l", 1, Verdict::Within), row("l", 3, Verdict::Error)]);
        let out = root.join("all");
        std::fs::create_dir_all(&out).unwrap();
        let merged = merge(&[root.join("s2"), root.join("s1")], &out).unwrap();
        assert!(merged.gaps.is_empty(), "{:?}", merged.gaps);
        let report = merged.report;
        assert_eq!(report.rows.iter().map(|r| r.line).collect::<Vec<_>>(), vec![1, 2, 3, 4]);
        assert_eq!(report.rows[0].dir, "../s1/0001-p");
        assert_eq!(report.rows[1].glint_image.as_deref(), Some("../s2/0002-p/glint.png"));
        assert_eq!(report.summary, Summary { programs: 4, within: 2, beyond: 1, error: 1 });
        assert_eq!(report.parts.len(), 2);
        // A merged report merges again, and its paths follow.
        save(&out, report.parts.clone(), report.rows.clone());
        let again = merge(&[out.clone()], &root).unwrap().report;
        assert_eq!(again.rows[0].dir, "s1/0001-p");
        std::fs::remove_dir_all(&root).unwrap();
    }

    #[test]
    fn merging_says_which_shards_are_missing_or_doubled() {
        let root = scratch("gaps");
        save(&root.join("a1"), vec![part("a", Some((1, 3)))], vec![row("a", 1, Verdict::Within)]);
        save(&root.join("a3"), vec![part("a", Some((3, 3)))], vec![row("a", 3, Verdict::Within)]);
        save(&root.join("b"), vec![part("b", None)], vec![row("b", 1, Verdict::Within)]);
        save(&root.join("c2"), vec![part("c", Some((2, 4)))], vec![]);
        save(&root.join("c1"), vec![part("c", Some((1, 2)))], vec![]);
        let out = root.join("out");
        std::fs::create_dir_all(&out).unwrap();
        let dirs = ["a1", "a3", "b", "c1", "c2"].map(|d| root.join(d));
        let merged = merge(&dirs, &out).unwrap();
        assert_eq!(
            merged.gaps,
            vec!["a.txt is missing shard 2/3".to_string(), "the shards of c.txt split it in different numbers of parts: {2, 4}".to_string()]
        );
        assert_eq!(merged.report.rows.len(), 3, "two lists' line 1 are different programs");
        let doubled = merge(&[root.join("a1"), root.join("a3"), root.join("a1")], &out).unwrap_err();
        assert!(doubled.contains("line 1 of a.txt is in both") && doubled.contains("given twice"), "{doubled}");
        assert!(merge(&[root.join("a1")], &root.join("a1")).unwrap_err().contains("is one of the reports"));
        assert!(merge(&[root.join("none")], &out).unwrap_err().contains("cannot open"));
        std::fs::remove_dir_all(&root).unwrap();
    }
}
