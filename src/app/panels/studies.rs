//! The Studies panel: one of the Section 6 studies (settle, modes,
//! spectrum, lobes, modulation) at the current parameters, or swept in one
//! of v, mu, beta, gamma, on a background [`PanelJob`] (newest request only,
//! progress, cancel). A single run shows the study's own plot; a sweep
//! plots the study's figure against the swept parameter, and clicking a
//! point of it sets that parameter in the session. The studies run with
//! the session's effects (the impacts, when switched on), and the panel
//! says which. Bad input (no points, gamma <= 0) and studies without an
//! answer (no steady state within the time limit) show as an error line;
//! a study of the steady oscillation at a stable equilibrium is refused
//! by the analysis ([`Study::run`]) as on the command line.

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoints, Points};

use super::job::{Meter, PanelJob};
use super::map::colour;
use super::Panel;
use crate::analysis::studies::lobes::LobeOptions;
use crate::analysis::studies::modulation::ModulationOptions;
use crate::analysis::studies::settle::SettleOptions;
use crate::analysis::studies::spectrum::SpectrumOptions;
use crate::analysis::studies::{Lobes, Modes, Modulation, RunSpec, Settle, Spectrum, Study};
use crate::analysis::{grid_value, AnalysisError};
use crate::app::session::Session;
use crate::app::worker::Job;
use crate::figures::palette;
use crate::model::{ImpactLaw, ParamName, Params};
use crate::sim::effects::Effects;

/// Most points of a sweep (each is a full study).
pub const MAX_SWEEP_POINTS: usize = 200;

/// Which study.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyKind {
    Settle,
    Modes,
    Spectrum,
    Lobes,
    Modulation,
}

impl StudyKind {
    pub const ALL: [StudyKind; 5] = [
        StudyKind::Settle,
        StudyKind::Modes,
        StudyKind::Spectrum,
        StudyKind::Lobes,
        StudyKind::Modulation,
    ];

    /// The analysis' name of the study ([`Study::NAME`]).
    pub fn name(self) -> &'static str {
        match self {
            StudyKind::Settle => Settle::NAME,
            StudyKind::Modes => Modes::NAME,
            StudyKind::Spectrum => Spectrum::NAME,
            StudyKind::Lobes => Lobes::NAME,
            StudyKind::Modulation => Modulation::NAME,
        }
    }

    /// What a sweep plots against the swept parameter ([`Study::FIGURE`]).
    pub fn figure(self) -> &'static str {
        match self {
            StudyKind::Settle => Settle::FIGURE,
            StudyKind::Modes => Modes::FIGURE,
            StudyKind::Spectrum => Spectrum::FIGURE,
            StudyKind::Lobes => Lobes::FIGURE,
            StudyKind::Modulation => Modulation::FIGURE,
        }
    }
}

/// A sweep as the user sets it up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepSpec {
    pub param: ParamName,
    pub from: f64,
    pub to: f64,
    pub points: usize,
}

impl SweepSpec {
    /// The parameter sets of the sweep, or why it cannot run.
    pub fn params(&self, p: &Params) -> Result<Vec<Params>, AnalysisError> {
        let bad = |why: String| AnalysisError::Setting { name: "sweep", why };
        if self.points == 0 {
            return Err(bad("a sweep needs at least one point, got 0".into()));
        }
        if self.points > MAX_SWEEP_POINTS {
            return Err(bad(format!(
                "at most {MAX_SWEEP_POINTS} points, got {}",
                self.points
            )));
        }
        if !(self.from.is_finite() && self.to.is_finite()) {
            return Err(bad("the sweep's ends must be finite numbers".into()));
        }
        let n = self.points;
        let name = self.param.name();
        (0..n)
            .map(|i| {
                let x = grid_value(self.from, self.to, n, i);
                if x <= 0.0 && self.param != ParamName::Mu {
                    return Err(bad(format!("{name} must be positive, got {x}")));
                }
                let q = self.param.with(p, x);
                q.validate()
                    .map_err(|e| bad(format!("{name} = {x}: {e}")))?;
                Ok(q)
            })
            .collect()
    }
}

/// What the worker is asked for.
#[derive(Debug, Clone)]
pub struct StudyRequest {
    pub kind: StudyKind,
    /// One set for a single run, several for a sweep.
    pub params: Vec<Params>,
    pub sweep: Option<ParamName>,
    /// The impacts of the session's effects (None: off).
    pub impact: Option<ImpactLaw>,
}

/// Which effects the studies run with, in words.
pub fn effects_text(impact: Option<&ImpactLaw>) -> String {
    match impact {
        Some(l) => format!(
            "with impacts (gap {} m, restitution {})",
            l.gap, l.restitution
        ),
        None => "without impacts".into(),
    }
}

