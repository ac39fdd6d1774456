//! The (v, mu) bifurcation map: regime areas at the panel's pixel
//! resolution (filled in coarse first, then refined where the regimes
//! change), the curves of the curve set and the current point. Click to
//! set (v, mu), drag a box to zoom (recomputed there), back / forward /
//! reset through the zoom history, hover to read a cell, export CSV / PNG.

mod export;
pub(super) mod picture;
mod zoom;

use std::sync::Arc;

use egui::Color32;
use egui_plot::{Line, Plot, PlotBounds, PlotPoint, PlotPoints, Points};

use super::Panel;
use crate::analysis::{CurveKind, MapClass, MapExtent, Regime};
use crate::app::background::{MapPicture, IMPACT_MAP_SIDE};
use crate::app::session::Session;
use crate::figures::palette;

pub use zoom::{box_polygon, BoxDrag, Gesture, ViewBox, ZoomHistory};

/// Most cells per axis the panel asks for (its pixels, up to this).
pub const MAX_SIDE: usize = 400;
/// Fewest cells per axis (a tiny panel still gets a map).
const MIN_SIDE: usize = 8;
/// Cells per axis the panel's size must change by before the map of the
/// same box is recomputed: the panel's width follows its contents (the
/// map's own status line among them) by fractions of a point, and a map
/// that followed every such change asked for itself again forever.
const RESIZE_SLACK: usize = 2;

/// An egui colour of the palette.
pub fn colour([r, g, b]: crate::theme::Rgb) -> Color32 {
    Color32::from_rgb(r, g, b)
}

/// A plot that keeps still: the panels zoom and click themselves.
pub fn still_plot(id: &str, height: f32) -> Plot<'_> {
    Plot::new(id)
        .height(height)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
}

/// Shading of each regime (the figures' too, see [`palette`]).
pub fn regime_colour(r: Regime) -> Color32 {
    colour(palette::regime(r))
}

/// Shading of a map class (the figures' too).
pub fn class_colour(c: MapClass) -> Color32 {
    colour(palette::map_class(c))
}

fn curve_colour(k: CurveKind) -> (Color32, &'static str) {
    (colour(palette::curve(k)), k.label())
}

/// The map panel's own state.
#[derive(Default)]
pub struct MapPanel {
    /// Hover read-out (the cell under the pointer).
    pub hover: Option<String>,
    /// The plot's last transform (screen <-> (v, mu)), for tests and tools.
    pub transform: Option<egui_plot::PlotTransform>,
    /// Zooms visited.
    pub zoom: ZoomHistory,
    /// The box being dragged.
    drag: BoxDrag,
    picture: picture::Picture<picture::Same<MapPicture>>,
    /// The path the export buttons write to (extension replaced).
    pub export_path: String,
    /// What the last export did, or why it failed.
    pub export_status: Option<Result<String, String>>,
    /// The session's scene load this state belongs to.
    scene_serial: u64,
    /// The boxes, cells per axis and impact laws last asked for, newest
    /// last (see [`RESIZE_SLACK`]): a box and law asked before keep their
    /// cells, so switching the impacts off and on finds the cached map.
    asked: Vec<(
        ViewBox,
        usize,
        usize,
        Option<crate::sim::effects::ImpactLaw>,
    )>,
}

/// The plot box of an extent: its cells' edges.
fn view_of(e: &MapExtent) -> ViewBox {
    let (dv, dm) = e.steps();
    ViewBox {
        v: (e.v.0 - 0.5 * dv, e.v.1 + 0.5 * dv),
        mu: (e.mu.0 - 0.5 * dm, e.mu.1 + 0.5 * dm),
    }
}

/// The extent of `nv` x `nm` cells that tile the box `b`.
fn extent_of(b: &ViewBox, nv: usize, nm: usize) -> MapExtent {
    let axis = |(lo, hi): (f64, f64), n: usize| {
        let h = (hi - lo) / n as f64;
        (lo + 0.5 * h, hi - 0.5 * h, n)
    };
    MapExtent {
        v: axis(b.v, nv),
        mu: axis(b.mu, nm),
    }
}

