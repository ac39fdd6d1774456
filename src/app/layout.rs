//! The app: the session and the panels, and where the panels go. One
//! function draws the whole window, for the real window, the headless
//! renderer and the UI tests alike; the per-frame logic (draining the
//! channels, starting analysis) is [`App::update`], apart from drawing.

use super::panels::tabs::{AnalysisTab, DiagramView};
use super::panels::{Panel, Panels};
use super::session::{Drive, Session};
use crate::scene::Scene;

/// The default window size (points).
pub const WINDOW_SIZE: [f32; 2] = [1280.0, 800.0];

/// The session and the panels that show it.
pub struct App {
    pub session: Session,
    pub panels: Panels,
    /// Panel sizes from the last run (see [`super::ui_config`]): the first
    /// sizes instead of the window's proportions.
    restored: Option<PanelSizes>,
    /// The panel sizes drawn in the last frame (what is saved at exit).
    drawn: Option<PanelSizes>,
}

impl App {
    /// Opens `scene` (see [`Session::new`]).
    pub fn new(scene: Scene, name: &str, drive: Drive) -> Self {
        Self::with_paused(scene, name, drive, false)
    }

    /// As [`App::new`], starting paused if `paused`.
    pub fn with_paused(scene: Scene, name: &str, drive: Drive, paused: bool) -> Self {
        let mut app = Self {
            session: Session::new(scene, name, drive, paused),
            panels: Panels::new(),
            restored: None,
            drawn: None,
        };
        app.update();
        app
    }

    /// The per-frame logic; true when something new arrived to be drawn.
    pub fn update(&mut self) -> bool {
        let changed = self.session.update();
        self.panels.follow(&self.session);
        changed
    }

    /// Starts the panels at `sizes` (the layout saved by an earlier run)
    /// instead of the window's proportions; each is still kept within its
    /// range for the window.
    pub fn restore_panel_sizes(&mut self, sizes: PanelSizes) {
        self.restored = Some(sizes);
    }

    /// The panel sizes of the last frame drawn (None before the first);
    /// a hidden panel keeps its last size.
    pub fn panel_sizes(&self) -> Option<PanelSizes> {
        self.drawn
    }

    /// One frame: [`App::update`], then [`App::ui`].
    pub fn frame(&mut self, ui: &mut egui::Ui) {
        self.update();
        self.ui(ui);
    }

    /// Draws the whole UI into `ui` (the window's root); reads the session,
    /// changes it only through what the user does.
    ///
    /// Panels are resizable (drag their edges; egui keeps the sizes while
    /// the app runs, across scene loads, and the window saves them for the
    /// next run); their first sizes are fractions of the window with
    /// minimums, so a small window still shows every panel and a large one
    /// gives the room to the mechanism and the plots.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let s = &mut self.session;
        let p = &mut self.panels;
        let shown = s.view().panels;
        let full = ui.max_rect().size();
        let sizes = self
            .restored
            .unwrap_or_else(|| PanelSizes::for_window(full));
        let mut drawn = self.drawn.unwrap_or(sizes);
        egui::Panel::top("top_bar").show(ui, |ui| p.top_bar.ui(ui, s));
        if s.error().is_some() {
            egui::Panel::top("error_bar").show(ui, |ui| p.error_bar.ui(ui, s));
        }
        if shown.controls {
            let r = egui::Panel::left("controls")
                .resizable(true)
                .default_size(sizes.controls)
                .size_range(MIN_SIDE..=(0.4 * full.x).max(MIN_SIDE))
                .show(ui, |ui| p.controls.ui(ui, s));
            drawn.controls = r.response.rect.width();
        }
        if shown.map || shown.readout {
            let r = egui::Panel::right("analysis")
                .resizable(true)
                .default_size(sizes.analysis)
                .size_range(MIN_ANALYSIS..=(0.45 * full.x).max(MIN_ANALYSIS))
                .show(ui, |ui| {
                    p.tab.ui(ui, shown.map);
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        match p.tab {
                            AnalysisTab::Map => p.map.ui(ui, s),
                            AnalysisTab::Studies => p.studies.ui(ui, s),
                            AnalysisTab::Diagram => {
                                p.diagram_view.ui(ui);
                                match p.diagram_view {
                                    DiagramView::Orbits => p.diagram.ui(ui, s),
                                    DiagramView::Branch => p.branch.ui(ui, s),
                                    DiagramView::Design => p.design.ui(ui, s),
                                }
                            }
                            AnalysisTab::Spectrum => p.spectrum.ui(ui, s),
                            AnalysisTab::Phase3d => p.phase3d.ui(ui, s),
                        }
                        if shown.readout {
                            p.readout.ui(ui, s);
                        }
                    });
                });
            drawn.analysis = r.response.rect.width();
        }
        if shown.phase || shown.traces {
            let r = egui::Panel::bottom("plots")
                .resizable(true)
                .default_size(sizes.plots)
                .size_range(MIN_PLOTS..=(0.65 * full.y).max(MIN_PLOTS))
                .show(ui, |ui| {
                    // Phase portraits a quarter each, traces the rest.
                    let h = ui.available_height();
                    let w = ui.available_width();
                    let n_phase = if shown.phase { 2.0 } else { 0.0 };
                    // Portraits no wider than tall, the traces get the rest.
                    let share = if shown.traces { 0.25 } else { 0.5 };
                    let w_phase = (w * share).min(h.max(120.0)) - 6.0;
                    let w_traces = w - n_phase * (w_phase + 6.0) - 4.0;
                    ui.horizontal(|ui| {
                        let size = egui::vec2(w_phase, h);
                        let down = egui::Layout::top_down(egui::Align::Min);
                        if shown.phase {
                            ui.allocate_ui_with_layout(size, down, |ui| p.body_phase.ui(ui, s));
                            ui.allocate_ui_with_layout(size, down, |ui| p.striker_phase.ui(ui, s));
                        }
                        if shown.traces {
                            ui.allocate_ui_with_layout(egui::vec2(w_traces, h), down, |ui| {
                                p.traces.ui(ui, s)
                            });
                        }
                    });
                });
            drawn.plots = r.response.rect.height();
        }
        egui::CentralPanel::default().show(ui, |ui| p.mechanism.ui(ui, s));
        self.drawn = Some(drawn);
    }
}

/// Narrowest side panel (points).
const MIN_SIDE: f32 = 180.0;
/// Narrowest analysis panel: the map and the readout's two columns.
const MIN_ANALYSIS: f32 = 240.0;
/// Lowest plot panel: three stacked traces of 40 points and their labels.
const MIN_PLOTS: f32 = 170.0;

/// First sizes of the panels for a window of `size` points (also what
/// `ui.toml` keeps between runs).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PanelSizes {
    pub controls: f32,
    pub analysis: f32,
    pub plots: f32,
}

impl PanelSizes {
    /// Fractions of the window within sensible bounds (at 1280 x 800:
    /// 270, 330 and 280 points). The plots take 35 % of a tall window and
    /// more of a low one (270 of 600 points), where the three stacked
    /// traces would otherwise be slivers beside a roomy mechanism.
    pub fn for_window(size: egui::Vec2) -> Self {
        Self {
            controls: (size.x * 27.0 / 128.0).clamp(MIN_SIDE + 20.0, 340.0),
            analysis: (size.x * 33.0 / 128.0).clamp(MIN_ANALYSIS + 20.0, 460.0),
            plots: (0.35 * size.y)
                .max(240.0 + 0.05 * size.y)
                .clamp(240.0, 520.0),
        }
    }
}
