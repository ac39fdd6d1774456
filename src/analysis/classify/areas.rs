//! Which area of Fig. 3 a parameter point lies in.
//!
//! Simulation finds the attractor the machine reaches from its start (stuck
//! to the belt, x = [0, -v, 0, 0]); shooting from the simulation's last
//! section point then pins the cycle down and gives its multipliers. The
//! equilibrium's eigenvalues decide area I; a stable cycle's segment
//! sequence decides II (slip only), III (slip+, stick) and IV (a slip-
//! excursion, y < 0, before it sticks). The impacts are `classify::point`'s
//! business (it hands them to the impacting classification).

use crate::model::{Params, State};
use crate::sim::effects::BodyStriker;
use crate::sim::{
    default_initial_state, Event, EventKind, Mode, Observer, Sample, Section, SimConfig, Simulator,
    Tolerance,
};

use crate::analysis::attractors::{spectrum_from, two_windows, LyapunovSettings};
use crate::analysis::equilibria::equilibrium::{equilibrium, Equilibrium};
use crate::analysis::evidence::{aperiodic_verdict, Aperiodic};
use crate::analysis::options::CLASSIFY_STEPS;
use crate::analysis::orbits::shooting::{fast_period, find_orbit, PeriodicOrbit};
use crate::analysis::stick_watch::StickWatch;
use crate::analysis::{AnalysisError, AnalysisOptions, Classification, Evidence, LongRun, Regime};

/// What the simulation saw after the transient.
#[derive(Default)]
struct Attractor {
    sections: Vec<(f64, State)>,
    stick: StickWatch,
    /// The transient stopped early on the stable equilibrium.
    settled: bool,
    /// Length of the watch after the transient (s).
    window: f64,
}

impl Observer for Attractor {
    fn sample(&mut self, s: &Sample) {
        self.stick.sample(s);
    }
    fn event(&mut self, e: &Event) {
        if e.kind == EventKind::Section {
            self.sections.push((e.t, e.x));
        }
        self.stick.event(e);
    }
}

/// Distance of a section point from the equilibrium (m; x2' scaled by 1/omega1).
pub(super) fn distance(p: &Params, eq: &Equilibrium, x: &State) -> f64 {
    let w = p.omega1();
    (x[0] - eq.x[0])
        .abs()
        .max((x[2] - eq.x[2]).abs())
        .max(x[3].abs() / w)
}

/// The transient from the stuck start; with `settle`, it stops as soon as
/// the state is within 1e-3 of the stable equilibrium's offset (the test
/// the whole transient applies), checked every second. Impacts are not
/// looked at (`opts.impact` is the caller's: see `classify::point`).
pub(crate) fn classify_from_rest(
    p: &Params,
    opts: &AnalysisOptions,
    settle: bool,
) -> Result<(Classification, Option<PeriodicOrbit>), AnalysisError> {
    p.validate()?;
    if p.v <= 0.0 {
        return Ok((
            Classification {
                regime: Regime::Other,
                detail: "stuck (belt at rest)".into(),
                period: None,
                min_y: 0.0,
                stick_fraction: 1.0,
                multipliers: vec![],
                segments: vec![Mode::Stick],
                evidence: Some(Evidence::of(LongRun::Stuck)),
            },
            None,
        ));
    }
    let eq = equilibrium(p)?;
    let first = classify_after(p, &eq, opts, opts.transient, settle)?;
    // Near a bifurcation the approach is slow and Newton may start too far
    // away: look again after a longer transient before giving up.
    if first.0.regime == Regime::Other && !first.0.detail.starts_with("coexisting") {
        return classify_after(p, &eq, opts, 5.0 * opts.transient, false);
    }
    Ok(first)
}

