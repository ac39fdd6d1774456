//! The gap study (`stickslip study impact`): what the impacts do as the gap
//! delta varies, and the grazing gap of the non-impacting cycle, where
//! impacts begin.

use serde::Serialize;

use crate::model::Params;
use crate::sim::effects::ImpactLaw;

use super::merit::{Merit, MeritStart};
use crate::analysis::curves::grazing_impact::{max_gap, on_equilibrium};
use crate::analysis::impact::{impact_regime, ImpactRegime};
use crate::analysis::{AnalysisError, AnalysisOptions};

/// The gap at which impacts begin: max(x2 - x1) over the non-impacting
/// attractor's cycle (found by shooting), located as the section
/// x2' - x1' = 0 falling on one period.
pub fn grazing_gap(p: &Params, opts: &AnalysisOptions) -> Result<f64, AnalysisError> {
    let orbit = crate::analysis::attractor_orbit_for(p, opts)?;
    if on_equilibrium(&orbit.x0, &crate::analysis::equilibrium(p)?) {
        return Err(AnalysisError::NotFound(
            "the attractor is the equilibrium: no cycle, so no grazing gap".into(),
        ));
    }
    max_gap(p, orbit.x0, orbit.period, opts.rtol)
}

/// One gap of the study `stickslip study impact`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GapPoint {
    /// delta (m).
    pub gap: f64,
    pub regime: String,
    /// Impacts per period of a periodic impacting attractor.
    pub impacts_per_period: Option<usize>,
    pub period: Option<f64>,
    /// Mean closing velocity w- of the impacts (m/s; 0 without impacts).
    pub impact_velocity: f64,
    pub impacts_per_second: f64,
    /// Energy of the blows per second (W): the drill's figure of merit.
    pub delivered_power: f64,
    /// Floquet multipliers of the periodic attractor (largest first).
    pub multipliers: Vec<num_complex::Complex64>,
}

/// The gap study: what the impacts do as delta varies, with the grazing gap
/// of the non-impacting cycle (where impacts begin) when that cycle exists.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GapSweep {
    pub restitution: f64,
    pub grazing_gap: Option<f64>,
    pub points: Vec<GapPoint>,
}

/// Sweeps the gap at fixed parameters and restitution (in parallel).
pub fn gap_sweep(
    p: &Params,
    restitution: f64,
    gaps: &[f64],
    opts: &AnalysisOptions,
) -> Result<GapSweep, AnalysisError> {
    use rayon::prelude::*;
    p.validate()?;
    for &gap in gaps {
        ImpactLaw { gap, restitution }.validate()?;
    }
    let points = gaps
        .par_iter()
        .map(|&gap| {
            let law = ImpactLaw { gap, restitution };
            let regime = impact_regime(p, &law, opts)?;
            Ok(gap_point(gap, &regime))
        })
        .collect::<Result<Vec<_>, AnalysisError>>()?;
    Ok(GapSweep {
        restitution,
        grazing_gap: grazing_gap(p, opts).ok(),
        points,
    })
}

/// The gap study's row: the merit of the attractor from the stuck start.
fn gap_point(gap: f64, regime: &ImpactRegime) -> GapPoint {
    let m = Merit::from_regime(regime, MeritStart::Rest, f64::NAN);
    GapPoint {
        gap,
        regime: m.label,
        impacts_per_period: m.impacts_per_period,
        period: m.period,
        impact_velocity: m.impact_velocity,
        impacts_per_second: m.impacts_per_second,
        delivered_power: m.delivered_power,
        multipliers: m.multipliers,
    }
}
