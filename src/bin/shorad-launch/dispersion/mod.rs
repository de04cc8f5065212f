//! `shorad-launch dispersion`: a Monte-Carlo study of launches. Parameters and ground inputs
//! are drawn from the study spec (spec.rs), the launches run in parallel through the packaged
//! FMU (run.rs), and out come the samples, the skipped samples, the statistics (stats.rs), the
//! figure (figure.rs), the resolved spec and a description for other runners of the same
//! samples (study.json, read by examples/dispersion_dask.py).

mod figure;
mod run;
pub mod spec;
mod stats;

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use shorad_launch::fmu::variables::{summary_outputs, Access, VARIABLES};
use shorad_launch::model::Params;

use crate::staging::Staging;
use crate::{input, Failure};
use stats::Stats;

/// What a study is asked to do.
pub struct Study<'a> {
    pub preset: Option<&'a str>,
    pub set: &'a [String],
    pub spec: Option<&'a Path>,
    pub samples: usize,
    pub seed: u64,
    pub out: &'a Path,
    pub tolerance: f64,
    pub stop: f64,
    pub threads: Option<usize>,
    pub quiet: bool,
}

/// The most samples of one study.
const MAX_SAMPLES: usize = 10_000_000;

impl Study<'_> {
    /// The checks that need neither the FMU nor the spec.
    pub fn check(&self) -> Result<(), String> {
        if !(1..=MAX_SAMPLES).contains(&self.samples) {
            return Err(format!(
                "--samples {}: must be in [1, {MAX_SAMPLES}]",
                self.samples
            ));
        }
        crate::checks::stop(self.stop)?;
        crate::checks::tolerance(self.tolerance)?;
        if self.threads == Some(0) {
            return Err("--threads 0: at least one".into());
        }
        if self.out.exists() && !self.out.is_dir() {
            return Err(format!("--out {}: not a folder", self.out.display()));
        }
        Ok(())
    }

    /// Runs the study through the FMI 2.0 binary `binary` (unpacked from `fmu`).
    pub fn run(&self, fmu: &Path, binary: &Path) -> Result<(), Failure> {
        let (_, params) = input(crate::presets::resolve(self.preset, self.set))?;
        let spec = match self.spec {
            Some(path) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    Failure::Input(format!(
                        "cannot read the study spec {}: {e}",
                        path.display()
                    ))
                })?;
                input(toml::from_str(&text).map_err(|e: toml::de::Error| {
                    // One line: where, and what (toml's own text quotes the source).
                    let line = e
                        .span()
                        .map_or(1, |r| text[..r.start].lines().count().max(1));
                    let what = e.message().trim().replace('\n', " ");
                    format!("study spec {}, line {line}: {what}", path.display())
                }))?
            }
            None => spec::default_spec(),
        };
        // Every parameter and ground input is set for each sample: the preset's value unless
        // the spec draws it.
        let columns: Vec<u32> = (0..VARIABLES.len() as u32)
            .filter(|&vr| {
                matches!(
                    VARIABLES[vr as usize].access,
                    Access::Param(..) | Access::Input(..)
                )
            })
            .collect();
        let base: Vec<f64> = columns.iter().map(|&vr| value_of(&params, vr)).collect();
        let (resolved, draws) = input(spec::resolve(&spec, |vr| value_of(&params, vr)))?;
        let position = |vr: u32| columns.iter().position(|&c| c == vr).expect("a column");

        // Draw every sample (cheap, in order); those that break a range or relation are skipped.
        let (mut indices, mut values) = (Vec::new(), Vec::new());
        let mut skipped: Vec<(usize, String)> = Vec::new();
        for i in 0..self.samples {
            let drawn = input(spec::draw(&draws, self.seed, i as u64))?;
            let mut row = base.clone();
            for (d, v) in draws.iter().zip(drawn) {
                row[position(d.vr)] = v;
            }
            match admissible(&columns, &row) {
                Ok(()) => {
                    indices.push(i);
                    values.push(row);
                }
                Err(why) => skipped.push((i, why)),
            }
        }

        let outputs: Vec<(u32, &str)> = summary_outputs().map(|(vr, v)| (vr, v.name)).collect();
        let output_vrs: Vec<u32> = outputs.iter().map(|o| o.0).collect();
        let launches = run::Launches {
            binary,
            tolerance: self.tolerance,
            stop: self.stop,
            inputs: &columns,
            outputs: &output_vrs,
        };
        let progress = if self.quiet {
            indicatif::ProgressBar::hidden()
        } else {
            indicatif::ProgressBar::new(values.len() as u64).with_style(
                indicatif::ProgressStyle::with_template(
                    "{bar:40} {pos}/{len} launches, {per_sec}, {eta} left",
                )
                .expect("a valid template"),
            )
        };
        let start = std::time::Instant::now();
        let results = match self.threads {
            Some(n) => rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()?
                .install(|| launches.run(&values, &progress)),
            None => launches.run(&values, &progress),
        };
        let wall = start.elapsed().as_secs_f64();
        progress.finish_and_clear();
        let threads = self.threads.unwrap_or_else(rayon::current_num_threads);

        let mut rows: Vec<(usize, &[f64], Vec<f64>)> = Vec::new();
        for ((i, v), r) in indices.iter().zip(&values).zip(results) {
            match r {
                Ok(out) => rows.push((*i, v, out)),
                Err(e) => skipped.push((*i, format!("the launch failed: {e}"))),
            }
        }
        skipped.sort_by_key(|s| s.0);
        if rows.is_empty() {
            return Err(Failure::Run(format!(
                "none of the {} samples ran (the first skipped: {})",
                self.samples,
                skipped.first().map_or("", |s| s.1.as_str())
            )));
        }

        // The statistics of what varies and of every output.
        let names = |vrs: &[u32]| -> Vec<&'static str> {
            vrs.iter().map(|&vr| VARIABLES[vr as usize].name).collect()
        };
        let varied: Vec<usize> = draws.iter().map(|d| position(d.vr)).collect();
        let mut table: Vec<(&str, Stats)> = Vec::new();
        for &k in &varied {
            let v: Vec<f64> = rows.iter().map(|r| r.1[k]).collect();
            table.push((
                VARIABLES[columns[k] as usize].name,
                Stats::of(&v).expect("rows"),
            ));
        }
        let output_columns: Vec<Vec<f64>> = (0..outputs.len())
            .map(|k| rows.iter().map(|r| r.2[k]).collect())
            .collect();
        for ((_, name), v) in outputs.iter().zip(&output_columns) {
            table.push((name, Stats::of(v).expect("rows")));
        }

        // The files, all or none.
        std::fs::create_dir_all(self.out)?;
        let mut files = Staging::default();
        let mut csv = String::new();
        let header: Vec<&str> = names(&columns)
            .into_iter()
            .chain(outputs.iter().map(|o| o.1))
            .collect();
        let _ = writeln!(csv, "sample,{}", header.join(","));
        for (i, v, out) in &rows {
            let _ = write!(csv, "{i}");
            for x in v.iter().chain(out) {
                let _ = write!(csv, ",{x}");
            }
            csv.push('\n');
        }
        write(&files.path(&self.out.join("samples.csv")), &csv)?;
        let mut skip = String::from("sample,reason\n");
        for (i, why) in &skipped {
            let _ = writeln!(skip, "{i},\"{}\"", why.replace('"', "\"\""));
        }
        write(&files.path(&self.out.join("skipped.csv")), &skip)?;
        let mut st = format!("quantity,n,{}\n", stats::HEADER.join(","));
        for (name, s) in &table {
            let v: Vec<String> = s.values().iter().map(|x| x.to_string()).collect();
            let _ = writeln!(st, "{name},{},{}", s.n, v.join(","));
        }
        write(&files.path(&self.out.join("statistics.csv")), &st)?;
        let preset = self.preset.unwrap_or("rbs70");
        let toml = format!(
            "# The study as run: preset {preset}{}, seed {}, {} samples, rtol {:e}, 0-{} s.\n# Every mean is explicit; give this file to --spec to run it again.\n\n{}",
            if self.set.is_empty() { String::new() } else { format!(" with --set {}", self.set.join(" --set ")) },
            self.seed,
            self.samples,
            self.tolerance,
            self.stop,
            toml::to_string(&resolved)?
        );
        write(&files.path(&self.out.join("study.toml")), &toml)?;
        let json = serde_json::json!({
            "fmu": std::path::absolute(fmu)?,
            "preset": preset,
            "set": self.set,
            "seed": self.seed,
            "samples": self.samples,
            "ran": rows.len(),
            "skipped": skipped.len(),
            "tolerance": self.tolerance,
            "stop": self.stop,
            "inputs": names(&columns),
            "varied": varied.iter().map(|&k| VARIABLES[columns[k] as usize].name).collect::<Vec<_>>(),
            "outputs": outputs.iter().map(|o| o.1).collect::<Vec<_>>(),
        });
        write(
            &files.path(&self.out.join("study.json")),
            &serde_json::to_string_pretty(&json)?,
        )?;
        let column = |name: &str| -> &[f64] {
            let k = outputs
                .iter()
                .position(|o| o.1 == name)
                .expect("a summary output");
            &output_columns[k]
        };
        let title = format!(
            "ShoradLaunch dispersion: {preset}, {} launches, seed {}",
            rows.len(),
            self.seed
        );
        figure::write(
            &files.path(&self.out.join("dispersion.png")),
            &title,
            column,
        )?;
        let written = files.commit()?;

        if !self.quiet {
            let mut text = format!(
                "dispersion of {preset}: {} samples (seed {}), {} run, {} skipped; launches 0-{} s at rtol {:e} on {threads} threads: {:.2} s, {:.0} launches/s\n\n",
                self.samples, self.seed, rows.len(), skipped.len(), self.stop, self.tolerance, wall,
                rows.len() as f64 / wall
            );
            for (i, why) in skipped.iter().take(5) {
                let _ = writeln!(text, "skipped sample {i}: {why}");
            }
            if skipped.len() > 5 {
                let _ = writeln!(text, "... and {} more (skipped.csv)", skipped.len() - 5);
            }
            let _ = writeln!(
                text,
                "{:<20} {}",
                "quantity",
                stats::HEADER.map(|h| format!("{h:>12}")).join(" ")
            );
            for (name, s) in &table {
                let v: Vec<String> = s
                    .values()
                    .iter()
                    .map(|x| format!("{:>12}", significant(*x)))
                    .collect();
                let _ = writeln!(text, "{name:<20} {}", v.join(" "));
            }
            for f in written {
                let _ = writeln!(text, "wrote {}", f.display());
            }
            crate::emit(text.trim_end());
        }
        Ok(())
    }
}

