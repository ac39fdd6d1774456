//! The Diagram tab: the bifurcation (orbit) diagram along a line through
//! the current point. Pick the parameter (any of [`MachineParam::ALL`]),
//! its range and the section (impact, turning point or stick onset); Run
//! computes one value per pixel column of the plot on a background
//! [`Worker`] (newest request only), the columns showing as they finish,
//! with progress and cancel. Clicking a column sets that parameter in the
//! session; dragging a box zooms into it, recomputed there at the same
//! number of columns (full resolution), with back, forward and reset as
//! on the map. The parameter's current value is marked.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use egui_plot::{PlotBounds, PlotPoint, PlotPoints, PlotTransform, Points, VLine};

use super::job::{Meter, PanelJob};
use super::map::{box_polygon, colour, still_plot, BoxDrag, Gesture, ViewBox, ZoomHistory};
use super::Panel;
use crate::analysis::{
    diagram_each, grid_values, validate_diagram, AnalysisError, CurveKind, DiagramColumn,
    DiagramSpec, Direction, SectionCoord, SectionKind, SectionPoint,
};
use crate::app::session::Session;
use crate::app::worker::Job;
use crate::figures::palette;
use crate::model::{Machine, MachineParam, ParamName};
use crate::sim::effects::Effects;
use crate::sim::Mode;

/// Most columns of a diagram (each value is a run of its own).
pub const MAX_VALUES: usize = 400;
/// Fewest columns (a tiny panel still gets a diagram).
const MIN_VALUES: usize = 8;
/// Finished diagrams kept, so back and forward find them at once.
const KEPT: usize = 8;

/// A section point's value as the tab plots it: the analysis' coordinate
/// ([`SectionCoord`]), displacements in mm.
fn shown(c: SectionCoord, p: &SectionPoint) -> Option<f64> {
    let v = c.of(p)?;
    Some(match c {
        SectionCoord::X1 | SectionCoord::X2 => 1e3 * v,
        _ => v,
    })
}

/// The vertical axis' label, in the units of [`shown`].
fn coord_label(c: SectionCoord) -> &'static str {
    match c {
        SectionCoord::X1 => "x1 (mm)",
        SectionCoord::X2 => "x2 (mm)",
        SectionCoord::W => "w- = x2' - x1' before impact (m/s)",
        other => other.label(),
    }
}

fn section_label(s: SectionKind) -> &'static str {
    match s {
        SectionKind::Impact => "impact",
        SectionKind::Poincare => "poincare (x1' = 0)",
        SectionKind::Stick => "stick onset",
    }
}

/// What Run fixed: the machine the line goes through and how each value
/// is recorded; zooms recompute along the same line.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagramLine {
    pub machine: Machine,
    pub param: MachineParam,
    pub section: SectionKind,
    pub transient: f64,
    pub points: usize,
    pub follow: bool,
    pub both_ways: bool,
    /// Columns over any range (the plot's pixel width at Run).
    pub columns: usize,
    /// The range Run was given (the unzoomed view).
    pub range: (f64, f64),
}

impl DiagramLine {
    /// The spec over `(a, b)`: `columns` values of the CLI's noise-free
    /// grid ([`grid_values`]).
    pub fn spec(&self, (a, b): (f64, f64)) -> DiagramSpec {
        let n = self.columns.max(2);
        DiagramSpec {
            param: self.param,
            values: grid_values(a, b, n),
            section: self.section,
            transient: self.transient,
            points: self.points,
            follow: self.follow,
            both_ways: self.both_ways && self.follow,
        }
    }
}

/// What the worker is asked: the diagram and where its columns go as they
/// are made.
pub struct DiagramRequest {
    pub machine: Machine,
    pub spec: DiagramSpec,
    pub partial: Arc<Mutex<Vec<DiagramColumn>>>,
}

type Columns = Arc<Vec<DiagramColumn>>;
type DiagramReply = Result<Columns, AnalysisError>;
/// The columns of the running request, as the worker finishes them.
type Filling = Arc<Mutex<Vec<DiagramColumn>>>;

/// The worker's job: the diagram, each column handed over as it finishes.
pub fn run_diagram(req: DiagramRequest, job: &Job) -> Option<DiagramReply> {
    let opts = job.options();
    let each = |c: &DiagramColumn| {
        if let Ok(mut cols) = req.partial.lock() {
            cols.push(c.clone());
        }
    };
    let result = diagram_each(&req.machine, &req.spec, &opts, &each);
    (!job.cancelled()).then(|| result.map(Arc::new))
}

/// A box of the plot: the parameter's range (x) and the coordinate's (y).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotBox {
    pub x: (f64, f64),
    pub y: (f64, f64),
}

