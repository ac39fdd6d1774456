//! The analysis subcommands (equilibrium, hopf, orbit, classify, curves, map).

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::Subcommand;
use serde::Serialize;

use crate::analysis::{self, AnalysisError, AnalysisOptions, Criticality};
use crate::analysis::{PeriodicOrbit, Regime};
use crate::model::State;

use super::{parse_range, CliError, ImpactArgs, ParamArgs, Range, ShapeArgs};

#[derive(Debug, Subcommand)]
pub enum AnalysisCommand {
    /// The slipping equilibrium, its eigenvalues and stability.
    Equilibrium {
        #[command(flatten)]
        params: ParamArgs,
        #[arg(long)]
        json: bool,
    },
    /// The Hopf curve mu_H(v): CSV columns v,mu_h,freq_hz,criticality.
    Hopf {
        /// Belt speeds A:B:N.
        #[arg(long, value_parser = parse_range)]
        v: Range,
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        shape: ShapeArgs,
    },
    /// The attracting periodic orbit by shooting: period, multipliers, regime.
    Orbit {
        #[command(flatten)]
        params: ParamArgs,
        #[arg(long)]
        json: bool,
    },
    /// The regime (I, II, III, IV or other) at one (v, mu).
    Classify {
        #[command(flatten)]
        params: ParamArgs,
        #[command(flatten)]
        impact: ImpactArgs,
        #[arg(long)]
        json: bool,
    },
    /// The curves of Fig. 3 (H, GS, SS): CSV columns curve,v,mu; PNG diagram.
    Curves {
        #[arg(long)]
        out: Option<PathBuf>,
        #[arg(long)]
        png: Option<PathBuf>,
        #[command(flatten)]
        shape: ShapeArgs,
    },
    /// A regime map (brute force, `--warm` or `--adaptive`): CSV columns
    /// v,mu,regime,period,min_y,stick_fraction (+ computed when adaptive);
    /// `map merge` joins tiles.
    Map(Box<super::map::MapArgs>),
}

fn cli_err(e: AnalysisError) -> CliError {
    e.into()
}

fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    std::fs::write(path, text)
        .map_err(|e| CliError::io(format!("cannot write {}", path.display()), e))
}

fn print_json(v: &impl Serialize) -> Result<(), CliError> {
    let s = serde_json::to_string_pretty(v).map_err(|e| CliError::Failed(e.to_string()))?;
    let mut out = std::io::stdout().lock();
    writeln!(out, "{s}").map_err(|e| CliError::io("stdout", e))
}

/// println! that stops quietly when stdout is closed (`| head`).
macro_rules! say {
    ($($arg:tt)*) => {{
        let _ = writeln!(std::io::stdout().lock(), $($arg)*);
    }};
}

/// `equilibrium --json`.
#[derive(Serialize)]
struct EquilibriumJson<'a> {
    position: State,
    eigenvalues: &'a [[f64; 2]],
    stable: bool,
}

/// One row of `hopf --json` (nulls where v has no Hopf point).
#[derive(Serialize)]
struct HopfRow {
    v: f64,
    mu_h: Option<f64>,
    freq_hz: Option<f64>,
    criticality: Option<Criticality>,
}

/// `orbit --json`: the orbit's own fields and its regime.
#[derive(Serialize)]
struct OrbitJson<'a> {
    #[serde(flatten)]
    orbit: &'a PeriodicOrbit,
    regime: Regime,
    detail: &'a str,
}

use super::map::LABELS;

