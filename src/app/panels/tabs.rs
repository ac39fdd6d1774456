//! The tabs of the analysis area: the regime map, the Studies panel, the
//! bifurcation diagram, the live spectrum or the 3-D phase view above the
//! readout (one at a time, so the 900x600 window
//! keeps its layout).

/// Which panel the analysis area shows above the readout.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AnalysisTab {
    #[default]
    Map,
    Studies,
    /// The bifurcation diagram along one parameter.
    Diagram,
    Spectrum,
    /// The 3-D time-contained phase view.
    Phase3d,
}

impl AnalysisTab {
    pub const ALL: [AnalysisTab; 5] = [
        AnalysisTab::Map,
        AnalysisTab::Studies,
        AnalysisTab::Diagram,
        AnalysisTab::Spectrum,
        AnalysisTab::Phase3d,
    ];

    pub fn name(self) -> &'static str {
        match self {
            AnalysisTab::Map => "Map",
            AnalysisTab::Studies => "Studies",
            AnalysisTab::Diagram => "Diagram",
            AnalysisTab::Spectrum => "Spectrum",
            AnalysisTab::Phase3d => "3-D",
        }
    }

    /// The tab row; `map` says whether the scene shows the map at all.
    pub fn ui(&mut self, ui: &mut egui::Ui, map: bool) {
        if !map && *self == AnalysisTab::Map {
            *self = AnalysisTab::Studies;
        }
        ui.horizontal_wrapped(|ui| {
            for t in AnalysisTab::ALL {
                if t == AnalysisTab::Map && !map {
                    continue;
                }
                if ui.selectable_label(*self == t, t.name()).clicked() {
                    *self = t;
                }
            }
        });
    }
}

/// What the Diagram tab shows: the orbit diagram along a line, the
/// branch of the current orbit continued along it, or the design map over
/// two parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DiagramView {
    #[default]
    Orbits,
    Branch,
    Design,
}

impl DiagramView {
    /// The views' switch, atop the tab.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.selectable_value(self, DiagramView::Orbits, "orbit diagram");
            ui.selectable_value(self, DiagramView::Branch, "branch");
            ui.selectable_value(self, DiagramView::Design, "design");
        });
    }
}
