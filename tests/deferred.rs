//! The summary outputs of a simulation that defers them (keeps the steps it leaves and the
//! points it restarts from, and takes them in when the summary is asked for) are, to the
//! bit, those of one that takes each step in as it leaves it: whatever the reads, with room
//! for the whole launch or for a few steps only, across the release, the exit and the thrust
//! breakpoints, with ground inputs changed along the way, and through copies (FMU states)
//! and checkpoints (serialized FMU states) made while steps are kept.

mod api;

use api::*;
use fmi2Status::*;
use shorad_launch::fmu::variables::summary_outputs;
use shorad_launch::model::{Inputs, Params};
use shorad_launch::simulation::watch::Summary;
use shorad_launch::simulation::Simulator;

/// A seeded generator of small numbers (the test's own: no crate, the same every run).
struct Seq(u64);
impl Seq {
    fn below(&mut self, n: u64) -> u64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 33) % n
    }
}

/// The ground inputs at communication point `k` of a launch where they change (every 400
/// points, a step in the ground under one leg and a rate under the other).
fn ground(k: u32) -> Inputs {
    let j = (k / 400) as f64;
    Inputs {
        y1: 1e-4 * (j % 3.0),
        y2: -2e-4 * (j % 2.0),
        v1: 0.0,
        v2: 1e-3 * (j % 4.0 - 1.5),
    }
}

fn assert_same(deferring: &Summary, eager: &Summary, what: &str) {
    assert_eq!(
        deferring.until.to_bits(),
        eager.until.to_bits(),
        "{what}: until"
    );
    for (k, (d, e)) in deferring.records.iter().zip(&eager.records).enumerate() {
        for (x, y) in [
            (d.peak, e.peak),
            (d.time, e.time),
            (d.last_above, e.last_above),
        ] {
            assert_eq!(
                x.to_bits(),
                y.to_bits(),
                "{what}: quantity {k}: {d:?} vs {e:?}"
            );
        }
    }
}

/// A launch of 3000 points of 1 ms, the summary read at points of `reads` (one in
/// `reads`, chosen at random; never at 0), with room for `room` kept entries, ground inputs
/// changed if `inputs`; the eager simulation reads the summary outputs there as an FMU does
/// (so that its bounds settle quantities of the stretch that takes the step in). Returns
/// how many reads compared.
fn run(params: Params, rtol: f64, room: usize, reads: u64, inputs: bool, seed: u64) -> usize {
    let mut eager = Simulator::new(params, rtol, 0.0).expect("a valid launcher");
    let mut deferring = Simulator::new(params, rtol, 0.0).expect("a valid launcher");
    deferring.defer_summary(room);
    let mut seq = Seq(seed);
    let mut compared = 0;
    for k in 1..=3000u32 {
        if inputs {
            eager.set_inputs(ground(k));
            deferring.set_inputs(ground(k));
        }
        let t = k as f64 * 1e-3;
        eager.advance_to(t).expect("the launch integrates");
        deferring.advance_to(t).expect("the launch integrates");
        // The records as taken in (up to the end of the last step left), not brought up to
        // now: what a stretch that skipped quantities left of them.
        assert_same(
            &deferring.checkpoint().summary,
            &eager.checkpoint().summary,
            &format!("records, room {room}, t = {t}"),
        );
        if reads > 0 && seq.below(reads) == 0 {
            let what = format!("room {room}, t = {t}");
            // A read inside the step makes its bounds: taking the step in as the solver
            // leaves it then skips the quantities they settle.
            eager.read_summary();
            // Through a copy (what is kept is taken into the copy's summary), then as a
            // read does (taken in place, the next step then taken in as it is left).
            assert_same(&deferring.clone().summary(), &eager.summary(), &what);
            if seq.below(2) == 0 {
                deferring.take_in_deferred();
            }
            assert_same(&deferring.summary(), &eager.summary(), &what);
            compared += 1;
        }
    }
    assert_same(&deferring.summary(), &eager.summary(), "at the end");
    compared
}

