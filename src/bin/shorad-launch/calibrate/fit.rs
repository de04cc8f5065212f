//! The fit: the model's signal at the trace's times through the packaged FMU, a bounded
//! Levenberg-Marquardt least-squares fit of the chosen parameters (the levenberg-marquardt
//! crate, MINPACK's algorithm over nalgebra), and the parameters' standard errors and
//! correlations from the Jacobian at the optimum.
//!
//! Bounds: each parameter is fitted through a smooth map of the whole real line onto the open
//! interval of its declared range (logistic on the logarithm for a positive range, logistic
//! for any other), so no trial point leaves the range the FMU accepts.

use std::path::Path;

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::{storage::Owned, DMatrix, DVector, Dyn};
use rayon::prelude::*;
use shorad_launch::fmu::variables::GUID;

/// The launches of a fit: every base value set, the fitted ones on top, the signal read at
/// each time of the trace.
pub struct Runner<'a> {
    pub binary: &'a Path,
    pub base: &'a [(u32, f64)],
    pub fitted: &'a [u32],
    pub signal: u32,
    pub times: &'a [f64],
    pub tolerance: f64,
}

impl Runner<'_> {
    /// The model's signal at the trace's times for the fitted values `p` (a library handle
    /// and an instance of its own, so that runs can go in parallel).
    pub fn signal(&self, p: &[f64]) -> Result<Vec<f64>, String> {
        let lib = fmi::fmi2::import::Library::load(self.binary)?;
        let mut fmu = fmi::fmi2::import::Instance::new(&lib, "calibrate", GUID)?;
        for &(vr, v) in self.base {
            fmu.set_real(&[vr], &[v])?;
        }
        fmu.set_real(self.fitted, p)?;
        let stop = self.times.last().copied().unwrap_or(0.0);
        fmu.initialize(self.tolerance, stop.max(1e-9))?;
        let mut out = Vec::with_capacity(self.times.len());
        let mut v = [0.0];
        for &t in self.times {
            if t > fmu.time {
                fmu.step_to(t)?;
            }
            fmu.get_real(&[self.signal], &mut v)?;
            out.push(v[0]);
        }
        Ok(out)
    }
}

/// A parameter's declared range and the map u ↦ p onto its interior.
#[derive(Clone, Copy, Debug)]
pub struct Bound {
    pub lo: f64,
    pub hi: f64,
}

fn logistic(u: f64) -> f64 {
    1.0 / (1.0 + (-u).exp())
}

impl Bound {
    fn log_scale(&self) -> bool {
        self.lo > 0.0
    }
    /// (a, b): the range in the fitted scale.
    fn ends(&self) -> (f64, f64) {
        if self.log_scale() {
            (self.lo.ln(), self.hi.ln())
        } else {
            (self.lo, self.hi)
        }
    }
    pub fn value(&self, u: f64) -> f64 {
        let (a, b) = self.ends();
        let z = a + (b - a) * logistic(u);
        if self.log_scale() {
            z.exp().clamp(self.lo, self.hi)
        } else {
            z
        }
    }
    /// u for p (p strictly inside the range).
    pub fn coordinate(&self, p: f64) -> f64 {
        let (a, b) = self.ends();
        let z = if self.log_scale() { p.ln() } else { p };
        let s = ((z - a) / (b - a)).clamp(1e-12, 1.0 - 1e-12);
        (s / (1.0 - s)).ln()
    }
    /// dp/du at u.
    pub fn slope(&self, u: f64) -> f64 {
        let (a, b) = self.ends();
        let s = logistic(u);
        let dz = (b - a) * s * (1.0 - s);
        if self.log_scale() {
            self.value(u) * dz
        } else {
            dz
        }
    }
}

/// The least-squares problem in the fitted coordinates u.
struct Problem<'a> {
    runner: &'a Runner<'a>,
    measured: &'a [f64],
    bounds: &'a [Bound],
    u: DVector<f64>,
    evaluations: std::sync::atomic::AtomicUsize,
    error: std::sync::Mutex<Option<String>>,
}

impl Problem<'_> {
    fn values(&self, u: &DVector<f64>) -> Vec<f64> {
        u.iter()
            .zip(self.bounds)
            .map(|(u, b)| b.value(*u))
            .collect()
    }
    fn residuals_at(&self, u: &DVector<f64>) -> Option<DVector<f64>> {
        self.evaluations
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        match self.runner.signal(&self.values(u)) {
            Ok(model) => Some(DVector::from_iterator(
                model.len(),
                model.iter().zip(self.measured).map(|(m, y)| m - y),
            )),
            Err(e) => {
                *self.error.lock().unwrap_or_else(|p| p.into_inner()) = Some(e);
                None
            }
        }
    }
    /// ∂r/∂u by central differences, the columns in parallel.
    fn jacobian_at(&self, u: &DVector<f64>) -> Option<DMatrix<f64>> {
        let columns: Vec<Option<DVector<f64>>> = (0..u.len())
            .into_par_iter()
            .map(|j| {
                let h = 1e-5 * u[j].abs().max(1.0);
                let (mut up, mut down) = (u.clone(), u.clone());
                up[j] += h;
                down[j] -= h;
                Some((self.residuals_at(&up)? - self.residuals_at(&down)?) / (2.0 * h))
            })
            .collect();
        let columns: Option<Vec<DVector<f64>>> = columns.into_iter().collect();
        Some(DMatrix::from_columns(&columns?))
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, u: &DVector<f64>) {
        self.u.copy_from(u);
    }
    fn params(&self) -> DVector<f64> {
        self.u.clone()
    }
    fn residuals(&self) -> Option<DVector<f64>> {
        self.residuals_at(&self.u)
    }
    fn jacobian(&self) -> Option<DMatrix<f64>> {
        self.jacobian_at(&self.u)
    }
}

