//! No heap allocation while stepping: a counting global allocator around the solver and the
//! launch simulation.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use nalgebra::SVector;
use shorad_launch::model::Params;
use shorad_launch::simulation::Simulator;
use shorad_launch::solver::{Direction, Dopri5, EventFunctions, OdeSystem, Outcome, Tolerances};

struct Counting;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator unchanged; only counts calls on this thread.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: ptr came from System.alloc with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> u64 {
    ALLOCS.with(|c| c.get())
}

/// A bouncing ball: an event at every bounce.
struct Ball;
impl OdeSystem<2> for Ball {
    fn rhs(&self, _t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(y[1], -9.81)
    }
}
impl EventFunctions<2, 1> for Ball {
    fn events(&self, _t: f64, y: &SVector<f64, 2>) -> [f64; 1] {
        [y[0]]
    }
    fn directions(&self) -> [Direction; 1] {
        [Direction::Falling]
    }
}

#[test]
fn no_allocation_while_stepping() {
    // The solver with events: 10,000 steps, an event every few.
    let y0 = SVector::<f64, 2>::new(1.0, 0.0);
    let mut s = Dopri5::new(Tolerances::relative(1e-8), 0.0, y0);
    s.restart(&Ball, 0.0, y0);
    let before = allocations();
    let (mut steps, mut events) = (0u64, 0u64);
    let mut t_end = 0.0;
    while steps < 10_000 {
        t_end += 0.01;
        if let Outcome::Event { t, .. } = s.integrate(&Ball, t_end).unwrap() {
            let mut y = *s.y();
            y[0] = 0.0;
            y[1] = 5.0; // kicked back up at the same speed every time
            s.restart(&Ball, t, y);
            events += 1;
            t_end = t;
        }
        steps = s.stats().accepted;
    }
    let solver_allocs = allocations() - before;

    // The launch: 10,000 communication steps across release and exit.
    let mut sim = Simulator::new(Params::default(), 1e-8, 0.0).unwrap();
    let before = allocations();
    for k in 1..=10_000 {
        sim.advance_to(k as f64 * 1e-4).unwrap();
        std::hint::black_box(sim.outputs());
    }
    let sim_allocs = allocations() - before;
    println!(
        "solver: {steps} steps, {events} events, {solver_allocs} allocations; launch: {} steps, phase {:?}, {sim_allocs} allocations",
        sim.stats().accepted,
        sim.phase()
    );
    assert!(events > 50);
    assert!(sim.exit().is_some());
    assert_eq!(solver_allocs, 0);
    assert_eq!(sim_allocs, 0);
}
