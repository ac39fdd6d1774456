//! The bifurcation curves of Fig. 3 in (v, mu): Hopf (H), grazing-sliding
//! (GS), switching-sliding (SS) and, with impacts, grazing-impact (GI),
//! each traced by continuation of its augmented shooting system; with
//! impacts also the impacting orbits' fold, period-doubling (PD),
//! Neimark-Sacker (NS) and new-impact grazing (GI+) curves.

pub(super) mod fig3;
pub(super) mod grazing_impact;
pub(super) mod impact_curves;
pub(super) mod impact_problems;
pub(super) mod impact_return;

pub use fig3::{fig3_curves, gi_curve, gs_curve, gs_mu, ss_curve, CURVE_TOL};
pub use impact_curves::{impact_curve_details, impact_curves, CurveWindow, ImpactCurve};
