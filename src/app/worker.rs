//! One background thread that serves the newest request only.
//!
//! A panel that needs slow work (a regime map, a classification, a study)
//! owns a [`Worker`]: it calls [`Worker::request`] whenever its input
//! changes and [`Worker::poll`] once per frame. Requests that arrive while
//! one runs replace each other (only the newest is started), the running
//! one is cancelled through its [`Job`], and a reply to anything but the
//! newest request is dropped, so dragging a slider never queues work. The
//! thread is named, and dropping the worker cancels and joins it.

use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crate::analysis::{AnalysisOptions, JobContext};

/// What the job function gets beside its request: its number and its
/// job context (stop request and progress, shared with the UI, which
/// shows `done / total`).
pub struct Job {
    /// The request's number (see [`Worker::request`]).
    pub generation: u64,
    /// The request's context: an analysis run with it (see
    /// [`Job::options`]) stops soon after a newer request and reports
    /// its progress to the UI.
    pub context: JobContext,
}

impl Job {
    /// Whether a newer request (or dropping the worker) cancelled this one.
    pub fn cancelled(&self) -> bool {
        self.context.is_cancelled()
    }

    /// The default analysis options in this job's context.
    pub fn options(&self) -> AnalysisOptions {
        AnalysisOptions {
            cancel: self.context.clone(),
            ..AnalysisOptions::default()
        }
    }
}

/// A finished request: its number and what the job returned.
#[derive(Debug, Clone)]
pub struct Reply<T> {
    pub generation: u64,
    pub value: T,
}

struct Request<Q> {
    generation: u64,
    input: Q,
    context: JobContext,
}

/// Handle to one latest-request-wins background thread.
///
/// `Q` is the request, `T` the reply (typically `Result<_, SomeError>`);
/// the job returns `None` when it was cancelled.
pub struct Worker<Q, T> {
    tx: Option<Sender<Request<Q>>>,
    rx: Receiver<Reply<T>>,
    handle: Option<JoinHandle<()>>,
    generation: u64,
    /// The newest request's context (stop request and progress).
    context: JobContext,
    pending: bool,
    latest: Option<Reply<T>>,
    /// The thread could not start: every request is refused with this.
    spawn_error: Option<String>,
}

impl<Q: Send + 'static, T: Send + 'static> Worker<Q, T> {
    /// Starts the thread `name` running `job` on each request it takes.
    pub fn spawn<F>(name: &str, mut job: F) -> Self
    where
        F: FnMut(Q, &Job) -> Option<T> + Send + 'static,
    {
        let (tx, req_rx) = mpsc::channel::<Request<Q>>();
        let (reply_tx, rx) = mpsc::channel();
        let spawned = std::thread::Builder::new()
            .name(name.to_string())
            .spawn(move || {
                while let Some(r) = newest(&req_rx) {
                    let ctx = Job {
                        generation: r.generation,
                        context: r.context,
                    };
                    if ctx.cancelled() {
                        continue;
                    }
                    if let Some(value) = job(r.input, &ctx) {
                        let reply = Reply {
                            generation: r.generation,
                            value,
                        };
                        if reply_tx.send(reply).is_err() {
                            return;
                        }
                    }
                }
            });
        let (handle, spawn_error) = match spawned {
            Ok(h) => (Some(h), None),
            Err(e) => (None, Some(format!("cannot start thread {name}: {e}"))),
        };
        Self {
            tx: handle.as_ref().map(|_| tx),
            rx,
            handle,
            generation: 0,
            context: JobContext::new(),
            pending: false,
            latest: None,
            spawn_error,
        }
    }

    /// Asks for `input`, cancelling whatever ran before; returns the
    /// request's number, or the reason it cannot run.
    pub fn request(&mut self, input: Q) -> Result<u64, String> {
        self.stop_running();
        self.generation += 1;
        self.context = JobContext::new();
        let Some(tx) = &self.tx else {
            return Err(self
                .spawn_error
                .clone()
                .unwrap_or_else(|| "the worker has stopped".into()));
        };
        let req = Request {
            generation: self.generation,
            input,
            context: self.context.clone(),
        };
        self.pending = tx.send(req).is_ok();
        if self.pending {
            Ok(self.generation)
        } else {
            Err("the worker thread has stopped".into())
        }
    }

