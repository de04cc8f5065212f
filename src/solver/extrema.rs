//! Running extrema of quantities along an integration: the largest |f| (or f) over the
//! trajectory so far and when it occurred, and the last time |f| stood at or above a share of
//! its peak (a settling time). Inside a step the extremum is located on the dense output,
//! where the quantity's derivative changes sign; the ends of each step count as they are given
//! (so one-sided limits at an event count on both sides). Knows nothing of the model.

use nalgebra::SVector;

use super::polynomial::{Poly, TERMS};

/// A watched quantity f = c + a·y + b·y', with f' = a·y' + b·y''.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linear<const N: usize> {
    a: SVector<f64, N>,
    b: SVector<f64, N>,
    c: f64,
    /// The components where a, and then b, is not zero.
    nonzero: [(usize, usize); N],
    na: usize,
    nb: usize,
    /// Most quantities are one component of the state or of its rate.
    shape: Shape,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    State(usize),
    Rate(usize),
    /// c + a·y with at most `SPARSE` components of a not zero (the rest padding: zero
    /// coefficients on component 0).
    Sparse([usize; SPARSE], [f64; SPARSE]),
    General,
}

/// The most components a [`Shape::Sparse`] quantity has.
const SPARSE: usize = 4;

impl<const N: usize> Linear<N> {
    pub fn new(a: SVector<f64, N>, b: SVector<f64, N>, c: f64) -> Self {
        let mut nonzero = [(0, 0); N];
        let (mut na, mut nb) = (0, 0);
        for k in 0..N {
            if a[k] != 0.0 {
                nonzero[na].0 = k;
                na += 1;
            }
            if b[k] != 0.0 {
                nonzero[nb].1 = k;
                nb += 1;
            }
        }
        let (ka, kb) = (nonzero[0].0, nonzero[0].1);
        let shape = match (na, nb) {
            (1, 0) if a[ka] == 1.0 && c == 0.0 => Shape::State(ka),
            (0, 1) if b[kb] == 1.0 && c == 0.0 => Shape::Rate(kb),
            (..=SPARSE, 0) => {
                let (mut idx, mut coef) = ([0; SPARSE], [0.0; SPARSE]);
                for (j, &(k, _)) in nonzero[..na].iter().enumerate() {
                    (idx[j], coef[j]) = (k, a[k]);
                }
                Shape::Sparse(idx, coef)
            }
            _ => Shape::General,
        };
        Self {
            a,
            b,
            c,
            nonzero,
            na,
            nb,
            shape,
        }
    }
    /// The value of component `i` of the state.
    pub fn state(i: usize) -> Self {
        let mut a = SVector::zeros();
        a[i] = 1.0;
        Self::new(a, SVector::zeros(), 0.0)
    }
    /// The rate of component `i` of the state (the component of y').
    pub fn rate(i: usize) -> Self {
        let mut b = SVector::zeros();
        b[i] = 1.0;
        Self::new(SVector::zeros(), b, 0.0)
    }
    #[inline]
    pub fn value(&self, y: &SVector<f64, N>, dy: &SVector<f64, N>) -> f64 {
        match self.shape {
            Shape::State(k) => y[k],
            Shape::Rate(k) => dy[k],
            Shape::Sparse(idx, coef) => self.c + sparse_dot(&idx, &coef, y),
            Shape::General => self.c + self.a.dot(y) + self.b.dot(dy),
        }
    }
    /// (f, f') at a point where the state and its first two rates are `y`, `dy`, `ddy`.
    #[inline]
    pub fn value_slope(
        &self,
        y: &SVector<f64, N>,
        dy: &SVector<f64, N>,
        ddy: &SVector<f64, N>,
    ) -> (f64, f64) {
        match self.shape {
            Shape::State(k) => (y[k], dy[k]),
            Shape::Rate(k) => (dy[k], ddy[k]),
            Shape::Sparse(idx, coef) => (
                self.c + sparse_dot(&idx, &coef, y),
                sparse_dot(&idx, &coef, dy),
            ),
            Shape::General => (
                self.c + self.a.dot(y) + self.b.dot(dy),
                self.a.dot(dy) + self.b.dot(ddy),
            ),
        }
    }
    /// The components of y' the quantity uses (those whose y'' its slope needs).
    pub fn rates(&self) -> impl Iterator<Item = usize> + '_ {
        self.nonzero[..self.nb].iter().map(|p| p.1)
    }
    pub fn uses_rate(&self) -> bool {
        self.nb > 0
    }

    /// Bounds (lower, upper) of |f| along the step whose components spread as `s`: the
    /// value at its start, less and plus how far the components it uses can move (with a
    /// margin for the rounding of both, a few ulps of their sum); a lower bound below zero
    /// says nothing. Coarser than the bounds of the quantity's own polynomial, and free of
    /// making it.
    #[inline(always)]
    pub fn spread_bounds(&self, s: &Spread<N>) -> (f64, f64) {
        let (v, var) = match self.shape {
            Shape::State(k) => (s.start[k], s.var[k]),
            Shape::Rate(k) => (s.rate_start[k], s.rate_var[k]),
            Shape::Sparse(idx, coef) => {
                let v = self.c + sparse_dot(&idx, &coef, &s.start);
                let var = (coef[0].abs() * s.var[idx[0]] + coef[1].abs() * s.var[idx[1]])
                    + (coef[2].abs() * s.var[idx[2]] + coef[3].abs() * s.var[idx[3]]);
                (v, var)
            }
            Shape::General => {
                let (mut v, mut var) = (self.c, 0.0);
                for k in 0..N {
                    v += self.a[k] * s.start[k] + self.b[k] * s.rate_start[k];
                    var += self.a[k].abs() * s.var[k] + self.b[k].abs() * s.rate_var[k];
                }
                (v, var)
            }
        };
        let margin = 16.0 * f64::EPSILON * (v.abs() + var) + f64::MIN_POSITIVE;
        (v.abs() - var - margin, v.abs() + var + margin)
    }

    /// The quantity along a step of `dense` (alone: each component it uses made for it).
    pub fn along_on(&self, dense: &dyn Dense<N>) -> Along {
        self.along_with(|k| dense.component(k))
    }

    /// The quantity along a step whose components have the monomial coefficients `d`
    /// ([`Dense::coefficients`]): [`Linear::along_on`] read from the rows, the same numbers.
    #[inline(always)]
    pub fn along_coefficients(&self, t0: f64, h: f64, d: &[SVector<f64, N>; TERMS]) -> Along {
        self.along_with(|k| Along::component(t0, h, d, k))
    }

    /// The quantity along a step from `component(k)`, component k of the state along it.
    #[inline(always)]
    fn along_with(&self, mut component: impl FnMut(usize) -> Along) -> Along {
        match self.shape {
            Shape::State(k) => return component(k),
            Shape::Rate(k) => {
                let c = component(k);
                let mut p = Poly::default();
                p.add_scaled(1.0 / c.h, &c.poly.derivative());
                return Along { poly: p, ..c };
            }
            Shape::Sparse(..) | Shape::General => {}
        }
        let mut p = Poly::default();
        p.0[0] = self.c;
        let (mut t0, mut h) = (0.0, 1.0);
        for &(k, _) in &self.nonzero[..self.na] {
            let c = component(k);
            p.add_scaled(self.a[k], &c.poly);
            (t0, h) = (c.t0, c.h);
        }
        for &(_, k) in &self.nonzero[..self.nb] {
            let c = component(k);
            p.add_scaled(self.b[k] / c.h, &c.poly.derivative());
            (t0, h) = (c.t0, c.h);
        }
        Along { t0, h, poly: p }
    }
}

