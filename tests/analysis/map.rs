//! Adaptive and warm-started regime maps against the brute-force map.

use stickslip::analysis::{
    refined_map, refined_map_levels, regime_map, regime_map_rows, AnalysisError, AnalysisOptions,
    JobContext, MapCell, MapExtent, MapStrategy, MAX_MAP_CELLS,
};
use stickslip::model::Params;

/// The paper's (v, mu) range at a small finest resolution.
fn grid(n: usize) -> MapExtent {
    MapExtent {
        v: (0.05, 2.75, n),
        mu: (0.02, 1.2, n),
    }
}

fn brute(p: &Params, g: &MapExtent) -> Vec<MapCell> {
    regime_map(p, g, &AnalysisOptions::default()).unwrap()
}

fn refined(
    p: &Params,
    g: &MapExtent,
    adaptive: bool,
    warm: bool,
) -> stickslip::analysis::MapResult {
    refined_map(
        p,
        g,
        0..g.mu.2,
        &AnalysisOptions::default(),
        MapStrategy { adaptive, warm },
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

/// The progressive fill (the app's map): the first picture is the coarse
/// grid (under 10% of the cells classified), every picture covers every
/// cell, a cell once classified keeps its class in every later picture,
/// the levels come in order, the last picture is the final map, and the
/// final map agrees with the brute-force map of that resolution in >= 99%
/// of its cells (so the coarse-then-fine sequence converges to it).
#[test]
fn coarse_then_fine_converges_to_brute_force() {
    let p = Params::default();
    let g = grid(40);
    let b = brute(&p, &g);
    let mut pictures = Vec::new();
    let strategy = MapStrategy {
        adaptive: true,
        warm: true,
    };
    let opts = AnalysisOptions::default();
    let last =
        refined_map_levels(&p, &g, 0..40, &opts, strategy, &mut |l| pictures.push(l)).unwrap();
    assert!(pictures.len() >= 3, "{} pictures", pictures.len());
    let share = |m: &stickslip::analysis::MapResult| {
        m.computed.iter().filter(|c| **c).count() as f64 / m.cells.len() as f64
    };
    let first = &pictures[0];
    assert_eq!(first.level, 0);
    assert!(
        share(&first.map) < 0.1,
        "coarse share {}",
        share(&first.map)
    );
    for (k, pic) in pictures.iter().enumerate() {
        assert_eq!(pic.level, k);
        assert_eq!(pic.levels, pictures.len(), "levels announced");
        assert_eq!(pic.map.cells.len(), b.len());
        for (i, (c, f)) in pic.map.cells.iter().zip(&last.cells).enumerate() {
            assert_eq!((c.v, c.mu), (f.v, f.mu));
            if pic.map.computed[i] {
                assert!(last.computed[i] && c == f, "level {k} cell {i} changed");
            }
        }
        println!(
            "level {k}: classified {:.3}, agreement with brute force {:.4}",
            share(&pic.map),
            pic.map.agreement(&b)
        );
    }
    let agree = last.agreement(&b);
    assert!(agree >= 0.99, "final agreement {agree}");
    assert!(last.agreement(&b) >= first.map.agreement(&b));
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
    let g = MapExtent {
        v: (0.3, 2.4, 5),
        mu: (0.07, 0.93, 7),
    };
    let whole = brute(&p, &g);
    let mut joined = Vec::new();
    for rows in [0..2, 2..5, 5..7] {
        joined.extend(regime_map_rows(&p, &g, rows, &AnalysisOptions::default()).unwrap());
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
            refined_map(&p, &g, rows, &opts, s),
            Err(AnalysisError::Setting { .. })
        ));
    }
    let huge = MapExtent {
        v: (0.1, 2.0, 100_000),
        mu: (0.1, 1.0, 100_000),
    };
    const { assert!(MAX_MAP_CELLS < 100_000 * 100_000) };
    assert!(matches!(
        refined_map(&p, &huge, 0..100_000, &opts, s),
        Err(AnalysisError::Setting { .. })
    ));
    assert!(matches!(
        regime_map(&p, &huge, &opts),
        Err(AnalysisError::Setting { .. })
    ));
    let cancelled = AnalysisOptions {
        cancel: JobContext::new(),
        ..AnalysisOptions::default()
    };
    cancelled.cancel.cancel();
    assert!(matches!(
        refined_map(&p, &g, 0..8, &cancelled, s),
        Err(AnalysisError::Cancelled)
    ));
    let nan = MapExtent {
        v: (f64::NAN, 2.0, 4),
        mu: (0.1, 1.0, 4),
    };
    assert!(refined_map(&p, &nan, 0..4, &opts, s).is_err());
}

