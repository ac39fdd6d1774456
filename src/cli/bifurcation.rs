//! The bifurcation subcommands (equilibrium, hopf, orbit, classify, curves, map).

use std::path::PathBuf;

use clap::Subcommand;
use num_complex::Complex64;
use serde::Serialize;

use crate::analysis::{self, AnalysisOptions, Criticality};
use crate::analysis::{PeriodicOrbit, Regime};
use crate::model::{Segments, State};
use crate::table::{csv_text, num, opt, Shown};

use super::output::{print, say, write_file, write_whole};
use super::{parse_range, CliError, ImpactArgs, ParamArgs, Range, ShapeArgs};

#[derive(Debug, Subcommand)]
pub enum AnalysisCommand {
    /// The slipping equilibrium, its eigenvalues and stability.
    ///
    /// The equilibrium the body rests at while it slips on the belt, the
    /// eigenvalues of its Jacobian as [re, im] pairs, and whether it is
    /// stable. More: docs/map.md.
    Equilibrium {
        #[command(flatten)]
        params: ParamArgs,
        /// Print the equilibrium as JSON.
        #[arg(long)]
        json: bool,
    },
    /// The Hopf curve mu_H(v) over a range of belt speeds.
    ///
    /// CSV columns v,mu_h,freq_hz,criticality: at each belt speed the
    /// friction coefficient where the equilibrium loses stability, the
    /// Hopf frequency, and whether the Hopf bifurcation is super- or
    /// subcritical. More: docs/map.md.
    Hopf {
        /// Belt speeds A:B:N.
        #[arg(long, value_parser = parse_range)]
        v: Range,
        /// Also write the CSV to this file.
        #[arg(long, value_parser = super::output::output_file)]
        out: Option<PathBuf>,
        /// Print the rows as JSON.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        shape: ShapeArgs,
    },
    /// The attracting periodic orbit by shooting, or its branch with --continue.
    ///
    /// Without --continue: the cycle the machine settles to at one point,
    /// found by shooting with saltation matrices: its period, Floquet
    /// multipliers, stability, regime, min y, stick fraction and segments.
    ///
    /// With --continue PARAM --range A:B: the orbit the machine settles to,
    /// continued in PARAM (v, mu, beta, gamma, c2, vcr; gap, restitution
    /// with impacts) by pseudo-arclength, both ways. With --impact-gap it
    /// is the impacting orbit (on the impact map), without it the cycle
    /// without impacts (the Filippov return map).
    ///
    /// Special points are located on the way: fold, period doubling,
    /// Neimark-Sacker (bisected on the multipliers to |m| = 1 within 1e-6),
    /// grazing (a near miss reaches the gap and the family ends) and stick
    /// onset or grazing-sliding. The output says why each end ended (left
    /// the range, grazed, vanished, step budget).
    ///
    /// --switch starts the doubled branch (2k impacts for k) at each period
    /// doubling and appends it. --out writes the branch as CSV, --png draws
    /// --measure against PARAM (stable solid, unstable dashed).
    /// More: docs/orbits.md.
    Orbit {
        #[command(flatten)]
        params: ParamArgs,
        #[command(flatten)]
        impact: ImpactArgs,
        #[command(flatten)]
        branch: super::orbit_branch::ContinueArgs,
        /// Print the orbit (or the branch) as JSON.
        #[arg(long)]
        json: bool,
    },
    /// The regime (I, II, III, IV, impacting or other) at one (v, mu).
    ///
    /// The paper's areas: I stable equilibrium, II pure-slip cycle, III
    /// stick-slip cycle with y >= 0, IV stick-slip cycle crossing y < 0,
    /// other (period-k, quasi-periodic, coexisting, ...). With --impact-gap
    /// the impacting regimes: impact-1, impact-2, impact-3+ and
    /// chatter-contact. Printed with the period, min y, stick fraction and
    /// segments. More: docs/map.md.
    Classify {
        #[command(flatten)]
        params: ParamArgs,
        #[command(flatten)]
        impact: ImpactArgs,
        /// Print the regime and its figures as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Fig. 3's curves (H, GS, SS) and the impacting orbits' curves.
    ///
    /// CSV columns curve,v,mu: the Hopf curve H, grazing-sliding GS and
    /// switching-sliding SS, continued with step control; --png draws the
    /// diagram with the areas I-IV labelled.
    ///
    /// With --impact-gap also GI (impacts begin) and the impacting orbits'
    /// curves GI+ (a near miss grazes: a new impact is born), PD, fold and
    /// NS, continued from the special points of the branches along
    /// v = const and mu = const lines. --json gives each curve's kind and
    /// points. More: docs/map.md.
    Curves {
        /// Write the CSV here instead of stdout.
        #[arg(long, value_parser = super::output::output_file)]
        out: Option<PathBuf>,
        /// Draw the diagram as a PNG.
        #[arg(long, value_parser = super::output::output_file)]
        png: Option<PathBuf>,
        /// Print each curve with its kind and points as JSON.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        impact: ImpactArgs,
        #[command(flatten)]
        shape: ShapeArgs,
    },
    /// A regime map over (v, mu); `map merge` joins its tiles.
    ///
    /// Each cell of the grid --v A:B:N x --mu A:B:M classified in parallel:
    /// CSV columns v,mu,regime,period,min_y,stick_fraction,detail (detail:
    /// the kind of other, or an impacting orbit's impacts per period).
    ///
    /// By default every cell by brute force (a transient from the stuck
    /// start, then shooting), the reference; --warm starts each cell from a
    /// computed neighbour's cycle; --adaptive refines a coarse grid only
    /// where the class changes and adds the column computed.
    ///
    /// --starts K names a cell with two attractors coexisting; --lyapunov
    /// adds the column lambda1. At most 1024 x 1024 cells a run: larger
    /// maps go in tiles (--tile I/N, then `map merge`).
    /// More: docs/map.md, docs/cluster.md.
    Map(Box<super::map::MapArgs>),
}

fn print_json(v: &impl Serialize) -> Result<(), CliError> {
    let s = serde_json::to_string_pretty(v).map_err(|e| CliError::Failed(e.to_string()))?;
    print(&(s + "\n"))
}

/// `equilibrium --json`.
#[derive(Serialize)]
struct EquilibriumJson<'a> {
    position: State,
    eigenvalues: &'a [Complex64],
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

impl HopfRow {
    /// The curve's point at belt speed `v`, if there is one.
    fn at(curve: &analysis::HopfCurve, v: f64) -> Self {
        let h = curve.point(v);
        HopfRow {
            v,
            mu_h: h.as_ref().map(|h| h.mu),
            freq_hz: h.as_ref().map(|h| h.omega / std::f64::consts::TAU),
            criticality: h.map(|h| h.criticality),
        }
    }
}

/// Sweeps of more points than this report their progress on stderr.
const HOPF_PROGRESS_FROM: usize = 100_000;

/// The Hopf curve's rows over the sweep (d* and the frequency computed
/// once); long sweeps say how far they are on stderr, in tenths.
fn hopf_rows(p: &crate::model::Params, v: &Range) -> Vec<HopfRow> {
    let curve = analysis::HopfCurve::new(p);
    let n = v.count;
    let mut rows = Vec::with_capacity(n);
    for (i, vi) in v.values().enumerate() {
        rows.push(HopfRow::at(&curve, vi));
        if n >= HOPF_PROGRESS_FROM && (i + 1) % (n / 10) == 0 {
            eprintln!("hopf: {} of {n} belt speeds", i + 1);
        }
    }
    rows
}

/// One CSV row of `hopf` ("none" where v has no Hopf point).
#[derive(Serialize, Default)]
struct HopfCsvRow {
    v: Shown<f64>,
    mu_h: Option<Shown<f64>>,
    freq_hz: Option<Shown<f64>>,
    criticality: &'static str,
}

impl From<&HopfRow> for HopfCsvRow {
    fn from(r: &HopfRow) -> Self {
        Self {
            v: num(r.v),
            mu_h: opt(r.mu_h),
            freq_hz: opt(r.freq_hz),
            criticality: r.criticality.map_or("none", |c| c.as_str()),
        }
    }
}

/// One CSV row of `curves`: a point of a Fig. 3 curve.
#[derive(Serialize, Default)]
struct CurveRow {
    curve: &'static str,
    v: Shown<f64>,
    mu: Shown<f64>,
}

/// `orbit --json`: the orbit's own fields and its regime.
#[derive(Serialize)]
struct OrbitJson<'a> {
    #[serde(flatten)]
    orbit: &'a PeriodicOrbit,
    regime: Regime,
    detail: &'a str,
}