/// How far each component of the state, and of its rate, can move along one step: from the
/// step's monomial coefficients d (component k is Σ_j d[j][k] s^j for s in [0, 1]), its
/// value at the start and Σ_{j≥1} |d[j][k]|, a bound of |y_k(s) − y_k(0)| on the step;
/// for the rate (Σ_j j d[j][k] s^(j−1) / h) the same. A quantity's bounds from these
/// ([`Linear::spread_bounds`]) need no polynomial of its own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread<const N: usize> {
    start: [f64; N],
    var: [f64; N],
    rate_start: [f64; N],
    rate_var: [f64; N],
}

impl<const N: usize> Spread<N> {
    /// The spread of the step of length `h` whose coefficient rows are `d`.
    #[inline(always)]
    pub fn of(h: f64, d: &[SVector<f64, N>; TERMS]) -> Self {
        let per_h = 1.0 / h;
        // Row by row (each a vector over the components), in the order of the sums per
        // component: (|c1| + |c2|) + (|c3| + |c4|) and (2|c2| + 3|c3| + 4|c4|) / h.
        let a = d.map(|row| row.abs());
        let var = (a[1] + a[2]) + (a[3] + a[4]);
        let rate_var = (a[2] * 2.0 + a[3] * 3.0 + a[4] * 4.0) * per_h;
        let rate_start = d[1] * per_h;
        Self {
            start: d[0].into(),
            var: var.into(),
            rate_start: rate_start.into(),
            rate_var: rate_var.into(),
        }
    }
}