/// Window height (points) below which the legend starts folded.
const LOW_WINDOW: f32 = 700.0;

impl Panel for MapPanel {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        self.show(app, ui);
    }
}

impl MapPanel {
    /// Starts afresh (no zoom, picture or export state) once the session
    /// has loaded another scene: all of it was about the old one.
    pub fn follow(&mut self, session: &Session) {
        let serial = session.scene_serial();
        if serial != self.scene_serial {
            *self = Self {
                scene_serial: serial,
                ..Self::default()
            };
        }
    }

    /// The box shown: the zoom, or the scene's extent.
    pub fn view(&self, app: &Session) -> ViewBox {
        self.zoom
            .current()
            .unwrap_or_else(|| view_of(&app.scene().map))
    }

    fn show(&mut self, app: &mut Session, ui: &mut egui::Ui) {
        ui.heading("Regime map (v, mu)");
        let shown: Option<Arc<MapPicture>> = match app.analysis().map() {
            Some(Ok(m)) => Some(m.clone()),
            _ => None,
        };
        let map_error = match app.analysis().map() {
            Some(Err(e)) => Some(format!("regime map failed: {e}")),
            _ => None,
        };
        let current = app.analysis().map_is_current();
        self.toolbar(ui, shown.as_deref(), current);
        let view = self.view(app);
        let here = [app.params().v, app.params().mu];
        let texture = shown.as_ref().map(|m| {
            let key = picture::Same(m.clone());
            self.picture
                .texture(ui.ctx(), "regime-map", key, || picture::map_image(m))
        });
        // The box being dragged, in (v, mu) by the last frame's transform.
        let drag = self.drag.corners(self.transform);
        // Near square, within what a small or a large window leaves.
        let height = (ui.available_width() * 0.83).clamp(160.0, 420.0);
        let response = still_plot("regime_map", height)
            .x_axis_label("v (m/s)")
            .y_axis_label("mu")
            .show(ui, |plot| {
                plot.set_plot_bounds(PlotBounds::from_min_max(
                    [view.v.0, view.mu.0],
                    [view.v.1, view.mu.1],
                ));
                if let (Some(m), Some(tex)) = (&shown, texture) {
                    let b = view_of(&m.extent);
                    let centre = PlotPoint::new(0.5 * (b.v.0 + b.v.1), 0.5 * (b.mu.0 + b.mu.1));
                    let size = egui::vec2((b.v.1 - b.v.0) as f32, (b.mu.1 - b.mu.0) as f32);
                    // An older map (other parameters or zoom) shows dimmed
                    // until the new one's first picture arrives.
                    let tint = if current {
                        Color32::WHITE
                    } else {
                        Color32::from_gray(150)
                    };
                    plot.image(
                        egui_plot::PlotImage::new("regime areas", tex, centre, size)
                            .tint(tint)
                            .allow_hover(false),
                    );
                    for curve in &m.curves {
                        let (col, name) = curve_colour(curve.kind);
                        plot.line(
                            Line::new(name, PlotPoints::new(curve.points.clone()))
                                .color(col)
                                .width(2.0)
                                .allow_hover(false),
                        );
                    }
                }
                if let Some(corners) = drag {
                    plot.polygon(box_polygon(corners));
                }
                plot.points(
                    Points::new("current (v, mu)", PlotPoints::new(vec![here]))
                        .color(colour(crate::theme::ON_REGIME))
                        .radius(5.0)
                        .shape(egui_plot::MarkerShape::Diamond),
                );
            });
        let transform = response.transform;
        self.transform = Some(transform);
        self.request(app, ui, &transform, &view);
        self.interact(app, ui, &response.response, &transform);
        self.hover = response.response.hover_pos().map(|pos| {
            let PlotPoint { x, y } = transform.value_from_position(pos);
            hover_text(shown.as_deref(), x, y)
        });
        ui.label(
            self.hover
                .clone()
                .unwrap_or_else(|| "click: set (v, mu); drag a box: zoom".into()),
        );
        // A low window folds the legend and the export row away, so the
        // readout below keeps its first figures on screen.
        let low = ui.ctx().content_rect().height() < LOW_WINDOW;
        egui::CollapsingHeader::new("legend and export")
            .default_open(!low)
            .show(ui, |ui| {
                legend(ui, shown.as_deref());
                self.export_row(ui, app, shown.as_deref());
            });
        let note = match (&map_error, shown.as_deref()) {
            (Some(e), _) => Some(e.clone()),
            (None, Some(m)) => m
                .curves_error
                .as_ref()
                .map(|e| format!("bifurcation curves failed: {e}")),
            _ => None,
        };
        if let Some(note) = note {
            ui.small(note);
        }
    }

