//! The physical-parameter flags shared by every subcommand.

use clap::Args;

use crate::model::{FrictionKind, ModelError, Params};

use super::CliError;

/// Physical parameters; unset flags keep the paper's values.
#[derive(Debug, Clone, Default, Args)]
pub struct ParamArgs {
    /// Belt speed v (m/s).
    #[arg(long, allow_hyphen_values = true)]
    pub v: Option<f64>,
    /// Friction coefficient mu.
    #[arg(long, allow_hyphen_values = true)]
    pub mu: Option<f64>,
    #[command(flatten)]
    pub shape: ShapeArgs,
}

/// The physical-parameter flags except v and mu (commands that sweep v and
/// mu take these alone).
#[derive(Debug, Clone, Default, Args)]
pub struct ShapeArgs {
    /// Mass ratio beta = m2/m1 (sets m2, keeps m1).
    #[arg(long, conflicts_with = "m2", allow_hyphen_values = true)]
    pub beta: Option<f64>,
    /// Frequency ratio gamma = omega2/omega1 (sets k2, keeps m1 and k1).
    #[arg(long, conflicts_with = "k2", allow_hyphen_values = true)]
    pub gamma: Option<f64>,
    #[command(flatten)]
    pub body: BodyArgs,
}

/// The physical-parameter flags except v, mu, beta and gamma (the studies
/// sweep those four under the same names).
#[derive(Debug, Clone, Default, Args)]
pub struct BodyArgs {
    /// Body mass m1 (kg).
    #[arg(long, allow_hyphen_values = true)]
    pub m1: Option<f64>,
    /// Striker mass m2 (kg).
    #[arg(long, allow_hyphen_values = true)]
    pub m2: Option<f64>,
    /// Main spring k1 (N/m).
    #[arg(long, allow_hyphen_values = true)]
    pub k1: Option<f64>,
    /// Secondary spring k2 (N/m).
    #[arg(long, allow_hyphen_values = true)]
    pub k2: Option<f64>,
    /// Dashpot c2 (N s/m).
    #[arg(long, allow_hyphen_values = true)]
    pub c2: Option<f64>,
    /// Critical relative velocity vcr (m/s).
    #[arg(long, allow_hyphen_values = true)]
    pub vcr: Option<f64>,
    /// Gravitational acceleration g (m/s^2).
    #[arg(long, allow_hyphen_values = true)]
    pub g: Option<f64>,
    /// Friction law: cubic (the paper's Eq. (2)), coulomb, or stribeck.
    #[arg(long, value_parser = ["cubic", "coulomb", "stribeck"])]
    pub friction: Option<String>,
    /// Stribeck law: kinetic/static friction ratio in [0, 1].
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub stribeck_ratio: f64,
    /// Stribeck law: characteristic velocity (m/s).
    #[arg(long, default_value_t = 0.5, allow_hyphen_values = true)]
    pub stribeck_velocity: f64,
}

impl ParamArgs {
    /// The parameters these flags describe, validated.
    pub fn params(&self) -> Result<Params, CliError> {
        self.shape.params_with(self.v, self.mu)
    }
}

impl ShapeArgs {
    /// The parameters these flags describe (v and mu at the paper's
    /// defaults), validated.
    pub fn params(&self) -> Result<Params, CliError> {
        self.params_with(None, None)
    }

    /// The parameters with the given v and mu (unset: the paper's), validated.
    pub fn params_with(&self, v: Option<f64>, mu: Option<f64>) -> Result<Params, CliError> {
        self.body.params_with(v, mu, self.beta, self.gamma)
    }
}

impl BodyArgs {
    /// The parameters these flags describe with the given v, mu, beta and
    /// gamma (unset: the paper's values), validated.
    pub fn params_with(
        &self,
        v: Option<f64>,
        mu: Option<f64>,
        beta: Option<f64>,
        gamma: Option<f64>,
    ) -> Result<Params, CliError> {
        let mut p = Params::default();
        let set = |slot: &mut f64, v: Option<f64>| {
            if let Some(v) = v {
                *slot = v;
            }
        };
        set(&mut p.v, v);
        set(&mut p.mu, mu);
        set(&mut p.m1, self.m1);
        set(&mut p.m2, self.m2);
        set(&mut p.k1, self.k1);
        set(&mut p.k2, self.k2);
        set(&mut p.c2, self.c2);
        set(&mut p.vcr, self.vcr);
        set(&mut p.g, self.g);
        p.friction = match self.friction.as_deref() {
            None | Some("cubic") => FrictionKind::Cubic,
            Some("coulomb") => FrictionKind::Coulomb,
            Some(_) => FrictionKind::Stribeck {
                kinetic_ratio: self.stribeck_ratio,
                stribeck_velocity: self.stribeck_velocity,
            },
        };
        check_point(&p)?;
        if beta.is_some() || gamma.is_some() {
            let beta = beta.unwrap_or(p.beta());
            let gamma = gamma.unwrap_or(p.gamma());
            for (name, value) in [("beta", beta), ("gamma", gamma)] {
                if !value.is_finite() || value <= 0.0 {
                    return Err(CliError::Usage(format!(
                        "--{name} must be a positive number, got {value}"
                    )));
                }
            }
            p.set_ratios(beta, gamma);
            check_point(&p)?;
        }
        Ok(p)
    }
}

/// The largest displacement (m) a state or an equilibrium may have: 10^6
/// times the paper's metre scale, so that spring forces and their products
/// stay far from overflow (a larger value is a typo, not a machine).
pub const STATE_LIMIT: f64 = 1e6;

