//! Bifurcation (orbit) diagrams: the long-run motion recorded on a section
//! at each value of one parameter, with attractor following.
//!
//! # How it works
//!
//! For each value the machine runs `transient` seconds, then records the
//! first `points` crossings of the chosen section: each impact (the state
//! just before it and the closing velocity w-), each upward crossing of
//! x1' = 0 (the body's turning point), or each stick onset. Without
//! following, every value starts from the same state (the machine at rest,
//! stuck to the belt) and the values run in parallel. Following, each value
//! starts where the previous one ended, so a branch is tracked until it
//! ends; sweeping both ways shows where the branches up and down differ
//! (hysteresis, coexisting attractors). A value whose section is not
//! crossed within the time limit records nothing and says so.

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{Machine, MachineParam, State};
use crate::sim::effects::Effects;
use crate::sim::{
    default_initial_state, Event, EventKind, Observer, SceneSimulator, Section, SimConfig,
    Tolerance,
};

use super::super::{AnalysisError, AnalysisOptions};

/// What a diagram records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum SectionKind {
    /// Each impact: the state just before it and the closing velocity.
    Impact,
    /// Each upward crossing of x1' = 0: the body's turning point.
    Poincare,
    /// Each onset of stick.
    Stick,
}

impl SectionKind {
    /// The name the CLI and the files spell it with.
    pub fn name(self) -> &'static str {
        match self {
            SectionKind::Impact => "impact",
            SectionKind::Poincare => "poincare",
            SectionKind::Stick => "stick",
        }
    }

    /// The kind of a [`SectionKind::name`].
    pub fn parse(s: &str) -> Option<Self> {
        [Self::Impact, Self::Poincare, Self::Stick]
            .into_iter()
            .find(|k| k.name() == s)
    }
}

/// Which way a following sweep went.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    Up,
    Down,
}

impl Direction {
    pub fn name(self) -> &'static str {
        match self {
            Direction::Up => "up",
            Direction::Down => "down",
        }
    }
}

/// What to sweep and record.
#[derive(Debug, Clone, PartialEq)]
pub struct DiagramSpec {
    pub param: MachineParam,
    /// The values, in sweep order.
    pub values: Vec<f64>,
    pub section: SectionKind,
    /// Seconds before recording.
    pub transient: f64,
    /// Section points recorded per value.
    pub points: usize,
    /// Start each value from the previous value's final state.
    pub follow: bool,
    /// Sweep up, then down (following).
    pub both_ways: bool,
}

/// One recorded section point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SectionPoint {
    pub t: f64,
    /// The mechanical state (before the impact, on the impact section).
    pub x: State,
    /// The closing velocity w- = x2' - x1' before an impact (impact section only).
    pub w_before: Option<f64>,
}

/// What one value gave.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DiagramColumn {
    pub value: f64,
    pub dir: Direction,
    pub points: Vec<SectionPoint>,
    /// The smallest k <= points / 2 with which the recorded points repeat
    /// (1e-4 of their size): a period-k motion on the section; None when
    /// they do not repeat within the record.
    pub period: Option<usize>,
    /// Why nothing or less than asked was recorded (None: all of it).
    pub note: Option<String>,
}

/// What a column's record shows on its section, for the diagram's class
/// band: a claim about the record only (Lyapunov exponents, not this, tell
/// chaos from a torus or a slow transient).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(tag = "kind", content = "k", rename_all = "snake_case")]
pub enum ColumnClass {
    /// The points repeat after k section crossings.
    Periodic(usize),
    /// The points do not repeat within the record.
    NoRepeat,
    /// The section was not crossed within the time limit.
    NoPoints,
}

impl ColumnClass {
    pub fn label(self) -> String {
        match self {
            ColumnClass::Periodic(1) => "period 1 on the section".into(),
            ColumnClass::Periodic(k) => format!("period {k} on the section"),
            ColumnClass::NoRepeat => "no repeat in the record".into(),
            ColumnClass::NoPoints => "no section point".into(),
        }
    }
}

