//! An early return asked for during an advance (FMI 3's intermediate update) lands inside the
//! step just taken, where its dense output stands: a time asked for before that step's
//! start (whose steps were offered and passed) is that start. The state there is the
//! launch's state at that time (that of a run that went there directly, to 1e-9 of each
//! state's scale; a state taken off the step's polynomial outside its span was off by 2.5e-3),
//! and the simulation's checkpoint is one it accepts back (it refuses a time outside the
//! solver's last step).

use shorad_launch::model::{Params, STATE_SCALES};
use shorad_launch::simulation::{Advance, Simulator};

#[test]
fn an_early_return_before_the_last_step_lands_at_its_start() {
    for (calls, back) in [(5, 1e-4), (12, 0.02), (40, 0.3), (3, 0.0)] {
        let mut sim = Simulator::new(Params::default(), 1e-6, 0.0).expect("a valid launcher");
        sim.advance_to(0.1).expect("the launch integrates");
        let start = sim.time();
        let mut seen = Vec::new();
        // After `calls` steps, ask for a time `back` after the advance's start.
        let mut on_step = |now: f64| {
            seen.push(now);
            (seen.len() == calls).then_some(start + back)
        };
        let reached = sim
            .advance(3.0, false, &mut on_step)
            .expect("the launch integrates");
        let Advance::Requested(t) = reached else {
            panic!("asked to return early, got {reached:?}");
        };
        // The step just taken when the return was asked for began at the time offered
        // before (the advance's start for the first).
        let step_start = if calls >= 2 { seen[calls - 2] } else { start };
        assert_eq!(
            t,
            (start + back).clamp(step_start, seen[calls - 1]),
            "{calls} calls"
        );
        assert_eq!(sim.time(), t);
        let mut direct = Simulator::new(Params::default(), 1e-6, 0.0).expect("a valid launcher");
        direct.advance_to(t).expect("the launch integrates");
        let (x, y) = (sim.state(), direct.state());
        for k in 0..x.len() {
            assert!(
                (x[k] - y[k]).abs() <= 1e-9 * STATE_SCALES[k],
                "{calls} calls, state {k} at t = {t}: {} vs {}",
                x[k],
                y[k]
            );
        }
        Simulator::from_checkpoint(&sim.checkpoint()).expect("its own checkpoint");
    }
}
