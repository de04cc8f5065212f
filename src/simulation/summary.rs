//! The launch figures the main job prints [eq:summary]: the FMU's own summary outputs (event
//! times, exit values, peaks on the continuous trajectory and their times, settling times,
//! [eq:summary-outputs]) read at the end of the run, and the dominant frequency of the
//! stand's acceleration from its samples.

use std::f64::consts::PI;
use std::fmt;

/// Outputs sampled on a uniform grid, as named columns (FMI output names).
pub struct Trajectory {
    pub dt: f64,
    pub time: Vec<f64>,
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Trajectory {
    pub fn new(dt: f64, names: Vec<String>) -> Self {
        let columns = vec![Vec::new(); names.len()];
        Self {
            dt,
            time: Vec::new(),
            names,
            columns,
        }
    }

    pub fn push(&mut self, t: f64, values: &[f64]) {
        self.time.push(t);
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(*v);
        }
    }

    pub fn column(&self, name: &str) -> &[f64] {
        let i = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name}"));
        &self.columns[i]
    }

    /// The value at the end of the run.
    pub fn last(&self, name: &str) -> f64 {
        self.column(name).last().copied().unwrap_or(f64::NAN)
    }

    /// The dominant frequency of a column [eq:summary] from its samples every `every`-th row
    /// (the output interval) over [from, end] (see [`dominant_frequency`]).
    pub fn dominant_frequency(&self, name: &str, every: usize, from: f64, f_max: f64) -> f64 {
        let (t, x): (Vec<f64>, Vec<f64>) = self
            .time
            .iter()
            .zip(self.column(name))
            .step_by(every.max(1))
            .filter(|(t, _)| **t >= from)
            .map(|(t, v)| (*t, *v))
            .unzip();
        dominant_frequency(&t, &x, f_max).0
    }
}

/// The dominant frequency of samples x(t) [eq:summary] and the magnitude of the spectrum
/// there: the maximum above 0.3 Hz of |X(f)| of the Hann-windowed discrete-time Fourier
/// transform X(f) = Σ w_k x_k e^{-2πi f t_k}, first on the bins of the 16× zero-padded
/// transform up to `f_max`, then refined within one bin either side of the best (golden
/// section to 1e-7 Hz). (0, 0) for fewer than three samples.
pub fn dominant_frequency(t: &[f64], x: &[f64], f_max: f64) -> (f64, f64) {
    let n = x.len().min(t.len());
    if n < 3 {
        return (0.0, 0.0);
    }
    let wx: Vec<f64> = x[..n]
        .iter()
        .enumerate()
        .map(|(i, v)| v * (PI * i as f64 / (n - 1) as f64).sin().powi(2))
        .collect();
    let dt = (t[n - 1] - t[0]) / (n - 1) as f64;
    let uniform = t
        .windows(2)
        .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-6 * dt);
    let df = 1.0 / (16 * n) as f64 / dt;
    // |X(f)|²: on a uniform grid by a rotating phasor (the phase origin t[0] does not change
    // the magnitude), on any other at each sample's own time.
    let power = |f: f64| {
        let (mut sr, mut si) = (0.0, 0.0);
        if uniform {
            let (s, c) = (2.0 * PI * f * dt).sin_cos();
            let (mut re, mut im) = (1.0, 0.0);
            for v in &wx {
                sr += v * re;
                si -= v * im;
                (re, im) = (re * c - im * s, re * s + im * c);
            }
        } else {
            for (v, tk) in wx.iter().zip(t) {
                let (s, c) = (2.0 * PI * f * (tk - t[0])).sin_cos();
                sr += v * c;
                si -= v * s;
            }
        }
        sr * sr + si * si
    };
    let best = ((0.3 / df).ceil() as usize..=(f_max / df).floor() as usize)
        .map(|k| k as f64 * df)
        .map(|f| (power(f), f))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
        .1;
    let f = golden_max(power, (best - df).max(0.0), best + df, 1e-7);
    (f, power(f).sqrt())
}

/// The maximiser of a unimodal `f` on [lo, hi] by golden-section search, to `tol`.
fn golden_max(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, tol: f64) -> f64 {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (hi - r * (hi - lo), lo + r * (hi - lo));
    let (mut fa, mut fb) = (f(a), f(b));
    while hi - lo > tol {
        if fa > fb {
            (hi, b, fb) = (b, a, fa);
            a = hi - r * (hi - lo);
            fa = f(a);
        } else {
            (lo, a, fa) = (a, b, fb);
            b = lo + r * (hi - lo);
            fb = f(b);
        }
    }
    (lo + hi) / 2.0
}

/// One printed figure: what, the simulated value, when it peaks, the paper's value, unit, and
/// how many decimals the value is printed with.
#[derive(serde::Serialize)]
pub struct Row {
    pub name: String,
    pub value: f64,
    pub at: Option<f64>,
    pub paper: Option<f64>,
    pub unit: &'static str,
    #[serde(skip)]
    decimals: usize,
}

