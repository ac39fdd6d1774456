use serde::{Deserialize, Serialize};

/// Which smooth vector field of the Filippov system is active (serde
/// names as [`Mode::name`]: "slip+", "slip-", "stick").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Mode {
    /// y = x1' + v > 0: the body lags the belt, friction pushes it along.
    #[serde(rename = "slip+")]
    SlipPos,
    /// y < 0: the body overtakes the belt.
    #[serde(rename = "slip-")]
    SlipNeg,
    /// y = 0: the body moves with the belt, friction balances the springs.
    #[serde(rename = "stick")]
    Stick,
}

impl Mode {
    pub fn name(self) -> &'static str {
        match self {
            Mode::SlipPos => "slip+",
            Mode::SlipNeg => "slip-",
            Mode::Stick => "stick",
        }
    }

    pub fn is_stick(self) -> bool {
        self == Mode::Stick
    }
}

impl std::fmt::Display for Mode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