impl DiagramColumn {
    pub fn class(&self) -> ColumnClass {
        match (self.points.is_empty(), self.period) {
            (true, _) => ColumnClass::NoPoints,
            (false, Some(k)) => ColumnClass::Periodic(k),
            (false, None) => ColumnClass::NoRepeat,
        }
    }
}

/// The sweep's time limit per value: transient plus 200 fastest periods per
/// point asked for (an impact every 200 periods is no impacting motion).
fn time_limit(m: &Machine, spec: &DiagramSpec) -> f64 {
    spec.transient + 200.0 * m.params.fast_period() * spec.points as f64
}

/// Refuses a spec that cannot give a diagram, before any work.
pub fn validate(m: &Machine, spec: &DiagramSpec) -> Result<(), AnalysisError> {
    let bad = |name, why: String| Err(AnalysisError::Setting { name, why });
    if spec.values.is_empty() {
        return bad("range", "gives no value to sweep".into());
    }
    if spec.points == 0 {
        return bad("points", "must be at least 1".into());
    }
    if spec.points > 100_000 || spec.values.len() > 100_000 {
        return bad(
            "points",
            "at most 100000 values and 100000 points per value".into(),
        );
    }
    if !(spec.transient.is_finite() && (0.0..=1e5).contains(&spec.transient)) {
        return bad(
            "transient",
            format!("must lie in [0, 1e5] s, got {}", spec.transient),
        );
    }
    if spec.section == SectionKind::Impact && m.impact.is_none() {
        return bad(
            "section",
            "`impact` records impacts, but impacts are off (give --impact-gap)".into(),
        );
    }
    if spec.both_ways && !spec.follow {
        return bad(
            "both-ways",
            "needs --follow: without it every value starts from the same state".into(),
        );
    }
    for &x in &spec.values {
        spec.param.with(m, x).map_err(|e| AnalysisError::Setting {
            name: "range",
            why: format!("{} = {x}: {e}", spec.param.name()),
        })?;
    }
    Ok(())
}

/// Records one section.
struct Recorder {
    kind: SectionKind,
    want: usize,
    points: Vec<SectionPoint>,
}

impl Observer for Recorder {
    fn event(&mut self, e: &Event) {
        if self.points.len() >= self.want {
            return;
        }
        let point = section_point(self.kind, e);
        self.points.extend(point);
    }
}

/// The point an event gives on section `kind`, if it is a crossing of it
/// (on the impact section the state just before the impact).
pub(super) fn section_point(kind: SectionKind, e: &Event) -> Option<SectionPoint> {
    match (kind, e.kind) {
        (SectionKind::Impact, k) => k.impact().map(|[u1, u2]| SectionPoint {
            t: e.t,
            x: [e.x[0], u1, e.x[2], u2],
            w_before: Some(u2 - u1),
        }),
        (SectionKind::Poincare, EventKind::Section) | (SectionKind::Stick, EventKind::Stick) => {
            Some(SectionPoint {
                t: e.t,
                x: e.x,
                w_before: None,
            })
        }
        _ => None,
    }
}

