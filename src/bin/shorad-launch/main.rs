//! The main job: package target/fmu/ShoradLaunch.fmu (FMI 2.0) and ShoradLaunch-fmi3.fmu
//! (FMI 3.0), then run a launch (the default RBS-70 one, or a preset with changes) through the
//! packaged FMU's own C API, print its summary next to the paper's figures, and write its
//! outputs and figure. `shorad-launch --help` lists the options; `solve-thrust` finds the
//! thrust plateau for an exit speed. Bad input is one line on stderr and exit status 2,
//! before anything is written.
#![forbid(unsafe_code)]
#![deny(unsafe_op_in_unsafe_fn)]
#![deny(clippy::undocumented_unsafe_blocks)]

mod calibrate;
mod checks;
mod cli;
mod crosscheck;
mod dispersion;
mod docs;
mod launch;
mod outputs;
mod package;
mod plot;
mod presets;
mod ssv;
mod staging;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use shorad_launch::fmu::MODEL_IDENTIFIER;
use shorad_launch::simulation::summary::Summary;

use cli::{Cli, Command};

/// Why the job stopped: bad input (exit status 2) or a failure while running (1).
enum Failure {
    Input(String),
    Run(String),
}

impl<E: std::fmt::Display> From<E> for Failure {
    fn from(e: E) -> Self {
        Failure::Run(e.to_string())
    }
}

/// Prints to standard output; a closed pipe (`| head`) is not a failure of the run.
fn emit(text: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stdout().lock(), "{text}");
}

fn input<T>(r: Result<T, String>) -> Result<T, Failure> {
    r.map_err(Failure::Input)
}

/// The checks of the run's options that need no parameters.
fn check_options(cli: &Cli) -> Result<(), String> {
    checks::stop(cli.stop)?;
    if !(cli.step.is_finite() && cli.step > 0.0 && cli.step <= cli.stop) {
        return Err(format!(
            "--step {}: the step must be in (0, --stop]",
            cli.step
        ));
    }
    if cli.stop / cli.step > 1e7 {
        return Err(format!(
            "--stop / --step = {:.0} steps: at most 10,000,000",
            cli.stop / cli.step
        ));
    }
    checks::tolerance(cli.tolerance)?;
    if let Some(p) = &cli.plot {
        let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
        if ext != "svg" && ext != "png" {
            return Err(format!(
                "--plot {}: the figure is written as .svg or .png",
                p.display()
            ));
        }
    }
    for f in cli.csv.iter().chain(&cli.plot) {
        checks::folder_of(f)?;
    }
    Ok(())
}

