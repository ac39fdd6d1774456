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
    /// Stribeck law: kinetic/static friction ratio in [0, 1] (default 0.5;
    /// only with --friction stribeck).
    #[arg(long, allow_hyphen_values = true)]
    pub stribeck_ratio: Option<f64>,
    /// Stribeck law: characteristic velocity (m/s) (default 0.5; only with
    /// --friction stribeck).
    #[arg(long, allow_hyphen_values = true)]
    pub stribeck_velocity: Option<f64>,
}

/// The Stribeck law's defaults when its flags are not given.
const STRIBECK_DEFAULT: f64 = 0.5;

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
        p.friction = self.friction_kind()?;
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
            check_point_with(&p, true)?;
        }
        Ok(p)
    }

    /// The friction law the flags select; a law's own flags given with
    /// another law do nothing, so they are refused.
    fn friction_kind(&self) -> Result<FrictionKind, CliError> {
        let law = self.friction.as_deref().unwrap_or("cubic");
        let stribeck_flags = [
            ("--stribeck-ratio", self.stribeck_ratio),
            ("--stribeck-velocity", self.stribeck_velocity),
        ];
        if law != "stribeck" {
            if let Some((flag, _)) = stribeck_flags.iter().find(|(_, v)| v.is_some()) {
                return Err(CliError::Usage(format!(
                    "{flag} sets the Stribeck law and does nothing with --friction {law}:                      --stribeck-ratio and --stribeck-velocity need --friction stribeck"
                )));
            }
        }
        if law != "cubic" && self.vcr.is_some() {
            return Err(CliError::Usage(format!(
                "--vcr is the cubic law's critical velocity and does nothing with --friction                  {law}: drop it, or use --friction cubic"
            )));
        }
        Ok(match law {
            "coulomb" => FrictionKind::Coulomb,
            "stribeck" => FrictionKind::Stribeck {
                kinetic_ratio: self.stribeck_ratio.unwrap_or(STRIBECK_DEFAULT),
                stribeck_velocity: self.stribeck_velocity.unwrap_or(STRIBECK_DEFAULT),
            },
            _ => FrictionKind::Cubic,
        })
    }
}

pub use crate::model::STATE_LIMIT;

/// Validates one parameter point the same way for every command: the
/// model's own checks, named by flag, and an equilibrium displacement
/// mu m1 g / k1 within [`STATE_LIMIT`] (past it forces overflow and every
/// answer would be inf or NaN).
pub fn check_point(p: &Params) -> Result<(), CliError> {
    check_point_with(p, false)
}

/// [`check_point`]; `ratios`: m2 and k2 were set by --beta and --gamma, so
/// a refusal caused by them names those flags.
fn check_point_with(p: &Params, ratios: bool) -> Result<(), CliError> {
    p.validate()
        .map_err(|e| CliError::Usage(flag_message(&e, p, ratios)))?;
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

/// The flag a model field is set by (the state's components are --x0's).
fn flag_of(name: &str) -> String {
    match name {
        "x1" | "dx1" | "x2" | "dx2" => format!("--x0 component {name}"),
        other => format!("--{}", other.replace('_', "-")),
    }
}

/// A model refusal in the CLI's words (see [`ModelError::message`]).
pub(crate) fn flag_message(e: &ModelError, p: &Params, ratios: bool) -> String {
    e.message(p, ratios, &flag_of)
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
