//! The launches of a study, in parallel on all cores (rayon), each through the packaged FMU's
//! C API: one instance per chunk of samples, reset between samples; one sample is the values
//! set before initialization, one fmi2DoStep to the stop time, and the summary outputs read.

use std::path::Path;

use indicatif::ProgressBar;
use rayon::prelude::*;
use shorad_launch::fmu::variables::GUID;

/// Samples one instance runs before the next chunk (a chunk is the unit of parallel work).
const CHUNK: usize = 32;

/// What every launch of a study shares.
pub struct Launches<'a> {
    pub binary: &'a Path,
    pub tolerance: f64,
    pub stop: f64,
    /// The value references set for each sample, and those read after it.
    pub inputs: &'a [u32],
    pub outputs: &'a [u32],
}

impl Launches<'_> {
    /// The outputs of each sample (values in the order of `inputs`), or why it failed, in the
    /// order of `samples` whatever the threads.
    pub fn run(
        &self,
        samples: &[Vec<f64>],
        progress: &ProgressBar,
    ) -> Vec<Result<Vec<f64>, String>> {
        samples
            .par_chunks(CHUNK)
            .map(|chunk| {
                let out = self.chunk(chunk);
                progress.inc(chunk.len() as u64);
                out
            })
            .collect::<Vec<_>>()
            .into_iter()
            .flatten()
            .collect()
    }

    fn chunk(&self, chunk: &[Vec<f64>]) -> Vec<Result<Vec<f64>, String>> {
        let lib = match fmi::fmi2::import::Library::load(self.binary) {
            Ok(lib) => lib,
            Err(e) => return vec![Err(e); chunk.len()],
        };
        // A sample that fails leaves the instance as the FMU's error handling does: the next
        // sample gets a new one.
        let mut fmu = None;
        let mut out = Vec::with_capacity(chunk.len());
        for values in chunk {
            let r = match &mut fmu {
                Some(f) => self.one(f, values),
                None => fmi::fmi2::import::Instance::new(&lib, "dispersion", GUID)
                    .and_then(|f| self.one(fmu.insert(f), values)),
            };
            if r.is_err() {
                fmu = None;
            }
            out.push(r);
        }
        out
    }

    fn one(
        &self,
        fmu: &mut fmi::fmi2::import::Instance<'_>,
        values: &[f64],
    ) -> Result<Vec<f64>, String> {
        fmu.reset()?;
        fmu.set_real(self.inputs, values)?;
        fmu.initialize(self.tolerance, self.stop)?;
        fmu.step_to(self.stop)?;
        let mut out = vec![0.0; self.outputs.len()];
        fmu.get_real(self.outputs, &mut out)?;
        Ok(out)
    }
}
