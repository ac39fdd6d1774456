//! The panels, one file each; each owns its state and draws itself from
//! the shared [`Session`], as egui's demo windows do.

pub mod basins;
pub mod branch;
pub mod controls;
pub mod design;
pub mod diagram;
pub mod error_bar;
pub mod job;
pub mod map;
pub mod mechanism;
pub mod phase;
pub mod phase3d;
pub mod readout;
pub mod save;
pub mod spectrum;
pub mod studies;
pub mod tabs;
pub mod top_bar;
pub mod traces;

use super::session::Session;

/// What every panel is: its own state, drawn with `ui` against the shared
/// session it reads and edits (as egui's demo: one `ui` per panel).
pub trait Panel {
    fn ui(&mut self, ui: &mut egui::Ui, session: &mut Session);
}

/// Every panel of the window.
#[derive(Default)]
pub struct Panels {
    pub top_bar: top_bar::TopBar,
    pub error_bar: error_bar::ErrorBar,
    pub controls: controls::Controls,
    pub map: map::MapPanel,
    pub readout: readout::Readout,
    pub body_phase: phase::Phase,
    pub striker_phase: phase::Phase,
    pub traces: traces::Traces,
    pub mechanism: mechanism::MechanismPanel,
    pub tab: tabs::AnalysisTab,
    pub studies: studies::StudiesPanel,
    pub diagram: diagram::DiagramPanel,
    /// The Diagram tab's view: the orbit diagram, the branch or the design map.
    pub diagram_view: tabs::DiagramView,
    pub branch: branch::BranchPanel,
    pub design: design::DesignPanel,
    pub spectrum: spectrum::LiveSpectrum,
    pub phase3d: phase3d::Phase3dPanel,
}

impl Panels {
    pub fn new() -> Self {
        Self {
            body_phase: phase::Phase::body(),
            striker_phase: phase::Phase::striker(),
            ..Default::default()
        }
    }

    /// Lets the panels whose state belongs to a scene follow a scene load
    /// (the per-frame logic calls it after [`Session::update`]).
    pub fn follow(&mut self, session: &Session) {
        self.map.follow(session);
        self.diagram.follow(session);
        self.branch.follow(session);
        self.design.follow(session);
    }
}
