//! Coexisting attractors and their basins: a seeded sample of initial
//! states ([`StartBox`]) run to their attractors ([`settle`]), grouped by
//! recurrence on the section, each group named and measured.
//!
//! # How starts are grouped
//!
//! Two starts share an attractor when one's section points lie within
//! [`MATCH_TOL`] (relative) of the other's recurrent set: two cycles of the
//! same number of section points per period whose points match one to one
//! in any phase; two rests at the same state; or two clouds (starts that
//! did not repeat) whose points lie, at the median, within four typical
//! point spacings of each other's. Starts are compared in index order with
//! the first start of each group, so the grouping depends on the sample
//! only, not on the thread order. A cloud group is then named by its
//! Lyapunov spectrum: chaotic (lambda1 > 0 beyond its spread), quasi-periodic
//! (lambda1 and lambda2 both 0), or else `transient`: still settling when
//! its budget ran out. Every start that did not settle is counted in one
//! `transient` entry, so the fractions always sum to 1.

use std::ops::Range;

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{Machine, State};
use crate::sim::effects::{BodyStriker, Impacting};

use super::diagram::SectionKind;
use super::lyapunov::{spectrum_from, Exponent, LyapunovSettings, LyapunovSpectrum};
use super::settle::{distance, scale, settle_start, SettleBudget, Settled, StartOutcome};
use super::start_box::StartBox;
use super::windows::two_windows;
use crate::analysis::evidence::{aperiodic_verdict, Aperiodic};
use crate::analysis::{AnalysisError, AnalysisOptions};

/// Relative distance within which two section points are one.
pub const MATCH_TOL: f64 = 1e-3;

/// What a basin study samples and how long each start may run.
#[derive(Debug, Clone, PartialEq)]
pub struct BasinSpec {
    /// Starts in the sample.
    pub starts: usize,
    pub seed: u64,
    /// Half-widths of the box around the equilibrium (x1, x1', x2, x2').
    pub half: State,
    pub section: SectionKind,
    pub budget: SettleBudget,
    /// Seconds the exponents of each attractor are counted over.
    pub lyapunov_time: f64,
}

/// What kind of attractor a group of starts reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum AttractorClass {
    /// A cycle: the section points repeat.
    Periodic,
    /// No repeat, a positive largest exponent.
    Chaotic,
    /// No repeat, the two largest exponents 0.
    QuasiPeriodic,
    /// No repeat and neither: still settling when the budget ran out.
    Transient,
    /// At rest at the slipping equilibrium.
    Equilibrium,
    /// At rest elsewhere (the striker resting on the body).
    Rest,
}

impl AttractorClass {
    pub fn name(self) -> &'static str {
        match self {
            Self::Periodic => "periodic",
            Self::Chaotic => "chaotic",
            Self::QuasiPeriodic => "quasi-periodic",
            Self::Transient => "transient",
            Self::Equilibrium => "equilibrium",
            Self::Rest => "rest",
        }
    }
}

/// One attractor found, with its basin's share of the sample.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BasinAttractor {
    /// 1, 2, ... in the order of the first start that reached it.
    pub id: usize,
    pub class: AttractorClass,
    /// The section its recurrence was found on.
    pub section: Option<SectionKind>,
    /// Seconds per period (periodic only).
    pub period: Option<f64>,
    /// Section points per period (periodic only).
    pub section_points: Option<usize>,
    pub impacts_per_period: Option<usize>,
    /// Closing velocities w- of one period's impacts (m/s).
    pub w_before: Vec<f64>,
    /// Largest Lyapunov exponent (1/s; for a rest at the equilibrium the
    /// largest real part of its eigenvalues).
    pub lambda1: Option<Exponent>,
    /// Its spread over the last quarter of the count.
    pub lambda1_spread: Option<f64>,
    /// Seconds the exponent was counted over (None: an eigenvalue).
    pub window: Option<f64>,
    /// Whether the exponent fits the class (a cycle's at 0, an
    /// equilibrium's negative, chaos's positive).
    pub consistent: bool,
    /// Why there is no exponent, or what the entry means.
    pub note: Option<String>,
    /// Starts of the sample that reached it, and their share.
    pub starts: usize,
    pub fraction: f64,
    /// The first start that reached it (a start in its basin).
    pub example_start: State,
    /// A state on it.
    pub state: State,
}

/// The attractors and which one each start reached.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BasinReport {
    pub start_box: StartBox,
    pub attractors: Vec<BasinAttractor>,
    /// Per outcome (in the order given), the id of its attractor.
    pub assignment: Vec<usize>,
}

