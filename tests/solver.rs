//! The embedded Runge-Kutta solver on problems with known solutions.

use nalgebra::SVector;
use shorad_launch::solver::{
    find_root, Direction, EventFunctions, OdeSystem, Outcome, SolverError, Tolerances, Tsit5,
};

type V2 = SVector<f64, 2>;

/// y' = -2 t y², y(0) = 1: y = 1 / (1 + t²); second component z' = y, z = atan t.
struct Rational;
impl OdeSystem<2> for Rational {
    fn rhs(&self, t: f64, y: &V2) -> V2 {
        V2::new(-2.0 * t * y[0] * y[0], y[0])
    }
}

/// x'' = -x: x = sin t, with an event where x rises through 0.5 (t = π/6).
struct Oscillator;
impl OdeSystem<2> for Oscillator {
    fn rhs(&self, _t: f64, y: &V2) -> V2 {
        V2::new(y[1], -y[0])
    }
}
impl EventFunctions<2, 1> for Oscillator {
    fn events(&self, _t: f64, y: &V2) -> [f64; 1] {
        [y[0] - 0.5]
    }
    fn directions(&self) -> [Direction; 1] {
        [Direction::Rising]
    }
}

fn tol(rtol: f64) -> Tolerances {
    Tolerances { rtol, atol: rtol }
}

#[test]
fn observed_order_is_five() {
    // x'' = -x over [0, 20] (x = sin t): global error at the end for n fixed steps.
    let err = |n: usize| {
        let y0 = V2::new(0.0, 1.0);
        let mut s = Tsit5::new(tol(1e-6), 0.0, y0);
        s.restart(&Oscillator, 0.0, y0);
        let h = 20.0 / n as f64;
        for _ in 0..n {
            s.fixed_step(&Oscillator, h).unwrap();
        }
        ((s.y()[0] - s.t().sin()).powi(2) + (s.y()[1] - s.t().cos()).powi(2)).sqrt()
    };
    let errors: Vec<f64> = [200, 400, 800, 1600].iter().map(|&n| err(n)).collect();
    let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    for (w, order) in errors.windows(2).zip(&orders) {
        println!(
            "errors {:.3e} -> {:.3e}: observed order {order:.3}",
            w[0], w[1]
        );
    }
    for order in orders {
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    }
}

#[test]
fn dense_output_is_fourth_order_between_steps() {
    let err = |n: usize| {
        let y0 = V2::new(1.0, 0.0);
        let mut s = Tsit5::new(tol(1e-6), 0.0, y0);
        s.restart(&Rational, 0.0, y0);
        let h = 2.0 / n as f64;
        let mut worst: f64 = 0.0;
        for _ in 0..n {
            s.fixed_step(&Rational, h).unwrap();
            let (a, b) = s.last_step();
            for k in 1..4 {
                let t = a + (b - a) * k as f64 / 4.0;
                worst = worst.max((s.interpolate(t)[0] - 1.0 / (1.0 + t * t)).abs());
            }
        }
        worst
    };
    let order = (err(20) / err(40)).log2();
    println!("dense output: observed local order {order:.3}");
    assert!(order > 3.7, "dense output order {order}");
}

#[test]
fn adaptive_error_follows_tolerance_and_lands_on_stop_time() {
    for rtol in [1e-4, 1e-7, 1e-10] {
        let y0 = V2::new(1.0, 0.0);
        let mut s = Tsit5::new(tol(rtol), 0.0, y0);
        s.restart(&Rational, 0.0, y0);
        let t_end = 3.0;
        while s.t() < t_end {
            s.step(&Rational, t_end).unwrap();
        }
        assert_eq!(s.t(), t_end, "stop time must be hit exactly");
        let e = (s.y()[0] - 0.1).abs();
        println!("rtol {rtol:e}: error {e:.2e}, {:?}", s.stats());
        assert!(e < 100.0 * rtol, "error {e} at rtol {rtol}");
    }
}

