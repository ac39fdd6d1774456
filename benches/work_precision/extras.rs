//! Two side measurements: our DP8 against ode_solvers' Dop853 on the same
//! smooth segment, and what each effect of the composition costs.

use ode_solvers::{Dop853, OutputType, System, Vector4};
use stickslip::model::Params;
use stickslip::sim::effects::{BodyAlone, BodyStriker, Effects, EnergyAudit};
use stickslip::sim::rk::{Dp8, Integrator};
use stickslip::sim::{
    default_initial_state, EventLog, Flow, Mode, SceneSimulator, Simulator, Stats,
};

use super::event_driven::{config, params, T_END};
use super::timing::{median, median_time};
use stickslip::sim::Method;

/// The smooth segment: 2 s of the slip+ field of Eq. (1) (a polynomial
/// vector field, no events) from rest at the origin, where y = v > 0.
pub const SEGMENT: f64 = 2.0;
pub const SEGMENT_RTOL: f64 = 1e-9;

struct SlipField(BodyStriker);

impl System<f64, Vector4<f64>> for SlipField {
    fn system(&self, _t: f64, y: &Vector4<f64>, dy: &mut Vector4<f64>) {
        let x = [y[0], y[1], y[2], y[3]];
        let mut d = [0.0; 4];
        self.0.rhs(Mode::SlipPos, &x, &mut d);
        dy.copy_from_slice(&d);
    }
}

#[derive(Debug, Clone, Copy)]
pub struct SegmentCost {
    pub steps: u64,
    pub evals: u64,
    /// Median wall and median thread CPU time of the segment (s).
    pub wall: f64,
    pub cpu: f64,
    pub end: [f64; 4],
}

fn segment_start() -> [f64; 4] {
    [0.0, 0.0, 0.0, 0.0]
}

pub fn ours(p: &Params) -> SegmentCost {
    let flow = BodyStriker::new(*p);
    let tol = stickslip::sim::Tolerance {
        rtol: SEGMENT_RTOL,
        atol: SEGMENT_RTOL * 1e-3,
    };
    let (timing, (steps, evals, end)) = median_time(5, 200, 0.4, || {
        let mut f = |_t: f64, y: &[f64; 4], dy: &mut [f64; 4]| flow.rhs(Mode::SlipPos, y, dy);
        let mut it = Integrator::<4, Dp8<4>>::new(tol, SEGMENT);
        it.reset(&mut f, 0.0, segment_start());
        while it.t() < SEGMENT {
            if it.step(&mut f, SEGMENT).is_err() {
                break;
            }
        }
        (it.accepted, it.evals, *it.y())
    });
    SegmentCost {
        steps,
        evals,
        wall: timing.median,
        cpu: timing.cpu,
        end,
    }
}

pub fn theirs(p: &Params) -> SegmentCost {
    let (timing, (steps, evals, end)) = median_time(5, 200, 0.4, || {
        let y0 = Vector4::from(segment_start());
        let mut s = Dop853::new(
            SlipField(BodyStriker::new(*p)),
            0.0,
            SEGMENT,
            SEGMENT,
            y0,
            SEGMENT_RTOL,
            SEGMENT_RTOL * 1e-3,
        );
        s.set_output(OutputType::Sparse);
        let st = s.integrate();
        let (steps, evals) = st.map_or((0, 0), |st| {
            (u64::from(st.accepted_steps), u64::from(st.num_eval))
        });
        let last = s.y_out().last().copied().unwrap_or(y0);
        (steps, evals, [last[0], last[1], last[2], last[3]])
    });
    SegmentCost {
        steps,
        evals,
        wall: timing.median,
        cpu: timing.cpu,
        end,
    }
}

/// Cost of one composition over the event-driven run.
#[derive(Debug, Clone, Copy)]
pub struct EffectCost {
    pub name: &'static str,
    pub dim: usize,
    pub stats: Stats,
    /// Median wall and median thread CPU time of the run (s).
    pub wall: f64,
    pub cpu: f64,
}

fn run_flow<F: Flow<N>, const N: usize>(flow: F) -> Stats {
    let p = *flow.params();
    let cfg = config(Method::Dp8, 1e-9);
    let mut log = EventLog::default();
    match Simulator::new(flow, default_initial_state(p.v), cfg) {
        Ok(mut sim) => {
            let _ = sim.advance_to(T_END, &mut log);
            sim.stats()
        }
        Err(_) => Stats::default(),
    }
}

fn run_scene(effects: Effects) -> Stats {
    let p = params();
    let mut log = EventLog::default();
    match SceneSimulator::new(
        p,
        effects,
        default_initial_state(p.v),
        config(Method::Dp8, 1e-9),
    ) {
        Ok(mut sim) => {
            let _ = sim.advance_to(T_END, &mut log);
            sim.stats()
        }
        Err(_) => Stats::default(),
    }
}

pub fn effects() -> Vec<EffectCost> {
    let p = params();
    let one = |name, dim, f: &dyn Fn() -> Stats| {
        let (t, stats) = median_time(5, 41, 0.5, f);
        EffectCost {
            name,
            dim,
            stats,
            wall: t.median,
            cpu: t.cpu,
        }
    };
    vec![
        one("BodyAlone", 2, &|| run_flow(BodyAlone::new(p))),
        one("BodyStriker", 4, &|| run_flow(BodyStriker::new(p))),
        one("EnergyAudit", 6, &|| run_flow(EnergyAudit::new(p))),
    ]
}

/// SceneSimulator {striker, no audit} against the direct Simulator, timed
/// interleaved so that both see the same machine load.
pub fn scene_vs_direct() -> (EffectCost, EffectCost) {
    let p = params();
    let effects = Effects {
        striker: true,
        energy_audit: false,
        impact: None,
    };
    let (mut ts, mut td, mut cs, mut cd) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let (mut ss, mut sd) = (Stats::default(), Stats::default());
    let start = std::time::Instant::now();
    while ts.len() < 7 || (start.elapsed().as_secs_f64() < 1.0 && ts.len() < 61) {
        let (t, stats) = median_time(1, 1, 0.0, || run_flow(BodyStriker::new(p)));
        (sd, _) = (stats, td.push(t.median));
        cd.push(t.cpu);
        let (t, stats) = median_time(1, 1, 0.0, || run_scene(effects));
        (ss, _) = (stats, ts.push(t.median));
        cs.push(t.cpu);
    }
    (
        EffectCost {
            name: "SceneSimulator{striker}",
            dim: 4,
            stats: ss,
            cpu: median(&mut cs),
            wall: median(&mut ts),
        },
        EffectCost {
            name: "Simulator<BodyStriker,4>",
            dim: 4,
            stats: sd,
            cpu: median(&mut cd),
            wall: median(&mut td),
        },
    )
}
