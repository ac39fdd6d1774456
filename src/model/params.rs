use serde::{Deserialize, Serialize};

use nalgebra::{Matrix4, RowVector4};

use super::stiffness::{Rate, STATE_NAMES};
use super::{Friction, FrictionKind, Mode, ModelError, State};
use super::{MAX_RATE, MAX_SCALE_RATIO, STATE_LIMIT, VELOCITY_LIMIT};

/// The paper's Section 5 values.
pub const PAPER_K1: f64 = 156_250.0;
pub const PAPER_K2: f64 = 35_156.0;
pub const PAPER_M1: f64 = 250.0;
pub const PAPER_M2: f64 = 100.0;
pub const PAPER_C2: f64 = 250.0;
pub const PAPER_VCR: f64 = 2.8;
pub const PAPER_G: f64 = 9.81;

/// Physical parameters of Eq. (1)-(2), SI units.
///
/// `v` (belt speed) and `mu` (friction coefficient) are the user's; the rest
/// default to the paper's values. The Section 6 form uses the mass ratio
/// `beta = m2/m1` and frequency ratio `gamma = omega2/omega1` with
/// `omega1 = sqrt(k1/m1)`, `omega2 = sqrt(k2/m2)`, keeping `m1` and `k1`.
///
/// Special values: `v = 0` is a belt at rest, so the body can only ring down
/// and stick (no drive, no self-excitation). For `v >= vcr` the friction
/// characteristic has a non-negative slope at `y = v`, so friction damps and
/// the slipping equilibrium is stable (no stick-slip): both are valid inputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Params {
    /// Body mass (kg).
    pub m1: f64,
    /// Striker mass (kg).
    pub m2: f64,
    /// Main spring, body to frame (N/m).
    pub k1: f64,
    /// Secondary spring, body to lever (N/m).
    pub k2: f64,
    /// Dashpot of the lever (N s/m).
    pub c2: f64,
    /// Critical relative velocity of the friction law (m/s).
    pub vcr: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Belt speed (m/s).
    pub v: f64,
    /// Friction coefficient.
    pub mu: f64,
    /// Which friction characteristic replaces sgn-weighted Eq. (2).
    pub friction: FrictionKind,
}

impl Default for Params {
    /// The paper's parameters at a stick-slip point (v = 1 m/s, mu = 0.3).
    fn default() -> Self {
        Self {
            m1: PAPER_M1,
            m2: PAPER_M2,
            k1: PAPER_K1,
            k2: PAPER_K2,
            c2: PAPER_C2,
            vcr: PAPER_VCR,
            g: PAPER_G,
            v: 1.0,
            mu: 0.3,
            friction: FrictionKind::Cubic,
        }
    }
}

impl Params {
    /// The paper's parameters with the given belt speed and friction coefficient.
    pub fn paper(v: f64, mu: f64) -> Self {
        Self {
            v,
            mu,
            ..Self::default()
        }
    }

    /// Natural frequency of the body on its main spring, sqrt(k1/m1) (rad/s).
    pub fn omega1(&self) -> f64 {
        (self.k1 / self.m1).sqrt()
    }

    /// Natural frequency of the striker on its spring, sqrt(k2/m2) (rad/s).
    pub fn omega2(&self) -> f64 {
        (self.k2 / self.m2).sqrt()
    }

    /// Mass ratio m2/m1.
    pub fn beta(&self) -> f64 {
        self.m2 / self.m1
    }

    /// Frequency ratio omega2/omega1.
    pub fn gamma(&self) -> f64 {
        self.omega2() / self.omega1()
    }

    /// Sets m2 and k2 from the Section 6 ratios, keeping m1 and k1.
    pub fn set_ratios(&mut self, beta: f64, gamma: f64) {
        let omega1 = self.omega1();
        self.m2 = beta * self.m1;
        self.k2 = self.m2 * (gamma * omega1).powi(2);
    }

    /// Returns a copy with m2 and k2 set from the Section 6 ratios.
    pub fn with_ratios(mut self, beta: f64, gamma: f64) -> Self {
        self.set_ratios(beta, gamma);
        self
    }

