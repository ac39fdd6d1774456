//! Every PNG figure: the Fig. 3 diagram and regime maps, and the panels,
//! 3-D curves and cell maps of the studies (plotters on a bitmap, the
//! embedded font).

pub mod diagram;
mod error;
pub mod palette;
pub mod panels;
pub mod studies;

pub use diagram::{diagram_title, draw_diagram};
pub use error::FigureError;