/// Refuses a spec that cannot give basins, before any work; the box.
pub fn validate_basins(m: &Machine, spec: &BasinSpec) -> Result<StartBox, AnalysisError> {
    let bad = |name, why: String| Err(AnalysisError::Setting { name, why });
    if spec.starts == 0 || spec.starts > 1_000_000 {
        return bad(
            "starts",
            format!("must lie in 1..=1000000, got {}", spec.starts),
        );
    }
    let b = &spec.budget;
    if !(b.transient.is_finite() && b.transient >= 0.0) {
        return bad(
            "transient",
            format!("must be finite and >= 0 s, got {}", b.transient),
        );
    }
    if !(b.time.is_finite() && b.time > b.transient && b.time <= 1e6) {
        return bad(
            "budget",
            format!(
                "must exceed the transient ({} s) and be at most 1e6 s, got {}",
                b.transient, b.time
            ),
        );
    }
    if b.points == 0 {
        return bad("max-points", "must be at least 1".into());
    }
    if spec.section == SectionKind::Impact && m.impact.is_none() {
        return bad(
            "section",
            "`impact` records impacts, but impacts are off (give --impact-gap)".into(),
        );
    }
    m.validate()?;
    StartBox::around(m, spec.half)
}

/// Runs the states `states` (index offset `first`) to their attractors in
/// parallel; `None` entries (not admissible) stay `None`. Progress
/// (one unit per state) and cancel go through `opts.cancel`.
pub fn run_states(
    m: &Machine,
    spec: &BasinSpec,
    states: &[Option<State>],
    first: usize,
    opts: &AnalysisOptions,
) -> Result<Vec<Option<StartOutcome>>, AnalysisError> {
    let job = &opts.cancel;
    job.start(states.len());
    states
        .par_iter()
        .enumerate()
        .map(|(i, x)| {
            let r = x
                .map(|x| settle_start(m, first + i, x, spec.section, &spec.budget, opts))
                .transpose();
            job.advance();
            r
        })
        .collect()
}

/// The sample's starts `range` run to their attractors.
pub fn run_starts(
    m: &Machine,
    spec: &BasinSpec,
    b: &StartBox,
    range: Range<usize>,
    opts: &AnalysisOptions,
) -> Result<Vec<StartOutcome>, AnalysisError> {
    let first = range.start;
    let states: Vec<Option<State>> = range.map(|i| b.start(m, spec.seed, i)).collect();
    if states.iter().any(Option::is_none) {
        return Err(AnalysisError::Setting {
            name: "box",
            why: "too little of the box has the striker within the gap to sample it".into(),
        });
    }
    Ok(run_states(m, spec, &states, first, opts)?
        .into_iter()
        .flatten()
        .collect())
}

/// Whether two outcomes reached the same attractor (see the module docs).
pub fn same_attractor(a: &Settled, b: &Settled) -> bool {
    match (a, b) {
        (
            Settled::Cycle {
                section: sa,
                points: pa,
                ..
            },
            Settled::Cycle {
                section: sb,
                points: pb,
                ..
            },
        ) => sa == sb && pa.len() == pb.len() && covers(pa, pb) && covers(pb, pa),
        (Settled::Rest { x: a }, Settled::Rest { x: b }) => {
            distance(a, b) < MATCH_TOL * scale(a).max(scale(b))
        }
        (
            Settled::Cloud {
                section: sa,
                points: pa,
            },
            Settled::Cloud {
                section: sb,
                points: pb,
            },
        ) => sa == sb && overlaps(pa, pb) && overlaps(pb, pa),
        _ => false,
    }
}

/// Every point of `b` within [`MATCH_TOL`] of a point of `a`.
fn covers(a: &[State], b: &[State]) -> bool {
    b.iter().all(|y| {
        a.iter()
            .any(|x| distance(x, y) < MATCH_TOL * scale(x).max(scale(y)))
    })
}

/// The median of a list (0 for none).
fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// The median distance of `b`'s points to `a` is within four median
/// nearest-neighbour spacings of `a` (plus [`MATCH_TOL`] of their size).
fn overlaps(a: &[State], b: &[State]) -> bool {
    if a.len() < 2 || b.is_empty() {
        return false;
    }
    let nearest = |y: &State, skip: Option<usize>| {
        a.iter()
            .enumerate()
            .filter(|(i, _)| Some(*i) != skip)
            .map(|(_, x)| distance(x, y))
            .fold(f64::INFINITY, f64::min)
    };
    let spacing = median(
        a.iter()
            .enumerate()
            .map(|(i, x)| nearest(x, Some(i)))
            .collect(),
    );
    let size = a.iter().map(scale).fold(0.0, f64::max);
    median(b.iter().map(|y| nearest(y, None)).collect()) <= 4.0 * spacing + MATCH_TOL * size
}

