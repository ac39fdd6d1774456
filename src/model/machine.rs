//! A point of the whole machine: the physical parameters and, with the
//! impact effect on, the impact law; and the parameters a diagram or a
//! continuation can vary, the physical ones and the law's.

use serde::Serialize;

use super::{ImpactLaw, ModelError, ParamName, Params};

/// The physical parameters and the impact law (None: impacts off).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Machine {
    pub params: Params,
    pub impact: Option<ImpactLaw>,
}

impl Machine {
    pub fn new(params: Params, impact: Option<ImpactLaw>) -> Self {
        Self { params, impact }
    }

    /// Checks the parameters and the law.
    pub fn validate(&self) -> Result<(), ModelError> {
        self.params.validate()?;
        self.impact.as_ref().map_or(Ok(()), ImpactLaw::validate)
    }
}

/// A parameter of the machine: a physical one, or the impact law's gap or
/// restitution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum MachineParam {
    Physical(ParamName),
    Gap,
    Restitution,
}

impl MachineParam {
    /// Every one, in the order the help lists them.
    pub const ALL: [MachineParam; 8] = [
        MachineParam::Physical(ParamName::V),
        MachineParam::Physical(ParamName::Mu),
        MachineParam::Physical(ParamName::Beta),
        MachineParam::Physical(ParamName::Gamma),
        MachineParam::Physical(ParamName::C2),
        MachineParam::Physical(ParamName::Vcr),
        MachineParam::Gap,
        MachineParam::Restitution,
    ];

    /// The flag's and the field's name: "v", "mu", ..., "gap", "restitution".
    pub fn name(self) -> &'static str {
        match self {
            MachineParam::Physical(p) => p.name(),
            MachineParam::Gap => "gap",
            MachineParam::Restitution => "restitution",
        }
    }

    /// An axis label with the unit: "v (m/s)", "gap (m)", "restitution".
    pub fn label(self) -> String {
        match self {
            MachineParam::Physical(p) => p.label(),
            MachineParam::Gap => "gap (m)".into(),
            MachineParam::Restitution => "restitution".into(),
        }
    }

    /// The parameter named `s` (case-insensitive), or a message listing
    /// the names.
    pub fn parse(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|q| q.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| {
                let names: Vec<&str> = Self::ALL.iter().map(|q| q.name()).collect();
                format!("unknown parameter `{s}`: one of {}", names.join(", "))
            })
    }

    /// The value in `m` (None for the law's with impacts off).
    pub fn get(self, m: &Machine) -> Option<f64> {
        match self {
            MachineParam::Physical(p) => Some(p.get(&m.params)),
            MachineParam::Gap => m.impact.map(|l| l.gap),
            MachineParam::Restitution => m.impact.map(|l| l.restitution),
        }
    }

    /// `m` with this parameter at `x`, validated.
    pub fn with(self, m: &Machine, x: f64) -> Result<Machine, ModelError> {
        let mut out = *m;
        // beta and gamma set m2 and k2 from x and x^2: a negative ratio
        // would read back as its opposite, so it is refused here.
        let ratio = matches!(
            self,
            MachineParam::Physical(ParamName::Beta | ParamName::Gamma)
        );
        if ratio && !(x.is_finite() && x > 0.0) {
            return Err(ModelError::Setting {
                name: self.name(),
                why: format!("must be positive, got {x}"),
            });
        }
        match self {
            MachineParam::Physical(p) => out.params = p.with(&m.params, x),
            MachineParam::Gap | MachineParam::Restitution => {
                let Some(law) = out.impact.as_mut() else {
                    return Err(ModelError::Setting {
                        name: self.name(),
                        why: "is the impact law's, but impacts are off (give --impact-gap)".into(),
                    });
                };
                if self == MachineParam::Gap {
                    law.gap = x;
                } else {
                    law.restitution = x;
                }
            }
        }
        out.validate()?;
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A ratio that `with` cannot read back (beta or gamma not positive)
    /// is refused, naming the parameter.
    #[test]
    fn non_positive_ratios_are_refused() {
        let m = Machine::new(Params::default(), None);
        for q in [ParamName::Beta, ParamName::Gamma] {
            for x in [-1.0, 0.0, f64::NAN] {
                let e = MachineParam::Physical(q).with(&m, x).unwrap_err();
                assert!(e.to_string().contains(q.name()), "{e}");
            }
        }
        let g = MachineParam::Physical(ParamName::Gamma)
            .with(&m, 0.7)
            .unwrap();
        assert!((g.params.gamma() - 0.7).abs() < 1e-12);
    }

    /// Every parameter reads back what `with` set; the law's are refused
    /// with impacts off, and names parse case-insensitively.
    #[test]
    fn with_then_get_round_trips() {
        let law = ImpactLaw {
            gap: 0.03,
            restitution: 0.5,
        };
        let m = Machine::new(Params::default(), Some(law));
        for q in MachineParam::ALL {
            let x = 0.8 * q.get(&m).unwrap();
            let got = q.get(&q.with(&m, x).unwrap()).unwrap();
            assert!((got - x).abs() <= 1e-12 * x.abs(), "{q:?}");
            assert_eq!(MachineParam::parse(&q.name().to_uppercase()), Ok(q));
        }
        let plain = Machine::new(Params::default(), None);
        assert!(MachineParam::Gap.with(&plain, 0.01).is_err());
        assert_eq!(MachineParam::Gap.get(&plain), None);
        assert!(MachineParam::parse("zeta")
            .unwrap_err()
            .contains("restitution"));
        assert!(MachineParam::Restitution.with(&m, 1.5).is_err());
    }
}
