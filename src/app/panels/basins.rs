//! The readout's Basins section: coexisting attractors at the current
//! point, on demand. Find attractors runs [`analysis::basins`] (K seeded
//! starts from the box around the equilibrium, the `basins` command's
//! defaults) on its own [`Worker`] for the session's parameters and impact
//! law, with progress and cancel, and lists each attractor found: its
//! class, period, impacts per period, basin fraction and largest exponent,
//! in the basin figures' colours. Changing the parameters cancels a run
//! that is going and marks a finished one as stale.

use std::time::Duration;

use egui::{Color32, RichText};

use super::diagram::machine_of;
use super::job::{stale_note, Meter, PanelJob};
use super::map::colour;
use crate::analysis::{
    self, cell_basin_spec, AnalysisError, AnalysisOptions, AttractorClass, BasinAttractor,
    BasinReport, BasinSpec, Exponent,
};
use crate::app::session::Session;
use crate::app::worker::Job;
use crate::figures::palette;
use crate::model::Machine;
use crate::units::{plain, quantity};

/// Most starts a run may take from the panel (each is a run of its own).
pub const MAX_STARTS: usize = 4096;

/// A finished study and the machine it was made for.
#[derive(Debug, Clone)]
pub struct BasinsResult {
    pub machine: Machine,
    pub spec: BasinSpec,
    pub result: Result<BasinReport, AnalysisError>,
}

type Request = (Machine, BasinSpec);

/// The worker's job: the study, its starts counted into the progress.
pub fn run_basins((machine, spec): Request, job: &Job) -> Option<BasinsResult> {
    let opts = AnalysisOptions {
        impact: machine.impact,
        ..job.options()
    };
    match analysis::basins(&machine, &spec, &opts) {
        Err(AnalysisError::Cancelled) => None,
        _ if job.cancelled() => None,
        r => Some(BasinsResult {
            machine,
            spec,
            result: r.map(|(report, _)| report),
        }),
    }
}

/// The section's own state.
pub struct BasinsSection {
    /// Starts in the sample (K).
    pub starts: usize,
    /// Seed of the sample (the same seed, the same starts).
    pub seed: u64,
    /// The machine of the run going or last asked for.
    asked: Option<Machine>,
    /// A run was stopped (by Cancel or by a parameter change): why.
    pub stopped: Option<String>,
    worker: PanelJob<Request, BasinsResult>,
}

impl Default for BasinsSection {
    fn default() -> Self {
        Self {
            starts: 16,
            seed: 1,
            asked: None,
            stopped: None,
            worker: PanelJob::spawn("stickslip-basins", run_basins),
        }
    }
}

impl BasinsSection {
    /// Starts the study for the session's current point (what the button
    /// does); a refusal shows as the result.
    pub fn run(&mut self, session: &Session) {
        let machine = machine_of(session);
        let spec = BasinSpec {
            starts: self.starts,
            seed: self.seed,
            ..cell_basin_spec(self.starts, machine.impact.is_some())
        };
        self.stopped = None;
        self.asked = Some(machine);
        if let Err(e) = self.worker.request((machine, spec)) {
            self.stopped = Some(e);
        }
    }

    /// Stops the run going (its reply is dropped).
    pub fn cancel(&mut self, why: &str) {
        if self.worker.busy() {
            self.worker.cancel();
            self.stopped = Some(why.into());
        }
    }

    /// Whether a study is running.
    pub fn busy(&self) -> bool {
        self.worker.busy()
    }

    /// Waits up to `timeout` for the running study (tests).
    pub fn wait(&mut self, timeout: Duration) -> bool {
        self.worker.wait(timeout)
    }

    /// (done, total) starts of the running study.
    pub fn progress(&self) -> (usize, usize) {
        self.worker.progress()
    }

    /// The newest finished study (it may be of another point: see
    /// [`BasinsSection::stale`]).
    pub fn result(&self) -> Option<&BasinsResult> {
        self.worker.latest().map(|r| &r.value)
    }

    /// Whether the finished study shown is of other parameters than the
    /// session's now.
    pub fn stale(&self, session: &Session) -> bool {
        self.result()
            .is_some_and(|r| r.machine != machine_of(session))
    }

    /// Takes in a finished study; a run for parameters the session has
    /// left is cancelled.
    fn update(&mut self, session: &Session) {
        self.worker.poll();
        if self.worker.busy() && self.asked.is_some_and(|m| m != machine_of(session)) {
            self.cancel("cancelled: the parameters changed while it ran");
        }
    }

    /// The collapsible section at the end of the readout.
    pub fn ui(&mut self, ui: &mut egui::Ui, session: &Session) {
        self.update(session);
        // Folded or not, a running study is looked at until it is done.
        super::job::keep_painting(ui.ctx(), self.worker.busy());
        egui::CollapsingHeader::new("Basins: coexisting attractors")
            .id_salt("readout_basins")
            .default_open(false)
            .show(ui, |ui| self.body(ui, session));
    }

