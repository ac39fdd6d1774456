//! The job widget every panel worker uses: its [`Worker`], the Cancel
//! button and the progress while it runs, the stale note once the inputs
//! changed, and the app's one repaint policy for background work.
//!
//! A panel keeps a [`PanelJob`] where it kept a bare worker (it derefs to
//! it, so `busy`, `wait`, `progress`, `latest` read the same), draws
//! [`PanelJob::controls`] in its toolbar and [`stale_note`] over a result
//! of other inputs; while a job runs the panel is repainted every
//! [`REPAINT_EVERY`], and not at all once every job is done.

use std::ops::{Deref, DerefMut};
use std::time::{Duration, Instant};

use super::map::colour;
use crate::app::worker::{Job, Worker};

/// How often a panel with a running job is repainted (its progress, its
/// columns as they come): every panel the same.
pub const REPAINT_EVERY: Duration = Duration::from_millis(100);

/// How a running job shows its progress beside its Cancel button.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Meter {
    /// The Cancel button's label.
    pub cancel: &'static str,
    /// What the job counts ("cells", "values"; "" for a bare `done/total`),
    /// or None for a job that counts nothing (the time it has run shows).
    pub unit: Option<&'static str>,
    /// The bar's width (points; None: egui's default).
    pub width: Option<f32>,
    /// What the bar says once every unit is done but the job is not
    /// (a last step that counts nothing), if not the count.
    pub finishing: Option<&'static str>,
}

impl Meter {
    /// A bar of `done/total unit`, `width` points wide.
    pub const fn counting(unit: &'static str, width: f32) -> Self {
        Self {
            cancel: "Cancel",
            unit: Some(unit),
            width: Some(width),
            finishing: None,
        }
    }

    /// A bar of a bare `done/total`, as wide as egui makes it.
    pub const fn bare() -> Self {
        Self {
            cancel: "Cancel",
            unit: Some(""),
            width: None,
            finishing: None,
        }
    }

    /// A job that counts nothing: the seconds it has run.
    pub const fn timed() -> Self {
        Self {
            cancel: "Cancel",
            unit: None,
            width: None,
            finishing: None,
        }
    }
}

/// A panel's background job (see the module docs).
pub struct PanelJob<Q, T> {
    worker: Worker<Q, T>,
    /// When the newest request was sent.
    started: Instant,
}

impl<Q: Send + 'static, T: Send + 'static> PanelJob<Q, T> {
    /// Starts the thread `name` running `job` on each request.
    pub fn spawn<F>(name: &str, job: F) -> Self
    where
        F: FnMut(Q, &Job) -> Option<T> + Send + 'static,
    {
        Self {
            worker: Worker::spawn(name, job),
            started: Instant::now(),
        }
    }

    /// Asks for `input`, cancelling whatever ran before (see
    /// [`Worker::request`]).
    pub fn request(&mut self, input: Q) -> Result<u64, String> {
        self.started = Instant::now();
        self.worker.request(input)
    }

    /// While a job runs: the Cancel button and its progress, and the
    /// repaint that keeps them moving; true when Cancel was clicked (the
    /// job is cancelled already). Nothing once it is done.
    pub fn controls(&mut self, ui: &mut egui::Ui, meter: Meter) -> bool {
        if !self.worker.busy() {
            return false;
        }
        if ui.button(meter.cancel).clicked() {
            self.worker.cancel();
            return true;
        }
        let (done, total) = self.worker.progress();
        match meter.unit {
            Some(unit) => {
                let text = match meter.finishing {
                    Some(t) if total > 0 && done == total => t.to_string(),
                    _ if unit.is_empty() => format!("{done}/{total}"),
                    _ => format!("{done}/{total} {unit}"),
                };
                let frac = if total > 0 {
                    done as f32 / total as f32
                } else {
                    0.0
                };
                let bar = egui::ProgressBar::new(frac).text(text);
                ui.add(match meter.width {
                    Some(w) => bar.desired_width(w),
                    None => bar,
                });
            }
            None => {
                ui.label(format!(
                    "running {:.0} s",
                    self.started.elapsed().as_secs_f64()
                ));
            }
        }
        keep_painting(ui.ctx(), true);
        false
    }
}

impl<Q, T> Deref for PanelJob<Q, T> {
    type Target = Worker<Q, T>;
    fn deref(&self) -> &Worker<Q, T> {
        &self.worker
    }
}

impl<Q, T> DerefMut for PanelJob<Q, T> {
    fn deref_mut(&mut self) -> &mut Worker<Q, T> {
        &mut self.worker
    }
}

/// The repaint policy for background work: while `running`, paint again
/// after [`REPAINT_EVERY`]; otherwise ask for nothing (an idle app draws
/// no frames).
pub fn keep_painting(ctx: &egui::Context, running: bool) {
    if running {
        ctx.request_repaint_after(REPAINT_EVERY);
    }
}

/// The warning line over a result whose inputs have changed since.
pub fn stale_note(ui: &mut egui::Ui, text: impl Into<egui::RichText>) {
    ui.colored_label(colour(crate::theme::WARNING), text);
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The delay the last of a few frames of `job`'s controls asks for
    /// (the first frames of a context lay themselves out again).
    fn repaint_after(ctx: &egui::Context, job: &mut PanelJob<(), ()>) -> Duration {
        let mut delay = Duration::ZERO;
        for _ in 0..3 {
            let out = ctx.run_ui(egui::RawInput::default(), |ui| {
                job.controls(ui, Meter::bare());
            });
            delay = out
                .viewport_output
                .get(&egui::ViewportId::ROOT)
                .map_or(Duration::MAX, |v| v.repaint_delay);
            out.drop_without_applying_deltas();
        }
        delay
    }

    /// A panel whose job runs is painted again after the common interval
    /// (the Studies tab painted every frame), an idle or cancelled one
    /// asks for no frame.
    #[test]
    fn a_running_job_repaints_at_the_common_interval_and_an_idle_one_never() {
        let mut job: PanelJob<(), ()> = PanelJob::spawn("test-panel-job", |_, job| {
            while !job.cancelled() {
                std::thread::sleep(Duration::from_millis(1));
            }
            None
        });
        let ctx = egui::Context::default();
        assert_eq!(repaint_after(&ctx, &mut job), Duration::MAX);
        job.request(()).unwrap();
        assert!(job.busy());
        assert_eq!(repaint_after(&ctx, &mut job), REPAINT_EVERY);
        job.cancel();
        assert!(!job.busy());
        assert_eq!(repaint_after(&ctx, &mut job), Duration::MAX);
    }
}
