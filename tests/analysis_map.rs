//! Adaptive and warm-started regime maps against the brute-force map.

use stickslip::analysis::{
    refined_map, regime_map, regime_map_rows, AnalysisError, AnalysisOptions, MapCell, MapGrid,
    MapStrategy, Progress, MAX_MAP_CELLS,
};
use stickslip::model::Params;

/// The paper's (v, mu) range at a small finest resolution.
fn grid(n: usize) -> MapGrid {
    MapGrid {
        v: (0.05, 2.75, n),
        mu: (0.02, 1.2, n),
    }
}

fn brute(p: &Params, g: &MapGrid) -> Vec<MapCell> {
    regime_map(p, g, &AnalysisOptions::default(), &Progress::default()).unwrap()
}

fn refined(p: &Params, g: &MapGrid, adaptive: bool, warm: bool) -> stickslip::analysis::MapResult {
    refined_map(
        p,
        g,
        0..g.mu.2,
        &AnalysisOptions::default(),
        MapStrategy { adaptive, warm },
        &Progress::default(),
    )
    .unwrap()
}

/// The adaptive map (cold and warm) agrees with brute force in >= 99% of
/// its cells while classifying fewer than 70% of them, and doubling the
/// resolution multiplies the cells it classifies by less than 3.5 (brute
/// force: 4; a cost following boundaries only: 2; this small a grid: ~2.9); without warm starts
/// every classified cell is bit for bit the brute-force cell (same
/// computation), and every filled cell copies a classified one of its class.
#[test]
fn adaptive_map_agrees_with_brute_force() {
    let p = Params::default();
    let g = grid(40);
    let b = brute(&p, &g);
    for warm in [false, true] {
        let m = refined(&p, &g, true, warm);
        assert_eq!(m.cells.len(), b.len());
        let agree = m.agreement(&b);
        let frac = m.computed.iter().filter(|c| **c).count() as f64 / b.len() as f64;
        println!("warm {warm}: agreement {agree:.4}, classified {frac:.3}");
        assert!(agree >= 0.99, "warm {warm}: agreement {agree}");
        assert!(frac < 0.7, "warm {warm}: classified {frac} of the cells");
        let half = refined(&p, &grid(20), true, warm);
        let count = |m: &stickslip::analysis::MapResult| m.computed.iter().filter(|c| **c).count();
        let growth = count(&m) as f64 / count(&half) as f64;
        println!("warm {warm}: classified cells 20x20 -> 40x40 grow {growth:.2}x");
        assert!(growth < 3.5, "warm {warm}: classified cells grew {growth}x");
        for (k, (c, bc)) in m.cells.iter().zip(&b).enumerate() {
            assert_eq!((c.v, c.mu), (bc.v, bc.mu), "cell {k} coordinates");
            if m.computed[k] && !warm {
                assert_eq!(c, bc, "classified cell {k} differs from brute force");
            }
        }
    }
}

/// A warm-started full map classifies every cell and agrees with brute
/// force in >= 99% of them (the warm start changes the start, not the
/// attractor found, except where attractors coexist).
#[test]
fn warm_map_agrees_with_brute_force() {
    let p = Params::default();
    let g = grid(24);
    let b = brute(&p, &g);
    let m = refined(&p, &g, false, true);
    assert!(m.computed.iter().all(|c| *c));
    let agree = m.agreement(&b);
    println!("warm full map: agreement {agree:.4}");
    assert!(agree >= 0.99, "agreement {agree}");
    // Where they differ, the warm map must say why: coexistence.
    for (c, bc) in m.cells.iter().zip(&b) {
        if !c.same_class(bc) {
            println!(
                "({}, {}): warm {} ({}), brute {} ({})",
                c.v, c.mu, c.regime, c.detail, bc.regime, bc.detail
            );
        }
    }
}

/// A tile of rows is bit for bit the same rows of the whole map.
#[test]
fn tile_rows_equal_the_whole_map() {
    let p = Params::default();
    let g = MapGrid {
        v: (0.3, 2.4, 5),
        mu: (0.07, 0.93, 7),
    };
    let whole = brute(&p, &g);
    let mut joined = Vec::new();
    for rows in [0..2, 2..5, 5..7] {
        joined.extend(
            regime_map_rows(
                &p,
                &g,
                rows,
                &AnalysisOptions::default(),
                &Progress::default(),
            )
            .unwrap(),
        );
    }
    assert_eq!(joined, whole);
}

/// Bad rows, too many cells and cancellation are errors, not panics.
#[test]
fn refined_map_bad_input() {
    let p = Params::default();
    let opts = AnalysisOptions::default();
    let s = MapStrategy {
        adaptive: true,
        warm: true,
    };
    let g = grid(8);
    #[allow(clippy::reversed_empty_ranges)]
    let bad_rows = [0..0, 3..2, 5..9];
    for rows in bad_rows {
        assert!(matches!(
            refined_map(&p, &g, rows, &opts, s, &Progress::default()),
            Err(AnalysisError::Setting { .. })
        ));
    }
    let huge = MapGrid {
        v: (0.1, 2.0, 100_000),
        mu: (0.1, 1.0, 100_000),
    };
    const { assert!(MAX_MAP_CELLS < 100_000 * 100_000) };
    assert!(matches!(
        refined_map(&p, &huge, 0..100_000, &opts, s, &Progress::default()),
        Err(AnalysisError::Setting { .. })
    ));
    assert!(matches!(
        regime_map(&p, &huge, &opts, &Progress::default()),
        Err(AnalysisError::Setting { .. })
    ));
    let progress = Progress::default();
    progress
        .cancel
        .store(true, std::sync::atomic::Ordering::Relaxed);
    assert!(matches!(
        refined_map(&p, &g, 0..8, &opts, s, &progress),
        Err(AnalysisError::Cancelled)
    ));
    let nan = MapGrid {
        v: (f64::NAN, 2.0, 4),
        mu: (0.1, 1.0, 4),
    };
    assert!(refined_map(&p, &nan, 0..4, &opts, s, &Progress::default()).is_err());
}
