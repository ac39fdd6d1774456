//! Impacting orbits: shooting on the impact section, Floquet multipliers
//! through the impact saltation matrix.
//!
//! The section is the impact itself: the state just before an impact, on
//! g = delta - (x2 - x1) = 0 with w = x2' - x1' > 0, in the coordinates
//! u = (x1, x1', x2') (x2 = x1 + delta). The return map P takes it to the
//! state just before the k-th following impact; with Phi the monodromy
//! from [`Variational`] over [`Impacting`] (the impact saltation at the first impact,
//! friction saltations on the way) and f the field there,
//!
//! ```text
//! DP = (I - f n^T / (n^T f)) Phi,   n = grad g = (1, 0, -1, 0),
//! ```
//!
//! restricted to the section. Its eigenvalues are the nontrivial Floquet
//! multipliers. Orbits with a contact phase (chattering summed to its
//! accumulation point) have no regular saltation matrix: the shooting says
//! so instead of returning multipliers.

use nalgebra::{Matrix3, Matrix4, Vector4};
use num_complex::Complex64;
use serde::Serialize;

use crate::model::{Params, State};
use crate::sim::effects::variational::phi_of;
use crate::sim::effects::{ImpactEvent, ImpactLaw, Impacting, Variational};
use crate::sim::{Event, EventKind, Flow, Mode, Observer, SimConfig, Simulator, Stop, Tolerance};

use super::orbit_search::MAX_ORBIT_IMPACTS;
use crate::analysis::orbits::shooting::sort_by_modulus;
use crate::analysis::{AnalysisError, AnalysisOptions};

/// A periodic orbit with impacts, located by shooting on the impact section.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ImpactOrbit {
    /// The state just before the orbit's first impact (g = 0, w > 0).
    pub x0: State,
    pub period: f64,
    /// Impacts per period.
    pub impacts: usize,
    /// Phi(T) from just before the first impact to just before the next
    /// period's, saltation-corrected.
    #[serde(serialize_with = "crate::model::serialize_rows")]
    pub monodromy: Matrix4<f64>,
    /// The return map's Jacobian on (x1, x1', x2').
    pub map_jacobian: [[f64; 3]; 3],
    /// Its eigenvalues (JSON: [re, im]), largest modulus first.
    pub multipliers: Vec<Complex64>,
    pub stable: bool,
    /// Closing velocities w- of the impacts over one period (m/s).
    pub impact_velocities: Vec<f64>,
    /// Energy of the blows per second, sum of 1/2 mu w-^2 over T (W).
    pub delivered_power: f64,
    /// Whether the body sticks to the belt during the period.
    pub sticks: bool,
    pub iterations: usize,
    /// The shooting's last residual |P(u) - u|, relative to the state's size.
    pub residual: f64,
}

/// Watches one return: impact times and velocities, sticks, contacts, and
/// (when sampled) the least y = x1' + v and the least gap of a near miss.
#[derive(Clone)]
pub(crate) struct Impacts {
    pub times: Vec<f64>,
    pub velocities: Vec<f64>,
    pub sticks: usize,
    pub contact: bool,
    /// The belt speed and the gap, to read y and g off the samples.
    pub v: f64,
    pub gap: f64,
    /// Least y over the samples (0 at a stick).
    pub min_y: f64,
    /// Least interior local minimum of g = delta - (x2 - x1) between two
    /// impacts: a near miss, which grazes when it reaches 0.
    pub near_miss: f64,
    /// The last two samples' g since the last impact.
    recent: [Option<f64>; 2],
    /// Stop the run at the impact of this index (0: the first seen), or at
    /// a contact; None: run on.
    stop_at: Option<usize>,
}

impl Impacts {
    pub fn new(v: f64, gap: f64) -> Self {
        Self {
            times: Vec::new(),
            velocities: Vec::new(),
            sticks: 0,
            contact: false,
            v,
            gap,
            min_y: f64::INFINITY,
            near_miss: f64::INFINITY,
            recent: [None; 2],
            stop_at: None,
        }
    }

    /// The observer that stops its run at impact `k` (see
    /// [`Impacts::stop_at`]).
    pub(crate) fn stopping_at(self, k: Option<usize>) -> Self {
        Self { stop_at: k, ..self }
    }

    /// Forgets the impacts from index `k` on (the one a run stopped at:
    /// the return ends just before it).
    pub(crate) fn keep_impacts(&mut self, k: usize) {
        self.times.truncate(k);
        self.velocities.truncate(k);
    }
}

