//! The impacting orbits' bifurcation curves in (v, mu) or any plane of
//! two machine parameters: fold, period
//! doubling (PD), Neimark-Sacker (NS) and the grazing where a new impact
//! is born (GI+), continued from the special points of the one-parameter
//! branches; and the curve set with them.

pub(super) mod curves;
pub(super) mod graze_return;
pub(super) mod problems;

pub use curves::{
    curve_set, impact_curve_details, impact_curves, plane_impact_curves, CurvePlane, CurveWindow,
    ImpactCurve, PlaneStart,
};
