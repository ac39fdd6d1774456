//! One start run to its attractor, decided by recurrence on a section.
//!
//! # How it decides
//!
//! After the transient the machine runs in chunks of [`CHUNK`] seconds,
//! recording the chosen section (each impact, or each upward crossing of
//! x1' = 0) and, as a fallback for motion that stops impacting, the
//! x1' = 0 section too. After each chunk the section points are searched
//! for a recurrence: the smallest k <= [`MAX_PERIOD`] with which each of the
//! last 2k points (at least 8) repeats the one k before it, to
//! [`RECUR_TOL`] of the state's size, and whose points stay apart at each
//! divisor of k (a slow spiral onto a smaller cycle is not yet one). Such
//! a start has settled on a cycle
//! of k section points; its period is the time between two repeats. A
//! start whose velocities stay below 1e-6 m/s through a chunk has come to
//! rest (the slipping equilibrium, or the striker resting on the body).
//! A start that neither repeats nor rests within the time or point budget
//! keeps its last section points as a cloud: chaos, a torus, or a transient
//! longer than the budget (the exponents of its group tell which).

use crate::model::{Machine, State};
use crate::sim::effects::Effects;
use crate::sim::{Event, Observer, Sample, SceneSimulator, Section, SimConfig, Tolerance};

use super::diagram::{section_point, SectionKind, SectionPoint};
use crate::analysis::{AnalysisError, AnalysisOptions};

/// Most section points per period a cycle is recognised with.
pub const MAX_PERIOD: usize = 64;

/// Relative size within which a section point repeats.
pub const RECUR_TOL: f64 = 1e-4;

/// Seconds between two recurrence checks.
pub const CHUNK: f64 = 10.0;

/// Section points kept of a start that does not settle.
const CLOUD: usize = 256;

/// Velocity (m/s) below which a start has come to rest.
const REST_SPEED: f64 = 1e-6;

/// How long one start may run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettleBudget {
    /// Seconds before the first recurrence check.
    pub transient: f64,
    /// Seconds a start may run in all.
    pub time: f64,
    /// Section points a start may record after the transient.
    pub points: usize,
}

/// Where one start ended up.
#[derive(Debug, Clone, PartialEq)]
pub enum Settled {
    /// The section points repeat with `points.len()` points per period.
    Cycle {
        section: SectionKind,
        /// The last period's section points, in time order.
        points: Vec<State>,
        /// Seconds per period.
        period: f64,
        /// Impacts per period.
        impacts: usize,
        /// Closing velocities w- of those impacts, in time order (m/s).
        w: Vec<f64>,
    },
    /// Velocities below 1e-6 m/s through a chunk: at rest at `x`.
    Rest { x: State },
    /// No recurrence within the budget: the last section points.
    Cloud {
        section: SectionKind,
        points: Vec<State>,
    },
}

/// One start and where it ended up.
#[derive(Debug, Clone, PartialEq)]
pub struct StartOutcome {
    /// The start's index in the sample.
    pub index: usize,
    pub x0: State,
    pub settled: Settled,
    /// When it was decided (s).
    pub t: f64,
    /// The state then (on the attractor, for its exponents).
    pub end: State,
}

/// Records the section points, the impacts and the largest speed.
struct Watch {
    primary: SectionKind,
    main: Vec<SectionPoint>,
    turns: Vec<SectionPoint>,
    /// (t, w-) of each impact.
    impacts: Vec<(f64, f64)>,
    top_speed: f64,
}

impl Watch {
    /// Drops old points so memory stays bounded on long runs.
    fn trim(&mut self) {
        let keep = 4 * MAX_PERIOD + CLOUD;
        for v in [&mut self.main, &mut self.turns] {
            if v.len() > 2 * keep {
                v.drain(..v.len() - keep);
            }
        }
        if self.impacts.len() > 8 * keep {
            self.impacts.drain(..self.impacts.len() - 4 * keep);
        }
    }
}

impl Observer for Watch {
    fn sample(&mut self, s: &Sample) {
        self.top_speed = self.top_speed.max(s.x[1].abs()).max(s.x[3].abs());
    }
    fn event(&mut self, e: &Event) {
        if let Some([u1, u2]) = e.kind.impact() {
            self.impacts.push((e.t, u2 - u1));
        }
        self.main.extend(section_point(self.primary, e));
        if self.primary != SectionKind::Poincare {
            self.turns.extend(section_point(SectionKind::Poincare, e));
        }
    }
}

