//! The context a long computation runs in: one stop request and one
//! progress count, shared by the caller and every thread of the run.
//!
//! The CLI and the app make a live [`JobContext`] and put it in
//! [`AnalysisOptions::cancel`](super::AnalysisOptions); a computation
//! calls [`JobContext::check`] between slices of work (1 s of simulated
//! time, a Newton iteration, a cell) and counts what it finished with
//! [`JobContext::start`] and [`JobContext::advance`]; the caller reads
//! [`JobContext::progress`] to show it and calls [`JobContext::cancel`]
//! when the answer is no longer wanted. One style for all of them: no
//! callbacks, no separate progress argument.

use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::Arc;

use super::AnalysisError;

/// A cooperative stop request and a progress count shared with a running
/// analysis (clones share them; cheap to pass to rayon threads).
///
/// The default context is inert: never cancelled, counts nothing, reports
/// (0, 0). It is not a setting: any two compare equal.
#[derive(Clone, Default)]
pub struct JobContext {
    stop: Option<Arc<Stop>>,
    count: Option<Arc<Count>>,
}

#[derive(Default)]
struct Stop {
    flag: AtomicBool,
    /// Checks made so far (one per slice of work started or refused).
    checks: AtomicU64,
    /// `checks` when the flag was set.
    at_cancel: AtomicU64,
}

/// Units of work finished, of `total`.
#[derive(Default)]
struct Count {
    done: AtomicUsize,
    total: AtomicUsize,
}

impl JobContext {
    /// A live context (clones share it).
    pub fn new() -> Self {
        Self {
            stop: Some(Arc::default()),
            count: Some(Arc::default()),
        }
    }

    /// The same stop request without the progress count: for a long
    /// computation run inside another that counts its own units (the
    /// basins of each cell of a map).
    pub fn quiet(&self) -> Self {
        Self {
            stop: self.stop.clone(),
            count: None,
        }
    }

    /// Asks the analysis holding a clone of this context to stop.
    pub fn cancel(&self) {
        if let Some(s) = &self.stop {
            s.flag.store(true, Ordering::SeqCst);
            s.at_cancel
                .store(s.checks.load(Ordering::SeqCst), Ordering::SeqCst);
        }
    }

    /// Whether [`JobContext::cancel`] was called (not counted as a check).
    pub fn is_cancelled(&self) -> bool {
        self.stop
            .as_ref()
            .is_some_and(|s| s.flag.load(Ordering::SeqCst))
    }

    /// Called before each slice of work: `Err(Cancelled)` once cancelled.
    pub fn check(&self) -> Result<(), AnalysisError> {
        let Some(s) = &self.stop else {
            return Ok(());
        };
        s.checks.fetch_add(1, Ordering::SeqCst);
        if s.flag.load(Ordering::SeqCst) {
            return Err(AnalysisError::Cancelled);
        }
        Ok(())
    }

    /// Checks made so far, and how many of them came after the cancel
    /// (a well-behaved analysis makes at most one: the one that stops it).
    pub fn checks(&self) -> (u64, u64) {
        self.stop.as_ref().map_or((0, 0), |s| {
            let n = s.checks.load(Ordering::SeqCst);
            let after = if s.flag.load(Ordering::SeqCst) {
                n - s.at_cancel.load(Ordering::SeqCst).min(n)
            } else {
                0
            };
            (n, after)
        })
    }

    /// A run of `total` units starts: nothing is done yet.
    pub fn start(&self, total: usize) {
        if let Some(s) = &self.count {
            s.total.store(total, Ordering::Relaxed);
            s.done.store(0, Ordering::Relaxed);
        }
    }

    /// Sets the total alone (a caller that runs the work in parts, each
    /// part counting on from where the last one ended).
    pub fn set_total(&self, total: usize) {
        if let Some(s) = &self.count {
            s.total.store(total, Ordering::Relaxed);
        }
    }

    /// One more unit is finished; returns how many are now.
    pub fn advance(&self) -> usize {
        self.count
            .as_ref()
            .map_or(0, |s| s.done.fetch_add(1, Ordering::Relaxed) + 1)
    }

    /// Sets how many units are finished (a run that skips work it found
    /// already done).
    pub fn set_done(&self, done: usize) {
        if let Some(s) = &self.count {
            s.done.store(done, Ordering::Relaxed);
        }
    }

    /// (done, total) as the run reported them.
    pub fn progress(&self) -> (usize, usize) {
        self.count.as_ref().map_or((0, 0), |s| {
            (
                s.done.load(Ordering::Relaxed),
                s.total.load(Ordering::Relaxed),
            )
        })
    }
}

impl PartialEq for JobContext {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl fmt::Debug for JobContext {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (done, total) = self.progress();
        write!(
            f,
            "JobContext(cancelled: {}, {done}/{total})",
            self.is_cancelled()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cancelled_context_refuses_the_next_check() {
        let c = JobContext::new();
        let shared = c.clone();
        assert!(shared.check().is_ok());
        assert!(shared.check().is_ok());
        c.cancel();
        assert!(c.is_cancelled() && shared.is_cancelled());
        assert_eq!(shared.check(), Err(AnalysisError::Cancelled));
        assert_eq!(c.checks(), (3, 1));
        let inert = JobContext::default();
        inert.cancel();
        assert!(inert.check().is_ok() && !inert.is_cancelled());
    }

    #[test]
    fn progress_is_shared_and_the_inert_context_counts_nothing() {
        let c = JobContext::new();
        let shared = c.clone();
        shared.start(4);
        assert_eq!(shared.advance(), 1);
        assert_eq!(shared.advance(), 2);
        assert_eq!(c.progress(), (2, 4));
        c.start(3);
        assert_eq!(shared.progress(), (0, 3));
        let quiet = c.quiet();
        quiet.start(9);
        quiet.advance();
        assert_eq!(c.progress(), (0, 3));
        c.cancel();
        assert!(quiet.is_cancelled());
        let inert = JobContext::default();
        inert.start(5);
        assert_eq!(inert.advance(), 0);
        assert_eq!(inert.progress(), (0, 0));
    }
}