#[test]
fn event_time_is_located_to_1e_10() {
    let y0 = V2::new(0.0, 1.0);
    let mut s = Tsit5::new(tol(1e-12), 0.0, y0);
    s.restart(&Oscillator, 0.0, y0);
    let out = s.integrate(&Oscillator, 2.0).unwrap();
    let Outcome::Event { index, t } = out else {
        panic!("no event: {out:?}")
    };
    assert_eq!(index, 0);
    let exact = std::f64::consts::FRAC_PI_6;
    println!("event at {t:.15}, error {:.2e}", (t - exact).abs());
    assert!((t - exact).abs() < 1e-10);
    assert_eq!(s.t(), t);
    assert!((s.y()[0] - 0.5).abs() < 1e-10);
    // Restart past the event: the next crossing is a full period later.
    let y = *s.y();
    s.restart(&Oscillator, t, y);
    match s.integrate(&Oscillator, 10.0).unwrap() {
        Outcome::Event { t: t2, .. } => {
            assert!((t2 - exact - 2.0 * std::f64::consts::PI).abs() < 1e-9)
        }
        o => panic!("{o:?}"),
    }
    // Reaching the stop time when no event lies before it.
    let mut s = Tsit5::new(tol(1e-12), 0.0, y0);
    s.restart(&Oscillator, 0.0, y0);
    assert_eq!(s.integrate(&Oscillator, 0.3).unwrap(), Outcome::Reached);
    assert_eq!(s.t(), 0.3);
}

#[test]
fn root_finder_brackets_to_tolerance() {
    let g = |t: f64| t.powi(3) - 2.0;
    let r = find_root(g, 0.0, 2.0, g(0.0), g(2.0), 1e-14);
    assert!((r - 2f64.cbrt()).abs() < 1e-13);
    assert!(g(r) >= 0.0, "returns the side where the event has happened");
}

struct Blowup;
impl OdeSystem<1> for Blowup {
    fn rhs(&self, _t: f64, y: &SVector<f64, 1>) -> SVector<f64, 1> {
        // y' = y², y(0) = 1: infinite at t = 1.
        SVector::<f64, 1>::new(y[0] * y[0])
    }
}

struct NanAfter;
impl OdeSystem<1> for NanAfter {
    fn rhs(&self, t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::<f64, 1>::new(if t > 0.5 { f64::NAN } else { 1.0 })
    }
}

#[test]
fn failures_are_typed_errors() {
    let y0 = SVector::<f64, 1>::new(1.0);
    let mut s = Tsit5::new(tol(1e-8), 0.0, y0);
    s.restart(&Blowup, 0.0, y0);
    let mut r = Ok(());
    while r.is_ok() && s.t() < 2.0 {
        r = s.step(&Blowup, 2.0);
    }
    assert!(
        matches!(
            r,
            Err(SolverError::StepSizeUnderflow { .. }) | Err(SolverError::NonFinite { .. })
        ),
        "{r:?}"
    );
    assert!(s.t() < 1.0 + 1e-6, "stopped at {}", s.t());

    let mut s = Tsit5::new(tol(1e-8), 0.0, y0);
    s.restart(&NanAfter, 0.0, y0);
    let mut r = Ok(());
    while r.is_ok() && s.t() < 2.0 {
        r = s.step(&NanAfter, 2.0);
    }
    assert!(matches!(r, Err(SolverError::NonFinite { .. })), "{r:?}");
    assert!(s.y()[0].is_finite());

    let mut s = Tsit5::new(tol(1e-8), 1.0, y0);
    s.restart(&NanAfter, 1.0, y0);
    assert!(matches!(
        s.step(&NanAfter, 0.5),
        Err(SolverError::BadTarget { .. })
    ));
    assert!(matches!(
        s.step(&NanAfter, f64::NAN),
        Err(SolverError::BadTarget { .. })
    ));
}

/// x'' = -x with an event wherever x crosses 0.5, either way.
struct Crossings;
impl OdeSystem<2> for Crossings {
    fn rhs(&self, t: f64, y: &V2) -> V2 {
        Oscillator.rhs(t, y)
    }
}
impl EventFunctions<2, 1> for Crossings {
    fn events(&self, _t: f64, y: &V2) -> [f64; 1] {
        [y[0] - 0.5]
    }
    fn directions(&self) -> [Direction; 1] {
        [Direction::Either]
    }
}

#[test]
fn events_in_either_direction() {
    use std::f64::consts::PI;
    let y0 = V2::new(0.0, 1.0);
    let mut s = Tsit5::new(tol(1e-12), 0.0, y0);
    s.restart(&Crossings, 0.0, y0);
    let mut times = vec![];
    while let Outcome::Event { t, .. } = s.integrate(&Crossings, 3.0).unwrap() {
        times.push(t);
        let y = *s.y();
        s.restart(&Crossings, t, y);
    }
    assert_eq!(times.len(), 2, "{times:?}");
    assert!((times[0] - PI / 6.0).abs() < 1e-10 && (times[1] - 5.0 * PI / 6.0).abs() < 1e-10);
}

