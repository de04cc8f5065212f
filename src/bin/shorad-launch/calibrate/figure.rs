//! The figure of a fit (PNG): the measured trace with the model at the start and at the
//! optimum, the residual, and the spectra of the measured trace, the fitted model and the
//! residual.

use std::f64::consts::PI;
use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

pub const SIZE: (u32, u32) = (1600, 1500);
const BLUE: RGBColor = RGBColor(31, 119, 180);
const ORANGE: RGBColor = RGBColor(255, 127, 14);
const GREY: RGBColor = RGBColor(120, 120, 120);
/// The most points drawn of one curve.
const MAX_POINTS: usize = 4000;
/// The spectra are drawn up to this frequency [Hz].
const F_MAX: f64 = 20.0;

/// What the figure shows.
pub struct Curves<'a> {
    pub signal: &'a str,
    pub time: &'a [f64],
    pub measured: &'a [f64],
    pub start: &'a [f64],
    pub fitted: &'a [f64],
}

/// |X(f)| of the Hann-windowed samples on a grid up to F_MAX (direct evaluation).
fn spectrum(t: &[f64], x: &[f64]) -> Vec<(f64, f64)> {
    let n = x.len();
    let w: Vec<f64> = (0..n)
        .map(|i| x[i] * (PI * i as f64 / (n.max(2) - 1) as f64).sin().powi(2))
        .collect();
    (0..=400)
        .map(|k| {
            let f = F_MAX * k as f64 / 400.0;
            let (mut re, mut im) = (0.0, 0.0);
            for (v, tk) in w.iter().zip(t) {
                let (s, c) = (2.0 * PI * f * (tk - t[0])).sin_cos();
                re += v * c;
                im -= v * s;
            }
            (f, (re * re + im * im).sqrt() * 2.0 / n as f64)
        })
        .collect()
}

fn range(vs: &[&[f64]]) -> (f64, f64) {
    let lo = vs
        .iter()
        .flat_map(|v| v.iter())
        .copied()
        .fold(f64::INFINITY, f64::min);
    let hi = vs
        .iter()
        .flat_map(|v| v.iter())
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.05).max(1e-12);
    (lo - pad, hi + pad)
}

type Chart<'a, 'b> =
    ChartContext<'a, BitMapBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// One panel: its caption, ranges and axis labels.
fn panel<'a, 'b: 'a>(
    area: &'a DrawingArea<BitMapBackend<'b>, plotters::coord::Shift>,
    caption: &str,
    (x, y): (std::ops::Range<f64>, std::ops::Range<f64>),
    (x_desc, y_desc): (&str, &str),
) -> Result<Chart<'a, 'b>, String> {
    let err = |e: DrawingAreaErrorKind<_>| format!("drawing the figure failed: {e}");
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(80)
        .build_cartesian_2d(x, y)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(err)?;
    Ok(chart)
}

/// The legend of a panel's series.
fn legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>) -> Result<(), String> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 14))
        .draw()
        .map_err(|e| format!("drawing the figure failed: {e}"))
}

pub fn write(path: &Path, title: &str, c: &Curves<'_>) -> Result<(), String> {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    let err = |e: DrawingAreaErrorKind<_>| format!("drawing the figure failed: {e}");
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 28)).map_err(err)?;
    let areas = root.split_evenly((3, 1));
    let (t0, t1) = (c.time[0], c.time[c.time.len() - 1]);
    let stride = c.time.len().div_ceil(MAX_POINTS).max(1);
    let pts = |v: &[f64]| -> Vec<(f64, f64)> {
        c.time
            .iter()
            .zip(v)
            .step_by(stride)
            .map(|(t, x)| (*t, *x))
            .collect()
    };
    let residual: Vec<f64> = c
        .fitted
        .iter()
        .zip(c.measured)
        .map(|(m, y)| m - y)
        .collect();

    let (lo, hi) = range(&[c.measured, c.start, c.fitted]);
    let mut chart = panel(
        &areas[0],
        &format!("{}: measured and model", c.signal),
        (t0..t1, lo..hi),
        ("time [s]", c.signal),
    )?;
    for (v, label, colour, width) in [
        (c.measured, "measured", GREY, 1),
        (c.start, "model, start values", ORANGE, 1),
        (c.fitted, "model, fitted", BLUE, 2),
    ] {
        chart
            .draw_series(LineSeries::new(pts(v), colour.stroke_width(width)))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    legend(&mut chart)?;

    let (lo, hi) = range(&[&residual]);
    let mut chart = panel(
        &areas[1],
        "residual: fitted model - measured",
        (t0..t1, lo..hi),
        ("time [s]", "residual"),
    )?;
    chart
        .draw_series(LineSeries::new(pts(&residual), BLUE.stroke_width(1)))
        .map_err(err)?;

    let spectra = [
        (spectrum(c.time, c.measured), "measured", GREY),
        (spectrum(c.time, c.fitted), "model, fitted", BLUE),
        (spectrum(c.time, &residual), "residual", ORANGE),
    ];
    let top = spectra
        .iter()
        .flat_map(|s| s.0.iter().map(|p| p.1))
        .fold(0.0, f64::max)
        * 1.05;
    let mut chart = panel(
        &areas[2],
        "amplitude spectra (Hann window)",
        (0.0..F_MAX, 0.0..top.max(1e-12)),
        ("frequency [Hz]", "amplitude"),
    )?;
    for (s, label, colour) in spectra {
        chart
            .draw_series(LineSeries::new(s, colour.stroke_width(2)))
            .map_err(err)?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    legend(&mut chart)?;
    root.present().map_err(err)
}
