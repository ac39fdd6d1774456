use super::JobContext;

/// Tolerances and budgets of the analyses; the defaults suit the paper's
/// parameters (periods of a fraction of a second).
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisOptions {
    /// Relative tolerance of the integrations in shooting and continuation.
    pub rtol: f64,
    /// Relative tolerance of the transient simulations of [`classify`](super::classify)
    /// and the maps (only the attractor's kind is read from them).
    pub sim_rtol: f64,
    /// Transient simulated before looking at the attractor (s).
    pub transient: f64,
    /// Section returns examined after the transient.
    pub returns: usize,
    /// Newton's stopping tolerance on the return-map residual (m, m/s).
    pub newton_tol: f64,
    /// Newton iterations allowed.
    pub newton_max: usize,
    /// Points per curve of Fig. 3.
    pub curve_points: usize,
    /// Relative tolerance of warm-start shooting in maps (only the cycle's
    /// stability and segments decide a cell; the figures keep ~1e-8).
    pub warm_rtol: f64,
    /// The impact effect the analyses include (None: the paper's model
    /// without impacts). With it, [`classify`](super::classify) and the
    /// maps give the impacting regimes and the curve set adds GI.
    pub impact: Option<crate::sim::effects::ImpactLaw>,
    /// The job the analysis runs in: the caller's stop request and the
    /// progress a long computation reports (see [`JobContext`]); the
    /// default never stops and counts nothing.
    pub cancel: JobContext,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        Self {
            rtol: 1e-10,
            sim_rtol: 1e-6,
            transient: 20.0,
            returns: 12,
            newton_tol: 1e-11,
            newton_max: 30,
            curve_points: 40,
            warm_rtol: 1e-8,
            impact: None,
            cancel: JobContext::default(),
        }
    }
}

/// The steps one classification's run may take: the paper's point takes
/// about 10^4, a set at the rate limit 10^5 /s about 3 x 10^5 per simulated
/// second; past this (a few seconds of work) the run stops with
/// `SimError::StepBudget` (a map cell reports it) instead of crawling.
pub const CLASSIFY_STEPS: u64 = 2_000_000;