/// The step kept by `keep_previous` interpolates as the exact solution does inside it (x =
/// sin t), after the solver has taken the next step; without the request nothing is kept.
#[test]
fn the_kept_step_interpolates_the_step_before_the_last() {
    let y0 = V2::new(0.0, 1.0);
    let mut s = Tsit5::new(tol(1e-8), 0.0, y0);
    s.restart(&Oscillator, 0.0, y0);
    s.step(&Oscillator, f64::INFINITY).unwrap();
    let (t0, t1) = s.last_step();
    assert!(s.interpolate_kept(t0).is_none(), "nothing asked to be kept");
    s.keep_previous();
    s.step(&Oscillator, f64::INFINITY).unwrap();
    assert_eq!(
        s.last_step().0,
        t1,
        "a second step from the end of the first"
    );
    for k in 0..=10 {
        let t = t0 + (t1 - t0) * k as f64 / 10.0;
        let y = s.interpolate_kept(t).expect("the first step was kept");
        assert!(
            (y[0] - t.sin()).abs() < 1e-8,
            "x({t}) = {} vs {}",
            y[0],
            t.sin()
        );
        assert!(
            (y[1] - t.cos()).abs() < 1e-8,
            "x'({t}) = {} vs {}",
            y[1],
            t.cos()
        );
    }
    s.step(&Oscillator, f64::INFINITY).unwrap();
    assert!(s.interpolate_kept(t1).is_some(), "kept until asked again");
}

/// A component of the state along a step (`Dense::component`, the dense output's polynomial
/// of that component) is the dense output (`interpolate`, every component at once) to
/// rounding, and x = sin t to the method's accuracy, across the step; its ends are the step's
/// values. (The coefficients against the paper's weights form: the unit tests of
/// src/solver/tsit5.rs.)
#[test]
fn components_along_a_step_are_the_dense_output() {
    use shorad_launch::solver::extrema::Dense;
    let y0 = V2::new(0.0, 1.0);
    let mut s = Tsit5::new(tol(1e-8), 0.0, y0);
    s.restart(&Oscillator, 0.0, y0);
    let mut worst = 0.0f64;
    for _ in 0..40 {
        s.step(&Oscillator, f64::INFINITY).unwrap();
        let (t0, t1) = s.last_step();
        for k in 0..2 {
            let a = s.component(k);
            assert_eq!(a.t0, t0);
            let end = s.y()[k];
            assert!(
                (a.value(t1) - end).abs() <= 1e-15,
                "x{k}({t1}) = {} vs {end}",
                a.value(t1)
            );
            for i in 0..=20 {
                let t = t0 + (t1 - t0) * i as f64 / 20.0;
                let (v, w) = (a.value(t), s.interpolate(t)[k]);
                worst = worst.max((v - w).abs());
                assert!((v - w).abs() <= 1e-14, "x{k}({t}): {v} vs {w}");
                let exact = if k == 0 { t.sin() } else { t.cos() };
                assert!((v - exact).abs() <= 1e-7, "x{k}({t}) = {v} vs {exact}");
            }
        }
    }
    println!("largest difference of a component from the dense output: {worst:.1e}");
}

/// y' = 1e-6 cos t on top of 1e3: y = 1e3 + 1e-6 sin t.
struct Drift;
impl OdeSystem<2> for Drift {
    fn rhs(&self, t: f64, _y: &V2) -> V2 {
        V2::new(1e-6 * t.cos(), 0.0)
    }
}