/// A finished study, ready to draw.
#[derive(Debug, Clone, Default)]
pub struct StudyOutcome {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    /// The curves of the plot: name and points.
    pub curves: Curves,
    /// A sweep's points (parameter, figure): the clickable ones.
    pub points: Vec<[f64; 2]>,
    pub sweep: Option<ParamName>,
    /// Lines of text under the plot.
    pub summary: Vec<String>,
    /// Why the study has no answer (shown as the error line), if so.
    pub problem: Option<String>,
    /// The effects the study ran with, in words ([`effects_text`]).
    pub effects: String,
}

/// Named curves of a plot.
type Curves = Vec<(String, Vec<[f64; 2]>)>;

/// One study at one point: its figure, a line of text, a plot, and why
/// the figure is missing.
struct PointResult {
    figure: Option<f64>,
    text: String,
    note: String,
    /// x label, y label and the curves.
    plot: (String, String, Curves),
}

fn mm(x: f64) -> f64 {
    x * 1e3
}

/// The last `span` seconds of the recorded motion, component by component.
fn tail(t: &[f64], x: &[[f64; 4]], span: f64, f: impl Fn(&[f64; 4]) -> f64) -> Vec<[f64; 2]> {
    let t_end = t.last().copied().unwrap_or(0.0);
    t.iter()
        .zip(x)
        .filter(|(s, _)| **s >= t_end - span)
        .map(|(s, q)| [*s, f(q)])
        .collect()
}

fn run_one(
    kind: StudyKind,
    p: &Params,
    impact: Option<ImpactLaw>,
) -> Result<PointResult, AnalysisError> {
    let run = |spec: RunSpec| spec.with_impact(impact);
    Ok(match kind {
        StudyKind::Settle => {
            let o = SettleOptions {
                impact,
                ..SettleOptions::default()
            };
            let r = Settle::run(p, &o)?;
            PointResult {
                figure: Settle::figure(&r),
                text: Settle::summary(&r),
                note: r.note,
                plot: (
                    "t (s)".into(),
                    "x1' (m/s)".into(),
                    vec![("x1'".into(), r.trace)],
                ),
            }
        }
        StudyKind::Modes => {
            let r = Modes::run(p, &run(RunSpec::default()))?;
            let tr = &r.trace;
            PointResult {
                figure: Modes::figure(&r),
                text: Modes::summary(&r),
                note: r.note.clone(),
                plot: (
                    "t (s)".into(),
                    "x (mm)".into(),
                    vec![
                        ("x1".into(), tail(&tr.t, &tr.x, 2.0, |q| mm(q[0]))),
                        ("x2".into(), tail(&tr.t, &tr.x, 2.0, |q| mm(q[2]))),
                    ],
                ),
            }
        }
        StudyKind::Spectrum => {
            let d = SpectrumOptions::default();
            let r = Spectrum::run(
                p,
                &SpectrumOptions {
                    run: run(d.run),
                    ..d
                },
            )?;
            let fmax = r.peaks.iter().map(|q| q.freq_hz).fold(10.0, f64::max) * 1.5;
            PointResult {
                figure: Spectrum::figure(&r),
                text: Spectrum::summary(&r),
                note: r.note.clone(),
                plot: (
                    "frequency (Hz)".into(),
                    "amplitude of x1' (m/s)".into(),
                    vec![(
                        "spectrum".into(),
                        r.spectrum
                            .iter()
                            .filter(|q| q.0 <= fmax)
                            .map(|q| [q.0, q.1])
                            .collect(),
                    )],
                ),
            }
        }
        StudyKind::Lobes => {
            let d = LobeOptions::default();
            let r = Lobes::run(
                p,
                &LobeOptions {
                    run: run(d.run),
                    ..d
                },
            )?;
            PointResult {
                figure: Lobes::figure(&r),
                text: Lobes::summary(&r),
                note: r.note.clone(),
                plot: (
                    "x2 (mm)".into(),
                    "x2' (m/s)".into(),
                    vec![(
                        "striker".into(),
                        r.portrait.iter().map(|q| [mm(q.0), q.1]).collect(),
                    )],
                ),
            }
        }
        StudyKind::Modulation => {
            let d = ModulationOptions::default();
            let r = Modulation::run(
                p,
                &ModulationOptions {
                    run: run(d.run),
                    ..d
                },
            )?;
            let tr = &r.trace;
            PointResult {
                figure: Modulation::figure(&r),
                text: Modulation::summary(&r),
                note: r.note.clone(),
                plot: (
                    "t (s)".into(),
                    "x1' (m/s)".into(),
                    vec![
                        ("x1'".into(), tail(&tr.t, &tr.x, 1e9, |q| q[1])),
                        (
                            "envelope".into(),
                            r.envelope.iter().map(|q| [q.0, q.1]).collect(),
                        ),
                    ],
                ),
            }
        }
    })
}