/// Groups the outcomes (the first `counted` are the sample, the rest extra
/// starts such as a slice's) and names and measures each attractor.
pub fn group_outcomes(
    m: &Machine,
    spec: &BasinSpec,
    start_box: StartBox,
    outcomes: &[StartOutcome],
    counted: usize,
    opts: &AnalysisOptions,
) -> Result<BasinReport, AnalysisError> {
    // Representatives (outcome indices) and each outcome's group.
    let mut reps: Vec<usize> = Vec::new();
    let mut group = Vec::with_capacity(outcomes.len());
    for (i, o) in outcomes.iter().enumerate() {
        let g = reps.iter().position(|&r| {
            let a = &outcomes[r].settled;
            // A belt at rest holds every start where it stops: one set.
            let stuck = m.params.v <= 0.0
                && matches!(
                    (a, &o.settled),
                    (Settled::Rest { .. }, Settled::Rest { .. })
                );
            stuck || same_attractor(a, &o.settled)
        });
        group.push(g.unwrap_or_else(|| {
            reps.push(i);
            reps.len() - 1
        }));
    }
    let named: Vec<Named> = reps
        .par_iter()
        .map(|&r| name_group(m, spec, &outcomes[r], opts))
        .collect::<Result<_, _>>()?;
    // Ids: the attractors in order, then one entry for every transient.
    let mut ids = vec![0; reps.len()];
    let mut next = 1;
    for (g, n) in named.iter().enumerate() {
        if n.class != AttractorClass::Transient {
            ids[g] = next;
            next += 1;
        }
    }
    let transient_id = next;
    for (g, n) in named.iter().enumerate() {
        if n.class == AttractorClass::Transient {
            ids[g] = transient_id;
        }
    }
    let assignment: Vec<usize> = group.iter().map(|&g| ids[g]).collect();
    let mut attractors = Vec::new();
    for id in 1..=transient_id {
        let Some(g) = ids.iter().position(|&x| x == id) else {
            continue;
        };
        let n = &named[g];
        let starts = assignment[..counted.min(outcomes.len())]
            .iter()
            .filter(|&&a| a == id)
            .count();
        let rep = &outcomes[reps[g]];
        let mut a = n.attractor.clone();
        a.id = id;
        a.starts = starts;
        a.fraction = starts as f64 / counted.max(1) as f64;
        a.example_start = rep.x0;
        if n.class == AttractorClass::Transient {
            a.note = Some(format!(
                "{starts} starts did not settle within the budget ({} s or {} section points \
                 a start): a longer transient, or an orbit of more than {} section points \
                 per period",
                spec.budget.time,
                spec.budget.points,
                super::settle::MAX_PERIOD
            ));
        }
        attractors.push(a);
    }
    Ok(BasinReport {
        start_box,
        attractors,
        assignment,
    })
}

/// A group's class and measurements (id and counts filled in later).
struct Named {
    class: AttractorClass,
    attractor: BasinAttractor,
}

/// The exponents over `spec.lyapunov_time` from a state on the attractor.
fn exponents(
    m: &Machine,
    spec: &BasinSpec,
    x: State,
    opts: &AnalysisOptions,
) -> Result<LyapunovSpectrum, AnalysisError> {
    let settings = LyapunovSettings {
        transient: 0.05 * spec.lyapunov_time,
        time: spec.lyapunov_time,
        rtol: 1e-9,
        ..LyapunovSettings::default()
    };
    match m.impact {
        Some(law) => spectrum_from(Impacting::new(m.params, law), x, &settings, opts),
        None => spectrum_from(BodyStriker::new(m.params), x, &settings, opts),
    }
}