/// Σ coef_j · y[idx_j] (y a state, or an array by component).
#[inline(always)]
fn sparse_dot(
    idx: &[usize; SPARSE],
    coef: &[f64; SPARSE],
    y: &impl std::ops::Index<usize, Output = f64>,
) -> f64 {
    (coef[0] * y[idx[0]] + coef[1] * y[idx[1]]) + (coef[2] * y[idx[2]] + coef[3] * y[idx[3]])
}

/// What is tracked of a quantity: the largest |f|, or the largest f.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    Abs,
    Max,
}

/// What a record keeps of its quantity: the peak by `measure` and its time, and, if
/// `settling`, the settling time (otherwise `last_above` stays at the record's start and no
/// crossing of the band is located).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Track {
    pub measure: Measure,
    pub settling: bool,
}

/// The running record of one quantity: its peak, the first time of the peak, and the last
/// time it stood at or above `SETTLING_SHARE` of the peak (as far as known; the record's
/// start where its [`Track`] does not ask for the settling).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Record {
    pub peak: f64,
    pub time: f64,
    pub last_above: f64,
}

/// The figures of a record, as outputs carry them, in the order of [`Record::figures`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Figure {
    /// The peak.
    Peak = 0,
    /// The first time of the peak.
    PeakTime = 1,
    /// The settling time.
    Settle = 2,
}

impl Record {
    /// The record's figures, each at its place `Figure as usize`.
    pub fn figures(&self) -> [f64; 3] {
        let mut out = [0.0; 3];
        out[Figure::Peak as usize] = self.peak;
        out[Figure::PeakTime as usize] = self.time;
        out[Figure::Settle as usize] = self.last_above;
        out
    }
}

/// The share of the peak that defines the settling time (5 %).
pub const SETTLING_SHARE: f64 = 0.05;

/// A point of a trajectory: time, state, and its exact derivative there.
pub struct Point<'a, const N: usize> {
    pub t: f64,
    pub y: &'a SVector<f64, N>,
    pub dy: &'a SVector<f64, N>,
}

/// A watched quantity along one step's dense output: f(t) = p((t − t0) / h).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Along {
    pub t0: f64,
    pub h: f64,
    pub poly: Poly,
}

impl Along {
    /// Component k of the state along a step from `t0` of length `h` whose components have
    /// the monomial coefficients `d` ([`Dense::coefficients`]).
    #[inline(always)]
    pub fn component<const N: usize>(
        t0: f64,
        h: f64,
        d: &[SVector<f64, N>; TERMS],
        k: usize,
    ) -> Self {
        Self {
            t0,
            h,
            poly: Poly(std::array::from_fn(|j| d[j][k])),
        }
    }

    /// A quantity that stays at `value` (h is 1 so that nothing divides by zero).
    pub fn constant(t0: f64, value: f64) -> Self {
        let mut poly = Poly::default();
        poly.0[0] = value;
        Self { t0, h: 1.0, poly }
    }
    pub fn value(&self, t: f64) -> f64 {
        self.poly.value((t - self.t0) / self.h)
    }
    pub fn slope(&self, t: f64) -> f64 {
        self.poly.slope((t - self.t0) / self.h) / self.h
    }
    /// (f(t), f'(t)) together, by one pass of Horner's rule (the slope to rounding that of
    /// [`Along::slope`]).
    #[inline(always)]
    pub fn value_slope(&self, t: f64) -> (f64, f64) {
        let s = (t - self.t0) / self.h;
        let c = &self.poly.0;
        let (mut v, mut d) = (c[TERMS - 1], 0.0);
        for c in c[..TERMS - 1].iter().rev() {
            d = d * s + v;
            v = v * s + c;
        }
        (v, d / self.h)
    }
    /// The root between `ta` and `tb`, to within `tol`, of a polynomial `p` in the step's
    /// variable (see [`Poly::root`]).
    pub fn root(&self, p: &Poly, ta: f64, tb: f64, tol: f64) -> f64 {
        let s = p.root(
            (ta - self.t0) / self.h,
            (tb - self.t0) / self.h,
            tol / self.h,
        );
        self.t0 + self.h * s
    }
}

