//! The impact layer's flow: free flight, the jump map, chattering and
//! contact (see the [module docs](super)).

use crate::model::{Params, State};
use crate::sim::{Deferred, EventKind, Flow, Jump, Mode, SimError};

use super::super::BodyStriker;
use super::super::EffectReport;
use super::{ImpactEvent, ImpactLaw, ImpactReport, ImpactTally, CHATTER};

/// A closing velocity at most this fraction of the velocity scale
/// (v + |x1'| + |x2'|) is a graze.
const GRAZE: f64 = 1e-9;

/// Eq. (1) with the striker and the impact law: state `[x1, x1', x2, x2']`.
#[derive(Debug, Clone)]
pub struct Impacting {
    inner: BodyStriker,
    law: ImpactLaw,
    contact: bool,
    tally: ImpactTally,
}

impl Impacting {
    /// The law must be valid (see [`ImpactLaw::validate`]).
    pub fn new(p: Params, law: ImpactLaw) -> Self {
        Self {
            inner: BodyStriker::new(p),
            law,
            contact: false,
            tally: ImpactTally::default(),
        }
    }

    /// The free-flight layer this one wraps.
    pub(super) fn body(&self) -> &BodyStriker {
        &self.inner
    }

    pub fn law(&self) -> ImpactLaw {
        self.law
    }

    pub fn tally(&self) -> ImpactTally {
        self.tally
    }

    /// Whether striker and body are in contact (g = 0 held).
    pub fn in_contact(&self) -> bool {
        self.contact
    }

    /// The gap function g = delta - (x2 - x1).
    #[inline]
    pub fn gap(&self, x: &State) -> f64 {
        self.law.gap - (x[2] - x[0])
    }

    pub(super) fn masses(&self) -> (f64, f64, f64) {
        let p = self.params();
        (p.m1, p.m2, p.m1 + p.m2)
    }

    /// Spring, dashpot and friction forces on the body (F1) and on the
    /// striker (F2) with the body in a slip mode.
    #[inline]
    fn forces(&self, mode: Mode, x: &State) -> (f64, f64) {
        let p = self.params();
        let f1 = -p.k1 * x[0] - p.k2 * (x[0] - x[2]) - self.inner.field().slip(mode, x);
        let f2 = -p.c2 * x[3] - p.k2 * (x[2] - x[0]);
        (f1, f2)
    }

    /// Free-flight relative acceleration w' = x2'' - x1'' (> 0 pushes the
    /// two together); a stuck body does not accelerate.
    pub fn closing_acceleration(&self, mode: Mode, x: &State) -> f64 {
        let (m1, m2, _) = self.masses();
        let (f1, f2) = self.forces(mode, x);
        match mode {
            Mode::Stick => f2 / m2,
            _ => f2 / m2 - f1 / m1,
        }
    }

    /// The contact force lambda (>= 0 compressive) in contact.
    pub fn contact_force(&self, mode: Mode, x: &State) -> f64 {
        let (m1, m2, m) = self.masses();
        let (f1, f2) = self.forces(mode, x);
        match mode {
            Mode::Stick => f2,
            _ => (m1 * f2 - m2 * f1) / m,
        }
    }

    /// Gradient of the contact force in the mechanical state.
    pub(super) fn contact_force_gradient(&self, mode: Mode, x: &State) -> State {
        let p = self.params();
        let df2 = [p.k2, 0.0, -p.k2, -p.c2];
        if mode == Mode::Stick {
            return df2;
        }
        let dfr = self.inner.field().slip_slope(mode, x);
        let df1 = [-(p.k1 + p.k2), -dfr, p.k2, 0.0];
        let (m1, m2, m) = self.masses();
        std::array::from_fn(|k| (m1 * df2[k] - m2 * df1[k]) / m)
    }

    /// A velocity below which a closing motion is a touch (graze).
    fn graze_velocity(&self, x: &State) -> f64 {
        GRAZE * (self.params().v + x[1].abs() + x[3].abs()) + 1e-300
    }