/// The worker's job: every point of the request, counting progress and
/// stopping when a newer request cancels it.
pub fn run_study(req: StudyRequest, job: &Job) -> Option<Result<StudyOutcome, AnalysisError>> {
    job.context.start(req.params.len());
    let mut rows = Vec::with_capacity(req.params.len());
    for p in &req.params {
        if job.cancelled() {
            return None;
        }
        rows.push(run_one(req.kind, p, req.impact));
        job.context.advance();
    }
    Some(outcome(&req, rows))
}

fn outcome(
    req: &StudyRequest,
    rows: Vec<Result<PointResult, AnalysisError>>,
) -> Result<StudyOutcome, AnalysisError> {
    let kind = req.kind;
    let effects = effects_text(req.impact.as_ref());
    let Some(param) = req.sweep else {
        let r = rows
            .into_iter()
            .next()
            .ok_or_else(|| AnalysisError::Internal("no parameter set".into()))??;
        let (x_label, y_label, curves) = r.plot;
        let problem = r.figure.is_none().then(|| {
            if r.note.is_empty() {
                format!("{}: no answer at this point", kind.name())
            } else {
                format!("{}: {}", kind.name(), r.note)
            }
        });
        return Ok(StudyOutcome {
            title: format!("{} at the current parameters, {effects}", kind.name()),
            x_label,
            y_label,
            curves,
            points: vec![],
            sweep: None,
            summary: vec![r.text],
            problem,
            effects,
        });
    };
    let mut points = Vec::new();
    let mut missing = Vec::new();
    for (p, r) in req.params.iter().zip(rows) {
        let x = param.get(p);
        match r {
            Ok(PointResult {
                figure: Some(y), ..
            }) if y.is_finite() => points.push([x, y]),
            Ok(r) => missing.push(format!("{} = {x:.3}: {}", param.name(), r.note)),
            Err(e) => missing.push(format!("{} = {x:.3}: {e}", param.name())),
        }
    }
    let problem = (!missing.is_empty()).then(|| {
        format!(
            "{} of {} points have no {}; first: {}",
            missing.len(),
            req.params.len(),
            kind.figure(),
            missing[0]
        )
    });
    Ok(StudyOutcome {
        title: format!("{} swept in {}, {effects}", kind.name(), param.name()),
        x_label: param.name().into(),
        y_label: kind.figure().into(),
        curves: vec![(kind.figure().into(), points.clone())],
        points,
        sweep: Some(param),
        summary: vec!["click a point to set the parameter there".into()],
        problem,
        effects,
    })
}

type StudyReply = Result<StudyOutcome, AnalysisError>;

/// The panel's own state.
pub struct StudiesPanel {
    pub kind: StudyKind,
    /// Sweep instead of a single run.
    pub sweeping: bool,
    pub sweep: SweepSpec,
    /// The refused input or the failed study, shown as the error line.
    pub error: Option<String>,
    /// The plot's last transform (tests click through it).
    pub transform: Option<egui_plot::PlotTransform>,
    pub worker: PanelJob<StudyRequest, StudyReply>,
}

impl Default for StudiesPanel {
    fn default() -> Self {
        Self {
            kind: StudyKind::Spectrum,
            sweeping: false,
            sweep: SweepSpec {
                param: ParamName::Gamma,
                from: 0.8,
                to: 1.4,
                points: 7,
            },
            error: None,
            transform: None,
            worker: PanelJob::spawn("stickslip-studies", run_study),
        }
    }
}

impl Panel for StudiesPanel {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.show(ui, session);
    }
}

impl StudiesPanel {
    /// Starts the study set up in the panel at `p` with the impacts of
    /// `effects` (what the Run button does with the session's); a refused
    /// input becomes the error line.
    pub fn start(&mut self, p: &Params, effects: &Effects) {
        self.error = None;
        let params = if self.sweeping {
            self.sweep.params(p)
        } else {
            p.validate().map(|()| vec![*p]).map_err(AnalysisError::from)
        };
        let req = match params {
            Ok(params) => StudyRequest {
                kind: self.kind,
                params,
                sweep: self.sweeping.then_some(self.sweep.param),
                impact: effects.impact,
            },
            Err(e) => {
                self.error = Some(e.to_string());
                return;
            }
        };
        if let Err(e) = self.worker.request(req) {
            self.error = Some(e);
        }
    }

