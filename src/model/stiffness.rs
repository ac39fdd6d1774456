//! How fast the model's fields are, and what makes them so.
//!
//! An explicit integrator needs steps of about 1/rate, so the work of a
//! simulated second grows with the fastest rate of the field. Validation
//! bounds it ([`MAX_RATE`]), for the parameters and for the velocities an
//! initial state reaches, and names the parameter (or state component)
//! behind the dominant term so that a refusal can say what to change. It
//! also bounds how far the striker's own period lies from the fastest one
//! ([`MAX_SCALE_RATIO`]): one striker period costs rate / omega2 steps.

use serde::Serialize;

use super::{FrictionKind, Params, State, PAPER_C2, PAPER_G, PAPER_K1, PAPER_K2, PAPER_M1};
use super::{PAPER_M2, PAPER_VCR};

/// The fastest rate (1/s) a model may have, 2,500 times the paper's
/// (37 /s): a simulated second is then about 10^5 steps (a tenth of a
/// second of work), and a classification from rest a few seconds.
pub const MAX_RATE: f64 = 1e5;

/// The largest ratio of the fastest rate to the striker's natural
/// frequency sqrt(k2/m2): past it one striker period takes over 10^6
/// steps, and a transient or a map cell never sees the striker move.
pub const MAX_SCALE_RATIO: f64 = 1e6;

/// The largest displacement (m) a state or an equilibrium may have: 10^6
/// times the paper's metre scale, so that spring forces and their products
/// stay far from overflow (a larger value is a typo, not a machine).
pub const STATE_LIMIT: f64 = 1e6;

/// The largest velocity (m/s) of a state, on the same 10^6 scale.
pub const VELOCITY_LIMIT: f64 = 1e6;

/// The names of the state's components, in order.
pub const STATE_NAMES: [&str; 4] = ["x1", "dx1", "x2", "dx2"];

/// What sets the dominant term of a rate: a parameter (the model's name:
/// "k1", "m2", "mu", "v", "vcr", "g", "c2", "stribeck_ratio",
/// "stribeck_velocity") or a component of the initial state ("x1",
/// "dx1", "x2", "dx2").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum StiffCause {
    Param(&'static str),
    State(&'static str),
}

impl StiffCause {
    /// With the Section 6 ratios given instead of m2 and k2: the ratio
    /// that sets this cause's m2 or k2 (m2 = beta m1; k2 = beta gamma^2
    /// omega1^2 m1, the one further from the paper's values), else None.
    pub fn through_ratios(self, p: &Params) -> Option<&'static str> {
        let far = |x: f64| x.ln().abs();
        match self {
            StiffCause::Param("m2") => Some("beta"),
            StiffCause::Param("k2") => {
                let beta = p.beta() / (PAPER_M2 / PAPER_M1);
                let gamma = p.gamma() / Params::default().gamma();
                Some(if far(beta) >= far(gamma * gamma) {
                    "beta"
                } else {
                    "gamma"
                })
            }
            _ => None,
        }
    }
}

/// A rate and the cause of its dominant term.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rate {
    pub rate: f64,
    pub cause: StiffCause,
}

