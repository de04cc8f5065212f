//! No heap allocation while stepping: a counting global allocator around the solver, the
//! launch simulation, and the FMU's C API (fmi2SetReal, fmi2DoStep, fmi2GetReal,
//! fmi2GetInteger) with logging off and with every log category on.

mod api;
mod common;

use std::cell::Cell;

use common::counting::{allocations, Counting};

use nalgebra::SVector;
use shorad_launch::model::Params;
use shorad_launch::simulation::Simulator;
use shorad_launch::solver::{Direction, EventFunctions, OdeSystem, Outcome, Tolerances, Tsit5};

#[global_allocator]
static GLOBAL: Counting = Counting;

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
    let mut s = Tsit5::new(Tolerances::relative(1e-8), 0.0, y0);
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

/// Counts the FMU's messages without allocating.
#[derive(Default)]
struct Counter {
    messages: Cell<u64>,
    events: Cell<u64>,
    bytes: Cell<u64>,
}

impl fmi::fmi2::import::LogReceiver for Counter {
    fn message(&self, m: &fmi::fmi2::import::LogMessage<'_>) {
        self.messages.set(self.messages.get() + 1);
        self.bytes
            .set(self.bytes.get() + m.text.to_bytes().len() as u64);
        if m.category == c"logEvents" {
            self.events.set(self.events.get() + 1);
        }
    }
}

/// 3000 x (fmi2SetReal, fmi2DoStep, fmi2GetReal of every Real output, fmi2GetInteger)
/// through the C API, the messages going through the importer's C logger shim to a
/// counter; with `logging_on`, every category is enabled (loggingOn = fmi2True, then
/// fmi2SetDebugLogging(fmi2True) of all categories). Returns the allocations in the loop
/// (from the first fmi2GetInteger on), in all and per function, and the counter.
fn c_api_allocations(logging_on: bool) -> (u64, [u64; 4], Counter) {
    use api::*;
    let sink = fmi::fmi2::import::LogSink::new(Counter::default());
    let cb = sink.callbacks();
    let name = c"alloc";
    let guid = std::ffi::CString::new(guid()).unwrap();
    // SAFETY: valid strings and callbacks; the sink outlives the instance (freed below).
    let c = unsafe {
        ffi::instantiate::<L>(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            c"".as_ptr(),
            &cb,
            fmi2False,
            logging_on as fmi2Boolean,
        )
    };
    assert!(!c.is_null());
    if logging_on {
        // SAFETY: c is live; no categories means all of them.
        let s = unsafe { ffi::set_debug_logging::<L>(c, fmi2True, 0, std::ptr::null()) };
        assert_eq!(s, fmi2Status::fmi2OK);
    }
    assert_eq!(setup(c, Some(3.0)), fmi2Status::fmi2OK);
    assert_eq!(enter_init(c), fmi2Status::fmi2OK);
    assert_eq!(exit_init(c), fmi2Status::fmi2OK);
    let outs: Vec<u32> = shorad_launch::fmu::variables::real_outputs()
        .map(|(vr, _)| vr)
        .collect();
    let mut values = vec![0.0; outs.len()];
    let inputs = [vr("ground.y1"), vr("ground.v1")];
    let phase = [vr("missile.phase")];
    let mut p = [0i32];
    let messages_before = sink.receiver().messages.get();
    let before = allocations();
    let mut phases_seen = [false; 3];
    // SAFETY: c is live; both arrays hold one element.
    unsafe { ffi::get_integer::<L>(c, phase.as_ptr(), 1, p.as_mut_ptr()) };
    phases_seen[p[0] as usize] = true;
    let mut per_call = [0u64; 4];
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        // A slowly rising ground under the front leg: the inputs change at every step.
        let u = [1e-6 * k as f64, 1e-3];
        let a0 = allocations();
        assert_eq!(set_real(c, &inputs, &u), fmi2Status::fmi2OK);
        let a1 = allocations();
        assert_eq!(do_step(c, t, 1e-3), fmi2Status::fmi2OK);
        let a2 = allocations();
        assert_eq!(get_real(c, &outs, &mut values), fmi2Status::fmi2OK);
        let a3 = allocations();
        // SAFETY: c is live; both arrays hold one element.
        let s = unsafe { ffi::get_integer::<L>(c, phase.as_ptr(), 1, p.as_mut_ptr()) };
        assert_eq!(s, fmi2Status::fmi2OK);
        let a4 = allocations();
        for (i, d) in [a1 - a0, a2 - a1, a3 - a2, a4 - a3].iter().enumerate() {
            per_call[i] += d;
        }
        phases_seen[p[0] as usize] = true;
    }
    let during = allocations() - before;
    let messages = sink.receiver().messages.get() - messages_before;
    assert_eq!(terminate(c), fmi2Status::fmi2OK);
    free(c);
    println!(
        "logging {}: 3000 x (fmi2SetReal, fmi2DoStep, fmi2GetReal of {} outputs, fmi2GetInteger), phases seen {phases_seen:?}: {messages} messages, {during} allocations (per function {per_call:?})",
        if logging_on { "on (all categories)" } else { "off" },
        outs.len()
    );
    assert_eq!(
        phases_seen,
        [true, true, true],
        "the steps must cross the release and the exit"
    );
    (during, per_call, sink.into_receiver())
}

#[test]
fn no_allocation_in_do_step_and_get_set_through_the_c_api() {
    let (during, per_call, log) = c_api_allocations(false);
    assert_eq!((during, per_call), (0, [0; 4]));
    assert_eq!(log.events.get(), 0, "logEvents is off");
}

#[test]
fn no_allocation_in_do_step_and_get_set_with_logging_on() {
    let (during, per_call, log) = c_api_allocations(true);
    assert_eq!((during, per_call), (0, [0; 4]));
    // Every call is logged (logCalls) and so are the release and the exit (logEvents).
    assert!(log.messages.get() >= 4 * 3000 + 2, "{}", log.messages.get());
    assert_eq!(log.events.get(), 2);
    println!(
        "{} messages of {} bytes in all",
        log.messages.get(),
        log.bytes.get()
    );
}

/// The bytes an instance of `fmu_type` allocates from fmi2Instantiate to the end of
/// initialization.
fn bytes_to_initialize(fmu_type: i32) -> u64 {
    use api::*;
    let log = Log::new();
    let before = common::counting::allocated_bytes();
    let c = log.instantiate_as("bytes", fmu_type);
    assert!(!c.is_null());
    assert_eq!(setup(c, Some(3.0)), fmi2Status::fmi2OK);
    assert_eq!(enter_init(c), fmi2Status::fmi2OK);
    assert_eq!(exit_init(c), fmi2Status::fmi2OK);
    let bytes = common::counting::allocated_bytes() - before;
    free(c);
    bytes
}

/// The room for the deferred steps of the summary outputs (512 steps of about half a
/// kilobyte) is made for Co-Simulation only: a Model Exchange importer integrates, and its
/// instance never holds a step. A Model Exchange instance allocates less than a tenth of a
/// Co-Simulation one's to be initialized.
#[test]
fn only_a_co_simulation_instance_makes_room_for_deferred_steps() {
    use api::*;
    let (me, cs) = (
        bytes_to_initialize(fmi2ModelExchange),
        bytes_to_initialize(fmi2CoSimulation),
    );
    println!("allocated to initialize: Model Exchange {me} bytes, Co-Simulation {cs} bytes");
    assert!(cs >= 200 * 1024, "the room: {cs} bytes");
    assert!(
        me * 10 < cs,
        "Model Exchange {me} bytes, Co-Simulation {cs} bytes"
    );
}
