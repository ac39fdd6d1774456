//! The settling study's envelope read as the run grows (a few seconds at
//! a time) is the envelope of the whole signal read at once: the study
//! costs time linear in its length without changing its answer.

use stickslip::analysis::studies::settle::{cycle_envelope, Envelope};

#[test]
fn the_growing_envelope_is_the_whole_one() {
    let dt = 1e-3;
    let t: Vec<f64> = (0..20_000).map(|i| i as f64 * dt).collect();
    // A growing, drifting oscillation with a second harmonic.
    let x: Vec<f64> = t
        .iter()
        .map(|&s| (1.0 - (-0.3 * s).exp()) * ((7.0 * s).sin() + 0.3 * (14.0 * s + 0.4).sin()))
        .collect();
    let whole = cycle_envelope(&t, &x);
    assert!(whole.len() > 15, "{}", whole.len());
    for chunk in [1, 7, 333, 2000] {
        let mut e = Envelope::default();
        let mut n = 0;
        while n < t.len() {
            n = (n + chunk).min(t.len());
            e.extend(&t[..n], &x[..n]);
        }
        assert_eq!(e.cycles, whole, "chunk {chunk}");
    }
}
