//! The count of an occlusion query (GL_SAMPLES_PASSED): the fragments that pass the depth and
//! stencil tests (and the alpha test before them) while the query is active. Band jobs on
//! several threads each count their band's and add their count when they end.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

/// One active query's count, shared by the states drawn while it is active. Two counters are
/// equal when they are the same counter (a derived state equal to the last is the last).
#[derive(Clone, Debug, Default)]
pub struct SampleCounter(Arc<AtomicU64>);

impl PartialEq for SampleCounter {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl SampleCounter {
    pub fn add(&self, samples: u64) {
        if samples != 0 {
            self.0.fetch_add(samples, Ordering::Relaxed);
        }
    }

    /// The count so far: complete once the framebuffer has drawn what was queued.
    pub fn samples(&self) -> u64 {
        self.0.load(Ordering::Relaxed)
    }
}
