//! The summary outputs read at a communication point inside a solver step: the route that
//! settles quantities by their bounds over the step and takes the others in on their
//! polynomials (`Simulator::summary_figures_with`) gives the records of the pass over the dense
//! output through the state (`Simulator::summary`) to rounding: peaks to 1e-12 of their size,
//! their times and the settling times to 1e-9 s, at every point of launches in several
//! parameter corners and under ground inputs. Likewise the state read on the step's
//! polynomials (`Simulator::state_on`) is the state (`Simulator::state`, the dense output's
//! weights form) to rounding (1e-14 of its size and of the component's scale), at every
//! point.

use shorad_launch::model::{Inputs, Params, STATE_SCALES};
use shorad_launch::simulation::watch::{Summary, Watched, WATCHED};
use shorad_launch::simulation::{Simulator, StepBounds, StepStates};
use shorad_launch::solver::extrema::Figure;

fn compare(params: Params, inputs: Inputs, rtol: f64) -> usize {
    let mut sim = Simulator::new(params, rtol, 0.0).expect("a valid launcher");
    sim.set_inputs(inputs);
    let mut bounds = StepBounds::default();
    let mut states = StepStates::default();
    let (mut points, mut worst) = (0, 0.0f64);
    for k in 1..=3000 {
        let t = k as f64 * 1e-3;
        sim.advance_to(t).expect("the launch integrates");
        let (x, on) = (sim.state(), sim.state_on(&mut states));
        for i in 0..x.len() {
            assert!(
                (x[i] - on[i]).abs() <= 1e-14 * (x[i].abs() + STATE_SCALES[i]),
                "t = {t}, state {i}: {} on the polynomials vs {}",
                on[i],
                x[i]
            );
        }
        let exact = sim.summary();
        let mut fast = [0.0; 3 * WATCHED];
        sim.summary_figures_with(&mut bounds, &mut fast);
        for (k, (w, b)) in Watched::ALL.iter().zip(&exact.records).enumerate() {
            let figure = |f: Figure| fast[Summary::slot(*w, f)];
            let (peak, time, last_above) = (
                figure(Figure::Peak),
                figure(Figure::PeakTime),
                figure(Figure::Settle),
            );
            assert!(
                (peak - b.peak).abs() <= 1e-12 * (1.0 + b.peak.abs()),
                "t = {t}, quantity {k}: peak {peak} vs {}",
                b.peak
            );
            assert!(
                (time - b.time).abs() <= 1e-9 && (last_above - b.last_above).abs() <= 1e-9,
                "t = {t}, quantity {k}: times {:?} vs {:?}",
                (time, last_above),
                (b.time, b.last_above)
            );
            worst = worst.max((peak - b.peak).abs() / (1.0 + b.peak.abs()));
        }
        points += 1;
    }
    println!("rtol {rtol}: worst relative difference of a peak {worst:.1e}");
    points
}

#[test]
fn reads_by_bounds_give_the_records_of_the_full_pass() {
    let mut points = compare(Params::default(), Inputs::default(), 1e-6);
    points += compare(Params::default(), Inputs::default(), 1e-9);
    let mut soft = Params::default();
    soft.legs_k1 *= 0.5;
    soft.legs_c2 *= 3.0;
    soft.sight_k *= 0.6;
    let ground = Inputs {
        y1: 0.004,
        y2: -0.003,
        v1: 0.01,
        v2: 0.0,
    };
    points += compare(soft, ground, 1e-6);
    assert_eq!(points, 9000);
}
