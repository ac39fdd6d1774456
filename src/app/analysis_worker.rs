//! Background analysis for the map and the readout, never on the UI thread.
//!
//! Two named threads: one computes the regime map and the Fig. 3 curves
//! (slow; with progress and cancellation), one classifies the current
//! point (quick). Each takes only the newest request, so dragging a slider
//! does not queue work. Maps are cached per parameter set (the map does not
//! depend on v and mu, which are its axes).

use std::collections::HashMap;
use std::sync::atomic::Ordering;
use std::sync::mpsc::{self, Receiver, Sender};
use std::sync::{Arc, Mutex, OnceLock};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::analysis::{self, AnalysisOptions, Classification, Curve, MapCell, MapGrid, Progress};
use crate::model::Params;
use crate::scene::MapExtent;

/// A finished map: cells (row-major, mu rows of v columns) and curves.
#[derive(Debug, Clone)]
pub struct MapResult {
    pub extent: MapExtent,
    pub cells: Vec<MapCell>,
    pub curves: Vec<Curve>,
    /// Why the curves (or the map) are missing, if they are.
    pub note: Option<String>,
}

/// A finished classification of one (v, mu) point.
#[derive(Debug, Clone)]
pub struct ClassifyResult {
    pub v: f64,
    pub mu: f64,
    pub result: Result<Classification, String>,
}

enum Reply {
    Map(u64, MapResult),
    Classify(u64, ClassifyResult),
}

/// The map does not depend on the point's own v and mu.
fn map_key(p: &Params, e: &MapExtent) -> String {
    let mut q = *p;
    q.v = 0.0;
    q.mu = 0.0;
    format!("{q:?}{e:?}")
}

fn map_cache() -> &'static Mutex<HashMap<String, MapResult>> {
    static CACHE: OnceLock<Mutex<HashMap<String, MapResult>>> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// Handle to the two analysis threads and their latest results.
pub struct AnalysisWorker {
    map_tx: Option<Sender<(u64, Params, MapExtent)>>,
    classify_tx: Option<Sender<(u64, Params)>>,
    rx: Receiver<Reply>,
    threads: Vec<JoinHandle<()>>,
    pub progress: Arc<Progress>,
    map_generation: u64,
    classify_generation: u64,
    map_key: Option<String>,
    map_pending: bool,
    classify_pending: bool,
    pub map: Option<MapResult>,
    pub classification: Option<ClassifyResult>,
}

impl Default for AnalysisWorker {
    fn default() -> Self {
        Self::new()
    }
}

impl AnalysisWorker {
    pub fn new() -> Self {
        let (reply_tx, rx) = mpsc::channel();
        let progress = Arc::new(Progress::default());
        let mut threads = Vec::new();
        let (map_tx, map_rx) = mpsc::channel::<(u64, Params, MapExtent)>();
        let (tx, pr) = (reply_tx.clone(), progress.clone());
        let map_thread = std::thread::Builder::new()
            .name("stickslip-map".into())
            .spawn(move || map_loop(map_rx, tx, pr));
        let (classify_tx, classify_rx) = mpsc::channel::<(u64, Params)>();
        let classify_thread = std::thread::Builder::new()
            .name("stickslip-classify".into())
            .spawn(move || classify_loop(classify_rx, reply_tx));
        let map_tx = map_thread.ok().map(|h| {
            threads.push(h);
            map_tx
        });
        let classify_tx = classify_thread.ok().map(|h| {
            threads.push(h);
            classify_tx
        });
        Self {
            map_tx,
            classify_tx,
            rx,
            threads,
            progress,
            map_generation: 0,
            classify_generation: 0,
            map_key: None,
            map_pending: false,
            classify_pending: false,
            map: None,
            classification: None,
        }
    }

    /// Asks for what the visible panels need at `p`.
    pub fn request(&mut self, p: &Params, extent: &MapExtent, map: bool, classify: bool) {
        if map {
            let key = map_key(p, extent);
            if self.map_key.as_deref() != Some(&key) {
                self.map_key = Some(key);
                self.map = None;
                self.map_generation += 1;
                self.progress.cancel.store(true, Ordering::SeqCst);
                if let Some(tx) = &self.map_tx {
                    self.map_pending = tx.send((self.map_generation, *p, *extent)).is_ok();
                }
            }
        }
        if classify {
            self.classify_generation += 1;
            if let Some(tx) = &self.classify_tx {
                self.classify_pending = tx.send((self.classify_generation, *p)).is_ok();
            }
        }
    }

