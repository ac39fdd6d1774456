//! A running classification stops soon after a newer request or closing
//! the app: counted in the analysis's own checks (one per second of
//! simulated transient), not in wall time.

use std::time::{Duration, Instant};

use stickslip::analysis::{AnalysisOptions, JobContext};
use stickslip::app::background::Analysis;
use stickslip::model::Params;
use stickslip::scene::MapExtent;

/// A transient of 10^5 s: 10^5 checks before the classification could end.
const TRANSIENT: f64 = 1e5;

fn slow() -> Analysis {
    Analysis::with_options(AnalysisOptions {
        transient: TRANSIENT,
        ..AnalysisOptions::default()
    })
}

/// Waits (at most a minute, so a broken build fails instead of hanging)
/// until `token` has counted `n` checks.
fn wait_checks(token: &JobContext, n: u64) {
    let start = Instant::now();
    while token.checks().0 < n {
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "the classification never started: {:?}",
            token.checks()
        );
        std::thread::sleep(Duration::from_millis(1));
    }
}

#[test]
fn dropping_the_app_stops_a_running_classification() {
    let mut a = slow();
    a.request(&Params::paper(1.2, 0.5), &MapExtent::default(), false, true)
        .unwrap();
    let token = a.classify_token();
    wait_checks(&token, 3);
    drop(a); // cancels and joins the worker thread
    let (checks, after) = token.checks();
    assert!(token.is_cancelled());
    assert!(after <= 1, "{after} slices of work ran after the cancel");
    assert!(
        (checks as f64) < TRANSIENT / 10.0,
        "{checks} checks: the classification was not stopped early"
    );
}

#[test]
fn a_newer_point_stops_the_running_classification() {
    let mut a = slow();
    let extent = MapExtent::default();
    a.request(&Params::paper(1.2, 0.5), &extent, false, true)
        .unwrap();
    let first = a.classify_token();
    wait_checks(&first, 3);
    a.request(&Params::paper(0.3, 0.5), &extent, false, true)
        .unwrap();
    let second = a.classify_token();
    assert!(first.is_cancelled() && !second.is_cancelled());
    // One worker thread: the second job starting means the first returned.
    wait_checks(&second, 1);
    let (checks, after) = first.checks();
    assert!(after <= 1, "{after} slices of work ran after the cancel");
    assert!((checks as f64) < TRANSIENT / 10.0, "{checks} checks");
    assert!(a.classification().is_none(), "a cancelled run replied");
}
