//! The impact map of an orbit with a near miss, extended smoothly through
//! the graze: the grazing-impact curve's shooting.
//!
//! On the real flow a near miss that dips below the gap becomes an impact
//! (of closing velocity ~ sqrt of the dip): the k-impact map jumps there,
//! and Newton's iterates, which fall on both sides of the graze, would see
//! another orbit. So the section u is the state just before the impact
//! that precedes the near miss (impact 0), and the return is taken in four
//! legs:
//!
//! 1. impact 0 with the impact law (Impacting, to just after it);
//! 2. free flight without the impact law (BodyStriker) to the nth
//!    maximum of x2 - x1 (the section x2' - x1' = 0 falling), the one
//!    that grazes: the near miss, g_min = delta - (x2 - x1) there,
//!    negative past the graze (the earlier maxima stay clear of the gap);
//! 3. free flight without the impact law on to the next minimum of
//!    x2 - x1 (x2' - x1' = 0 rising), well clear of the gap;
//! 4. with the impact law to just before the k-th impact since u.
//!
//! Where g_min > 0 this is exactly the orbit's k-impact map. Leg 2 and 3's
//! flow is the same field the impacting flow uses in free flight, so the
//! composed map is smooth in (u, v, mu) through g_min = 0 and g_min is a
//! smooth function with a simple zero at a generic graze (it moves
//! linearly in the parameters, with nonzero slope where the near miss's
//! curvature is nonzero). The monodromy is the product of the legs'
//! (the split times are state dependent but the flow is autonomous, so
//! only the last section's time-of-flight correction is needed).

use std::ops::ControlFlow;

use nalgebra::{Matrix3, Matrix4};

use crate::model::{Params, State};
use crate::sim::effects::variational::phi_of;
use crate::sim::effects::{ImpactLaw, Impacting, Variational};
use crate::sim::{Event, EventKind, Flow, Observer, Section, SimConfig, Simulator, Tolerance};

use crate::analysis::impact::orbit::{before_impact, map_jacobian_at, Impacts};
use crate::analysis::AnalysisError;

/// One return of the extended map from u (pre-impact state of impact 0).
pub(crate) struct GrazeReturn {
    /// The state just before the k-th impact since u.
    pub x: State,
    /// The least gap at the near miss after impact 0 (m; < 0 past it).
    pub near_miss: f64,
    /// The map's Jacobian on (x1, x1', x2').
    pub dp: Matrix3<f64>,
}

/// Section events seen in free flight, the run stopped at the `nth`.
#[derive(Clone, Default)]
struct Crossings {
    times: Vec<f64>,
    nth: usize,
}

