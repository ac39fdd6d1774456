//! Every PNG figure (plotters on a bitmap, the embedded font), a layer
//! above the analysis: it draws what analysis decided and decides nothing.
//! The Fig. 3 diagram and regime maps (`regime_map`), the orbit diagram
//! (`orbit_diagram`), a branch (`branch`), the design map (`design`), the
//! panels, 3-D curves and cell maps the studies are drawn with (`panels`,
//! `studies`), and the palette entry each regime, class, curve and mode
//! takes, in the PNGs and the app's panels alike (`palette`; the colours
//! themselves are `crate::theme`'s).

pub mod branch;
pub mod design;
mod error;
pub mod orbit_diagram;
pub mod palette;
pub mod panels;
pub mod regime_map;
pub mod studies;

pub use branch::draw_branch;
pub use design::{draw_design, DesignPixel};
pub use error::FigureError;
pub use orbit_diagram::{draw_orbit_diagram, OrbitDiagram};
pub use regime_map::{draw_regime_map, regime_map_title};