/// The candidate with the largest stiffening factor (its value over the
/// paper's, raised to the power it enters the term with).
fn largest(candidates: &[(&'static str, f64)]) -> StiffCause {
    let mut best = candidates[0];
    for c in &candidates[1..] {
        if c.1 > best.1 {
            best = *c;
        }
    }
    StiffCause::Param(best.0)
}

impl Params {
    /// The fastest natural frequency bound sqrt((k1 + k2)/m1 + k2/m2)
    /// (rad/s) and the spring or mass behind it.
    fn spring_rate(&self) -> Rate {
        Rate {
            rate: ((self.k1 + self.k2) / self.m1 + self.k2 / self.m2).sqrt(),
            cause: largest(&[
                ("k1", self.k1 / PAPER_K1),
                ("k2", self.k2 / PAPER_K2),
                ("m1", PAPER_M1 / self.m1),
                ("m2", PAPER_M2 / self.m2),
            ]),
        }
    }

    /// The striker's damping rate c2/m2 (1/s).
    fn damping_rate(&self) -> Rate {
        Rate {
            rate: self.c2 / self.m2,
            cause: largest(&[("c2", self.c2 / PAPER_C2), ("m2", PAPER_M2 / self.m2)]),
        }
    }

    /// The friction law's steepest rate mu g |phi'(y)| over relative
    /// velocities 0 <= y <= y_max (1/s), and what sets it.
    pub(crate) fn friction_rate(&self, y_max: f64) -> Rate {
        let (mu, g) = (self.mu / 0.3, self.g / PAPER_G);
        let (slope, cause) = match self.friction {
            // |phi'(y)| = |y^2/vcr^3 - 1/vcr|: largest at y = 0 or y = y_max.
            FrictionKind::Cubic => {
                let low = 1.0 / self.vcr;
                let high = y_max * y_max / self.vcr.powi(3) - low;
                let vcr = PAPER_VCR / self.vcr;
                if high > low {
                    (
                        high,
                        largest(&[
                            ("mu", mu),
                            ("g", g),
                            ("v", y_max * y_max),
                            ("vcr", vcr.powi(3)),
                        ]),
                    )
                } else {
                    (low, largest(&[("mu", mu), ("g", g), ("vcr", vcr)]))
                }
            }
            FrictionKind::Coulomb => (0.0, largest(&[("mu", mu)])),
            // |phi'(y)| = (1 - r)/vs exp(-y/vs): largest at y = 0.
            FrictionKind::Stribeck {
                kinetic_ratio: r,
                stribeck_velocity: vs,
            } => (
                (1.0 - r) / vs,
                largest(&[
                    ("mu", mu),
                    ("g", g),
                    ("stribeck_velocity", 0.5 / vs),
                    ("stribeck_ratio", (1.0 - r) / 0.5),
                ]),
            ),
        };
        Rate {
            rate: self.mu * self.g * slope,
            cause,
        }
    }

    /// The fastest rate (1/s) of the model's fields and its cause: the
    /// fastest natural frequency, the damping rate c2/m2 and the friction
    /// law's steepest slope mu g |phi'| up to the belt speed (each a term
    /// of the Jacobian). An explicit integrator needs steps of about
    /// 1/rate, so [`Params::validate`] refuses a set past [`MAX_RATE`].
    pub fn fastest(&self) -> Rate {
        let terms = [
            self.spring_rate(),
            self.damping_rate(),
            self.friction_rate(self.v),
        ];
        // A term past f64 (0 * inf: mu = 0 at v = 1e308) is unbounded, not
        // NaN, and its cause is the one to name.
        let unbounded = |r: f64| if r.is_nan() { f64::INFINITY } else { r };
        let rate = terms.iter().map(|t| unbounded(t.rate)).sum();
        let mut top = terms[0];
        for t in &terms[1..] {
            if unbounded(t.rate) > unbounded(top.rate) {
                top = *t;
            }
        }
        Rate {
            rate,
            cause: top.cause,
        }
    }

    /// [`Params::fastest`]'s rate alone (1/s).
    pub fn fastest_rate(&self) -> f64 {
        self.fastest().rate
    }

    /// The striker's natural frequency sqrt(k2/m2) (rad/s) against the
    /// fastest rate: Err(cause) when they lie more than
    /// [`MAX_SCALE_RATIO`] apart (k2 too soft or m2 too heavy).
    pub(crate) fn scale_ratio(&self) -> (f64, StiffCause) {
        let cause = largest(&[("k2", PAPER_K2 / self.k2), ("m2", self.m2 / PAPER_M2)]);
        (self.fastest_rate() / self.omega2(), cause)
    }

    /// The fastest rate the motion from `x` reaches: the parameters' and
    /// the friction slope at the largest relative velocity the state's
    /// energy allows, v + sqrt(2 E / m1) (friction dissipates past the
    /// belt speed, so faster slipping needs the energy to start with). The
    /// cause is the component holding most of that energy when the state's
    /// term dominates.
    pub fn fastest_from(&self, x: &State) -> Rate {
        let [x1, dx1, x2, dx2] = *x;
        let parts = [
            0.5 * (self.k1 + self.k2) * x1 * x1,
            0.5 * self.m1 * dx1 * dx1,
            0.5 * self.k2 * x2 * x2,
            0.5 * self.m2 * dx2 * dx2,
        ];
        let energy = 0.5 * self.m1 * dx1 * dx1
            + 0.5 * self.m2 * dx2 * dx2
            + 0.5 * self.k1 * x1 * x1
            + 0.5 * self.k2 * (x1 - x2) * (x1 - x2);
        let y_max = self.v + (2.0 * energy / self.m1).sqrt();
        let own = self.fastest();
        let reached = self.friction_rate(y_max);
        let belt = self.friction_rate(self.v);
        let rate = own.rate - belt.rate + reached.rate.max(belt.rate);
        if reached.rate <= belt.rate.max(own.rate - belt.rate) {
            return Rate { rate, ..own };
        }
        let mut k = 0;
        for i in 1..4 {
            if parts[i] > parts[k] {
                k = i;
            }
        }
        Rate {
            rate,
            cause: StiffCause::State(STATE_NAMES[k]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each term names its own cause: a stiff spring, a heavy damper, a
    /// large mu, a fast belt past vcr, a narrow Stribeck dip.
    #[test]
    fn the_dominant_term_names_its_cause() {
        let cause = |f: &dyn Fn(&mut Params)| {
            let mut p = Params::default();
            f(&mut p);
            p.fastest().cause
        };
        assert_eq!(cause(&|p| p.k1 = 1e12), StiffCause::Param("k1"));
        assert_eq!(cause(&|p| p.c2 = 1e8), StiffCause::Param("c2"));
        assert_eq!(cause(&|p| p.mu = 1e5), StiffCause::Param("mu"));
        assert_eq!(cause(&|p| p.g = 1e6), StiffCause::Param("g"));
        assert_eq!(cause(&|p| p.v = 300.0), StiffCause::Param("v"));
        assert_eq!(cause(&|p| p.vcr = 1e-5), StiffCause::Param("vcr"));
        let stribeck = |vs: f64| FrictionKind::Stribeck {
            kinetic_ratio: 0.5,
            stribeck_velocity: vs,
        };
        assert_eq!(
            cause(&|p| p.friction = stribeck(1e-6)),
            StiffCause::Param("stribeck_velocity")
        );
        let heavy = Params::default().with_ratios(1e9, 0.75);
        assert_eq!(heavy.fastest().cause, StiffCause::Param("k2"));
        assert_eq!(heavy.fastest().cause.through_ratios(&heavy), Some("beta"));
    }

    /// The friction term counts mu: mu g / vcr at low speed (the Jacobian's
    /// x1' entry), so mu = 1e10 is 3.5e10 /s.
    #[test]
    fn the_friction_rate_counts_mu() {
        let p = Params::paper(1.0, 1e10);
        let r = p.friction_rate(p.v).rate;
        assert!((r - 1e10 * 9.81 / 2.8).abs() < 1e-6 * r, "{r}");
        assert_eq!(Params::paper(1.0, 0.0).friction_rate(1.0).rate, 0.0);
    }

    /// A state's energy raises the velocities the cubic law is evaluated
    /// at; the component holding it is named. The default start adds
    /// nothing beyond 2 v.
    #[test]
    fn a_far_state_is_stiff_and_named() {
        let p = Params::default();
        let far = p.fastest_from(&[1e10, 0.0, 0.0, 0.0]);
        assert!(far.rate > 1e20, "{}", far.rate);
        assert_eq!(far.cause, StiffCause::State("x1"));
        let fast = p.fastest_from(&[0.0, 0.0, 0.0, -1e5]);
        assert_eq!(fast.cause, StiffCause::State("dx2"));
        let rest = p.fastest_from(&[0.0, -1.0, 0.0, 0.0]);
        assert!((rest.rate - p.fastest_rate()).abs() < 1e-9 * p.fastest_rate());
    }
}
