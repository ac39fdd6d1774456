//! What the long-run motion is: its Lyapunov spectrum, and how it changes
//! along a parameter (bifurcation diagrams with attractor following).

mod diagram;
mod lyapunov;

pub use diagram::{
    diagram, diagram_each, period_of, validate as validate_diagram, DiagramColumn, DiagramSpec,
    Direction, SectionKind, SectionPoint,
};
pub(crate) use lyapunov::spectrum_from;
pub use lyapunov::{
    lyapunov_spectrum, Exponent, LyapunovSettings, LyapunovSpectrum, RunningEstimate,
};
