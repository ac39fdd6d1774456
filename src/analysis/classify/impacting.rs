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
use crate::analysis::impact::attractor::{
    impact_attractor, ImpactRates, ImpactRegime, WindowStats,
};
use crate::analysis::impact::MAX_ORBIT_IMPACTS;
use crate::analysis::{AnalysisError, AnalysisOptions, Classification, Evidence, LongRun, Regime};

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

/// The classification of what [`impact_attractor`] saw, with its evidence.
fn name_regime(
    p: &Params,
    regime: &ImpactRegime,
    stats: &WindowStats,
    opts: &AnalysisOptions,
) -> Result<Classification, AnalysisError> {
    let base = |regime: Regime, detail: String, evidence: Evidence| Classification {
        regime,
        detail,
        period: None,
        min_y: stats.min_y,
        stick_fraction: stats.stick_fraction,
        multipliers: vec![],
        segments: vec![],
        evidence: Some(evidence.checked()),
    };
    let rate = |r: &ImpactRates| {
        format!(
            "{:.2} impacts/s up to t = {:.1} s",
            r.impacts_per_second, stats.end
        )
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
        ImpactRegime::ContactHeld => {
            let held = crate::analysis::equilibria::contact_held_max_real(p);
            base(
                Regime::Other,
                "contact held (striker resting on the body)".into(),
                Evidence {
                    max_real_eigenvalue: held,
                    ..Evidence::of(LongRun::Equilibrium)
                },
            )
        }
        ImpactRegime::Periodic { orbit, approach } if orbit.stable => {
            let settling = if approach.settle_time > 0.0 {
                format!(
                    "; still approaching: |rho| = {:.4}, within {:.0e} in about {:.0} s more",
                    approach.max_multiplier,
                    super::super::impact::orbit_search::SETTLED,
                    approach.settle_time
                )
            } else {
                String::new()
            };
            Classification {
                period: Some(orbit.period),
                multipliers: orbit.multipliers.clone(),
                ..base(
                    impact_class(orbit.impacts),
                    format!("{}{settling}", regime.label()),
                    Evidence {
                        impacts_per_period: Some(orbit.impacts),
                        max_multiplier: Some(approach.max_multiplier),
                        residual: Some(orbit.residual),
                        approach: Some(*approach),
                        ..Evidence::of(LongRun::Periodic)
                    },
                )
            }
        }
        ImpactRegime::Periodic { orbit, .. } => base(
            Regime::Other,
            format!(
                "transient impacting: the orbit found ({} impacts per period) is unstable",
                orbit.impacts
            ),
            Evidence {
                impacts_per_period: Some(orbit.impacts),
                max_multiplier: orbit.multipliers.first().map(|m| m.norm()),
                residual: Some(orbit.residual),
                note: Some("the orbit the impacts passed near is unstable".into()),
                ..Evidence::of(LongRun::Transient)
            },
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
                Evidence::of(LongRun::ChatterContact),
            )
        },
        ImpactRegime::Chaotic { rates, verdict, .. } => {
            let w = verdict.windows;
            base(
                Regime::Other,
                format!(
                    "chaotic impacting: lambda1 = {:+.3} /s (spread {:.1e}) over {:.0} s, {:+.3} over {:.0} s; no orbit of up to {MAX_ORBIT_IMPACTS} impacts per period; {}",
                    w.long.exponents[0].unwrap_or(f64::NAN),
                    w.long.spread[0],
                    w.long.time,
                    w.short.exponents[0].unwrap_or(f64::NAN),
                    w.short.time,
                    rate(rates)
                ),
                verdict.evidence(),
            )
        }
        ImpactRegime::QuasiPeriodic { rates, verdict, .. } => {
            let w = verdict.windows.long;
            base(
                Regime::Other,
                format!(
                    "quasi-periodic impacting: lambda1 = {:+.1e}, lambda2 = {:+.1e} /s over {:.0} s, both 0 and their spread shrinking; section on a closed curve (gap ratio {:.2}); {}",
                    w.exponents[0].unwrap_or(f64::NAN),
                    w.exponents[1].unwrap_or(f64::NAN),
                    w.time,
                    verdict.section.map_or(f64::NAN, |f| f.ratio),
                    rate(rates)
                ),
                verdict.evidence(),
            )
        }
        ImpactRegime::Transient {
            rates,
            verdict,
            until,
            searched,
        } => {
            let seen = verdict
                .as_ref()
                .and_then(|v| v.unconfirmed.clone())
                .unwrap_or_else(|| "the motion changed its kind in the last window".into());
            let evidence = match verdict {
                Some(v) => v.evidence(),
                None => Evidence::of(LongRun::Transient),
            };
            base(
                Regime::Other,
                format!(
                    "transient impacting: no orbit closed within {searched} impacts by t = {until:.0} s; {seen}; {}",
                    rate(rates)
                ),
                Evidence {
                    note: Some(seen),
                    ..evidence
                },
            )
        }
        ImpactRegime::Irregular { .. } => base(
            Regime::Other,
            format!(
                "irregular impacting: chattering with contacts that do not repeat ({} contacts in the {:.2} s up to t = {:.1} s; no exponents through summed chattering)",
                stats.contacts, stats.window, stats.end
            ),
            Evidence::of(LongRun::Irregular),
        ),
    })
}
