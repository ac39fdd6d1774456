//! Scrolling time traces of x1, x2 (mm), x1', x2' (m/s) and the friction
//! force (kN) over a selectable window.

use egui::Color32;
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::app::App;

pub fn show(app: &mut App, ui: &mut egui::Ui) {
    ui.horizontal(|ui| {
        ui.label("time traces, window");
        for w in [2.0, 5.0, 10.0, 30.0] {
            if ui
                .selectable_label((app.trace_window - w).abs() < 1e-9, format!("{w} s"))
                .clicked()
            {
                app.trace_window = w;
            }
        }
    });
    let t_now = app.live.map_or(0.0, |l| l.t);
    let t0 = t_now - app.trace_window;
    let series = |f: &dyn Fn(&crate::sim::Sample) -> f64| -> Vec<[f64; 2]> {
        app.history
            .since_thinned(t0, 1000)
            .map(|s| [s.t, f(s)])
            .collect()
    };
    let lines = [
        (
            "x1 (mm)",
            series(&|s| s.x[0] * 1e3),
            Color32::from_rgb(235, 150, 40),
        ),
        (
            "x2 (mm)",
            series(&|s| s.x[2] * 1e3),
            Color32::from_rgb(170, 90, 190),
        ),
        (
            "x1' (m/s)",
            series(&|s| s.x[1]),
            Color32::from_rgb(60, 170, 220),
        ),
        (
            "x2' (m/s)",
            series(&|s| s.x[3]),
            Color32::from_rgb(90, 200, 120),
        ),
        (
            "Fr (kN)",
            series(&|s| s.friction * 1e-3),
            Color32::from_rgb(220, 80, 80),
        ),
    ];
    Plot::new("traces")
        .height(ui.available_height() - 4.0)
        .legend(Legend::default().position(egui_plot::Corner::LeftTop))
        .width(ui.available_width())
        .include_x(t0)
        .include_x(t_now)
        .auto_bounds([false, true])
        .default_x_bounds(t0, t_now.max(t0 + 1e-3))
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.set_plot_bounds_x(t0..=t_now.max(t0 + 1e-3));
            for (name, pts, col) in lines {
                plot.line(Line::new(name, PlotPoints::new(pts)).color(col).width(1.2));
            }
        });
}
