//! Coexisting attractors on a regime map (`map --starts K`): each cell's
//! basins from K seeded starts ((`basins`)); a cell where two or more
//! attractors that settled are found becomes `coexisting`, with every one
//! of them in its detail ("coexisting: periodic 0.2006 s 1 impact |
//! periodic 6.3419 s 17 impacts"; no commas, so the CSV's lines split as
//! map merge reads them).

use rayon::prelude::*;

use crate::model::{Machine, Params};

use crate::analysis::{
    basins, AnalysisError, AnalysisOptions, AttractorClass, BasinAttractor, BasinSpec, MapCell,
    Regime, SectionKind, SettleBudget,
};

/// The per-cell study: K starts of seed 1 in the default box, the basins
/// command's budget, but the first recurrence check after 20 s instead of
/// 100 s: a start that has settled stops there (the check is as strict
/// as later ones), most starts of a map settle early, and the starts are
/// most of a fully named map's cost.
pub fn cell_basin_spec(starts: usize, impacts: bool) -> BasinSpec {
    BasinSpec {
        starts,
        seed: 1,
        half: [0.03, 1.0, 0.03, 1.0],
        section: if impacts {
            SectionKind::Impact
        } else {
            SectionKind::Poincare
        },
        budget: SettleBudget {
            transient: 20.0,
            time: 600.0,
            points: 20_000,
        },
        lyapunov_time: 100.0,
    }
}

/// One attractor in a detail.
fn short(a: &BasinAttractor) -> String {
    match (a.period, a.impacts_per_period) {
        (Some(p), Some(k)) => format!(
            "{} {p:.4} s {k} impact{} ({:.0}%)",
            a.class.name(),
            if k == 1 { "" } else { "s" },
            100.0 * a.fraction
        ),
        _ => format!("{} ({:.0}%)", a.class.name(), 100.0 * a.fraction),
    }
}

/// The cells, those with two or more settled attractors among K starts
/// turned `coexisting` (the others unchanged). With `source` (an adaptive
/// map's [`MapResult::source`](crate::analysis::MapResult)), only the
/// computed cells run starts and each filled cell shares its source's
/// answer, as it shares its class: the blocks left unrefined are those
/// whose corners agree.
pub fn coexisting_cells(
    p: &Params,
    cells: Vec<MapCell>,
    source: Option<&[usize]>,
    starts: usize,
    opts: &AnalysisOptions,
) -> Result<Vec<MapCell>, AnalysisError> {
    let spec = cell_basin_spec(starts, opts.impact.is_some());
    // Each cell's basins count nothing in the caller's progress.
    let opts = &AnalysisOptions {
        cancel: opts.cancel.quiet(),
        ..opts.clone()
    };
    let own = |k: usize| source.map_or(k, |s| s.get(k).copied().unwrap_or(k));
    let done: Vec<Option<MapCell>> = cells
        .par_iter()
        .enumerate()
        .map(|(k, c)| {
            if own(k) != k {
                return Ok(None);
            }
            named_cell(p, c, &spec, opts).map(Some)
        })
        .collect::<Result<_, _>>()?;
    Ok(cells
        .iter()
        .enumerate()
        .map(|(k, c)| match &done[own(k)] {
            Some(d) if own(k) != k => MapCell {
                v: c.v,
                mu: c.mu,
                ..d.clone()
            },
            Some(d) => d.clone(),
            None => c.clone(),
        })
        .collect())
}

/// One cell with its K starts run (see [`coexisting_cells`]).
fn named_cell(
    p: &Params,
    c: &MapCell,
    spec: &BasinSpec,
    opts: &AnalysisOptions,
) -> Result<MapCell, AnalysisError> {
    let m = Machine::new(
        Params {
            v: c.v,
            mu: c.mu,
            ..*p
        },
        opts.impact,
    );
    let (report, _) = match basins(&m, spec, opts) {
        Ok(r) => r,
        Err(AnalysisError::Cancelled) => return Err(AnalysisError::Cancelled),
        Err(_) => return Ok(c.clone()),
    };
    let settled: Vec<&BasinAttractor> = report
        .attractors
        .iter()
        .filter(|a| a.class != AttractorClass::Transient)
        .collect();
    if settled.len() < 2 {
        return Ok(c.clone());
    }
    let names: Vec<String> = settled.iter().map(|a| short(a)).collect();
    Ok(MapCell {
        regime: Regime::Other,
        detail: format!("coexisting: {}", names.join(" | ")),
        ..c.clone()
    })
}