    fn body(&mut self, ui: &mut egui::Ui, session: &Session) {
        ui.horizontal_wrapped(|ui| {
            ui.add(
                egui::DragValue::new(&mut self.starts)
                    .range(1..=MAX_STARTS)
                    .prefix("K = ")
                    .suffix(" starts"),
            );
            ui.add(egui::DragValue::new(&mut self.seed).prefix("seed "));
            if ui.button("Find attractors").clicked() {
                self.run(session);
            }
            let meter = Meter {
                finishing: Some("measuring the attractors"),
                ..Meter::counting("starts", 110.0)
            };
            if self.worker.controls(ui, meter) {
                self.stopped = Some("cancelled".into());
            }
        });
        ui.small(
            "starts from the box ±(30 mm, 1 m/s, 30 mm, 1 m/s) around the equilibrium; \
             100 s transient, 600 s at most each",
        );
        if let Some(why) = &self.stopped {
            ui.small(why.as_str());
        }
        let Some(r) = self.result() else {
            return;
        };
        if self.stale(session) {
            stale_note(
                ui,
                format!(
                    "stale: for v = {}, mu = {}; the parameters changed since",
                    quantity(Some(r.machine.params.v), "m/s"),
                    plain(r.machine.params.mu)
                ),
            );
        }
        match &r.result {
            Ok(report) => attractors(ui, report, r.spec.starts),
            Err(e) => {
                ui.colored_label(colour(crate::theme::ERROR), format!("basins failed: {e}"));
            }
        }
    }
}

/// The attractors as a bar of basin fractions and one row each.
fn attractors(ui: &mut egui::Ui, report: &BasinReport, starts: usize) {
    let list = &report.attractors;
    let settled = list
        .iter()
        .filter(|a| a.class != AttractorClass::Transient)
        .count();
    ui.label(match settled {
        0 => format!("no attractor settled among {starts} starts"),
        1 => format!("one attractor among {starts} starts"),
        n => format!("{n} coexisting attractors among {starts} starts"),
    });
    fraction_bar(ui, list);
    egui::Grid::new("basins_attractors")
        .num_columns(6)
        .spacing([8.0, 2.0])
        .show(ui, |ui| {
            for h in ["", "class", "period", "impacts", "basin", "lambda1"] {
                ui.label(RichText::new(h).weak());
            }
            ui.end_row();
            for a in list {
                row(ui, a);
                ui.end_row();
            }
        });
    for a in list.iter().filter(|a| a.note.is_some()) {
        if let Some(n) = &a.note {
            ui.small(format!("{}: {n}", a.id));
        }
    }
}

/// The colour attractor `a` takes in the basin figures.
pub fn attractor_colour(a: &BasinAttractor) -> Color32 {
    colour(palette::attractor(
        a.id,
        a.class == AttractorClass::Transient,
    ))
}

fn row(ui: &mut egui::Ui, a: &BasinAttractor) {
    ui.label(
        RichText::new(format!(" {} ", a.id))
            .background_color(attractor_colour(a))
            .color(colour(crate::theme::ON_REGIME)),
    );
    ui.label(a.class.name());
    ui.label(quantity(a.period, "s"));
    ui.label(a.impacts_per_period.map_or("-".into(), |k| k.to_string()));
    ui.label(format!("{:.0} %", 100.0 * a.fraction));
    ui.label(lambda_text(a));
}

/// The largest exponent with its spread ("-inf" for a stick collapse).
fn lambda_text(a: &BasinAttractor) -> String {
    match (a.lambda1, a.lambda1_spread) {
        (Some(Exponent::MinusInfinity), _) => "-inf".into(),
        (Some(Exponent::Finite(l)), Some(s)) if s > 0.0 => format!("{l:.4} ± {s:.1e} /s"),
        (Some(Exponent::Finite(l)), _) => format!("{l:.4} /s"),
        (None, _) => "-".into(),
    }
}

/// One bar across, each attractor's share of the starts in its colour.
fn fraction_bar(ui: &mut egui::Ui, list: &[BasinAttractor]) {
    let width = ui.available_width().min(300.0);
    let (rect, _) = ui.allocate_exact_size(egui::vec2(width, 10.0), egui::Sense::hover());
    let mut x = rect.left();
    for a in list {
        let w = (a.fraction as f32 * width).max(0.0);
        let r =
            egui::Rect::from_min_max(egui::pos2(x, rect.top()), egui::pos2(x + w, rect.bottom()));
        ui.painter().rect_filled(r, 0.0, attractor_colour(a));
        x += w;
    }
}