    /// Normal-force scale of the friction law, mu m1 g (N): the largest
    /// static friction force.
    pub fn static_friction(&self) -> f64 {
        self.mu * self.m1 * self.g
    }

    /// The friction law these parameters select.
    pub fn friction_law(&self) -> Friction {
        Friction::from_params(self)
    }

    /// Squared fastest natural frequency bound of Eq. (1),
    /// (k1 + k2)/m1 + k2/m2 (the trace of the stiffness part, >= the
    /// largest eigenvalue), in rad^2/s^2.
    fn fast_omega_squared(&self) -> f64 {
        (self.k1 + self.k2) / self.m1 + self.k2 / self.m2
    }

    /// The fastest natural period, 2 pi / sqrt((k1 + k2)/m1 + k2/m2) (s):
    /// the time scale budgets and step limits are measured in.
    pub fn fast_period(&self) -> f64 {
        std::f64::consts::TAU / self.fast_omega_squared().sqrt()
    }

    /// Largest integration step: a fifth of the fastest natural period
    /// (damping c2/m2 counted as a rate), so that no pair steps over a whole
    /// oscillation at loose tolerances.
    pub fn max_step(&self) -> f64 {
        let w = self.fast_omega_squared().sqrt() + self.c2 / self.m2;
        (std::f64::consts::TAU / w) / 5.0
    }

    /// Friction force Fr of the smooth field of a slip mode at relative
    /// velocity y, extended past y = 0 (0 in stick, where the force is the
    /// constraint's). `law` is [`Params::friction_law`], passed in because
    /// hot loops resolve it once.
    #[inline]
    pub fn slip_friction(&self, law: &Friction, mode: Mode, y: f64) -> f64 {
        law.slip_force(self.static_friction(), mode, y)
    }

    /// dFr/dy of a slip mode's smooth branch at relative velocity y (see
    /// [`Friction::slip_slope`]).
    #[inline]
    pub fn slip_friction_slope(&self, law: &Friction, mode: Mode, y: f64) -> f64 {
        law.slip_slope(self.static_friction(), mode, y)
    }

    /// The Jacobian of Eq. (1)'s field in `mode` at x (the slip modes'
    /// smooth branches; in stick x1' = -v is imposed so the x1, x1' rows
    /// vanish).
    pub fn jacobian(&self, mode: Mode, x: &State) -> Matrix4<f64> {
        let slope = match mode {
            Mode::Stick => None,
            _ => Some(self.slip_friction_slope(&self.friction_law(), mode, x[1] + self.v)),
        };
        self.jacobian_at_slope(slope)
    }

    /// The Jacobian of Eq. (1)'s field for a friction slope dFr/dy (None:
    /// stick). The rows are written here once; the Hopf analysis varies the
    /// slope directly.
    pub fn jacobian_at_slope(&self, slip_slope: Option<f64>) -> Matrix4<f64> {
        let mut j = Matrix4::zeros();
        if let Some(dfr) = slip_slope {
            j.set_row(0, &RowVector4::new(0.0, 1.0, 0.0, 0.0));
            j.set_row(
                1,
                &RowVector4::new(
                    -(self.k1 + self.k2) / self.m1,
                    -dfr / self.m1,
                    self.k2 / self.m1,
                    0.0,
                ),
            );
        }
        j.set_row(2, &RowVector4::new(0.0, 0.0, 0.0, 1.0));
        j.set_row(
            3,
            &RowVector4::new(
                self.k2 / self.m2,
                0.0,
                -self.k2 / self.m2,
                -self.c2 / self.m2,
            ),
        );
        j
    }

