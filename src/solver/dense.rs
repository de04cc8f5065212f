//! The last accepted step of the integrator as its dense output sees it: the step's span, the
//! step size it was computed with, the monomial coefficients of every component, and the
//! integrator's point (state and rate) at its end. [`StepView`] reads it where it lies (in
//! the integrator); [`DenseStep`] is a copy of it, plain data, for a step to be looked at
//! again after the integrator has stepped on (the same arithmetic on the same numbers: the
//! same values to the bit).

use nalgebra::SVector;

use super::extrema::{Along, Dense};
use super::polynomial::TERMS;

/// A step's dense output: the monomial coefficients in s = (t − t_prev)/h_prev of every
/// component (y at the start, then those of s, s², s³, s⁴).
pub(super) type Coefficients<const N: usize> = [SVector<f64, N>; TERMS];

/// One step's dense output and the integrator's point at its end, borrowed.
#[derive(Clone, Copy, Debug)]
pub struct StepView<'a, const N: usize> {
    /// Start and length of the step (a zero length after a restart: no dense output).
    pub(super) t_prev: f64,
    pub(super) h_prev: f64,
    /// The step size the step was computed with (the coefficients of s carry it).
    pub(super) h_used: f64,
    /// The end of the step.
    pub(super) t_end: f64,
    pub(super) d: &'a Coefficients<N>,
    /// The integrator's point: time, state and the equations' rate there.
    pub(super) t: f64,
    pub(super) y: &'a SVector<f64, N>,
    pub(super) f: &'a SVector<f64, N>,
}

impl<'a, const N: usize> StepView<'a, N> {
    /// The interval of the step (where the dense output is valid).
    pub fn last_step(&self) -> (f64, f64) {
        (self.t_prev, self.t_end)
    }
    /// The integrator's point: (t, y, y').
    pub fn point(&self) -> (f64, &SVector<f64, N>, &SVector<f64, N>) {
        (self.t, self.y, self.f)
    }

    /// The dense output at `t` with its first two time derivatives: (y, y', y''). y' is the
    /// step's derivative at its ends (the interpolant is C¹ there).
    pub fn interpolate_jet(&self, t: f64) -> [SVector<f64, N>; 3] {
        if self.h_prev == 0.0 {
            return [self.d[0], *self.f, SVector::zeros()];
        }
        let h = self.h_prev;
        let s = (t - self.t_prev) / h;
        let d = self.d;
        // Horner's rule for the value and its two derivatives together.
        let (mut v, mut v1, mut v2) = (d[4], SVector::zeros(), SVector::zeros());
        for c in d[..4].iter().rev() {
            v2 = v2 * s + 2.0 * v1;
            v1 = v1 * s + v;
            v = v * s + c;
        }
        [v, v1 / h, v2 / (h * h)]
    }

    /// y''(t) of the dense output in the components `only` marks (the others, and all after
    /// a restart, where there is no dense output, are zero).
    pub fn curvature(&self, t: f64, only: &[bool; N]) -> SVector<f64, N> {
        let mut out = SVector::zeros();
        if self.h_prev == 0.0 {
            return out;
        }
        let h = self.h_prev;
        let s = (t - self.t_prev) / h;
        let d = self.d;
        for k in (0..N).filter(|k| only[*k]) {
            // p''(s) = 2 c₂ + 6 c₃ s + 12 c₄ s².
            out[k] = (2.0 * d[2][k] + s * (6.0 * d[3][k] + s * (12.0 * d[4][k]))) / (h * h);
        }
        out
    }

    /// The step's start, length and coefficient rows, if it has a dense output
    /// ([`Dense::coefficients`]).
    #[inline]
    pub(super) fn rows(&self) -> Option<(f64, f64, &'a Coefficients<N>)> {
        (self.h_prev != 0.0).then_some((self.t_prev, self.h_prev, self.d))
    }

    /// The start of the step: (t, y, y'), y' the equations' (its first stage).
    pub fn step_start(&self) -> (f64, &'a SVector<f64, N>, SVector<f64, N>) {
        if self.h_used == 0.0 {
            return (self.t_prev, &self.d[0], *self.f);
        }
        (self.t_prev, &self.d[0], self.d[1] / self.h_used)
    }
}

impl<const N: usize> Dense<N> for StepView<'_, N> {
    fn jet(&self, t: f64) -> [SVector<f64, N>; 3] {
        self.interpolate_jet(t)
    }

    /// Component k of the dense output's coefficients.
    fn component(&self, k: usize) -> Along {
        match self.rows() {
            Some((t0, h, d)) => Along::component(t0, h, d, k),
            None => Along::constant(self.t, self.d[0][k]),
        }
    }

    fn coefficients(&self) -> Option<(f64, f64, &Coefficients<N>)> {
        self.rows()
    }
}

/// A step's [`StepView`] as plain data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenseStep<const N: usize> {
    t_prev: f64,
    h_prev: f64,
    h_used: f64,
    t_end: f64,
    d: Coefficients<N>,
    t: f64,
    y: SVector<f64, N>,
    f: SVector<f64, N>,
}

impl<const N: usize> Default for DenseStep<N> {
    /// A step of no length at 0, all zeros.
    fn default() -> Self {
        let zero = SVector::zeros();
        Self {
            t_prev: 0.0,
            h_prev: 0.0,
            h_used: 0.0,
            t_end: 0.0,
            d: [zero; TERMS],
            t: 0.0,
            y: zero,
            f: zero,
        }
    }
}

impl<const N: usize> DenseStep<N> {
    /// A step of no length at `t`, the state `y` and its rate `f` there.
    pub fn point(t: f64, y: SVector<f64, N>, f: SVector<f64, N>) -> Self {
        Self {
            t_prev: t,
            t_end: t,
            t,
            y,
            f,
            ..Self::default()
        }
    }

    /// (t, y, y') of a step of no length ([`DenseStep::point`]); of another step, its
    /// point.
    pub fn at(&self) -> (f64, &SVector<f64, N>, &SVector<f64, N>) {
        (self.t, &self.y, &self.f)
    }

    /// Becomes a copy of the step `v` (in place: one copy of its numbers).
    #[inline(always)]
    pub fn copy_from(&mut self, v: &StepView<'_, N>) {
        self.t_prev = v.t_prev;
        self.h_prev = v.h_prev;
        self.h_used = v.h_used;
        self.t_end = v.t_end;
        self.d = *v.d;
        self.t = v.t;
        self.y = *v.y;
        self.f = *v.f;
    }

    pub fn view(&self) -> StepView<'_, N> {
        StepView {
            t_prev: self.t_prev,
            h_prev: self.h_prev,
            h_used: self.h_used,
            t_end: self.t_end,
            d: &self.d,
            t: self.t,
            y: &self.y,
            f: &self.f,
        }
    }
}
