//! The Diagram tab's design view: the design map (the drill's delivered
//! power) over two chosen parameters of the impacting machine, as a heat
//! map in the palette's ramp, with the class boundaries, the coexisting
//! cells dotted, the best stable cell and the current point marked. Run
//! computes it on a background worker row by row (spread over the box
//! first, so a coarse picture comes early), with progress and cancel;
//! "Refine optimum" searches the box ([`optimize_power`]) on a second
//! worker and marks the optimum, its margins in the status line. A click
//! on a cell sets both parameters to its values (the gap and the
//! restitution through the effects); a change of the other parameters
//! dims the picture as stale. Without impacts there is no power to map:
//! the view says so and computes nothing.
//!
//! [`optimize_power`]: crate::analysis::optimize_power

mod job;
mod text;

use std::time::Duration;

use egui::{Color32, Pos2, Stroke};
use egui_plot::{PlotBounds, PlotImage, PlotPoint, PlotTransform};

use super::diagram::{around, line_picker, machine_of, new_scene, set_machine};
use super::job::{keep_painting, Meter, PanelJob};
use super::map::picture::{cells_image, Picture};
use super::map::{chip, colour, still_plot};
use super::Panel;
use crate::analysis::{
    best_cell, design_marks, validate_design, DesignAxis, DesignCell, DesignPixel, PowerOptimum,
};
use crate::app::session::Session;
use crate::figures::palette::heat;
use crate::model::{Machine, MachineParam, ParamName};
use crate::theme::{fill, line, Rgb};

pub use job::{row_order, DesignGrid, OptimumResult};
use job::{run_map, run_optimum, MapRequest, OptimumRequest, Rows};

/// Most values an axis takes (each cell is a run to its attractor).
pub const MAX_COUNT: usize = 64;
/// The message without impacts: nothing to map.
pub const NO_IMPACTS: &str = "the design map is the power of the impacts: switch the impacts \
                              on (Parameters) to map it";

/// What is drawn over the picture, in the axes' values (tests read it).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Marks {
    /// Cell edges between computed neighbours of different classes.
    pub boundaries: Vec<[[f64; 2]; 2]>,
    /// Cells where two attractors were found.
    pub coexisting: Vec<[f64; 2]>,
    /// The cell of the analysis' best attractor ([`best_cell`]).
    pub best: Option<[f64; 2]>,
    /// Each class's name, at its cell nearest the middle of its cells.
    pub labels: Vec<([f64; 2], String)>,
    /// The refined optimum.
    pub optimum: Option<[f64; 2]>,
    /// The current point.
    pub here: Option<[f64; 2]>,
}

/// The panel's own state.
pub struct DesignPanel {
    pub x: MachineParam,
    pub x_from: f64,
    pub x_to: f64,
    pub nx: usize,
    pub y: MachineParam,
    pub y_from: f64,
    pub y_to: f64,
    pub ny: usize,
    /// The plot's last transform (tests click through it).
    pub transform: Option<PlotTransform>,
    /// What the last frame drew over the picture.
    pub marks: Marks,
    /// The cell under the pointer.
    pub hover: Option<String>,
    /// A refused input or a failed map.
    pub error: Option<String>,
    grid: Option<DesignGrid>,
    rows: Rows,
    cancelled: bool,
    map: PanelJob<MapRequest, Result<(), String>>,
    optimum: PanelJob<OptimumRequest, OptimumResult>,
    optimum_cancelled: bool,
    /// The picture, keyed by the request and the rows it has.
    picture: Picture<(u64, usize)>,
    scene_serial: Option<u64>,
}

