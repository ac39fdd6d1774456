//! Brute-force regime maps over a (v, mu) grid, in parallel: every cell
//! classified from the stuck start. [`refined_map`](crate::analysis::refined_map)
//! computes the same grid adaptively and with warm starts.

use std::ops::Range;

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{MapExtent, Params};
use crate::table::{csv_text, header_line, num, opt, Shown};

use crate::analysis::classify::classify;
use crate::analysis::{
    AnalysisError, AnalysisOptions, Classification, Evidence, Regime, WindowEstimate,
};

/// Most cells one map run holds in memory (1024 x 1024, about 200 MB with
/// the CSV); larger maps are computed as tiles of mu rows and merged.
pub const MAX_MAP_CELLS: usize = 1024 * 1024;

/// Checks the axes of `grid` and a row range `rows` (of mu indices) within them.
pub(crate) fn validate_rows(grid: &MapExtent, rows: &Range<usize>) -> Result<(), AnalysisError> {
    validate(grid)?;
    let cells = grid.v.2.saturating_mul(rows.len());
    if cells > MAX_MAP_CELLS {
        return Err(AnalysisError::Setting {
            name: "grid",
            why: format!(
                "{cells} cells in one run is more than {MAX_MAP_CELLS}; split the map with tiles"
            ),
        });
    }
    if rows.start >= rows.end || rows.end > grid.mu.2 {
        return Err(AnalysisError::Setting {
            name: "rows",
            why: format!(
                "row range {}..{} is empty or outside the {} mu rows",
                rows.start, rows.end, grid.mu.2
            ),
        });
    }
    Ok(())
}

fn validate(grid: &MapExtent) -> Result<(), AnalysisError> {
    for (name, (a, b, n)) in [("v", grid.v), ("mu", grid.mu)] {
        if !a.is_finite() || !b.is_finite() || n == 0 || n > 100_000 {
            return Err(AnalysisError::Setting {
                name,
                why: format!("axis needs finite ends and 1..=100000 points, got {a}:{b}:{n}"),
            });
        }
    }
    Ok(())
}

/// One line of a map's CSV; adaptive maps add `computed`.
#[derive(Serialize, Default)]
struct MapRow {
    v: Shown<f64>,
    mu: Shown<f64>,
    regime: &'static str,
    period: Option<Shown<f64>>,
    min_y: Shown<f64>,
    stick_fraction: Shown<f64>,
    /// The kind of `other` (chaotic, transient, quasi-periodic, period-k,
    /// coexisting, ...), or an impacting orbit's impacts per period; empty
    /// where the regime says it all.
    detail: String,
    /// The evidence the class rests on ([`Evidence`]), as numbers: empty
    /// where the classifier measured none.
    impacts_per_period: Option<usize>,
    max_multiplier: Option<Shown<f64>>,
    residual: Option<Shown<f64>>,
    settle_time: Option<Shown<f64>>,
    evidence_lambda1: Option<Shown<f64>>,
    evidence_lambda1_spread: Option<Shown<f64>>,
    evidence_lambda2: Option<Shown<f64>>,
    evidence_window: Option<Shown<f64>>,
    consistent: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    computed: Option<bool>,
}

/// Columns of a map's CSV from `impacts_per_period` to `consistent`.
pub const MAP_EVIDENCE_COLUMNS: usize = 9;

/// The header line of a brute-force map's CSV (without its newline).
pub fn map_header() -> String {
    header_line::<MapRow>().trim_end().to_string()
}

/// A map as CSV text, one line per cell, with the header if `header`;
/// with `computed`, the column of that name (the CLI's `map` and the
/// app's export write this).
pub fn map_csv(cells: &[MapCell], computed: Option<&[bool]>, header: bool) -> String {
    let rows = cells.iter().enumerate().map(|(k, c)| MapRow {
        v: num(c.v),
        mu: num(c.mu),
        regime: c.regime.as_str(),
        period: opt(c.period),
        min_y: num(c.min_y),
        stick_fraction: num(c.stick_fraction),
        detail: c.kind(),
        impacts_per_period: c.evidence.as_ref().and_then(|e| e.impacts_per_period),
        max_multiplier: c.evidence.as_ref().and_then(|e| opt(e.max_multiplier)),
        residual: c.evidence.as_ref().and_then(|e| opt(e.residual)),
        settle_time: c
            .evidence
            .as_ref()
            .and_then(|e| opt(e.approach.map(|a| a.settle_time))),
        evidence_lambda1: long(c, |w| w.exponents[0]),
        evidence_lambda1_spread: long(c, |w| Some(w.spread[0])),
        evidence_lambda2: long(c, |w| w.exponents[1]),
        evidence_window: long(c, |w| Some(w.time)),
        consistent: c.evidence.as_ref().map(|e| e.consistent),
        computed: computed.map(|comp| comp.get(k).copied().unwrap_or(true)),
    });
    csv_text(rows, header)
}

