//! The periodic orbit a window of impacts converges to, looked for before
//! any motion is called quasi-periodic, chaotic or transient.
//!
//! # How it works
//! The pre-impact states of the window are searched for recurrences: every
//! k up to [`MAX_ORBIT_IMPACTS`] (and half the window's impacts) whose last
//! [`RUN`] states each lie near the one k impacts before, nearest first (a
//! run of near returns: chaos offers single near returns at many k, each
//! a costly shot at an unstable orbit). For each such k
//! (at most [`MAX_SHOTS`]) the orbit is shot from the last state. A stable
//! orbit is the attractor only when the trajectory approaches it: the
//! distance of the window's states to the orbit's impact states falls, at
//! a rate within a factor [`RATE_SLACK`] of ln|rho|/T (the multipliers'
//! prediction), or is already below [`SETTLED`]. Such an orbit is periodic
//! however slowly it is approached; the [`Approach`] says how slowly
//! (|rho|, the measured rate and the time left to settle).

use crate::model::{Params, State};
use crate::sim::effects::{ImpactEvent, ImpactLaw, Impacting};
use crate::sim::{Event, Observer, SimConfig, SimError, Simulator, Tolerance};

use super::orbit::{find_impact_orbit, ImpactOrbit};
use crate::analysis::evidence::Approach;
use crate::analysis::{AnalysisError, AnalysisOptions};

/// Most impacts per period an orbit is searched with: the paper's machine
/// has 122-impact orbits (29 s) in the (v, mu) box of Fig. 3 with a gap.
pub const MAX_ORBIT_IMPACTS: usize = 512;

/// Relative distance within which a state k impacts back is a candidate.
const NEAR: f64 = 5e-2;

/// Consecutive near returns a candidate k needs.
const RUN: usize = 8;

/// Newton iterations a search's shot may take: a trajectory converging
/// onto the orbit starts close, where Newton needs few.
const SEARCH_NEWTON: usize = 12;

/// Candidates shot at most per search: each costs Newton iterations over
/// k impacts, and chaos offers many near returns.
const MAX_SHOTS: usize = 4;

/// Relative distance to the orbit below which the trajectory is on it.
pub const SETTLED: f64 = 1e-6;

/// A measured approach at least 1/RATE_SLACK of the predicted rate counts.
const RATE_SLACK: f64 = 4.0;

/// Relative max-norm distance of two states.
fn rel(a: &State, b: &State) -> f64 {
    let scale = 1e-3 + b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    (0..4).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max) / scale
}

/// The candidate k, nearest return first.
fn candidates(pre: &[(f64, State)]) -> Vec<usize> {
    let n = pre.len();
    if n < 2 {
        return vec![];
    }
    let m = RUN.min(n / 2);
    let near = |k: usize| {
        (n - m..n)
            .map(|i| rel(&pre[i - k].1, &pre[i].1))
            .fold(0.0, f64::max)
    };
    let mut ks: Vec<(f64, usize)> = (1..=MAX_ORBIT_IMPACTS.min(n.saturating_sub(m)))
        .map(|k| (near(k), k))
        .filter(|(d, _)| *d < NEAR)
        .collect();
    ks.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<usize> = Vec::new();
    for (_, k) in ks {
        // A multiple of a tried k shoots the same orbit again.
        if out.iter().all(|&j| k % j != 0) {
            out.push(k);
        }
        if out.len() == MAX_SHOTS {
            break;
        }
    }
    out
}

/// Records the pre-impact states of one run.
struct PreImpacts(Vec<State>);

impl Observer for PreImpacts {
    fn event(&mut self, e: &Event) {
        if let Some(ImpactEvent::Impact { before: [u1, u2] }) = e.kind.impact_event() {
            self.0.push([e.x[0], u1, e.x[2], u2]);
        }
    }
}

/// The orbit's pre-impact states over one period.
fn orbit_states(p: &Params, law: &ImpactLaw, o: &ImpactOrbit) -> Result<Vec<State>, AnalysisError> {
    let cfg = SimConfig {
        tol: Tolerance::new(1e-10),
        max_steps: Some(crate::analysis::options::CLASSIFY_STEPS / 4),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Impacting::new(*p, *law), o.x0, cfg)?;
    let mut seen = PreImpacts(vec![o.x0]);
    // Just short of the period: the next period's first impact is x0 again.
    sim.advance_to(o.period * (1.0 - 1e-9), &mut seen)?;
    Ok(seen.0)
}

