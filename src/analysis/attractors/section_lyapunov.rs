//! A second estimate of the largest Lyapunov exponent, from the return map
//! of a section instead of the flow's variational equations: a cross-check
//! of [`super::lyapunov`] that shares nothing with it but the simulator.
//!
//! # How it works
//!
//! The motion is cut at a section. With impacts it is the impact itself:
//! the state just after each impact (g = 0, separating), in the coordinates
//! u = (x1, x1', x2') with x2 = x1 + delta. Without impacts it is x1' = 0
//! rising, u = (x1, x2, x2'). The return map P takes one section point to
//! the next, and its largest exponent is found with two nearby trajectories
//! (Benettin, Galgani & Strelcyn 1976). From each point u_k of the
//! reference a neighbour u_k + d0 w_k is started (w_k a unit vector in
//! coordinates scaled by the belt speed, d0 = [`OFFSET`]) and run to its
//! own next return. The distance between the two returns over d0 is the
//! stretch of P along w_k. The direction of that difference is w_{k+1}:
//! that is the renormalisation. Then
//!
//! ```text
//! lambda1 = sum_k ln(|P(u_k + d0 w_k) - P(u_k)| / d0) / sum_k tau_k,
//! ```
//!
//! with tau_k the reference's return times. That is the map's exponent per
//! return over the mean return time, which is the flow's largest exponent
//! apart from the flow direction's 0 (the section leaves that direction
//! out). At a periodic orbit it is ln|rho_max| / T, rho_max the orbit's
//! largest Floquet multiplier. At a chaotic attractor it is the flow's
//! positive lambda1. No saltation matrix enters: the neighbour's impacts,
//! stick phases and friction switches are simulated, not linearised. So
//! when the two estimates disagree, one of the two code paths is wrong.
//!
//! The spread is taken as the flow estimate's is, from the running estimate
//! over the last quarter of the returns. The count needs [`MIN_RETURNS`]
//! returns and the flow estimate's shortest window
//! ([`LyapunovSettings::validate_at`]).

use std::ops::ControlFlow;

use serde::Serialize;

use crate::model::{Params, State};
use crate::sim::effects::{BodyStriker, ImpactEvent, Impacting};
use crate::sim::{
    default_initial_state, Event, EventKind, Flow, Observer, Section, SimConfig, SimError,
    Simulator, Tolerance,
};

use super::super::{AnalysisError, AnalysisOptions};
use super::lyapunov::{LyapunovSettings, SPECTRUM_STEPS};

/// The neighbour's offset in scaled section coordinates. It sits well above
/// the integration error of a return (the relative tolerance is at most
/// 1e-10, so the difference of two returns is good to about 1e-3 of this).
/// It is also small enough that P is linear over it to about 1e-7.
pub const OFFSET: f64 = 1e-7;

/// The fewest returns a count may hold. Their last quarter, where the
/// spread is taken, then holds four estimates.
pub const MIN_RETURNS: u64 = 16;

/// Which estimate of lambda1 `stickslip lyapunov` gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum LyapunovMethod {
    /// The variational equations of the nonsmooth flow (the whole spectrum).
    Flow,
    /// Two nearby trajectories on the section's return map (lambda1 only).
    Section,
}

/// The section the motion is cut at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SectionName {
    /// Just after each impact.
    Impact,
    /// x1' = 0 rising.
    BodyVelocity,
}

/// The running estimate after one return.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionEstimate {
    /// Seconds counted so far (the sum of the return times).
    pub t: f64,
    /// lambda1 so far (1/s).
    pub largest: f64,
}

/// lambda1 from the section's return map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SectionLyapunov {
    pub section: SectionName,
    /// lambda1 (1/s).
    pub largest: f64,
    /// Largest minus smallest running estimate over the last quarter of
    /// the returns (1/s).
    pub spread: f64,
    /// Seconds counted: the sum of the reference's return times.
    pub time: f64,
    /// Returns counted.
    pub returns: u64,
    /// The map's exponent: mean ln stretch per return.
    pub per_return: f64,
    /// The estimate after each return (thinned to at most 400 entries).
    pub running: Vec<SectionEstimate>,
}

/// The section's coordinates: which one, and the scales of u.
#[derive(Debug, Clone, Copy)]
struct Cut {
    name: SectionName,
    gap: f64,
    scale: [f64; 3],
}