/// Validates one parameter point the same way for every command: the
/// model's own checks, named by flag, and an equilibrium displacement
/// mu m1 g / k1 within [`STATE_LIMIT`] (past it forces overflow and every
/// answer would be inf or NaN).
pub fn check_point(p: &Params) -> Result<(), CliError> {
    p.validate().map_err(|e| flag_error(&e, p))?;
    let x = p.static_friction() / p.k1;
    if x.is_nan() || x > STATE_LIMIT {
        return Err(CliError::Usage(format!(
            "--mu = {:e} gives a static friction displacement mu m1 g / k1 = {x:.3e} m, over the \
             {STATE_LIMIT:.0e} m this model can represent; lower --mu (or --g, --m1), or raise --k1",
            p.mu
        )));
    }
    Ok(())
}

/// The flag a model field is set by.
fn flag_of(name: &str) -> String {
    match name {
        "kinetic_ratio" => "--stribeck-ratio".into(),
        "stribeck_velocity" => "--stribeck-velocity".into(),
        other => format!("--{other}"),
    }
}

/// A model refusal in the CLI's words: the flag, and for a stiff set the
/// term that makes it stiff.
fn flag_error(e: &ModelError, p: &Params) -> CliError {
    let msg = match e {
        ModelError::NotFinite { name, value } => {
            format!("{} must be a finite number, got {value}", flag_of(name))
        }
        ModelError::NotPositive { name, value } => {
            format!("{} must be > 0, got {value}", flag_of(name))
        }
        ModelError::Negative { name, value } => {
            format!("{} must be >= 0, got {value}", flag_of(name))
        }
        ModelError::OutOfRange { name, value, why } => {
            format!("{} = {value} is out of range: {why}", flag_of(name))
        }
        ModelError::TooStiff { rate, limit } => format!(
            "the parameters make the model too stiff: its fastest rate is {rate:.3e} /s, over the \
             {limit:.0e} /s an explicit integrator can step in reasonable time (the paper's is \
             39 /s); the cause is {}",
            stiff_cause(p)
        ),
        other => other.to_string(),
    };
    CliError::Usage(msg)
}

/// Which term of [`Params::fastest_rate`] dominates, and the flags that set it.
fn stiff_cause(p: &Params) -> &'static str {
    let springs = ((p.k1 + p.k2) / p.m1 + p.k2 / p.m2).sqrt();
    let damping = p.c2 / p.m2;
    let (slope, friction) = match p.friction {
        FrictionKind::Cubic if p.v * p.v / p.vcr.powi(2) > 1.0 => (
            p.v * p.v / p.vcr.powi(3),
            "the friction slope at the belt speed: lower --v or --g, or raise --vcr",
        ),
        FrictionKind::Cubic => (1.0 / p.vcr, "the friction slope: lower --g or raise --vcr"),
        FrictionKind::Coulomb => (0.0, "the friction slope"),
        FrictionKind::Stribeck {
            kinetic_ratio,
            stribeck_velocity,
        } => (
            (1.0 - kinetic_ratio) / stribeck_velocity,
            "the Stribeck slope: raise --stribeck-velocity or --stribeck-ratio, or lower --g",
        ),
    };
    let friction_rate = p.g * slope;
    if springs.is_nan() || springs >= damping.max(friction_rate) {
        "the springs: lower --k1, --k2 or --gamma, or raise --m1, --m2 or --beta"
    } else if damping >= friction_rate {
        "the damping c2/m2: lower --c2 or raise --m2 or --beta"
    } else {
        friction
    }
}

/// A sweep `A:B:N`: N values from A to B inclusive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub start: f64,
    pub end: f64,
    pub count: usize,
}

impl Range {
    /// The N values, without float noise ([`crate::analysis::grid_value`]).
    pub fn values(&self) -> impl Iterator<Item = f64> + '_ {
        let (a, b, n) = (self.start, self.end, self.count);
        (0..n).map(move |i| crate::analysis::grid_value(a, b, n, i))
    }
}

/// Parses `A:B:N` (clap value parser).
pub fn parse_range(s: &str) -> Result<Range, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let [a, b, n] = parts.as_slice() else {
        return Err(format!("expected A:B:N, got `{s}`"));
    };
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{t}` is not a finite number"))
    };
    let (start, end) = (num(a)?, num(b)?);
    let count: usize = n
        .trim()
        .parse()
        .map_err(|_| format!("`{n}` is not a whole number of points"))?;
    if count == 0 || count > 1_000_000 {
        return Err(format!(
            "the number of points must be in 1..=1000000, got {count}"
        ));
    }
    Ok(Range { start, end, count })
}

/// The impact effect's flags (`simulate`, `classify`, `map`): one place for
/// their names, help and validation.
#[derive(Debug, Clone, Default, Args)]
pub struct ImpactArgs {
    /// Switch impacts on: the gap delta (m) between striker and body,
    /// g = delta - (x2 - x1). Classifications then give the impacting
    /// regimes (impact-1, impact-2, impact-3+, chatter-contact).
    #[arg(long, allow_hyphen_values = true)]
    pub impact_gap: Option<f64>,
    /// Coefficient of restitution r in [0, 1] of the impacts.
    #[arg(
        long,
        default_value_t = 0.5,
        allow_hyphen_values = true,
        requires = "impact_gap"
    )]
    pub restitution: f64,
}

impl ImpactArgs {
    /// The impact law asked for (None without `--impact-gap`), validated.
    pub fn law(&self) -> Result<Option<crate::sim::effects::ImpactLaw>, CliError> {
        let Some(gap) = self.impact_gap else {
            return Ok(None);
        };
        let law = crate::sim::effects::ImpactLaw {
            gap,
            restitution: self.restitution,
        };
        law.validate()
            .map_err(|e| CliError::Usage(format!("--impact-gap / --restitution: {e}")))?;
        Ok(Some(law))
    }
}