/// How much farther apart than their repeat error a cycle's points must
/// stay at every proper divisor of its period (see [`recurrence`]).
const DISTINCT: f64 = 10.0;

/// The smallest k <= [`MAX_PERIOD`] with which each of the last
/// max(2k, 8) points repeats the one k before it, when the cycle is
/// decided: at every proper divisor d of k the points must stay
/// [`DISTINCT`] times farther apart than they repeat at k. Without that
/// test a slow spiral onto a cycle of one point (complex multipliers a
/// quarter turn apart, |rho| near 1) passes for a cycle of four: four
/// steps bring it back nearly in place before one step does. Such a
/// start is undecided (`None`) until it has converged.
pub fn recurrence(points: &[SectionPoint]) -> Option<usize> {
    let n = points.len();
    let lag = |k: usize, m: usize| {
        (n - m..n).map(move |i| {
            let (a, b) = (&points[i - k].x, &points[i].x);
            distance(a, b) / scale(b)
        })
    };
    let k = (1..=MAX_PERIOD).find(|&k| {
        let m = (2 * k).max(8);
        n >= m + k && lag(k, m).all(|e| e < RECUR_TOL)
    })?;
    let m = (2 * k).max(8);
    let repeat = lag(k, m).fold(0.0, f64::max);
    let distinct = (1..k)
        .filter(|d| k % d == 0)
        .all(|d| lag(d, m).all(|e| e > DISTINCT * repeat));
    distinct.then_some(k)
}

/// Max-norm distance of two states.
pub(super) fn distance(a: &State, b: &State) -> f64 {
    (0..4).map(|j| (a[j] - b[j]).abs()).fold(0.0, f64::max)
}

/// The size a state's tolerances are relative to.
pub(super) fn scale(x: &State) -> f64 {
    1e-3 + x.iter().fold(0.0_f64, |a, b| a.max(b.abs()))
}

/// Runs `x0` to its attractor within `budget` (see the module docs).
pub fn settle_start(
    m: &Machine,
    index: usize,
    x0: State,
    section: SectionKind,
    budget: &SettleBudget,
    opts: &AnalysisOptions,
) -> Result<StartOutcome, AnalysisError> {
    let effects = Effects {
        impact: m.impact,
        ..Effects::default()
    };
    let cfg = SimConfig {
        tol: Tolerance::new(opts.sim_rtol.min(1e-9)),
        section: Some(Section::body_velocity_rising()),
        output_dt: Some(m.params.fast_period() / 8.0),
        ..SimConfig::default()
    };
    let mut sim = SceneSimulator::new(m.params, effects, x0, cfg)?;
    while sim.t() < budget.transient {
        opts.cancel.check()?;
        sim.advance_to((sim.t() + CHUNK).min(budget.transient), &mut ())?;
    }
    let mut w = Watch {
        primary: section,
        main: Vec::new(),
        turns: Vec::new(),
        impacts: Vec::new(),
        top_speed: 0.0,
    };
    let mut recorded = 0;
    loop {
        opts.cancel.check()?;
        let chunk_start = sim.t();
        let before = w.main.len() + w.turns.len();
        w.top_speed = 0.0;
        sim.advance_to(chunk_start + CHUNK, &mut w)?;
        recorded += w.main.len() + w.turns.len() - before;
        let outcome = |settled| StartOutcome {
            index,
            x0,
            settled,
            t: sim.t(),
            end: sim.state(),
        };
        if w.top_speed < REST_SPEED {
            return Ok(outcome(Settled::Rest { x: sim.state() }));
        }
        // The chosen section, or the turning points where it went quiet.
        let (kind, pts) = match w.main.last() {
            Some(p) if p.t >= chunk_start => (section, &w.main),
            _ => (SectionKind::Poincare, &w.turns),
        };
        if let Some(k) = recurrence(pts) {
            // A spiral decaying into the stable equilibrium repeats to the
            // tolerance once small enough: it is the equilibrium.
            if let Some(x) = decaying_into(m, &pts[pts.len() - (2 * k).max(8) - k..], k) {
                return Ok(outcome(Settled::Rest { x }));
            }
            return Ok(outcome(cycle(kind, pts, k, &w.impacts)));
        }
        let out_of_budget = sim.t() >= budget.time || recorded >= budget.points;
        if out_of_budget {
            let from = pts.len().saturating_sub(CLOUD);
            let points = pts[from..].iter().map(|p| p.x).collect();
            return Ok(outcome(Settled::Cloud {
                section: kind,
                points,
            }));
        }
        w.trim();
    }
}

