//! The Fig. 3 labels of the areas I-IV, and which of them a regime map
//! shows: the CLI's `map --png` and the app's map export alike.

use super::regime_map::MapCell;
use crate::analysis::Regime;

/// The points I-IV of Fig. 3 (see the analysis report) for labels.
pub const FIG3_LABELS: [(f64, f64, &str); 4] = [
    (2.45, 0.2, "I"),
    (2.12, 0.37, "II"),
    (0.3, 0.5, "III"),
    (1.2, 0.5, "IV"),
];

/// The labels of [`FIG3_LABELS`] whose nearest cell holds that area:
/// other parameters (beta, gamma, the impacts) move or remove the areas,
/// and a label must not name an area that is not there.
pub fn fig3_labels_on(cells: &[MapCell]) -> Vec<(f64, f64, &'static str)> {
    let span = |f: fn(&MapCell) -> f64| {
        let (lo, hi) = cells
            .iter()
            .map(f)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
        (hi - lo).max(1e-12)
    };
    let (sv, sm) = (span(|c| c.v), span(|c| c.mu));
    FIG3_LABELS
        .into_iter()
        .filter(|&(v, mu, text)| {
            let d = |c: &&MapCell| ((c.v - v) / sv).powi(2) + ((c.mu - mu) / sm).powi(2);
            let nearest = cells.iter().min_by(|a, b| d(a).total_cmp(&d(b)));
            nearest.is_some_and(|c| Regime::parse(text) == Some(c.regime))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cell(v: f64, mu: f64, regime: Regime) -> MapCell {
        MapCell {
            v,
            mu,
            regime,
            detail: String::new(),
            period: None,
            min_y: 0.0,
            stick_fraction: 0.0,
            evidence: None,
        }
    }

    /// A label stays only over its own area: on a map that is area I
    /// everywhere but III around (0.3, 0.5), "I" (at 2.45, 0.2) and "III"
    /// remain, "II" and "IV" go; on an impacting map none remains.
    #[test]
    fn labels_name_only_areas_that_are_there() {
        let grid = |f: &dyn Fn(f64, f64) -> Regime| -> Vec<MapCell> {
            (0..30)
                .flat_map(|i| (0..20).map(move |j| (0.1 * i as f64, 0.05 * j as f64)))
                .map(|(v, mu)| cell(v, mu, f(v, mu)))
                .collect()
        };
        let some = grid(&|v, mu| {
            if v < 0.6 && mu > 0.3 {
                Regime::III
            } else {
                Regime::I
            }
        });
        let names: Vec<&str> = fig3_labels_on(&some).iter().map(|l| l.2).collect();
        assert_eq!(names, ["I", "III"]);
        let impacting = grid(&|_, _| Regime::Impact1);
        assert!(fig3_labels_on(&impacting).is_empty());
        assert!(fig3_labels_on(&[]).is_empty());
    }
}
