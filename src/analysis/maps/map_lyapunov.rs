//! The largest Lyapunov exponent of every cell of a regime map (`map
//! --lyapunov`). Where the classification already knows it, it is taken
//! from the cell's evidence: 0 for a stable orbit (the direction along the
//! flow; its multipliers say the rest are negative), the largest real
//! eigenvalue of an equilibrium, the longer window's value where chaos, a
//! torus or a transient was measured. Only the other cells (no orbit, no
//! exponent measured) get a spectrum of their own, from the cell's start
//! (the body stuck to the belt at rest), in parallel, so a tile's cells
//! are bit for bit those of the whole map.

use rayon::prelude::*;

use crate::model::Params;

use crate::analysis::{
    lyapunov_spectrum, AnalysisError, AnalysisOptions, LongRun, LyapunovSettings, MapCell,
};

/// What one cell's exponent is counted with: the map's transient again
/// (the frame turns onto the attractor) and 60 s counted.
pub fn map_lyapunov_settings(opts: &AnalysisOptions) -> LyapunovSettings {
    LyapunovSettings {
        transient: opts.transient.max(20.0),
        time: 60.0_f64.max(opts.transient),
        rtol: opts.sim_rtol.min(1e-8),
        ..LyapunovSettings::default()
    }
}

/// lambda1 of each cell (None where the spectrum has no meaning: a run
/// through summed chattering or a contact, or a failed cell); -inf is
/// kept for a direction a stick phase collapses only when all four are.
pub fn map_lambda1(
    p: &Params,
    cells: &[MapCell],
    opts: &AnalysisOptions,
) -> Result<Vec<Option<f64>>, AnalysisError> {
    let settings = map_lyapunov_settings(opts);
    cells
        .par_iter()
        .map(|c| {
            if let Some(known) = known_lambda1(c) {
                return Ok(known);
            }
            let q = Params {
                v: c.v,
                mu: c.mu,
                ..*p
            };
            match lyapunov_spectrum(&q, &settings, opts) {
                Ok(s) => Ok(Some(s.exponents[0].value())),
                Err(AnalysisError::Cancelled) => Err(AnalysisError::Cancelled),
                Err(_) => Ok(None),
            }
        })
        .collect()
}

/// lambda1 from the cell's evidence, where it has one (see the module
/// docs); `Some(None)`: the exponent has no meaning there (chattering
/// summed to contact, stuck throughout).
fn known_lambda1(c: &MapCell) -> Option<Option<f64>> {
    let e = c.evidence.as_ref()?;
    match e.class {
        LongRun::Periodic if e.consistent => Some(Some(0.0)),
        LongRun::Equilibrium => e.max_real_eigenvalue.map(Some),
        LongRun::ChatterContact | LongRun::Irregular => Some(None),
        _ => e.exponents.and_then(|w| w.long.exponents[0]).map(Some),
    }
}