/// A component whose change over a step is tiny against its value keeps its slope to the
/// stages' precision, not to an ulp of the value: at both ends of each step its slope is the
/// equations' exact rate 1e-6 cos t (the first and the last stage), and along the step the
/// dense output's rate (`interpolate_jet`), to 1e-9 of the rate's amplitude 1e-6 (an
/// increment taken as the difference of the ends' values, 1e3 each, is off by 2e-8 of it
/// with these steps of about 0.3 s).
#[test]
fn component_slopes_keep_the_precision_of_the_stages() {
    use shorad_launch::solver::extrema::Dense;
    let y0 = V2::new(1e3, 0.0);
    let mut s = Tsit5::new(tol(1e-10), 0.0, y0);
    s.restart(&Drift, 0.0, y0);
    let mut worst = 0.0f64;
    for _ in 0..20 {
        s.step(&Drift, f64::INFINITY).unwrap();
        let (t0, t1) = s.last_step();
        let a = s.component(0);
        // At the ends the slope is the equations' rate there (the first and the last stage:
        // the rate does not depend on y, so these are the exact 1e-6 cos t).
        for t in [t0, t1] {
            let error = (a.slope(t) - 1e-6 * t.cos()).abs() / 1e-6;
            worst = worst.max(error);
            assert!(
                error <= 1e-9,
                "slope at the end {t}: {} vs {}",
                a.slope(t),
                1e-6 * t.cos()
            );
        }
        for i in 0..=10 {
            let t = t0 + (t1 - t0) * i as f64 / 10.0;
            let rate = s.interpolate_jet(t)[1][0];
            let error = (a.slope(t) - rate).abs() / 1e-6;
            worst = worst.max(error);
            assert!(
                error <= 1e-9,
                "slope at {t} (step {t0}..{t1}): {} vs {rate}",
                a.slope(t)
            );
        }
    }
    println!("largest difference of a slope, relative to the rate's amplitude: {worst:.1e}");
}

/// x'' = -2ζω x' - ω² x, x(0) = 0, x'(0) = ω (ω = 8π, ζ = 0.1): x = (ω/ω_d) e^(-ζωt) sin(ω_d t).
struct Damped;
const OMEGA: f64 = 8.0 * std::f64::consts::PI;
const ZETA: f64 = 0.1;
impl OdeSystem<2> for Damped {
    fn rhs(&self, _t: f64, y: &V2) -> V2 {
        V2::new(y[1], -2.0 * ZETA * OMEGA * y[1] - OMEGA * OMEGA * y[0])
    }
}

/// Records taken in along the steps of a decaying oscillation at relative tolerance `rtol`:
/// (peak, its time, settling time) of one that tracks the settling, and of one that does not.
fn damped_records(rtol: f64) -> [(f64, f64, f64); 2] {
    use shorad_launch::solver::extrema::{Known, Linear, Measure, Point, Record, Track};
    let f = Linear::state(0);
    let y0 = V2::new(0.0, OMEGA);
    let dy0 = Damped.rhs(0.0, &y0);
    let start = Point {
        t: 0.0,
        y: &y0,
        dy: &dy0,
    };
    let tracks = [true, false].map(|settling| Track {
        measure: Measure::Abs,
        settling,
    });
    let mut records = tracks.map(|m| Record::start(&f, m, &start));
    let mut s = Tsit5::new(tol(rtol), 0.0, y0);
    s.restart(&Damped, 0.0, y0);
    while s.t() < 3.0 {
        let (t0, y_start, dy_start) = (s.t(), *s.y(), *s.derivative());
        s.step(&Damped, 3.0).unwrap();
        let (t1, y_end, dy_end) = (s.t(), *s.y(), *s.derivative());
        let ends = [(t0, y_start[0], dy_start[0]), (t1, y_end[0], dy_end[0])];
        for (r, m) in records.iter_mut().zip(tracks) {
            let mut exact = |t: f64, y: &V2| Damped.rhs(t, y);
            r.step(&f, m, ends, &s, Known::default(), &mut exact);
        }
    }
    records.map(|r| (r.peak, r.time, r.last_above))
}