impl Cut {
    fn new(p: &Params, gap: Option<f64>) -> Self {
        // Velocities by the belt speed, lengths by the distance the body
        // covers at that speed in 1/omega1.
        let speed = p.v.abs().max(1e-2);
        let length = speed / p.omega1();
        match gap {
            Some(gap) => Cut {
                name: SectionName::Impact,
                gap,
                scale: [length, speed, speed],
            },
            None => Cut {
                name: SectionName::BodyVelocity,
                gap: 0.0,
                scale: [length, length, speed],
            },
        }
    }

    /// The scaled section coordinates of x.
    fn u(&self, x: &State) -> [f64; 3] {
        let raw = match self.name {
            SectionName::Impact => [x[0], x[1], x[3]],
            SectionName::BodyVelocity => [x[0], x[2], x[3]],
        };
        std::array::from_fn(|i| raw[i] / self.scale[i])
    }

    /// The state on the section at scaled coordinates u.
    fn x(&self, u: &[f64; 3]) -> State {
        let r: [f64; 3] = std::array::from_fn(|i| u[i] * self.scale[i]);
        match self.name {
            SectionName::Impact => [r[0], r[1], r[0] + self.gap, r[2]],
            SectionName::BodyVelocity => [r[0], 0.0, r[1], r[2]],
        }
    }
}

/// Stops a run at its next return to the section.
struct NextReturn {
    name: SectionName,
    /// Crossings of x1' = 0 before this time are the start's own.
    skip_before: f64,
    hit: Option<(f64, State)>,
    contact: bool,
}

impl Observer for NextReturn {
    fn event(&mut self, e: &Event) {
        if self.hit.is_some() {
            return;
        }
        match self.name {
            SectionName::Impact if e.kind.impact().is_some() => self.hit = Some((e.t, e.x)),
            SectionName::Impact if e.kind.is(ImpactEvent::Contact) => self.contact = true,
            SectionName::BodyVelocity if e.kind == EventKind::Section && e.t > self.skip_before => {
                self.hit = Some((e.t, e.x))
            }
            _ => {}
        }
    }