/// Whether the session loaded another scene since `panel` last looked
/// (its scene serial at `serial`): then a panel that had followed an
/// earlier scene starts afresh from its default, and the serial is noted.
pub(super) fn new_scene<P: Default>(
    panel: &mut P,
    serial: impl Fn(&mut P) -> &mut Option<u64>,
    session: &Session,
) -> bool {
    let now = session.scene_serial();
    let seen = *serial(panel);
    if seen == Some(now) {
        return false;
    }
    if seen.is_some() {
        *panel = P::default();
    }
    *serial(panel) = Some(now);
    true
}

/// The machine the session runs: its parameters and impact law.
pub(super) fn machine_of(s: &Session) -> Machine {
    Machine::new(s.params(), s.requested().effects.impact)
}

/// A range around the value `q` has in `m`, for a new pick.
pub(super) fn around(q: MachineParam, m: &Machine) -> (f64, f64) {
    let x = q.get(m).unwrap_or(match q {
        MachineParam::Gap => 0.03,
        _ => 0.5,
    });
    let nice = |y: f64| format!("{y:.2e}").parse().unwrap_or(y);
    match q {
        MachineParam::Physical(ParamName::Mu) => ((x - 0.15).max(0.0), x + 0.15),
        MachineParam::Restitution => ((x - 0.3).max(0.0), (x + 0.3).min(1.0)),
        _ if x > 0.0 => (nice(0.7 * x), nice(1.3 * x)),
        _ => (0.0, 1.0),
    }
}

/// The parameter of a line through `m` and its range: a picker of the
/// usable parameters (a new pick takes a range around its value) and the
/// two ends.
pub(super) fn line_picker(
    ui: &mut egui::Ui,
    label: &str,
    id: &str,
    (param, from, to): (&mut MachineParam, &mut f64, &mut f64),
    m: &Machine,
) {
    let before = *param;
    let name = ui.label(label).id;
    egui::ComboBox::from_id_salt(id)
        .width(70.0)
        .selected_text(param.name())
        .show_ui(ui, |ui| {
            for q in MachineParam::ALL {
                let usable = q.get(m).is_some();
                ui.add_enabled_ui(usable, |ui| ui.selectable_value(param, q, q.name()));
            }
        })
        .response
        .labelled_by(name);
    if *param != before {
        (*from, *to) = around(*param, m);
    }
    let speed = 0.002 * (*to - *from).abs().max(1e-3);
    ui.add(egui::DragValue::new(from).speed(speed).prefix("from "));
    ui.add(egui::DragValue::new(to).speed(speed).prefix("to "));
}

/// The panel's own state.
pub struct DiagramPanel {
    pub param: MachineParam,
    pub from: f64,
    pub to: f64,
    pub section: SectionKind,
    /// Seconds before recording, at each value.
    pub transient: f64,
    /// Section points recorded per value.
    pub points: usize,
    pub follow: bool,
    pub both_ways: bool,
    pub coord: SectionCoord,
    /// Zooms visited (None: the range Run was given).
    pub zoom: ZoomHistory<PlotBox>,
    /// The plot's last transform (tests click through it).
    pub transform: Option<PlotTransform>,
    /// The column under the pointer.
    pub hover: Option<String>,
    /// A refused input or a failed diagram.
    pub error: Option<String>,
    drag: BoxDrag,
    line: Option<DiagramLine>,
    /// The newest request's range, its columns so far, and whether it was
    /// cancelled.
    asked: Option<((f64, f64), Filling)>,
    cancelled: bool,
    /// Finished diagrams (line, range, columns), oldest first.
    kept: Vec<(DiagramLine, (f64, f64), Columns)>,
    worker: PanelJob<DiagramRequest, DiagramReply>,
    /// The scene load the settings were made for.
    scene_serial: Option<u64>,
}

impl Default for DiagramPanel {
    fn default() -> Self {
        Self {
            param: MachineParam::Physical(ParamName::Mu),
            from: 0.15,
            to: 0.45,
            section: SectionKind::Poincare,
            transient: 60.0,
            points: 64,
            follow: false,
            both_ways: false,
            coord: SectionCoord::X1,
            zoom: ZoomHistory::default(),
            transform: None,
            hover: None,
            error: None,
            drag: BoxDrag::default(),
            line: None,
            asked: None,
            cancelled: false,
            kept: Vec::new(),
            worker: PanelJob::spawn("stickslip-diagram", run_diagram),
            scene_serial: None,
        }
    }
}

impl Panel for DiagramPanel {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.show(ui, session);
    }
}

