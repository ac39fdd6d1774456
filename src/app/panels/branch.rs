//! The branch view of the Diagram tab: the orbit the machine settles to
//! from its stuck start ([`analysis::branch_start`], the CLI's `orbit
//! --continue` start: impacting with the impacts on, else the cycle
//! without impacts) continued in a chosen parameter over a chosen range
//! on a background [`PanelJob`], with
//! progress and cancel. A chosen measure (period, largest |multiplier|,
//! delivered power, the closing velocities, min y, the near miss) is
//! plotted against the parameter, stable solid and unstable dashed, with
//! the special points marked and labelled (F fold, PD period doubling, NS
//! Neimark-Sacker, G grazing, S stick onset) and the parameter's current
//! value as a line. Clicking a point of the branch sets the parameter.

use std::time::Duration;

use egui_plot::{
    Line, LineStyle, MarkerShape, PlotBounds, PlotPoint, PlotPoints, PlotTransform, Points, Text,
    VLine,
};

use super::diagram::{around, line_picker, machine_of, new_scene, set_value};
use super::job::{Meter, PanelJob};
use super::map::{colour, still_plot};
use super::Panel;
use crate::analysis::{
    self, AnalysisError, AnalysisOptions, Branch, BranchPoint, CurveKind, MAX_BRANCH_STEPS,
};
use crate::app::session::Session;
use crate::app::worker::Job;
use crate::figures::palette;
use crate::model::{Machine, MachineParam, ParamName};
use crate::sim::Mode;

/// What the vertical axis shows of each branch point (the CLI's
/// `--measure` list).
use crate::analysis::BranchMeasure;

/// What the worker is asked.
#[derive(Debug, Clone, PartialEq)]
pub struct BranchRequest {
    pub machine: Machine,
    pub param: MachineParam,
    pub range: (f64, f64),
    pub steps: usize,
}

/// A finished continuation and what it was asked.
#[derive(Debug, Clone)]
pub struct BranchResult {
    pub request: BranchRequest,
    pub result: Result<Branch, String>,
}

/// The worker's job: the orbit the machine settles to, then its branch.
pub fn run_branch(req: BranchRequest, job: &Job) -> Option<BranchResult> {
    let result = branch_of(&req, job);
    if job.cancelled() || matches!(result, Err(AnalysisError::Cancelled)) {
        return None;
    }
    let result = result.map_err(|e| e.to_string());
    Some(BranchResult {
        request: req,
        result,
    })
}

fn branch_of(req: &BranchRequest, job: &Job) -> Result<Branch, AnalysisError> {
    let m = &req.machine;
    let opts = AnalysisOptions {
        cancel: job.context.clone(),
        impact: m.impact,
        ..AnalysisOptions::default()
    };
    // The orbit the CLI's `orbit --continue` starts from too: impacting
    // with the impacts on, else the cycle without impacts.
    let start = analysis::branch_start(m, &opts)?;
    start.follow(m, req.param, req.range, req.steps, &opts)
}

/// The panel's own state.
pub struct BranchPanel {
    pub param: MachineParam,
    pub from: f64,
    pub to: f64,
    /// Continuation steps each way at most.
    pub steps: usize,
    pub measure: BranchMeasure,
    /// The plot's last transform (tests click through it).
    pub transform: Option<PlotTransform>,
    /// The branch point under the pointer.
    pub hover: Option<String>,
    /// A refused input.
    pub error: Option<String>,
    cancelled: bool,
    worker: PanelJob<BranchRequest, BranchResult>,
    scene_serial: Option<u64>,
}

impl Default for BranchPanel {
    fn default() -> Self {
        Self {
            param: MachineParam::Physical(ParamName::Mu),
            from: 0.15,
            to: 0.45,
            steps: 200,
            measure: BranchMeasure::Period,
            transform: None,
            hover: None,
            error: None,
            cancelled: false,
            worker: PanelJob::spawn("stickslip-branch", run_branch),
            scene_serial: None,
        }
    }
}

impl Panel for BranchPanel {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.show(ui, session);
    }
}

impl BranchPanel {
    /// Starts afresh on a scene load, the range around the new point.
    pub fn follow(&mut self, session: &Session) {
        if !new_scene(self, |p| &mut p.scene_serial, session) {
            return;
        }
        (self.from, self.to) = around(self.param, &machine_of(session));
    }

    /// Whether a branch is being computed.
    pub fn busy(&self) -> bool {
        self.worker.busy()
    }

    /// Waits up to `timeout` for the newest branch (tests).
    pub fn wait(&mut self, timeout: Duration) -> bool {
        self.worker.wait(timeout)
    }

    /// The newest finished continuation.
    pub fn result(&self) -> Option<&BranchResult> {
        self.worker.latest().map(|r| &r.value)
    }

    /// The branch shown (None before one finished, or when it failed).
    pub fn branch(&self) -> Option<&Branch> {
        self.result().and_then(|r| r.result.as_ref().ok())
    }

