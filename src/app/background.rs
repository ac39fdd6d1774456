//! The background analysis the map and the readout show, on two
//! [`Worker`]s: the regime map with the Fig. 3 curves (slow; filled in
//! progressively, coarse first, and cached per parameter set and extent, as
//! the map does not depend on the point's own v and mu) and the
//! classification of the current point (quick).
//!
//! The map worker hands every picture of the refinement (the adaptive
//! quadtree's levels, see [`analysis::refined_map_levels`]) to the UI as it
//! is made; a picture of an older request is dropped, and the last picture
//! shown stays until the new request's first one arrives.

use std::sync::mpsc::{self, Receiver, Sender};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

use crate::analysis::{
    self, AnalysisError, AnalysisOptions, Classification, Curve, JobContext, MapCell, MapExtent,
    MapLevel, MapStrategy,
};
use crate::model::Params;
use crate::sim::effects::ImpactLaw;

use super::worker::{Job, Worker};

/// A picture of the map: cells (row-major, mu rows of v columns), whether
/// each was classified or filled, and the curves once they are there.
#[derive(Debug, Clone)]
pub struct MapPicture {
    /// What it was computed for.
    pub key: MapKey,
    pub extent: MapExtent,
    pub cells: Vec<MapCell>,
    /// Per cell: classified (true) or filled from its block's corner.
    pub computed: Vec<bool>,
    pub curves: Vec<Curve>,
    /// Why the curves are missing, if they are (the map itself is there).
    pub curves_error: Option<AnalysisError>,
    /// Refinement level of this picture (0: coarse) and how many there are.
    pub level: usize,
    pub levels: usize,
    /// The final picture (refinement finished).
    pub complete: bool,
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

    /// The impact effect the map was computed with (None: without).
    pub fn impact(&self) -> Option<ImpactLaw> {
        self.impact
    }
}

/// Most cells per axis of the map with impacts on. An impacting cell
/// costs several times a plain one (a 40 fast-period window of impacts,
/// shooting on the impact section, more windows while a chattering
/// transient settles), and its areas are ragged with irregular impacting
/// cells the quadtree keeps refining: at the panel's full pixel resolution
/// (264 x 223 at 1280 x 800) the map took over four CPU minutes, at this
/// cap it is whole in seconds (`cargo bench --bench analysis`, "impact
/// map"), and the coarse picture still comes within the second.
pub const IMPACT_MAP_SIDE: usize = 96;

/// The extent the map panel's view is computed at: the view itself, or
/// with impacts on the same box at most [`IMPACT_MAP_SIDE`] cells a side.
pub fn map_extent(view: MapExtent, impacts: bool) -> MapExtent {
    if impacts {
        view.coarsened(IMPACT_MAP_SIDE)
    } else {
        view
    }
}

/// Most maps kept (a few parameter sets and zooms one goes back and forth
/// between).
const CACHE_SIZE: usize = 8;

/// The map as shown: a picture, or why the map failed.
pub type MapReply = Result<Arc<MapPicture>, AnalysisError>;

/// The finished maps kept, oldest first.
type MapCache = Mutex<Vec<(MapKey, Arc<MapPicture>)>>;

fn map_cache() -> &'static MapCache {
    static CACHE: OnceLock<MapCache> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// The two analysis workers and what they were last asked.
