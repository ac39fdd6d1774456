//! Regime maps refined where the regimes change, with warm starts.
//!
//! A quadtree over the finest grid: the corners of coarse blocks (stride a
//! power of two, about 9-16 per axis) are classified from the stuck start;
//! a block whose corners differ in class, or that touches such a block, is
//! split in four and the new corners are computed; a block whose corners
//! (and neighbours) agree is filled from its nearest corner. The cost grows
//! with the length of the boundaries, not with the area. With `warm`, a new
//! point starts by shooting from the stable cycle of the nearest corner of
//! its parent block instead of a transient from rest; where all four parent
//! corners are at the equilibrium and it is stable here too, the cell is at
//! the equilibrium without a transient
//! ([`classify_warm`](crate::analysis::classify::point::classify_warm)).

use std::ops::Range;

use rayon::prelude::*;
use serde::Serialize;

use crate::model::{Params, State};

use crate::analysis::classify::point::{classify_cold, classify_warm};
use crate::analysis::classify::warm::Seed;
use crate::analysis::orbits::shooting::PeriodicOrbit;
use crate::analysis::{AnalysisError, AnalysisOptions, MapCell, MapExtent, Regime};

/// How [`refined_map`] covers the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct MapStrategy {
    /// Refine only blocks at a change of class (else every block).
    pub adaptive: bool,
    /// Start refined points from a computed neighbour's cycle.
    pub warm: bool,
}

/// A map with, per cell, whether it was classified (true) or filled from
/// the enclosing coarse block (false). Row-major like [`regime_map`](crate::analysis::regime_map).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapResult {
    pub cells: Vec<MapCell>,
    pub computed: Vec<bool>,
    /// The computed cell each cell shows (itself where computed): what a
    /// later pass over the map (`--starts`) shares with the filled cells.
    pub source: Vec<usize>,
}

impl MapResult {
    /// Fraction of cells of the same class as in `other` (same grid).
    pub fn agreement(&self, other: &[MapCell]) -> f64 {
        if self.cells.is_empty() || self.cells.len() != other.len() {
            return 0.0;
        }
        let same = self
            .cells
            .iter()
            .zip(other)
            .filter(|(a, b)| a.same_class(b))
            .count();
        same as f64 / self.cells.len() as f64
    }
}

/// Inclusive index rectangle [i0, i1] x [j0, j1] (v, local mu row).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Block {
    i0: usize,
    i1: usize,
    j0: usize,
    j1: usize,
}

impl Block {
    fn corners(&self) -> [(usize, usize); 4] {
        [
            (self.i0, self.j0),
            (self.i1, self.j0),
            (self.i0, self.j1),
            (self.i1, self.j1),
        ]
    }
    fn is_leaf(&self) -> bool {
        self.i1 - self.i0 <= 1 && self.j1 - self.j0 <= 1
    }
    fn children(&self) -> Vec<Block> {
        let split = |a: usize, b: usize| {
            if b - a >= 2 {
                let m = (a + b) / 2;
                vec![(a, m), (m, b)]
            } else {
                vec![(a, b)]
            }
        };
        let mut out = Vec::with_capacity(4);
        for &(j0, j1) in &split(self.j0, self.j1) {
            for &(i0, i1) in &split(self.i0, self.i1) {
                out.push(Block { i0, i1, j0, j1 });
            }
        }
        out
    }
}

/// Coarse intervals of an axis of n points: stride a power of two.
fn coarse_intervals(n: usize) -> Vec<(usize, usize)> {
    if n <= 1 {
        return vec![(0, 0)];
    }
    let target = ((n - 1) / 8).max(1);
    let stride = 1usize << (usize::BITS - 1 - target.leading_zeros());
    let mut ends: Vec<usize> = (0..n).step_by(stride).collect();
    if ends.last() != Some(&(n - 1)) {
        ends.push(n - 1);
    }
    ends.windows(2).map(|w| (w[0], w[1])).collect()
}