/// A record taken in along the steps of a decaying oscillation finds the analytic peak of
/// |x|, its time and the 5 % settling time (the last time |x| is at or above 5 % of the
/// peak, found on the closed form by a fine scan and bisection), at a tight tolerance and at
/// loose ones (whose long steps hold the last lobe above the band inside one step, between
/// ends inside it: the turn there decides the settling time); a record that does not track
/// the settling finds the same peak and time to the bit, and keeps its start as `last_above`.
#[test]
fn records_find_the_analytic_peak_and_settling_time() {
    let wd = OMEGA * (1.0 - ZETA * ZETA).sqrt();
    let x = |t: f64| OMEGA / wd * (-ZETA * OMEGA * t).exp() * (wd * t).sin();
    // The first maximum, where x' = 0: tan(ω_d t) = ω_d / (ζω).
    let t_peak = (wd / (ZETA * OMEGA)).atan() / wd;
    let peak = x(t_peak);
    // The last time |x| >= 5 % of the peak: the last upward crossing of the band by |x| in a
    // fine scan from the far end, then bisection on the closed form.
    let band = 0.05 * peak;
    let (mut lo, mut hi) = (0.0, 0.0);
    let n = 400_000;
    for i in (0..n).rev() {
        let (a, b) = (3.0 * i as f64 / n as f64, 3.0 * (i + 1) as f64 / n as f64);
        if x(a).abs() >= band && x(b).abs() < band {
            (lo, hi) = (a, b);
            break;
        }
    }
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if x(mid).abs() >= band {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let settle = lo;
    for (rtol, close) in [(1e-10, 1e-9), (1e-5, 1e-5), (1e-4, 1e-4), (1e-3, 1e-3)] {
        let [tracking, peaks_only] = damped_records(rtol);
        let (p, t, s) = tracking;
        println!("rtol {rtol:e}: peak {p:.12} at {t:.9} s, settled at {s:.9} s");
        assert!((p - peak).abs() <= close * peak, "peak {p} vs {peak}");
        assert!((t - t_peak).abs() <= 100.0 * close, "time {t} vs {t_peak}");
        assert!(
            (s - settle).abs() <= 100.0 * close,
            "settling {s} vs {settle}"
        );
        assert_eq!(
            (p.to_bits(), t.to_bits()),
            (peaks_only.0.to_bits(), peaks_only.1.to_bits()),
            "the same peak and time with or without the settling"
        );
        assert_eq!(peaks_only.2, 0.0, "not tracked: the start");
    }
    println!("analytic: peak {peak:.12} at {t_peak:.9} s, settled at {settle:.9} s");
}

/// One step (t in [0, 1]) along which f = 0.025 + 0.2 t (1 − t): both ends inside the band of
/// a peak of 1 (0.05), a lobe above it (0.075 at t = 1/2) in between.
struct Bump;
impl Bump {
    const A: f64 = 0.025;
    const B: f64 = 0.2;
}
impl shorad_launch::solver::extrema::Dense<1> for Bump {
    fn jet(&self, t: f64) -> [SVector<f64, 1>; 3] {
        let (a, b) = (Self::A, Self::B);
        [a + b * t * (1.0 - t), b * (1.0 - 2.0 * t), -2.0 * b].map(|v| SVector::from([v]))
    }
    fn component(&self, _k: usize) -> shorad_launch::solver::extrema::Along {
        use shorad_launch::solver::polynomial::Poly;
        shorad_launch::solver::extrema::Along {
            t0: 0.0,
            h: 1.0,
            poly: Poly([Self::A, Self::B, -Self::B, 0.0, 0.0]),
        }
    }
}

/// A turn inside a step whose ends lie inside the band but whose lobe rises above it decides
/// the settling time: it becomes the lobe's fall through the band, t = (1 + √½) / 2 (from
/// 0.025 + 0.2 t (1 − t) = 0.05); a record that does not track the settling keeps its start,
/// and no record takes the lobe (below 0.99 of the peak) as a peak.
#[test]
fn a_lobe_above_the_band_inside_one_step_settles_at_its_fall() {
    use shorad_launch::solver::extrema::{Dense, Known, Linear, Measure, Record, Track};
    let f = Linear::<1>::state(0);
    let ends = [(0.0, Bump::A, Bump::B), (1.0, Bump::A, -Bump::B)];
    let fall = (1.0 + 0.5f64.sqrt()) / 2.0;
    for settling in [true, false] {
        let m = Track {
            measure: Measure::Abs,
            settling,
        };
        let mut r = Record {
            peak: 1.0,
            time: 0.0,
            last_above: 0.0,
        };
        let mut exact = |t: f64, _y: &SVector<f64, 1>| Bump.jet(t)[1];
        r.step(&f, m, ends, &Bump, Known::default(), &mut exact);
        assert_eq!((r.peak, r.time), (1.0, 0.0), "the lobe is no peak");
        let expected = if settling { fall } else { 0.0 };
        assert!(
            (r.last_above - expected).abs() <= 1e-11,
            "settling {settling}: last above {} vs {expected}",
            r.last_above
        );
    }
}
