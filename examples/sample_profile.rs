//! Profiling workload of a dispersion sample through the C API of the profiling build's
//! library: reset, set, initialize, one step to 3 s, read the summary outputs.
use shorad_launch::fmu::variables::{summary_outputs, GUID};

fn main() {
    let runs: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10);
    let so = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/profiling/libshorad_launch.so");
    let lib = fmi::fmi2::import::Library::load(&so).unwrap();
    let mut fmu = fmi::fmi2::import::Instance::new(&lib, "p", GUID).unwrap();
    let vrs: Vec<u32> = summary_outputs().map(|(vr, _)| vr).collect();
    let mut out = vec![0.0; vrs.len()];
    let t = std::time::Instant::now();
    for _ in 0..runs {
        fmu.reset().unwrap();
        fmu.set_real(&[0], &[107.0]).unwrap();
        fmu.initialize(1e-6, 3.0).unwrap();
        fmu.step_to(3.0).unwrap();
        fmu.get_real(&vrs, &mut out).unwrap();
    }
    println!(
        "{:.3} ms each, {}",
        t.elapsed().as_secs_f64() / runs as f64 * 1e3,
        out[0]
    );
}
