//! The CSV of a launch: time and every recorded output, every 1 ms (or every step if the
//! step is coarser).

use std::io::Write;
use std::path::Path;

use shorad_launch::simulation::summary::Trajectory;

/// The rows of a run at communication step `step` per output interval (1 ms, or the step if
/// coarser).
pub fn rows_per_interval(step: f64) -> usize {
    ((1e-3 / step).round() as usize).max(1)
}

pub fn write_csv(tr: &Trajectory, step: f64, path: &Path) -> Result<(), String> {
    let fail = |e: std::io::Error| format!("cannot write {}: {e}", path.display());
    let every = rows_per_interval(step);
    let mut csv = std::io::BufWriter::new(std::fs::File::create(path).map_err(fail)?);
    write!(csv, "\"time\"").map_err(fail)?;
    for n in &tr.names {
        write!(csv, ",\"{n}\"").map_err(fail)?;
    }
    writeln!(csv).map_err(fail)?;
    for (k, t) in tr.time.iter().enumerate().step_by(every) {
        write!(csv, "{t:.12e}").map_err(fail)?;
        for c in &tr.columns {
            write!(csv, ",{:.12e}", c[k]).map_err(fail)?;
        }
        writeln!(csv).map_err(fail)?;
    }
    csv.flush().map_err(fail)
}
