//! Time traces stacked one quantity per plot, each with its unit, on one
//! linked time axis: displacements x1, x2 (mm), velocities x1', x2' (m/s)
//! and the friction force Fr (kN). (On one shared axis the millimetres
//! dwarfed the velocities.)

use egui::Color32;
use egui_plot::{Line, Plot, PlotPoints};

use super::Panel;
use crate::app::session::Session;
use crate::sim::Sample;

/// Trace windows offered as buttons (s).
const WINDOWS: [f64; 4] = [2.0, 5.0, 10.0, 30.0];
/// Most points per trace (plots need no more than they have pixels).
const MAX_POINTS: usize = 1000;
/// Smallest height of one stacked plot (points).
const MIN_PLOT_HEIGHT: f32 = 40.0;

/// One stacked plot: its quantity, unit and the series it shows.
struct Stack {
    id: &'static str,
    unit: &'static str,
    series: &'static [Series],
}

struct Series {
    name: &'static str,
    colour: [u8; 3],
    value: fn(&Sample) -> f64,
}

const STACKS: [Stack; 3] = [
    Stack {
        id: "trace_x",
        unit: "mm",
        series: &[
            Series {
                name: "x1",
                colour: [235, 150, 40],
                value: |s| s.x[0] * 1e3,
            },
            Series {
                name: "x2",
                colour: [170, 90, 190],
                value: |s| s.x[2] * 1e3,
            },
        ],
    },
    Stack {
        id: "trace_v",
        unit: "m/s",
        series: &[
            Series {
                name: "x1'",
                colour: [60, 170, 220],
                value: |s| s.x[1],
            },
            Series {
                name: "x2'",
                colour: [90, 200, 120],
                value: |s| s.x[3],
            },
        ],
    },
    Stack {
        id: "trace_f",
        unit: "kN",
        series: &[Series {
            name: "Fr",
            colour: [220, 80, 80],
            value: |s| s.friction * 1e-3,
        }],
    },
];

#[derive(Debug, Default)]
pub struct Traces;

impl Panel for Traces {
    fn ui(&mut self, ui: &mut egui::Ui, app: &mut Session) {
        show(app, ui);
    }
}

fn show(app: &mut Session, ui: &mut egui::Ui) {
    // One short row (the legends sit in the plots' corners), so a low
    // window leaves the height to the plots.
    ui.horizontal(|ui| {
        ui.spacing_mut().item_spacing.x = 4.0;
        // The word goes first when the buttons alone just fit.
        if ui.available_width() >= 200.0 {
            ui.label("traces");
        }
        for w in WINDOWS {
            let on = (app.view().trace_window - w).abs() < 1e-9;
            if ui.selectable_label(on, format!("{w} s")).clicked() {
                app.view_mut().trace_window = w;
            }
        }
    });
    let t_now = app.live().map_or(0.0, |l| l.t);
    let t0 = t_now - app.view().trace_window;
    let t1 = t_now.max(t0 + 1e-3);
    let samples: Vec<&Sample> = app.history().since_thinned(t0, MAX_POINTS).collect();
    let gap = ui.spacing().item_spacing.y;
    let n = STACKS.len() as f32;
    let height = ((ui.available_height() - gap * (n - 1.0)) / n).max(MIN_PLOT_HEIGHT);
    let link = egui::Id::unique("stickslip_trace_time");
    for (k, stack) in STACKS.iter().enumerate() {
        let last = k + 1 == STACKS.len();
        let plot = Plot::new(stack.id)
            .height(height)
            .width(ui.available_width())
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .y_axis_label(stack.unit)
            .y_axis_min_width(36.0)
            .show_x(false)
            .auto_bounds([false, true])
            .default_x_bounds(t0, t1)
            .allow_scroll(false);
        // Only the bottom plot labels the shared time axis.
        let plot = if last {
            plot.x_axis_label("t (s)")
        } else {
            plot.show_axes([false, true])
        };
        let shown = plot.show(ui, |plot| {
            plot.set_plot_bounds_x(t0..=t1);
            for s in stack.series {
                let pts: Vec<[f64; 2]> = samples.iter().map(|x| [x.t, (s.value)(x)]).collect();
                let [r, g, b] = s.colour;
                plot.line(
                    Line::new(format!("{} ({})", s.name, stack.unit), PlotPoints::new(pts))
                        .color(Color32::from_rgb(r, g, b))
                        .width(1.2),
                );
            }
        });
        legend(ui, shown.response.rect, stack.series);
    }
}

/// The series' names in their colours, right-aligned in the plot's top
/// corner (small, above the curves).
fn legend(ui: &egui::Ui, rect: egui::Rect, series: &[Series]) {
    // The visible part only: a plot wider than its panel is clipped.
    let rect = rect.intersect(ui.clip_rect());
    let painter = ui.painter_at(rect);
    let font = egui::FontId::proportional(11.0);
    let mut right = rect.right() - 6.0;
    for s in series.iter().rev() {
        let [r, g, b] = s.colour;
        let galley =
            painter.layout_no_wrap(s.name.into(), font.clone(), Color32::from_rgb(r, g, b));
        let pos = egui::pos2(right - galley.size().x, rect.top() + 2.0);
        let bg = egui::Rect::from_min_size(pos, galley.size()).expand(1.0);
        painter.rect_filled(bg, 2.0, ui.visuals().extreme_bg_color.gamma_multiply(0.8));
        right = pos.x - 8.0;
        painter.galley(pos, galley, Color32::WHITE);
    }
}