pub fn run(cmd: AnalysisCommand) -> Result<(), CliError> {
    let opts = AnalysisOptions::default();
    match cmd {
        AnalysisCommand::Equilibrium { params, json } => {
            let p = params.params()?;
            let eq = analysis::equilibrium(&p).map_err(CliError::from)?;
            if json {
                print_json(&EquilibriumJson {
                    position: eq.x,
                    eigenvalues: &eq.eigenvalues,
                    stable: eq.stable,
                })
            } else {
                say!("equilibrium x = {:?}, stable = {}", eq.x, eq.stable);
                for e in &eq.eigenvalues {
                    say!("  eigenvalue {:+.6} {:+.6}i", e.re, e.im);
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
            for vi in v.values() {
                shape.params_with(Some(vi), None)?;
            }
            let rows = hopf_rows(&p, &v);
            let csv = csv_text(rows.iter().map(HopfCsvRow::from), true);
            if let Some(path) = out {
                write_file(&path, &csv)?;
            }
            if json {
                print_json(&rows)
            } else {
                print(&csv)
            }
        }
        AnalysisCommand::Orbit {
            params,
            impact,
            branch,
            json,
        } => {
            let p = params.params()?;
            let law = impact.law()?;
            if branch.param.is_some() {
                let machine = crate::model::Machine::new(p, law);
                return super::orbit_branch::run(&machine, &branch, json);
            }
            if law.is_some() {
                return Err(CliError::Usage(
                    "--impact-gap: orbit gives the impacting orbit with --continue PARAM \
                     --range A:B; for the attractor at one point use `classify --impact-gap`"
                        .into(),
                ));
            }
            let o = analysis::attractor_orbit_for(&p, &opts).map_err(CliError::from)?;
            let (regime, detail) = analysis::cycle_regime(&o);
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
                    Segments(&o.segments)
                );
                for m in &o.multipliers {
                    say!("  multiplier {:+.6} {:+.6}i", m.re, m.im);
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
            let c = analysis::classify(&p, &opts)
                .map_err(|e| CliError::from(e.over_budget(&p, "the classification")))?;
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
                        Segments(&c.segments).to_string()
                    }
                );
                if let Some(e) = &c.evidence {
                    say!("evidence: {}", e.summary());
                }
                Ok(())
            }
        }
        AnalysisCommand::Curves {
            out,
            png,
            json,
            impact,
            shape,
        } => {
            let p = shape.params()?;
            let law = impact.law()?;
            let opts = AnalysisOptions {
                impact: law,
                ..opts
            };
            let curves = analysis::curve_set(&p, &opts).map_err(CliError::from)?;
            let csv = csv_text(
                curves.iter().flat_map(|c| {
                    c.points.iter().map(|q| CurveRow {
                        curve: c.kind.as_str(),
                        v: num(q[0]),
                        mu: num(q[1]),
                    })
                }),
                true,
            );
            if let Some(png) = &png {
                write_whole(png, |path| {
                    crate::figures::draw_regime_map(
                        path,
                        &crate::figures::regime_map_title(law.as_ref()),
                        &p,
                        &curves,
                        &[],
                        &analysis::FIG3_LABELS,
                    )
                    .map_err(CliError::from)
                })?;
            }
            match (out, json) {
                (Some(path), true) => {
                    write_file(&path, &csv)?;
                    print_json(&curves)
                }
                (Some(path), false) => write_file(&path, &csv),
                (None, true) => print_json(&curves),
                (None, false) => print(&csv),
            }
        }
        AnalysisCommand::Map(args) => super::map::run(*args),
    }
}