/// A figure of the longer exponent window of a cell's evidence.
fn long(c: &MapCell, f: impl Fn(&WindowEstimate) -> Option<f64>) -> Option<Shown<f64>> {
    let w = c.evidence.as_ref()?.exponents?.long;
    opt(f(&w))
}

/// One cell of a map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapCell {
    pub v: f64,
    pub mu: f64,
    pub regime: Regime,
    /// What the classifier saw ("stick-slip cycle", "period-2",
    /// "coexisting: ...", "equilibrium", or why the analysis failed).
    pub detail: String,
    pub period: Option<f64>,
    pub min_y: f64,
    pub stick_fraction: f64,
    /// What the class rests on (None for a failed cell).
    pub evidence: Option<Evidence>,
}

impl MapCell {
    /// The cell at (v, mu) from a classification, or a failed one
    /// (`Regime::Other`, NaN figures, the reason in `detail`).
    pub(crate) fn from_result(v: f64, mu: f64, c: Result<Classification, AnalysisError>) -> Self {
        match c {
            Ok(c) => MapCell {
                v,
                mu,
                regime: c.regime,
                detail: c.detail,
                period: c.period,
                min_y: c.min_y,
                stick_fraction: c.stick_fraction,
                evidence: c.evidence,
            },
            Err(e) => MapCell {
                v,
                mu,
                regime: Regime::Other,
                detail: format!("analysis failed: {e}"),
                period: None,
                min_y: f64::NAN,
                stick_fraction: f64::NAN,
                evidence: None,
            },
        }
    }

    /// The short kind the CSV's `detail` column gives: the class of an
    /// `Other` cell, the impacts per period of an impacting orbit ("9
    /// impacts per period"), else nothing.
    pub fn kind(&self) -> String {
        match self.regime {
            // Both attractors, where the detail has no comma to split a CSV line.
            Regime::Other if self.class() == MapClass::Coexisting && !self.detail.contains(',') => {
                self.detail.clone()
            }
            Regime::Other => self.class().label(),
            Regime::Impact1 | Regime::Impact2 | Regime::ImpactMany => {
                match self.evidence.as_ref().and_then(|e| e.impacts_per_period) {
                    Some(k) => format!("{k} impact{} per period", if k == 1 { "" } else { "s" }),
                    None => self
                        .detail
                        .split(", ")
                        .find(|s| s.ends_with("per period"))
                        .unwrap_or_default()
                        .to_string(),
                }
            }
            _ => String::new(),
        }
    }

    /// The class the map shows for this cell (its colour and legend entry).
    pub fn class(&self) -> MapClass {
        MapClass::of(self.regime, &self.detail)
    }

    /// Whether two cells show the same class on a map: the regime, and for
    /// `Other` also its kind (period-k, quasi-periodic, coexisting, ...).
    pub fn same_class(&self, other: &MapCell) -> bool {
        self.regime == other.regime && (self.regime != Regime::Other || self.detail == other.detail)
    }
}

/// What a map cell shows: its regime, and for [`Regime::Other`] the kind
/// of behaviour the classifier saw (the legend lists [`MapClass::all`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MapClass {
    /// A regime of its own (every one but `Other`), or `Other` when the
    /// detail names none of the kinds below.
    Regime(Regime),
    /// A periodic orbit that returns after k > 1 section crossings.
    PeriodK,
    /// No period found and the two largest Lyapunov exponents 0 (with
    /// impacts), or no period found (without: quasi-periodic or chaotic).
    QuasiPeriodic,
    /// With impacts: a positive largest Lyapunov exponent, no orbit.
    Chaotic,
    /// With impacts: no orbit and no chaos yet: still settling when the
    /// time limit ended.
    Transient,
    /// A stable equilibrium and a stable cycle, both reached.
    Coexisting,
    /// A slip cycle that crosses y = 0 without sticking.
    SlipCrossing,
    /// The belt at rest: stuck.
    Stuck,
    /// With impacts: chattering with contacts that never repeat (no
    /// exponents exist through summed chattering).
    IrregularImpacting,
    /// With impacts: no impact after the transient, striker resting on
    /// the body.
    ContactHeld,
    /// The analysis failed there (the detail says why).
    Failed,
}

