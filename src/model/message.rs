//! A model refusal in the user's words: each caller (the command line,
//! the scene loader) says how a field is spelled where the user wrote it.

use super::{FrictionKind, ModelError, Params, StiffCause};

/// The value of a model field (or ratio) in `p`.
fn value_of(name: &str, p: &Params) -> f64 {
    let (r, vs) = match p.friction {
        FrictionKind::Stribeck {
            kinetic_ratio,
            stribeck_velocity,
        } => (kinetic_ratio, stribeck_velocity),
        _ => (f64::NAN, f64::NAN),
    };
    match name {
        "m1" => p.m1,
        "m2" => p.m2,
        "k1" => p.k1,
        "k2" => p.k2,
        "c2" => p.c2,
        "vcr" => p.vcr,
        "g" => p.g,
        "v" => p.v,
        "mu" => p.mu,
        "beta" => p.beta(),
        "gamma" => p.gamma(),
        "stribeck_ratio" => r,
        "stribeck_velocity" => vs,
        _ => f64::NAN,
    }
}

impl ModelError {
    /// The refusal in the caller's words: `name` turns a model field
    /// ("mu", "stribeck_ratio", "beta", "x1") into what the user wrote (a
    /// flag, a scene key); a stiff set names the field behind the dominant
    /// term and which way to move it. `ratios`: m2 and k2 were set by the
    /// Section 6 ratios, so those are named instead.
    pub fn message(&self, p: &Params, ratios: bool, name: &dyn Fn(&str) -> String) -> String {
        let flag_of = name;
        match self {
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
            ModelError::StateNotFinite { name, value } => {
                format!("{} must be finite, got {value}", flag_of(name))
            }
            ModelError::StateOutOfRange {
                name,
                value,
                limit,
                unit,
            } => format!(
                "{} = {value:e} {unit} is out of range: the state must stay within {limit:.0e} {unit}",
                flag_of(name)
            ),
            ModelError::TooStiff { rate, limit, cause } => {
                let cause = match cause {
                    StiffCause::State(name) => format!(
                        "{}: the velocities its energy reaches make the friction that steep; start \
                         nearer the equilibrium",
                        flag_of(name)
                    ),
                    StiffCause::Param(name) => {
                        let name = cause.through_ratios(p).filter(|_| ratios).unwrap_or(name);
                        let raise = matches!(
                            name,
                            "m1" | "m2" | "vcr" | "stribeck_ratio" | "stribeck_velocity"
                        );
                        format!(
                            "{} = {:e}: {} it",
                            flag_of(name),
                            value_of(name, p),
                            if raise { "raise" } else { "lower" }
                        )
                    }
                };
                format!(
                    "the model is too stiff: its fastest rate is {rate:.3e} /s, over the {limit:.0e} /s \
                     an explicit integrator can step in reasonable time (the paper's is 37 /s); the \
                     cause is {cause}"
                )
            }
            ModelError::ScalesApart {
                ratio,
                limit,
                cause,
            } => {
                let name = match cause {
                    _ if ratios => "gamma",
                    StiffCause::Param(name) | StiffCause::State(name) => name,
                };
                let raise = name != "m2";
                format!(
                    "the striker's natural frequency sqrt(k2/m2) is {ratio:.3e} times slower than the \
                     model's fastest rate (at most {limit:.0e}): one striker period would take over \
                     {limit:.0e} steps; the cause is {} = {:e}: {} it",
                    flag_of(name),
                    value_of(name, p),
                    if raise { "raise" } else { "lower" }
                )
            }
            ModelError::Setting { name, why } => format!("{} {why}", flag_of(name)),
        }
    }
}
