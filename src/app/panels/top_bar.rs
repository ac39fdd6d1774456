//! The top bar: scene picker, playback (pause, step, speed, reset) and status.

use super::save::SaveState;
use super::Panel;
use crate::app::session::{Drive, Session};
use crate::scene::{SHIPPED, SPEED_RANGE};

/// The top bar's own state: the text of the scene-file field and the save.
#[derive(Debug, Default)]
pub struct TopBar {
    pub scene_path: String,
    pub save: SaveState,
}

impl Panel for TopBar {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        show(self, app, ui);
    }
}

fn show(bar: &mut TopBar, app: &mut Session, ui: &mut egui::Ui) {
    let scene_path = &mut bar.scene_path;
    // Wraps onto a second line in a narrow window rather than cutting off.
    let narrow = ui.available_width() < 1000.0;
    ui.horizontal_wrapped(|ui| {
        ui.strong("stickslip");
        let mut picked = None;
        egui::ComboBox::from_id_salt("scene_picker")
            .selected_text(app.scene_name())
            .show_ui(ui, |ui| {
                for (name, _) in SHIPPED {
                    if ui
                        .selectable_label(app.scene_name() == *name, *name)
                        .clicked()
                    {
                        picked = Some(name.to_string());
                    }
                }
            })
            .response
            .on_hover_text("scene");
        ui.add(
            egui::TextEdit::singleline(scene_path)
                .hint_text("scene file .toml")
                .desired_width(if narrow { 80.0 } else { 120.0 }),
        );
        if ui.button("Load").clicked() {
            picked = Some(scene_path.trim().to_string());
        }
        bar.save.button(scene_path, app, ui);
        if let Some(name) = picked {
            app.load_scene(&name);
        }
        ui.separator();
        let paused = app.requested().paused;
        let label = if paused { "Run" } else { "Pause" };
        // Keyboard shortcuts, unless a text field has the keyboard.
        let keys = !ui.ctx().egui_wants_keyboard_input();
        let key = |ui: &egui::Ui, k| keys && ui.input(|i| i.key_pressed(k));
        if ui.button(label).on_hover_text("Space").clicked() || key(ui, egui::Key::Space) {
            app.set_paused(!paused);
        }
        if ui
            .button("Step")
            .on_hover_text("one fixed step (S)")
            .clicked()
            || key(ui, egui::Key::S)
        {
            app.single_step();
        }
        if ui.button("Reset").on_hover_text("R").clicked() || key(ui, egui::Key::R) {
            app.reset();
        }
        let mut speed = app.requested().speed;
        let (lo, hi) = super::controls::reach(SPEED_RANGE, speed);
        let slider = egui::Slider::new(&mut speed, lo..=hi)
            .logarithmic(true)
            .text("x real time")
            .max_decimals(2);
        if ui.add(slider).changed() {
            app.set_speed(speed);
        }
        ui.separator();
        if let Some(live) = app.live() {
            let clock = egui::RichText::new(format!("t = {}", crate::units::clock(live.t)));
            ui.add(egui::Label::new(clock.monospace()).wrap_mode(egui::TextWrapMode::Extend));
            ui.colored_label(colour(live.mode), live.mode.name());
        }
        if app.drive() == Drive::Live && app.is_behind() {
            let [r, g, b] = crate::theme::WARNING;
            ui.colored_label(
                egui::Color32::from_rgb(r, g, b),
                "simulation behind real time",
            )
            .on_hover_text("the backlog is dropped; lower the speed or loosen the tolerance");
        }
    });
    ui.label(egui::RichText::new(app.scene().title.as_str()).small());
    bar.save.message(app, ui);
}

/// The mode colours the mechanism uses, for text.
pub fn colour(mode: crate::sim::Mode) -> egui::Color32 {
    let c = crate::render::mechanism::mode_colour(mode);
    egui::Color32::from_rgb(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
    )
}