impl Default for DesignPanel {
    fn default() -> Self {
        Self {
            x: MachineParam::Gap,
            x_from: 0.02,
            x_to: 0.07,
            nx: 24,
            y: MachineParam::Physical(ParamName::Gamma),
            y_from: 0.5,
            y_to: 1.0,
            ny: 24,
            transform: None,
            marks: Marks::default(),
            hover: None,
            error: None,
            grid: None,
            rows: Rows::default(),
            cancelled: false,
            map: PanelJob::spawn("stickslip-design", run_map),
            optimum: PanelJob::spawn("stickslip-optimum", run_optimum),
            optimum_cancelled: false,
            picture: Picture::default(),
            scene_serial: None,
        }
    }
}

impl Panel for DesignPanel {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        self.show(ui, session);
    }
}

/// The default range of `q`, or one around the current value when that
/// lies outside it (with impacts off the law's keep the default).
fn range_for(q: MachineParam, m: &Machine, default: (f64, f64)) -> (f64, f64) {
    match q.get(m) {
        Some(v) if !(default.0..=default.1).contains(&v) => around(q, m),
        _ => default,
    }
}

impl DesignPanel {
    /// Starts afresh on a scene load, the ranges around the new point.
    pub fn follow(&mut self, session: &Session) {
        if !new_scene(self, |p| &mut p.scene_serial, session) {
            return;
        }
        let m = machine_of(session);
        (self.x_from, self.x_to) = range_for(self.x, &m, (self.x_from, self.x_to));
        (self.y_from, self.y_to) = range_for(self.y, &m, (self.y_from, self.y_to));
    }

    /// Whether the map or the search is running.
    pub fn busy(&self) -> bool {
        self.map.busy() || self.optimum.busy()
    }

    /// Waits up to `timeout` for the map and the search (tests).
    pub fn wait(&mut self, timeout: Duration) -> bool {
        self.map.wait(timeout) && self.optimum.wait(timeout)
    }

    /// The grid Run fixed.
    pub fn grid(&self) -> Option<&DesignGrid> {
        self.grid.as_ref()
    }

    /// The cells computed so far, row by row (None: not yet).
    pub fn rows(&self) -> Vec<Option<Vec<DesignCell>>> {
        self.rows.lock().map(|r| r.clone()).unwrap_or_default()
    }

    /// (done, total) cells of the map being computed.
    pub fn progress(&self) -> (usize, usize) {
        self.map.progress()
    }

    /// Whether the map shown was made with other parameters than the
    /// current ones (its axes' two apart).
    pub fn stale(&self, session: &Session) -> bool {
        self.grid
            .as_ref()
            .is_some_and(|g| !g.follows(&machine_of(session)))
    }

    /// The newest finished search.
    pub fn optimum(&self) -> Option<&OptimumResult> {
        self.optimum.latest().map(|r| &r.value)
    }

    /// The grid of the settings shown through the current point, or why
    /// there is none (no impacts, a bad range, one parameter twice).
    fn fixed(&self, session: &Session) -> Result<DesignGrid, String> {
        let machine = machine_of(session);
        if machine.impact.is_none() {
            return Err(NO_IMPACTS.into());
        }
        let axis = |param: MachineParam, start: f64, end: f64, count: usize| DesignAxis {
            param,
            start,
            end,
            count: count.clamp(2, MAX_COUNT),
        };
        let x = axis(self.x, self.x_from, self.x_to, self.nx);
        let y = axis(self.y, self.y_from, self.y_to, self.ny);
        validate_design(&machine, &x, &y).map_err(|e| e.to_string())?;
        for a in [&x, &y] {
            for v in [a.start, a.end] {
                a.param
                    .with(&machine, v)
                    .map_err(|e| format!("range: {} = {v}: {e}", a.param.name()))?;
            }
        }
        Ok(DesignGrid { machine, x, y })
    }

    /// Fixes the grid through the current point and computes it (what Run
    /// does); bad input is refused before any work.
    pub fn run(&mut self, session: &Session) {
        self.error = None;
        let grid = match self.fixed(session) {
            Ok(g) => g,
            Err(e) => {
                self.error = Some(e);
                return;
            }
        };
        self.rows = Rows::default();
        if let Ok(mut r) = self.rows.lock() {
            *r = vec![None; grid.y.count];
        }
        self.grid = Some(grid.clone());
        self.cancelled = false;
        let req = MapRequest {
            grid,
            rows: self.rows.clone(),
        };
        if let Err(e) = self.map.request(req) {
            self.error = Some(e);
        }
    }

