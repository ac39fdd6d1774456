//! The bifurcation curves of Fig. 3 in (v, mu): Hopf (H), grazing-sliding
//! (GS), switching-sliding (SS) and, with impacts, grazing-impact (GI),
//! each traced by continuation of its augmented shooting system; with
//! impacts the impacting orbits' curves come from `impact_curves`.

pub(super) mod fig3;
pub(super) mod grazing_impact;

pub use fig3::{fig3_curves, gi_curve, gs_curve, gs_mu, ss_curve};
