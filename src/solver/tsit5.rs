//! Tsitouras 5(4) with FSAL, PI step-size control and its 4th-order dense output
//! (Ch. Tsitouras, Runge-Kutta pairs of order 5(4) satisfying only the first column
//! simplifying assumption, Comput. Math. Appl. 62 (2011) 770-775; step control after Hairer,
//! Nørsett, Wanner, Solving ODEs I, II.4). No heap allocation.
#![allow(clippy::excessive_precision)] // the coefficients as published

use nalgebra::SVector;

use super::dense::{Coefficients, StepView};
use super::polynomial::TERMS;
use super::{OdeSystem, SolverError, Stats, Tolerances, MAX_REJECTIONS};

/// One trial step: the new state, the stages k2..k7, and the error estimate.
struct Trial<const N: usize> {
    y_new: SVector<f64, N>,
    /// y_new − y as the stages give it, h Σ bᵢ kᵢ.
    delta: SVector<f64, N>,
    k: [SVector<f64, N>; 6],
    e: SVector<f64, N>,
}

/// Everything an integrator's future depends on, as plain numbers: its tolerance, the last
/// accepted step (start, state there, step size, end; a zero step size after a restart),
/// the proposed next step size and the controller's memory. `Tsit5::replay` rebuilds the
/// integrator from it; the stages and the dense output are never stored, they follow.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepRecord<const N: usize> {
    pub rtol: f64,
    pub t_prev: f64,
    pub y_prev: SVector<f64, N>,
    pub h_used: f64,
    pub t_new: f64,
    pub h_next: f64,
    pub err_old: f64,
    pub stats: Stats,
}

// The tableau: nodes, the lower rows of A (the first column follows from the row sums),
// the weights b, and the error weights b - b̂ (k7 is the FSAL stage f(t + h, y_new)).
const C2: f64 = 0.161;
const C3: f64 = 0.327;
const C4: f64 = 0.9;
const C5: f64 = 0.9800255409045097;
const A32: f64 = 0.3354806554923570;
const A42: f64 = -6.359448489975075;
const A43: f64 = 4.362295432869581;
const A52: f64 = -11.74888356406283;
const A53: f64 = 7.495539342889836;
const A54: f64 = -0.09249506636175525;
const A62: f64 = -12.92096931784711;
const A63: f64 = 8.159367898576159;
const A64: f64 = -0.07158497328140100;
const A65: f64 = -0.02826905039406838;
const A31: f64 = C3 - A32;
const A41: f64 = C4 - A42 - A43;
const A51: f64 = C5 - A52 - A53 - A54;
const A61: f64 = 1.0 - A62 - A63 - A64 - A65;
const B1: f64 = 0.09646076681806523;
const B2: f64 = 0.01;
const B3: f64 = 0.4798896504144996;
const B4: f64 = 1.379008574103742;
const B5: f64 = -3.290069515436081;
const B6: f64 = 2.324710524099774;
const E1: f64 = 0.001780011052226;
const E2: f64 = 0.000816434459657;
const E3: f64 = -0.007880878010262;
const E4: f64 = 0.144711007173263;
const E5: f64 = -0.582357165452555;
const E6: f64 = 0.458082105929187;
const E7: f64 = -1.0 / 66.0;

/// Whether every component of `a` and `b` is a finite number: v − v is 0 for a finite v and
/// NaN otherwise, so the sum of them all is 0 exactly when all are (a few vector operations,
/// where a test of each takes a compare and a branch).
#[allow(clippy::eq_op)] // the point: NaN for inf and NaN, 0 for every finite number
fn all_finite<const N: usize>(a: &SVector<f64, N>, b: &SVector<f64, N>) -> bool {
    ((a - a) + (b - b)).sum() == 0.0
}