impl DiagramPanel {
    /// Starts afresh on a scene load (the settings follow the new scene:
    /// the section by its impacts, the range around its point).
    pub fn follow(&mut self, session: &Session) {
        if !new_scene(self, |p| &mut p.scene_serial, session) {
            return;
        }
        let m = machine_of(session);
        self.section = if m.impact.is_some() {
            SectionKind::Impact
        } else {
            SectionKind::Poincare
        };
        self.coord = SectionCoord::for_section(self.section);
        (self.from, self.to) = around(self.param, &m);
    }

    /// Whether a diagram is being computed.
    pub fn busy(&self) -> bool {
        self.worker.busy()
    }

    /// Waits up to `timeout` for the newest diagram (tests).
    pub fn wait(&mut self, timeout: Duration) -> bool {
        self.worker.wait(timeout)
    }

    /// (done, total) of the newest request.
    pub fn progress(&self) -> (usize, usize) {
        self.worker.progress()
    }

    /// The line Run fixed (None before the first Run).
    pub fn line(&self) -> Option<&DiagramLine> {
        self.line.as_ref()
    }

    /// The range shown: the zoom's, or the range Run was given.
    pub fn range(&self) -> Option<(f64, f64)> {
        let line = self.line.as_ref()?;
        Some(self.zoom.current().map_or(line.range, |b| b.x))
    }

    /// The columns of the range shown (so far, while it is computed).
    pub fn columns(&self) -> Vec<DiagramColumn> {
        let (Some(line), Some(range)) = (&self.line, self.range()) else {
            return Vec::new();
        };
        if let Some((_, _, c)) = self.kept.iter().find(|(l, r, _)| l == line && *r == range) {
            return c.to_vec();
        }
        match &self.asked {
            Some((r, partial)) if *r == range => {
                partial.lock().map(|c| c.clone()).unwrap_or_default()
            }
            _ => Vec::new(),
        }
    }

    /// Fixes the line through the current point with the settings shown
    /// and computes it over the range (what Run does); `columns` values.
    pub fn run(&mut self, session: &Session, columns: usize) {
        self.error = None;
        let machine = machine_of(session);
        let line = DiagramLine {
            machine,
            param: self.param,
            section: self.section,
            transient: self.transient,
            points: self.points,
            follow: self.follow,
            both_ways: self.both_ways,
            columns: columns.clamp(MIN_VALUES, MAX_VALUES),
            range: (self.from, self.to),
        };
        let name = self.param.name();
        if !(self.from.is_finite() && self.to.is_finite() && self.from < self.to) {
            self.error = Some(format!(
                "range: {name} from {} to {} is no range (from < to, both finite)",
                self.from, self.to
            ));
            return;
        }
        if let Err(e) = validate_diagram(&machine, &line.spec(line.range)) {
            self.error = Some(e.to_string());
            return;
        }
        self.zoom = ZoomHistory::default();
        self.line = Some(line);
        self.asked = None;
        self.kept.clear();
        self.update();
    }

    /// Takes in a finished diagram and asks for the range shown when it is
    /// neither kept nor asked for (a zoom, back, forward, Run).
    fn update(&mut self) {
        if self.worker.poll() {
            if let (Some(reply), Some(line), Some((range, _))) =
                (self.worker.latest(), &self.line, &self.asked)
            {
                match &reply.value {
                    Ok(c) => {
                        self.kept.push((line.clone(), *range, c.clone()));
                        if self.kept.len() > KEPT {
                            self.kept.remove(0);
                        }
                    }
                    Err(e) => self.error = Some(format!("the diagram failed: {e}")),
                }
            }
        }
        let (Some(line), Some(range)) = (&self.line, self.range()) else {
            return;
        };
        let kept = self.kept.iter().any(|(l, r, _)| l == line && *r == range);
        let asked = self.asked.as_ref().is_some_and(|(r, _)| *r == range);
        if kept || asked {
            return;
        }
        let partial = Arc::new(Mutex::new(Vec::new()));
        let req = DiagramRequest {
            machine: line.machine,
            spec: line.spec(range),
            partial: partial.clone(),
        };
        self.cancelled = false;
        self.asked = Some((range, partial));
        if let Err(e) = self.worker.request(req) {
            self.error = Some(e);
        }
    }

    fn show(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.update();
        ui.heading("Bifurcation diagram");
        self.settings(ui, session);
        self.toolbar(ui, session);
        if let Some(e) = &self.error {
            ui.colored_label(colour(crate::theme::ERROR), e);
        }
        let columns = self.columns();
        self.plot(ui, session, &columns);
        let help = "click a column: set the parameter; drag a box: zoom";
        ui.small(self.hover.clone().unwrap_or_else(|| help.into()));
    }

