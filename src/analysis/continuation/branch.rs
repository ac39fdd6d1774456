//! The one branch type of every one-parameter continuation: its points,
//! its special points and why each leg ended (impacting orbits, and the
//! cycles without impacts as `impacts: 0`).

use num_complex::Complex64;
use serde::Serialize;

use crate::model::{Mode, State};

/// A point of a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    pub value: f64,
    /// The section state: just before the first impact, or at x1' = 0
    /// rising for a cycle without impacts.
    pub x0: State,
    pub period: f64,
    pub impacts: usize,
    /// Closing velocities w- of the period's impacts (m/s).
    pub impact_velocities: Vec<f64>,
    /// Eigenvalues of the map's Jacobian, largest modulus first.
    pub multipliers: Vec<Complex64>,
    pub stable: bool,
    /// Energy of the blows per second (W).
    pub delivered_power: f64,
    /// Least gap of a near miss between impacts (m; inf: none).
    pub near_miss: f64,
    /// Least y = x1' + v over the period (0 when the body sticks).
    pub min_y: f64,
    /// The cycle's segment sequence (without impacts; empty with them):
    /// a change is a sliding bifurcation.
    #[serde(skip)]
    pub segments: Vec<Mode>,
}

/// What happens at a special point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpecialKind {
    /// A real multiplier through +1.
    Fold,
    /// A real multiplier through -1.
    PeriodDoubling,
    /// A complex pair through the unit circle.
    NeimarkSacker,
    /// A near miss reaches the gap: a new impact is born.
    Grazing,
    /// The least y reaches 0: the body starts to stick.
    StickOnset,
}

impl SpecialKind {
    /// The short tag beside a special point on a branch plot (the PNG's
    /// and the app's).
    pub fn tag(self) -> &'static str {
        match self {
            SpecialKind::Fold => "F",
            SpecialKind::PeriodDoubling => "PD",
            SpecialKind::NeimarkSacker => "NS",
            SpecialKind::Grazing => "G",
            SpecialKind::StickOnset => "S",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            SpecialKind::Fold => "fold",
            SpecialKind::PeriodDoubling => "period doubling",
            SpecialKind::NeimarkSacker => "Neimark-Sacker",
            SpecialKind::Grazing => "grazing",
            SpecialKind::StickOnset => "stick onset (grazing-sliding)",
        }
    }
}

/// A located special point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpecialPoint {
    pub kind: SpecialKind,
    pub value: f64,
    /// The branch points it lies between (indices into the branch).
    pub between: (usize, usize),
    /// The multipliers there (bisected points), or at the nearer branch
    /// point (grazing, stick onset).
    pub multipliers: Vec<Complex64>,
}

/// Why a leg of the branch ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum BranchEnd {
    /// It left the range at this value.
    LeftRange { value: f64 },
    /// The corrector failed with ever shorter steps: the orbit vanishes or
    /// changes type (a graze, a contact) near this value.
    Vanished { value: f64, why: String },
    /// The step budget was spent.
    Budget { value: f64 },
    /// A near miss grazed at this value: a new impact is born and the
    /// orbit of this many impacts ends.
    Grazed { value: f64 },
}

impl BranchEnd {
    /// The value the leg ended at.
    pub fn value(&self) -> f64 {
        match self {
            BranchEnd::LeftRange { value }
            | BranchEnd::Vanished { value, .. }
            | BranchEnd::Budget { value }
            | BranchEnd::Grazed { value } => *value,
        }
    }

    /// Why the leg ended, in words, `param` named and the value to
    /// `digits` decimals (None: in full) (the CLI's stderr and CSV
    /// comments, the app's status line).
    pub fn describe(&self, param: &str, digits: Option<usize>) -> String {
        let at = match digits {
            Some(d) => format!("{param} = {:.*}", d, self.value()),
            None => format!("{param} = {}", self.value()),
        };
        match self {
            BranchEnd::LeftRange { .. } => format!("left the range at {at}"),
            BranchEnd::Vanished { why, .. } => format!("ended at {at}: {why}"),
            BranchEnd::Budget { .. } => format!("spent its steps at {at}"),
            BranchEnd::Grazed { .. } => {
                format!("grazed at {at}: a near miss reaches the gap, a new impact is born")
            }
        }
    }
}

/// A branch: its points in order of the arc, the special points, and why
/// each leg (towards the range's start, towards its end) ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    pub param: &'static str,
    pub points: Vec<BranchPoint>,
    pub specials: Vec<SpecialPoint>,
    pub ends: Vec<BranchEnd>,
}
