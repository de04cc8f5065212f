//! Benchmark of the physics core: the default launch 0-3 s through the Rust library.
//! Prints wall time, right-hand-side evaluations, accepted and rejected steps.
//! Run: cargo bench --bench launch

use std::time::Instant;

use shorad_launch::model::Params;
use shorad_launch::simulation::Simulator;

fn run(rtol: f64, dt: Option<f64>) -> (f64, shorad_launch::solver::Stats) {
    let mut sim = Simulator::new(Params::default(), rtol, 0.0).unwrap();
    let start = Instant::now();
    match dt {
        Some(dt) => {
            for k in 1..=(3.0 / dt).round() as usize {
                sim.advance_to(k as f64 * dt).unwrap();
                std::hint::black_box(sim.outputs());
            }
        }
        None => sim.advance_to(3.0).unwrap(),
    }
    (start.elapsed().as_secs_f64(), sim.stats())
}

fn main() {
    println!("default RBS-70 launch, 0-3 s, through the Rust library (best of 20 runs)");
    println!(
        "{:<8} {:<16} {:>12} {:>10} {:>10} {:>9} {:>9}",
        "rtol", "output", "wall [ms]", "x realtime", "rhs evals", "accepted", "rejected"
    );
    for rtol in [1e-6, 1e-10] {
        for dt in [None, Some(1e-3)] {
            let mut best = f64::INFINITY;
            let mut stats = Default::default();
            for _ in 0..20 {
                let (t, s) = run(rtol, dt);
                if t < best {
                    best = t;
                    stats = s;
                }
            }
            let s: shorad_launch::solver::Stats = stats;
            println!(
                "{:<8.0e} {:<16} {:>12.3} {:>10.0} {:>10} {:>9} {:>9}",
                rtol,
                dt.map_or("end only".to_string(), |d| format!("every {d} s")),
                best * 1e3,
                3.0 / best,
                s.rhs_evals,
                s.accepted,
                s.rejected
            );
        }
    }
}
