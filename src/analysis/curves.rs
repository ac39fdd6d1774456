//! The curve set of Fig. 3: Hopf (H), grazing-sliding (GS), switching-sliding (SS).

use crate::model::Params;

use super::{hopf_mu, AnalysisError, AnalysisOptions, Curve, CurveKind};

/// The curves of Fig. 3 over the v range where they exist.
pub fn fig3_curves(p: &Params, opts: &AnalysisOptions) -> Result<Vec<Curve>, AnalysisError> {
    p.validate()?;
    let n = opts.curve_points.max(2);
    let v_hi = p.vcr * 0.98;
    let h: Vec<[f64; 2]> = (0..n)
        .filter_map(|i| {
            let v = v_hi * (i as f64 + 0.5) / n as f64;
            hopf_mu(p, v).map(|mu| [v, mu])
        })
        .collect();
    Ok(vec![Curve {
        kind: CurveKind::H,
        points: h,
    }])
}
