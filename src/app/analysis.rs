//! The background analysis the map and the readout show, on two
//! [`Worker`]s: the regime map with the Fig. 3 curves (slow, with progress;
//! cached per parameter set, as the map does not depend on the point's own
//! v and mu) and the classification of the current point (quick).

use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

use crate::analysis::{
    self, AnalysisError, AnalysisOptions, Cancel, Classification, Curve, MapCell, MapGrid,
};
use crate::model::Params;
use crate::scene::MapExtent;
use crate::sim::effects::ImpactLaw;

use super::worker::{Job, Worker};

/// A finished map: cells (row-major, mu rows of v columns) and curves.
#[derive(Debug, Clone)]
pub struct MapResult {
    pub extent: MapExtent,
    pub cells: Vec<MapCell>,
    pub curves: Vec<Curve>,
    /// Why the curves are missing, if they are (the map itself is there).
    pub curves_error: Option<AnalysisError>,
}

/// A classification and the point it belongs to.
#[derive(Debug, Clone)]
pub struct ClassifyResult {
    pub params: Params,
    /// The impact effect it was classified with (None: without impacts).
    pub impact: Option<ImpactLaw>,
    pub result: Result<Classification, AnalysisError>,
}

/// What a map depends on: every parameter but v and mu, the impact
/// effect and the extent.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapKey {
    shape: Params,
    impact: Option<ImpactLaw>,
    extent: MapExtent,
}

impl MapKey {
    pub fn new(p: &Params, impact: Option<ImpactLaw>, extent: &MapExtent) -> Self {
        Self {
            shape: Params {
                v: 0.0,
                mu: 0.0,
                ..*p
            },
            impact,
            extent: *extent,
        }
    }
}

/// Most maps kept (a few parameter sets one goes back and forth between).
const CACHE_SIZE: usize = 8;

fn map_cache() -> &'static Mutex<Vec<(MapKey, MapResult)>> {
    static CACHE: OnceLock<Mutex<Vec<(MapKey, MapResult)>>> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

type MapReply = Result<MapResult, AnalysisError>;

/// The two analysis workers and what they were last asked.
pub struct Analysis {
    map: Worker<(Params, Option<ImpactLaw>, MapExtent), MapReply>,
    classify: Worker<(Params, Option<ImpactLaw>), ClassifyResult>,
    map_key: Option<MapKey>,
    classified: Option<(Params, Option<ImpactLaw>)>,
}

impl Default for Analysis {
    fn default() -> Self {
        Self::new()
    }
}

impl Analysis {
    pub fn new() -> Self {
        Self::with_options(AnalysisOptions::default())
    }

    /// With the classification's options `opts` (tests slow it down to
    /// show that closing the app does not wait for it).
    pub fn with_options(opts: AnalysisOptions) -> Self {
        Self {
            map: Worker::spawn("stickslip-map", map_job),
            classify: Worker::spawn("stickslip-classify", move |p, job| {
                classify_job(p, &opts, job)
            }),
            map_key: None,
            classified: None,
        }
    }

    /// Asks for what the visible panels need at `p` (nothing when it was
    /// asked already); an error if a worker thread is gone.
    /// With `impact` the map and the classification include the impacts.
    pub fn request(
        &mut self,
        p: &Params,
        impact: Option<ImpactLaw>,
        extent: &MapExtent,
        map: bool,
        classify: bool,
    ) -> Result<(), String> {
        if map {
            let key = MapKey::new(p, impact, extent);
            if self.map_key != Some(key) {
                self.map_key = Some(key);
                self.map.clear();
                self.map.request((*p, impact, *extent))?;
            }
        }
        if classify && self.classified != Some((*p, impact)) {
            self.classified = Some((*p, impact));
            self.classify.request((*p, impact))?;
        }
        Ok(())
    }

    /// Takes in finished results; true if something new arrived.
    pub fn poll(&mut self) -> bool {
        let m = self.map.poll();
        let c = self.classify.poll();
        m || c
    }

    /// Whether a requested result has not arrived yet.
    pub fn busy(&self) -> bool {
        self.map.busy() || self.classify.busy()
    }

    /// Waits until nothing is pending (the headless path); false on timeout.
    pub fn wait(&mut self, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        let m = self.map.wait(timeout);
        let c = self
            .classify
            .wait(deadline.saturating_duration_since(Instant::now()));
        m && c
    }

    /// The newest finished map (None while the first one is computed).
    pub fn map(&self) -> Option<&MapReply> {
        self.map.latest().map(|r| &r.value)
    }

    /// (done, total) cells of the map being computed.
    pub fn map_progress(&self) -> (usize, usize) {
        self.map.progress()
    }

    /// The stop token of the newest classification request (its check
    /// counter shows how much work ran after a cancel).
    pub fn classify_token(&self) -> Cancel {
        self.classify.cancel_token()
    }

    /// The newest finished classification (it may belong to another point
    /// than the current one: compare its `params`).
    pub fn classification(&self) -> Option<&ClassifyResult> {
        self.classify.latest().map(|r| &r.value)
    }
}

fn map_job(
    (p, impact, extent): (Params, Option<ImpactLaw>, MapExtent),
    job: &Job,
) -> Option<MapReply> {
    let key = MapKey::new(&p, impact, &extent);
    let cached = map_cache()
        .lock()
        .ok()
        .and_then(|c| c.iter().find(|(k, _)| *k == key).map(|(_, m)| m.clone()));
    if let Some(m) = cached {
        return Some(Ok(m));
    }
    let opts = AnalysisOptions {
        impact,
        ..AnalysisOptions::default()
    };
    let grid = MapGrid {
        v: extent.v,
        mu: extent.mu,
    };
    let cells = match analysis::regime_map(&p, &grid, &opts, &job.progress) {
        Ok(c) => c,
        Err(AnalysisError::Cancelled) => return None,
        Err(e) => return Some(Err(e)),
    };
    let (curves, curves_error) = match analysis::fig3_curves(&p, &opts) {
        Ok(c) => (c, None),
        Err(e) => (Vec::new(), Some(e)),
    };
    let m = MapResult {
        extent,
        cells,
        curves,
        curves_error,
    };
    if let Ok(mut c) = map_cache().lock() {
        if c.len() >= CACHE_SIZE {
            c.remove(0);
        }
        c.push((key, m.clone()));
    }
    Some(Ok(m))
}

/// Classifies `p`; a cancelled run (a newer point, or the app closing)
/// stops at its next check and sends nothing.
fn classify_job(
    (p, impact): (Params, Option<ImpactLaw>),
    opts: &AnalysisOptions,
    job: &Job,
) -> Option<ClassifyResult> {
    let opts = AnalysisOptions {
        cancel: job.cancel.clone(),
        impact,
        ..opts.clone()
    };
    match analysis::classify(&p, &opts) {
        Err(AnalysisError::Cancelled) => None,
        result => Some(ClassifyResult {
            params: p,
            impact,
            result,
        }),
    }
}