/// The dense output of a step from `t_prev` of length `h_prev` (none if 0) at `t`, by
/// Horner's rule (as [`Poly::value`], component by component).
#[inline(never)]
fn interpolate_on<const N: usize>(
    t_prev: f64,
    h_prev: f64,
    d: &Coefficients<N>,
    t: f64,
) -> SVector<f64, N> {
    if h_prev == 0.0 {
        return d[0];
    }
    let s = (t - t_prev) / h_prev;
    d[..TERMS - 1]
        .iter()
        .rev()
        .fold(d[TERMS - 1], |acc, c| acc * s + c)
}

/// The leading (s⁴) coefficients of the dense-output weights wᵢ(s) of the paper (each
/// weight's factor, its other factors monic; the weights themselves, the oracle, are in the
/// unit tests below).
const LEADING: [f64; 7] = [
    -1.0530884977290216,
    0.1017,
    2.490627285651252793,
    -16.54810288924490272,
    47.37952196281928122,
    -34.87065786149660974,
    2.5,
];

/// The coefficients of the dense output of a step of size h from y with stages k_1..k_7
/// (k_7 the rate at its end) and increment δ = h Σ bᵢ kᵢ: y(s) = y + h Σᵢ kᵢ wᵢ(s), a quartic
/// that takes y and h y' of the step's ends there (wᵢ(1) = bᵢ, and wᵢ'(0), wᵢ'(1) pick the
/// first and the last stage). In Hermite form: the cubic through the ends' values and
/// slopes plus c s²(1 − s)², c = h Σᵢ kᵢ wᵢ₄ its leading coefficient; δ from the stages (as
/// precise as they are, where y_end − y would carry an ulp of y into every slope). The same
/// polynomial as the weights form to rounding (tests in this file and tests/solver.rs).
fn coefficients<const N: usize>(
    y: &SVector<f64, N>,
    h: f64,
    k: [&SVector<f64, N>; 7],
    delta: &SVector<f64, N>,
) -> Coefficients<N> {
    let [l1, l2, l3, l4, l5, l6, l7] = LEADING;
    let c = h * (l1 * k[0] + l2 * k[1] + l3 * k[2] + l4 * k[3] + l5 * k[4] + l6 * k[5] + l7 * k[6]);
    let (s0, s1, delta) = (h * k[0], h * k[6], *delta);
    [
        *y,
        s0,
        3.0 * delta - 2.0 * s0 - s1 + c,
        s0 + s1 - 2.0 * delta - 2.0 * c,
        c,
    ]
}

/// The PI step-size controller's constants (Hairer's defaults), public so that a trial of
/// another pair steps under the same controller (`examples/pair_trial.rs`).
pub mod controller {
    pub const SAFETY: f64 = 0.9;
    pub const FAC_MIN: f64 = 0.2;
    pub const FAC_MAX: f64 = 10.0;
    pub const BETA: f64 = 0.04;
    /// The controller's memory after a restart, and its floor.
    pub const ERR_OLD_START: f64 = 1e-4;
}
use controller::{BETA, ERR_OLD_START, FAC_MAX, FAC_MIN, SAFETY};
/// The error's exponent for a pair whose error estimate is of order 5.
const EXPO: f64 = 0.2 - BETA * 0.75;

/// ln x in single precision, for the controller: a step size needs no more digits than
/// that (the factor is clamped and scaled by SAFETY anyway), and logf and expf take 63
/// instructions where log and exp took 102. The memory's logarithm is always this one (also
/// when set from a checkpoint), so a restored integration steps as the one it was saved
/// from.
fn ln_coarse(x: f64) -> f64 {
    f64::from((x as f32).ln())
}

/// eˣ in single precision ([`ln_coarse`]).
fn exp_coarse(x: f64) -> f64 {
    f64::from((x as f32).exp())
}

