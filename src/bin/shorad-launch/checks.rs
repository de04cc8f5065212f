//! Option checks every command shares, each with the message that says what is wrong.

use std::path::Path;

/// The end of a run [s]: in (0, 10000].
pub fn stop(t: f64) -> Result<(), String> {
    if t.is_finite() && t > 0.0 && t <= 1e4 {
        Ok(())
    } else {
        Err(format!("--stop {t}: the run's end must be in (0, 10000] s"))
    }
}

/// The FMU solver's relative tolerance: in (0, 1).
pub fn tolerance(rtol: f64) -> Result<(), String> {
    if rtol > 0.0 && rtol < 1.0 {
        Ok(())
    } else {
        Err(format!("--tolerance {rtol}: must be in (0, 1)"))
    }
}

/// A file to be written: its folder must exist.
pub fn folder_of(file: &Path) -> Result<(), String> {
    let dir = file
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if dir.is_dir() {
        Ok(())
    } else {
        Err(format!(
            "{}: the folder {} does not exist",
            file.display(),
            dir.display()
        ))
    }
}