/// Roots located on one quantity's polynomial along one step, for reads at several points
/// inside the step: a turn or a crossing located by one read (to its tolerance) is the root
/// of every later stretch from the same start that contains it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Roots {
    /// (start of the stretch, turn).
    turn: Option<(f64, f64)>,
    /// (start of the piece, band, crossing).
    crossing: Option<(f64, f64, f64)>,
}

/// What a stretch knows of its quantity along the step: its polynomial, if made already, and
/// the roots located on it before (reads inside one step).
#[derive(Debug, Default)]
pub struct Known<'a> {
    pub along: Option<&'a Along>,
    pub roots: Option<&'a mut Roots>,
}

impl Known<'_> {
    /// The turn in the stretch from `from` to `to`: the one a stretch from `from` located
    /// before, if it lies inside this one, else `locate()`.
    fn turn(&mut self, from: f64, to: f64, locate: impl FnOnce() -> f64) -> f64 {
        let Some(roots) = self.roots.as_deref_mut() else {
            return locate();
        };
        match roots.turn {
            Some((a, tm)) if a == from && tm < to => tm,
            _ => {
                let tm = locate();
                roots.turn = Some((from, tm));
                tm
            }
        }
    }

    /// The crossing of `band` on the piece from `from` to `to` (see [`Known::turn`]).
    fn crossing(&mut self, from: f64, to: f64, band: f64, locate: impl FnOnce() -> f64) -> f64 {
        let Some(roots) = self.roots.as_deref_mut() else {
            return locate();
        };
        match roots.crossing {
            Some((a, b, tc)) if a == from && b == band && tc <= to => tc,
            _ => {
                let tc = locate();
                roots.crossing = Some((from, band, tc));
                tc
            }
        }
    }
}

/// The dense output of a step: t ↦ (y, y', y''), and the state's components along it as
/// polynomials (so that a watched quantity is one polynomial along the step, whose extrema and
/// crossings cost a few operations per trial point, not an interpolation).
pub trait Dense<const N: usize> {
    fn jet(&self, t: f64) -> [SVector<f64, N>; 3];
    /// Component k of the state along the step.
    fn component(&self, k: usize) -> Along;
    /// The step's start and length and the monomial coefficients of its components (the
    /// coefficient of s^j of component k at `[j][k]`), where it has a dense output: what
    /// [`Dense::component`] reads (None where it gives constants, after a restart).
    fn coefficients(&self) -> Option<(f64, f64, &[SVector<f64, N>; TERMS])> {
        None
    }
}

fn measured(m: Track, f: f64) -> f64 {
    match m.measure {
        Measure::Abs => f.abs(),
        Measure::Max => f,
    }
}

impl Record {
    /// A record starting at one point.
    pub fn start<const N: usize>(w: &Linear<N>, m: Track, p: &Point<N>) -> Self {
        Self {
            peak: measured(m, w.value(p.y, p.dy)),
            time: p.t,
            last_above: p.t,
        }
    }

    fn offer(&mut self, value: f64, t: f64) {
        if value > self.peak {
            self.peak = value;
            self.time = t;
        }
    }

    /// Takes in a point on its own (an event's one-sided limit, a Model Exchange step).
    pub fn point<const N: usize>(&mut self, w: &Linear<N>, m: Track, p: &Point<N>) {
        let v = measured(m, w.value(p.y, p.dy));
        if !v.is_finite() {
            return;
        }
        self.offer(v, p.t);
        if m.settling && v.abs() >= SETTLING_SHARE * self.peak.abs() {
            self.last_above = p.t;
        }
    }

    /// Takes in a stretch of a step: the quantity's value and slope at both ends, `ends`
    /// (t, f, f'), as they count there (one-sided limits at an event); `dense` the step's
    /// dense output, on which the quantity is made (from the state's components) if an
    /// extremum or a crossing is to be located, unless `known` already holds it. `exact`
    /// gives y' at an interior point from the equations, for a quantity that uses y' and may
    /// set a new peak there.
    #[inline(always)] // the quick path, inside the watch's loop over the quantities
    pub fn step<const N: usize>(
        &mut self,
        w: &Linear<N>,
        m: Track,
        ends: [(f64, f64, f64); 2],
        dense: &dyn Dense<N>,
        known: Known<'_>,
        exact: &mut dyn FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
    ) {
        let [(t0, f0, s0), (t1, f1, s1)] = ends;
        // An interior extremum where the slope changes sign (a maximum of f only, for Max).
        let turns = match m.measure {
            Measure::Abs => (s0 > 0.0 && s1 < 0.0) || (s0 < 0.0 && s1 > 0.0),
            Measure::Max => s0 > 0.0 && s1 < 0.0,
        };
        if turns && t1 > t0 {
            return self.turning(w, m, ends, dense, known, exact);
        }
        // The ends are the stretch's extremes: the common case, with nothing to locate
        // unless |f| falls into the band.
        self.offer(measured(m, f0), t0);
        self.offer(measured(m, f1), t1);
        if m.settling {
            let band = SETTLING_SHARE * self.peak.abs();
            self.settle(w, band, (t0, f0), (t1, f1), &mut { known }, dense);
        }
    }