/// One computed point: its cell, the stable cycle found there and (with
/// impacts) the state its run ended in, on its attractor.
type Point = Box<(MapCell, Option<PeriodicOrbit>, Option<State>)>;

/// The map of `grid`'s mu rows `rows` (all rows: `0..grid.mu.2`) by
/// `strategy`. Cancelling through `opts.cancel` returns `Err(Cancelled)`;
/// its progress counts the grid's cells.
pub fn refined_map(
    p: &Params,
    grid: &MapExtent,
    rows: Range<usize>,
    opts: &AnalysisOptions,
    strategy: MapStrategy,
) -> Result<MapResult, AnalysisError> {
    refined_map_levels(p, grid, rows, opts, strategy, &mut |_| {})
}

/// A picture of a map being refined: every cell, the ones not classified
/// yet filled from the nearest computed corner of their block.
#[derive(Debug, Clone, PartialEq)]
pub struct MapLevel {
    pub map: MapResult,
    /// 0 for the coarse grid, then one per refinement of the quadtree.
    pub level: usize,
    /// How many levels the quadtree has at most (its depth plus one).
    pub levels: usize,
}

/// [`refined_map`], handing `on_level` a whole picture after the coarse
/// grid and after each refinement level (coarse first, then finer), so a
/// window can show the map at once and sharpen it while it is computed.
/// The final map is the one [`refined_map`] returns.
pub fn refined_map_levels(
    p: &Params,
    grid: &MapExtent,
    rows: Range<usize>,
    opts: &AnalysisOptions,
    strategy: MapStrategy,
    on_level: &mut dyn FnMut(MapLevel),
) -> Result<MapResult, AnalysisError> {
    super::regime_map::validate_rows(grid, &rows)?;
    p.validate()?;
    let (nv, nr) = (grid.v.2, rows.len());
    let n = nv * nr;
    let job = &opts.cancel;
    job.start(n);
    let idx = |(i, j): (usize, usize)| j * nv + i;
    let mut points: Vec<Option<Point>> = vec![None; n];
    let mut filled: Vec<Option<usize>> = vec![None; n];

    let compute = |todo: Vec<(usize, Seed)>| -> Vec<Option<(usize, Point)>> {
        todo.into_par_iter()
            .map(|(k, seed)| {
                if job.is_cancelled() {
                    return None;
                }
                let (v, mu) = (grid.v_at(k % nv), grid.mu_at(rows.start + k / nv));
                let q = Params { v, mu, ..*p };
                let r = if strategy.warm {
                    classify_warm(&q, opts, seed)
                } else {
                    classify_cold(&q, opts).map(|(c, o)| (c, o, None))
                };
                let point = match r {
                    Ok((c, o, x)) => Box::new((MapCell::from_result(v, mu, Ok(c)), o, x)),
                    Err(e) => Box::new((MapCell::from_result(v, mu, Err(e)), None, None)),
                };
                job.advance();
                Some((k, point))
            })
            .collect()
    };
    let store = |points: &mut Vec<Option<Point>>, done: Vec<Option<(usize, Point)>>| {
        for d in done {
            let (k, pt) = d.ok_or(AnalysisError::Cancelled)?;
            points[k] = Some(pt);
        }
        Ok::<(), AnalysisError>(())
    };

    let mut blocks: Vec<Block> = Vec::new();
    for &(j0, j1) in &coarse_intervals(nr) {
        for &(i0, i1) in &coarse_intervals(nv) {
            blocks.push(Block { i0, i1, j0, j1 });
        }
    }
    let mut first: Vec<usize> = blocks.iter().flat_map(|b| b.corners().map(idx)).collect();
    first.sort_unstable();
    first.dedup();
    let done = compute(first.into_iter().map(|k| (k, Seed::None)).collect());
    store(&mut points, done)?;

    let depth = |iv: Vec<(usize, usize)>| {
        let w = iv.iter().map(|(a, b)| b - a).max().unwrap_or(1).max(1);
        (usize::BITS - (w - 1).leading_zeros()) as usize
    };
    let levels = depth(coarse_intervals(nv)).max(depth(coarse_intervals(nr))) + 1;
    let mut level = 0;
    while !blocks.is_empty() {
        let mut shown = filled.clone();
        for b in &blocks {
            fill(b, nv, &points, &mut shown);
        }
        on_level(MapLevel {
            map: assemble(grid, &rows, &points, &shown)?,
            level,
            levels,
        });
        level += 1;
        let cell = |k: usize| points[k].as_ref().map(|p| &p.0);
        let differs = |b: &Block| {
            let c = b.corners().map(|q| cell(idx(q)));
            c.iter().any(|x| match (x, c[0]) {
                (Some(x), Some(y)) => !x.same_class(y),
                _ => true,
            })
        };
        let marked: Vec<bool> = if strategy.adaptive {
            let mut touch = vec![false; n];
            for b in blocks.iter().filter(|b| differs(b)) {
                for q in b.corners() {
                    touch[idx(q)] = true;
                }
            }
            blocks
                .iter()
                .map(|b| !b.is_leaf() && b.corners().iter().any(|q| touch[idx(*q)]))
                .collect()
        } else {
            blocks.iter().map(|b| !b.is_leaf()).collect()
        };
        let mut next = Vec::new();
        // (point, seed point, all parent corners at the equilibrium)
        let mut todo: Vec<(usize, usize, bool)> = Vec::new();
        // The parent's corners of each seed point's block, by seed point.
        let mut parents: Vec<(usize, [usize; 4])> = Vec::new();
        for (b, &m) in blocks.iter().zip(&marked) {
            if !m {
                fill(b, nv, &points, &mut filled);
                continue;
            }
            let at_rest = b.corners().iter().all(|q| {
                points[idx(*q)]
                    .as_ref()
                    .is_some_and(|p| p.0.regime == Regime::I)
            });
            for c in b.children() {
                for q in c.corners() {
                    let k = idx(q);
                    if points[k].is_none() {
                        let s = nearest_seed(b, q, nv, &points);
                        todo.push((k, s, at_rest));
                        parents.push((k, b.corners().map(idx)));
                    }
                }
                next.push(c);
            }
        }
        todo.sort_unstable();
        todo.dedup_by_key(|t| t.0);
        parents.sort_unstable_by_key(|p| p.0);
        parents.dedup_by_key(|p| p.0);
        // With impacts, the attractor states of the parent's corners, one
        // per class, so that a cell between two attractors tries both.
        let states: Vec<Vec<State>> = todo
            .iter()
            .map(|&(k, s, _)| corner_states(&parents, k, s, &points))
            .collect();
        let work: Vec<(usize, Seed)> = todo
            .iter()
            .zip(&states)
            .map(|(&(k, s, at_rest), xs)| {
                let seed = match points[s].as_ref().map(|p| &p.1) {
                    Some(Some(o)) => Seed::Cycle(o),
                    _ if !xs.is_empty() => Seed::Attractors(xs),
                    _ if at_rest => Seed::AtRest,
                    _ => Seed::None,
                };
                (k, seed)
            })
            .collect();
        let done = compute(work);
        store(&mut points, done)?;
        blocks = next;
    }

    let map = assemble(grid, &rows, &points, &filled)?;
    job.set_done(n);
    Ok(map)
}

