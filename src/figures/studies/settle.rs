//! Figs. 10 and 11: self-excitation and settling, settling time against
//! a swept parameter.

use std::path::Path;

use super::super::error::FigureError;
use super::super::panels::{draw_panels, Series, Style, Subplot, BLUE_, GREY_, RED_};
use crate::analysis::studies::settle::SettleResult;

/// Fig. 10: the body's velocity x1' from launch, one panel per result.
pub fn draw_traces(path: &Path, results: &[SettleResult]) -> Result<(), FigureError> {
    let panels: Vec<Subplot> = results
        .iter()
        .map(|r| Subplot {
            title: format!(
                "v = {} m/s, mu = {}, beta = {:.3}, gamma = {:.3}: {}",
                r.v,
                r.mu,
                r.beta,
                r.gamma,
                match r.settling_time {
                    Some(t) => format!("settles in {t:.2} s"),
                    None => r.note.clone(),
                }
            ),
            x: "t (s)".into(),
            y: "x1' (m/s)".into(),
            series: vec![Series::line(
                "",
                r.trace.iter().map(|q| (q[0], q[1])).collect(),
                BLUE_,
                1,
            )],
            ..Subplot::default()
        })
        .collect();
    let h = 320 * panels.len().max(1) as u32 + 40;
    draw_panels(
        path,
        "Self-excitation and settling (Fig. 10)",
        &panels,
        1,
        (1000, h),
    )
}

/// Fig. 11's chart: settling time (simulated and linear prediction)
/// against the swept parameter `axis`, whose values are `xs`.
pub fn sweep_panel(axis: &str, xs: &[f64], results: &[SettleResult]) -> Subplot {
    let pts = |f: &dyn Fn(&SettleResult) -> Option<f64>| -> Vec<(f64, f64)> {
        xs.iter()
            .zip(results)
            .filter_map(|(x, r)| f(r).map(|y| (*x, y)))
            .collect()
    };
    let sim = pts(&|r| r.settling_time);
    let lin = pts(&|r| r.predicted_time);
    let t_max = results
        .iter()
        .filter_map(|r| r.settling_time)
        .fold(0.0, f64::max);
    let unsettled: Vec<(f64, f64)> = xs
        .iter()
        .zip(results)
        .filter(|(_, r)| r.settling_time.is_none())
        .map(|(x, r)| {
            (
                *x,
                if r.note.contains("stable") {
                    0.0
                } else {
                    t_max
                },
            )
        })
        .collect();
    let fixed = results.first().map_or(String::new(), |r| {
        let mut parts = vec![];
        for (name, value) in [
            ("v", r.v),
            ("mu", r.mu),
            ("beta", r.beta),
            ("gamma", r.gamma),
        ] {
            if !axis.starts_with(name) {
                parts.push(format!("{name} = {value:.3}"));
            }
        }
        parts.join(", ")
    });
    Subplot {
        title: format!("against {axis} ({fixed})"),
        x: axis.into(),
        y: "settling time (s)".into(),
        series: vec![
            Series::line("simulated", sim, BLUE_, 1).styled(Style::Markers),
            Series::line("linear ln(A_s/A_0)/Re(lambda)", lin, RED_, 2).styled(Style::Dashed),
            Series::line(
                "no number (top: not settled in time; 0: stable equilibrium)",
                unsettled,
                GREY_,
                1,
            )
            .styled(Style::Markers),
        ],
        ..Subplot::default()
    }
}

/// Fig. 11: one chart per sweep.
pub fn draw_sweeps(
    path: &Path,
    sweeps: &[(&str, &[f64], &[SettleResult])],
) -> Result<(), FigureError> {
    let panels: Vec<_> = sweeps
        .iter()
        .map(|(a, xs, rs)| sweep_panel(a, xs, rs))
        .collect();
    let h = 560 * panels.len().max(1) as u32 + 40;
    draw_panels(
        path,
        "Settling time to 95% of the steady amplitude of x1' (Fig. 11)",
        &panels,
        1,
        (1000, h),
    )
}
