//! `shorad-launch calibrate`: fits chosen parameters so that the model's signal matches a
//! measured trace (trace.rs), by bounded Levenberg-Marquardt least squares through the
//! packaged FMU (fit.rs), and reports the parameters with standard errors, 95 % intervals and
//! correlations, the residual and the spectral peaks of trace, model and residual; writes the
//! fitted set as an .ssv preset and a figure (figure.rs).

mod figure;
mod fit;
mod trace;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use shorad_launch::fmu::variables::{real_outputs, value_reference, Access, VARIABLES};
use shorad_launch::model::{Model, PARAMS};
use shorad_launch::simulation::summary::dominant_frequency;

use crate::ssv::Value;
use crate::staging::Staging;
use crate::{input, Failure};

/// What a calibration is asked to do.
pub struct Calibration<'a> {
    pub measured: &'a Path,
    pub signal: &'a str,
    pub fit: &'a [String],
    pub preset: Option<&'a str>,
    pub set: &'a [String],
    pub window: Option<&'a str>,
    pub out: &'a Path,
    pub plot: Option<&'a Path>,
    pub tolerance: f64,
    pub json: bool,
    pub quiet: bool,
}

/// What the options resolve to: the fitted parameters' and the signal's value references, and
/// the window [s].
pub struct Checked {
    fitted: Vec<u32>,
    signal: u32,
    window: (f64, f64),
}