pub fn run(cmd: AnalysisCommand) -> Result<(), CliError> {
    let opts = AnalysisOptions::default();
    match cmd {
        AnalysisCommand::Equilibrium { params, json } => {
            let p = params.params()?;
            let eq = analysis::equilibrium(&p).map_err(cli_err)?;
            if json {
                print_json(&EquilibriumJson {
                    position: eq.x,
                    eigenvalues: &eq.eigenvalues,
                    stable: eq.stable,
                })
            } else {
                say!("equilibrium x = {:?}, stable = {}", eq.x, eq.stable);
                for e in &eq.eigenvalues {
                    say!("  eigenvalue {:+.6} {:+.6}i", e[0], e[1]);
                }
                Ok(())
            }
        }
        AnalysisCommand::Hopf {
            v,
            out,
            json,
            shape,
        } => {
            let p = shape.params()?;
            let mut rows = Vec::new();
            let mut csv = String::from("v,mu_h,freq_hz,criticality\n");
            for vi in v.values() {
                match analysis::hopf_point(&p, vi) {
                    Some(h) => {
                        let f = h.omega / std::f64::consts::TAU;
                        csv += &format!("{vi},{},{f},{}\n", h.mu, h.criticality.as_str());
                        rows.push(HopfRow {
                            v: vi,
                            mu_h: Some(h.mu),
                            freq_hz: Some(f),
                            criticality: Some(h.criticality),
                        });
                    }
                    None => {
                        csv += &format!("{vi},,,none\n");
                        rows.push(HopfRow {
                            v: vi,
                            mu_h: None,
                            freq_hz: None,
                            criticality: None,
                        });
                    }
                }
            }
            if let Some(path) = out {
                write_file(&path, &csv)?;
            }
            if json {
                print_json(&rows)
            } else {
                let _ = std::io::stdout().lock().write_all(csv.as_bytes());
                Ok(())
            }
        }
        AnalysisCommand::Orbit { params, json } => {
            let p = params.params()?;
            let o = analysis::attractor_orbit_for(&p, &opts).map_err(cli_err)?;
            let (regime, detail) = analysis::cycle_regime(&o);
            let segs: Vec<&str> = o.segments.iter().map(|m| m.name()).collect();
            if json {
                print_json(&OrbitJson {
                    orbit: &o,
                    regime,
                    detail,
                })
            } else {
                say!(
                    "period {:.9} s, stable {}, regime {regime} ({detail})",
                    o.period,
                    o.stable
                );
                say!(
                    "min_y {:.6}, stick fraction {:.4}, segments {}",
                    o.min_y,
                    o.stick_fraction,
                    segs.join(" ")
                );
                for m in &o.multipliers {
                    say!("  multiplier {:+.6} {:+.6}i", m[0], m[1]);
                }
                Ok(())
            }
        }
        AnalysisCommand::Classify {
            params,
            impact,
            json,
        } => {
            let p = params.params()?;
            let opts = AnalysisOptions {
                impact: impact.law()?,
                ..opts
            };
            let c = analysis::classify(&p, &opts).map_err(cli_err)?;
            if json {
                print_json(&c)
            } else {
                say!("regime {} ({})", c.regime, c.detail);
                say!(
                    "period {}, min_y {}, stick fraction {}, segments {}",
                    crate::units::quantity(c.period, "s"),
                    crate::units::quantity(Some(c.min_y), "m/s"),
                    crate::units::plain(c.stick_fraction),
                    if c.segments.is_empty() {
                        "none".to_string()
                    } else {
                        let names: Vec<&str> = c.segments.iter().map(|m| m.name()).collect();
                        names.join(" ")
                    }
                );
                Ok(())
            }
        }
        AnalysisCommand::Curves { out, png, shape } => {
            let p = shape.params()?;
            let curves = analysis::fig3_curves(&p, &opts).map_err(cli_err)?;
            let mut csv = String::from("curve,v,mu\n");
            for c in &curves {
                for q in &c.points {
                    csv += &format!("{},{},{}\n", c.kind.as_str(), q[0], q[1]);
                }
            }
            if let Some(path) = &png {
                analysis::figures::draw_diagram(
                    path,
                    &analysis::figures::diagram_title(None),
                    &p,
                    &curves,
                    &[],
                    &LABELS,
                )?;
            }
            match out {
                Some(path) => write_file(&path, &csv),
                None => {
                    let _ = std::io::stdout().lock().write_all(csv.as_bytes());
                    Ok(())
                }
            }
        }
        AnalysisCommand::Map(args) => super::map::run(*args),
    }
}
