//! The real-time stepping API allocates nothing per step.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use stickslip::model::Params;
use stickslip::sim::effects::Effects;
use stickslip::sim::{default_initial_state, Observer, Sample, SceneSimulator, SimConfig};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// A fixed-size sample sink, as the UI's ring buffer would be.
struct Last(usize, Option<Sample>);
impl Observer for Last {
    fn sample(&mut self, s: &Sample) {
        self.0 += 1;
        self.1 = Some(*s);
    }
}

/// Thousands of steps, events and samples in 60 Hz slices with a parameter
/// change between slices: zero heap allocations.
#[test]
fn stepping_allocates_nothing() {
    let p = Params::paper(1.0, 0.3);
    let cfg = SimConfig {
        output_dt: Some(1e-3),
        ..SimConfig::default()
    };
    let mut sim =
        SceneSimulator::new(p, Effects::default(), default_initial_state(p.v), cfg).unwrap();
    let mut sink = Last(0, None);
    sim.advance(0.1, &mut sink).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    for k in 0..600 {
        sim.advance(1.0 / 60.0, &mut sink).unwrap();
        if k == 300 {
            sim.set_params(Params::paper(0.8, 0.35)).unwrap();
        }
    }
    let after = ALLOCATIONS.load(Ordering::Relaxed);
    assert!(sim.stats().switches > 50 && sink.0 > 9000);
    assert_eq!(after - before, 0, "allocations while stepping");
}