impl Calibration<'_> {
    /// The figure's path: --plot, or the .ssv's with .png.
    fn figure(&self) -> PathBuf {
        self.plot
            .map_or_else(|| self.out.with_extension("png"), Path::to_path_buf)
    }

    /// The checks that need no file and no FMU.
    pub fn check(&self) -> Result<Checked, String> {
        if self.out.extension().and_then(|e| e.to_str()) != Some("ssv") {
            return Err(format!(
                "--out {}: the fitted set is written as an .ssv file",
                self.out.display()
            ));
        }
        let figure = self.figure();
        if figure.extension().and_then(|e| e.to_str()) != Some("png") {
            return Err(format!(
                "--plot {}: the figure is written as .png",
                figure.display()
            ));
        }
        for f in [self.out, figure.as_path()] {
            crate::checks::folder_of(f)?;
        }
        crate::checks::tolerance(self.tolerance)?;
        let mut fitted = Vec::new();
        for name in self.fit {
            let vr = value_reference(name)
                .ok_or_else(|| format!("--fit {name}: not a variable of ShoradLaunch"))?;
            if !matches!(VARIABLES[vr as usize].access, Access::Param(..)) {
                return Err(format!("--fit {name}: not a parameter"));
            }
            if fitted.contains(&vr) {
                return Err(format!("--fit {name}: given twice"));
            }
            fitted.push(vr);
        }
        if fitted.is_empty() {
            return Err("--fit: name at least one parameter".into());
        }
        let signal = real_outputs()
            .find(|(_, v)| v.name == self.signal)
            .map(|(vr, _)| vr)
            .ok_or_else(|| {
                format!(
                    "--signal {}: not a Real output of ShoradLaunch",
                    self.signal
                )
            })?;
        let window = match self.window {
            None => (0.0, f64::INFINITY),
            Some(w) => {
                let bad = || format!("--window {w}: expected T0:T1 in seconds with T0 < T1");
                let (a, b) = w.split_once(':').ok_or_else(bad)?;
                let (a, b): (f64, f64) = (
                    a.trim().parse().map_err(|_| bad())?,
                    b.trim().parse().map_err(|_| bad())?,
                );
                if !(a.is_finite() && b.is_finite() && a >= 0.0 && a < b) {
                    return Err(bad());
                }
                (a, b)
            }
        };
        Ok(Checked {
            fitted,
            signal,
            window,
        })
    }

    pub fn run(&self, binary: &Path) -> Result<(), Failure> {
        let Checked {
            fitted,
            signal,
            window,
        } = input(self.check())?;
        let (_, params) = input(crate::presets::resolve(self.preset, self.set))?;
        let full = input(trace::read(self.measured, self.signal))?;
        let tr = full.window(window);
        let modes = Model::new(params)
            .map_err(|e| Failure::Input(e.to_string()))?
            .natural_frequencies();
        let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
        input(
            tr.check_length(fitted.len(), hz(modes[1]), hz(modes[3]))
                .map_err(|e| format!("{}: {e}", self.measured.display())),
        )?;

        let value_of = |vr: u32| match VARIABLES[vr as usize].access {
            Access::Param(get, _) => get(&params),
            _ => unreachable!("the fitted are parameters"),
        };
        let base: Vec<(u32, f64)> = PARAMS
            .iter()
            .map(|p| {
                let vr = value_reference(p.name).expect("a parameter");
                (vr, (p.get)(&params))
            })
            .collect();
        let start: Vec<f64> = fitted.iter().map(|&vr| value_of(vr)).collect();
        let bounds: Vec<fit::Bound> = fitted
            .iter()
            .map(|&vr| {
                let v = &VARIABLES[vr as usize];
                fit::Bound {
                    lo: v.min.unwrap_or(f64::MIN),
                    hi: v.max.unwrap_or(f64::MAX),
                }
            })
            .collect();
        let runner = fit::Runner {
            binary,
            base: &base,
            fitted: &fitted,
            signal,
            times: &tr.time,
            tolerance: self.tolerance,
        };
        let clock = std::time::Instant::now();
        let f = fit::fit(&runner, &tr.value, &bounds, &start).map_err(Failure::Run)?;
        let wall = clock.elapsed().as_secs_f64();

        // The fitted set: the preset's values with the fitted ones, checked as the FMU would.
        let mut fitted_params = params;
        for (&vr, &v) in fitted.iter().zip(&f.value) {
            if let Access::Param(_, set) = VARIABLES[vr as usize].access {
                set(&mut fitted_params, v);
            }
        }
        fitted_params
            .validate()
            .map_err(|e| Failure::Run(format!("the fitted parameters break a relation: {e}")))?;
        let values: Vec<Value> = PARAMS
            .iter()
            .map(|p| Value {
                name: p.name.to_string(),
                value: (p.get)(&fitted_params),
                unit: None,
            })
            .collect();
        let names: Vec<&str> = fitted
            .iter()
            .map(|&vr| VARIABLES[vr as usize].name)
            .collect();
        let rms = |m: &[f64]| {
            (m.iter()
                .zip(&tr.value)
                .map(|(a, b)| (a - b).powi(2))
                .sum::<f64>()
                / m.len() as f64)
                .sqrt()
        };
        let peak = tr.value.iter().fold(0.0, |a: f64, v| a.max(v.abs()));
        let residual: Vec<f64> = f.model.iter().zip(&tr.value).map(|(m, y)| m - y).collect();
        let (f_meas, a_meas) = dominant_frequency(&tr.time, &tr.value, 50.0);
        let (f_model, a_model) = dominant_frequency(&tr.time, &f.model, 50.0);
        let (f_res, a_res) = dominant_frequency(&tr.time, &residual, 50.0);
        let (t0, t1) = (tr.time[0], tr.time[tr.time.len() - 1]);

        let mut comment = vec![
            format!(
                "{}: calibrated by shorad-launch calibrate to {} of {} ({} samples, {t0}-{t1} s), from preset {}.",
                self.out.file_stem().unwrap_or_default().to_string_lossy(),
                self.signal,
                self.measured.display(),
                tr.time.len(),
                self.preset.unwrap_or("rbs70")
            ),
            "Fitted (value, standard error, 95 % interval of each, 95 % interval of all at once):"
                .to_string(),
        ];
        for (i, n) in names.iter().enumerate() {
            let (v, h, hj) = (f.value[i], f.ci95[i], f.ci95_joint[i]);
            comment.push(format!(
                "  {n} = {v:.6e} +- {:.2e} [{:.6e}, {:.6e}] jointly [{:.6e}, {:.6e}]",
                f.se[i],
                v - h,
                v + h,
                v - hj,
                v + hj
            ));
        }
        comment.push(format!(
            "Residual rms {:.4e} ({:.2} % of the trace's peak); every other value from the preset.",
            rms(&f.model),
            100.0 * rms(&f.model) / peak
        ));
        let name = self
            .out
            .file_stem()
            .unwrap_or_default()
            .to_string_lossy()
            .into_owned();
        let mut files = Staging::default();
        let text = crate::ssv::write(&name, &comment, &values);
        std::fs::write(files.path(self.out), text)
            .map_err(|e| Failure::Run(format!("cannot write {}: {e}", self.out.display())))?;
        let figure = self.figure();
        figure::write(
            &files.path(&figure),
            &format!(
                "ShoradLaunch calibration: {} of {}",
                self.signal,
                self.measured.display()
            ),
            &figure::Curves {
                signal: self.signal,
                time: &tr.time,
                measured: &tr.value,
                start: &f.model_start,
                fitted: &f.model,
            },
        )
        .map_err(Failure::Run)?;
        let written = files.commit().map_err(Failure::Run)?;

        if self.json {
            let parameters: Vec<_> = names
                .iter()
                .enumerate()
                .map(|(i, n)| {
                    serde_json::json!({
                        "name": n, "start": f.start[i], "value": f.value[i], "se": f.se[i],
                        "ci95": [f.value[i] - f.ci95[i], f.value[i] + f.ci95[i]],
                        "ci95_joint": [f.value[i] - f.ci95_joint[i], f.value[i] + f.ci95_joint[i]],
                    })
                })
                .collect();
            let corr: Vec<Vec<f64>> = (0..names.len())
                .map(|i| (0..names.len()).map(|j| f.correlation[(i, j)]).collect())
                .collect();
            let json = serde_json::json!({
                "signal": self.signal, "samples": tr.time.len(), "window": [t0, t1],
                "parameters": parameters, "correlation": corr,
                "rms_start": rms(&f.model_start), "rms": rms(&f.model), "peak": peak,
                "spectrum_peak": {"measured": [f_meas, a_meas], "model": [f_model, a_model], "residual": [f_res, a_res]},
                "evaluations": f.evaluations, "termination": f.termination, "dof": f.dof, "wall_s": wall,
                "files": written,
            });
            crate::emit(&serde_json::to_string_pretty(&json)?);
        } else if !self.quiet {
            let mut s = format!(
                "calibration of {} to {} ({} samples, {t0}-{t1} s): {} launches, {:.2} s ({})\n\n",
                names.join(", "),
                self.measured.display(),
                tr.time.len(),
                f.evaluations,
                wall,
                f.termination
            );
            let _ = writeln!(
                s,
                "{:<18} {:>13} {:>13} {:>10}  {:>27}  {:>27}",
                "parameter",
                "start",
                "fitted",
                "std error",
                "95 % interval",
                "95 % jointly (all at once)"
            );
            for (i, n) in names.iter().enumerate() {
                let (v, h, hj) = (f.value[i], f.ci95[i], f.ci95_joint[i]);
                let _ = writeln!(
                    s,
                    "{n:<18} {:>13.6e} {v:>13.6e} {:>10.3e}  [{:.6e}, {:.6e}]  [{:.6e}, {:.6e}]",
                    f.start[i],
                    f.se[i],
                    v - h,
                    v + h,
                    v - hj,
                    v + hj
                );
            }
            let _ = writeln!(s, "\ncorrelations:");
            for (i, n) in names.iter().enumerate() {
                let row: Vec<String> = (0..names.len())
                    .map(|j| format!("{:>7.3}", f.correlation[(i, j)]))
                    .collect();
                let _ = writeln!(s, "{n:<18} {}", row.join(" "));
            }
            let _ = writeln!(
                s,
                "\nresidual rms {:.4e} (start {:.4e}; {:.2} % of the trace's peak {peak:.4e})",
                rms(&f.model),
                rms(&f.model_start),
                100.0 * rms(&f.model) / peak
            );
            let _ = writeln!(
                s,
                "spectral peaks: measured {f_meas:.3} Hz (amplitude {a_meas:.3e}), fitted model {f_model:.3} Hz ({a_model:.3e}), residual {f_res:.3} Hz ({a_res:.3e})"
            );
            for w in written {
                let _ = writeln!(s, "wrote {}", w.display());
            }
            crate::emit(s.trim_end());
        }
        Ok(())
    }
}
