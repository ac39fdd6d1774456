//! Drawing the mechanism of the paper's Fig. 1 with wgpu, and rendering the
//! whole window off screen.
//!
//! * [`shape`]: the one instanced primitive (a rotated rounded box);
//! * [`mechanism`]: builds the shapes for one state (CPU only, no GPU);
//! * [`view`]: the world-to-screen transform (glam);
//! * [`overlay`]: the one kind of wgpu drawing inside egui's pass (a
//!   uniform, a growable item buffer, one draw call), created once;
//! * [`pipeline`]: the mechanism's overlay;
//! * [`callback`]: the egui paint callback that draws a copied frame;
//! * [`phase3d`], [`phase3d_camera`]: the 3-D time-contained phase view
//!   (x1, x1', t), its pipeline and its glam orbit camera;
//! * [`frame`]: one egui frame into a colour target (window and headless);
//! * [`headless`]: the same UI rendered into a texture and read back.

pub mod callback;
pub mod frame;
pub mod headless;
pub mod mechanism;
pub mod overlay;
pub mod phase3d;
pub mod phase3d_camera;
pub mod pipeline;
pub mod sequence;
pub mod shape;
pub mod view;

pub use callback::MechanismCallback;
pub use mechanism::{ImpactView, MechanismFrame, MechanismInput};
pub use pipeline::MechanismPipeline;
pub use shape::Shape;
pub use view::View;
