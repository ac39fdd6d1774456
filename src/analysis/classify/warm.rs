//! The warm start of the adaptive maps: a cell classified from its
//! neighbour's stable cycle instead of the long transient from the stuck
//! start (without impacts; with impacts `impacting_warm` runs the
//! neighbour's attractor state beside the run from rest).

use crate::model::{Params, State};

use super::areas::{
    classify_from_rest, cycle_regime, distance, equilibrium_classification, from_orbit,
};
use crate::analysis::equilibria::equilibrium::equilibrium;
use crate::analysis::orbits::shooting::{find_orbit, PeriodicOrbit};
use crate::analysis::{AnalysisError, AnalysisOptions, Classification, Regime};

/// The options of warm-start shooting: rtol `opts.warm_rtol` and a Newton
/// tolerance to match, at most 8 iterations (a seed that far off is no
/// warm start; the transient decides).
fn warm_options(opts: &AnalysisOptions) -> AnalysisOptions {
    AnalysisOptions {
        rtol: opts.warm_rtol.max(opts.rtol),
        newton_tol: opts.newton_tol.max(opts.warm_rtol),
        newton_max: opts.newton_max.min(8),
        ..opts.clone()
    }
}

/// What a warm start starts from.
#[derive(Clone, Copy)]
pub(crate) enum Seed<'a> {
    /// A computed neighbour's stable cycle.
    Cycle(&'a PeriodicOrbit),
    /// The neighbours all settled on their (stable) equilibria.
    AtRest,
    /// With impacts: the states the neighbours' runs from rest ended in,
    /// on their attractors, one per class (see `impacting_warm`).
    Attractors(&'a [State]),
    /// Nothing usable: the transient from the stuck start decides.
    None,
}

/// Classifies `p` starting from a neighbour's stable cycle `seed`: shooting
/// from it (at `opts.warm_rtol`) replaces the transient when the
/// equilibrium is unstable and the cycle found is stable. Otherwise the
/// transient from the stuck start decides, stopped once it has settled on
/// a stable equilibrium; where it settles there but the seed leads to a
/// stable cycle, both attractors are reported ("coexisting"), not hidden.
/// With [`Seed::AtRest`] (the neighbours' transients all settled on the
/// equilibrium) a stable equilibrium is the answer without a transient.
pub(crate) fn classify_from_seed(
    p: &Params,
    opts: &AnalysisOptions,
    seed: Seed,
) -> Result<(Classification, Option<PeriodicOrbit>), AnalysisError> {
    p.validate()?;
    if p.v <= 0.0 {
        return classify_from_rest(p, opts, false);
    }
    let eq = equilibrium(p)?;
    let scale = eq.x[0].abs().max(1e-9);
    let wopts = warm_options(opts);
    let cycle = || {
        let Seed::Cycle(s) = seed else {
            return None;
        };
        find_orbit(p, s.x0, s.period, &wopts)
            .ok()
            .filter(|o| o.stable && distance(p, &eq, &o.x0) > 1e-3 * scale)
    };
    if !eq.stable {
        let found = cycle();
        if opts.cancel.is_cancelled() {
            return Err(AnalysisError::Cancelled);
        }
        if let Some(o) = found {
            let (regime, detail) = cycle_regime(&o);
            return Ok((from_orbit(&o, regime, detail.into()), Some(o)));
        }
        return classify_from_rest(p, opts, false);
    }
    if matches!(seed, Seed::AtRest) {
        return Ok((equilibrium_classification(p), None));
    }
    let (c, orbit) = classify_from_rest(p, opts, true)?;
    if c.regime != Regime::I {
        return Ok((c, orbit));
    }
    let found = cycle();
    if opts.cancel.is_cancelled() {
        return Err(AnalysisError::Cancelled);
    }
    match found {
        Some(o) => {
            let (_, detail) = cycle_regime(&o);
            let c = from_orbit(
                &o,
                Regime::Other,
                format!("coexisting: stable equilibrium and {detail}"),
            );
            Ok((c, Some(o)))
        }
        None => Ok((c, None)),
    }
}