/// Every regime, in legend order (the impacting ones included).
fn regimes() -> impl Iterator<Item = Regime> {
    Regime::ALL.into_iter()
}

impl MapClass {
    /// The class of a classifier's (regime, detail).
    pub fn of(regime: Regime, detail: &str) -> Self {
        if regime != Regime::Other {
            return MapClass::Regime(regime);
        }
        let kinds = [
            ("period-", MapClass::PeriodK),
            ("quasi-periodic", MapClass::QuasiPeriodic),
            ("chaotic", MapClass::Chaotic),
            ("transient", MapClass::Transient),
            ("coexisting", MapClass::Coexisting),
            ("slip cycle crossing", MapClass::SlipCrossing),
            ("stuck", MapClass::Stuck),
            ("irregular impacting", MapClass::IrregularImpacting),
            ("contact held", MapClass::ContactHeld),
            ("analysis failed", MapClass::Failed),
        ];
        kinds
            .into_iter()
            .find(|(prefix, _)| detail.starts_with(prefix))
            .map_or(MapClass::Regime(Regime::Other), |(_, c)| c)
    }

    /// Every class a map can show, in legend order: the regimes, then the
    /// kinds of `Other`, then `Other` itself.
    pub fn all() -> Vec<MapClass> {
        regimes()
            .filter(|r| *r != Regime::Other)
            .map(MapClass::Regime)
            .chain([
                MapClass::PeriodK,
                MapClass::QuasiPeriodic,
                MapClass::Chaotic,
                MapClass::Transient,
                MapClass::Coexisting,
                MapClass::SlipCrossing,
                MapClass::Stuck,
                MapClass::IrregularImpacting,
                MapClass::ContactHeld,
                MapClass::Failed,
                MapClass::Regime(Regime::Other),
            ])
            .collect()
    }

    /// The legend's name.
    pub fn label(self) -> String {
        match self {
            MapClass::Regime(Regime::I) => "I equilibrium".into(),
            MapClass::Regime(Regime::II) => "II slip".into(),
            MapClass::Regime(Regime::III) => "III stick-slip".into(),
            MapClass::Regime(Regime::IV) => "IV stick-slip, y < 0".into(),
            MapClass::Regime(r) => r.as_str().into(),
            MapClass::PeriodK => "period-k".into(),
            MapClass::QuasiPeriodic => "quasi-periodic".into(),
            MapClass::Chaotic => "chaotic".into(),
            MapClass::Transient => "transient".into(),
            MapClass::Coexisting => "coexisting".into(),
            MapClass::SlipCrossing => "slip crossing y = 0".into(),
            MapClass::Stuck => "stuck".into(),
            MapClass::IrregularImpacting => "irregular impacting".into(),
            MapClass::ContactHeld => "contact held".into(),
            MapClass::Failed => "failed".into(),
        }
    }
}

/// Classifies every grid point (row-major: index = i_mu * n_v + i_v).
/// A point whose analysis fails (bad parameters there, a failed
/// simulation) becomes `Regime::Other` with NaN figures. Progress and
/// cancel go through `opts.cancel` (one unit per cell).
pub fn regime_map(
    p: &Params,
    grid: &MapExtent,
    opts: &AnalysisOptions,
) -> Result<Vec<MapCell>, AnalysisError> {
    regime_map_rows(p, grid, 0..grid.mu.2, opts)
}

/// [`regime_map`] on the mu rows `rows` of `grid` only (a tile): the cells
/// are bit for bit those of the whole map.
pub fn regime_map_rows(
    p: &Params,
    grid: &MapExtent,
    rows: Range<usize>,
    opts: &AnalysisOptions,
) -> Result<Vec<MapCell>, AnalysisError> {
    validate_rows(grid, &rows)?;
    p.validate()?;
    let nv = grid.v.2;
    let n = nv * rows.len();
    let job = &opts.cancel;
    job.start(n);
    let cells: Vec<Option<MapCell>> = (0..n)
        .into_par_iter()
        .map(|k| {
            if job.is_cancelled() {
                return None;
            }
            let (v, mu) = (grid.v_at(k % nv), grid.mu_at(rows.start + k / nv));
            let q = Params { v, mu, ..*p };
            let cell = MapCell::from_result(v, mu, classify(&q, opts));
            job.advance();
            Some(cell)
        })
        .collect();
    if job.is_cancelled() {
        return Err(AnalysisError::Cancelled);
    }
    cells
        .into_iter()
        .map(|c| c.ok_or(AnalysisError::Cancelled))
        .collect()
}