/// The integrator's whole state, plain data: copying it copies the integration.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tsit5<const N: usize> {
    tol: Tolerances,
    t: f64,
    y: SVector<f64, N>,
    /// y'(t), reused as the first stage of the next step (FSAL).
    f: SVector<f64, N>,
    /// Whether y and y' are finite numbers (checked where they are set).
    start_finite: bool,
    /// Proposed size of the next step.
    h: f64,
    /// Start and length of the last accepted step (its dense output in `dense`).
    t_prev: f64,
    h_prev: f64,
    /// The step size the last step was computed with (h_prev is its end minus its start,
    /// which can differ from it in the last bit).
    h_used: f64,
    /// The end of the last accepted step (its start after a restart).
    t_end: f64,
    /// Two buffers: `cur` holds the last step's; the other the step before (when kept).
    dense: [Coefficients<N>; 2],
    cur: usize,
    /// The controller's memory, and its logarithm (kept with it: one logarithm a step).
    err_old: f64,
    ln_err_old: f64,
    /// The step before the last (its start and length; its dense output in the buffer that
    /// is not `cur`), kept by the next accepted step when asked to (`keep_previous`): for a
    /// point inside it whose state was left to its dense output.
    #[serde(skip)]
    kept: Option<(f64, f64)>,
    #[serde(skip)]
    keep_next: bool,
    /// The largest step allowed.
    h_max: f64,
    /// Per-component scale of the absolute tolerance (the components' nominal magnitudes).
    scale: SVector<f64, N>,
    stats: Stats,
}

impl<const N: usize> Tsit5<N> {
    /// An integrator at (t, y); `restart` must be called before stepping.
    pub fn new(tol: Tolerances, t: f64, y: SVector<f64, N>) -> Self {
        Self {
            tol,
            t,
            y,
            f: SVector::zeros(),
            start_finite: y.iter().all(|v| v.is_finite()),
            h: 0.0,
            t_prev: t,
            h_prev: 0.0,
            h_used: 0.0,
            t_end: t,
            dense: [Self::at_rest(y); 2],
            cur: 0,
            err_old: ERR_OLD_START,
            ln_err_old: ln_coarse(ERR_OLD_START),
            kept: None,
            keep_next: false,
            h_max: f64::INFINITY,
            scale: SVector::repeat(1.0),
            stats: Stats::default(),
        }
    }

    /// Scales the absolute tolerance per component: component i is measured against
    /// atol·scale[i] + rtol·|y_i|.
    pub fn set_scale(&mut self, scale: SVector<f64, N>) {
        self.scale = scale;
    }

    /// Caps the step size (e.g. inside the stability region of the stiffest mode).
    pub fn set_max_step(&mut self, h_max: f64) {
        if h_max > 0.0 {
            self.h_max = h_max;
            self.h = self.h.min(h_max);
        }
    }

    pub fn t(&self) -> f64 {
        self.t
    }
    pub fn y(&self) -> &SVector<f64, N> {
        &self.y
    }
    pub fn stats(&self) -> Stats {
        self.stats
    }
    pub fn tolerances(&self) -> Tolerances {
        self.tol
    }
    /// The interval of the last accepted step (the range where `interpolate` is valid).
    pub fn last_step(&self) -> (f64, f64) {
        (self.t_prev, self.t_end)
    }

