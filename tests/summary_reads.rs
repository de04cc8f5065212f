//! The summary outputs read at a communication point inside a solver step: the route that
//! settles quantities by their bounds over the step and takes the others in on their
//! polynomials (`Simulator::read_summary`) gives the records of the pass over the dense
//! output through the state (`Simulator::summary`) to rounding: peaks to 1e-12 of their size,
//! their times and the settling times to 1e-9 s, at every point of launches in several
//! parameter corners and under ground inputs.

use shorad_launch::model::{Inputs, Params};
use shorad_launch::simulation::watch::{Summary, Watched};
use shorad_launch::simulation::Simulator;
use shorad_launch::solver::extrema::Figure;

fn compare(params: Params, inputs: Inputs, rtol: f64) -> usize {
    let mut sim = Simulator::new(params, rtol, 0.0).expect("a valid launcher");
    sim.set_inputs(inputs);
    let (mut points, mut worst) = (0, 0.0f64);
    for k in 1..=3000 {
        let t = k as f64 * 1e-3;
        sim.advance_to(t).expect("the launch integrates");
        let exact = sim.summary();
        sim.read_summary();
        let fast = sim.summary_figures();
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

/// Ground inputs set at every communication point (what a master coupling a ground model
/// does), each a change the launcher cannot feel (1e-15 m under one leg, back and forth):
/// the records take in each step up to the point of the change before the restart there, so
/// that the summary is that of the launch with the inputs left alone (peaks to 1e-8 of
/// their size, their times and the settling times to 1e-6 s), not the communication
/// points' samples of it (peaks low by up to 3e-5 of their size, times on the 1 ms grid).
#[test]
fn inputs_set_at_every_point_leave_the_summary_whole() {
    use shorad_launch::solver::extrema::Record;
    let params = Params::default();
    let mut alone = Simulator::new(params, 1e-9, 0.0).expect("a valid launcher");
    let mut set = Simulator::new(params, 1e-9, 0.0).expect("a valid launcher");
    for k in 1..=3000 {
        let y1 = if k % 2 == 0 { 1e-15 } else { 0.0 };
        set.set_inputs(Inputs {
            y1,
            ..Inputs::default()
        });
        let t = k as f64 * 1e-3;
        alone.advance_to(t).expect("the launch integrates");
        set.advance_to(t).expect("the launch integrates");
    }
    let (a, b) = (alone.summary(), set.summary());
    for (k, (ra, rb)) in a.records.iter().zip(&b.records).enumerate() {
        let Record {
            peak,
            time,
            last_above,
        } = *rb;
        assert!(
            (peak - ra.peak).abs() <= 1e-8 * ra.peak.abs(),
            "quantity {k}: peak {peak} vs {}",
            ra.peak
        );
        assert!(
            (time - ra.time).abs() <= 1e-6 && (last_above - ra.last_above).abs() <= 1e-6,
            "quantity {k}: times {:?} vs {:?}",
            (time, last_above),
            (ra.time, ra.last_above)
        );
    }
}
