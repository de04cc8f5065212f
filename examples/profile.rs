//! A fixed workload for profiling (callgrind counts instructions repeatably):
//! the default launch 0-3 s at 1 ms communication steps, rtol 1e-6, outputs read each step.
//! Run: cargo build --profile profiling --example profile &&
//!      valgrind --tool=callgrind target/profiling/examples/profile

use shorad_launch::model::Params;
use shorad_launch::simulation::Simulator;

fn main() {
    let runs: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let mut sum = 0.0;
    for _ in 0..runs {
        let mut sim = Simulator::new(Params::default(), 1e-6, 0.0).expect("default parameters");
        for k in 1..=3000 {
            sim.advance_to(k as f64 * 1e-3).expect("step");
            sum += sim.outputs().stand_a;
        }
    }
    println!("{runs} runs, checksum {sum:.6e}");
}