#[test]
fn a_deferred_summary_is_the_eager_one() {
    let mut soft = Params::default();
    soft.legs_k1 *= 0.5;
    soft.sight_k *= 0.6;
    let mut compared = 0;
    for (room, reads) in [(512, 0), (512, 300), (512, 3), (7, 50), (1, 20), (0, 10)] {
        compared += run(
            Params::default(),
            1e-6,
            room,
            reads,
            false,
            room as u64 + reads,
        );
        compared += run(soft, 1e-6, room, reads, true, 3 * room as u64 + reads);
    }
    compared += run(Params::default(), 1e-9, 2048, 100, true, 5);
    // Read at every point, as a master reads the outputs: the eager simulation's bounds
    // settle quantities in every step it leaves, the event steps among them.
    for rtol in [1e-6, 1e-9] {
        compared += run(Params::default(), rtol, 512, 1, false, 1);
        compared += run(soft, rtol, 512, 1, true, 1);
    }
    assert!(compared > 1000, "{compared} reads compared");
}

/// Copies and checkpoints taken while steps are kept give the launch's summary when the
/// run goes on from them (a copy put back into a simulation that defers, `clone_from`, as
/// an FMU state is set; one restored from its checkpoint, as a serialized one is).
#[test]
fn copies_and_checkpoints_taken_while_steps_are_kept_go_on_alike() {
    let params = Params::default();
    let mut eager = Simulator::new(params, 1e-6, 0.0).expect("a valid launcher");
    let mut deferring = Simulator::new(params, 1e-6, 0.0).expect("a valid launcher");
    deferring.defer_summary(512);
    let mut saved = Vec::new();
    for k in 1..=3000u32 {
        let t = k as f64 * 1e-3;
        eager.advance_to(t).expect("the launch integrates");
        deferring.advance_to(t).expect("the launch integrates");
        if k % 700 == 0 {
            saved.push((
                k,
                eager.summary(),
                deferring.clone(),
                deferring.checkpoint(),
            ));
        }
    }
    let end = eager.summary();
    assert_same(&deferring.summary(), &end, "the run itself");
    for (k, at_k, copy, checkpoint) in saved {
        let what = format!("saved at point {k}");
        assert_same(&copy.summary(), &at_k, &what);
        // Set back into the simulation that defers (its room kept), and restored.
        let mut back = Simulator::new(params, 1e-6, 0.0).expect("a valid launcher");
        back.defer_summary(512);
        back.clone_from(&copy);
        let mut restored = Simulator::from_checkpoint(&checkpoint).expect("its own checkpoint");
        restored.defer_summary(512);
        for sim in [&mut back, &mut restored] {
            assert_same(&sim.summary(), &at_k, &what);
            for j in k + 1..=3000 {
                sim.advance_to(j as f64 * 1e-3)
                    .expect("the launch integrates");
            }
            assert_same(&sim.summary(), &end, &what);
        }
    }
}

/// Through the C API: an instance that reads no output until the end (so that it keeps
/// every step), whose FMU state is taken at 1 s, serialized at 2 s and read back, and set
/// again, reads the summary outputs of an instance that reads every output after every step
/// (so that it takes every step in as it leaves it), to the bit: at the end, and after going
/// back to 1 s, at 1 s and at the end again.
#[test]
fn fmu_states_taken_while_steps_are_kept_give_the_summary_outputs() {
    let summary: Vec<u32> = summary_outputs().map(|(vr, _)| vr).collect();
    let log = Log::new();
    let ready = |name: &str| {
        let c = log.instantiate(name);
        assert_eq!(setup(c, Some(3.0)), fmi2OK);
        assert_eq!(enter_init(c), fmi2OK);
        assert_eq!(exit_init(c), fmi2OK);
        c
    };
    let (reading, keeping) = (ready("reading"), ready("keeping"));
    let read = |c: fmi2Component| {
        let mut v = vec![0.0; summary.len()];
        assert_eq!(get_real(c, &summary, &mut v), fmi2OK);
        v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>()
    };
    let mut at_one = Vec::new();
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let mut bytes = Vec::new();
    for k in 0..3000 {
        let t = k as f64 * 1e-3;
        assert_eq!(do_step(reading, t, 1e-3), fmi2OK);
        assert_eq!(do_step(keeping, t, 1e-3), fmi2OK);
        let now = read(reading);
        if k + 1 == 1000 {
            at_one = now;
            // SAFETY: keeping is live; state is a slot the FMU fills (freed below).
            let r = unsafe { ffi::get_fmu_state::<L>(keeping, &mut state) };
            assert_eq!(r, fmi2OK);
        }
        if k + 1 == 2000 {
            bytes = serialize_state(keeping, state);
        }
    }
    let end = read(reading);
    assert_eq!(read(keeping), end, "the run itself");
    let (r, back) = deserialize(keeping, &bytes);
    assert_eq!(r, fmi2OK);
    for s in [state, back] {
        // SAFETY: keeping is live and s one of its states.
        assert_eq!(unsafe { ffi::set_fmu_state::<L>(keeping, s) }, fmi2OK);
        assert_eq!(read(keeping), at_one, "set back to 1 s");
        for k in 1000..3000 {
            assert_eq!(do_step(keeping, k as f64 * 1e-3, 1e-3), fmi2OK);
        }
        assert_eq!(read(keeping), end, "from 1 s to the end again");
        // The next pass goes back again, read only at its end.
        // SAFETY: as above.
        assert_eq!(unsafe { ffi::set_fmu_state::<L>(keeping, s) }, fmi2OK);
        for k in 1000..3000 {
            assert_eq!(do_step(keeping, k as f64 * 1e-3, 1e-3), fmi2OK);
        }
        assert_eq!(read(keeping), end, "from 1 s to the end, unread");
    }
    assert_eq!(free_state(keeping, state), fmi2OK);
    assert_eq!(free_state(keeping, back), fmi2OK);
    free(reading);
    free(keeping);
}

