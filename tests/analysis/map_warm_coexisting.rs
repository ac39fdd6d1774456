//! The warm and adaptive maps with impacts start a refined cell from a
//! neighbour's attractor as well as from rest (issue 16): where the two
//! reach different attractors the cell is `coexisting`, both in its
//! detail. Along v = 1.5 m/s (gap 30 mm, r 0.5) an orbit of one impact
//! per period and the 9-impact orbit (3.49 s) coexist: from rest the cells
//! of mu 0.47..0.53 reach the first below mu ~ 0.49 and the second above,
//! so a cell between two corners on different orbits, started from both,
//! finds both.

use stickslip::analysis::{refined_map, AnalysisOptions, MapExtent, MapStrategy, Regime};
use stickslip::model::{ImpactLaw, Params};

fn coexisting(strategy: MapStrategy) -> Vec<String> {
    let law = ImpactLaw {
        gap: 0.03,
        restitution: 0.5,
    };
    let opts = AnalysisOptions {
        impact: Some(law),
        ..AnalysisOptions::default()
    };
    // 17 rows: coarse corners every other row, the rows between them
    // refined from a neighbour (a grid of 16 or fewer is all corners).
    let grid = MapExtent {
        v: (1.5, 1.5, 1),
        mu: (0.47, 0.53, 17),
    };
    let map = refined_map(&Params::default(), &grid, 0..17, &opts, strategy).unwrap();
    map.cells
        .iter()
        .filter(|c| c.regime == Regime::Other && c.detail.starts_with("coexisting: "))
        .map(|c| c.detail.clone())
        .collect()
}

#[test]
fn warm_and_adaptive_maps_find_the_coexisting_orbits() {
    for adaptive in [false, true] {
        let found = coexisting(MapStrategy {
            adaptive,
            warm: true,
        });
        assert!(!found.is_empty(), "adaptive {adaptive}: none coexisting");
        for d in &found {
            // Both orbits named: 1 impact per period and 9.
            assert!(d.contains(" 1 impact "), "{d}");
            assert!(d.contains(" 9 impacts"), "{d}");
            assert!(!d.contains(','), "{d}");
        }
    }
    // Without the warm start no cell is started from a neighbour.
    let cold = coexisting(MapStrategy {
        adaptive: true,
        warm: false,
    });
    assert!(cold.is_empty(), "{cold:?}");
}
