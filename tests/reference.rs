//! The default launch against the independent reference implementation (../shared/reference).

mod common;

use common::{json_number, shared_dir, Csv};
use shorad_launch::model::{Outputs, Params};
use shorad_launch::simulation::Simulator;

type Getter = fn(&Outputs) -> f64;

/// Every reference column and how to read it from the outputs.
const COLUMNS: &[(&str, Getter)] = &[
    ("stand.y", |o| o.stand_y),
    ("stand.v", |o| o.stand_v),
    ("stand.a", |o| o.stand_a),
    ("stand.phi", |o| o.stand_phi),
    ("stand.w", |o| o.stand_w),
    ("stand.alpha", |o| o.stand_alpha),
    ("sight.phi", |o| o.sight_phi),
    ("sight.w", |o| o.sight_w),
    ("sight.alpha", |o| o.sight_alpha),
    ("missile.x", |o| o.missile_x),
    ("missile.v", |o| o.missile_v),
    ("missile.a", |o| o.missile_a),
    ("missile.m", |o| o.missile_m),
    ("missile.J", |o| o.missile_j),
    ("motor.thrust", |o| o.thrust),
    ("legs.F1", |o| o.leg_f1),
    ("legs.F2", |o| o.leg_f2),
    ("missile.phase", |o| o.phase as i32 as f64),
];

#[test]
fn default_launch_matches_reference() {
    let dir = shared_dir().join("reference");
    let csv = Csv::load(&dir.join("rbs70_default.csv"));
    let json = std::fs::read_to_string(dir.join("rbs70_default.json")).expect("reference json");
    let time = csv.column("time");

    let mut sim = Simulator::new(Params::default(), 1e-10, 0.0).unwrap();
    let mut ours: Vec<Outputs> = Vec::with_capacity(time.len());
    for &t in &time {
        sim.advance_to(t).unwrap();
        ours.push(sim.outputs());
    }

    let release = sim.release_time().expect("released");
    let exit = sim.exit().expect("left the tube");
    let (ref_release, ref_exit) = (
        json_number(&json, "release_time"),
        json_number(&json, "exit_time"),
    );
    println!(
        "release {release:.12} (ref {ref_release:.12}, diff {:.1e}); exit {:.12} (ref {ref_exit:.12}, diff {:.1e})",
        (release - ref_release).abs(),
        exit.time,
        (exit.time - ref_exit).abs()
    );
    assert!((release - ref_release).abs() < 1e-8);
    assert!((exit.time - ref_exit).abs() < 1e-8);
    assert!((exit.speed - json_number(&json, "exit_speed")).abs() < 1e-6);
    assert!((exit.sight_phi - json_number(&json, "sight.phiExit")).abs() < 1e-8);
    assert!((exit.sight_w - json_number(&json, "sight.wExit")).abs() < 1e-6);

    let mut worst: f64 = 0.0;
    for (name, get) in COLUMNS {
        let reference = csv.column(name);
        let peak = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let (mut err, mut at) = (0.0f64, 0.0);
        for (k, o) in ours.iter().enumerate() {
            let e = (get(o) - reference[k]).abs();
            if e > err {
                err = e;
                at = time[k];
            }
        }
        let rel = err / peak;
        worst = worst.max(rel);
        println!(
            "{name:<14} peak {peak:>12.5e}  max error {err:.2e} ({rel:.1e} of peak) at t = {at}"
        );
        assert!(
            rel < 1e-6,
            "{name}: error {err:e} is {rel:e} of its peak {peak:e}, at t = {at}"
        );
    }
    println!("worst error relative to peak: {worst:.2e}");
}

#[test]
fn default_tolerance_is_close_too() {
    let dir = shared_dir().join("reference");
    let csv = Csv::load(&dir.join("rbs70_default.csv"));
    let time = csv.column("time");
    let mut sim = Simulator::new(Params::default(), 1e-6, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    let refs: Vec<(Vec<f64>, f64, Getter)> = COLUMNS
        .iter()
        .map(|(n, g)| {
            let c = csv.column(n);
            let peak = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            (c, peak, *g)
        })
        .collect();
    for (k, &t) in time.iter().enumerate() {
        sim.advance_to(t).unwrap();
        let o = sim.outputs();
        for (c, peak, g) in &refs {
            worst = worst.max((g(&o) - c[k]).abs() / peak);
        }
    }
    println!("rtol 1e-6: worst error relative to peak {worst:.2e}");
    assert!(worst < 1e-4);
}