    /// Takes in finished results without blocking.
    pub fn poll(&mut self) {
        while let Ok(r) = self.rx.try_recv() {
            self.accept(r);
        }
    }

    fn accept(&mut self, r: Reply) {
        match r {
            Reply::Map(g, m) if g == self.map_generation => {
                self.map = Some(m);
                self.map_pending = false;
            }
            Reply::Classify(g, c) if g == self.classify_generation => {
                self.classification = Some(c);
                self.classify_pending = false;
            }
            _ => {}
        }
    }

    /// Whether a requested result has not arrived yet.
    pub fn busy(&self) -> bool {
        self.map_pending || self.classify_pending
    }

    /// Waits until nothing is pending (headless path only).
    pub fn wait(&mut self, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        while self.busy() {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return false;
            }
            match self.rx.recv_timeout(left.min(Duration::from_millis(100))) {
                Ok(r) => self.accept(r),
                Err(mpsc::RecvTimeoutError::Timeout) => {}
                Err(mpsc::RecvTimeoutError::Disconnected) => return false,
            }
        }
        true
    }

    /// (done, total) cells of the map being computed.
    pub fn map_progress(&self) -> (usize, usize) {
        (
            self.progress.done.load(Ordering::Relaxed),
            self.progress.total.load(Ordering::Relaxed),
        )
    }
}

impl Drop for AnalysisWorker {
    fn drop(&mut self) {
        self.progress.cancel.store(true, Ordering::SeqCst);
        self.map_tx = None;
        self.classify_tx = None;
        for h in self.threads.drain(..) {
            let _ = h.join();
        }
    }
}

/// Takes the newest of the queued jobs.
fn newest<T>(rx: &Receiver<T>) -> Option<T> {
    let mut job = rx.recv().ok()?;
    while let Ok(j) = rx.try_recv() {
        job = j;
    }
    Some(job)
}

fn map_loop(rx: Receiver<(u64, Params, MapExtent)>, tx: Sender<Reply>, progress: Arc<Progress>) {
    while let Some((generation, p, extent)) = newest(&rx) {
        let key = map_key(&p, &extent);
        let cached = map_cache().lock().ok().and_then(|c| c.get(&key).cloned());
        let result = match cached {
            Some(m) => m,
            None => {
                progress.cancel.store(false, Ordering::SeqCst);
                progress.done.store(0, Ordering::SeqCst);
                match compute_map(&p, &extent, &progress) {
                    Some(m) => {
                        if let Ok(mut c) = map_cache().lock() {
                            c.insert(key, m.clone());
                        }
                        m
                    }
                    None => continue, // cancelled by a newer request
                }
            }
        };
        if tx.send(Reply::Map(generation, result)).is_err() {
            return;
        }
    }
}

fn compute_map(p: &Params, extent: &MapExtent, progress: &Progress) -> Option<MapResult> {
    let opts = AnalysisOptions::default();
    let grid = MapGrid {
        v: extent.v,
        mu: extent.mu,
    };
    let mut note = None;
    let cells = match analysis::regime_map(p, &grid, &opts, progress) {
        Ok(c) => c,
        Err(analysis::AnalysisError::Cancelled) => return None,
        Err(e) => {
            note = Some(format!("regime map failed: {e}"));
            Vec::new()
        }
    };
    let curves = match analysis::fig3_curves(p, &opts) {
        Ok(c) => c,
        Err(e) => {
            note.get_or_insert(format!("bifurcation curves failed: {e}"));
            Vec::new()
        }
    };
    Some(MapResult {
        extent: *extent,
        cells,
        curves,
        note,
    })
}

fn classify_loop(rx: Receiver<(u64, Params)>, tx: Sender<Reply>) {
    let opts = AnalysisOptions::default();
    while let Some((generation, p)) = newest(&rx) {
        let result = analysis::classify(&p, &opts).map_err(|e| e.to_string());
        let reply = ClassifyResult {
            v: p.v,
            mu: p.mu,
            result,
        };
        if tx.send(Reply::Classify(generation, reply)).is_err() {
            return;
        }
    }
}