    /// Searches the box of the settings shown for the largest power on a
    /// stable attractor (what "Refine optimum" does).
    pub fn refine(&mut self, session: &Session) {
        self.error = None;
        match self.fixed(session) {
            Ok(grid) => {
                self.optimum_cancelled = false;
                if let Err(e) = self.optimum.request(OptimumRequest { grid }) {
                    self.error = Some(e);
                }
            }
            Err(e) => self.error = Some(e),
        }
    }

    fn show(&mut self, ui: &mut egui::Ui, session: &mut Session) {
        if self.map.poll() {
            if let Some(Err(e)) = self.map.latest().map(|r| &r.value) {
                self.error = Some(e.clone());
            }
        }
        self.optimum.poll();
        ui.heading("Design map: delivered power");
        let m = machine_of(session);
        if m.impact.is_none() {
            ui.colored_label(colour(crate::theme::WARNING), NO_IMPACTS);
        }
        ui.horizontal_wrapped(|ui| {
            let axis = (&mut self.x, &mut self.x_from, &mut self.x_to);
            line_picker(ui, "x", "design_x", axis, &m);
            ui.add(
                egui::DragValue::new(&mut self.nx)
                    .range(2..=MAX_COUNT)
                    .suffix(" values"),
            );
        });
        ui.horizontal_wrapped(|ui| {
            let axis = (&mut self.y, &mut self.y_from, &mut self.y_to);
            line_picker(ui, "y", "design_y", axis, &m);
            ui.add(
                egui::DragValue::new(&mut self.ny)
                    .range(2..=MAX_COUNT)
                    .suffix(" values"),
            );
        });
        self.toolbar(ui, session);
        if let Some(e) = &self.error {
            ui.colored_label(colour(crate::theme::ERROR), e);
        }
        let rows = self.rows();
        ui.small(self.status(&m, &rows));
        if let Some(o) = self.optimum() {
            ui.small(match &o.result {
                Ok(o) => text::optimum_text(o),
                Err(e) => format!("refine: {e}"),
            });
        }
        self.plot(ui, session, &rows);
        legend(ui, top_power(&rows));
        let help = "click a cell: set both parameters";
        ui.small(self.hover.clone().unwrap_or_else(|| help.into()));
    }

    /// Run and refine, each with its cancel and progress.
    fn toolbar(&mut self, ui: &mut egui::Ui, session: &Session) {
        ui.horizontal_wrapped(|ui| {
            if ui.button("Run design map").clicked() {
                self.run(session);
            }
            if !self.cancelled && self.map.controls(ui, Meter::counting("cells", 110.0)) {
                self.cancelled = true;
            }
            if ui.button("Refine optimum").clicked() {
                self.refine(session);
            }
            let search = Meter {
                cancel: "Cancel search",
                ..Meter::timed()
            };
            if !self.optimum_cancelled && self.optimum.controls(ui, search) {
                self.optimum_cancelled = true;
            }
            keep_painting(ui.ctx(), self.busy());
        });
    }

    /// One line: what is shown, its best cell, whether it is stale.
    fn status(&self, now: &Machine, rows: &[Option<Vec<DesignCell>>]) -> String {
        let Some(g) = &self.grid else {
            return "pick the two parameters and their ranges, then Run".into();
        };
        let done = rows.iter().flatten().count();
        let mut s = format!(
            "{} x {} cells of {} and {}, {done} of {} rows done",
            g.x.count,
            g.y.count,
            g.x.param.name(),
            g.y.param.name(),
            g.y.count
        );
        match best_cell(rows.iter().flatten().flatten()) {
            Some(b) => {
                let p = b.merit.delivered_power;
                s += &format!("; best stable cell {:.4} W at ({:.4}, {:.4})", p, b.x, b.y);
            }
            None if done > 0 => s += "; no stable attractor",
            None => {}
        }
        if self.cancelled {
            s += "; cancelled";
        }
        if !g.follows(now) {
            s += "; stale: the other parameters changed since, Run to follow them";
        }
        s
    }

