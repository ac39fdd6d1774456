//! The largest Lyapunov exponent of every cell of a regime map (`map
//! --lyapunov`): one spectrum per cell from the cell's own start (the body
//! stuck to the belt at rest), in parallel, so a tile's cells are bit for
//! bit those of the whole map.

use rayon::prelude::*;

use crate::model::Params;

use crate::analysis::{
    lyapunov_spectrum, AnalysisError, AnalysisOptions, LyapunovSettings, MapCell,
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