    /// The parameter, range, section and recording settings, and Run.
    fn settings(&mut self, ui: &mut egui::Ui, session: &Session) {
        let m = machine_of(session);
        ui.horizontal_wrapped(|ui| {
            let line = (&mut self.param, &mut self.from, &mut self.to);
            line_picker(ui, "along", "diagram_param", line, &m);
        });
        ui.horizontal_wrapped(|ui| {
            let before = self.section;
            let name = ui.label("section").id;
            egui::ComboBox::from_id_salt("diagram_section")
                .width(80.0)
                .selected_text(section_label(self.section))
                .show_ui(ui, |ui| {
                    for s in [
                        SectionKind::Impact,
                        SectionKind::Poincare,
                        SectionKind::Stick,
                    ] {
                        ui.selectable_value(&mut self.section, s, section_label(s));
                    }
                })
                .response
                .labelled_by(name);
            if self.section != before {
                self.coord = SectionCoord::for_section(self.section);
            }
            let name = ui.label("shows").id;
            egui::ComboBox::from_id_salt("diagram_coord")
                .width(70.0)
                .selected_text(self.coord.name())
                .show_ui(ui, |ui| {
                    for c in SectionCoord::ALL {
                        ui.selectable_value(&mut self.coord, c, c.name());
                    }
                })
                .response
                .labelled_by(name);
        });
        ui.horizontal_wrapped(|ui| {
            ui.add(
                egui::DragValue::new(&mut self.transient)
                    .range(0.0..=1e4)
                    .prefix("transient ")
                    .suffix(" s"),
            );
            ui.add(
                egui::DragValue::new(&mut self.points)
                    .range(1..=10_000)
                    .suffix(" points"),
            );
            ui.checkbox(&mut self.follow, "follow")
                .on_hover_text("start each value where the previous one ended");
            ui.add_enabled(
                self.follow,
                egui::Checkbox::new(&mut self.both_ways, "both ways"),
            )
            .on_hover_text("sweep up, then down: hysteresis shows");
        });
    }