impl Observer for Impacts {
    fn sample(&mut self, s: &crate::sim::Sample) {
        self.min_y = self.min_y.min(s.x[1] + self.v);
        let g = self.gap - (s.x[2] - s.x[0]);
        if let [Some(a), Some(b)] = self.recent {
            if b < a && b < g {
                // The parabola through the three samples: its least value.
                let curvature = a - 2.0 * b + g;
                let least = b - (a - g).powi(2) / (8.0 * curvature);
                self.near_miss = self.near_miss.min(least.min(b));
            }
        }
        self.recent = [self.recent[1], Some(g)];
    }
    fn event(&mut self, e: &Event) {
        match e.kind {
            EventKind::Stick => {
                self.sticks += 1;
                self.min_y = 0.0;
            }
            kind => match kind.impact_event() {
                Some(ImpactEvent::Impact { before: [u1, u2] }) => {
                    self.times.push(e.t);
                    self.velocities.push(u2 - u1);
                    self.recent = [None; 2];
                }
                Some(ImpactEvent::Contact) => self.contact = true,
                _ => {}
            },
        }
    }
    /// Stops at a contact, or past the impact `stop_at` asks for.
    fn control(&self) -> std::ops::ControlFlow<()> {
        let past = self.stop_at.is_some_and(|k| self.times.len() > k);
        if past || (self.stop_at.is_some() && self.contact) {
            std::ops::ControlFlow::Break(())
        } else {
            std::ops::ControlFlow::Continue(())
        }
    }
}

/// One application of the return map from the pre-impact state x.
pub(crate) struct Return {
    pub x: State,
    pub t: f64,
    pub phi: Matrix4<f64>,
    pub mode: Mode,
    pub seen: Impacts,
}

/// The state on the section for coordinates u = (x1, x1', x2').
pub(crate) fn on_section(law: &ImpactLaw, u: [f64; 3]) -> State {
    [u[0], u[1], u[0] + law.gap, u[2]]
}

/// Integrates from x (just before an impact) to just before the k-th
/// following impact.
fn impact_return(
    p: &Params,
    law: &ImpactLaw,
    x: State,
    k: usize,
    rtol: f64,
) -> Result<Return, AnalysisError> {
    watched_return(p, law, x, k, rtol, None)
}

