//! The launch figures of MODEL.md §8/§10: event times, peaks, dominant frequency, settling.

use std::fmt;

use super::Simulator;
use crate::model::{Outputs, Params};
use crate::solver::SolverError;

/// Outputs sampled on a uniform grid.
pub struct Trajectory {
    pub dt: f64,
    pub samples: Vec<(f64, Outputs)>,
    pub release_time: Option<f64>,
    pub exit_time: Option<f64>,
    pub exit_speed: Option<f64>,
}

/// Runs a launch from 0 to `t_end`, sampling every `dt`.
pub fn run(
    params: Params,
    rtol: f64,
    dt: f64,
    t_end: f64,
) -> Result<Trajectory, Box<dyn std::error::Error>> {
    let mut sim = Simulator::new(params, rtol, 0.0)?;
    let n = (t_end / dt).round() as usize;
    let mut samples = Vec::with_capacity(n + 1);
    for i in 0..=n {
        let t = i as f64 * dt;
        sim.advance_to(t)
            .map_err(|e: SolverError| Box::new(e) as Box<dyn std::error::Error>)?;
        samples.push((t, sim.outputs()));
    }
    Ok(Trajectory {
        dt,
        samples,
        release_time: sim.release_time(),
        exit_time: sim.exit().map(|e| e.time),
        exit_speed: sim.exit().map(|e| e.speed),
    })
}

impl Trajectory {
    pub fn signal(&self, f: impl Fn(&Outputs) -> f64) -> Vec<f64> {
        self.samples.iter().map(|(_, o)| f(o)).collect()
    }

    /// max |signal| and when it occurs.
    pub fn peak(&self, f: impl Fn(&Outputs) -> f64) -> (f64, f64) {
        self.samples
            .iter()
            .map(|(t, o)| (f(o).abs(), *t))
            .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// The last time |signal| exceeds 5 % of its peak.
    pub fn settling(&self, f: impl Fn(&Outputs) -> f64 + Copy) -> f64 {
        let (peak, _) = self.peak(f);
        self.samples
            .iter()
            .rev()
            .find(|(_, o)| f(o).abs() > 0.05 * peak)
            .map_or(0.0, |(t, _)| *t)
    }

    /// The frequency of the highest peak above 0.3 Hz of the Hann-windowed, 16× zero-padded
    /// discrete Fourier transform of the signal over [from, end] (evaluated bin by bin).
    pub fn dominant_frequency(&self, f: impl Fn(&Outputs) -> f64, from: f64, f_max: f64) -> f64 {
        let x: Vec<f64> = self
            .samples
            .iter()
            .filter(|(t, _)| *t >= from)
            .map(|(_, o)| f(o))
            .collect();
        let n = x.len();
        if n < 2 {
            return 0.0;
        }
        let w: Vec<f64> = (0..n)
            .map(|i| {
                let s = (std::f64::consts::PI * i as f64 / (n - 1) as f64).sin();
                x[i] * s * s
            })
            .collect();
        let padded = 16 * n;
        let df = 1.0 / (padded as f64 * self.dt);
        let (mut best, mut best_f) = (0.0, 0.0);
        let k0 = (0.3 / df).ceil() as usize;
        let k1 = (f_max / df).floor() as usize;
        for k in k0..=k1 {
            let omega = 2.0 * std::f64::consts::PI * k as f64 / padded as f64;
            let (c, s) = (omega.cos(), omega.sin());
            let (mut re, mut im) = (1.0, 0.0);
            let (mut sr, mut si) = (0.0, 0.0);
            for v in &w {
                sr += v * re;
                si -= v * im;
                let r = re * c - im * s;
                im = re * s + im * c;
                re = r;
            }
            let mag = sr * sr + si * si;
            if mag > best {
                best = mag;
                best_f = k as f64 * df;
            }
        }
        best_f
    }
}

/// The figures the main job prints.
pub struct Summary {
    pub release_time: f64,
    pub exit_time: f64,
    pub exit_speed: f64,
    pub travel: f64,
    pub rows: Vec<(&'static str, f64, f64, &'static str, Option<f64>)>,
}

impl Summary {
    pub fn of(tr: &Trajectory, params: &Params) -> Self {
        let exit_time = tr.exit_time.unwrap_or(f64::NAN);
        let last = tr.samples.last().map(|s| s.1).unwrap_or_default();
        let travel = last.missile_x - params.missile_x0;
        let row = |name, f: fn(&Outputs) -> f64, unit, paper| {
            let (v, t) = tr.peak(f);
            (name, v, t, unit, paper)
        };
        let rows = vec![
            row("max |stand.phi|", |o| o.stand_phi, "rad", Some(0.21)),
            row("max |stand.w|", |o| o.stand_w, "rad/s", Some(3.1)),
            row("max |stand.alpha|", |o| o.stand_alpha, "rad/s2", Some(11.7)),
            row("max |sight.phi|", |o| o.sight_phi, "rad", Some(0.5)),
            row("max |sight.w|", |o| o.sight_w, "rad/s", Some(10.0)),
            row("max |sight.alpha|", |o| o.sight_alpha, "rad/s2", Some(13.4)),
            row("max |stand.a|", |o| o.stand_a, "m/s2", Some(41.0)),
            row("max |stand.y|", |o| o.stand_y, "m", None),
            (
                "f(stand.a) after exit",
                tr.dominant_frequency(|o| o.stand_a, exit_time, 50.0),
                f64::NAN,
                "Hz",
                Some(4.0),
            ),
            (
                "settling 5% stand.phi",
                tr.settling(|o| o.stand_phi),
                f64::NAN,
                "s",
                Some(2.0),
            ),
            (
                "settling 5% sight.phi",
                tr.settling(|o| o.sight_phi),
                f64::NAN,
                "s",
                Some(2.5),
            ),
            (
                "settling 5% stand.a",
                tr.settling(|o| o.stand_a),
                f64::NAN,
                "s",
                Some(3.0),
            ),
        ];
        Self {
            release_time: tr.release_time.unwrap_or(f64::NAN),
            exit_time,
            exit_speed: tr.exit_speed.unwrap_or(f64::NAN),
            travel,
            rows,
        }
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<26} {:>12} {:>9} {:>8} {:>8}",
            "quantity", "simulated", "at t [s]", "paper", "unit"
        )?;
        let line = |f: &mut fmt::Formatter<'_>,
                    name: &str,
                    v: f64,
                    t: f64,
                    paper: Option<f64>,
                    unit: &str| {
            let t = if t.is_nan() {
                String::new()
            } else {
                format!("{t:.4}")
            };
            let p = paper.map_or(String::new(), |p| format!("{p}"));
            writeln!(f, "{name:<26} {v:>12.6} {t:>9} {p:>8} {unit:>8}")
        };
        line(f, "release time", self.release_time, f64::NAN, None, "s")?;
        line(f, "exit time", self.exit_time, f64::NAN, Some(0.05), "s")?;
        line(
            f,
            "exit speed",
            self.exit_speed,
            f64::NAN,
            Some(49.0),
            "m/s",
        )?;
        line(f, "travel at exit", self.travel, f64::NAN, Some(1.1), "m")?;
        for (name, v, t, unit, paper) in &self.rows {
            line(f, name, *v, *t, *paper, unit)?;
        }
        Ok(())
    }
}