    /// Checks every value; the error names the first bad parameter.
    pub fn validate(&self) -> Result<(), ModelError> {
        let all = [
            ("m1", self.m1),
            ("m2", self.m2),
            ("k1", self.k1),
            ("k2", self.k2),
            ("c2", self.c2),
            ("vcr", self.vcr),
            ("g", self.g),
            ("v", self.v),
            ("mu", self.mu),
        ];
        for (name, value) in all {
            if !value.is_finite() {
                return Err(ModelError::NotFinite { name, value });
            }
        }
        for (name, value) in [
            ("m1", self.m1),
            ("m2", self.m2),
            ("k1", self.k1),
            ("k2", self.k2),
            ("vcr", self.vcr),
            ("g", self.g),
        ] {
            if value <= 0.0 {
                return Err(ModelError::NotPositive { name, value });
            }
        }
        for (name, value) in [("c2", self.c2), ("mu", self.mu), ("v", self.v)] {
            if value < 0.0 {
                return Err(ModelError::Negative { name, value });
            }
        }
        self.friction.validate()?;
        let Rate { rate, cause } = self.fastest();
        if rate.is_nan() || rate > MAX_RATE {
            return Err(ModelError::TooStiff {
                rate,
                limit: MAX_RATE,
                cause,
            });
        }
        let (ratio, cause) = self.scale_ratio();
        if ratio.is_nan() || ratio > MAX_SCALE_RATIO {
            return Err(ModelError::ScalesApart {
                ratio,
                limit: MAX_SCALE_RATIO,
                cause,
            });
        }
        Ok(())
    }