/// [`impact_return`], sampled every `watch` s for the least y and the
/// near misses (None: events only, as the shooting needs).
pub(crate) fn watched_return(
    p: &Params,
    law: &ImpactLaw,
    x: State,
    k: usize,
    rtol: f64,
    watch: Option<f64>,
) -> Result<Return, AnalysisError> {
    if x[3] - x[1] <= 0.0 {
        return Err(AnalysisError::NotFound(
            "the section point is not closing (w <= 0): no impact there".into(),
        ));
    }
    // A return is a few periods: past this budget the motion is too fast
    // (stiff, chattering) to shoot on.
    let cfg = SimConfig {
        tol: Tolerance::new(rtol),
        output_dt: watch,
        max_steps: Some(crate::analysis::options::CLASSIFY_STEPS / 4),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(Variational::wrap(Impacting::new(*p, *law)), x, cfg)?;
    let mut seen = Impacts::new(p.v, law.gap).stopping_at(Some(k));
    // Long orbits (a hundred impacts, 30 s) get room in proportion.
    let t_max = (200.0 + 8.0 * k as f64) * p.fast_period() + 10.0;
    sim.advance_to(t_max, &mut seen)?;
    if seen.contact {
        return Err(AnalysisError::NotFound(
            "chattering ends in contact on this orbit: no regular saltation, no multipliers".into(),
        ));
    }
    let (t, mode, y) = before_impact(&sim, &mut seen, k).ok_or_else(|| {
        AnalysisError::NotFound(format!("fewer than {k} impacts within {t_max:.2} s"))
    })?;
    Ok(Return {
        x: sim.flow().mechanical(&y),
        t,
        phi: phi_of(&y),
        mode,
        seen,
    })
}

/// Where a run that `seen` stopped at its impact `k` (see
/// [`Impacts::stop_at`]) stood just before it: time, mode and full state,
/// that impact forgotten, as a run to the impact's time would have left
/// them. None when the run did not reach it (it ended in contact first,
/// or at its end time).
pub(crate) fn before_impact<F, const N: usize>(
    sim: &Simulator<F, N>,
    seen: &mut Impacts,
    k: usize,
) -> Option<(f64, Mode, [f64; N])>
where
    F: Flow<N>,
{
    match sim.stop() {
        Stop::AfterSwitch { t, mode, y } if !seen.contact && seen.times.len() > k => {
            seen.keep_impacts(k);
            Some((t, mode, y))
        }
        _ => None,
    }
}

/// The return map's Jacobian on u = (x1, x1', x2').
pub(crate) fn map_jacobian(p: &Params, law: &ImpactLaw, r: &Return) -> Matrix3<f64> {
    map_jacobian_at(p, law, r.mode, &r.x, &r.phi)
}

/// [`map_jacobian`] of a return that ends at x (just before an impact,
/// in `mode`) with the saltation-corrected monodromy `phi`.
pub(crate) fn map_jacobian_at(
    p: &Params,
    law: &ImpactLaw,
    mode: Mode,
    x: &State,
    phi: &Matrix4<f64>,
) -> Matrix3<f64> {
    let f = Vector4::from(Impacting::new(*p, *law).field_at(mode, x));
    let n = Vector4::new(1.0, 0.0, -1.0, 0.0);
    // (I - f n^T / (n^T f)) Phi: remove the time-of-flight component.
    let full = phi - f * (n.transpose() * phi) / n.dot(&f);
    // u -> x: x1 = u0, x1' = u1, x2 = u0 + delta, x2' = u2.
    const ROWS: [usize; 3] = [0, 1, 3];
    Matrix3::from_fn(|i, j| {
        let row = ROWS[i];
        match j {
            0 => full[(row, 0)] + full[(row, 2)],
            1 => full[(row, 1)],
            _ => full[(row, 3)],
        }
    })
}

/// Newton's method on P(u) = u from a pre-impact state near the section
/// (its x2 is set from x1 and the gap), with `k` impacts per period.
pub fn find_impact_orbit(
    p: &Params,
    law: &ImpactLaw,
    start: State,
    k: usize,
    opts: &AnalysisOptions,
) -> Result<ImpactOrbit, AnalysisError> {
    p.validate()?;
    law.validate()?;
    if !(1..=MAX_ORBIT_IMPACTS).contains(&k) {
        return Err(AnalysisError::Setting {
            name: "impacts",
            why: format!("impacts per period must lie in 1..={MAX_ORBIT_IMPACTS}"),
        });
    }
    if start.iter().any(|s| !s.is_finite()) {
        return Err(AnalysisError::Setting {
            name: "start",
            why: "the start state must be finite".into(),
        });
    }
    let mut u = [start[0], start[1], start[3]];
    for it in 0..opts.newton_max {
        let x = on_section(law, u);
        let r = impact_return(p, law, x, k, opts.rtol)?;
        let res = nalgebra::Vector3::new(r.x[0] - u[0], r.x[1] - u[1], r.x[3] - u[2]);
        let dp = map_jacobian(p, law, &r);
        if dp.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::NoConvergence {
                what: "impact shooting",
                why: "non-finite monodromy (a graze on the orbit)".into(),
            });
        }
        let scale = 1e-3 + u.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
        let delta = (dp - Matrix3::identity())
            .lu()
            .solve(&(-res))
            .ok_or_else(|| AnalysisError::NoConvergence {
                what: "impact shooting",
                why: "singular Newton matrix (a multiplier at 1)".into(),
            })?;
        if res.amax() < opts.newton_tol * scale.max(1.0) || delta.amax() < 1e-12 * scale {
            let residual = res.amax() / scale.max(1.0);
            return Ok(orbit_from(p, x, r, dp, (k, it + 1), residual));
        }
        let damp = (0.5 * scale / delta.amax()).min(1.0);
        for (ui, d) in u.iter_mut().zip(delta.iter()) {
            *ui += damp * d;
        }
        if u.iter().any(|v| !v.is_finite()) {
            break;
        }
    }
    Err(AnalysisError::NoConvergence {
        what: "impact shooting",
        why: format!(
            "no fixed point of the impact map in {} iterations",
            opts.newton_max
        ),
    })
}

fn orbit_from(
    p: &Params,
    x: State,
    r: Return,
    dp: Matrix3<f64>,
    (k, iterations): (usize, usize),
    residual: f64,
) -> ImpactOrbit {
    let mut multipliers: Vec<Complex64> = dp.complex_eigenvalues().iter().copied().collect();
    sort_by_modulus(&mut multipliers);
    let stable = multipliers.iter().all(|m| m.norm() < 1.0);
    let reduced = p.m1 * p.m2 / (p.m1 + p.m2);
    let velocities: Vec<f64> = r.seen.velocities.iter().take(k).copied().collect();
    let delivered = velocities
        .iter()
        .map(|w| 0.5 * reduced * w * w)
        .sum::<f64>()
        / r.t;
    ImpactOrbit {
        x0: x,
        period: r.t,
        impacts: k,
        monodromy: r.phi,
        map_jacobian: std::array::from_fn(|i| std::array::from_fn(|j| dp[(i, j)])),
        multipliers,
        stable,
        impact_velocities: velocities,
        delivered_power: delivered,
        sticks: r.seen.sticks > 0,
        iterations,
        residual,
    }
}
