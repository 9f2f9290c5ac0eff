//! How a batch shows its progress on stderr: a bar on a terminal, with each program that is
//! not within tolerance printed above it; otherwise (a pipe, a log file, CI) one plain line a
//! program, which a log keeps and a person can grep.

use super::report::Row;
use crate::cli::diff::Verdict;
use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

pub struct Progress {
    total: usize,
    done: AtomicUsize,
    failed: AtomicUsize,
    /// None: plain lines.
    bar: Option<ProgressBar>,
}

impl Progress {
    pub fn start(total: usize) -> Progress {
        let interactive = std::io::stderr().is_terminal()
            && std::env::var_os("CI").is_none_or(|ci| ci.is_empty())
            && std::env::var("TERM").map_or(true, |term| term != "dumb");
        let bar = interactive.then(|| {
            let bar = ProgressBar::new(total as u64);
            if let Ok(style) = ProgressStyle::with_template("{bar:40} {pos}/{len} programs, {msg} ({elapsed}, about {eta} left)") {
                bar.set_style(style);
            }
            bar.set_message("none failed");
            bar.enable_steady_tick(Duration::from_millis(250));
            bar
        });
        Progress { total, done: AtomicUsize::new(0), failed: AtomicUsize::new(0), bar }
    }

    /// Notes that `row` (the list line `command`) is done.
    pub fn finished(&self, row: &Row, command: &str) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        let not_within = usize::from(row.status != Verdict::Within);
        let failed = self.failed.fetch_add(not_within, Ordering::Relaxed) + not_within;
        let line = format!("[{done}/{}] {}", self.total, describe(row, command));
        match &self.bar {
            None => eprintln!("{line}"),
            Some(bar) => {
                if row.status != Verdict::Within {
                    bar.println(line);
                }
                bar.set_message(format!("{failed} not within tolerance"));
                bar.inc(1);
            }
        }
    }

    pub fn end(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// "beyond  line 7: ./spin -n 3: identical 97.21% ..." or the error.
fn describe(row: &Row, command: &str) -> String {
    let status = match row.status {
        Verdict::Within => "within",
        Verdict::Beyond => "BEYOND",
        Verdict::Error => "ERROR ",
    };
    let detail = row.summary.as_deref().or(row.error.as_deref()).unwrap_or("");
    format!("{status}  line {}: {command}: {detail}", row.line)
}
