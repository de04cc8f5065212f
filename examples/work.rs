//! Fixed workloads of the packaged FMU's C API, for counting the instructions the FMU's binary
//! executes (callgrind counts them exactly and repeatably, where wall times drift):
//! - `launch`: instantiate, initialize at rtol 1e-6, 3000 × fmi2DoStep of 1 ms, free;
//! - `outputs`: the same, with fmi2GetReal of every Real output after each step;
//! - `signals`: the same, with fmi2GetReal of every Real output but the summary outputs (the
//!   running peaks, their times and the settling times) after each step;
//! - `summary`: the same as `launch`, with fmi2GetReal of the summary outputs once, after
//!   the last step (the summary outputs are made only when one is read: this is what making
//!   them costs a launch);
//! - `sample`: one dispersion sample: instantiate, set the parameters, initialize, one
//!   fmi2DoStep 0-3 s, read the summary outputs, free;
//! - `window:FROM:TO`: as `outputs` at the points FROM to TO (step numbers, 1 to 3000, TO
//!   excluded) and as `signals` at the others: less the `signals` count, what reading the
//!   summary outputs costs in that stretch of the launch (the summary before the window is
//!   taken in at its first read).
//!
//! Run (benches/run.sh does): valgrind --tool=callgrind --collect-atstart=no
//! --toggle-collect='fmi2*' target/release/examples/work LIBRARY MODE [RUNS]
//! counts only what runs inside the FMU's functions.

use fmi::fmi2::import::{Instance, Library};
use shorad_launch::fmu::variables::{real_outputs, signal_outputs, summary_outputs, GUID};
use shorad_launch::model::{Params, PARAMS};

fn main() -> Result<(), String> {
    let mut args = std::env::args().skip(1);
    let usage = "usage: work LIBRARY launch|outputs|signals|summary|sample|window:FROM:TO [RUNS]";
    let so = args.next().ok_or(usage)?;
    let mode = args.next().ok_or(usage)?;
    let runs: usize = args
        .next()
        .map_or(Ok(1), |s| s.parse())
        .map_err(|e| format!("{e}"))?;
    let lib = Library::load(std::path::Path::new(&so))?;
    let all: Vec<u32> = real_outputs().map(|(vr, _)| vr).collect();
    let summary: Vec<u32> = summary_outputs().map(|(vr, _)| vr).collect();
    let signals: Vec<u32> = signal_outputs().map(|(vr, _)| vr).collect();
    let params = Params::default();
    let values: Vec<f64> = PARAMS.iter().map(|p| (p.get)(&params)).collect();
    let param_vrs: Vec<u32> = (0..PARAMS.len() as u32).collect();
    let mut out = vec![0.0; all.len()];
    // The window of points at which `window:FROM:TO` reads every Real output.
    let window = match mode.strip_prefix("window:").map(|w| w.split_once(':')) {
        Some(Some((from, to))) => {
            let bound = |s: &str| s.parse::<usize>().map_err(|e| format!("{usage}: {e}"));
            Some(bound(from)?..bound(to)?)
        }
        Some(None) => return Err(usage.into()),
        None => None,
    };
    // The workloads of 3000 steps of 1 ms.
    let steps =
        window.is_some() || matches!(mode.as_str(), "launch" | "outputs" | "signals" | "summary");
    for _ in 0..runs {
        let mut fmu = Instance::new(&lib, "work", GUID)?;
        match mode.as_str() {
            _ if steps => {
                let fixed = match mode.as_str() {
                    "outputs" => &all[..],
                    "signals" => &signals[..],
                    _ => &[],
                };
                fmu.initialize(1e-6, 3.0)?;
                for k in 1..=3000 {
                    fmu.step_to(k as f64 * 1e-3)?;
                    let read = match &window {
                        Some(window) if window.contains(&k) => &all[..],
                        Some(_) => &signals[..],
                        None => fixed,
                    };
                    if !read.is_empty() {
                        fmu.get_real(read, &mut out[..read.len()])?;
                    }
                }
                if mode == "summary" {
                    fmu.get_real(&summary, &mut out[..summary.len()])?;
                }
            }
            "sample" => {
                fmu.set_real(&param_vrs, &values)?;
                fmu.initialize(1e-6, 3.0)?;
                fmu.step_to(3.0)?;
                fmu.get_real(&summary, &mut out[..summary.len()])?;
            }
            _ => return Err(usage.into()),
        }
    }
    println!(
        "{runs} × {mode}: {} Real outputs, first {:.6e}",
        all.len(),
        out[0]
    );
    Ok(())
}