/// What a fit found.
#[derive(Debug)]
pub struct Fit {
    pub start: Vec<f64>,
    pub value: Vec<f64>,
    pub se: Vec<f64>,
    /// The half-width of the 95 % confidence interval of each parameter on its own, and of
    /// the simultaneous one (Bonferroni: all parameters inside together with at least 95 %).
    pub ci95: Vec<f64>,
    pub ci95_joint: Vec<f64>,
    pub correlation: DMatrix<f64>,
    /// The model's signal at the trace's times, at the start and at the optimum.
    pub model_start: Vec<f64>,
    pub model: Vec<f64>,
    pub evaluations: usize,
    pub termination: String,
    pub dof: usize,
}

/// The quantile `p` of Student's t with `nu` degrees of freedom (statrs).
pub fn t_quantile(p: f64, nu: f64) -> f64 {
    use statrs::distribution::{ContinuousCDF, StudentsT};
    StudentsT::new(0.0, 1.0, nu).map_or(f64::NAN, |t| t.inverse_cdf(p))
}

/// Fits the runner's parameters, from `start`, to `measured`.
pub fn fit(
    runner: &Runner<'_>,
    measured: &[f64],
    bounds: &[Bound],
    start: &[f64],
) -> Result<Fit, String> {
    let u0 = DVector::from_iterator(
        start.len(),
        start.iter().zip(bounds).map(|(p, b)| b.coordinate(*p)),
    );
    let problem = Problem {
        runner,
        measured,
        bounds,
        u: u0.clone(),
        evaluations: 0.into(),
        error: None.into(),
    };
    let model_start = runner.signal(start)?;
    let (problem, report) = LevenbergMarquardt::new()
        .with_ftol(1e-12)
        .with_xtol(1e-12)
        .with_gtol(1e-12)
        .with_patience(200)
        .minimize(problem);
    if let Some(e) = problem
        .error
        .lock()
        .unwrap_or_else(|p| p.into_inner())
        .take()
    {
        return Err(format!("a launch of the fit failed: {e}"));
    }
    if !report.termination.was_successful() {
        return Err(format!(
            "the fit did not converge: {:?}",
            report.termination
        ));
    }
    let u = problem.u.clone();
    let value = problem.values(&u);
    let model = runner.signal(&value)?;
    // Standard errors in the parameters themselves: J_p = J_u · diag(du/dp).
    let ju = problem
        .jacobian_at(&u)
        .ok_or("the Jacobian at the optimum could not be computed")?;
    let mut jp = ju.clone();
    for (j, b) in bounds.iter().enumerate() {
        let dp_du = b.slope(u[j]);
        jp.column_mut(j).scale_mut(1.0 / dp_du);
    }
    let (m, n) = (measured.len(), start.len());
    let dof = m.saturating_sub(n).max(1);
    let rss: f64 = model
        .iter()
        .zip(measured)
        .map(|(a, b)| (a - b).powi(2))
        .sum();
    let s2 = rss / dof as f64;
    let cov = (jp.transpose() * &jp)
        .try_inverse()
        .ok_or("the fitted parameters are not identifiable from this trace (JᵀJ is singular)")?
        * s2;
    let se: Vec<f64> = (0..n).map(|i| cov[(i, i)].max(0.0).sqrt()).collect();
    let correlation = DMatrix::from_fn(n, n, |i, j| cov[(i, j)] / (se[i] * se[j]));
    let t = t_quantile(0.975, dof as f64);
    let t_joint = t_quantile(1.0 - 0.025 / n as f64, dof as f64);
    Ok(Fit {
        start: start.to_vec(),
        ci95: se.iter().map(|s| t * s).collect(),
        ci95_joint: se.iter().map(|s| t_joint * s).collect(),
        value,
        se,
        correlation,
        model_start,
        model,
        evaluations: problem
            .evaluations
            .load(std::sync::atomic::Ordering::Relaxed)
            + 2,
        termination: format!("{:?}", report.termination),
        dof,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bounded_maps_invert_and_stay_inside() {
        for b in [
            Bound { lo: 0.001, hi: 1e7 },
            Bound {
                lo: -10.0,
                hi: 10.0,
            },
        ] {
            for p in [0.002, 3600.0, 9.0e6, 5.0] {
                if p <= b.lo || p >= b.hi {
                    continue;
                }
                let u = b.coordinate(p);
                assert!((b.value(u) - p).abs() <= 1e-9 * p.abs().max(1.0), "{p}");
                let h = 1e-6;
                let fd = (b.value(u + h) - b.value(u - h)) / (2.0 * h);
                assert!((fd - b.slope(u)).abs() <= 1e-5 * b.slope(u).abs(), "{p}");
            }
            for u in [-800.0, 800.0] {
                let p = b.value(u);
                assert!(p >= b.lo && p <= b.hi);
            }
        }
    }

    #[test]
    fn students_t_quantiles() {
        // Tables: t(0.975; 10) = 2.2281, t(0.975; 30) = 2.0423, t(0.975; 1000) = 1.9623,
        // t(0.99375; 1000) = 2.5022 (Bonferroni for four parameters; scipy.stats.t.ppf).
        for (p, nu, t) in [
            (0.975, 10.0, 2.2281),
            (0.975, 30.0, 2.0423),
            (0.975, 1000.0, 1.9623),
            (0.99375, 1000.0, 2.5022),
        ] {
            assert!(
                (t_quantile(p, nu) - t).abs() < 2e-4,
                "{nu}: {}",
                t_quantile(p, nu)
            );
        }
    }
}
