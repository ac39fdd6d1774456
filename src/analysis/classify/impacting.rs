//! The regime of a parameter point with the impact effect on: the
//! attractor reached from the stuck start with impacts, as a
//! [`Classification`] the maps and the readout show like the areas I-IV.
//!
//! A stable impacting orbit is [`Regime::Impact1`], [`Regime::Impact2`] or
//! [`Regime::ImpactMany`] by its impacts per period (k in the detail); a
//! window with contacts is [`Regime::ChatterContact`]. Where no impact is
//! left after the transient the gap is wider than the motion, and the
//! regime is the one without impacts (I-IV, the detail says so).

use crate::model::{Params, State};
use crate::sim::effects::ImpactLaw;

use super::areas::classify_from_rest;
use crate::analysis::impact::attractor::{impact_attractor, ImpactRegime, WindowStats, MAX_REPEAT};
use crate::analysis::{AnalysisError, AnalysisOptions, Classification, Regime};

/// The regime with impacts for `k` impacts per period of a stable orbit.
pub fn impact_class(k: usize) -> Regime {
    match k {
        1 => Regime::Impact1,
        2 => Regime::Impact2,
        _ => Regime::ImpactMany,
    }
}

/// Classifies `p` with the impacts of `law` (see the module docs).
pub fn classify_impacting(
    p: &Params,
    law: &ImpactLaw,
    opts: &AnalysisOptions,
) -> Result<Classification, AnalysisError> {
    classify_impacting_with(p, law, opts).map(|(c, _, _)| c)
}

/// [`classify_impacting`], with the regime it named and the state the run
/// ended in (on the attractor).
pub(crate) fn classify_impacting_with(
    p: &Params,
    law: &ImpactLaw,
    opts: &AnalysisOptions,
) -> Result<(Classification, ImpactRegime, State), AnalysisError> {
    let (regime, stats) = impact_attractor(p, law, opts)?;
    let c = name_regime(p, &regime, &stats, opts)?;
    Ok((c, regime, stats.state))
}

/// The classification of what [`impact_attractor`] saw.
fn name_regime(
    p: &Params,
    regime: &ImpactRegime,
    stats: &WindowStats,
    opts: &AnalysisOptions,
) -> Result<Classification, AnalysisError> {
    let base = |regime: Regime, detail: String| Classification {
        regime,
        detail,
        period: None,
        min_y: stats.min_y,
        stick_fraction: stats.stick_fraction,
        multipliers: vec![],
        segments: vec![],
    };
    Ok(match regime {
        ImpactRegime::NoImpacts => {
            let plain = AnalysisOptions {
                impact: None,
                ..opts.clone()
            };
            let (mut c, _) = classify_from_rest(p, &plain, false)
                .map_err(|e| e.over_budget(p, "the classification without impacts"))?;
            c.detail = format!("{}; no impacts (gap wider than the motion)", c.detail);
            c
        }
        ImpactRegime::ContactHeld => base(
            Regime::Other,
            "contact held (striker resting on the body)".into(),
        ),
        ImpactRegime::Periodic { orbit } if orbit.stable => Classification {
            period: Some(orbit.period),
            multipliers: orbit.multipliers.clone(),
            ..base(impact_class(orbit.impacts), regime.label())
        },
        ImpactRegime::Periodic { orbit } => base(
            Regime::Other,
            format!(
                "impacting, the orbit found ({} impacts per period) is unstable",
                orbit.impacts
            ),
        ),
        ImpactRegime::ChatterContact {
            period,
            contacts_per_period,
            impacts_per_second,
            ..
        } => Classification {
            period: Some(*period),
            ..base(
                Regime::ChatterContact,
                format!(
                    "chattering and contact, {contacts_per_period} per period: {} contacts, {} releases in the {:.2} s up to t = {:.1} s, {:.1} impacts/s",
                    stats.contacts, stats.releases, stats.window, stats.end, impacts_per_second
                ),
            )
        },
        ImpactRegime::Chaotic { rates, exponents } => base(
            Regime::Other,
            format!(
                "chaotic impacting: lambda1 = {:.3} /s (spread {:.1e}), no orbit of up to {MAX_REPEAT} impacts per period; {:.1} impacts/s up to t = {:.1} s",
                exponents.largest(),
                exponents.spread[0],
                rates.impacts_per_second,
                stats.end
            ),
        ),
        ImpactRegime::QuasiPeriodic { rates, exponents } => base(
            Regime::Other,
            format!(
                "quasi-periodic impacting: lambda1 = {:.1e}, lambda2 = {:.1e} /s, both 0 within their spread; {:.1} impacts/s up to t = {:.1} s",
                exponents.exponents[0].value(),
                exponents.exponents[1].value(),
                rates.impacts_per_second,
                stats.end
            ),
        ),
        ImpactRegime::Transient { rates, exponents, until } => base(
            Regime::Other,
            format!(
                "transient impacting: still settling at t = {until:.1} s (no orbit of up to {MAX_REPEAT} impacts closes; lambda1 = {:.1e}, lambda2 = {:.2} /s: not chaotic); {:.1} impacts/s",
                exponents.exponents[0].value(),
                exponents.exponents[1].value(),
                rates.impacts_per_second
            ),
        ),
        ImpactRegime::Irregular { .. } => base(
            Regime::Other,
            format!(
                "irregular impacting: chattering with contacts that do not repeat ({} contacts in the {:.2} s up to t = {:.1} s; no exponents through summed chattering)",
                stats.contacts, stats.window, stats.end
            ),
        ),
    })
}
