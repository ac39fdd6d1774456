//! The tabs of the analysis area: the regime map, the Studies panel or the
//! live spectrum above the readout (one at a time, so the 900x600 window
//! keeps its layout).

/// Which panel the analysis area shows above the readout.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum AnalysisTab {
    #[default]
    Map,
    Studies,
    Spectrum,
}

impl AnalysisTab {
    pub fn name(self) -> &'static str {
        match self {
            AnalysisTab::Map => "Map",
            AnalysisTab::Studies => "Studies",
            AnalysisTab::Spectrum => "Spectrum",
        }
    }

    /// The tab row; `map` says whether the scene shows the map at all.
    pub fn ui(&mut self, ui: &mut egui::Ui, map: bool) {
        if !map && *self == AnalysisTab::Map {
            *self = AnalysisTab::Studies;
        }
        ui.horizontal(|ui| {
            for t in [
                AnalysisTab::Map,
                AnalysisTab::Studies,
                AnalysisTab::Spectrum,
            ] {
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
