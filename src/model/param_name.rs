//! Which parameter a sweep or a continuation varies: one name for the
//! command line, the studies and the app's sweep panel.

use serde::{Deserialize, Serialize};

use super::Params;

/// A parameter by name. The serde names are the variants' ("V", "Mu", ...,
/// as the continuation's JSON has them); the command line (`--continue`)
/// takes the lower-case names of the parameters a cycle is continued in,
/// in the order its help lists them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, clap::ValueEnum)]
pub enum ParamName {
    // Plain comments: doc comments on the variants would become the
    // possible values' help and change `--help`.
    // Friction coefficient.
    Mu,
    // Belt speed.
    V,
    // Frequency ratio omega2 / omega1 (sets k2; m1, m2, k1 stay).
    Gamma,
    // Mass ratio m2 / m1 (sets m2 and k2, keeping gamma).
    #[value(skip)]
    Beta,
    // Damping of the striker's lever.
    #[value(skip)]
    C2,
    // Critical velocity of the friction law.
    #[value(skip)]
    Vcr,
}

impl ParamName {
    /// The parameters of the Section 6 sweeps, in the app's order.
    pub const SWEPT: [ParamName; 4] = [
        ParamName::V,
        ParamName::Mu,
        ParamName::Beta,
        ParamName::Gamma,
    ];

    /// The name of the flag and of the field: "v", "mu", "beta", ...
    pub fn name(self) -> &'static str {
        match self {
            ParamName::V => "v",
            ParamName::Mu => "mu",
            ParamName::Beta => "beta",
            ParamName::Gamma => "gamma",
            ParamName::C2 => "c2",
            ParamName::Vcr => "vcr",
        }
    }

    /// The unit ("" for the dimensionless ones).
    pub fn unit(self) -> &'static str {
        match self {
            ParamName::V | ParamName::Vcr => "m/s",
            ParamName::C2 => "N s/m",
            ParamName::Mu | ParamName::Beta | ParamName::Gamma => "",
        }
    }

    /// An axis label: the name and its unit, "v (m/s)", "mu".
    pub fn label(self) -> String {
        match self.unit() {
            "" => self.name().to_string(),
            unit => format!("{} ({unit})", self.name()),
        }
    }

    /// The parameter's value in `p`.
    pub fn get(self, p: &Params) -> f64 {
        match self {
            ParamName::V => p.v,
            ParamName::Mu => p.mu,
            ParamName::Beta => p.beta(),
            ParamName::Gamma => p.gamma(),
            ParamName::C2 => p.c2,
            ParamName::Vcr => p.vcr,
        }
    }

    /// `p` with this parameter at `x` (beta and gamma through the
    /// Section 6 ratios, keeping m1 and k1), not yet validated.
    pub fn with(self, p: &Params, x: f64) -> Params {
        match self {
            ParamName::V => Params { v: x, ..*p },
            ParamName::Mu => Params { mu: x, ..*p },
            ParamName::Beta => p.with_ratios(x, p.gamma()),
            ParamName::Gamma => p.with_ratios(p.beta(), x),
            ParamName::C2 => Params { c2: x, ..*p },
            ParamName::Vcr => Params { vcr: x, ..*p },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    /// Every parameter reads back what `with` set, and the command line
    /// takes exactly mu, v and gamma.
    #[test]
    fn with_then_get_round_trips() {
        let p = Params::default();
        for q in [
            ParamName::V,
            ParamName::Mu,
            ParamName::Beta,
            ParamName::Gamma,
            ParamName::C2,
            ParamName::Vcr,
        ] {
            let x = 1.25 * q.get(&p);
            assert!(
                (q.get(&q.with(&p, x)) - x).abs() <= 1e-12 * x.abs(),
                "{q:?}"
            );
        }
        let names: Vec<&str> = ParamName::value_variants()
            .iter()
            .map(|q| q.name())
            .collect();
        assert_eq!(names, ["mu", "v", "gamma"]);
        assert_eq!(ParamName::from_str("gamma", false), Ok(ParamName::Gamma));
        assert!(ParamName::from_str("beta", false).is_err());
        assert_eq!(ParamName::V.label(), "v (m/s)");
        assert_eq!(ParamName::Gamma.label(), "gamma");
    }
}