    fn plot(&mut self, ui: &mut egui::Ui, session: &mut Session, rows: &[Option<Vec<DesignCell>>]) {
        let now = machine_of(session);
        let grid = self.grid.clone();
        let (bx, by) = grid.as_ref().map_or(
            ((self.x_from, self.x_to), (self.y_from, self.y_to)),
            DesignGrid::bounds,
        );
        let (xp, yp) = grid
            .as_ref()
            .map_or((self.x, self.y), |g| (g.x.param, g.y.param));
        let texture = grid
            .as_ref()
            .filter(|_| rows.iter().any(Option::is_some))
            .map(|g| {
                let key = (self.map.generation(), rows.iter().flatten().count());
                let top = top_power(rows);
                self.picture.texture(ui.ctx(), "design-map", key, || {
                    cells_image(g.x.count, g.y.count, |i, j| {
                        filled(rows, i, j)
                            .map_or(Color32::TRANSPARENT, |c| colour(cell_fill(c, top)))
                    })
                })
            });
        let tint = if grid.as_ref().is_some_and(|g| g.follows(&now)) {
            Color32::WHITE
        } else {
            Color32::from_gray(150)
        };
        let height = (ui.available_width() * 0.83).clamp(160.0, 420.0);
        let response = still_plot("design_map", height)
            .x_axis_label(xp.label())
            .y_axis_label(yp.label())
            .show(ui, |plot| {
                plot.set_plot_bounds(PlotBounds::from_min_max([bx.0, by.0], [bx.1, by.1]));
                if let Some(tex) = texture {
                    let centre = PlotPoint::new(0.5 * (bx.0 + bx.1), 0.5 * (by.0 + by.1));
                    let size = egui::vec2((bx.1 - bx.0) as f32, (by.1 - by.0) as f32);
                    plot.image(
                        PlotImage::new("delivered power", tex, centre, size)
                            .tint(tint)
                            .allow_hover(false),
                    );
                }
            });
        let t = response.transform;
        self.transform = Some(t);
        self.marks = self.marks_of(grid.as_ref(), rows, &now);
        draw_marks(ui, &t, &self.marks);
        let r = &response.response;
        let Some(g) = grid else {
            self.hover = None;
            return;
        };
        let under = |pos: Pos2| {
            let v = t.value_from_position(pos);
            g.cell_at(v.x, v.y)
        };
        self.hover = r.hover_pos().and_then(under).map(|(i, j)| {
            let cell = rows.get(j).and_then(|r| r.as_ref()).and_then(|r| r.get(i));
            text::cell_text(&g, (g.x.value(i), g.y.value(j)), cell)
        });
        if r.clicked() {
            if let Some((i, j)) = r.interact_pointer_pos().and_then(under) {
                set_cell(session, &g, (g.x.value(i), g.y.value(j)));
            }
        }
    }

    /// The boundaries, dots and markers over the picture.
    fn marks_of(
        &self,
        grid: Option<&DesignGrid>,
        rows: &[Option<Vec<DesignCell>>],
        now: &Machine,
    ) -> Marks {
        let (xp, yp) = grid.map_or((self.x, self.y), |g| (g.x.param, g.y.param));
        let here = xp.get(now).zip(yp.get(now)).map(|(x, y)| [x, y]);
        let optimum = self
            .optimum()
            .and_then(|o| o.result.as_ref().ok())
            .and_then(|o: &PowerOptimum| Some([*o.at.first()?, *o.at.get(1)?]));
        let Some(g) = grid else {
            return Marks {
                here,
                optimum,
                ..Marks::default()
            };
        };
        let drawn = design_marks(&g.x, &g.y, &pixels(g, rows));
        Marks {
            boundaries: drawn.boundaries,
            coexisting: drawn.coexisting,
            best: best_cell(rows.iter().flatten().flatten()).map(|b| [b.x, b.y]),
            labels: drawn.labels,
            optimum,
            here,
        }
    }
}