    /// A stretch with a turn inside: located where it can change the records.
    #[inline(never)]
    fn turning<const N: usize>(
        &mut self,
        w: &Linear<N>,
        m: Track,
        ends: [(f64, f64, f64); 2],
        dense: &dyn Dense<N>,
        known: Known<'_>,
        exact: &mut dyn FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
    ) {
        // The turn is located on the quantity's polynomial, whose slope changes sign there.
        let [(t0, f0, _), (t1, f1, _)] = ends;
        let f = known.along.copied().unwrap_or_else(|| w.along_on(dense));
        let mut known = Known {
            along: Some(&f),
            roots: known.roots,
        };
        let mut pieces = [(t0, f0), (t1, f1), (t1, f1)];
        // As if there were no turn where the records come out the same.
        if self.turn_matters(m, &f, f0, f1) {
            let tol = 1e-13 + 4.0 * f64::EPSILON * t1.abs();
            let tm = known.turn(t0, t1, || f.root(&f.poly.derivative(), t0, t1, tol));
            let mut fm = f.value(tm);
            if w.uses_rate() && measured(m, fm) > 0.99 * self.peak {
                let y = dense.jet(tm)[0];
                fm = w.value(&y, &exact(tm, &y));
            }
            pieces[1] = (tm, fm);
        }
        for &(t, f) in &pieces {
            self.offer(measured(m, f), t);
        }
        if m.settling {
            let band = SETTLING_SHARE * self.peak.abs();
            self.settle(w, band, pieces[0], pieces[1], &mut known, dense);
            self.settle(w, band, pieces[1], pieces[2], &mut known, dense);
        }
    }

    /// Whether a turn inside a step, between values `f0` and `f1` at its ends, can change the
    /// records. The turn's value is at most the bound of |f| on the step: at most 0.99 of
    /// the peak, it neither sets a new peak nor calls for the exact rate there, and the
    /// settling (if tracked) depends on it only if |f1| lies inside the band and the bound
    /// does not. (The coarse bound Σ |c_j| first, which settles most turns; the Bernstein
    /// one where it does not.)
    fn turn_matters(&self, m: Track, f: &Along, f0: f64, f1: f64) -> bool {
        let peak = self.peak.max(measured(m, f0)).max(measured(m, f1));
        let band = SETTLING_SHARE * peak.abs();
        let settled = |bound: f64| !m.settling || f1.abs() >= band || bound < band;
        let matters = |bound: f64| !(bound <= 0.99 * self.peak && settled(bound));
        matters(f.poly.coarse_bound()) && matters(f.poly.bound())
    }

    /// Settling on one monotone piece from a to b: the last time |f| is at or above `band`
    /// (the share of the peak).
    #[inline]
    fn settle<const N: usize>(
        &mut self,
        w: &Linear<N>,
        band: f64,
        (ta, fa): (f64, f64),
        (tb, fb): (f64, f64),
        known: &mut Known<'_>,
        dense: &dyn Dense<N>,
    ) {
        if tb <= ta {
            return;
        }
        if fb.abs() >= band {
            self.last_above = tb;
        } else if fa.abs() >= band {
            self.cross(w, band, (ta, fa), tb, known, dense);
        }
    }

    /// |f| falls into the band between a and b: the crossing, located on the step.
    #[inline]
    fn cross<const N: usize>(
        &mut self,
        w: &Linear<N>,
        band: f64,
        (ta, fa): (f64, f64),
        tb: f64,
        known: &mut Known<'_>,
        dense: &dyn Dense<N>,
    ) {
        let f = known.along.copied().unwrap_or_else(|| w.along_on(dense));
        // |f| = ±f up to the crossing, where ±f − band changes sign once (f is monotone
        // here).
        let g = fa.signum() * f.poly - band;
        let tol = 1e-12 + 4.0 * f64::EPSILON * tb.abs();
        // The root on b's side has g < 0: the crossing is the last point at or above the
        // band to within the tolerance.
        let tc = known.crossing(ta, tb, band, || f.root(&g, ta, tb, tol));
        self.last_above = self.last_above.max(tc);
    }