/// The stable slipping equilibrium, where `pts` (k section points a
/// period) spiral into it: at every point the distance to the equilibrium
/// fell over the last period, by at least half of how far the point moved
/// (the spiral's return error is its fall). A decaying spiral passes the
/// recurrence test once small enough (its slowest eigenvalue's period);
/// a cycle's points move by rounding, in no steady direction.
fn decaying_into(m: &Machine, pts: &[SectionPoint], k: usize) -> Option<State> {
    let eq = crate::analysis::equilibrium(&m.params)
        .ok()
        .filter(|e| e.stable)?;
    let d = |x: &State| distance(x, &eq.x);
    let falling = (k..pts.len()).all(|i| {
        let (a, b) = (&pts[i - k].x, &pts[i].x);
        let fall = d(a) - d(b);
        fall > 0.0 && fall >= 0.5 * distance(a, b)
    });
    (pts.len() > k && falling).then_some(eq.x)
}

/// The cycle of the last k points, with the impacts of its last period.
fn cycle(kind: SectionKind, pts: &[SectionPoint], k: usize, impacts: &[(f64, f64)]) -> Settled {
    let n = pts.len();
    let (t0, t1) = (pts[n - 1 - k].t, pts[n - 1].t);
    // An impact section point is the impact itself: count (t0, t1].
    let w: Vec<f64> = impacts
        .iter()
        .filter(|(t, _)| *t > t0 && *t <= t1)
        .map(|&(_, w)| w)
        .collect();
    Settled::Cycle {
        section: kind,
        points: pts[n - k..].iter().map(|p| p.x).collect(),
        period: t1 - t0,
        impacts: w.len(),
        w,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points c + delta rho^n in the (x1, x1') plane, n from `from`.
    fn spiral(rho: (f64, f64), delta: f64, from: usize, count: usize) -> Vec<SectionPoint> {
        let (r, phi) = rho;
        (from..from + count)
            .map(|n| {
                let (a, b) = (r.powi(n as i32) * delta, phi * n as f64);
                SectionPoint {
                    t: n as f64,
                    x: [0.01 + a * b.cos(), 0.5 + a * b.sin(), 0.0, 0.0],
                    w_before: None,
                }
            })
            .collect()
    }

    /// The spiral of v 0.9, mu 0.2575 (gap 1.5 mm, r 0.2): multipliers
    /// -0.097 +- 0.940i, |rho| 0.945 at 95.9 degrees. Where four steps
    /// repeat to RECUR_TOL but one step does not, it is undecided, not a
    /// cycle of four; once one step repeats it is the cycle of one.
    #[test]
    fn a_slow_spiral_is_not_taken_for_a_longer_cycle() {
        let rho = (0.945_f64, 95.9_f64.to_radians());
        // Find where lag 4 first passes and lag 1 still fails.
        let lag = |p: &[SectionPoint], k: usize| {
            let n = p.len();
            (n - 8..n)
                .map(|i| distance(&p[i - k].x, &p[i].x) / scale(&p[i].x))
                .fold(0.0, f64::max)
        };
        let from = (0..400)
            .find(|&f| {
                let p = spiral(rho, 0.05, f, 40);
                lag(&p, 4) < RECUR_TOL && lag(&p, 1) >= RECUR_TOL
            })
            .expect("a window where only lag 4 repeats");
        assert_eq!(recurrence(&spiral(rho, 0.05, from, 40)), None);
        let settled = (from..2000)
            .find(|&f| recurrence(&spiral(rho, 0.05, f, 40)).is_some())
            .unwrap();
        assert_eq!(recurrence(&spiral(rho, 0.05, settled, 40)), Some(1));
    }

    /// A true cycle of four distinct points is one.
    #[test]
    fn a_cycle_of_four_points_is_found() {
        let pts: Vec<SectionPoint> = (0..40)
            .map(|n| SectionPoint {
                t: n as f64,
                x: [0.01 * (n % 4) as f64, 0.5, 0.0, 0.0],
                w_before: None,
            })
            .collect();
        assert_eq!(recurrence(&pts), Some(4));
    }
}