    /// Checks an initial state against these (valid) parameters: finite,
    /// displacements within [`STATE_LIMIT`], velocities within
    /// [`VELOCITY_LIMIT`], and the velocities its energy reaches within
    /// [`MAX_RATE`] ([`Params::fastest_from`]). The error names the component.
    pub fn validate_state(&self, x: &State) -> Result<(), ModelError> {
        for (k, (name, value)) in STATE_NAMES.into_iter().zip(*x).enumerate() {
            if !value.is_finite() {
                return Err(ModelError::StateNotFinite { name, value });
            }
            let (limit, unit) = if k % 2 == 0 {
                (STATE_LIMIT, "m")
            } else {
                (VELOCITY_LIMIT, "m/s")
            };
            if value.abs() > limit {
                return Err(ModelError::StateOutOfRange {
                    name,
                    value,
                    limit,
                    unit,
                });
            }
        }
        let Rate { rate, cause } = self.fastest_from(x);
        if rate.is_nan() || rate > MAX_RATE {
            return Err(ModelError::TooStiff {
                rate,
                limit: MAX_RATE,
                cause,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's defaults give beta = 0.4 and gamma = 0.75 (omega1 = 25 rad/s).
    #[test]
    fn paper_ratios() {
        let p = Params::default();
        assert!((p.omega1() - 25.0).abs() < 1e-12);
        assert!((p.beta() - 0.4).abs() < 1e-15);
        assert!((p.gamma() - (35_156.0f64 / 100.0).sqrt() / 25.0).abs() < 1e-15);
    }

    /// The paper's fastest rate is about 37 /s (the bound 33.4 rad/s on
    /// the natural frequencies, c2/m2 = 2.5 /s, friction slope mu g / vcr
    /// = 1.05 /s); stiff sets past MAX_RATE are refused, each term on its
    /// own (mu counted: its slope is a term of the Jacobian), and a set
    /// just under the limit is accepted.
    #[test]
    fn too_stiff_sets_are_refused() {
        let p = Params::default();
        let omega = p.fast_omega_squared().sqrt();
        let expect = omega + 2.5 + 0.3 * 9.81 / 2.8;
        assert!(
            (p.fastest_rate() - expect).abs() < 1e-12,
            "{}",
            p.fastest_rate()
        );
        assert!(p.validate().is_ok());
        let stiff = |f: &dyn Fn(&mut Params)| {
            let mut q = Params::default();
            f(&mut q);
            matches!(q.validate(), Err(ModelError::TooStiff { .. }))
        };
        assert!(stiff(&|q| q.c2 = 1e308));
        assert!(stiff(&|q| q.c2 = 2.0 * MAX_RATE * q.m2));
        assert!(!stiff(&|q| q.c2 = 0.5 * MAX_RATE * q.m2));
        assert!(stiff(&|q| q.vcr = 1e-300));
        assert!(stiff(&|q| q.k1 = 1e15));
        assert!(stiff(&|q| q.mu = 1e10));
        assert!(!stiff(&|q| q.mu = 1e4));
        // The cubic law's slope grows as v^2 / vcr^3 past vcr.
        assert!(stiff(&|q| {
            q.vcr = 0.01;
            q.v = 4.0;
        }));
        assert!(!stiff(&|q| q.friction = FrictionKind::Coulomb));
        assert!(stiff(&|q| *q = q.with_ratios(1e9, 0.75)));
    }

    /// A striker whose own period is a million fast steps long (gamma =
    /// 1e-9) is refused naming k2; gamma = 1e-3 is not.
    #[test]
    fn a_striker_far_slower_than_the_fastest_rate_is_refused() {
        let slow = Params::default().with_ratios(0.4, 1e-9);
        assert!(matches!(
            slow.validate(),
            Err(ModelError::ScalesApart {
                cause: crate::model::StiffCause::Param("k2"),
                ..
            })
        ));
        assert!(Params::default().with_ratios(0.4, 1e-3).validate().is_ok());
    }

    /// Initial states out of range are refused naming the component: too
    /// far, too fast, or reaching velocities where the friction is stiff.
    #[test]
    fn far_states_are_refused() {
        let p = Params::default();
        assert!(p.validate_state(&[0.0, -1.0, 0.0, 0.0]).is_ok());
        assert!(p.validate_state(&[1.0, 0.0, 0.1, 2.0]).is_ok());
        let err = |x: State| p.validate_state(&x).unwrap_err();
        assert!(matches!(
            err([1e300, 0.0, 0.0, 0.0]),
            ModelError::StateOutOfRange { name: "x1", .. }
        ));
        assert!(matches!(
            err([0.0, 0.0, 0.0, -1e7]),
            ModelError::StateOutOfRange { name: "dx2", .. }
        ));
        assert!(matches!(
            err([1e5, 0.0, 0.0, 0.0]),
            ModelError::TooStiff {
                cause: crate::model::StiffCause::State("x1"),
                ..
            }
        ));
        let coulomb = Params {
            friction: FrictionKind::Coulomb,
            ..p
        };
        assert!(coulomb.validate_state(&[1e5, 0.0, 0.0, 0.0]).is_ok());
    }

    /// Setting the ratios and reading them back round-trips.
    #[test]
    fn ratios_round_trip() {
        let p = Params::default().with_ratios(0.3, 1.2);
        assert!((p.beta() - 0.3).abs() < 1e-14);
        assert!((p.gamma() - 1.2).abs() < 1e-14);
        assert_eq!(p.m1, PAPER_M1);
        assert_eq!(p.k1, PAPER_K1);
    }

    /// Each class of bad value is refused with the parameter's name.
    #[test]
    fn validation_names_the_parameter() {
        let bad = |f: fn(&mut Params)| {
            let mut p = Params::default();
            f(&mut p);
            p.validate().unwrap_err()
        };
        assert!(matches!(
            bad(|p| p.m1 = 0.0),
            ModelError::NotPositive { name: "m1", .. }
        ));
        assert!(matches!(
            bad(|p| p.k2 = -1.0),
            ModelError::NotPositive { name: "k2", .. }
        ));
        assert!(matches!(
            bad(|p| p.c2 = -1.0),
            ModelError::Negative { name: "c2", .. }
        ));
        assert!(matches!(
            bad(|p| p.vcr = 0.0),
            ModelError::NotPositive { name: "vcr", .. }
        ));
        assert!(matches!(
            bad(|p| p.mu = -0.1),
            ModelError::Negative { name: "mu", .. }
        ));
        assert!(matches!(
            bad(|p| p.v = -1.0),
            ModelError::Negative { name: "v", .. }
        ));
        assert!(matches!(
            bad(|p| p.v = f64::NAN),
            ModelError::NotFinite { name: "v", .. }
        ));
        assert!(matches!(
            bad(|p| p.k1 = f64::INFINITY),
            ModelError::NotFinite { name: "k1", .. }
        ));
        assert!(Params::paper(0.0, 0.0).validate().is_ok());
        assert!(Params::paper(5.0, 0.3).validate().is_ok());
    }
}
