//! `stickslip figures --out DIR`: every figure of the paper's results,
//! fig3.png to fig17.png, from the shipped scenes, with progress on stderr.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Args;

use crate::analysis::studies::{lobes, modes, modulation, section5, settle, spectrum};
use crate::analysis::{self, AnalysisOptions};
use crate::figures::studies as fig;
use crate::model::Params;
use crate::scene::Scene;

use super::output::write_whole;
use super::CliError;

#[derive(Debug, Clone, Args)]
pub struct FiguresArgs {
    /// Directory the PNG files go to (created if missing).
    #[arg(long, value_parser = super::output::output_folder)]
    pub out: PathBuf,
    /// Only these figures (numbers 3..=17, comma-separated).
    #[arg(long, value_delimiter = ',')]
    pub only: Vec<u32>,
}

fn scene(name: &str) -> Result<Params, CliError> {
    Scene::load(name)
        .map(|s| s.params)
        .map_err(|e| CliError::Failed(format!("shipped scene {name}: {e}")))
}

/// The settling sweeps of Fig. 11: belt speeds at gamma 0.8 and frequency
/// ratios at v = 1.5 m/s (the paper's Fig. 10 case), mu = 0.3.
pub const FIG11_V: (f64, f64, usize) = (0.6, 2.0, 15);
pub const FIG11_GAMMA: (f64, f64, usize) = (0.1, 1.0, 19);

fn values((a, b, n): (f64, f64, usize)) -> Vec<f64> {
    analysis::grid_values(a, b, n)
}

/// Draws figure `n` into DIR/figN.png (whole or not at all).
fn draw(n: u32, dir: &Path) -> Result<String, CliError> {
    let path = dir.join(format!("fig{n}.png"));
    write_whole(&path, |tmp| draw_figure(n, tmp))?;
    Ok(path.display().to_string())
}

fn draw_figure(n: u32, path: &Path) -> Result<(), CliError> {
    let opts = AnalysisOptions::default();
    let settle_opts = settle::SettleOptions::default();
    match n {
        3 => {
            let p = Params::default();
            let curves = analysis::fig3_curves(&p, &opts)?;
            let title = crate::figures::regime_map_title(None);
            crate::figures::draw_regime_map(
                path,
                &title,
                &p,
                &curves,
                &[],
                &analysis::FIG3_LABELS,
            )?;
        }
        4 => {
            let p = scene("point-i")?;
            fig::section5::fig4(path, &p, &section5::start_trace(&p, 3.0)?)?;
        }
        5 => {
            let i = section5::steady_trace("I", &scene("point-i")?, 2.0)?;
            let ii = section5::steady_trace("II", &scene("point-ii")?, 2.0)?;
            fig::section5::portraits(path, "Fig. 5: attractors at the points I and II", &[i, ii])?;
        }
        6 => {
            let ii = section5::steady_trace("II", &scene("point-ii")?, 2.0)?;
            fig::section5::histories(path, "Fig. 6: one period", &ii)?;
        }
        7 => {
            let iii = section5::steady_trace("III", &scene("point-iii")?, 2.0)?;
            fig::section5::portraits(path, "Fig. 7: the stick-slip cycle at point III", &[iii])?;
        }
        8 => {
            let iii = section5::steady_trace("III", &scene("point-iii")?, 2.0)?;
            fig::section5::histories(path, "Fig. 8: one period", &iii)?;
        }
        9 => fig::section5::fig9(
            path,
            &section5::steady_trace("IV", &scene("point-iv")?, 2.0)?,
        )?,
        10 => {
            let rs = [0.1, 0.8]
                .iter()
                .map(|&g| {
                    settle::settle(
                        &Params::paper(1.5, 0.3).with_ratios(Params::default().beta(), g),
                        &settle_opts,
                    )
                })
                .collect::<Result<Vec<_>, _>>()?;
            fig::settle::draw_traces(path, &rs)?;
        }
        11 => {
            let beta = Params::default().beta();
            let vs = values(FIG11_V);
            let gs = values(FIG11_GAMMA);
            use rayon::prelude::*;
            let rv = vs
                .par_iter()
                .map(|&v| {
                    settle::settle(&Params::paper(v, 0.3).with_ratios(beta, 0.8), &settle_opts)
                })
                .collect::<Result<Vec<_>, _>>()?;
            let rg = gs
                .par_iter()
                .map(|&g| {
                    settle::settle(&Params::paper(1.5, 0.3).with_ratios(beta, g), &settle_opts)
                })
                .collect::<Result<Vec<_>, _>>()?;
            fig::settle::draw_sweeps(path, &[("v (m/s)", &vs, &rv), ("gamma", &gs, &rg)])?;
        }
        12 | 13 => {
            let name = if n == 12 {
                "beta0.3-gamma1.0"
            } else {
                "beta0.3-gamma1.2"
            };
            let r = modes::modes(&scene(name)?, &Default::default())?;
            fig::modes::draw_motion(path, &r, 1.5)?;
        }
        14 => {
            let r = spectrum::spectrum(&scene("beta0.4-gamma1.2")?, &Default::default())?;
            fig::spectrum::draw(path, &r, 3.0)?;
        }
        15 | 16 => {
            let p = if n == 15 {
                scene("gamma3")?.with_ratios(0.3, 10.0)
            } else {
                scene("gamma3")?
            };
            fig::lobes::draw(path, &lobes::lobes(&p, &Default::default())?)?;
        }
        17 => {
            let r = modulation::modulation(&scene("gamma6")?, &Default::default())?;
            fig::modulation::draw(path, &r, 6.0)?;
        }
        _ => {
            return Err(CliError::Usage(format!(
                "no figure {n}: the paper's results are Figs. 3 to 17"
            )))
        }
    }
    Ok(())
}

pub fn run(a: &FiguresArgs) -> Result<(), CliError> {
    let list: Vec<u32> = if a.only.is_empty() {
        (3..=17).collect()
    } else {
        a.only.clone()
    };
    if let Some(bad) = list.iter().find(|n| !(3..=17).contains(*n)) {
        return Err(CliError::Usage(format!(
            "no figure {bad}: the paper's results are Figs. 3 to 17"
        )));
    }
    std::fs::create_dir_all(&a.out)
        .map_err(|e| CliError::io(format!("cannot create {}", a.out.display()), e))?;
    let start = Instant::now();
    for (k, n) in list.iter().enumerate() {
        let t = Instant::now();
        eprint!("figures: [{}/{}] fig{n} ... ", k + 1, list.len());
        let file = draw(*n, &a.out)?;
        eprintln!("{file} ({:.1} s)", t.elapsed().as_secs_f64());
    }
    eprintln!(
        "figures: {} written in {:.1} s",
        list.len(),
        start.elapsed().as_secs_f64()
    );
    Ok(())
}
