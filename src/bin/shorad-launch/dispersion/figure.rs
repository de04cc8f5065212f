//! The figure of a study (PNG): histograms of the exit disturbance (the sight's angle and rate
//! at tube exit) and of the peak leg loads, and the scatter of each pair.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

/// Size of the figure [px].
pub const SIZE: (u32, u32) = (1800, 1100);
/// The quantities, each with its axis label, row by row: two histograms and their scatter.
pub const PAIRS: [[(&str, &str); 2]; 2] = [
    [
        ("sight.phiExit", "sight.phiExit [rad]"),
        ("sight.wExit", "sight.wExit [rad/s]"),
    ],
    [
        ("legs.F1Max", "legs.F1Max [N]"),
        ("legs.F2Max", "legs.F2Max [N]"),
    ],
];
const BINS: usize = 40;
const BLUE: RGBColor = RGBColor(31, 119, 180);

/// Writes the figure; `column(name)` gives a quantity's values over the launches that ran.
pub fn write<'a>(
    path: &Path,
    title: &str,
    column: impl Fn(&str) -> &'a [f64],
) -> Result<(), String> {
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    draw(root, title, column)
}

fn range(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.05).max(1e-12 * lo.abs().max(1.0));
    (lo - pad, hi + pad)
}

fn draw<'a, DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    title: &str,
    column: impl Fn(&str) -> &'a [f64],
) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("drawing the figure failed: {e}");
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 28)).map_err(err)?;
    let areas = root.split_evenly((2, 3));
    for (row, pair) in PAIRS.iter().enumerate() {
        for (i, (name, label)) in pair.iter().enumerate() {
            let v = column(name);
            let (lo, hi) = range(v);
            let width = (hi - lo) / BINS as f64;
            let mut counts = [0usize; BINS];
            for x in v {
                counts[(((x - lo) / width) as usize).min(BINS - 1)] += 1;
            }
            let top = counts.iter().copied().max().unwrap_or(1) as f64 * 1.1;
            let mut chart = ChartBuilder::on(&areas[3 * row + i])
                .caption(format!("{name}: {} launches", v.len()), ("sans-serif", 20))
                .margin(14)
                .x_label_area_size(45)
                .y_label_area_size(70)
                .build_cartesian_2d(lo..hi, 0.0..top)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc(*label)
                .y_desc("launches")
                .x_labels(6)
                .y_label_formatter(&|v| format!("{v:.0}"))
                .label_style(("sans-serif", 14))
                .draw()
                .map_err(err)?;
            chart
                .draw_series(counts.iter().enumerate().map(|(k, c)| {
                    let x0 = lo + k as f64 * width;
                    Rectangle::new([(x0, 0.0), (x0 + width, *c as f64)], BLUE.mix(0.7).filled())
                }))
                .map_err(err)?;
            // The 5th, 50th and 95th percentiles.
            if let Some(st) = super::stats::Stats::of(v) {
                for (x, what) in [(st.p5, "P5"), (st.p50, "P50"), (st.p95, "P95")] {
                    chart
                        .draw_series(LineSeries::new([(x, 0.0), (x, top)], BLACK.stroke_width(1)))
                        .map_err(err)?;
                    chart
                        .draw_series([Text::new(what, (x, top * 0.97), ("sans-serif", 14))])
                        .map_err(err)?;
                }
            }
        }
        let [(xn, xl), (yn, yl)] = pair;
        let (x, y) = (column(xn), column(yn));
        let mut chart = ChartBuilder::on(&areas[3 * row + 2])
            .caption(format!("{yn} against {xn}"), ("sans-serif", 20))
            .margin(14)
            .x_label_area_size(45)
            .y_label_area_size(80)
            .build_cartesian_2d(range(x).0..range(x).1, range(y).0..range(y).1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(*xl)
            .y_desc(*yl)
            .x_labels(6)
            .label_style(("sans-serif", 14))
            .draw()
            .map_err(err)?;
        chart
            .draw_series(
                x.iter()
                    .zip(y)
                    .map(|(a, b)| Circle::new((*a, *b), 2, BLUE.mix(0.5).filled())),
            )
            .map_err(err)?;
    }
    root.present().map_err(err)
}