    /// Cancels the newest request (its reply, if any, is dropped).
    pub fn cancel(&mut self) {
        self.stop_running();
        self.generation += 1;
        self.pending = false;
    }

    fn stop_running(&self) {
        self.context.cancel();
    }

    /// The newest request's context (its check counter tells how much
    /// work the job did after a cancel).
    pub fn cancel_token(&self) -> JobContext {
        self.context.clone()
    }

    /// Takes in finished replies without blocking; true when the newest
    /// request's reply arrived in this call.
    pub fn poll(&mut self) -> bool {
        let mut arrived = false;
        while let Ok(r) = self.rx.try_recv() {
            arrived |= self.accept(r);
        }
        arrived
    }

    fn accept(&mut self, r: Reply<T>) -> bool {
        if r.generation != self.generation {
            return false;
        }
        self.latest = Some(r);
        self.pending = false;
        true
    }

    /// Waits up to `timeout` until the newest request is answered (the
    /// headless path and tests); false on timeout.
    pub fn wait(&mut self, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        while self.pending {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return false;
            }
            match self.rx.recv_timeout(left.min(Duration::from_millis(100))) {
                Ok(r) => {
                    self.accept(r);
                }
                Err(RecvTimeoutError::Timeout) => {}
                Err(RecvTimeoutError::Disconnected) => return false,
            }
        }
        true
    }

    /// Whether the newest request has not been answered yet.
    pub fn busy(&self) -> bool {
        self.pending
    }

    /// The newest request's number (0 before the first).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The reply to the newest answered request (it may be older than the
    /// newest request while [`Worker::busy`]).
    pub fn latest(&self) -> Option<&Reply<T>> {
        self.latest.as_ref()
    }

    /// Forgets the last reply (its input is no longer shown).
    pub fn clear(&mut self) {
        self.latest = None;
    }

    /// (done, total) of the newest request, as its job reported.
    pub fn progress(&self) -> (usize, usize) {
        self.context.progress()
    }
}

impl<Q, T> Drop for Worker<Q, T> {
    fn drop(&mut self) {
        self.context.cancel();
        self.tx = None;
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// Blocks for one request, then skips to the newest queued one; None when
/// the sending side has gone.
fn newest<T>(rx: &Receiver<T>) -> Option<T> {
    let mut job = rx.recv().ok()?;
    while let Ok(j) = rx.try_recv() {
        job = j;
    }
    Some(job)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Requests sent while one runs collapse into the newest; only its
    /// reply is kept and the stale ones are never started.
    #[test]
    fn only_the_newest_request_is_served() {
        let started = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
        let seen = started.clone();
        let mut w: Worker<u32, u32> = Worker::spawn("test-worker", move |q, job| {
            seen.lock().ok()?.push(q);
            // The first job runs until cancelled.
            while q == 0 && !job.cancelled() {
                std::thread::sleep(Duration::from_millis(1));
            }
            (!job.cancelled()).then_some(q * 10)
        });
        w.request(0).unwrap();
        std::thread::sleep(Duration::from_millis(50));
        for q in 1..=5 {
            w.request(q).unwrap();
        }
        assert!(w.wait(Duration::from_secs(10)));
        assert_eq!(w.latest().map(|r| r.value), Some(50));
        assert_eq!(w.latest().map(|r| r.generation), Some(w.generation()));
        let started = started.lock().unwrap().clone();
        assert_eq!(started.first(), Some(&0));
        assert_eq!(started.last(), Some(&5));
        assert!(started.len() <= 3, "stale requests ran: {started:?}");
    }

    /// Dropping a worker whose job is running cancels and joins it.
    #[test]
    fn drop_cancels_and_joins() {
        let mut w: Worker<(), ()> = Worker::spawn("test-worker", |_, job| {
            while !job.cancelled() {
                std::thread::sleep(Duration::from_millis(1));
            }
            None
        });
        w.request(()).unwrap();
        std::thread::sleep(Duration::from_millis(20));
        let start = Instant::now();
        drop(w);
        assert!(start.elapsed() < Duration::from_secs(2));
    }
}