fn classify_after(
    p: &Params,
    eq: &Equilibrium,
    opts: &AnalysisOptions,
    transient: f64,
    settle: bool,
) -> Result<(Classification, Option<PeriodicOrbit>), AnalysisError> {
    let eq = eq.clone();
    let scale = eq.x[0].abs().max(1e-9);
    let amp = |x: &State| distance(p, &eq, x);
    let settled = |x: &State| amp(x).max(x[1].abs() / p.omega1()) < 1e-3 * scale;
    let att = simulate_attractor(
        p,
        opts,
        transient,
        (settle && eq.stable).then_some(&settled),
    )?;
    let equilibrium_result = || equilibrium_classification(p);
    if att.settled {
        return Ok((equilibrium_result(), None));
    }
    let Some(&(t_last, x_last)) = att.sections.last() else {
        return Ok((
            if eq.stable {
                equilibrium_result()
            } else {
                other(&att, "no oscillation through x1' = 0")
            },
            None,
        ));
    };
    if eq.stable && amp(&x_last) < 1e-3 * scale {
        return Ok((equilibrium_result(), None));
    }
    let t_guess = match att.sections.len() {
        n if n >= 2 => t_last - att.sections[n - 2].0,
        _ => fast_period(p) * 3.0,
    };
    let orbit = find_orbit(p, x_last, t_guess, opts).ok();
    if opts.cancel.is_cancelled() {
        return Err(AnalysisError::Cancelled);
    }
    match orbit {
        Some(o) if o.stable && distance(p, &eq, &o.x0) > 1e-3 * scale => {
            let (regime, detail) = cycle_regime(&o);
            let c = if eq.stable {
                from_orbit(
                    &o,
                    Regime::Other,
                    format!("coexisting: stable equilibrium and {detail}"),
                )
            } else {
                from_orbit(&o, regime, detail.into())
            };
            Ok((c, Some(o)))
        }
        _ if eq.stable => Ok((equilibrium_result(), None)),
        _ => {
            let k = period_k(&att, p, &eq);
            if k.starts_with("period-") {
                return Ok((other(&att, &k), None));
            }
            // No cycle closed: the evidence over two more windows names it.
            let (detail, evidence) = name_aperiodic(p, x_last, opts)?;
            Ok((
                Classification {
                    evidence: Some(evidence),
                    ..other(&att, &detail)
                },
                None,
            ))
        }
    }
}

