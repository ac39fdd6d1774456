//! Save: writes the scene to the file named in the top bar's field (or
//! `scene.toml` when it is empty), says where it wrote (the full path),
//! and asks before it overwrites a file that is there.

use std::path::{Path, PathBuf};

use crate::app::session::Session;

/// The file Save writes when the field is empty.
pub const DEFAULT_FILE: &str = "scene.toml";

/// What the last save did, and the overwrite it waits to be confirmed.
#[derive(Debug, Default)]
pub struct SaveState {
    /// A file that exists, to overwrite once confirmed (full path).
    pub confirm: Option<PathBuf>,
    /// What the last save did ("saved to ..."), or why it failed.
    pub status: Option<Result<String, String>>,
}

/// The full path the field names.
fn target(field: &str) -> PathBuf {
    let name = match field.trim() {
        "" => DEFAULT_FILE,
        s => s,
    };
    std::path::absolute(name).unwrap_or_else(|_| PathBuf::from(name))
}

impl SaveState {
    /// The Save button (none while an overwrite waits for its answer).
    pub fn button(&mut self, field: &str, app: &mut Session, ui: &mut egui::Ui) {
        if self.confirm.is_none() {
            let path = target(field);
            let save = ui
                .button("Save")
                .on_hover_text(format!("write the current scene to {}", path.display()));
            if save.clicked() {
                if path.exists() {
                    self.confirm = Some(path);
                } else {
                    self.write(&path, app);
                }
            }
        }
    }

    /// Below the bar: the overwrite question, or what the last save did.
    pub fn message(&mut self, app: &mut Session, ui: &mut egui::Ui) {
        if let Some(path) = self.confirm.clone() {
            ui.horizontal_wrapped(|ui| {
                let [r, g, b] = crate::theme::WARNING;
                let text = format!("{} exists: overwrite it?", path.display());
                ui.colored_label(egui::Color32::from_rgb(r, g, b), text);
                if ui.button("Overwrite").clicked() {
                    self.confirm = None;
                    self.write(&path, app);
                }
                if ui.button("Cancel").clicked() {
                    self.confirm = None;
                    self.status = Some(Ok(format!("not saved: {} kept", path.display())));
                }
            });
        }
        match &self.status {
            Some(Ok(s)) => {
                ui.small(s);
            }
            Some(Err(e)) => {
                let [r, g, b] = crate::theme::ERROR;
                ui.colored_label(egui::Color32::from_rgb(r, g, b), e);
            }
            None => {}
        }
    }

    fn write(&mut self, path: &Path, app: &mut Session) {
        self.status = Some(match app.save_scene(path) {
            Ok(full) => Ok(format!("saved to {}", full.display())),
            Err(e) => Err(e.to_string()),
        });
    }
}