/// A parameter's value in `params`, or an input's start value (zero).
fn value_of(params: &Params, vr: u32) -> f64 {
    match VARIABLES[vr as usize].access {
        Access::Param(get, _) => get(params),
        _ => 0.0,
    }
}

/// Whether a sample's values are inside their declared ranges and the parameters' relations
/// hold (what the FMU would refuse), and if not, why.
fn admissible(columns: &[u32], values: &[f64]) -> Result<(), String> {
    let mut params = Params::default();
    for (&vr, &v) in columns.iter().zip(values) {
        let var = &VARIABLES[vr as usize];
        if !var.admits(v) {
            return Err(format!(
                "{} = {v} is outside its range [{}, {}]",
                var.name,
                var.min.unwrap_or(f64::NEG_INFINITY),
                var.max.unwrap_or(f64::INFINITY)
            ));
        }
        if let Access::Param(_, set) = var.access {
            set(&mut params, v);
        }
    }
    params.validate().map_err(|e| e.to_string())
}

fn write(path: &PathBuf, text: &str) -> Result<(), String> {
    std::fs::File::create(path)
        .and_then(|mut f| f.write_all(text.as_bytes()))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Six significant digits, in the shortest of fixed and exponent notation.
fn significant(x: f64) -> String {
    let fixed_ok = x == 0.0 || (1e-3..1e6).contains(&x.abs());
    if fixed_ok {
        let decimals = if x == 0.0 {
            0
        } else {
            (5 - x.abs().log10().floor() as i32).max(0) as usize
        };
        format!("{x:.decimals$}")
    } else {
        format!("{x:.5e}")
    }
}