    /// Back / forward / reset and the progress of the refinement.
    fn toolbar(&mut self, ui: &mut egui::Ui, shown: Option<&MapPicture>, current: bool) {
        ui.horizontal(|ui| {
            self.zoom.buttons(ui);
            let status = match shown {
                None => "computing the map...".to_string(),
                Some(_) if !current => "recomputing...".to_string(),
                Some(m) if m.complete => {
                    let k = m.computed.iter().filter(|c| **c).count();
                    let with = match m.key.impact() {
                        Some(l) => format!(
                            "; with impacts (gap {:.1} mm, r {:.2}; at most {IMPACT_MAP_SIDE} cells a side)",
                            1e3 * l.gap,
                            l.restitution
                        ),
                        None => String::new(),
                    };
                    format!(
                        "{} x {}, {k} cells classified{with}",
                        m.extent.v.2, m.extent.mu.2
                    )
                }
                Some(m) => format!("refining: level {} of {}", m.level + 1, m.levels),
            };
            ui.small(status);
        });
        if let Some(m) = shown.filter(|m| !m.complete && current) {
            let frac = (m.level + 1) as f32 / (m.levels + 1) as f32;
            ui.add(egui::ProgressBar::new(frac).desired_height(4.0));
        }
    }

    /// Asks for the map of the box shown at the plot's pixel resolution
    /// (the session computes it from its next update on); a resize by at
    /// most [`RESIZE_SLACK`] cells keeps the map already asked for.
    fn request(
        &mut self,
        app: &mut Session,
        ui: &egui::Ui,
        transform: &egui_plot::PlotTransform,
        view: &ViewBox,
    ) {
        let ppp = ui.ctx().pixels_per_point();
        let frame = transform.frame();
        let side = |points: f32| ((points * ppp).round() as usize).clamp(MIN_SIDE, MAX_SIDE);
        let (mut nv, mut nm) = (side(frame.width()), side(frame.height()));
        let law = app.requested().effects.impact;
        let before = self.asked.iter().rposition(|(b, v0, m0, law0)| {
            *b == *view
                && *law0 == law
                && v0.abs_diff(nv) <= RESIZE_SLACK
                && m0.abs_diff(nm) <= RESIZE_SLACK
        });
        if let Some(i) = before {
            let (_, v0, m0, _) = self.asked.remove(i);
            (nv, nm) = (v0, m0);
        }
        self.asked.push((*view, nv, nm, law));
        if self.asked.len() > 4 {
            self.asked.remove(0);
        }
        app.set_map_region(extent_of(view, nv, nm));
    }

    /// Click: set (v, mu); drag: a zoom box, applied when released (a
    /// drag shorter than [`zoom::MIN_BOX`] either way is a click).
    fn interact(
        &mut self,
        app: &mut Session,
        ui: &egui::Ui,
        r: &egui::Response,
        transform: &egui_plot::PlotTransform,
    ) {
        let set_point = |app: &mut Session, [x, y]: [f64; 2]| {
            let mut p = app.params();
            p.v = x.max(0.0);
            p.mu = y.max(0.0);
            app.apply_params(p);
        };
        match self.drag.read(ui, r, transform) {
            Some(Gesture::Box(a, b)) => match ViewBox::from_corners(a, b) {
                Some(view) => self.zoom.push(Some(view)),
                None => set_point(app, b),
            },
            Some(Gesture::Click(at)) => set_point(app, at),
            None => {}
        }
    }

