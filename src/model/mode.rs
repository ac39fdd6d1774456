use serde::{Deserialize, Serialize};

/// Which smooth vector field of the Filippov system is active.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Mode {
    /// y = x1' + v > 0: the body lags the belt, friction pushes it along.
    SlipPos,
    /// y < 0: the body overtakes the belt.
    SlipNeg,
    /// y = 0: the body moves with the belt, friction balances the springs.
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
