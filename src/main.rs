//! The main job: the default RBS-70 launch, 0-3 s, and its summary.

use shorad_launch::model::Params;
use shorad_launch::simulation::summary::{run, Summary};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let params = Params::default();
    let start = std::time::Instant::now();
    let tr = run(params, 1e-10, 1e-4, 3.0)?;
    let elapsed = start.elapsed();
    println!(
        "ShoradLaunch: default RBS-70 launch, 0-3 s, rtol 1e-10, sampled every 0.1 ms ({:.1} ms)\n",
        elapsed.as_secs_f64() * 1e3
    );
    print!("{}", Summary::of(&tr, &params));
    Ok(())
}