    /// Starts afresh at (t, y), e.g. after an event changed the equations: evaluates y'
    /// and chooses the first step size (Hairer's starting-step heuristic).
    pub fn restart<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: SVector<f64, N>) {
        self.start_at(sys, t, y);
        self.h = self.initial_step(sys).min(self.h_max);
    }

    /// Starts again at (t, y) like `restart`, but keeps the step size reached so far (for a
    /// change of the forcing that leaves the dynamics' time scales alone).
    pub fn resume<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: SVector<f64, N>) {
        let h = self.h;
        self.start_at(sys, t, y);
        self.h = if h > 0.0 && h.is_finite() {
            h.min(self.h_max)
        } else {
            self.initial_step(sys).min(self.h_max)
        };
    }

    fn start_at<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: SVector<f64, N>) {
        self.t = t;
        self.y = y;
        self.f = sys.rhs(t, &y);
        self.start_finite = all_finite(&self.y, &self.f);
        self.stats.rhs_evals += 1;
        self.t_prev = t;
        self.h_prev = 0.0;
        self.h_used = 0.0;
        self.t_end = t;
        self.dense[self.cur & 1] = Self::at_rest(y);
        self.set_err_old(ERR_OLD_START);
        (self.kept, self.keep_next) = (None, false);
    }

    /// The dense output of no step, at y.
    fn at_rest(y: SVector<f64, N>) -> Coefficients<N> {
        let mut d = [SVector::zeros(); TERMS];
        d[0] = y;
        d
    }

    fn set_err_old(&mut self, err_old: f64) {
        self.err_old = err_old;
        self.ln_err_old = ln_coarse(err_old);
    }

    fn weight(&self, i: usize, a: f64, b: f64) -> f64 {
        self.tol.atol * self.scale[i] + self.tol.rtol * a.abs().max(b.abs())
    }

    fn initial_step<S: OdeSystem<N>>(&mut self, sys: &S) -> f64 {
        let (mut d0, mut d1) = (0.0, 0.0);
        for i in 0..N {
            let w = self.weight(i, self.y[i], self.y[i]);
            d0 += (self.y[i] / w).powi(2);
            d1 += (self.f[i] / w).powi(2);
        }
        let (d0, d1) = ((d0 / N as f64).sqrt(), (d1 / N as f64).sqrt());
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let y1 = self.y + h0 * self.f;
        let f1 = sys.rhs(self.t + h0, &y1);
        self.stats.rhs_evals += 1;
        let mut d2 = 0.0;
        for i in 0..N {
            d2 += ((f1[i] - self.f[i]) / self.weight(i, self.y[i], self.y[i])).powi(2);
        }
        let d2 = (d2 / N as f64).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        let h = (100.0 * h0).min(h1);
        if h.is_finite() && h > 0.0 {
            h
        } else {
            1e-6
        }
    }

    /// One trial step of size `h` from (t, y) with y'(t) = k1, ending at `t_new`: the new
    /// state, the stages k2..k7 (k7 = f(t_new, y_new)) and the error estimate.
    #[inline]
    fn attempt<S: OdeSystem<N>>(
        sys: &S,
        t: f64,
        y: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        h: f64,
        t_new: f64,
    ) -> Trial<N> {
        let (y, k1) = (*y, *k1);
        let k2 = sys.rhs(t + C2 * h, &(y + h * (C2 * k1)));
        let k3 = sys.rhs(t + C3 * h, &(y + h * (A31 * k1 + A32 * k2)));
        let k4 = sys.rhs(t + C4 * h, &(y + h * (A41 * k1 + A42 * k2 + A43 * k3)));
        let k5 = sys.rhs(
            t + C5 * h,
            &(y + h * (A51 * k1 + A52 * k2 + A53 * k3 + A54 * k4)),
        );
        let k6 = sys.rhs(
            t + h,
            &(y + h * (A61 * k1 + A62 * k2 + A63 * k3 + A64 * k4 + A65 * k5)),
        );
        let delta = h * (B1 * k1 + B2 * k2 + B3 * k3 + B4 * k4 + B5 * k5 + B6 * k6);
        let y_new = y + delta;
        let k7 = sys.rhs(t_new, &y_new);
        let e = h * (E1 * k1 + E2 * k2 + E3 * k3 + E4 * k4 + E5 * k5 + E6 * k6 + E7 * k7);
        Trial {
            y_new,
            delta,
            k: [k2, k3, k4, k5, k6, k7],
            e,
        }
    }

    /// Takes one accepted step, never past `t_stop` (which may be +inf); reaching it lands
    /// on it exactly. The rejection loop ends in a typed error: on step-size underflow, and
    /// after `MAX_REJECTIONS` at the latest.
    pub fn step<S: OdeSystem<N>>(&mut self, sys: &S, t_stop: f64) -> Result<(), SolverError> {
        if t_stop.is_nan() || t_stop < self.t {
            return Err(SolverError::BadTarget {
                t: self.t,
                target: t_stop,
            });
        }
        if !self.start_finite {
            return Err(SolverError::NonFinite { t: self.t });
        }
        if t_stop == self.t {
            return Ok(());
        }
        let (t, y, k1) = (self.t, self.y, self.f);
        let mut non_finite = false;
        for _ in 0..MAX_REJECTIONS {
            let remaining = t_stop - t;
            // A step size that is not a positive number (it can only come from outside)
            // ends here rather than looping.
            if self.h.is_nan() || self.h <= 0.0 {
                return Err(SolverError::StepSizeUnderflow { t, h: self.h });
            }
            let last = self.h >= remaining;
            let h = if last { remaining } else { self.h };
            if h <= 16.0 * f64::EPSILON * t.abs().max(1.0) && !last {
                return Err(if non_finite {
                    SolverError::NonFinite { t }
                } else {
                    SolverError::StepSizeUnderflow { t, h }
                });
            }
            let t_new = if last { t_stop } else { t + h };
            let trial = Self::attempt(sys, t, &y, &k1, h, t_new);
            self.stats.rhs_evals += 6;
            let mut err = 0.0;
            for i in 0..N {
                err += (trial.e[i] / self.weight(i, y[i], trial.y_new[i])).powi(2);
            }
            let err = (err / N as f64).sqrt();
            let k7 = trial.k[5];
            if !err.is_finite() || !all_finite(&trial.y_new, &k7) {
                non_finite = true;
                self.stats.rejected += 1;
                self.h = 0.1 * h;
                continue;
            }
            if err <= 1.0 {
                // err^EXPO / err_old^BETA, as one exponential (err = 0, or below what a
                // single-precision number holds, gives 0, as powf).
                let ln_err = ln_coarse(err);
                let fac = exp_coarse(EXPO * ln_err - BETA * self.ln_err_old) / SAFETY;
                let fac = fac.clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let h_next = h / fac;
                if err >= ERR_OLD_START {
                    // The logarithm of the new memory is the one just taken.
                    (self.err_old, self.ln_err_old) = (err, ln_err);
                } else {
                    self.set_err_old(ERR_OLD_START);
                }
                self.accept(t, y, k1, h, t_new, &trial);
                // After a step shortened to land on t_stop, keep the longer proposal.
                self.h = if last { h_next.max(self.h) } else { h_next }.min(self.h_max);
                self.stats.accepted += 1;
                return Ok(());
            }
            let fac = (exp_coarse(EXPO * ln_coarse(err)) / SAFETY).min(1.0 / FAC_MIN);
            self.h = h / fac;
            self.stats.rejected += 1;
        }
        Err(SolverError::TooManyRejections { t })
    }

    fn accept(
        &mut self,
        t: f64,
        y: SVector<f64, N>,
        k1: SVector<f64, N>,
        h: f64,
        t_new: f64,
        trial: &Trial<N>,
    ) {
        let k = &trial.k;
        if self.keep_next {
            // The last step stays in its buffer; this one goes to the other.
            self.kept = Some((self.t_prev, self.h_prev));
            self.cur ^= 1;
            self.keep_next = false;
        }
        let stages = [&k1, &k[0], &k[1], &k[2], &k[3], &k[4], &k[5]];
        self.dense[self.cur & 1] = coefficients(&y, h, stages, &trial.delta);
        self.t_prev = t;
        self.h_prev = t_new - t;
        self.h_used = h;
        self.t_end = t_new;
        self.t = t_new;
        self.y = trial.y_new;
        self.f = k[5];
        // Both checked finite before the step was accepted.
        self.start_finite = true;
    }

    /// What determines the integrator: enough to rebuild it exactly by `replay`.
    pub fn record(&self) -> StepRecord<N> {
        StepRecord {
            rtol: self.tol.rtol,
            t_prev: self.t_prev,
            y_prev: self.dense[self.cur & 1][0],
            h_used: if self.h_prev == 0.0 { 0.0 } else { self.h_used },
            t_new: self.t_end,
            h_next: self.h,
            err_old: self.err_old,
            stats: self.stats,
        }
    }

    /// Rebuilds an integrator from a record of its last step: the step is taken again from
    /// its start, which reproduces the dense output, the end state and y' there bit for bit
    /// (the arithmetic is that of `step`). `sys` must be the system the step was taken on.
    /// Only the record's numbers are trusted after `check` has accepted them.
    pub fn replay<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        r: &StepRecord<N>,
    ) -> Result<(), SolverError> {
        self.tol = Tolerances::relative(r.rtol);
        self.start_at(sys, r.t_prev, r.y_prev);
        self.stats = r.stats;
        if r.h_used > 0.0 {
            let (t, y, k1) = (self.t, self.y, self.f);
            let trial = Self::attempt(sys, t, &y, &k1, r.h_used, r.t_new);
            if !trial
                .y_new
                .iter()
                .chain(trial.k[5].iter())
                .all(|v| v.is_finite())
            {
                return Err(SolverError::NonFinite { t: r.t_new });
            }
            self.accept(t, y, k1, r.h_used, r.t_new, &trial);
        }
        self.h = r.h_next;
        self.set_err_old(r.err_old);
        Ok(())
    }

    /// The largest step allowed (set by `set_max_step`).
    pub fn max_step(&self) -> f64 {
        self.h_max
    }

    /// Takes one step of exactly `h` without error control (for convergence studies).
    pub fn fixed_step<S: OdeSystem<N>>(&mut self, sys: &S, h: f64) -> Result<(), SolverError> {
        self.h = h;
        let saved = self.tol;
        self.tol = Tolerances {
            rtol: f64::INFINITY,
            atol: f64::INFINITY,
        };
        let r = self.step(sys, self.t + h);
        self.tol = saved;
        r
    }

    /// The dense-output solution at `t` within the last accepted step.
    pub fn interpolate(&self, t: f64) -> SVector<f64, N> {
        interpolate_on(self.t_prev, self.h_prev, &self.dense[self.cur & 1], t)
    }

    /// Asks the next accepted step to keep the dense output of the last one.
    pub fn keep_previous(&mut self) {
        (self.kept, self.keep_next) = (None, true);
    }

    /// The dense-output solution at `t` within the step kept by `keep_previous` (the step
    /// before the last), if one was kept.
    pub fn interpolate_kept(&self, t: f64) -> Option<SVector<f64, N>> {
        let other = &self.dense[(self.cur ^ 1) & 1];
        self.kept
            .map(|(t_prev, h_prev)| interpolate_on(t_prev, h_prev, other, t))
    }

    /// The last accepted step and the integrator's point (its end, or an event inside it).
    #[inline]
    pub fn view(&self) -> StepView<'_, N> {
        StepView {
            t_prev: self.t_prev,
            h_prev: self.h_prev,
            h_used: self.h_used,
            t_end: self.t_end,
            d: &self.dense[self.cur & 1],
            t: self.t,
            y: &self.y,
            f: &self.f,
        }
    }

    /// The last step's dense output at `t` with its first two time derivatives: (y, y', y'')
    /// ([`StepView::interpolate_jet`]).
    pub fn interpolate_jet(&self, t: f64) -> [SVector<f64, N>; 3] {
        self.view().interpolate_jet(t)
    }

    /// y''(t) of the last step's dense output in the components `only` marks
    /// ([`StepView::curvature`]).
    pub fn curvature(&self, t: f64, only: &[bool; N]) -> SVector<f64, N> {
        self.view().curvature(t, only)
    }

    /// The start of the last step: (t, y, y'), y' the equations' (its first stage).
    pub fn step_start(&self) -> (f64, &SVector<f64, N>, SVector<f64, N>) {
        self.view().step_start()
    }

    /// y' at the integrator's current point (the next step's first stage).
    pub fn derivative(&self) -> &SVector<f64, N> {
        &self.f
    }

    /// Moves the integrator to a point inside the last step (an event), to restart from; y'
    /// there is evaluated from `sys` (not counted in the statistics: it is the event's, and a
    /// restored integrator evaluates it again).
    pub fn truncate_at<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: SVector<f64, N>) {
        self.t = t;
        self.y = y;
        self.f = sys.rhs(t, &y);
        self.start_finite = all_finite(&self.y, &self.f);
    }
}