/// The cells of `g` in row order as the analysis marks them (None: a row
/// not computed yet).
fn pixels(g: &DesignGrid, rows: &[Option<Vec<DesignCell>>]) -> Vec<Option<DesignPixel>> {
    (0..g.y.count)
        .flat_map(|j| {
            let row = rows.get(j).and_then(Option::as_ref);
            (0..g.x.count).map(move |i| row.and_then(|r| r.get(i)).map(DesignPixel::from))
        })
        .collect()
}

/// Sets both parameters of `g` to a cell's values at once.
fn set_cell(session: &mut Session, g: &DesignGrid, (x, y): (f64, f64)) {
    let now = machine_of(session);
    match g.x.param.with(&now, x).and_then(|m| g.y.param.with(&m, y)) {
        Ok(m) => set_machine(session, m),
        Err(e) => session.report(e.into()),
    }
}

/// The cell (i, j), or for a row not computed yet the same cell of the
/// nearest computed row (the early picture spans the box).
fn filled(rows: &[Option<Vec<DesignCell>>], i: usize, j: usize) -> Option<&DesignCell> {
    (0..rows.len()).find_map(|d| {
        let near = [j.checked_sub(d), Some(j + d)];
        near.into_iter()
            .flatten()
            .find_map(|k| rows.get(k)?.as_ref()?.get(i))
    })
}

/// The largest power shown (the heat ramp's top).
fn top_power(rows: &[Option<Vec<DesignCell>>]) -> f64 {
    rows.iter()
        .flatten()
        .flatten()
        .filter_map(|c| c.shown().map(|m| m.delivered_power))
        .filter(|p| p.is_finite())
        .fold(0.0, f64::max)
}

/// A cell's fill, as the design PNG has it: the ramp over the top power,
/// the no-impacts grey at zero power, the failed dark.
fn cell_fill(c: &DesignCell, top: f64) -> Rgb {
    match c.shown() {
        None => fill::FAILED,
        Some(m) if m.delivered_power > 0.0 && top > 0.0 => heat(m.delivered_power / top),
        Some(_) => fill::EQUILIBRIUM,
    }
}

/// The kinds of mark drawn over the picture (and in the legend).
#[derive(Clone, Copy)]
enum Mark {
    Coexisting,
    Best,
    Optimum,
    Here,
}

/// Paints one mark centred at `c`: coexisting cells as black dots ringed
/// white, the best cell as a teal ring, the optimum as a magenta cross,
/// the current point as a dark diamond (each readable on any fill).
fn paint(painter: &egui::Painter, mark: Mark, c: Pos2) {
    let white = Stroke::new(3.5, Color32::WHITE);
    let v = egui::vec2;
    match mark {
        Mark::Coexisting => {
            painter.circle(
                c,
                2.5,
                colour(line::CHARCOAL),
                Stroke::new(1.0, Color32::WHITE),
            );
        }
        Mark::Best => {
            painter.circle_stroke(c, 6.0, white);
            painter.circle_stroke(c, 6.0, Stroke::new(2.0, colour(line::TEAL)));
        }
        Mark::Optimum => {
            for stroke in [white, Stroke::new(2.0, colour(line::MAGENTA))] {
                painter.line_segment([c - v(6.0, 6.0), c + v(6.0, 6.0)], stroke);
                painter.line_segment([c + v(-6.0, 6.0), c + v(6.0, -6.0)], stroke);
            }
        }
        Mark::Here => {
            let corners = [v(0.0, -6.0), v(6.0, 0.0), v(0.0, 6.0), v(-6.0, 0.0)];
            painter.add(egui::Shape::convex_polygon(
                corners.map(|d| c + d).to_vec(),
                colour(crate::theme::ON_REGIME),
                Stroke::new(1.0, Color32::WHITE),
            ));
        }
    }
}

