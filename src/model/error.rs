use thiserror::Error;

/// Why a parameter set or an initial state was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ModelError {
    #[error("parameter `{name}` must be a finite number, got {value}")]
    NotFinite { name: &'static str, value: f64 },
    #[error("parameter `{name}` must be > 0, got {value}")]
    NotPositive { name: &'static str, value: f64 },
    #[error("parameter `{name}` must be >= 0, got {value}")]
    Negative { name: &'static str, value: f64 },
    #[error("parameter `{name}` = {value} is out of range: {why}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        why: &'static str,
    },
    #[error(
        "the parameters make the model too stiff: its fastest rate is {rate:.3e} /s, over the \
         {limit:.0e} /s an explicit integrator can step in reasonable time (the paper's is 39 /s); \
         lower k1, k2, c2 or g, or raise the masses or vcr"
    )]
    TooStiff { rate: f64, limit: f64 },
    /// A setting of the machine (the impact law) out of its range.
    #[error("invalid setting `{name}`: {why}")]
    Setting { name: &'static str, why: String },
    #[error("initial state component `{name}` must be finite, got {value}")]
    StateNotFinite { name: &'static str, value: f64 },
}