impl<const N: usize> super::extrema::Dense<N> for Tsit5<N> {
    fn jet(&self, t: f64) -> [SVector<f64, N>; 3] {
        self.view().jet(t)
    }

    /// Component k of the dense output's coefficients ([`coefficients`]).
    fn component(&self, k: usize) -> super::extrema::Along {
        self.view().component(k)
    }

    fn coefficients(&self) -> Option<(f64, f64, &super::dense::Coefficients<N>)> {
        self.view().rows()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::polynomial::Poly;
    use std::ops::{Add, Mul, Sub};

    /// The dense-output weights b_i(θ), as in the paper: y(t + θh) = y + h Σ b_i(θ) k_i (the
    /// oracle of the monomial coefficients the solver keeps). Generic over the number type, so
    /// that the same lines expand them as polynomials.
    fn dense_weights<T>(s: T) -> [T; 7]
    where
        T: Copy
            + Mul<Output = T>
            + Sub<f64, Output = T>
            + Add<f64, Output = T>
            + Sub<T, Output = T>,
        f64: Mul<T, Output = T>,
    {
        let s2 = s * s;
        [
            -1.0530884977290216
                * s
                * (s - 1.3299890189751412)
                * (s2 - 1.4364028541716351 * s + 0.7139816917074209),
            0.1017 * s2 * (s2 - 2.1966568338249754 * s + 1.2949852507374631),
            2.490627285651252793 * s2 * (s2 - 2.38535645472061657 * s + 1.57803468208092486),
            -16.54810288924490272 * s2 * (s - 1.21712927295533244) * (s - 0.61620406037800089),
            47.37952196281928122 * s2 * (s - 1.203071208372362603) * (s - 0.658047292653547382),
            -34.87065786149660974 * s2 * (s - 1.2) * (s - 2.0 / 3.0),
            2.5 * s2 * (s - 1.0) * (s - 0.6),
        ]
    }

    /// The step's weights (wᵢ(1) of the dense output; the last stage has none).
    const STEP_WEIGHTS: [f64; 7] = [B1, B2, B3, B4, B5, B6, 0.0];

    /// The leading coefficients are the weights' s⁴ coefficients exactly, and the weights
    /// at s = 1 those of the step.
    #[test]
    fn leading_coefficients_and_step_weights_are_the_weights() {
        let w = dense_weights(Poly::S);
        for i in 0..7 {
            assert_eq!(LEADING[i], w[i].0[4], "w{}", i + 1);
            let off = (w[i].value(1.0) - STEP_WEIGHTS[i]).abs();
            assert!(off <= 1e-13, "w{}(1) is off by {off:e}", i + 1);
        }
    }

    /// y' = 1e-6 cos t on top of y = 1e3: a change over a step far below an ulp of y.
    struct Drift;
    impl OdeSystem<1> for Drift {
        fn rhs(&self, t: f64, _y: &SVector<f64, 1>) -> SVector<f64, 1> {
            SVector::from([1e-6 * t.cos()])
        }
    }

    /// The dense output the solver keeps of each step has the rate of the paper's weights
    /// form of the step's stages (taken again here) to 1e-9 of the rate's amplitude, 1e-6,
    /// inside the step: its increment is the stages', not the difference of the ends'
    /// values (which is off by an ulp of 1e3: 1e-8 of the amplitude and more over these steps).
    /// Its second derivative (`interpolate_jet`, and `curvature` at the ends and inside) is
    /// the weights form's to 1e-8 of its amplitude, 1e-6.
    #[test]
    fn the_kept_dense_output_has_the_rate_of_the_stages() {
        let y0 = SVector::from([1e3]);
        let mut s = Tsit5::new(Tolerances::relative(1e-10), 0.0, y0);
        s.restart(&Drift, 0.0, y0);
        let slopes = dense_weights(Poly::S).map(|w| w.derivative());
        let bends = slopes.map(|w| w.derivative());
        for _ in 0..20 {
            let (t, y, k1) = (s.t, s.y, s.f);
            s.step(&Drift, f64::INFINITY).unwrap();
            let (t0, t1) = s.last_step();
            let trial = Tsit5::attempt(&Drift, t, &y, &k1, s.h_used, t1);
            let k = [
                k1, trial.k[0], trial.k[1], trial.k[2], trial.k[3], trial.k[4], trial.k[5],
            ];
            let h = t1 - t0;
            for i in 0..=10 {
                // y'' in t: h Σ kᵢ wᵢ''(s) / h².
                let frac = i as f64 / 10.0;
                let t = if i == 10 { t1 } else { t0 + h * frac };
                let weights_bend: f64 = k
                    .iter()
                    .zip(&bends)
                    .map(|(k, w)| w.value(frac) * k[0])
                    .sum::<f64>()
                    / h;
                let (jet, bend) = (s.interpolate_jet(t)[2][0], s.curvature(t, &[true])[0]);
                for (what, v) in [("jet", jet), ("curvature", bend)] {
                    assert!(
                        (v - weights_bend).abs() <= 1e-8 * 1e-6,
                        "{what} at {frac} of {t0}..{t1}: {v} vs {weights_bend}"
                    );
                }
            }
            for i in 1..10 {
                let frac = i as f64 / 10.0;
                let weights_rate: f64 = k
                    .iter()
                    .zip(&slopes)
                    .map(|(k, w)| w.value(frac) * k[0])
                    .sum();
                let rate = s.interpolate_jet(t0 + (t1 - t0) * frac)[1][0];
                assert!(
                    (rate - weights_rate).abs() <= 1e-9 * 1e-6,
                    "at {frac} of {t0}..{t1}: {rate} vs {weights_rate}"
                );
            }
        }
    }

    /// The monomial coefficients of a step are its weights form y + h Σ kᵢ wᵢ(s) to rounding,
    /// over s in [0, 1], for stages of random sizes and signs.
    #[test]
    fn coefficients_are_the_weights_form() {
        let mut seed = 3u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for _ in 0..200 {
            let y = SVector::<f64, 3>::from_fn(|_, _| 10.0 * next());
            let k: [SVector<f64, 3>; 7] = std::array::from_fn(|_| SVector::from_fn(|_, _| next()));
            let h = 10f64.powf(-3.0 * next().abs());
            let delta = h * (B1 * k[0] + B2 * k[1] + B3 * k[2] + B4 * k[3] + B5 * k[4] + B6 * k[5]);
            let d = coefficients(&y, h, k.each_ref(), &delta);
            let scale = y.amax() + h * k.iter().map(|k| k.amax()).fold(0.0, f64::max);
            for j in 0..=16 {
                let s = j as f64 / 16.0;
                let w = dense_weights(s);
                let weights_form =
                    y + h * k.iter().zip(w).map(|(k, w)| w * k).sum::<SVector<f64, 3>>();
                let ours = interpolate_on(0.0, 1.0, &d, s);
                assert!(
                    (ours - weights_form).amax() <= 1e-14 * scale,
                    "s = {s}: {ours} vs {weights_form}"
                );
            }
        }
    }

    /// `all_finite` against `f64::is_finite` on every special value in every place.
    #[test]
    fn finiteness_of_two_vectors() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -3.5e300,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ];
        for (i, &x) in specials.iter().enumerate() {
            for k in 0..8 {
                for in_b in [false, true] {
                    let mut a = SVector::<f64, 8>::from_fn(|j, _| specials[(i + j) % 4]);
                    let mut b = SVector::<f64, 8>::repeat(2.0);
                    if in_b {
                        b[k] = x;
                    } else {
                        a[k] = x;
                    }
                    let expected = a.iter().chain(b.iter()).all(|v| v.is_finite());
                    assert_eq!(all_finite(&a, &b), expected, "{x} at {k} (in b: {in_b})");
                }
            }
        }
    }
}