    /// A contact force this small is zero: at a rest on the release
    /// boundary (a zero gap at the equilibrium) rounding must not make the
    /// pair separate and rejoin.
    fn force_tolerance(&self) -> f64 {
        let p = self.params();
        1e-12 * (p.m1 + p.m2) * p.g
    }

    /// A gap below which g counts as zero (rounding of the positions).
    fn gap_tolerance(&self, x: &State) -> f64 {
        1e-12 * (self.law.gap + x[0].abs() + x[2].abs()) + 1e-300
    }

    /// Removes the relative velocity w (and the gap residue g) keeping the
    /// momentum and the centre of mass; a stuck body keeps its velocity and
    /// place (the belt takes the rounding-level impulse).
    fn join(&self, mode: Mode, x: &mut State) {
        let (_, m2, m) = self.masses();
        let w = x[3] - x[1];
        let g = self.gap(x);
        if mode == Mode::Stick {
            x[3] = x[1];
            x[2] = x[0] + self.law.gap;
        } else {
            x[1] += m2 * w / m;
            x[3] = x[1];
            x[0] -= m2 * g / m;
            x[2] = x[0] + self.law.gap;
        }
    }

    /// Already separating at g = 0 (a slow rebound, w < 0): the rounding of
    /// the located zero can leave g a few ulps negative, and with |w| that
    /// small the next steps would find the same "touch" again and again
    /// (a Zeno stall of grazes). Moves the pair apart to g = 4 ulps of the
    /// positions (about 1e-17 m, keeping the centre of mass; a stuck body
    /// stays on the belt), so the opening motion shows at once.
    fn open_gap(&self, mode: Mode, x: &mut State) {
        let (m1, m2, m) = self.masses();
        let margin = 4.0 * f64::EPSILON * (self.law.gap + x[0].abs() + x[2].abs());
        let s = margin - self.gap(x);
        if s <= 0.0 {
            return;
        }
        if mode == Mode::Stick {
            x[2] -= s;
        } else {
            x[0] += m2 * s / m;
            x[2] -= m1 * s / m;
        }
        for _ in 0..4 {
            if self.gap(x) > 0.0 {
                break;
            }
            x[2] -= f64::EPSILON * x[2].abs().max(f64::MIN_POSITIVE);
        }
    }

    /// Newton's law and the chattering check at g = 0 in free flight.
    fn impact(&mut self, mode: Mode, x: &mut State) -> Jump {
        let w = x[3] - x[1];
        if w <= self.graze_velocity(x) {
            if w > 0.0 {
                let (m1, m2, m) = self.masses();
                if mode == Mode::Stick {
                    x[3] = x[1];
                } else {
                    x[1] += m2 * w / m;
                    x[3] -= m1 * w / m;
                }
            } else {
                self.open_gap(mode, x);
            }
            self.tally.grazes += 1;
            return Jump::now(ImpactEvent::Graze);
        }
        let before = [x[1], x[3]];
        let (m1, m2, m) = self.masses();
        let r = self.law.restitution;
        let reduced = m1 * m2 / m;
        let blow = 0.5 * reduced * w * w;
        let mut after = *x;
        after[1] += m2 * (1.0 + r) * w / m;
        after[3] -= m1 * (1.0 + r) * w / m;
        let rel = after[1] + self.params().v;
        let mode_after = if rel > 0.0 {
            Mode::SlipPos
        } else if rel < 0.0 {
            Mode::SlipNeg
        } else {
            mode
        };
        let a = self.closing_acceleration(mode_after, &after);
        let tau = 2.0 * r * w / (a * (1.0 - r));
        self.tally.impacts += 1;
        self.tally.sum_w += w;
        self.tally.max_w = self.tally.max_w.max(w);
        if r < 1.0 && a > 0.0 && tau <= CHATTER * self.params().fast_period() {
            // The rest of the series: its impulses sum to the momentum
            // exchange that ends the relative motion.
            x[1] += m2 * w / m;
            x[3] = x[1];
            x[2] = x[0] + self.law.gap;
            self.contact = true;
            self.tally.chatter_sums += 1;
            self.tally.contacts += 1;
            self.tally.dissipated += blow;
            self.tally.delivered += blow / (1.0 - r * r);
            return Jump {
                event: ImpactEvent::Impact { before }.into(),
                then: Some(Deferred {
                    after: tau,
                    event: ImpactEvent::Contact.into(),
                }),
            };
        }
        *x = after;
        self.tally.dissipated += (1.0 - r * r) * blow;
        self.tally.delivered += blow;
        Jump::now(ImpactEvent::Impact { before })
    }
}

