use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Arc;

use super::AnalysisError;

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
    /// Stop request from the caller (the app's worker); the default never stops.
    pub cancel: Cancel,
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
            cancel: Cancel::default(),
        }
    }
}

/// A cooperative stop request shared with a running analysis.
///
/// The app asks for a classification on a background thread; when a newer
/// request or closing the app makes the answer useless, it calls
/// [`Cancel::cancel`], and the analysis, which calls [`Cancel::check`]
/// between slices of simulated time (1 s) and Newton iterations, stops with
/// [`AnalysisError::Cancelled`]. The default token is inert (never
/// cancelled, counts nothing). It is not a setting: any two compare equal.
#[derive(Clone, Default)]
pub struct Cancel(Option<Arc<CancelState>>);

#[derive(Default)]
struct CancelState {
    flag: AtomicBool,
    /// Checks made so far (one per slice of work started or refused).
    checks: AtomicU64,
    /// `checks` when the flag was set.
    at_cancel: AtomicU64,
}

impl Cancel {
    /// A live token (clones share it).
    pub fn new() -> Self {
        Self(Some(Arc::default()))
    }

    /// Asks the analysis holding a clone of this token to stop.
    pub fn cancel(&self) {
        if let Some(s) = &self.0 {
            s.flag.store(true, Ordering::SeqCst);
            s.at_cancel
                .store(s.checks.load(Ordering::SeqCst), Ordering::SeqCst);
        }
    }

    /// Whether [`Cancel::cancel`] was called (not counted as a check).
    pub fn is_cancelled(&self) -> bool {
        self.0
            .as_ref()
            .is_some_and(|s| s.flag.load(Ordering::SeqCst))
    }

    /// Called before each slice of work: `Err(Cancelled)` once cancelled.
    pub fn check(&self) -> Result<(), AnalysisError> {
        let Some(s) = &self.0 else {
            return Ok(());
        };
        s.checks.fetch_add(1, Ordering::SeqCst);
        if s.flag.load(Ordering::SeqCst) {
            return Err(AnalysisError::Cancelled);
        }
        Ok(())
    }

    /// Checks made so far, and how many of them came after the cancel
    /// (a well-behaved analysis makes at most one: the one that stops it).
    pub fn checks(&self) -> (u64, u64) {
        self.0.as_ref().map_or((0, 0), |s| {
            let n = s.checks.load(Ordering::SeqCst);
            let after = if s.flag.load(Ordering::SeqCst) {
                n - s.at_cancel.load(Ordering::SeqCst).min(n)
            } else {
                0
            };
            (n, after)
        })
    }
}

impl PartialEq for Cancel {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl fmt::Debug for Cancel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Cancel(cancelled: {})", self.is_cancelled())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cancelled_token_refuses_the_next_check() {
        let c = Cancel::new();
        let shared = c.clone();
        assert!(shared.check().is_ok());
        assert!(shared.check().is_ok());
        c.cancel();
        assert!(c.is_cancelled() && shared.is_cancelled());
        assert_eq!(shared.check(), Err(AnalysisError::Cancelled));
        assert_eq!(c.checks(), (3, 1));
        let inert = Cancel::default();
        inert.cancel();
        assert!(inert.check().is_ok() && !inert.is_cancelled());
    }
}
