//! Every committed reference set (tests/reference/data, written by the independent Python
//! implementation of docs/physics.md) against the simulation at rtol 1e-10: event times within
//! 1e-8 s, every output within 1e-6 of its peak; and the default set at the default tolerance.

mod common;

use std::path::{Path, PathBuf};

use common::Csv;
use serde_json::Value;
use shorad_launch::model::{Inputs, Outputs, Params};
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
    ("missile.tRelease", |o| o.release_time),
    ("missile.tExit", |o| o.exit.time),
    ("missile.vExit", |o| o.exit.speed),
    ("sight.phiExit", |o| o.exit.sight_phi),
    ("sight.wExit", |o| o.exit.sight_w),
];

fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference/data")
}

/// One reference set: its parameters, input schedule, events and sampled outputs.
struct Case {
    name: String,
    params: Params,
    /// (time, inputs from then on), in time order.
    inputs: Vec<(f64, Inputs)>,
    /// (kind, time) of every event.
    events: Vec<(String, f64)>,
    csv: Csv,
}

fn number(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key} in {v}"))
}

impl Case {
    fn load(name: &str) -> Case {
        let dir = data_dir();
        let text = std::fs::read_to_string(dir.join(format!("{name}.json"))).expect("case json");
        let json: Value = serde_json::from_str(&text).expect("valid json");
        let mut params = Params::default();
        for (key, value) in json["parameters"].as_object().expect("parameters") {
            let spec = Params::spec(key).unwrap_or_else(|| panic!("unknown parameter {key}"));
            (spec.set)(&mut params, value.as_f64().expect("number"));
        }
        let inputs = json["ground_inputs"]
            .as_array()
            .expect("ground_inputs")
            .iter()
            .map(|g| {
                let inp = Inputs {
                    y1: number(g, "y1"),
                    y2: number(g, "y2"),
                    v1: number(g, "v1"),
                    v2: number(g, "v2"),
                };
                (number(g, "time"), inp)
            })
            .collect();
        let events = json["events"]
            .as_array()
            .expect("events")
            .iter()
            .map(|e| {
                (
                    e["kind"].as_str().expect("kind").to_string(),
                    number(e, "time"),
                )
            })
            .collect();
        Case {
            name: name.to_string(),
            params,
            inputs,
            events,
            csv: Csv::load(&dir.join(format!("{name}.csv"))),
        }
    }

    /// The simulation's outputs at the reference's sample times (inputs changed at their
    /// times, the values after every change), and the event times it saw.
    fn simulate(&self, rtol: f64) -> (Vec<Outputs>, Vec<(String, f64)>) {
        let mut sim = Simulator::new(self.params, rtol, 0.0).expect("valid parameters");
        let mut pending = self.inputs.iter().peekable();
        let mut out = Vec::new();
        let mut events = Vec::new();
        let (mut release, mut phase) = (None, sim.phase());
        for &t in &self.csv.column("time") {
            while let Some((ti, inp)) = pending.next_if(|(ti, _)| *ti <= t) {
                sim.advance_to(*ti).expect("advance");
                sim.set_inputs(*inp);
            }
            let before = sim.clone();
            sim.advance_to(t).expect("advance");
            let o = sim.outputs();
            if sim.release_time() != release {
                release = sim.release_time();
                events.push(("release".to_string(), release.expect("released")));
            }
            if o.phase != phase {
                let kind = match (phase as i32, o.phase as i32) {
                    (1, 2) => Some(("exit", o.exit.time)),
                    (1, 0) => Some(("fallback", fall_back_time(before, t))),
                    _ => None,
                };
                if let Some((k, te)) = kind {
                    events.push((k.to_string(), te));
                }
                phase = o.phase;
            }
            out.push(o);
        }
        (out, events)
    }
}

/// When the missile, in the tube at `sim`, is back on its stop before `t`: bisection on copies
/// of the simulator (its steps do not depend on the target time, so each copy meets the same
/// event).
fn fall_back_time(sim: Simulator, t: f64) -> f64 {
    let (mut lo, mut hi) = (sim.time(), t);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        let mut probe = sim.clone();
        probe.advance_to(mid).expect("advance");
        if probe.phase() == shorad_launch::model::Phase::Held {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// Worst |ours − reference| / peak over all columns, printing each column's figure.
fn compare(case: &Case, ours: &[Outputs], bound: f64) -> f64 {
    let time = case.csv.column("time");
    let mut worst: f64 = 0.0;
    for (name, get) in COLUMNS {
        let reference = case.csv.column(name);
        let peak = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let (mut err, mut at) = (0.0f64, 0.0);
        for (k, o) in ours.iter().enumerate() {
            let e = (get(o) - reference[k]).abs();
            if e > err || e.is_nan() {
                err = e;
                at = time[k];
            }
        }
        let rel = if peak > 0.0 { err / peak } else { err };
        worst = worst.max(rel);
        println!(
            "  {name:<17} peak {peak:>12.5e}  max error {err:.2e} ({rel:.1e} of peak) at t = {at}"
        );
        assert!(
            rel <= bound,
            "{}: {name}: error {err:e} is {rel:e} of its peak {peak:e} at t = {at} (bound {bound:e})",
            case.name
        );
    }
    worst
}

fn case_names() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(data_dir())
        .expect("tests/reference/data")
        .filter_map(|e| {
            let p = e.expect("entry").path();
            (p.extension()? == "json").then(|| p.file_stem()?.to_str().map(String::from))?
        })
        .collect();
    names.sort();
    names
}

#[test]
fn every_reference_set_matches() {
    let names = case_names();
    assert!(names.len() >= 7, "reference sets missing: {names:?}");
    for name in &names {
        let case = Case::load(name);
        let (ours, seen) = case.simulate(1e-10);
        println!("{name}:");
        // Release, exit and fall-back in the same order at the same times.
        let expected: Vec<_> = case
            .events
            .iter()
            .filter(|(k, _)| k == "release" || k == "exit" || k == "fallback")
            .collect();
        assert_eq!(
            seen.iter().map(|e| &e.0).collect::<Vec<_>>(),
            expected.iter().map(|e| &e.0).collect::<Vec<_>>(),
            "{name}: events"
        );
        for ((kind, t), (_, t_ref)) in seen.iter().zip(&expected) {
            println!(
                "  {kind} at {t:.12} (reference {t_ref:.12}, diff {:.1e})",
                (t - t_ref).abs()
            );
            assert!(
                (t - t_ref).abs() < 1e-8,
                "{name}: {kind} at {t}, reference {t_ref}"
            );
        }
        let worst = compare(&case, &ours, 1e-6);
        println!("  worst error relative to peak: {worst:.2e}");
    }
}

#[test]
fn default_tolerance_is_close_too() {
    let case = Case::load("default");
    let (ours, _) = case.simulate(1e-6);
    let worst = compare(&case, &ours, 1e-4);
    println!("rtol 1e-6: worst error relative to peak {worst:.2e}");
}