    /// Continues the current orbit over the range shown (what Run does);
    /// bad input is refused before any work.
    pub fn run(&mut self, session: &Session) {
        self.error = None;
        let machine = machine_of(session);
        let name = self.param.name();
        let Some(here) = self.param.get(&machine) else {
            self.error = Some(format!("{name} is the impact law's, but impacts are off"));
            return;
        };
        if !(self.from.is_finite() && self.to.is_finite() && self.from < self.to) {
            self.error = Some(format!(
                "range: {name} from {} to {} is no range (from < to, both finite)",
                self.from, self.to
            ));
            return;
        }
        if !(self.from..=self.to).contains(&here) {
            self.error = Some(format!(
                "range: the current {name} = {here} lies outside {} to {}",
                self.from, self.to
            ));
            return;
        }
        for x in [self.from, self.to] {
            if let Err(e) = self.param.with(&machine, x) {
                self.error = Some(format!("range: {name} = {x}: {e}"));
                return;
            }
        }
        let req = BranchRequest {
            machine,
            param: self.param,
            range: (self.from, self.to),
            steps: self.steps.clamp(2, MAX_BRANCH_STEPS),
        };
        self.cancelled = false;
        if let Err(e) = self.worker.request(req) {
            self.error = Some(e);
        }
    }

    fn show(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.worker.poll();
        ui.heading("Branch of the current orbit");
        self.settings(ui, session);
        if let Some(e) = &self.error {
            ui.colored_label(colour(crate::theme::ERROR), e);
        }
        ui.small(self.status(session));
        self.plot(ui, session);
        ui.small(
            "solid: stable, dashed: unstable; F fold, PD period doubling, \
             NS Neimark-Sacker, G grazing, S stick onset",
        );
        let help = "click a point of the branch: set the parameter";
        ui.small(self.hover.clone().unwrap_or_else(|| help.into()));
    }

    fn settings(&mut self, ui: &mut egui::Ui, session: &Session) {
        let m = machine_of(session);
        ui.horizontal_wrapped(|ui| {
            let line = (&mut self.param, &mut self.from, &mut self.to);
            line_picker(ui, "continue in", "branch_param", line, &m);
        });
        ui.horizontal_wrapped(|ui| {
            let name = ui.label("shows").id;
            egui::ComboBox::from_id_salt("branch_measure")
                .width(80.0)
                .selected_text(self.measure.name())
                .show_ui(ui, |ui| {
                    for q in BranchMeasure::ALL {
                        ui.selectable_value(&mut self.measure, q, q.name());
                    }
                })
                .response
                .labelled_by(name);
            ui.add(
                egui::DragValue::new(&mut self.steps)
                    .range(2..=MAX_BRANCH_STEPS)
                    .suffix(" steps"),
            );
            if ui.button("Run branch").clicked() {
                self.run(session);
            }
            if !self.cancelled && self.worker.controls(ui, Meter::timed()) {
                self.cancelled = true;
            }
        });
    }

    /// One line: what is shown, how each end ended, whether it is stale.
    fn status(&self, session: &Session) -> String {
        let Some(r) = self.result() else {
            return if self.worker.busy() {
                "finding the orbit and continuing it...".into()
            } else {
                "pick the parameter and the range, then Run".into()
            };
        };
        let name = r.request.param.name();
        let mut s = match &r.result {
            Err(e) => format!("the branch failed: {e}"),
            Ok(b) => {
                let specials: Vec<String> = b
                    .specials
                    .iter()
                    .map(|p| format!("{} at {:.4}", p.kind.tag(), p.value))
                    .collect();
                let ends: Vec<String> = b.ends.iter().map(|e| e.describe(name, Some(4))).collect();
                format!(
                    "{} points in {name}; {}; ends: {}",
                    b.points.len(),
                    if specials.is_empty() {
                        "no special point".into()
                    } else {
                        specials.join(", ")
                    },
                    ends.join("; ")
                )
            }
        };
        if self.cancelled {
            s += "; the newer run was cancelled";
        } else if self.worker.busy() {
            s += "; running again...";
        }
        let now = machine_of(session);
        let same = r
            .request
            .param
            .get(&r.request.machine)
            .and_then(|x| r.request.param.with(&now, x).ok())
            .is_some_and(|m| m == r.request.machine);
        if !same {
            s += "; the other parameters changed since: Run to follow them";
        }
        s
    }