/// Motion without impacts that no cycle closes on, from `x`: its section
/// points over one more window and its exponents over another, read at
/// its half and its end (the
/// [`aperiodic_verdict`] rules), named chaotic, quasi-periodic or transient.
fn name_aperiodic(
    p: &Params,
    x: State,
    opts: &AnalysisOptions,
) -> Result<(String, Evidence), AnalysisError> {
    let window = 40.0 * fast_period(p) * opts.returns as f64;
    let cfg = SimConfig {
        tol: Tolerance::new(opts.sim_rtol.min(1e-8)),
        section: Some(Section::body_velocity_rising()),
        max_steps: Some(CLASSIFY_STEPS),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(BodyStriker::new(*p), x, cfg)?;
    let mut att = Attractor::default();
    sim.advance_to(window, &mut att)?;
    let settings = LyapunovSettings {
        transient: 0.1 * window,
        time: window,
        rtol: opts.sim_rtol.min(1e-8),
        ..LyapunovSettings::default()
    };
    let s = spectrum_from(BodyStriker::new(*p), sim.state(), &settings, opts)?;
    let points: Vec<State> = att.sections.iter().map(|s| s.1).collect();
    let v = aperiodic_verdict(two_windows(&s), &points);
    let w = v.windows.long;
    let shown = |i: usize| w.exponents[i].map_or("-inf".into(), |x| format!("{x:+.2e}"));
    let detail = match v.class {
        Aperiodic::Chaotic => format!(
            "chaotic: lambda1 = {} /s (spread {:.1e}) over {:.0} s, no cycle closes",
            shown(0),
            w.spread[0],
            w.time
        ),
        Aperiodic::QuasiPeriodic => format!(
            "quasi-periodic: lambda1 = {}, lambda2 = {} /s over {:.0} s, section on a closed curve",
            shown(0),
            shown(1),
            w.time
        ),
        Aperiodic::Transient => format!(
            "transient: no cycle closed; {}",
            v.unconfirmed.clone().unwrap_or_default()
        ),
    };
    Ok((detail, v.evidence()))
}

/// Area I: the stable equilibrium, slipping at y = v.
pub(super) fn equilibrium_classification(p: &Params) -> Classification {
    Classification {
        regime: Regime::I,
        detail: "equilibrium".into(),
        period: None,
        min_y: p.v,
        stick_fraction: 0.0,
        multipliers: vec![],
        segments: vec![Mode::SlipPos],
        evidence: Some(
            Evidence {
                max_real_eigenvalue: equilibrium(p)
                    .ok()
                    .and_then(|e| e.eigenvalues.iter().map(|l| l.re).reduce(f64::max)),
                ..Evidence::of(LongRun::Equilibrium)
            }
            .checked(),
        ),
    }
}

/// The cycle the simulation from the stuck start settles on, pinned down by shooting.
pub(crate) fn attractor_orbit(p: &Params, opts: &AnalysisOptions) -> Option<PeriodicOrbit> {
    shoot_attractor(p, opts).ok()
}

/// Simulates from the stuck start, then shoots from the last section point.
fn shoot_attractor(p: &Params, opts: &AnalysisOptions) -> Result<PeriodicOrbit, AnalysisError> {
    let att = simulate_attractor(p, opts, opts.transient, None)?;
    let n = att.sections.len();
    let &(t_last, x_last) = att
        .sections
        .last()
        .ok_or_else(|| AnalysisError::NotFound("no oscillation through x1' = 0".into()))?;
    let t_guess = if n >= 2 {
        t_last - att.sections[n - 2].0
    } else {
        fast_period(p) * 3.0
    };
    find_orbit(p, x_last, t_guess, opts)
}

/// The regime of a stable cycle from its segments.
pub fn cycle_regime(o: &PeriodicOrbit) -> (Regime, &'static str) {
    let sticks = o.segments.contains(&Mode::Stick);
    let crosses = o.segments.contains(&Mode::SlipNeg);
    match (sticks, crosses) {
        (false, false) => (Regime::II, "slip cycle"),
        (true, false) => (Regime::III, "stick-slip cycle"),
        (true, true) => (Regime::IV, "stick-slip cycle crossing y = 0"),
        (false, true) => (Regime::Other, "slip cycle crossing y = 0 without sticking"),
    }
}

pub(crate) fn from_orbit(o: &PeriodicOrbit, regime: Regime, detail: String) -> Classification {
    Classification {
        regime,
        detail,
        period: Some(o.period),
        min_y: o.min_y,
        stick_fraction: o.stick_fraction,
        multipliers: o.multipliers.clone(),
        segments: o.segments.clone(),
        evidence: Some(orbit_evidence(o)),
    }
}

/// A cycle's evidence: its largest nontrivial multiplier (the trivial one,
/// nearest 1, left out) and the shooting's residual.
fn orbit_evidence(o: &PeriodicOrbit) -> Evidence {
    let mut m: Vec<_> = o.multipliers.clone();
    if let Some(i) =
        (0..m.len()).min_by(|&a, &b| (m[a] - 1.0).norm().total_cmp(&(m[b] - 1.0).norm()))
    {
        m.remove(i);
    }
    Evidence {
        max_multiplier: m.iter().map(|z| z.norm()).reduce(f64::max),
        ..Evidence::of(LongRun::Periodic)
    }
    .checked()
}

fn other(att: &Attractor, detail: &str) -> Classification {
    // The whole watch, not the span of section returns: a body stuck
    // throughout has no returns and a stick fraction of 1.
    let span = att.window;
    Classification {
        regime: Regime::Other,
        detail: detail.into(),
        period: None,
        min_y: att.stick.least_y(),
        stick_fraction: if span > 0.0 {
            (att.stick.stick_time / span).min(1.0)
        } else {
            0.0
        },
        multipliers: vec![],
        segments: vec![],
        evidence: None,
    }
}

/// "period-k" if the section points repeat after k returns, else quasi-periodic/chaotic.
fn period_k(att: &Attractor, p: &Params, eq: &Equilibrium) -> String {
    let pts: Vec<State> = att.sections.iter().map(|s| s.1).collect();
    let n = pts.len();
    let size = pts
        .iter()
        .map(|x| distance(p, eq, x))
        .fold(0.0, f64::max)
        .max(1e-12);
    for k in 2..=6 {
        if n < 2 * k + 1 {
            break;
        }
        let close = (n - k..n).all(|i| {
            let (a, b) = (&pts[i], &pts[i - k]);
            let d = (a[0] - b[0])
                .abs()
                .max((a[2] - b[2]).abs())
                .max((a[3] - b[3]).abs() / p.omega1());
            d < 1e-4 * size
        });
        if close {
            return format!("period-{k}");
        }
    }
    "quasi-periodic or chaotic".into()
}

/// Simulates the transient from the stuck start, then records returns.
/// With `settled`, the transient goes in 1 s steps and stops (with
/// `Attractor::settled`) once `settled` holds for the state.
fn simulate_attractor(
    p: &Params,
    opts: &AnalysisOptions,
    transient: f64,
    settled: Option<&dyn Fn(&State) -> bool>,
) -> Result<Attractor, AnalysisError> {
    let cfg = SimConfig {
        tol: Tolerance::new(opts.sim_rtol),
        section: Some(Section::body_velocity_rising()),
        max_steps: Some(CLASSIFY_STEPS),
        ..SimConfig::default()
    };
    let mut sim = Simulator::new(BodyStriker::new(*p), default_initial_state(p.v), cfg)?;
    // 1 s slices (the stepper carries on across them, so the result is the
    // same as one call) let a cancel or `settled` stop the transient.
    while sim.t() < transient {
        opts.cancel.check()?;
        sim.advance_to((sim.t() + 1.0).min(transient), &mut ())?;
        if settled.is_some_and(|done| done(&sim.state())) {
            return Ok(Attractor {
                stick: StickWatch::new(p.v, None),
                settled: true,
                ..Attractor::default()
            });
        }
    }
    let dt = fast_period(p) / 40.0;
    sim.set_config(SimConfig {
        output_dt: Some(dt),
        ..cfg
    })?;
    let t0 = sim.t();
    let mut att = Attractor {
        stick: StickWatch::new(p.v, (sim.mode() == Mode::Stick).then_some(t0)),
        ..Attractor::default()
    };
    let t_stop = transient + 40.0 * fast_period(p) * opts.returns as f64 + 5.0;
    while att.sections.len() < opts.returns && sim.t() < t_stop {
        opts.cancel.check()?;
        let t = sim.t() + 10.0 * fast_period(p);
        sim.advance_to(t, &mut att)?;
    }
    att.stick.close(sim.t());
    att.window = sim.t() - t0;
    Ok(att)
}

/// The attracting cycle reached from the stuck start, by simulation then
/// shooting; where the motion settles on the stable equilibrium it says so
/// (shooting would otherwise "find" the equilibrium as a zero-size cycle).
pub fn attractor_orbit_for(
    p: &Params,
    opts: &AnalysisOptions,
) -> Result<PeriodicOrbit, AnalysisError> {
    p.validate()?;
    if p.v <= 0.0 {
        return Err(AnalysisError::NotFound(
            "no cycle for a belt at rest (v = 0): the body stays stuck to it, at rest".into(),
        ));
    }
    let eq = equilibrium(p)?;
    match shoot_attractor(p, opts) {
        Ok(o) => Ok(o),
        Err(AnalysisError::NotFound(_) | AnalysisError::NoConvergence { .. }) if eq.stable => {
            Err(AnalysisError::NotFound(format!(
            "no cycle: the attractor is the stable equilibrium (x1 = {:.4e} m, slipping at y = v)",
            eq.x[0] + 0.0
        )))
        }
        Err(e @ (AnalysisError::NotFound(_) | AnalysisError::NoConvergence { .. })) => Err(
            AnalysisError::NotFound(format!("no periodic attractor found (not period-1?): {e}")),
        ),
        Err(e) => Err(e),
    }
}