impl Observer for Crossings {
    fn event(&mut self, e: &Event) {
        if e.kind == EventKind::Section {
            self.times.push(e.t);
        }
    }
    fn control(&self) -> ControlFlow<()> {
        if self.times.len() >= self.nth {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// x2' - x1' = 0: falling at a maximum of x2 - x1, rising at a minimum.
fn relative_rest(direction: i8) -> Section {
    Section {
        normal: [0.0, -1.0, 0.0, 1.0],
        offset: 0.0,
        direction,
    }
}

/// How long a leg may run (from its start, in fast periods `chunk`).
fn leg_limit(chunk: f64) -> f64 {
    200.0 * chunk + 10.0
}

/// A leg that found no end in [`leg_limit`].
fn no_end(t_max: f64) -> AnalysisError {
    AnalysisError::NotFound(format!("no near miss or return within {t_max:.2} s"))
}

fn config(rtol: f64, section: Option<Section>) -> SimConfig {
    SimConfig {
        tol: Tolerance::new(rtol),
        section,
        ..SimConfig::default()
    }
}

/// A free-flight leg (no impact law) from x to the nth crossing of
/// `section` (1: the first): the end state and the leg's monodromy.
fn flight(
    p: &Params,
    x: State,
    section: Section,
    nth: usize,
    rtol: f64,
) -> Result<(State, Matrix4<f64>), AnalysisError> {
    let mut sim = Simulator::new(Variational::new(*p), x, config(rtol, Some(section)))?;
    let mut seen = Crossings {
        times: Vec::new(),
        nth: nth.max(1),
    };
    let t_max = leg_limit(p.fast_period());
    // The observer stops the run on the nth crossing.
    sim.advance_to(t_max, &mut seen)?;
    if seen.times.len() < seen.nth {
        return Err(no_end(t_max));
    }
    Ok((sim.state(), phi_of(sim.full_state())))
}

/// The extended k-impact map from u = (x1, x1', x2') on the impact
/// section (see the module docs), the near miss being the `nth` maximum
/// of x2 - x1 after impact 0.
pub(crate) fn graze_return(
    p: &Params,
    law: &ImpactLaw,
    u: [f64; 3],
    (k, nth): (usize, usize),
    rtol: f64,
) -> Result<GrazeReturn, AnalysisError> {
    let x0 = crate::analysis::impact::orbit::on_section(law, u);
    if x0[3] - x0[1] <= 0.0 {
        return Err(AnalysisError::NotFound(
            "the section point is not closing (w <= 0): no impact there".into(),
        ));
    }
    let chunk = p.fast_period();
    // Leg 1: the impact at t = 0 and a moment of flight after it.
    let mut sim = Simulator::new(
        Variational::wrap(Impacting::new(*p, *law)),
        x0,
        config(rtol, None),
    )?;
    let t1 = 1e-7 * chunk;
    let mut seen = Impacts::new(p.v, law.gap);
    sim.advance_to(t1, &mut seen)?;
    if seen.times.len() != 1 || seen.contact {
        return Err(AnalysisError::NotFound(
            "no single impact at the section point".into(),
        ));
    }
    let phi1 = phi_of(sim.full_state());
    // Legs 2 and 3: free flight to the near miss and on, clear of the gap.
    let (xn, phi2) = flight(p, sim.state(), relative_rest(-1), nth, rtol)?;
    let near_miss = law.gap - (xn[2] - xn[0]);
    let (xf, phi3) = flight(p, xn, relative_rest(1), 1, rtol)?;
    if law.gap - (xf[2] - xf[0]) <= 0.0 {
        return Err(AnalysisError::NotFound(
            "the flight after the near miss does not clear the gap".into(),
        ));
    }
    // Leg 4: with impacts to just before the k-th impact since u.
    let mut sim = Simulator::new(
        Variational::wrap(Impacting::new(*p, *law)),
        xf,
        config(rtol, None),
    )?;
    let last = k.checked_sub(1);
    let mut seen = Impacts::new(p.v, law.gap).stopping_at(last);
    let t_max = leg_limit(chunk);
    // The observer stops the run at that impact (or a contact).
    sim.advance_to(t_max, &mut seen)?;
    if seen.contact {
        return Err(AnalysisError::NotFound(
            "chattering ends in contact on this orbit: no regular saltation".into(),
        ));
    }
    let (_, mode, y) = last
        .and_then(|last| before_impact(&sim, &mut seen, last))
        .ok_or_else(|| no_end(t_max))?;
    let phi = phi_of(&y) * phi3 * phi2 * phi1;
    let x = sim.flow().mechanical(&y);
    let dp = map_jacobian_at(p, law, mode, &x, &phi);
    if dp.iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::NotFound(
            "non-finite monodromy (another graze on the orbit)".into(),
        ));
    }
    Ok(GrazeReturn { x, near_miss, dp })
}

/// Where the k-impact orbit through x0 (pre-impact state) has its least
/// near miss: the state just before the impact that precedes it and which
/// maximum of x2 - x1 after that impact it is (1, 2, ...), the section
/// and the flight [`graze_return`] needs. None when the orbit has no near
/// miss.
pub(crate) fn near_miss_section(
    p: &Params,
    law: &ImpactLaw,
    x0: State,
    k: usize,
    rtol: f64,
) -> Option<(State, usize)> {
    /// Impacts so far at each maximum of x2 - x1, with its gap and its
    /// ordinal (1, 2, ...) in its flight.
    #[derive(Clone)]
    struct Maxima {
        impacts: usize,
        gap: f64,
        found: Vec<(usize, f64, usize)>,
    }
    impl Observer for Maxima {
        fn event(&mut self, e: &Event) {
            if e.kind == EventKind::Section {
                let nth = match self.found.last() {
                    Some(f) if f.0 == self.impacts => f.2 + 1,
                    _ => 1,
                };
                self.found
                    .push((self.impacts, self.gap - (e.x[2] - e.x[0]), nth));
            } else if e.kind.impact().is_some() {
                self.impacts += 1;
            }
        }
    }
    let cfg = config(rtol, Some(relative_rest(-1)));
    let mut sim = Simulator::new(Impacting::new(*p, *law), x0, cfg).ok()?;
    let mut seen = Maxima {
        impacts: 0,
        gap: law.gap,
        found: Vec::new(),
    };
    let t_max = 200.0 * p.fast_period() + 10.0;
    while seen.impacts <= k {
        sim.advance_to(sim.t() + p.fast_period(), &mut seen).ok()?;
        if sim.t() > t_max {
            return None;
        }
    }
    let (impacts, _, nth) = seen
        .found
        .iter()
        .filter(|f| (1..=k).contains(&f.0))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .copied()?;
    let j = impacts - 1;
    if j == 0 {
        return Some((x0, nth));
    }
    crate::analysis::impact::orbit::watched_return(p, law, x0, j, rtol, None)
        .ok()
        .map(|r| (r.x, nth))
}