/// An instance that reads every Real output after every step (one list, as a master
/// does), but at every seventh point the outputs that are not summary outputs only, gives
/// at every point the summary outputs of the full pass over the dense output through the
/// state (`Simulator::summary` of the same launch alongside): peaks to 1e-12 of their size,
/// their times and the settling times to 1e-9 s. (A read that moves only settling times
/// copies only those into the point's values: the others must be those an earlier read
/// left there.)
#[test]
fn every_output_read_at_every_point_gives_the_summary_of_the_full_pass() {
    use shorad_launch::fmu::variables::{real_outputs, signal_outputs, Access};
    use shorad_launch::solver::extrema::Figure;
    let all: Vec<u32> = real_outputs().map(|(vr, _)| vr).collect();
    let signals: Vec<u32> = signal_outputs().map(|(vr, _)| vr).collect();
    let log = Log::new();
    let c = log.instantiate("all");
    assert_eq!(setup(c, Some(3.0)), fmi2OK);
    assert_eq!(enter_init(c), fmi2OK);
    assert_eq!(exit_init(c), fmi2OK);
    let tol = shorad_launch::fmu::DEFAULT_TOLERANCE;
    let mut sim = Simulator::new(Params::default(), tol, 0.0).expect("a valid launcher");
    let mut v = vec![0.0; all.len()];
    let mut compared = 0;
    for k in 0..3000 {
        let t = (k + 1) as f64 * 1e-3;
        assert_eq!(do_step(c, k as f64 * 1e-3, 1e-3), fmi2OK);
        sim.advance_to(t).expect("the launch integrates");
        if k % 7 == 3 {
            let n = signals.len();
            assert_eq!(get_real(c, &signals, &mut v[..n]), fmi2OK);
            continue;
        }
        assert_eq!(get_real(c, &all, &mut v), fmi2OK);
        let exact = sim.summary();
        for (i, (_, var)) in real_outputs().enumerate() {
            let Access::Summary(w, figure) = var.access else {
                continue;
            };
            let r = &exact.records[w as usize];
            let (got, want) = (
                v[i],
                match figure {
                    Figure::Peak => r.peak,
                    Figure::PeakTime => r.time,
                    Figure::Settle => r.last_above,
                },
            );
            let bound = match figure {
                Figure::Peak => 1e-12 * (1.0 + want.abs()),
                _ => 1e-9,
            };
            assert!(
                (got - want).abs() <= bound,
                "t = {t}: {} = {got}, the full pass gives {want}",
                var.name
            );
            compared += 1;
        }
    }
    assert!(compared > 2500 * 23, "{compared} summary outputs compared");
    free(c);
}

/// The serialized form of the FMU state `s` of `c`.
fn serialize_state(c: fmi2Component, s: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0;
    // SAFETY: c is live, s one of its states; the buffer holds n bytes.
    unsafe {
        assert_eq!(ffi::serialized_fmu_state_size::<L>(c, s, &mut n), fmi2OK);
        let mut b = vec![0u8; n];
        let r = ffi::serialize_fmu_state::<L>(c, s, b.as_mut_ptr() as *mut std::ffi::c_char, n);
        assert_eq!(r, fmi2OK);
        b
    }
}
