//! A long computation's progress on stderr, read from its job context:
//! one style for every command (`map: 40/96 cells`, redrawn in place).

use std::time::Duration;

use crate::analysis::JobContext;

/// How often the line is redrawn.
const EVERY: Duration = Duration::from_millis(200);

/// What the line says: `{what}: {done}/{total} {unit}`, shown only for
/// runs of at least `from` units (a short run says nothing).
#[derive(Debug, Clone, Copy)]
pub struct Meter {
    pub what: &'static str,
    pub unit: &'static str,
    pub from: usize,
}

impl Meter {
    /// A meter shown for every run.
    pub const fn new(what: &'static str, unit: &'static str) -> Self {
        Self {
            what,
            unit,
            from: 0,
        }
    }

    /// A meter shown for runs of at least `from` units.
    pub const fn at_least(self, from: usize) -> Self {
        Self { from, ..self }
    }

    /// Runs `work` with the live context `job` (the one in its options)
    /// on a scoped thread, redrawing the line while it runs and ending it
    /// with the final count when anything was drawn; Err when the work
    /// panicked.
    pub fn run<R: Send>(
        &self,
        job: &JobContext,
        work: impl FnOnce() -> R + Send,
    ) -> std::thread::Result<R> {
        std::thread::scope(|s| {
            let handle = s.spawn(work);
            let mut drawn = false;
            while !handle.is_finished() {
                std::thread::sleep(EVERY);
                drawn |= self.draw(job);
            }
            if drawn {
                self.draw(job);
                eprintln!();
            }
            handle.join()
        })
    }

    /// Draws the line; false when the run is too short to show.
    fn draw(&self, job: &JobContext) -> bool {
        let (done, total) = job.progress();
        if total == 0 || total < self.from {
            return false;
        }
        eprint!("\r{}: {done}/{total} {}", self.what, self.unit);
        true
    }
}