/// The figures the main job prints, next to the paper's (docs/physics.md §10).
#[derive(serde::Serialize)]
pub struct Summary {
    pub rows: Vec<Row>,
}

/// The peaks the summary prints: the FMU output (and `<name>Time`), what it is of, the paper's
/// value, the unit.
const PEAKS: [(&str, &str, Option<f64>, &str); 10] = [
    ("stand.phiMax", "max |stand.phi|", Some(0.21), "rad"),
    ("stand.wMax", "max |stand.w|", Some(3.1), "rad/s"),
    ("stand.alphaMax", "max |stand.alpha|", Some(11.7), "rad/s2"),
    ("sight.phiMax", "max |sight.phi|", Some(0.5), "rad"),
    ("sight.wMax", "max |sight.w|", Some(10.0), "rad/s"),
    ("sight.alphaMax", "max |sight.alpha|", Some(13.4), "rad/s2"),
    ("stand.aMax", "max |stand.a|", Some(41.0), "m/s2"),
    ("stand.yMax", "max |stand.y|", None, "m"),
    ("legs.F1Max", "max legs.F1", None, "N"),
    ("legs.F2Max", "max legs.F2", None, "N"),
];

impl Summary {
    /// The summary of a launch from its outputs; `x0` is the loaded missile position (the
    /// travel is measured from it) and `every` the rows per output interval.
    pub fn of(tr: &Trajectory, x0: f64, every: usize) -> Self {
        let exit = tr.last("missile.tExit");
        let fixed = |name: &str, value, paper, unit, decimals| Row {
            name: name.into(),
            value,
            at: None,
            paper,
            unit,
            decimals,
        };
        let mut rows = vec![
            fixed("release time", tr.last("missile.tRelease"), None, "s", 6),
            fixed("exit time", exit, Some(0.05), "s", 6),
            fixed("exit speed", tr.last("missile.vExit"), Some(49.0), "m/s", 6),
            fixed(
                "travel at exit",
                tr.last("missile.x") - x0,
                Some(1.1),
                "m",
                6,
            ),
            fixed(
                "sight.phi at exit",
                tr.last("sight.phiExit"),
                None,
                "rad",
                6,
            ),
            fixed("sight.w at exit", tr.last("sight.wExit"), None, "rad/s", 6),
        ];
        for (output, name, paper, unit) in PEAKS {
            rows.push(Row {
                at: Some(tr.last(&format!("{output}Time"))),
                ..fixed(name, tr.last(output), paper, unit, 6)
            });
        }
        // Estimates the damped frequency of the dominant mode to a few thousandths of a hertz
        // (docs/physics.md §10): three decimals.
        let f = tr.dominant_frequency("stand.a", every, exit, 50.0);
        rows.push(fixed("f(stand.a) after exit", f, Some(4.0), "Hz", 3));
        for (output, paper) in [("stand.phi", 2.0), ("sight.phi", 2.5), ("stand.a", 3.0)] {
            rows.push(fixed(
                &format!("5% settling of {output}"),
                tr.last(&format!("{output}Settle")),
                Some(paper),
                "s",
                4,
            ));
        }
        Self { rows }
    }
}

impl fmt::Display for Summary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<26} {:>13} {:>9} {:>8}  unit",
            "quantity", "simulated", "at t [s]", "paper"
        )?;
        for r in &self.rows {
            let at = r.at.map_or(String::new(), |t| format!("{t:.4}"));
            let paper = r.paper.map_or(String::new(), |p| p.to_string());
            writeln!(
                f,
                "{:<26} {:>13.*} {at:>9} {paper:>8}  {}",
                r.name, r.decimals, r.value, r.unit
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decaying sine sampled at 1 kHz: the windowed DTFT's maximum lies within a small
    /// fraction of the frequency resolution of the sine's frequency (analytic), where the bare
    /// 16× bin is off by up to half a bin.
    #[test]
    fn the_dominant_frequency_is_refined_between_bins() {
        for f0 in [3.9123, 4.2071, 7.5555] {
            let mut tr = Trajectory::new(1e-3, vec!["x".into()]);
            for k in 0..=3000 {
                let t = k as f64 * 1e-3;
                tr.push(t, &[(-0.5 * t).exp() * (2.0 * PI * f0 * t).sin()]);
            }
            let f = tr.dominant_frequency("x", 1, 0.0, 50.0);
            assert!((f - f0).abs() < 2e-3, "{f} vs {f0}");
        }
    }

    #[test]
    fn golden_section_finds_the_maximum_of_a_parabola() {
        let x = golden_max(|x| -(x - 0.123_456_7_f64).powi(2), 0.0, 1.0, 1e-9);
        assert!((x - 0.123_456_7).abs() < 1e-9);
    }
}
