//! The regime of a point (with or without impacts) and regime maps over a
//! (v, mu) grid: every cell classified from the stuck start (brute force),
//! or coarse to fine with warm starts from the neighbours' cycles
//! (adaptive), with the cells' classes and CSV rows.

pub(super) mod adaptive;
mod coexisting;
mod labels;
mod map_lyapunov;
pub(super) mod regime_map;

pub use crate::model::{grid_value, grid_values, MapExtent};
pub use adaptive::{refined_map, refined_map_levels, MapLevel, MapResult, MapStrategy};
pub use coexisting::{cell_basin_spec, coexisting_cells};
pub use labels::{fig3_labels_on, FIG3_LABELS};
pub use map_lyapunov::{map_lambda1, map_lyapunov_settings};
pub use regime_map::{
    map_csv, map_header, regime_map, regime_map_rows, MapCell, MapClass, MAP_EVIDENCE_COLUMNS,
    MAX_MAP_CELLS,
};
