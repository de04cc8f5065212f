//! Benchmark (not a test): the default launch 0-3 s.
//! 1. Through the Rust library: wall time, right-hand-side evaluations, steps.
//! 2. Through the packaged FMU's exported C API (dlopen, as an importer): total wall time,
//!    real-time factor, fmi2DoStep and fmi2GetReal latency distributions over 100 runs, at
//!    rtol 1e-6 and 1e-9; written to target/bench/capi.json for benches/baseline.py.
//!
//! Run: bash benches/run.sh (or cargo bench --bench launch after cargo run --release).

use std::path::Path;
use std::time::Instant;

use fmi::fmi2::import::{Instance, Library};
use shorad_launch::fmu::variables::GUID;
use shorad_launch::model::Params;
use shorad_launch::simulation::Simulator;
use shorad_launch::solver::Stats;

const STOP: f64 = 3.0;
const H: f64 = 1e-3;
const RUNS: usize = 100;

/// How the library is driven: to the end at once, or in 1 ms steps reading the outputs,
/// optionally with a ground heave input changed at every step.
#[derive(Clone, Copy)]
enum Drive {
    AtEnd,
    Steps,
    StepsWithInput,
}

fn library_run(rtol: f64, drive: Drive) -> (f64, Stats) {
    use shorad_launch::model::Inputs;
    let mut sim = Simulator::new(Params::default(), rtol, 0.0).expect("default parameters");
    let start = Instant::now();
    match drive {
        Drive::AtEnd => sim.advance_to(STOP).expect("run"),
        Drive::Steps | Drive::StepsWithInput => {
            for k in 1..=(STOP / H).round() as usize {
                let t = k as f64 * H;
                if let Drive::StepsWithInput = drive {
                    let w = 4.0 * std::f64::consts::PI;
                    let (s, c) = (w * t).sin_cos();
                    sim.set_inputs(Inputs {
                        y1: 0.005 * (1.0 - c),
                        v1: 0.005 * w * s,
                        ..Inputs::default()
                    });
                }
                sim.advance_to(t).expect("step");
                std::hint::black_box(sim.outputs());
            }
        }
    }
    (start.elapsed().as_secs_f64(), sim.stats())
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

struct CapiFigures {
    wall_ms: f64,
    wall_ms_with_states: f64,
    wall_ms_with_outputs: f64,
    step_us: [f64; 3],
    get_us: [f64; 3],
}

/// Runs through the C API; per run 3000 fmi2DoStep, each followed (`with_outputs`) by one
/// fmi2GetReal of every Real output. `latencies` times every call (the wall time then
/// includes the clock reads, so the wall times come from untimed runs).
fn capi_run(
    lib: &Library,
    rtol: f64,
    outs: &[u32],
    with_outputs: bool,
    latencies: Option<(&mut Vec<f64>, &mut Vec<f64>)>,
) -> Result<f64, String> {
    let mut values = vec![0.0; outs.len()];
    let n = (STOP / H).round() as usize;
    let mut fmu = Instance::new(lib, "bench", GUID)?;
    fmu.initialize(rtol, STOP)?;
    let start = Instant::now();
    match latencies {
        None => {
            for k in 1..=n {
                fmu.step_to(k as f64 * H)?;
                if with_outputs {
                    fmu.get_real(outs, &mut values)?;
                }
            }
        }
        Some((steps, gets)) => {
            for k in 1..=n {
                let t0 = Instant::now();
                fmu.step_to(k as f64 * H)?;
                let t1 = Instant::now();
                fmu.get_real(outs, &mut values)?;
                let t2 = Instant::now();
                steps.push((t1 - t0).as_secs_f64() * 1e6);
                gets.push((t2 - t1).as_secs_f64() * 1e6);
            }
        }
    }
    std::hint::black_box(&values);
    Ok(start.elapsed().as_secs_f64() * 1e3)
}

fn capi_runs(lib: &Library, rtol: f64) -> Result<CapiFigures, String> {
    let outs: Vec<u32> = shorad_launch::fmu::variables::real_outputs()
        .map(|(vr, _)| vr)
        .collect();
    let states: Vec<u32> = shorad_launch::fmu::variables::STATES
        .iter()
        .map(|n| shorad_launch::fmu::variables::value_reference(n.0).expect("state"))
        .collect();
    let (mut steps, mut gets) = (Vec::new(), Vec::new());
    let (mut walls, mut walls_states, mut walls_out) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..RUNS {
        walls.push(capi_run(lib, rtol, &outs, false, None)?);
        walls_states.push(capi_run(lib, rtol, &states, true, None)?);
        walls_out.push(capi_run(lib, rtol, &outs, true, None)?);
        capi_run(lib, rtol, &outs, true, Some((&mut steps, &mut gets)))?;
    }
    for v in [
        &mut steps,
        &mut gets,
        &mut walls,
        &mut walls_states,
        &mut walls_out,
    ] {
        v.sort_by(f64::total_cmp);
    }
    let dist = |v: &[f64]| [percentile(v, 0.5), percentile(v, 0.99), v[v.len() - 1]];
    Ok(CapiFigures {
        wall_ms: percentile(&walls, 0.5),
        wall_ms_with_states: percentile(&walls_states, 0.5),
        wall_ms_with_outputs: percentile(&walls_out, 0.5),
        step_us: dist(&steps),
        get_us: dist(&gets),
    })
}

fn main() {
    println!("default RBS-70 launch, 0-{STOP} s");
    println!("\n1. Rust library (best of 20 runs):");
    println!(
        "{:<7} {:<17} {:>10} {:>11} {:>10} {:>9} {:>9}",
        "rtol", "outputs", "wall [ms]", "x realtime", "rhs evals", "accepted", "rejected"
    );
    for rtol in [1e-6, 1e-9, 1e-10] {
        for drive in [Drive::AtEnd, Drive::Steps, Drive::StepsWithInput] {
            let (mut best, mut stats) = (f64::INFINITY, Stats::default());
            for _ in 0..20 {
                let (t, s) = library_run(rtol, drive);
                if t < best {
                    (best, stats) = (t, s);
                }
            }
            println!(
                "{:<7.0e} {:<17} {:>10.3} {:>11.0} {:>10} {:>9} {:>9}",
                rtol,
                match drive {
                    Drive::AtEnd => "at 3 s only",
                    Drive::Steps => "every 1 ms",
                    Drive::StepsWithInput => "1 ms, input/step",
                },
                best * 1e3,
                STOP / best,
                stats.rhs_evals,
                stats.accepted,
                stats.rejected
            );
        }
    }

    let so = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu/unpacked/binaries/linux64/ShoradLaunch.so");
    let lib = match Library::load(&so) {
        Ok(l) => l,
        Err(e) => {
            println!("\n2. C API: skipped ({e}); run `cargo run --release` first");
            return;
        }
    };
    let n = shorad_launch::fmu::variables::real_outputs().count();
    println!("\n2. The packaged FMU through its C API (dlopen), {RUNS} runs of 3000 steps of {H} s each; wall [ms]: medians of untimed runs of fmi2DoStep alone, then each followed by fmi2GetReal of the 8 states or of all {n} Real outputs; latencies [us]: every call of further runs:");
    println!(
        "{:<7} {:>10} {:>11} {:>14} {:>15} {:>11} {:>26} {:>24}",
        "rtol",
        "wall [ms]",
        "x realtime",
        "+ 8 states",
        format!("+ {n} outputs"),
        "x realtime",
        "fmi2DoStep p50/p99/max us",
        format!("GetReal({n}) p50/p99/max")
    );
    let mut json = String::from("{");
    for rtol in [1e-6, 1e-9] {
        let f = capi_runs(&lib, rtol).expect("C API run");
        println!(
            "{:<7.0e} {:>10.3} {:>11.0} {:>14.3} {:>15.3} {:>11.0} {:>8.2} {:>7.2} {:>8.1} {:>8.2} {:>7.2} {:>7.1}",
            rtol,
            f.wall_ms,
            STOP * 1e3 / f.wall_ms,
            f.wall_ms_with_states,
            f.wall_ms_with_outputs,
            STOP * 1e3 / f.wall_ms_with_outputs,
            f.step_us[0],
            f.step_us[1],
            f.step_us[2],
            f.get_us[0],
            f.get_us[1],
            f.get_us[2]
        );
        if json.len() > 1 {
            json.push(',');
        }
        json += &format!(
            "\"{rtol:e}\": {{\"wall_ms\": {}, \"wall_ms_with_states\": {}, \"wall_ms_with_outputs\": {}, \"step_p50_us\": {}, \"step_p99_us\": {}, \"step_max_us\": {}}}",
            f.wall_ms, f.wall_ms_with_states, f.wall_ms_with_outputs, f.step_us[0], f.step_us[1], f.step_us[2]
        );
    }
    json.push('}');
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/bench");
    std::fs::create_dir_all(&dir).expect("target/bench");
    std::fs::write(dir.join("capi.json"), json).expect("capi.json");
}