impl Flow<4> for Impacting {
    fn params(&self) -> &Params {
        self.inner.params()
    }

    fn set_params(&mut self, p: Params) {
        self.inner.set_params(p);
    }

    #[inline]
    fn rhs(&self, mode: Mode, x: &[f64; 4], dx: &mut [f64; 4]) {
        if !self.contact {
            self.inner.rhs(mode, x, dx);
            return;
        }
        let p = self.params();
        let (_, _, m) = self.masses();
        match mode {
            Mode::Stick => {
                dx[0] = -p.v;
                dx[1] = 0.0;
            }
            _ => {
                let fr = self.inner.field().slip(mode, x);
                dx[0] = x[1];
                dx[1] = (-p.k1 * x[0] - p.c2 * x[3] - fr) / m;
            }
        }
        dx[2] = x[3];
        dx[3] = dx[1];
    }

    #[inline]
    fn mechanical(&self, y: &[f64; 4]) -> State {
        *y
    }

    fn lift(&self, x: &State) -> [f64; 4] {
        *x
    }

    #[inline]
    fn spring_force(&self, x: &State) -> f64 {
        if self.contact {
            let p = self.params();
            p.k1 * x[0] + p.c2 * x[1]
        } else {
            self.inner.spring_force(x)
        }
    }

    fn spring_gradient(&self) -> State {
        if self.contact {
            let p = self.params();
            [p.k1, p.c2, 0.0, 0.0]
        } else {
            self.inner.spring_gradient()
        }
    }

    #[inline]
    fn friction(&self, mode: Mode, x: &State) -> f64 {
        self.inner.field().friction(mode, x, self.spring_force(x))
    }

    #[inline]
    fn guard_count(&self) -> usize {
        1
    }

    #[inline]
    fn guard(&self, _i: usize, mode: Mode, x: &[f64; 4]) -> f64 {
        if self.contact {
            self.contact_force(mode, x) + self.force_tolerance()
        } else {
            self.gap(x)
        }
    }

    #[inline]
    fn guard_slope(&self, _i: usize, mode: Mode, x: &[f64; 4], dx: &[f64; 4]) -> f64 {
        if self.contact {
            let n = self.contact_force_gradient(mode, x);
            n[0] * dx[0] + n[1] * dx[1] + n[2] * dx[2] + n[3] * dx[3]
        } else {
            dx[0] - dx[2]
        }
    }

    fn guard_before(&self, _i: usize) -> bool {
        // The gap must not be entered; a tensile contact force is what
        // separates the two.
        !self.contact
    }

    fn jump(&mut self, _i: usize, mode: Mode, x: &mut [f64; 4]) -> Jump {
        if !self.contact {
            return self.impact(mode, x);
        }
        self.contact = false;
        self.tally.releases += 1;
        Jump::now(ImpactEvent::Release)
    }

    fn settle(&mut self, mode: Mode, x: &mut [f64; 4]) -> Option<EventKind> {
        if self.contact {
            if self.contact_force(mode, x) < -self.force_tolerance() {
                self.contact = false;
                self.tally.releases += 1;
                return Some(ImpactEvent::Release.into());
            }
            return None;
        }
        let w = x[3] - x[1];
        if self.gap(x).abs() <= self.gap_tolerance(x)
            && w.abs() <= self.graze_velocity(x)
            // The contact force the pair would carry: joined unless it is
            // clearly tensile (the release threshold), so two bodies resting
            // together with no force between them stay joined.
            && self.contact_force(mode, x) >= -self.force_tolerance()
        {
            self.join(mode, x);
            self.contact = true;
            self.tally.contacts += 1;
            return Some(ImpactEvent::Contact.into());
        }
        None
    }