    fn control(&self) -> ControlFlow<()> {
        if self.hit.is_some() || self.contact {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// The simulator settings of every run of the estimate.
fn config(cut: &Cut, s: &LyapunovSettings) -> SimConfig {
    SimConfig {
        tol: Tolerance::new(s.rtol.min(1e-10)),
        section: (cut.name == SectionName::BodyVelocity).then(Section::body_velocity_rising),
        max_steps: Some(SPECTRUM_STEPS),
        ..SimConfig::default()
    }
}

/// Runs `sim` on to its next return: the time taken and the state there.
fn next_return<F: Flow<4>>(
    sim: &mut Simulator<F, 4>,
    cut: &Cut,
) -> Result<(f64, State), AnalysisError> {
    let p = *sim.params();
    let t0 = sim.t();
    let limit = 200.0 * p.fast_period() + 10.0;
    let mut obs = NextReturn {
        name: cut.name,
        skip_before: t0 + 0.1 * p.fast_period(),
        hit: None,
        contact: false,
    };
    sim.advance_to(t0 + limit, &mut obs)?;
    if obs.contact {
        return Err(AnalysisError::NotFound(
            "no section estimate: chattering ends in a held contact, through which the \
             impact map is not defined (the flow estimate is refused there too)"
                .into(),
        ));
    }
    let (t, x) = obs.hit.ok_or_else(|| {
        AnalysisError::NotFound(format!(
            "no return to the section within {limit:.1} s of t = {t0:.1} s: the motion rests \
             (an equilibrium or stuck); its exponents are the flow's (--method flow)"
        ))
    })?;
    Ok((t - t0, x))
}

/// The return from the section point at scaled coordinates u: the time
/// taken, the state there, and the steps it took.
fn return_from<F: Flow<4>>(
    flow: &F,
    cut: &Cut,
    u: &[f64; 3],
    cfg: SimConfig,
) -> Result<(f64, State, u64), AnalysisError> {
    let mut sim = Simulator::new(flow.clone(), cut.x(u), cfg)?;
    let (tau, x) = next_return(&mut sim, cut)?;
    let st = sim.stats();
    Ok((tau, x, st.accepted_steps + st.rejected_steps))
}

/// lambda1 at `p` from the section's return map (see the module docs):
/// the impact section with the impact law of `opts`, x1' = 0 rising without.
pub fn section_lyapunov(
    p: &Params,
    settings: &LyapunovSettings,
    opts: &AnalysisOptions,
) -> Result<SectionLyapunov, AnalysisError> {
    p.validate()?;
    settings.validate_at(p)?;
    match opts.impact {
        Some(law) => estimate(
            Impacting::new(*p, law),
            Cut::new(p, Some(law.gap)),
            settings,
            opts,
        ),
        None if settings.impacts.is_some() => Err(AnalysisError::Setting {
            name: "impacts",
            why: "counts impacts, and this run has none (no impact law)".into(),
        }),
        None => estimate(BodyStriker::new(*p), Cut::new(p, None), settings, opts),
    }
}

/// The estimate of `flow` from the machine's start (settings checked).
fn estimate<F: Flow<4>>(
    flow: F,
    cut: Cut,
    s: &LyapunovSettings,
    opts: &AnalysisOptions,
) -> Result<SectionLyapunov, AnalysisError> {
    let p = *flow.params();
    let cfg = config(&cut, s);
    // The transient, then on to the first section point.
    let mut sim = Simulator::new(flow.clone(), default_initial_state(p.v), cfg)?;
    sim.advance_to(s.transient, &mut ())?;
    let (_, first) = next_return(&mut sim, &cut)?;
    let mut u = cut.u(&first);
    let mut w = [1.0 / 3f64.sqrt(); 3];
    let (mut sum, mut counted, mut returns, mut steps) = (0.0, 0.0, 0u64, 0u64);
    let mut running = Vec::new();
    let enough = |counted: f64, returns: u64| match s.impacts {
        Some(n) => returns >= n || counted >= s.time,
        None => counted >= s.time,
    };
    while !enough(counted, returns) {
        opts.cancel.check()?;
        let (tau, xa, na) = return_from(&flow, &cut, &u, cfg)?;
        let near: [f64; 3] = std::array::from_fn(|i| u[i] + OFFSET * w[i]);
        let (_, xb, nb) = return_from(&flow, &cut, &near, cfg)?;
        steps += na + nb;
        if steps > 4 * SPECTRUM_STEPS {
            return Err(SimError::StepBudget {
                t: counted,
                steps: 4 * SPECTRUM_STEPS,
            }
            .into());
        }
        let (ua, ub) = (cut.u(&xa), cut.u(&xb));
        let diff: [f64; 3] = std::array::from_fn(|i| ub[i] - ua[i]);
        let d = diff.iter().map(|v| v * v).sum::<f64>().sqrt();
        if !(d.is_finite() && d > 0.0) {
            return Err(AnalysisError::NotFound(format!(
                "no section estimate: the neighbour returned onto the reference near \
                 t = {:.2} s (the return map collapsed its offset)",
                s.transient + counted
            )));
        }
        sum += (d / OFFSET).ln();
        counted += tau;
        returns += 1;
        w = diff.map(|v| v / d);
        u = ua;
        running.push(SectionEstimate {
            t: counted,
            largest: sum / counted,
        });
    }
    if s.impacts.is_some_and(|n| returns < n) {
        return Err(AnalysisError::NotFound(format!(
            "only {returns} impacts in {} s: fewer than the {} asked for",
            s.time,
            s.impacts.unwrap_or(0)
        )));
    }
    if returns < MIN_RETURNS {
        return Err(AnalysisError::Setting {
            name: "time",
            why: format!(
                "only {returns} returns to the section in {counted:.3} s: the section estimate \
                 needs at least {MIN_RETURNS} (its spread is taken over the last quarter)"
            ),
        });
    }
    s.check_counted(&p, counted)?;
    Ok(SectionLyapunov {
        section: cut.name,
        largest: sum / counted,
        spread: spread(&running),
        time: counted,
        returns,
        per_return: sum / returns as f64,
        running: thin(running, 400),
    })
}

/// Largest minus smallest running estimate over the last quarter.
fn spread(running: &[SectionEstimate]) -> f64 {
    let tail = &running[running.len() - running.len() / 4..];
    let (lo, hi) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), e| {
            (lo.min(e.largest), hi.max(e.largest))
        });
    if hi >= lo {
        hi - lo
    } else {
        0.0
    }
}

/// Every k-th entry, so at most `max` remain (the last one kept).
fn thin(v: Vec<SectionEstimate>, max: usize) -> Vec<SectionEstimate> {
    let step = v.len().div_ceil(max.max(1)).max(1);
    let last = v.len().saturating_sub(1);
    v.into_iter()
        .enumerate()
        .filter(|(i, _)| i % step == 0 || *i == last)
        .map(|(_, e)| e)
        .collect()
}
