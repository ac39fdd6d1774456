//! Every PNG figure (plotters on a bitmap, the embedded font): the Fig. 3
//! diagram and regime maps (`diagram`), the panels, 3-D curves and cell
//! maps the studies are drawn with (`panels`, `studies`), and the palette
//! entry each regime, class, curve and mode takes, in the PNGs and the
//! app's panels alike (`palette`).

pub mod branch;
pub mod design;
pub mod diagram;
mod error;
pub mod orbit_diagram;
pub mod palette;
pub mod panels;
pub mod studies;

pub use branch::{draw_branch, BranchMeasure};
pub use design::{draw_design, DesignPixel};
pub use diagram::{diagram_title, draw_diagram};
pub use error::FigureError;
pub use orbit_diagram::{draw_orbit_diagram, OrbitDiagram};
