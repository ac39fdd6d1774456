//! The diffsol peers of the work-precision benchmark are not silently
//! wrong: run with `cargo test --release --features peers --test peers`.
//!
//! * The switched model with diffsol's root finding reproduces the period
//!   of the event-driven reference (DP8, rtol 1e-13) at a tight tolerance,
//!   and its error falls as the tolerance tightens.
//! * diffsol's BDF and ESDIRK34 on the smoothed model agree with our RODAS4
//!   on the same model (an independent integrator of the same ODE), so the
//!   error the benchmark reports for them is the smoothing's, not theirs.

#[allow(dead_code)]
#[path = "../benches/work_precision/event_driven.rs"]
mod event_driven;
#[allow(dead_code)]
#[path = "../benches/work_precision/peers.rs"]
mod peers;
#[allow(dead_code)]
#[path = "../benches/work_precision/smooth.rs"]
mod smooth;
#[allow(dead_code)]
#[path = "../benches/work_precision/timing.rs"]
mod timing;

use peers::{PeerMethod, Switched};
use stickslip::model::{spring_force, Mode, Params, State};
use stickslip::sim::Method;

/// The reference period and a start on its cycle (the first section
/// crossing in the measured window), as the benchmark takes them.
fn reference() -> (f64, State) {
    let r = event_driven::run(Method::Dp8, 1e-13).expect("reference run");
    let x0 = r.sections.first().expect("a section crossing").1;
    (r.period, x0)
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// The window holds 23 cycles of 0.214 s; each has a stick and an unstick.
#[test]
fn switched_peers_reproduce_the_reference_period() {
    let (t_ref, x0) = reference();
    let p = event_driven::params();
    for method in [PeerMethod::Bdf, PeerMethod::Esdirk34, PeerMethod::Tsit45] {
        let loose = peers::switched(method, &p, 1e-7, x0).expect("rtol 1e-7 run");
        let tight = peers::switched(method, &p, 1e-10, x0).expect("rtol 1e-10 run");
        let (e_loose, e_tight) = (rel(loose.period, t_ref), rel(tight.period, t_ref));
        println!(
            "{}: period error {e_loose:.2e} at rtol 1e-7, {e_tight:.2e} at 1e-10 ({} unsticks, {} switches)",
            method.name(),
            tight.crossings,
            tight.switches
        );
        assert!(
            tight.crossings >= 20,
            "{}: {} unsticks",
            method.name(),
            tight.crossings
        );
        // Two switches (stick, unstick) per cycle at least, over the 10 s run.
        assert!(
            tight.switches >= 2 * 40,
            "{}: {} switches",
            method.name(),
            tight.switches
        );
        // A missed stick phase or a wrong switch changes the period by the
        // stick time's share, 1.5%; integration and root errors at rtol
        // 1e-10 are far below 1e-7.
        assert!(
            e_tight < 1e-7,
            "{}: error {e_tight:.2e} at rtol 1e-10",
            method.name()
        );
        assert!(
            e_tight < e_loose,
            "{}: error does not fall with the tolerance ({e_loose:.2e} -> {e_tight:.2e})",
            method.name()
        );
    }
}

/// Same model, same start, same window: diffsol's stiff solvers and our
/// RODAS4 give one period, to far below the smoothing error they share.
#[test]
fn smoothed_peers_agree_with_rodas4() {
    let (t_ref, x0) = reference();
    let p = event_driven::params();
    let eps = 1e-3;
    let rodas = smooth::run(smooth::SmoothMethod::Rodas4, &p, eps, 1e-10, x0).expect("rodas4");
    let floor = rel(rodas.period, t_ref);
    println!("rodas4 eps {eps:.0e}: period error {floor:.2e} (the smoothing error)");
    for method in [PeerMethod::Bdf, PeerMethod::Esdirk34] {
        let r = peers::smoothed(method, &p, eps, 1e-10, x0).expect("diffsol run");
        let d = rel(r.period, rodas.period);
        println!(
            "{}: period error {:.2e}, {d:.2e} from rodas4 ({} crossings, {} steps)",
            method.name(),
            rel(r.period, t_ref),
            r.crossings,
            r.steps
        );
        assert!(
            r.crossings >= 20,
            "{}: {} crossings",
            method.name(),
            r.crossings
        );
        assert!(
            d < 1e-3 * floor,
            "{}: {d:.2e} from rodas4, floor {floor:.2e}",
            method.name()
        );
    }
}

/// The switch logic on its own: y = 0 with the springs inside the friction
/// cone sticks, outside it crosses; in stick, which margin vanished decides
/// the direction of slip.
#[test]
fn next_mode_follows_the_friction_cone() {
    let p = Params::paper(1.0, 0.3);
    let m = Switched::new(&p);
    let at = |fs: f64| -> State { [fs / (p.k1 + p.k2), -p.v, 0.0, 0.0] };
    assert!((spring_force(&p, &at(0.5 * m.n)) - 0.5 * m.n).abs() < 1e-9 * m.n);
    assert_eq!(m.next(Mode::SlipPos, 0, &at(0.5 * m.n)), Mode::Stick);
    assert_eq!(m.next(Mode::SlipPos, 0, &at(1.5 * m.n)), Mode::SlipNeg);
    assert_eq!(m.next(Mode::SlipNeg, 0, &at(-1.5 * m.n)), Mode::SlipPos);
    assert_eq!(m.next(Mode::Stick, 0, &at(m.n)), Mode::SlipNeg);
    assert_eq!(m.next(Mode::Stick, 1, &at(-m.n)), Mode::SlipPos);
}