fn run(cli: Cli) -> Result<(), Failure> {
    if let Some(Command::SolveThrust {
        preset,
        set,
        exit_speed,
    }) = &cli.command
    {
        let (_, params) = input(presets::resolve(preset.as_deref(), set))?;
        let f = input(shorad_launch::simulation::thrust::solve_thrust(
            params,
            *exit_speed,
            1e-12,
        ))?;
        let p = shorad_launch::model::Params {
            motor_f: f,
            ..params
        };
        let exit = shorad_launch::simulation::thrust::exit_of(p)?
            .ok_or_else(|| Failure::Run("the solved launch does not exit".into()))?;
        emit(&format!(
            "motor.F = {f:.6} N: exit at {:.6} s with {:.9} m/s after {:.6} m",
            exit.time, exit.speed, p.missile_travel
        ));
        return Ok(());
    }
    if let Some(Command::Dispersion {
        preset,
        set,
        spec,
        samples,
        seed,
        out,
        tolerance,
        stop,
        threads,
        quiet,
    }) = &cli.command
    {
        let study = dispersion::Study {
            preset: preset.as_deref(),
            set,
            spec: spec.as_deref(),
            samples: *samples,
            seed: *seed,
            out,
            tolerance: *tolerance,
            stop: *stop,
            threads: *threads,
            quiet: *quiet,
        };
        input(study.check())?;
        let (fmu2, binary) = package::fmi2_binary()?;
        return study.run(&fmu2, &binary);
    }
    if let Some(Command::Calibrate {
        measured,
        signal,
        fit,
        preset,
        set,
        window,
        out,
        plot,
        tolerance,
        json,
        quiet,
    }) = &cli.command
    {
        let calibration = calibrate::Calibration {
            measured,
            signal,
            fit,
            preset: preset.as_deref(),
            set,
            window: window.as_deref(),
            out,
            plot: plot.as_deref(),
            tolerance: *tolerance,
            json: *json,
            quiet: *quiet,
        };
        input(calibration.check().map(|_| ()))?;
        let (_, binary) = package::fmi2_binary()?;
        return calibration.run(&binary);
    }
    input(check_options(&cli))?;
    let (values, params) = input(presets::resolve(cli.preset.as_deref(), &cli.set))?;
    let default_run = std::env::args().len() == 1;

    let say = |s: String| {
        if !cli.quiet && !cli.json {
            emit(&s);
        }
    };
    let package::Packaged { out, fmu2, fmu3 } = package::all(&say)?;

    let (fmu, platform) = match cli.fmi {
        3 => (&fmu3, fmi::package::FMI3_PLATFORM),
        _ => (&fmu2, fmi::package::FMI2_PLATFORM),
    };
    let binary = package::unpack_binary(fmu, platform, &out.join("unpacked"))?;
    let run = launch::Run {
        fmi: cli.fmi,
        values: &values,
        tolerance: cli.tolerance,
        step: cli.step,
        stop: cli.stop,
    };
    let (tr, wall) = run.through(&binary)?;
    let name = cli.preset.as_deref().unwrap_or("default RBS-70");
    say(format!(
        "{name} launch through the FMI {}.0 FMU's C API: 0-{} s, {} steps of {} s, rtol {:e}: {:.1} ms ({:.0}x real time)\n",
        cli.fmi,
        cli.stop,
        (cli.stop / cli.step).round(),
        cli.step,
        cli.tolerance,
        wall * 1e3,
        cli.stop / wall
    ));
    let every = outputs::rows_per_interval(cli.step);
    let mut summary = Summary::of(&tr, params.missile_x0, every);
    if cli.preset.as_deref().is_some_and(|p| p != "rbs70") || !cli.set.is_empty() {
        // The paper's figures are those of the RBS-70 launch only.
        for r in &mut summary.rows {
            r.paper = None;
        }
    }
    if cli.json {
        emit(&serde_json::to_string_pretty(&summary)?);
    } else if !cli.quiet {
        emit(summary.to_string().trim_end());
    }

    // Every file goes to a temporary name first and is renamed only when all are written.
    let csv = cli
        .csv
        .clone()
        .or_else(|| default_run.then(|| out.join(format!("{MODEL_IDENTIFIER}_default.csv"))));
    let mut plots: Vec<PathBuf> = cli.plot.iter().cloned().collect();
    if default_run {
        plots.push(out.join(format!("{MODEL_IDENTIFIER}_default.svg")));
        plots.push(out.join(format!("{MODEL_IDENTIFIER}_default.png")));
    }
    let mut files = staging::Staging::default();
    if let Some(c) = &csv {
        outputs::write_csv(&tr, cli.step, &files.path(c))?;
    }
    let events = launch::events(&tr);
    for p in &plots {
        let title = format!("ShoradLaunch: {name} launch");
        plot::write(&tr, &events, &title, &files.path(p))?;
    }
    for dest in files.commit()? {
        say(format!("wrote {}", dest.display()));
    }
    if default_run {
        let lib = fmi::fmi2::import::Library::load(&package::unpack_binary(
            &fmu2,
            fmi::package::FMI2_PLATFORM,
            &out.join("unpacked"),
        )?)?;
        crosscheck::write(&lib, shorad_launch::fmu::variables::GUID, &out)?;
        say(format!(
            "cross-check files: {}",
            out.join(format!("{MODEL_IDENTIFIER}_{{in.csv,ref.csv,ref.opt}}"))
                .display()
        ));
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Input(m)) => {
            eprintln!("shorad-launch: error: {m}");
            ExitCode::from(2)
        }
        Err(Failure::Run(m)) => {
            eprintln!("shorad-launch: failed: {m}");
            ExitCode::FAILURE
        }
    }
}
