//! An impacting cell of the warm and adaptive maps started from a
//! neighbour's attractor as well as from rest (issue 16): the states the
//! neighbours' runs from rest ended in (on their attractors, one per class
//! the neighbours show) are run here to their attractors by recurrence on
//! the impact section (as `basins` runs its starts). Where one lands on
//! another attractor than the run from rest (another number of impacts per period, a period over 1% apart, or
//! one of them at rest) the cell holds two attractors: it is `coexisting`,
//! both in its detail, as `map --starts K` names such a cell. A start that
//! does not settle within its budget says nothing.

use crate::model::{Machine, Params, State};
use crate::sim::effects::ImpactLaw;

use super::impacting::classify_impacting_with;
use crate::analysis::impact::attractor::ImpactRegime;
use crate::analysis::{
    settle_start, AnalysisError, AnalysisOptions, Classification, Regime, SectionKind,
    SettleBudget, Settled,
};

/// How long the neighbour's start may run: it starts on (or near) an
/// attractor, so a short transient; a long orbit (17 impacts, 6 s) still
/// repeats many times within the time.
const SEED_BUDGET: SettleBudget = SettleBudget {
    transient: 20.0,
    time: 300.0,
    points: 4000,
};

/// Periods this far apart (relative) are different orbits.
const PERIOD_TOL: f64 = 1e-2;

/// What an attractor is, as far as telling two apart goes.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// A periodic orbit: its period (s) and impacts per period.
    Orbit { period: f64, impacts: usize },
    /// At rest (the equilibrium, or the striker resting on the body).
    Rest,
}

impl Kind {
    fn differs(self, other: Kind) -> bool {
        match (self, other) {
            (
                Kind::Orbit { period, impacts },
                Kind::Orbit {
                    period: q,
                    impacts: k,
                },
            ) => impacts != k || (period - q).abs() > PERIOD_TOL * period.max(q),
            (a, b) => a != b,
        }
    }

    fn text(self) -> String {
        match self {
            Kind::Orbit { period, impacts } => format!(
                "periodic {period:.4} s {impacts} impact{}",
                if impacts == 1 { "" } else { "s" }
            ),
            Kind::Rest => "at rest".into(),
        }
    }
}

/// The run from rest's attractor, where it is one [`Kind`] names.
fn from_rest(regime: &ImpactRegime, c: &Classification) -> Option<Kind> {
    match regime {
        ImpactRegime::Periodic { orbit, .. } if orbit.stable => Some(Kind::Orbit {
            period: orbit.period,
            impacts: orbit.impacts,
        }),
        ImpactRegime::NoImpacts if c.regime == Regime::I => Some(Kind::Rest),
        ImpactRegime::ContactHeld => Some(Kind::Rest),
        _ => None,
    }
}

/// The attractor a start settled on, where one [`Kind`] names.
fn settled(s: &Settled) -> Option<Kind> {
    match s {
        Settled::Cycle {
            section: SectionKind::Impact,
            period,
            impacts,
            ..
        } if *impacts > 0 => Some(Kind::Orbit {
            period: *period,
            impacts: *impacts,
        }),
        Settled::Rest { .. } => Some(Kind::Rest),
        _ => None,
    }
}

/// Classifies `p` with impacts from rest and from each of `seeds`, the
/// neighbours' attractor states (see the module docs); also the state the
/// run from rest ended in, the seed of this cell's own neighbours.
pub(crate) fn classify_impacting_seeded(
    p: &Params,
    law: &ImpactLaw,
    opts: &AnalysisOptions,
    seeds: &[State],
) -> Result<(Classification, State), AnalysisError> {
    let (c, regime, end) = classify_impacting_with(p, law, opts)?;
    let Some(rest) = from_rest(&regime, &c) else {
        return Ok((c, end));
    };
    let m = Machine::new(*p, Some(*law));
    let mut others: Vec<Kind> = Vec::new();
    // A seed past the striker (the neighbour's motion reaches further)
    // cannot start here.
    for &x in seeds.iter().filter(|x| x[2] - x[0] <= law.gap) {
        let k = match settle_start(&m, 0, x, SectionKind::Impact, &SEED_BUDGET, opts) {
            Ok(o) => settled(&o.settled),
            Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
            Err(_) => None,
        };
        if let Some(k) = k.filter(|k| k.differs(rest) && others.iter().all(|o| k.differs(*o))) {
            others.push(k);
        }
    }
    if others.is_empty() {
        return Ok((c, end));
    }
    let found: Vec<String> = others.iter().map(|k| k.text()).collect();
    Ok((
        Classification {
            regime: Regime::Other,
            detail: format!(
                "coexisting: {} (from rest; {}) | {} (from a neighbour's attractor)",
                rest.text(),
                c.regime,
                found.join(" | ")
            ),
            ..c
        },
        end,
    ))
}