pub struct Analysis {
    map: Worker<(Params, Option<ImpactLaw>, MapExtent), MapReply>,
    /// Pictures of the map being refined, tagged with their request.
    pictures: Receiver<(u64, Arc<MapPicture>)>,
    shown: Option<MapReply>,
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
        let (tx, pictures) = mpsc::channel();
        Self {
            map: Worker::spawn("stickslip-map", move |q, job| map_job(&tx, q, job)),
            pictures,
            shown: None,
            classify: Worker::spawn("stickslip-classify", move |p, job| {
                classify_job(p, &opts, job)
            }),
            map_key: None,
            classified: None,
        }
    }

    /// Asks for what the visible panels need at `p` (nothing when it was
    /// asked already); an error if a worker thread is gone. Without
    /// impacts: see [`Analysis::request_with`].
    pub fn request(
        &mut self,
        p: &Params,
        extent: &MapExtent,
        map: bool,
        classify: bool,
    ) -> Result<(), String> {
        self.request_with(p, None, extent, map, classify)
    }

    /// [`Analysis::request`] with the impact effect `impact`: the map, its
    /// curves (GI added) and the classification include the impacts.
    pub fn request_with(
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
                self.map.request((*p, impact, *extent))?;
            }
        }
        if classify && self.classified != Some((*p, impact)) {
            self.classified = Some((*p, impact));
            self.classify.request((*p, impact))?;
        }
        Ok(())
    }

    /// Takes in finished results and map pictures; true if something new
    /// arrived.
    pub fn poll(&mut self) -> bool {
        let mut new = false;
        while let Ok((generation, picture)) = self.pictures.try_recv() {
            if generation == self.map.generation() {
                self.shown = Some(Ok(picture));
                new = true;
            }
        }
        new |= self.map.poll();
        // The final reply comes after its request's pictures (and may have
        // been taken in by a wait): it is what is shown once it is there.
        let generation = self.map.generation();
        if let Some(r) = self.map.latest().filter(|r| r.generation == generation) {
            self.shown = Some(r.value.clone());
        }
        let c = self.classify.poll();
        new || c
    }

    /// Whether a requested result has not arrived yet.
    pub fn busy(&self) -> bool {
        self.map.busy() || self.classify.busy()
    }

    /// Whether the map asked for last is not finished yet.
    pub fn map_busy(&self) -> bool {
        self.map.busy()
    }

    /// Waits until nothing is pending (the headless path); false on timeout.
    pub fn wait(&mut self, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        let m = self.map.wait(timeout);
        let c = self
            .classify
            .wait(deadline.saturating_duration_since(Instant::now()));
        self.poll();
        m && c
    }

    /// Waits until the map asked for last is finished; false on timeout.
    pub fn wait_map(&mut self, timeout: Duration) -> bool {
        let done = self.map.wait(timeout);
        self.poll();
        done
    }

    /// The newest map picture (None before the first one): it belongs to an
    /// older request while [`Analysis::map_is_current`] is false.
    pub fn map(&self) -> Option<&MapReply> {
        self.shown.as_ref()
    }

    /// Whether the picture shown is of the map asked for last.
    pub fn map_is_current(&self) -> bool {
        match &self.shown {
            Some(Ok(m)) => Some(m.key) == self.map_key,
            Some(Err(_)) => !self.map.busy(),
            None => false,
        }
    }

    /// (done, total) cells of the map being computed.
    pub fn map_progress(&self) -> (usize, usize) {
        self.map.progress()
    }

    /// The stop token of the newest classification request (its check
    /// counter shows how much work ran after a cancel).
    pub fn classify_token(&self) -> JobContext {
        self.classify.cancel_token()
    }

    /// The newest finished classification (it may belong to another point
    /// than the current one: compare its `params`).
    pub fn classification(&self) -> Option<&ClassifyResult> {
        self.classify.latest().map(|r| &r.value)
    }
}

/// The adaptive, warm-started refinement over the extent, every level
/// sent to `tx` as it is done; the curves are computed after the coarse
/// picture, so that picture comes first.
fn map_job(
    tx: &Sender<(u64, Arc<MapPicture>)>,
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
        cancel: job.context.clone(),
        impact,
        ..AnalysisOptions::default()
    };
    let strategy = MapStrategy {
        adaptive: true,
        warm: true,
    };
    let mut curves: Option<(Vec<Curve>, Option<AnalysisError>)> = None;
    let mut levels = 1;
    let picture = |lv: MapLevel, curves: &Option<(Vec<Curve>, Option<AnalysisError>)>| {
        let (c, e) = curves.clone().unwrap_or_default();
        MapPicture {
            key,
            extent,
            cells: lv.map.cells,
            computed: lv.map.computed,
            curves: c,
            curves_error: e,
            level: lv.level,
            levels: lv.levels,
            complete: false,
        }
    };
    let mut on_level = |lv: MapLevel| {
        levels = lv.levels;
        let _ = tx.send((job.generation, Arc::new(picture(lv, &curves))));
        if curves.is_none() && !job.cancelled() {
            curves = Some(match analysis::curve_set(&p, &opts) {
                Ok(c) => (c, None),
                Err(e) => (Vec::new(), Some(e)),
            });
        }
    };
    let rows = 0..extent.mu.2;
    let map = analysis::refined_map_levels(&p, &extent, rows, &opts, strategy, &mut on_level);
    let map = match map {
        Ok(m) => m,
        Err(AnalysisError::Cancelled) => return None,
        Err(e) => return Some(Err(e)),
    };
    let last = MapLevel {
        map,
        level: levels,
        levels,
    };
    let m = Arc::new(MapPicture {
        complete: true,
        ..picture(last, &curves)
    });
    if let Ok(mut c) = map_cache().lock() {
        if c.len() >= CACHE_SIZE {
            c.remove(0);
        }
        c.push((key, m.clone()));
    }
    Some(Ok(m))
}

/// Classifies `p` (with the impacts of `impact`); a cancelled run (a newer
/// point, or the app closing) stops at its next check and sends nothing.
fn classify_job(
    (p, impact): (Params, Option<ImpactLaw>),
    opts: &AnalysisOptions,
    job: &Job,
) -> Option<ClassifyResult> {
    let opts = AnalysisOptions {
        cancel: job.context.clone(),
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
