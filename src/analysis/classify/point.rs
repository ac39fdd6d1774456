//! The regime of one parameter point: the entry the maps, the command line
//! and the app's readout use. With the impact effect on
//! (`AnalysisOptions::impact`) the impacting classification decides, else
//! the areas I-IV from the stuck start (or from a neighbour's cycle).

use crate::model::{Params, State};

use super::areas::classify_from_rest;
use super::impacting::classify_impacting;
use super::impacting_warm::classify_impacting_seeded;
use super::warm::{classify_from_seed, Seed};
use crate::analysis::orbits::shooting::PeriodicOrbit;
use crate::analysis::{AnalysisError, AnalysisOptions, Classification};

/// Classifies the long-time behaviour at `p` (see the module docs).
pub fn classify(p: &Params, opts: &AnalysisOptions) -> Result<Classification, AnalysisError> {
    classify_cold(p, opts).map(|(c, _)| c)
}

/// [`classify`], with the stable cycle it found (the seed of a warm start).
/// With `opts.impact` the impacting classification decides (no seed).
pub(crate) fn classify_cold(
    p: &Params,
    opts: &AnalysisOptions,
) -> Result<(Classification, Option<PeriodicOrbit>), AnalysisError> {
    if let Some(law) = &opts.impact {
        return classify_impacting(p, law, opts).map(|c| (c, None));
    }
    classify_from_rest(p, opts, false)
}

/// A classification, the stable cycle found (without impacts) and the
/// state an impacting run ended in: the seeds of a cell's neighbours.
pub(crate) type Seeded = (Classification, Option<PeriodicOrbit>, Option<State>);

/// [`classify_cold`] warm-started from a neighbour's `seed`: without
/// impacts from its cycle ([`classify_from_seed`]); with impacts from rest
/// and from the neighbour's attractor state, a cell where the two reach
/// different attractors being `coexisting` ([`classify_impacting_seeded`]).
pub(crate) fn classify_warm(
    p: &Params,
    opts: &AnalysisOptions,
    seed: Seed,
) -> Result<Seeded, AnalysisError> {
    if let Some(law) = &opts.impact {
        let xs = match seed {
            Seed::Attractors(xs) => xs,
            _ => &[],
        };
        return classify_impacting_seeded(p, law, opts, xs).map(|(c, end)| (c, None, Some(end)));
    }
    classify_from_seed(p, opts, seed).map(|(c, o)| (c, o, None))
}
