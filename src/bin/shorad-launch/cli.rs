//! The main job's command line (clap): a launch with a preset, single values, the run's
//! time grid and tolerance, the FMI version to run it through, and what to write; and the
//! thrust-plateau solver.

use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// Builds the FMUs (target/fmu/ShoradLaunch.fmu, FMI 2.0, and ShoradLaunch-fmi3.fmu, FMI 3.0)
/// and runs a launch through the packaged FMU's own C API. Without options: the default
/// RBS-70 launch, its summary next to the paper's figures, every output at 1 ms in
/// target/fmu/ShoradLaunch_default.csv and the figure ShoradLaunch_default.svg/.png.
#[derive(Debug, Parser)]
#[command(name = "shorad-launch", version, about, long_about)]
pub struct Cli {
    /// A parameter set: a preset's name (rbs70, rbs70-closed-tube, stinger-class,
    /// piorun-class, mistral-class) or an SSP parameter values file (.ssv).
    #[arg(long, value_name = "NAME|FILE.ssv")]
    pub preset: Option<String>,
    /// Sets one parameter after the preset, e.g. --set launch.recoil=0.5 (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// End of the run [s].
    #[arg(long, default_value_t = 3.0, value_name = "SECONDS")]
    pub stop: f64,
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-4, value_name = "SECONDS")]
    pub step: f64,
    /// Relative tolerance of the FMU's solver.
    #[arg(long, default_value_t = 1e-10)]
    pub tolerance: f64,
    /// The FMI version of the FMU the launch runs through.
    #[arg(long, default_value_t = 2, value_parser = clap::value_parser!(u8).range(2..=3))]
    pub fmi: u8,
    /// Writes every output at 1 ms (or at each step if coarser) to this CSV file.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Writes the figure of the launch to this file (.svg or .png).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    /// Prints the summary as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
    /// Prints nothing but errors (and the JSON with --json).
    #[arg(long)]
    pub quiet: bool,
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Solves the thrust plateau motor.F for which the missile leaves the tube at a given
    /// speed, the other parameters from the preset and --set; prints it.
    SolveThrust {
        #[arg(long, value_name = "NAME|FILE.ssv")]
        preset: Option<String>,
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
        /// The exit speed to reach [m/s].
        #[arg(long, value_name = "M_PER_S")]
        exit_speed: f64,
    },
    /// A dispersion study: launches with parameters (and ground offsets) drawn from a study
    /// spec, in parallel on all cores; writes samples.csv, skipped.csv, statistics.csv,
    /// study.toml, study.json and dispersion.png to --out.
    Dispersion {
        #[arg(long, value_name = "NAME|FILE.ssv")]
        preset: Option<String>,
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
        /// The study spec (TOML; docs/dispersion.md). Without it, the default study: thrust,
        /// masses, stiffness, damping and elevation by typical tolerances.
        #[arg(long, value_name = "FILE.toml")]
        spec: Option<PathBuf>,
        /// How many launches to draw.
        #[arg(long, default_value_t = 1000)]
        samples: usize,
        /// The seed of the draws: the same seed gives the same samples and results.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// The folder to write to (created if missing).
        #[arg(long, value_name = "DIR", default_value = "target/dispersion")]
        out: PathBuf,
        /// Relative tolerance of the FMU's solver (the FMU's default).
        #[arg(long, default_value_t = shorad_launch::fmu::DEFAULT_TOLERANCE)]
        tolerance: f64,
        /// End of each launch [s].
        #[arg(long, default_value_t = 3.0, value_name = "SECONDS")]
        stop: f64,
        /// Threads to run on (default: all cores, or RAYON_NUM_THREADS).
        #[arg(long)]
        threads: Option<usize>,
        /// Prints nothing but errors.
        #[arg(long)]
        quiet: bool,
    },
    /// Fits parameters so that the model's signal matches a measured trace (bounded
    /// Levenberg-Marquardt least squares), with standard errors, 95 % intervals and
    /// correlations; writes the fitted set as an .ssv preset and a figure.
    Calibrate {
        /// The trace: a CSV file with a `time` column [s] and a column named after --signal.
        #[arg(long, value_name = "TRACE.csv")]
        measured: PathBuf,
        /// The FMU output the trace measured (e.g. stand.a, sensor.aAlong).
        #[arg(long, value_name = "NAME")]
        signal: String,
        /// The parameters to fit, comma-separated (e.g. legs.k1,legs.k2,legs.c1,legs.c2).
        #[arg(long, value_delimiter = ',', required = true, value_name = "NAME,...")]
        fit: Vec<String>,
        /// The start values and every other parameter.
        #[arg(long, value_name = "NAME|FILE.ssv")]
        preset: Option<String>,
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
        /// Fit only the samples with T0 <= time <= T1.
        #[arg(long, value_name = "T0:T1")]
        window: Option<String>,
        /// The fitted parameter set (.ssv).
        #[arg(long, value_name = "FILE.ssv")]
        out: PathBuf,
        /// The figure (.png; default: --out with .png).
        #[arg(long, value_name = "FILE.png")]
        plot: Option<PathBuf>,
        /// Relative tolerance of the FMU's solver in the fit.
        #[arg(long, default_value_t = 1e-9)]
        tolerance: f64,
        /// Prints the result as JSON.
        #[arg(long)]
        json: bool,
        /// Prints nothing but errors (and the JSON with --json).
        #[arg(long)]
        quiet: bool,
    },
}