    /// The newest finished outcome, if it succeeded.
    pub fn outcome(&self) -> Option<&StudyOutcome> {
        self.worker.latest().and_then(|r| r.value.as_ref().ok())
    }

    /// The error line: refused input, a failed study or one with no answer.
    pub fn error_line(&self) -> Option<String> {
        if let Some(e) = &self.error {
            return Some(e.clone());
        }
        match self.worker.latest().map(|r| &r.value) {
            // No steady oscillation to study: a refusal, in the
            // analysis' words (as the command line says it).
            Some(Err(e @ AnalysisError::NotFound(_))) => Some(e.to_string()),
            Some(Err(e)) => Some(format!("the study failed: {e}")),
            Some(Ok(o)) => o.problem.clone(),
            None => None,
        }
    }

    fn show(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.worker.poll();
        ui.heading("Studies (Section 6)");
        ui.horizontal_wrapped(|ui| {
            egui::ComboBox::from_label("study")
                .selected_text(self.kind.name())
                .show_ui(ui, |ui| {
                    for k in StudyKind::ALL {
                        ui.selectable_value(&mut self.kind, k, k.name());
                    }
                });
            ui.checkbox(&mut self.sweeping, "sweep");
        });
        if self.sweeping {
            ui.horizontal_wrapped(|ui| {
                egui::ComboBox::from_label("in")
                    .selected_text(self.sweep.param.name())
                    .show_ui(ui, |ui| {
                        for q in ParamName::SWEPT {
                            ui.selectable_value(&mut self.sweep.param, q, q.name());
                        }
                    });
                ui.add(
                    egui::DragValue::new(&mut self.sweep.from)
                        .speed(0.01)
                        .prefix("from "),
                );
                ui.add(
                    egui::DragValue::new(&mut self.sweep.to)
                        .speed(0.01)
                        .prefix("to "),
                );
                ui.add(
                    egui::DragValue::new(&mut self.sweep.points)
                        .range(0..=MAX_SWEEP_POINTS)
                        .suffix(" points"),
                );
            });
        }
        ui.horizontal(|ui| {
            if ui.button("Run study").clicked() {
                self.start(&session.params(), &session.requested().effects);
            }
            self.worker.controls(ui, Meter::bare());
        });
        let effects = session.requested().effects;
        ui.small(format!(
            "runs {}{}",
            effects_text(effects.impact.as_ref()),
            if effects.striker {
                ""
            } else {
                ", with the striker (the studies need it; the scene has it off)"
            }
        ));
        if let Some(e) = self.error_line() {
            ui.colored_label(colour(crate::theme::ERROR), e);
        }
        let Some(o) = self.outcome().cloned() else {
            ui.label("pick a study and press Run");
            return;
        };
        ui.label(&o.title);
        self.plot(ui, session, &o);
        for line in &o.summary {
            ui.small(line);
        }
    }

    fn plot(&mut self, ui: &mut egui::Ui, session: &mut Session, o: &StudyOutcome) {
        let height = (ui.available_width() * 0.75).clamp(140.0, 320.0);
        let response = Plot::new("study_plot")
            .height(height)
            .allow_drag(o.sweep.is_none())
            .allow_zoom(o.sweep.is_none())
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .x_axis_label(o.x_label.as_str())
            .y_axis_label(o.y_label.as_str())
            .show(ui, |plot| {
                for (k, (name, pts)) in o.curves.iter().enumerate() {
                    plot.line(
                        Line::new(name.as_str(), PlotPoints::new(pts.clone()))
                            .color(series_colour(k))
                            .width(1.5),
                    );
                }
                if !o.points.is_empty() {
                    plot.points(
                        Points::new("sweep points", PlotPoints::new(o.points.clone()))
                            .color(series_colour(0))
                            .radius(4.0),
                    );
                }
            });
        self.transform = Some(response.transform);
        let r = &response.response;
        let (Some(param), Some(pos)) = (o.sweep, r.interact_pointer_pos()) else {
            return;
        };
        if !r.clicked() {
            return;
        }
        // The sweep point nearest on screen, within 12 points.
        let t = response.transform;
        let nearest = o
            .points
            .iter()
            .map(|q| {
                let s = t.position_from_point(&egui_plot::PlotPoint::new(q[0], q[1]));
                (s.distance(pos), q[0])
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        if let Some((_, x)) = nearest.filter(|(d, _)| *d <= 12.0) {
            session.apply_params(param.with(&session.params(), x));
        }
    }
}

/// The plot's series colours: the palette's curve colours.
fn series_colour(k: usize) -> Color32 {
    use crate::analysis::CurveKind;
    let kinds = [CurveKind::GS, CurveKind::H, CurveKind::SS];
    colour(palette::curve(kinds[k % kinds.len()]))
}
