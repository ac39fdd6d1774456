//! Where the panels go. One function draws the whole window, for the real
//! window, the headless renderer and the UI tests alike.

use super::panels;
use super::state::App;

/// The default window size (points).
pub const WINDOW_SIZE: [f32; 2] = [1280.0, 800.0];

impl App {
    /// Draws the whole UI into `ui` (the window's root).
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        self.poll();
        let shown = self.scene.panels;
        egui::Panel::top("top_bar").show(ui, |ui| panels::top_bar::show(self, ui));
        if let Some(err) = self.error.clone() {
            egui::Panel::top("error_bar").show(ui, |ui| panels::error_bar::show(self, ui, &err));
        }
        if shown.controls {
            egui::Panel::left("controls")
                .exact_size(270.0)
                .show(ui, |ui| panels::controls::show(self, ui));
        }
        if shown.map || shown.readout {
            egui::Panel::right("analysis")
                .exact_size(330.0)
                .show(ui, |ui| {
                    if shown.map {
                        panels::map::show(self, ui);
                    }
                    if shown.readout {
                        panels::readout::show(self, ui);
                    }
                });
        }
        if shown.phase || shown.traces {
            egui::Panel::bottom("plots")
                .exact_size(280.0)
                .show(ui, |ui| {
                    // Phase portraits a quarter each, traces the rest.
                    let h = ui.available_height();
                    let w = ui.available_width();
                    let n_phase = if shown.phase { 2.0 } else { 0.0 };
                    let w_phase = if shown.traces { w * 0.25 } else { w * 0.5 } - 6.0;
                    let w_traces = w - n_phase * (w_phase + 6.0) - 4.0;
                    ui.horizontal(|ui| {
                        let size = egui::vec2(w_phase, h);
                        let down = egui::Layout::top_down(egui::Align::Min);
                        if shown.phase {
                            ui.allocate_ui_with_layout(size, down, |ui| {
                                panels::phase::show_body(self, ui)
                            });
                            ui.allocate_ui_with_layout(size, down, |ui| {
                                panels::phase::show_striker(self, ui)
                            });
                        }
                        if shown.traces {
                            ui.allocate_ui_with_layout(egui::vec2(w_traces, h), down, |ui| {
                                panels::traces::show(self, ui)
                            });
                        }
                    });
                });
        }
        egui::CentralPanel::default().show(ui, |ui| panels::mechanism::show(self, ui));
        if self.drive == super::Drive::Live && !self.paused {
            ui.ctx().request_repaint();
        }
    }
}
