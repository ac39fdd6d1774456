//! The shipped scenes show what they claim: the paper's points I-IV lie in
//! their regimes, checked by simulating each scene's parameters directly
//! (independent of the analysis module) and reading the event kinds and
//! min y = min(x1' + v) over the last 20 s of a 60 s run (120 s for point I).

use stickslip::scene::Scene;
use stickslip::sim::{Mode, Observer, Sample, SceneSimulator, SimConfig, Tolerance};

/// What the attractor of a scene looks like after its transient.
#[derive(Default)]
struct Late {
    t_from: f64,
    v: f64,
    sticks: usize,
    crossings: usize,
    min_y: f64,
    min_x1: f64,
    max_x1: f64,
}

impl Observer for Late {
    fn sample(&mut self, s: &Sample) {
        if s.t >= self.t_from {
            let y = if s.mode == Mode::Stick {
                0.0
            } else {
                s.x[1] + self.v
            };
            self.min_y = self.min_y.min(y);
            self.min_x1 = self.min_x1.min(s.x[0]);
            self.max_x1 = self.max_x1.max(s.x[0]);
        }
    }
    fn event(&mut self, e: &stickslip::sim::Event) {
        if e.t >= self.t_from {
            match e.kind.name() {
                "stick" => self.sticks += 1,
                "cross-" | "cross+" => self.crossings += 1,
                _ => {}
            }
        }
    }
}

fn late(name: &str) -> Late {
    late_window(name, 40.0, 60.0)
}

fn late_window(name: &str, t_from: f64, t_end: f64) -> Late {
    let s = Scene::load(name).unwrap();
    let cfg = SimConfig {
        tol: Tolerance::new(1e-10),
        output_dt: Some(1e-3),
        ..s.sim
    };
    let mut sim = SceneSimulator::new(s.params, s.effects, s.initial_state(), cfg).unwrap();
    let mut obs = Late {
        t_from,
        v: s.params.v,
        min_y: f64::INFINITY,
        min_x1: f64::INFINITY,
        max_x1: f64::NEG_INFINITY,
        ..Default::default()
    };
    sim.advance_to(t_end, &mut obs).unwrap();
    obs
}

/// Point I: the motion rings down to the equilibrium (x1 range below 1 um
/// over 100-120 s, no switching; a limit cycle would keep millimetres).
#[test]
fn point_i_is_a_stable_equilibrium() {
    let l = late_window("point-i", 100.0, 120.0);
    assert_eq!(l.sticks + l.crossings, 0);
    assert!(
        l.max_x1 - l.min_x1 < 1e-6,
        "x1 range {}",
        l.max_x1 - l.min_x1
    );
}

/// Point II: a sustained oscillation (x1 range > 10 mm) that never reaches y = 0.
#[test]
fn point_ii_is_a_pure_slip_cycle() {
    let l = late("point-ii");
    assert_eq!(l.sticks + l.crossings, 0);
    assert!(
        l.max_x1 - l.min_x1 > 0.01,
        "x1 range {}",
        l.max_x1 - l.min_x1
    );
    assert!(l.min_y > 0.1, "min y {}", l.min_y);
}

/// Point III: stick-slip (sticking every cycle) with y >= 0 throughout.
#[test]
fn point_iii_sticks_without_crossing() {
    let l = late("point-iii");
    assert!(l.sticks >= 20, "{} sticks", l.sticks);
    assert_eq!(l.crossings, 0);
    assert!(l.min_y >= -1e-9, "min y {}", l.min_y);
}

/// Point IV: stick-slip whose slip phase crosses into y < 0 before sticking.
#[test]
fn point_iv_crosses_before_sticking() {
    let l = late("point-iv");
    assert!(l.sticks >= 20, "{} sticks", l.sticks);
    assert!(l.crossings >= 20, "{} crossings", l.crossings);
    assert!(l.min_y < -1e-3, "min y {}", l.min_y);
}

/// The Section 6 scenes carry the paper's ratios.
#[test]
fn section_6_scenes_have_their_ratios() {
    for (name, beta, gamma) in [
        ("beta0.3-gamma1.0", 0.3, 1.0),
        ("beta0.3-gamma1.2", 0.3, 1.2),
        ("beta0.4-gamma1.2", 0.4, 1.2),
        ("gamma3", 0.3, 3.0),
        ("gamma6", 0.3, 6.0),
    ] {
        let p = Scene::load(name).unwrap().params;
        assert!(
            (p.beta() - beta).abs() < 1e-12 && (p.gamma() - gamma).abs() < 1e-12,
            "{name}"
        );
    }
}
