//! The box of initial states a basin study samples, and its seeded,
//! reproducible sample: start i is drawn from its own stream (SplitMix64 of
//! the seed and i), so a tile of starts is the same as those starts of the
//! whole run, whatever the thread order.

use serde::Serialize;

use crate::model::{Machine, State};

use crate::analysis::AnalysisError;

/// The coordinates' names, as the CLI and the CSV spell them.
pub const COORDS: [&str; 4] = ["x1", "dx1", "x2", "dx2"];

/// Tries per start before a box with too little admissible room is refused.
const TRIES: usize = 10_000;

/// Initial states centre +- half (per coordinate), with the striker not
/// past the body (x2 - x1 <= gap) when impacts are on.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StartBox {
    /// The slipping equilibrium (the origin where there is none).
    pub center: State,
    /// Half-widths (m, m/s).
    pub half: State,
}

/// The index of a coordinate name.
pub fn coord_index(name: &str) -> Option<usize> {
    COORDS.iter().position(|c| *c == name)
}

/// SplitMix64 (Steele, Lea & Flood 2014): a tiny, well-mixed generator
/// whose output is fixed by its seed on every platform.
fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in [-1, 1).
fn unit(state: &mut u64) -> f64 {
    2.0 * (splitmix(state) >> 11) as f64 / (1u64 << 53) as f64 - 1.0
}

impl StartBox {
    /// The box around the equilibrium of `m` with half-widths `half`,
    /// refused when it has no admissible state or a bad width.
    pub fn around(m: &Machine, half: State) -> Result<Self, AnalysisError> {
        let bad = |why: String| AnalysisError::Setting { name: "box", why };
        if half.iter().any(|h| !h.is_finite() || *h < 0.0) {
            return Err(bad(format!(
                "half-widths must be finite and >= 0, got {half:?}"
            )));
        }
        if half.iter().all(|h| *h == 0.0) {
            return Err(bad(
                "the box is empty (every half-width 0): one start has no basin".into(),
            ));
        }
        let center = crate::analysis::equilibrium(&m.params)
            .map(|e| e.x)
            .unwrap_or([0.0; 4]);
        let b = Self { center, half };
        if let Some(law) = m.impact {
            // The most open corner: x1 low, x2 high.
            let closest = (b.center[2] - b.half[2]) - (b.center[0] + b.half[0]);
            if closest > law.gap {
                return Err(bad(format!(
                    "no state of the box has the striker within the gap: x2 - x1 >= {closest:.4} m \
                     > gap {} m",
                    law.gap
                )));
            }
        }
        Ok(b)
    }

    /// Whether the striker is not past the body there.
    pub fn admissible(&self, m: &Machine, x: &State) -> bool {
        m.impact.is_none_or(|law| x[2] - x[0] <= law.gap)
    }

    /// Start `i` of the sample of seed `seed` (rejection sampling of the
    /// admissible part; None when it has no room).
    pub fn start(&self, m: &Machine, seed: u64, i: usize) -> Option<State> {
        let mut s = seed ^ splitmix(&mut (i as u64).wrapping_mul(0xA24B_AED4_963E_E407));
        (0..TRIES).find_map(|_| {
            let x: State = std::array::from_fn(|j| self.center[j] + self.half[j] * unit(&mut s));
            self.admissible(m, &x).then_some(x)
        })
    }

    /// The n x n grid over coordinates (a, b) of the box, the others at
    /// the centre, row-major with b slowest (None: not admissible).
    pub fn slice(&self, m: &Machine, (a, b): (usize, usize), n: usize) -> Vec<Option<State>> {
        self.slice_points((a, b), n)
            .into_iter()
            .map(|[u, w]| {
                let mut x = self.center;
                (x[a], x[b]) = (u, w);
                self.admissible(m, &x).then_some(x)
            })
            .collect()
    }

    /// The (a, b) values of the grid of [`slice`](Self::slice), admissible
    /// or not, in its order: where a slice's figure puts each start.
    pub fn slice_points(&self, (a, b): (usize, usize), n: usize) -> Vec<[f64; 2]> {
        let at = |c: usize, k: usize| {
            let t = if n <= 1 {
                0.0
            } else {
                2.0 * k as f64 / (n - 1) as f64 - 1.0
            };
            self.center[c] + self.half[c] * t
        };
        (0..n * n).map(|k| [at(a, k % n), at(b, k / n)]).collect()
    }
}