/// The cells of the map: computed points, the others from their fill source.
fn assemble(
    grid: &MapExtent,
    rows: &Range<usize>,
    points: &[Option<Point>],
    filled: &[Option<usize>],
) -> Result<MapResult, AnalysisError> {
    let nv = grid.v.2;
    let n = points.len();
    let mut cells = Vec::with_capacity(n);
    let mut computed = Vec::with_capacity(n);
    let mut source = Vec::with_capacity(n);
    for k in 0..n {
        let (v, mu) = (grid.v_at(k % nv), grid.mu_at(rows.start + k / nv));
        match (&points[k], filled[k]) {
            (Some(pt), _) => {
                cells.push(pt.0.clone());
                computed.push(true);
                source.push(k);
            }
            (None, Some(s)) => {
                let src = points[s].as_ref().map(|p| &p.0).ok_or_else(|| {
                    AnalysisError::Internal("adaptive map: a fill source is missing".into())
                })?;
                // A filled equilibrium cell rests at its own belt speed.
                let min_y = if src.regime == Regime::I {
                    v
                } else {
                    src.min_y
                };
                cells.push(MapCell {
                    v,
                    mu,
                    min_y,
                    ..src.clone()
                });
                computed.push(false);
                source.push(s);
            }
            (None, None) => {
                return Err(AnalysisError::Internal(format!(
                    "adaptive map: cell ({v}, {mu}) was neither computed nor filled"
                )))
            }
        }
    }
    Ok(MapResult {
        cells,
        computed,
        source,
    })
}

