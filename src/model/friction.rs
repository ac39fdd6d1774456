//! Friction characteristics F = mu m1 g phi(y) for a relative velocity y != 0.
//!
//! Every law is normalised so that phi(0+) = 1 and phi(-y) = -phi(y): the
//! static limit is then always mu m1 g, and at y = 0 the force is the
//! set-valued Filippov inclusion of Eq. (3), handled by the simulator.

use serde::{Deserialize, Serialize};

use super::{Mode, ModelError, Params};

/// A friction characteristic phi(y) for y != 0 (odd, phi(0+) = 1).
pub trait FrictionLaw {
    /// phi(y), the force per unit mu m1 g.
    fn phi(&self, y: f64) -> f64;
    /// d phi / d y, for the Jacobian and the Hopf analysis.
    fn dphi(&self, y: f64) -> f64;
}

/// Which law a scene or a command line selects (serialisable).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "law")]
pub enum FrictionKind {
    /// The paper's Eq. (2): (1 - |y|/vcr + |y|^3/(3 vcr^3)) sgn(y).
    #[default]
    Cubic,
    /// Constant dry friction sgn(y).
    Coulomb,
    /// Stribeck: (r + (1 - r) exp(-|y|/vs)) sgn(y), kinetic/static ratio r.
    Stribeck {
        /// Written `stribeck_ratio` (the flag's name); `kinetic_ratio`
        /// is still read.
        #[serde(rename = "stribeck_ratio", alias = "kinetic_ratio")]
        kinetic_ratio: f64,
        stribeck_velocity: f64,
    },
}

impl FrictionKind {
    pub(crate) fn validate(&self) -> Result<(), ModelError> {
        if let FrictionKind::Stribeck {
            kinetic_ratio,
            stribeck_velocity,
        } = *self
        {
            if !kinetic_ratio.is_finite() || !(0.0..=1.0).contains(&kinetic_ratio) {
                return Err(ModelError::OutOfRange {
                    name: "stribeck_ratio",
                    value: kinetic_ratio,
                    why: "must lie in [0, 1]",
                });
            }
            if !stribeck_velocity.is_finite() || stribeck_velocity <= 0.0 {
                return Err(ModelError::NotPositive {
                    name: "stribeck_velocity",
                    value: stribeck_velocity,
                });
            }
        }
        Ok(())
    }
}

/// A friction law with its numbers resolved; cheap to copy into a hot loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Friction {
    Cubic { inv_vcr: f64 },
    Coulomb,
    Stribeck { ratio: f64, inv_vs: f64 },
}

impl Friction {
    pub fn from_params(p: &Params) -> Self {
        match p.friction {
            FrictionKind::Cubic => Friction::Cubic {
                inv_vcr: 1.0 / p.vcr,
            },
            FrictionKind::Coulomb => Friction::Coulomb,
            FrictionKind::Stribeck {
                kinetic_ratio,
                stribeck_velocity,
            } => Friction::Stribeck {
                ratio: kinetic_ratio,
                inv_vs: 1.0 / stribeck_velocity,
            },
        }
    }

    /// The friction force of a slip mode's smooth branch at relative
    /// velocity y under the normal-force scale n = mu m1 g: n phi(y) in
    /// slip+, -n phi(-y) in slip-, each extended past y = 0 (0 in stick,
    /// where the force is the constraint's). The one place the branches
    /// are written.
    #[inline]
    pub fn slip_force(&self, n: f64, mode: Mode, y: f64) -> f64 {
        match mode {
            Mode::SlipPos => n * self.magnitude(y),
            Mode::SlipNeg => -n * self.magnitude(-y),
            Mode::Stick => 0.0,
        }
    }

    /// dFr/dy of a slip mode's branch: both are mirror images of phi+, so
    /// the slope is n phi+'(|y|).
    #[inline]
    pub fn slip_slope(&self, n: f64, mode: Mode, y: f64) -> f64 {
        let a = if mode == Mode::SlipPos { y } else { -y };
        n * self.magnitude_slope(a)
    }

    /// The magnitude part phi(|y|) for |y| > 0 (even function).
    #[inline]
    pub fn magnitude(&self, a: f64) -> f64 {
        match *self {
            Friction::Cubic { inv_vcr } => {
                let r = a * inv_vcr;
                1.0 - r + r * r * r * (1.0 / 3.0)
            }
            Friction::Coulomb => 1.0,
            Friction::Stribeck { ratio, inv_vs } => ratio + (1.0 - ratio) * (-a * inv_vs).exp(),
        }
    }

    /// d phi(|y|) / d|y|.
    #[inline]
    pub fn magnitude_slope(&self, a: f64) -> f64 {
        match *self {
            Friction::Cubic { inv_vcr } => {
                let r = a * inv_vcr;
                inv_vcr * (r * r - 1.0)
            }
            Friction::Coulomb => 0.0,
            Friction::Stribeck { ratio, inv_vs } => -(1.0 - ratio) * inv_vs * (-a * inv_vs).exp(),
        }
    }
}

impl FrictionLaw for Friction {
    #[inline]
    fn phi(&self, y: f64) -> f64 {
        if y > 0.0 {
            self.magnitude(y)
        } else if y < 0.0 {
            -self.magnitude(-y)
        } else {
            0.0
        }
    }

    #[inline]
    fn dphi(&self, y: f64) -> f64 {
        self.magnitude_slope(y.abs())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every law is odd with phi(0+) = 1, so the static limit is mu m1 g.
    #[test]
    fn normalised_and_odd() {
        let laws = [
            Friction::Cubic { inv_vcr: 1.0 / 2.8 },
            Friction::Coulomb,
            Friction::Stribeck {
                ratio: 0.6,
                inv_vs: 2.0,
            },
        ];
        for law in laws {
            assert!((law.phi(1e-300) - 1.0).abs() < 1e-12);
            for y in [0.01, 0.5, 1.0, 2.8, 4.0] {
                assert_eq!(law.phi(-y), -law.phi(y));
            }
        }
    }

    /// The cubic law has its minimum 1/3 at y = vcr, where the slope vanishes.
    #[test]
    fn cubic_minimum_at_vcr() {
        let law = Friction::Cubic { inv_vcr: 1.0 / 2.8 };
        assert!((law.phi(2.8) - 1.0 / 3.0).abs() < 1e-15);
        assert!(law.dphi(2.8).abs() < 1e-15);
        assert!(law.dphi(1.0) < 0.0 && law.dphi(3.0) > 0.0);
    }

    /// The analytic slope matches a central difference.
    #[test]
    fn slope_matches_finite_difference() {
        let laws = [
            Friction::Cubic { inv_vcr: 1.0 / 2.8 },
            Friction::Stribeck {
                ratio: 0.6,
                inv_vs: 2.0,
            },
        ];
        for law in laws {
            for y in [0.3, 1.0, 2.0, -1.5] {
                let h = 1e-6;
                let fd = (law.phi(y + h) - law.phi(y - h)) / (2.0 * h);
                assert!((fd - law.dphi(y)).abs() < 1e-8, "{law:?} at {y}");
            }
        }
    }
}
