//! The error line: the last refused input or failure, until dismissed.

use crate::app::App;

pub fn show(app: &mut App, ui: &mut egui::Ui, message: &str) {
    ui.horizontal(|ui| {
        ui.colored_label(
            egui::Color32::from_rgb(220, 60, 60),
            format!("Error: {message}"),
        );
        if ui.small_button("dismiss").clicked() {
            app.error = None;
        }
    });
}