/// One value: the transient from `x0`, then the section points; returns the
/// column and the final state (the next value's start when following).
fn column(
    m: &Machine,
    value: f64,
    dir: Direction,
    x0: State,
    spec: &DiagramSpec,
    opts: &AnalysisOptions,
) -> Result<(DiagramColumn, State), AnalysisError> {
    let m = spec.param.with(m, value)?;
    let effects = Effects {
        impact: m.impact,
        ..Effects::default()
    };
    let cfg = SimConfig {
        tol: Tolerance::new(opts.sim_rtol.min(1e-8)),
        section: (spec.section == SectionKind::Poincare).then(Section::body_velocity_rising),
        ..SimConfig::default()
    };
    // A followed state may lie inside the new gap: start at rest then.
    let mut sim = SceneSimulator::new(m.params, effects, x0, cfg).or_else(|_| {
        SceneSimulator::new(m.params, effects, default_initial_state(m.params.v), cfg)
    })?;
    while sim.t() < spec.transient {
        opts.cancel.check()?;
        sim.advance_to((sim.t() + 1.0).min(spec.transient), &mut ())?;
    }
    let limit = time_limit(&m, spec);
    let mut rec = Recorder {
        kind: spec.section,
        want: spec.points,
        points: Vec::with_capacity(spec.points),
    };
    while rec.points.len() < spec.points && sim.t() < limit {
        opts.cancel.check()?;
        sim.advance_to((sim.t() + 1.0).min(limit), &mut rec)?;
    }
    let note = (rec.points.len() < spec.points).then(|| {
        format!(
            "{} of {} {} points within {:.0} s",
            rec.points.len(),
            spec.points,
            spec.section_name(),
            limit
        )
    });
    let period = period_of(&rec.points);
    Ok((
        DiagramColumn {
            value,
            dir,
            points: rec.points,
            period,
            note,
        },
        sim.state(),
    ))
}

impl DiagramSpec {
    fn section_name(&self) -> &'static str {
        match self.section {
            SectionKind::Impact => "impact",
            SectionKind::Poincare => "turning-point",
            SectionKind::Stick => "stick-onset",
        }
    }
}

/// The smallest k <= n/2 with which the last points repeat the ones k
/// before them (every point of the second half, to 1e-4 of its size).
pub fn period_of(points: &[SectionPoint]) -> Option<usize> {
    let n = points.len();
    let scale = |x: &State| 1e-3 + x.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    (1..=n / 2).find(|&k| {
        (n - n / 2..n).all(|i| {
            let (a, b) = (points[i - k].x, points[i].x);
            (0..4).map(|j| (a[j] - b[j]).abs()).fold(0.0, f64::max) < 1e-4 * scale(&b)
        })
    })
}

/// The whole diagram: columns in sweep order (up, then down when both
/// ways). Progress (one unit per column) and cancel go through
/// `opts.cancel`.
pub fn diagram(
    m: &Machine,
    spec: &DiagramSpec,
    opts: &AnalysisOptions,
) -> Result<Vec<DiagramColumn>, AnalysisError> {
    diagram_each(m, spec, opts, &|_| {})
}

/// As [`diagram`], handing each column to `each` as soon as it is made
/// (after it is counted in the progress), so a diagram can be shown as it
/// fills in (the app's Diagram tab); without following, the columns come
/// in the order they finish.
pub fn diagram_each(
    m: &Machine,
    spec: &DiagramSpec,
    opts: &AnalysisOptions,
    each: &(dyn Fn(&DiagramColumn) + Sync),
) -> Result<Vec<DiagramColumn>, AnalysisError> {
    validate(m, spec)?;
    let start = default_initial_state(m.params.v);
    let total = spec.values.len() * if spec.both_ways { 2 } else { 1 };
    let job = &opts.cancel;
    job.start(total);
    if !spec.follow {
        return spec
            .values
            .par_iter()
            .map(|&x| {
                let c = column(m, x, Direction::Up, start, spec, opts).map(|(c, _)| c);
                job.advance();
                if let Ok(c) = &c {
                    each(c);
                }
                c
            })
            .collect();
    }
    let mut out = Vec::with_capacity(total);
    let mut x = start;
    let down: Vec<f64> = spec.values.iter().rev().copied().collect();
    let sweeps: Vec<(Direction, &[f64])> = if spec.both_ways {
        vec![(Direction::Up, &spec.values), (Direction::Down, &down)]
    } else {
        vec![(Direction::Up, &spec.values)]
    };
    for (dir, values) in sweeps {
        for &v in values {
            let (c, end) = column(m, v, dir, x, spec, opts)?;
            x = end;
            job.advance();
            each(&c);
            out.push(c);
        }
    }
    Ok(out)
}