    /// Whether the record is a possible one of a run whose records reach `until` (finite, a
    /// non-negative peak of |f|, its times at most `until`).
    pub fn is_valid(&self, m: Track, until: f64) -> bool {
        let finite = self.peak.is_finite() && self.time.is_finite() && self.last_above.is_finite();
        finite
            && (m.measure == Measure::Max || self.peak >= 0.0)
            && self.time <= until
            && self.last_above <= until
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The spread bounds hold |f| along a step for every shape of quantity (a component,
    /// a component's rate, a sparse and a general combination with a constant): at 2001
    /// points s of [0, 1] its value on its own polynomial (Horner's rule) lies between
    /// them, on 200 steps of random coefficient rows whose terms range over ten orders of
    /// magnitude. And they are the polynomial's Σ |c_j| where that is the same sum (a
    /// component, and its rate), to rounding, so no looser than the coarse bound they
    /// replace. (Fails if a term's spread is left out or a rate's weights j are not applied.)
    #[test]
    fn spread_bounds_hold_the_quantity_along_the_step() {
        const N: usize = 8;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut uniform = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut a = SVector::<f64, N>::zeros();
        let mut b = SVector::<f64, N>::zeros();
        a[1] = -3.0;
        a[4] = 0.5;
        a[6] = 2.0;
        b[2] = 1.5;
        b[7] = -0.25;
        let quantities = [
            Linear::state(3),
            Linear::rate(5),
            Linear::new(a, SVector::zeros(), 4.0),
            Linear::new(a, b, -1.0),
        ];
        for _ in 0..200 {
            let h = 1e-3 + 0.05 * uniform();
            let d: [SVector<f64, N>; TERMS] = std::array::from_fn(|_| {
                SVector::from_fn(|_, _| (uniform() - 0.5) * 10f64.powf(10.0 * uniform() - 5.0))
            });
            let spread = Spread::of(h, &d);
            for q in &quantities {
                let (lo, hi) = q.spread_bounds(&spread);
                let along = q.along_coefficients(0.2, h, &d);
                for i in 0..=2000 {
                    let v = along.poly.value(i as f64 / 2000.0).abs();
                    assert!(lo <= v && v <= hi, "{lo} <= {v} <= {hi} for {q:?}");
                }
                if matches!(q.shape, Shape::State(_) | Shape::Rate(_)) {
                    let sum = along.poly.coarse_bound();
                    assert!((hi - sum).abs() <= 1e-12 * sum, "{hi} vs {sum}");
                }
            }
        }
    }

    /// One pass of Horner's rule gives f and f' of a quantity along a step: those of its
    /// polynomial in factored form, p(s) = (s − 1)(s + 2)(s − 1/2)(s + 3) with s = (t − t0)/h,
    /// and of the derivative by the product rule, to 1e-12 of their size (s comes back from t
    /// to within a few ulps of t/h, and the derivative's terms cancel to a tenth of their size).
    #[test]
    fn value_and_slope_together_are_the_factored_forms() {
        let roots = [1.0, -2.0, 0.5, -3.0];
        let p = (Poly::S - roots[0]) * (Poly::S - roots[1]) * (Poly::S - roots[2]);
        let p = p * (Poly::S - roots[3]);
        let along = Along {
            t0: 0.3,
            h: 0.02,
            poly: p,
        };
        for i in 0..=20 {
            let s = -0.5 + 0.1 * i as f64;
            let t = along.t0 + along.h * s;
            let value: f64 = roots.iter().map(|r| s - r).product();
            let slope: f64 = (0..4)
                .map(|j| {
                    roots
                        .iter()
                        .enumerate()
                        .filter(|(k, _)| *k != j)
                        .map(|(_, r)| s - r)
                        .product::<f64>()
                })
                .sum::<f64>()
                / along.h;
            let (v, d) = along.value_slope(t);
            assert!(
                (v - value).abs() <= 1e-12 * (1.0 + value.abs()),
                "s = {s}: {v} vs {value}"
            );
            assert!(
                (d - slope).abs() <= 1e-12 * (1.0 + slope.abs()),
                "s = {s}: {d} vs {slope}"
            );
        }
    }
}