/// Points of an unrefined block not computed get its nearest corner.
fn fill(b: &Block, nv: usize, points: &[Option<Point>], filled: &mut [Option<usize>]) {
    for j in b.j0..=b.j1 {
        for i in b.i0..=b.i1 {
            let k = j * nv + i;
            if points[k].is_none() && filled[k].is_none() {
                let ci = if i - b.i0 <= b.i1 - i { b.i0 } else { b.i1 };
                let cj = if j - b.j0 <= b.j1 - j { b.j0 } else { b.j1 };
                filled[k] = Some(cj * nv + ci);
            }
        }
    }
}

/// The attractor states (with impacts) of the corners of point `k`'s
/// parent block: the seed corner `s` first, then one more per class the
/// corners show that it does not.
fn corner_states(
    parents: &[(usize, [usize; 4])],
    k: usize,
    s: usize,
    points: &[Option<Point>],
) -> Vec<State> {
    let Some(first) = points[s].as_ref().and_then(|p| p.2.map(|x| (&p.0, x))) else {
        return vec![];
    };
    let mut seen = vec![first];
    let corners = parents
        .binary_search_by_key(&k, |p| p.0)
        .map_or([s; 4], |i| parents[i].1);
    for c in corners {
        if let Some((cell, Some(x))) = points[c].as_ref().map(|p| (&p.0, p.2)) {
            if !seen.iter().any(|(d, _)| d.same_class(cell)) {
                seen.push((cell, x));
            }
        }
    }
    seen.into_iter().map(|(_, x)| x).collect()
}

/// The corner of `b` nearest to q that has a stable cycle or an attractor
/// state (else the nearest).
fn nearest_seed(b: &Block, q: (usize, usize), nv: usize, points: &[Option<Point>]) -> usize {
    let mut c = b.corners();
    c.sort_by_key(|&(i, j)| i.abs_diff(q.0).pow(2) + j.abs_diff(q.1).pow(2));
    let k = |(i, j): (usize, usize)| j * nv + i;
    c.iter()
        .map(|&x| k(x))
        .find(|&x| {
            points[x]
                .as_ref()
                .is_some_and(|p| p.1.is_some() || p.2.is_some())
        })
        .unwrap_or(k(c[0]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coarse_intervals_cover_the_axis() {
        for n in [1usize, 2, 3, 9, 17, 100, 1024] {
            let iv = coarse_intervals(n);
            assert_eq!(iv[0].0, 0);
            assert_eq!(iv.last().unwrap().1, n.saturating_sub(1));
            assert!(iv.windows(2).all(|w| w[0].1 == w[1].0));
            assert!(n < 17 || iv.len() >= 8, "n {n}: {} intervals", iv.len());
        }
    }

    #[test]
    fn children_tile_the_block() {
        let b = Block {
            i0: 3,
            i1: 10,
            j0: 0,
            j1: 1,
        };
        let c = b.children();
        assert_eq!(c.len(), 2);
        assert_eq!((c[0].i0, c[0].i1, c[1].i0, c[1].i1), (3, 6, 6, 10));
        assert!(c.iter().all(|x| x.j0 == 0 && x.j1 == 1));
        assert!(Block {
            i0: 0,
            i1: 1,
            j0: 4,
            j1: 5
        }
        .is_leaf());
    }
}