    fn export_row(&mut self, ui: &mut egui::Ui, app: &Session, shown: Option<&MapPicture>) {
        if self.export_path.is_empty() {
            self.export_path = "stickslip-map".into();
        }
        ui.horizontal(|ui| {
            ui.label("export");
            ui.add(
                egui::TextEdit::singleline(&mut self.export_path)
                    .desired_width(140.0)
                    .hint_text("file name"),
            );
            let csv = ui.add_enabled(shown.is_some(), egui::Button::new("CSV"));
            let png = ui.add_enabled(shown.is_some(), egui::Button::new("PNG"));
            if let Some(m) = shown {
                if csv.clicked() {
                    self.export_status = Some(
                        export::target(&self.export_path, "csv")
                            .and_then(|p| export::write_csv(m, &p)),
                    );
                }
                if png.clicked() {
                    self.export_status = Some(
                        export::target(&self.export_path, "png")
                            .and_then(|p| export::write_png(m, &app.params(), &p)),
                    );
                }
            }
        });
        match &self.export_status {
            Some(Ok(s)) => {
                ui.small(s);
            }
            Some(Err(e)) => {
                ui.colored_label(Color32::from_rgb(200, 30, 30), e);
            }
            None => {}
        }
    }
}

/// What the cell under (x, y) holds. A coexisting cell names every
/// attractor (its detail lists them) and says whose figures follow: the
/// classified orbit's, one of them.
pub fn hover_text(map: Option<&MapPicture>, x: f64, y: f64) -> String {
    let at = format!("v = {x:.3}, mu = {y:.3}");
    let Some(m) = map else {
        return at;
    };
    let Some(k) = m.extent.cell_index(x, y) else {
        return at;
    };
    let (Some(c), Some(&computed)) = (m.cells.get(k), m.computed.get(k)) else {
        return at;
    };
    let period = c
        .period
        .map_or("no period".to_string(), |p| format!("period {p:.4} s"));
    let how = if computed {
        "computed"
    } else {
        "filled from its block"
    };
    let class = c.class();
    let what = if class == MapClass::Coexisting {
        format!("{}; the classified orbit's figures:", c.detail)
    } else {
        format!("{} ({}),", class.label(), c.detail)
    };
    let evidence = c
        .evidence
        .as_ref()
        .map_or(String::new(), |e| format!("\nevidence: {}", e.summary()));
    format!(
        "{at}: {what} {period}, stick {:.0}%, min y {:.3} m/s; {how}{evidence}",
        100.0 * c.stick_fraction,
        c.min_y
    )
}

/// A legend chip: `label` on `fill`, in dark or white text as the fill
/// is light or dark, never broken across lines.
pub fn chip(ui: &mut egui::Ui, label: &str, fill: Color32) {
    let light = fill.r() as u32 + fill.g() as u32 + fill.b() as u32 > 330;
    let text = egui::RichText::new(format!(" {label} "))
        .background_color(fill)
        .color(if light {
            colour(crate::theme::ON_REGIME)
        } else {
            Color32::WHITE
        });
    ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend));
}

/// Every class the classifier has and every curve of the set shown.
fn legend(ui: &mut egui::Ui, shown: Option<&MapPicture>) {
    ui.horizontal_wrapped(|ui| {
        ui.spacing_mut().item_spacing.x = 6.0;
        for c in MapClass::all() {
            chip(ui, &c.label(), class_colour(c));
        }
        let mut kinds: Vec<CurveKind> = Vec::new();
        for c in shown.map_or(&[][..], |m| &m.curves[..]) {
            if !kinds.contains(&c.kind) {
                kinds.push(c.kind);
            }
        }
        for k in kinds {
            let (col, name) = curve_colour(k);
            // On the regime I shade, as the curves are seen on the map.
            let on = regime_colour(Regime::I);
            let text = egui::RichText::new(name).color(col).background_color(on);
            ui.add(egui::Label::new(text).wrap_mode(egui::TextWrapMode::Extend));
        }
    });
}