    /// Run, cancel, progress; back, forward, reset.
    fn toolbar(&mut self, ui: &mut egui::Ui, session: &Session) {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Run diagram").clicked() {
                // One column a pixel of the plot (the panel's width).
                let ppp = ui.ctx().pixels_per_point();
                let width = self
                    .transform
                    .map_or(ui.available_width(), |t| t.frame().width());
                self.run(session, (width * ppp).round() as usize);
            }
            self.zoom.buttons(ui);
            if !self.cancelled && self.worker.controls(ui, Meter::counting("values", 120.0)) {
                self.cancelled = true;
            }
        });
        ui.small(self.status(session));
    }

    /// One line: what is shown and what it was computed with.
    fn status(&self, session: &Session) -> String {
        let Some(line) = &self.line else {
            return "pick the parameter, range and section, then Run".into();
        };
        let cols = self.columns();
        let periodic = cols.iter().filter(|c| c.period.is_some()).count();
        let empty = cols.iter().filter(|c| c.points.is_empty()).count();
        let mut s = format!(
            "{} values of {} on the {} section, {periodic} repeating",
            cols.len(),
            line.param.name(),
            section_label(line.section)
        );
        if empty > 0 {
            s += &format!(", {empty} without a point");
        }
        if self.cancelled {
            s += "; cancelled";
        }
        let now = machine_of(session);
        let same = line
            .param
            .get(&line.machine)
            .and_then(|x| line.param.with(&now, x).ok())
            .is_some_and(|m| m == line.machine);
        if !same {
            s += "; the other parameters changed since: Run to follow them";
        }
        s
    }

    /// The bounds shown: the zoom's box, or the range and the points' span.
    fn bounds(&self, cols: &[DiagramColumn]) -> Option<PlotBox> {
        if let Some(b) = self.zoom.current() {
            return Some(b);
        }
        let (a, b) = self.range()?;
        let pad = 0.02 * (b - a);
        let ys = cols
            .iter()
            .flat_map(|c| c.points.iter())
            .filter_map(|p| shown(self.coord, p));
        let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), y| {
            (l.min(y), h.max(y))
        });
        let y = if lo.is_finite() && hi > lo {
            let m = 0.05 * (hi - lo);
            (lo - m, hi + m)
        } else if lo.is_finite() {
            (lo - 1.0, lo + 1.0)
        } else {
            (-1.0, 1.0)
        };
        Some(PlotBox {
            x: (a - pad, b + pad),
            y,
        })
    }

    fn plot(&mut self, ui: &mut egui::Ui, session: &mut Session, cols: &[DiagramColumn]) {
        let bounds = self.bounds(cols);
        let drag = self.drag.corners(self.transform);
        let (param, coord) = (
            self.line.as_ref().map_or(self.param, |l| l.param),
            self.coord,
        );
        let here = param.get(&machine_of(session));
        let series = |dir: Direction| -> Vec<[f64; 2]> {
            cols.iter()
                .filter(|c| c.dir == dir)
                .flat_map(|c| {
                    c.points
                        .iter()
                        .filter_map(move |p| shown(coord, p).map(|y| [c.value, y]))
                })
                .collect()
        };
        let (up, down) = (series(Direction::Up), series(Direction::Down));
        let height = (ui.available_width() * 0.8).clamp(160.0, 420.0);
        let response = still_plot("bifurcation_diagram", height)
            .x_axis_label(param.label())
            .y_axis_label(coord_label(coord))
            .show(ui, |plot| {
                if let Some(b) = bounds {
                    plot.set_plot_bounds(PlotBounds::from_min_max([b.x.0, b.y.0], [b.x.1, b.y.1]));
                }
                let name = if down.is_empty() {
                    "section points"
                } else {
                    "sweep up"
                };
                plot.points(
                    Points::new(name, PlotPoints::new(up))
                        .color(colour(palette::curve(CurveKind::GS)))
                        .radius(1.2),
                );
                if !down.is_empty() {
                    plot.points(
                        Points::new("sweep down", PlotPoints::new(down))
                            .color(colour(palette::curve(CurveKind::H)))
                            .radius(1.2),
                    );
                }
                if let Some(x) = here {
                    plot.vline(
                        VLine::new(format!("current {}", param.name()), x)
                            .color(colour(crate::theme::mode(Mode::SlipPos)))
                            .style(egui_plot::LineStyle::dashed_loose())
                            .width(1.5),
                    );
                }
                if let Some(corners) = drag {
                    plot.polygon(box_polygon(corners));
                }
            });
        let t = response.transform;
        self.transform = Some(t);
        let r = &response.response;
        self.hover = r
            .hover_pos()
            .and_then(|pos| nearest(cols, &t, pos))
            .map(|c| describe(param, c));
        match self.drag.read(ui, r, &t) {
            Some(Gesture::Box(a, b)) => {
                if let Some(v) = ViewBox::from_corners(a, b) {
                    self.zoom.push(Some(PlotBox { x: v.v, y: v.mu }));
                }
            }
            Some(Gesture::Click(_)) => {
                let pos = r.interact_pointer_pos().or(r.hover_pos());
                if let Some(c) = pos.and_then(|p| nearest(cols, &t, p)) {
                    set_value(session, param, c.value);
                }
            }
            None => {}
        }
    }
}

/// The column nearest `pos` on screen, within 10 points across.
fn nearest<'a>(
    cols: &'a [DiagramColumn],
    t: &PlotTransform,
    pos: egui::Pos2,
) -> Option<&'a DiagramColumn> {
    let x_of = |c: &DiagramColumn| t.position_from_point(&PlotPoint::new(c.value, 0.0)).x;
    cols.iter()
        .map(|c| ((x_of(c) - pos.x).abs(), c))
        .filter(|(d, _)| *d <= 10.0)
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

/// A column in words: its value, its period on the section or its note.
fn describe(q: MachineParam, c: &DiagramColumn) -> String {
    let what = match (c.period, &c.note) {
        (_, Some(note)) => note.clone(),
        (Some(1), None) => "period 1 on the section".into(),
        (Some(k), None) => format!("period {k} on the section"),
        (None, None) => format!("{} points, not repeating", c.points.len()),
    };
    format!("{} = {:.5} ({}): {what}", q.name(), c.value, c.dir.name())
}

/// Sets `q` to `x` in the session's requested set (the parameters, or the
/// impact law for the gap and the restitution).
pub(super) fn set_value(session: &mut Session, q: MachineParam, x: f64) {
    match q.with(&machine_of(session), x) {
        Ok(m) => set_machine(session, m),
        Err(e) => session.report(e.into()),
    }
}

/// Makes `m` the session's requested machine: its parameters and its
/// impact law, each sent only when it changed.
pub(super) fn set_machine(session: &mut Session, m: Machine) {
    let effects = session.requested().effects;
    let now = machine_of(session);
    if m.params != now.params {
        session.apply_params(m.params);
    }
    if m.impact != now.impact {
        session.apply_effects(Effects {
            impact: m.impact,
            ..effects
        });
    }
}