/// A class boundary: black on a pale halo, readable on any fill.
fn edge(painter: &egui::Painter, ends: [Pos2; 2]) {
    painter.line_segment(ends, Stroke::new(3.0, Color32::from_white_alpha(140)));
    painter.line_segment(ends, Stroke::new(1.5, colour(line::CHARCOAL)));
}

/// Paints the marks over the plot (clipped to it), the class boundaries
/// in black first, the class names last.
fn draw_marks(ui: &egui::Ui, t: &PlotTransform, marks: &Marks) {
    let painter = ui.painter().with_clip_rect(*t.frame());
    let at = |[x, y]: [f64; 2]| t.position_from_point(&PlotPoint::new(x, y));
    for [a, b] in &marks.boundaries {
        edge(&painter, [at(*a), at(*b)]);
    }
    for p in &marks.coexisting {
        paint(&painter, Mark::Coexisting, at(*p));
    }
    let single = [
        (marks.best, Mark::Best),
        (marks.optimum, Mark::Optimum),
        (marks.here, Mark::Here),
    ];
    for (p, mark) in single {
        if let Some(p) = p {
            paint(&painter, mark, at(p));
        }
    }
    let font = egui::FontId::proportional(11.0);
    for (p, name) in &marks.labels {
        let galley = painter.layout_no_wrap(name.clone(), font.clone(), colour(line::CHARCOAL));
        let rect = egui::Align2::CENTER_TOP
            .anchor_size(at(*p) + egui::vec2(0.0, 8.0), galley.size())
            .expand(2.0);
        painter.rect_filled(rect, 2.0, Color32::from_white_alpha(215));
        painter.galley(rect.min + egui::vec2(2.0, 2.0), galley, Color32::BLACK);
    }
}

/// The ramp's values in watts, the zero-power and failed fills, and what
/// each mark means.
fn legend(ui: &mut egui::Ui, top: f64) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        if top > 0.0 {
            for t in [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0] {
                chip(ui, &format!("{:.3} W", t * top), colour(heat(t)));
            }
        }
        chip(ui, "0 W (no impacts)", colour(fill::EQUILIBRIUM));
        chip(ui, "failed", colour(fill::FAILED));
        let boundary = |p: &egui::Painter, c: Pos2| {
            edge(p, [c - egui::vec2(0.0, 7.0), c + egui::vec2(0.0, 7.0)]);
        };
        mark_label(ui, "class boundary", boundary);
        let marks = [
            (Mark::Coexisting, "two attractors"),
            (Mark::Best, "best cell"),
            (Mark::Optimum, "optimum"),
            (Mark::Here, "current point"),
        ];
        for (mark, text) in marks {
            mark_label(ui, text, |p, c| paint(p, mark, c));
        }
    });
}

/// A legend entry: the mark `draw` paints, then `text`, as one item (a
/// wrapping row never parts them).
fn mark_label(ui: &mut egui::Ui, text: &str, draw: impl Fn(&egui::Painter, Pos2)) {
    let font = egui::TextStyle::Body.resolve(ui.style());
    let ink = ui.visuals().text_color();
    let galley = ui.painter().layout_no_wrap(text.into(), font, ink);
    let size = egui::vec2(18.0 + galley.size().x, galley.size().y.max(14.0));
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    draw(ui.painter(), rect.left_center() + egui::vec2(8.0, 0.0));
    let top = rect.center().y - 0.5 * galley.size().y;
    ui.painter()
        .galley(egui::pos2(rect.left() + 18.0, top), galley, ink);
}