    #[inline]
    fn constrain(&self, x: &mut [f64; 4]) {
        if self.contact {
            x[3] = x[1];
        }
    }

    fn start(&mut self, x: &State) -> Result<(), SimError> {
        let g = self.gap(x);
        if g < -self.gap_tolerance(x) {
            return Err(SimError::Setting {
                name: "x0",
                why: format!(
                    "the striker starts inside the body: x2 - x1 = {} m exceeds the gap {} m",
                    x[2] - x[0],
                    self.law.gap
                ),
            });
        }
        self.contact = false;
        Ok(())
    }

    fn report(&self, _y: &[f64; 4], r: &mut EffectReport) {
        r.impact = Some(ImpactReport {
            law: self.law,
            tally: self.tally,
            in_contact: self.contact,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Newton's law conserves momentum, reverses w by r and loses
    /// 1/2 mu (1 - r^2) w^2, to rounding.
    #[test]
    fn jump_map_closed_form() {
        let p = Params::paper(5.0, 0.3);
        for r in [0.0, 0.3, 0.8, 1.0] {
            let mut f = Impacting::new(
                p,
                ImpactLaw {
                    gap: 1e-3,
                    restitution: r,
                },
            );
            let x0 = [0.0, -0.2, 1e-3, 0.7];
            let mut x = x0;
            let j = f.impact(Mode::SlipPos, &mut x);
            assert!(j.event.is(ImpactEvent::Impact { before: [0.0; 2] }));
            let (m1, m2) = (p.m1, p.m2);
            let w = x0[3] - x0[1];
            let mom0 = m1 * x0[1] + m2 * x0[3];
            let mom1 = m1 * x[1] + m2 * x[3];
            assert!((mom1 - mom0).abs() <= 4.0 * f64::EPSILON * mom0.abs().max(m2 * w));
            assert!(((x[3] - x[1]) + r * w).abs() <= 8.0 * f64::EPSILON * w);
            let ke = |x: &State| 0.5 * (m1 * x[1] * x[1] + m2 * x[3] * x[3]);
            let loss = 0.5 * m1 * m2 / (m1 + m2) * (1.0 - r * r) * w * w;
            assert!(
                (ke(&x0) - ke(&x) - loss).abs() <= 1e-13 * ke(&x0),
                "r {r}: {} vs {loss}",
                ke(&x0) - ke(&x)
            );
            assert_eq!([x[0], x[2]], [x0[0], x0[2]]);
            assert!((f.tally().dissipated - loss).abs() <= 1e-13 * ke(&x0));
        }
    }

    /// The contact force's analytic gradient matches central differences.
    #[test]
    fn contact_force_gradient_matches_differences() {
        let p = Params::paper(1.0, 0.3);
        let f = Impacting::new(
            p,
            ImpactLaw {
                gap: 1e-3,
                restitution: 0.5,
            },
        );
        let x = [-0.004, 0.3, -0.003, 0.3];
        for mode in [Mode::SlipPos, Mode::SlipNeg, Mode::Stick] {
            let n = f.contact_force_gradient(mode, &x);
            for k in 0..4 {
                let h = 1e-7;
                let (mut a, mut b) = (x, x);
                a[k] += h;
                b[k] -= h;
                let fd = (f.contact_force(mode, &a) - f.contact_force(mode, &b)) / (2.0 * h);
                assert!((fd - n[k]).abs() < 1e-5 * (1.0 + fd.abs()), "{mode} {k}");
            }
        }
    }

    /// Bad laws are refused with the parameter's name.
    #[test]
    fn law_validation() {
        let bad = |gap, restitution| {
            ImpactLaw { gap, restitution }
                .validate()
                .unwrap_err()
                .to_string()
        };
        assert!(bad(-1e-3, 0.5).contains("gap"));
        assert!(bad(f64::NAN, 0.5).contains("gap"));
        assert!(bad(1e-3, 1.5).contains("restitution"));
        assert!(bad(1e-3, f64::INFINITY).contains("restitution"));
        assert!(ImpactLaw {
            gap: 0.0,
            restitution: 0.0
        }
        .validate()
        .is_ok());
    }
}