    fn plot(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        let measure = self.measure;
        let param = self.result().map_or(self.param, |r| r.request.param);
        let here = param.get(&machine_of(session));
        let branch = self.branch().cloned();
        // The range asked for and a margin, so a label at its end shows.
        let (a, b) = self
            .result()
            .map_or((self.from, self.to), |r| r.request.range);
        let pad = 0.06 * (b - a);
        let ys = branch
            .iter()
            .flat_map(|b| b.points.iter().flat_map(|p| measure.values(p)));
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), y| {
            (l.min(y), h.max(y))
        });
        let y = if lo.is_finite() && hi > lo {
            let m = 0.08 * (hi - lo);
            (lo - m, hi + m)
        } else if lo.is_finite() {
            (lo - 0.1 * lo.abs().max(1e-3), lo + 0.1 * lo.abs().max(1e-3))
        } else {
            (0.0, 1.0)
        };
        let bounds = PlotBounds::from_min_max([a - pad, y.0], [b + pad, y.1]);
        let height = (ui.available_width() * 0.8).clamp(160.0, 420.0);
        let response = still_plot("branch_plot", height)
            .x_axis_label(param.label())
            .y_axis_label(measure.label())
            .show(ui, |plot| {
                plot.set_plot_bounds(bounds);
                if let Some(b) = &branch {
                    for (i, (stable, pts)) in segments(b, measure).into_iter().enumerate() {
                        let (name, style) = if stable {
                            ("stable", LineStyle::Solid)
                        } else {
                            ("unstable", LineStyle::dashed_dense())
                        };
                        plot.line(
                            Line::new(name, PlotPoints::new(pts))
                                .color(colour(palette::curve(CurveKind::GS)))
                                .style(style)
                                .width(2.0)
                                .id(("branch", i)),
                        );
                    }
                    let marks = specials(b, measure);
                    for (i, (label, at)) in marks.into_iter().enumerate() {
                        let red = colour(palette::curve(CurveKind::H));
                        plot.points(
                            Points::new(label, PlotPoints::new(vec![at]))
                                .color(red)
                                .radius(4.0)
                                .shape(MarkerShape::Circle)
                                .id(("special", i)),
                        );
                        plot.text(
                            Text::new(label, PlotPoint::new(at[0], at[1]), format!(" {label}"))
                                .color(red)
                                .anchor(egui::Align2::LEFT_BOTTOM)
                                .id(("special label", i)),
                        );
                    }
                }
                if let Some(x) = here {
                    plot.vline(
                        VLine::new(format!("current {}", param.name()), x)
                            .color(colour(crate::theme::mode(Mode::SlipPos)))
                            .style(LineStyle::dashed_loose())
                            .width(1.5),
                    );
                }
            });
        let t = response.transform;
        self.transform = Some(t);
        let r = &response.response;
        let near = |pos| {
            branch
                .as_ref()
                .and_then(|b| nearest(b, measure, &t, pos).cloned())
        };
        self.hover = r.hover_pos().and_then(near).map(|p| describe(param, &p));
        if r.clicked() {
            if let Some(p) = r.interact_pointer_pos().and_then(near) {
                set_value(session, param, p.value);
            }
        }
    }
}

/// Runs of equal stability as polylines of (value, measure), each joined
/// to the next at the point where stability changes; one run per impact
/// for w-.
pub fn segments(b: &Branch, m: BranchMeasure) -> Vec<(bool, Vec<[f64; 2]>)> {
    let lines = b
        .points
        .iter()
        .map(|p| m.values(p).len())
        .max()
        .unwrap_or(0);
    let mut out: Vec<(bool, Vec<[f64; 2]>)> = Vec::new();
    for k in 0..lines {
        let mut run: Option<(bool, Vec<[f64; 2]>)> = None;
        for p in &b.points {
            let Some(&y) = m.values(p).get(k) else {
                out.extend(run.take());
                continue;
            };
            let xy = [p.value, y];
            match &mut run {
                Some((s, pts)) if *s == p.stable => pts.push(xy),
                Some((_, pts)) => {
                    pts.push(xy);
                    let done = run.replace((p.stable, vec![xy]));
                    out.extend(done);
                }
                None => run = Some((p.stable, vec![xy])),
            }
        }
        out.extend(run);
    }
    out
}

/// Each special point's label and place: its value, the measure there
/// interpolated between the branch points it lies between.
pub fn specials(b: &Branch, m: BranchMeasure) -> Vec<(&'static str, [f64; 2])> {
    b.specials
        .iter()
        .filter_map(|s| {
            let (p, q) = (b.points.get(s.between.0)?, b.points.get(s.between.1)?);
            let yp = *m.values(p).first()?;
            let yq = m.values(q).first().copied().unwrap_or(yp);
            let f = if q.value != p.value {
                ((s.value - p.value) / (q.value - p.value)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            Some((s.kind.tag(), [s.value, yp + f * (yq - yp)]))
        })
        .collect()
}

/// The branch point nearest `pos` on screen, within 12 points.
fn nearest<'a>(
    b: &'a Branch,
    m: BranchMeasure,
    t: &PlotTransform,
    pos: egui::Pos2,
) -> Option<&'a BranchPoint> {
    b.points
        .iter()
        .flat_map(|p| m.values(p).into_iter().map(move |y| (p, y)))
        .map(|(p, y)| {
            (
                t.position_from_point(&PlotPoint::new(p.value, y))
                    .distance(pos),
                p,
            )
        })
        .filter(|(d, _)| *d <= 12.0)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, p)| p)
}

/// A branch point in words.
fn describe(q: MachineParam, p: &BranchPoint) -> String {
    let rho = p.multipliers.first().map_or(0.0, |m| m.norm());
    format!(
        "{} = {:.5}: {} impact{} in T = {:.4} s, max |rho| {rho:.3} ({}), {:.2} W",
        q.name(),
        p.value,
        p.impacts,
        if p.impacts == 1 { "" } else { "s" },
        p.period,
        if p.stable { "stable" } else { "unstable" },
        p.delivered_power
    )
}
