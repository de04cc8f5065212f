//! Running extrema of quantities along an integration: the largest |f| (or f) over the
//! trajectory so far and when it occurred, and the last time |f| stood at or above a share of
//! its peak (a settling time). Inside a step the extremum is located on the dense output,
//! where the quantity's derivative changes sign; the ends of each step count as they are given
//! (so one-sided limits at an event count on both sides). Knows nothing of the model.

use nalgebra::SVector;

use super::find_root;

/// A watched quantity f = c + a·y + b·y', with f' = a·y' + b·y''.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linear<const N: usize> {
    pub a: SVector<f64, N>,
    pub b: SVector<f64, N>,
    pub c: f64,
}

impl<const N: usize> Linear<N> {
    /// The value of component `i` of the state.
    pub fn state(i: usize) -> Self {
        let mut a = SVector::zeros();
        a[i] = 1.0;
        Self {
            a,
            b: SVector::zeros(),
            c: 0.0,
        }
    }
    /// The rate of component `i` of the state (the component of y').
    pub fn rate(i: usize) -> Self {
        let mut b = SVector::zeros();
        b[i] = 1.0;
        Self {
            a: SVector::zeros(),
            b,
            c: 0.0,
        }
    }
    pub fn value(&self, y: &SVector<f64, N>, dy: &SVector<f64, N>) -> f64 {
        self.c + self.a.dot(y) + self.b.dot(dy)
    }
    fn slope(&self, dy: &SVector<f64, N>, ddy: &SVector<f64, N>) -> f64 {
        self.a.dot(dy) + self.b.dot(ddy)
    }
    fn uses_rate(&self) -> bool {
        self.b.iter().any(|&v| v != 0.0)
    }
}

/// What is tracked of a quantity: the largest |f|, or the largest f.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Measure {
    Abs,
    Max,
}

/// The running record of one quantity: its peak, the first time of the peak, and the last
/// time it stood at or above `SETTLING_SHARE` of the peak (as far as known).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Record {
    pub peak: f64,
    pub time: f64,
    pub last_above: f64,
}

/// The share of the peak that defines the settling time (5 %).
pub const SETTLING_SHARE: f64 = 0.05;

/// A point of a trajectory: time, state, and its exact derivative there.
pub struct Point<'a, const N: usize> {
    pub t: f64,
    pub y: &'a SVector<f64, N>,
    pub dy: &'a SVector<f64, N>,
}

/// The dense output of a step: t ↦ (y, y', y'').
pub trait Dense<const N: usize> {
    fn jet(&self, t: f64) -> [SVector<f64, N>; 3];
}

fn measured(m: Measure, f: f64) -> f64 {
    match m {
        Measure::Abs => f.abs(),
        Measure::Max => f,
    }
}

impl Record {
    /// A record starting at one point.
    pub fn start<const N: usize>(w: &Linear<N>, m: Measure, p: &Point<N>) -> Self {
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
    pub fn point<const N: usize>(&mut self, w: &Linear<N>, m: Measure, p: &Point<N>) {
        let v = measured(m, w.value(p.y, p.dy));
        if !v.is_finite() {
            return;
        }
        self.offer(v, p.t);
        if v.abs() >= SETTLING_SHARE * self.peak.abs() {
            self.last_above = p.t;
        }
    }

    /// Takes in the step from `p0` to `p1` (both exact ends) with its dense output. `exact`
    /// gives y' at an interior point from the equations, for a quantity that uses y' and may
    /// set a new peak there; `jets` are the dense output's (y, y', y'') at both ends.
    #[allow(clippy::too_many_arguments)]
    pub fn step<const N: usize>(
        &mut self,
        w: &Linear<N>,
        m: Measure,
        dense: &dyn Dense<N>,
        p0: &Point<N>,
        p1: &Point<N>,
        jets: &[[SVector<f64, N>; 3]; 2],
        exact: &mut dyn FnMut(f64, &SVector<f64, N>) -> SVector<f64, N>,
    ) {
        let f0 = w.value(p0.y, p0.dy);
        let f1 = w.value(p1.y, p1.dy);
        let s0 = w.slope(p0.dy, &jets[0][2]);
        let s1 = w.slope(p1.dy, &jets[1][2]);
        // An interior extremum where the slope changes sign (a maximum of f only, for Max).
        let turns = match m {
            Measure::Abs => (s0 > 0.0 && s1 < 0.0) || (s0 < 0.0 && s1 > 0.0),
            Measure::Max => s0 > 0.0 && s1 < 0.0,
        };
        let mut pieces = [(p0.t, f0), (p1.t, f1), (p1.t, f1)];
        if turns && p1.t > p0.t {
            let slope = |t: f64| {
                let j = dense.jet(t);
                w.slope(&j[1], &j[2])
            };
            let tol = 1e-13 + 4.0 * f64::EPSILON * p1.t.abs();
            let tm = find_root(slope, p0.t, p1.t, s0, s1, tol);
            let j = dense.jet(tm);
            let mut fm = w.value(&j[0], &j[1]);
            if w.uses_rate() && measured(m, fm) > 0.99 * self.peak {
                fm = w.value(&j[0], &exact(tm, &j[0]));
            }
            pieces[1] = (tm, fm);
        }
        for &(t, f) in &pieces {
            self.offer(measured(m, f), t);
        }
        // Settling: the last time |f| is at or above the share of the peak.
        let band = SETTLING_SHARE * self.peak.abs();
        for k in 0..2 {
            let ((ta, fa), (tb, fb)) = (pieces[k], pieces[k + 1]);
            if tb <= ta {
                continue;
            }
            if fb.abs() >= band {
                self.last_above = tb;
            } else if fa.abs() >= band {
                let g = |t: f64| {
                    let j = dense.jet(t);
                    w.value(&j[0], &j[1]).abs() - band
                };
                let tol = 1e-12 + 4.0 * f64::EPSILON * tb.abs();
                // The root on b's side has g < 0: the crossing is the last point at or above
                // the band to within the tolerance.
                let tc = find_root(g, ta, tb, fa.abs() - band, fb.abs() - band, tol);
                self.last_above = self.last_above.max(tc);
            }
        }
    }

    /// Whether the record is a possible one of a run whose records reach `until` (finite, a
    /// non-negative peak of |f|, its times at most `until`).
    pub fn is_valid(&self, m: Measure, until: f64) -> bool {
        let finite = self.peak.is_finite() && self.time.is_finite() && self.last_above.is_finite();
        finite
            && (m == Measure::Max || self.peak >= 0.0)
            && self.time <= until
            && self.last_above <= until
    }
}