fn name_group(
    m: &Machine,
    spec: &BasinSpec,
    rep: &StartOutcome,
    opts: &AnalysisOptions,
) -> Result<Named, AnalysisError> {
    let mut a = BasinAttractor {
        id: 0,
        class: AttractorClass::Transient,
        section: None,
        period: None,
        section_points: None,
        impacts_per_period: None,
        w_before: vec![],
        lambda1: None,
        lambda1_spread: None,
        window: None,
        consistent: true,
        note: None,
        starts: 0,
        fraction: 0.0,
        example_start: rep.x0,
        state: rep.end,
    };
    let measured = |a: &mut BasinAttractor| -> Result<Option<LyapunovSpectrum>, AnalysisError> {
        match exponents(m, spec, rep.end, opts) {
            Ok(s) => {
                a.lambda1 = Some(s.exponents[0]);
                a.lambda1_spread = Some(s.spread[0]);
                Ok(Some(s))
            }
            Err(AnalysisError::Cancelled) => Err(AnalysisError::Cancelled),
            Err(e) => {
                a.note = Some(format!("no exponents: {e}"));
                Ok(None)
            }
        }
    };
    match &rep.settled {
        Settled::Cycle {
            section,
            points,
            period,
            impacts,
            w,
        } => {
            a.class = AttractorClass::Periodic;
            a.section = Some(*section);
            a.period = Some(*period);
            a.section_points = Some(points.len());
            a.impacts_per_period = Some(*impacts);
            a.w_before = w.clone();
            a.state = points[0];
            if let Some(s) = measured(&mut a)? {
                a.window = Some(s.time);
                // A cycle has one exponent at 0 (along the flow): a clearly
                // negative or positive largest one says the recurrence was
                // a passing return, not the attractor.
                let (l1, spread) = (s.exponents[0].value(), s.spread[0]);
                if l1.abs() > (3.0 * spread).max(0.01) {
                    a.class = AttractorClass::Transient;
                    a.note = Some(format!(
                        "the section repeated with period {period:.4} s, but lambda1 = {l1:+.4} /s is not 0: not a cycle"
                    ));
                }
            }
        }
        Settled::Rest { x } => {
            a.state = *x;
            let (class, lambda1, note) = rest_class(m, x);
            a.class = class;
            a.lambda1 = lambda1.map(Exponent::Finite);
            a.lambda1_spread = lambda1.map(|_| 0.0);
            a.note = note;
        }
        Settled::Cloud { section, points } => {
            a.section = Some(*section);
            if let Some(s) = measured(&mut a)? {
                let v = aperiodic_verdict(two_windows(&s), points);
                a.class = match v.class {
                    Aperiodic::Chaotic => AttractorClass::Chaotic,
                    Aperiodic::QuasiPeriodic => AttractorClass::QuasiPeriodic,
                    Aperiodic::Transient => AttractorClass::Transient,
                };
                a.window = Some(v.windows.long.time);
                if a.note.is_none() {
                    a.note = v.unconfirmed;
                }
            }
        }
    }
    a.consistent = fits(&a);
    Ok(Named {
        class: a.class,
        attractor: a,
    })
}

/// What a rest is: the stable slipping equilibrium (its eigenvalues),
/// the rest held in contact (striker on the anvil, the eigenvalues of the
/// two masses moving as one), or the body stuck to a belt at rest (v = 0:
/// every position the static friction holds, one set of rests).
fn rest_class(m: &Machine, x: &State) -> (AttractorClass, Option<f64>, Option<String>) {
    if m.params.v <= 0.0 {
        return (
            AttractorClass::Rest,
            None,
            Some(
                "stuck to the belt at rest (v = 0): a continuum of rest states, one attractor"
                    .into(),
            ),
        );
    }
    let touching = m
        .impact
        .is_some_and(|law| x[2] - x[0] >= law.gap - MATCH_TOL * scale(x));
    if touching {
        let held = crate::analysis::equilibria::contact_held_max_real(&m.params);
        return match held {
            Some(l) if l < 0.0 => (
                AttractorClass::Equilibrium,
                Some(l),
                Some("held in contact: striker and body at rest together (the eigenvalue is the contact-held state's)".into()),
            ),
            _ => (
                AttractorClass::Rest,
                held,
                Some("at rest held in contact, though the contact-held state is not stable".into()),
            ),
        };
    }
    let eq = crate::analysis::equilibrium(&m.params).ok();
    match eq.filter(|e| distance(&e.x, x) < MATCH_TOL * scale(x)) {
        Some(e) => (
            AttractorClass::Equilibrium,
            e.eigenvalues.first().map(|l| l.re),
            None,
        ),
        None => (
            AttractorClass::Rest,
            None,
            Some("at rest off the slipping equilibrium".into()),
        ),
    }
}

/// Whether an attractor's exponent fits its class: an equilibrium's
/// largest eigenvalue negative, a cycle's lambda1 at 0, chaos's positive,
/// a torus's at 0.
fn fits(a: &BasinAttractor) -> bool {
    let l = a.lambda1.map(|e| e.value());
    let spread = a.lambda1_spread.unwrap_or(0.0);
    let zero = |l: f64| l.abs() <= (3.0 * spread).max(0.01);
    match a.class {
        AttractorClass::Equilibrium => l.is_none_or(|l| l < 0.0),
        AttractorClass::Periodic => l.is_none_or(zero),
        AttractorClass::QuasiPeriodic => l.is_none_or(zero),
        AttractorClass::Chaotic => l.is_some_and(|l| l > 3.0 * spread),
        AttractorClass::Transient | AttractorClass::Rest => true,
    }
}

/// The whole study: the sample run and grouped.
pub fn basins(
    m: &Machine,
    spec: &BasinSpec,
    opts: &AnalysisOptions,
) -> Result<(BasinReport, Vec<StartOutcome>), AnalysisError> {
    let b = validate_basins(m, spec)?;
    let outcomes = run_starts(m, spec, &b, 0..spec.starts, opts)?;
    let report = group_outcomes(m, spec, b, &outcomes, spec.starts, opts)?;
    Ok((report, outcomes))
}
