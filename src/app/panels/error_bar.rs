//! The error line: the last refused input or failure, until dismissed.

use super::Panel;
use crate::app::session::Session;

#[derive(Debug, Default)]
pub struct ErrorBar;

impl Panel for ErrorBar {
    fn ui(&mut self, ui: &mut egui::Ui, s: &mut Session) {
        let Some(message) = s.error().map(|e| e.to_string()) else {
            return;
        };
        ui.horizontal(|ui| {
            let [r, g, b] = crate::theme::ERROR;
            ui.colored_label(
                egui::Color32::from_rgb(r, g, b),
                format!("Error: {message}"),
            );
            if ui.small_button("dismiss").clicked() {
                s.dismiss_error();
            }
        });
    }
}
