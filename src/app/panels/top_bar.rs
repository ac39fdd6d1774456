//! The top bar: scene picker, playback (pause, step, speed, reset) and status.

use crate::app::{App, Drive};
use crate::scene::{SHIPPED, SPEED_RANGE};

pub fn show(app: &mut App, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        ui.strong("stickslip");
        let mut picked = None;
        egui::ComboBox::from_id_salt("scene_picker")
            .selected_text(app.scene_name.as_str())
            .show_ui(ui, |ui| {
                for (name, _) in SHIPPED {
                    if ui
                        .selectable_label(app.scene_name == *name, *name)
                        .clicked()
                    {
                        picked = Some(name.to_string());
                    }
                }
            })
            .response
            .on_hover_text("scene");
        ui.add(
            egui::TextEdit::singleline(&mut app.scene_path)
                .hint_text("scene file .toml")
                .desired_width(140.0),
        );
        if ui.button("Load").clicked() {
            picked = Some(app.scene_path.trim().to_string());
        }
        if let Some(name) = picked {
            app.load_scene(&name);
        }
        ui.separator();
        let label = if app.paused { "Run" } else { "Pause" };
        // Keyboard shortcuts, unless a text field has the keyboard.
        let keys = !ui.ctx().egui_wants_keyboard_input();
        let key = |ui: &egui::Ui, k| keys && ui.input(|i| i.key_pressed(k));
        if ui.button(label).on_hover_text("Space").clicked() || key(ui, egui::Key::Space) {
            let paused = !app.paused;
            app.set_paused(paused);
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
        let mut speed = app.speed;
        let slider = egui::Slider::new(&mut speed, SPEED_RANGE.0..=SPEED_RANGE.1)
            .logarithmic(true)
            .text("x real time")
            .max_decimals(2);
        if ui.add(slider).changed() {
            app.set_speed(speed);
        }
        ui.separator();
        if let Some(live) = app.live {
            ui.monospace(format!("t = {:8.3} s", live.t));
            ui.colored_label(colour(live.mode), live.mode.name());
        }
        if app.drive == Drive::Live && app.is_behind() {
            ui.colored_label(
                egui::Color32::from_rgb(230, 120, 30),
                "simulation behind real time",
            )
            .on_hover_text("the backlog is dropped; lower the speed or loosen the tolerance");
        }
    });
    ui.label(egui::RichText::new(app.scene.title.as_str()).small());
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