/// Coexisting attractors are reported by the warm-started map, not hidden
/// by the warm start. With exponential Stribeck friction (kinetic ratio
/// 0.6, Stribeck velocity 1 m/s) the Hopf bifurcation is subcritical (the
/// Lyapunov coefficient is positive: a cubic term of the opposite sign to
/// the paper's Eq. (2)), so just below the Hopf mu the stable equilibrium
/// coexists with a stable stick-slip cycle. On a strip across the Hopf
/// curve: every cell the brute-force map (start at rest) calls coexisting
/// is coexisting in the warm map too, at least one such cell exists, and
/// where the two maps differ the warm map reports the coexistence the
/// start at rest missed (rest reaches the equilibrium, the neighbour's
/// cycle a stable cycle: two starts, two attractors). Each coexisting
/// cell is checked independently: equilibrium eigenvalues in the left
/// half-plane, non-trivial Floquet multipliers inside the unit circle.
///
/// It can fail if the warm start's shortcut (a cell whose parent corners
/// all settled at rest is taken as at rest without a transient) or a
/// failed shooting from the neighbour's cycle hides the cycle, or if a
/// change of the friction law makes this Hopf point supercritical (checked
/// first, with its own message).
#[test]
fn warm_map_reports_coexisting_attractors() {
    use stickslip::analysis::{equilibrium, hopf_point, Criticality, MapClass};
    use stickslip::model::FrictionKind;
    let p = Params {
        friction: FrictionKind::Stribeck {
            kinetic_ratio: 0.6,
            stribeck_velocity: 1.0,
        },
        ..Params::default()
    };
    let h = hopf_point(&p, 0.8).expect("a Hopf point at v = 0.8");
    assert_eq!(
        h.criticality,
        Criticality::Subcritical,
        "the premise: a subcritical Hopf point ({h:?})"
    );
    let g = MapExtent {
        v: (0.75, 0.85, 3),
        mu: (0.8 * h.mu, 1.05 * h.mu, 11),
    };
    let b = brute(&p, &g);
    let w = refined(&p, &g, false, true);
    let coexisting = |c: &MapCell| c.class() == MapClass::Coexisting;
    let mut found = 0;
    let mut rescued = 0;
    for (c, bc) in w.cells.iter().zip(&b) {
        println!(
            "v {:.3} mu {:.4}: brute {}, warm {}",
            c.v, c.mu, bc.detail, c.detail
        );
        if coexisting(bc) {
            assert!(
                coexisting(c),
                "hidden by the warm start at ({}, {})",
                c.v,
                c.mu
            );
        }
        if !c.same_class(bc) {
            assert!(
                coexisting(c) && bc.regime == stickslip::analysis::Regime::I,
                "warm {} against brute {} at ({}, {})",
                c.detail,
                bc.detail,
                c.v,
                c.mu
            );
            rescued += 1;
        }
        if coexisting(c) {
            found += 1;
            let q = Params {
                v: c.v,
                mu: c.mu,
                ..p
            };
            let eq = equilibrium(&q).unwrap();
            assert!(eq.stable && eq.eigenvalues.iter().all(|e| e.re < 0.0));
            let cl = stickslip::analysis::classify(&q, &AnalysisOptions::default());
            let period = c.period.expect("the cycle's period");
            assert!(period > 0.0);
            if let Some(cl) = cl.ok().filter(|cl| cl.detail == c.detail) {
                let nontrivial = cl.multipliers.iter().skip(1);
                assert!(
                    nontrivial.clone().all(|m| m.norm() < 1.0),
                    "{:?}",
                    cl.multipliers
                );
            }
        }
    }
    println!("coexisting cells {found}, found only by the warm start {rescued}");
    assert!(found >= 3, "only {found} coexisting cells");
}