/// Least-squares slope of ln d over t.
fn slope(pts: &[(f64, f64)]) -> f64 {
    let n = pts.len() as f64;
    let (mt, md) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), (t, d)| (a + t / n, b + d / n));
    let (num, den) = pts.iter().fold((0.0, 0.0), |(a, b), (t, d)| {
        (a + (t - mt) * (d - md), b + (t - mt).powi(2))
    });
    if den > 0.0 {
        num / den
    } else {
        0.0
    }
}

/// How the window's states approach `o` (None: they do not).
fn approach(
    p: &Params,
    law: &ImpactLaw,
    o: &ImpactOrbit,
    pre: &[(f64, State)],
) -> Result<Option<Approach>, AnalysisError> {
    let on = orbit_states(p, law, o)?;
    let dist = |x: &State| on.iter().map(|y| rel(x, y)).fold(f64::INFINITY, f64::min);
    let logs: Vec<(f64, f64)> = pre
        .iter()
        .map(|(t, x)| (*t, dist(x).max(1e-14).ln()))
        .collect();
    let rho = o.multipliers.first().map_or(0.0, |m| m.norm());
    let predicted = rho.max(1e-300).ln() / o.period;
    let last = logs.last().map_or(f64::INFINITY, |l| l.1.exp());
    let measured = slope(&logs);
    let settled = last <= SETTLED;
    let approaching = measured < 0.0 && measured <= predicted / RATE_SLACK;
    if !(settled || approaching) {
        return Ok(None);
    }
    let settle_time = if settled {
        0.0
    } else {
        (SETTLED / last).ln() / predicted
    };
    Ok(Some(Approach {
        max_multiplier: rho,
        predicted_rate: predicted,
        measured_rate: measured,
        distance: last,
        settle_time,
    }))
}

/// The stable orbit the window's pre-impact states converge to, if any
/// (see the module docs).
pub(crate) fn converging_orbit(
    p: &Params,
    law: &ImpactLaw,
    pre: &[(f64, State)],
    opts: &AnalysisOptions,
) -> Result<Option<(Box<ImpactOrbit>, Approach)>, AnalysisError> {
    let Some(&(_, last)) = pre.last() else {
        return Ok(None);
    };
    let shoot = AnalysisOptions {
        newton_max: opts.newton_max.min(SEARCH_NEWTON),
        ..opts.clone()
    };
    for k in candidates(pre) {
        opts.cancel.check()?;
        match find_impact_orbit(p, law, last, k, &shoot) {
            Ok(orbit) if orbit.stable => {
                let orbit = super::attractor::least_period(p, law, orbit, opts);
                if let Some(a) = approach(p, law, &orbit, pre)? {
                    return Ok(Some((Box::new(orbit), a)));
                }
            }
            // Cancelled, or a return too costly to shoot on: the next k
            // would cost as much.
            Err(
                e @ (AnalysisError::Cancelled | AnalysisError::Sim(SimError::StepBudget { .. })),
            ) => return Err(e),
            _ => {}
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pt(t: f64, a: f64) -> (f64, State) {
        (t, [0.01 + a, 0.5, 0.0, 0.3])
    }

    /// Near returns are found nearest first, multiples dropped.
    #[test]
    fn candidates_are_nearest_first_without_multiples() {
        // Period 3 with a small drift: k = 3, 6, 9 near; 1, 2 far.
        let pre: Vec<(f64, State)> = (0..40)
            .map(|n| pt(n as f64, 0.002 * (n % 3) as f64 + 1e-7 * n as f64))
            .collect();
        let c = candidates(&pre);
        assert_eq!(c.first(), Some(&3), "{c:?}");
        assert!(c.iter().all(|k| *k == 3 || k % 3 != 0), "{c:?}");
    }

    #[test]
    fn the_slope_of_a_decay_is_its_rate() {
        let pts: Vec<(f64, f64)> = (0..50)
            .map(|i| (i as f64, -0.03 * i as f64 + 2.0))
            .collect();
        assert!((slope(&pts) + 0.03).abs() < 1e-12);
    }
}
