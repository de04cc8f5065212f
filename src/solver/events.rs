//! Integration to a stop time with event location on the dense output.

use nalgebra::SVector;

use super::{EventFunctions, OdeSystem, SolverError, Tsit5};

/// The crossing direction an event reacts to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// From negative to zero or positive.
    Rising,
    /// From positive to zero or negative.
    Falling,
    Either,
}

impl Direction {
    fn crossed(self, before: f64, after: f64) -> bool {
        match self {
            Direction::Rising => before < 0.0 && after >= 0.0,
            Direction::Falling => before > 0.0 && after <= 0.0,
            Direction::Either => (before < 0.0 && after >= 0.0) || (before > 0.0 && after <= 0.0),
        }
    }
}

/// How an integration ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Outcome {
    /// The stop time was reached exactly.
    Reached,
    /// Event `index` occurred at `t`; the integrator stands there and must be restarted.
    Event { index: usize, t: f64 },
}

/// Finds the root of g in [a, b], where g(a) and g(b) differ in sign, to within `tol`,
/// by the Illinois variant of regula falsi. Returns the end of the final bracket on b's
/// side, so that the sign of g there is the sign of g(b) (the event has happened).
pub fn find_root(mut g: impl FnMut(f64) -> f64, a: f64, b: f64, ga: f64, gb: f64, tol: f64) -> f64 {
    let (mut a, mut b, mut ga, mut gb) = (a, b, ga, gb);
    let mut side = 0i8;
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        let mut m = b - gb * (b - a) / (gb - ga);
        if !(m > a.min(b) && m < a.max(b)) {
            m = 0.5 * (a + b);
        }
        let gm = g(m);
        if gm == 0.0 || (gm < 0.0) == (gb < 0.0) {
            b = m;
            gb = gm;
            if side == 1 {
                ga *= 0.5;
            }
            side = 1;
            if gm == 0.0 {
                break;
            }
        } else {
            a = m;
            ga = gm;
            if side == -1 {
                gb *= 0.5;
            }
            side = -1;
        }
    }
    b
}

impl<const N: usize> Tsit5<N> {
    /// Takes one accepted step (never past `t_hard`) and looks for events in it: `g` holds
    /// the event functions at the step's start and is updated to its end. On an event, the
    /// earliest one located on the interpolant (to about 1e-13 s), the integrator is moved
    /// to it and must be restarted before stepping on; the last step's interpolant stays
    /// valid up to the event.
    pub fn step_events<S, const NE: usize>(
        &mut self,
        sys: &S,
        t_hard: f64,
        g: &mut [f64; NE],
    ) -> Result<Option<(usize, f64)>, SolverError>
    where
        S: OdeSystem<N> + EventFunctions<N, NE>,
    {
        self.step(sys, t_hard)?;
        let g_new = sys.events(self.t(), self.y());
        let first = self.locate_events(sys, g, &g_new);
        *g = g_new;
        if let Some((_, t)) = first {
            let y: SVector<f64, N> = if t == self.t() {
                *self.y()
            } else {
                self.interpolate(t)
            };
            self.truncate_at(sys, t, y);
        }
        Ok(first)
    }

    /// The earliest event in the last step, whose event functions were `g` at its start and
    /// `g_new` at its end, located on the interpolant (to about 1e-13 s).
    pub fn locate_events<S, const NE: usize>(
        &self,
        sys: &S,
        g: &[f64; NE],
        g_new: &[f64; NE],
    ) -> Option<(usize, f64)>
    where
        S: OdeSystem<N> + EventFunctions<N, NE>,
    {
        let dirs = sys.directions();
        let (t0, t1) = self.last_step();
        let mut first: Option<(usize, f64)> = None;
        for i in 0..NE {
            if dirs[i].crossed(g[i], g_new[i]) {
                let tol = 1e-13 + 4.0 * f64::EPSILON * t1.abs();
                let gi = |t: f64| sys.events(t, &self.interpolate(t))[i];
                let tr = find_root(gi, t0, t1, g[i], g_new[i], tol);
                if first.is_none_or(|(_, tf)| tr < tf) {
                    first = Some((i, tr));
                }
            }
        }
        first
    }

    /// Integrates to exactly `t_end`, or until the first event. Call `restart` before the
    /// first call and after every event.
    pub fn integrate<S, const NE: usize>(
        &mut self,
        sys: &S,
        t_end: f64,
    ) -> Result<Outcome, SolverError>
    where
        S: OdeSystem<N> + EventFunctions<N, NE>,
    {
        if !(t_end.is_finite() && t_end >= self.t()) {
            return Err(SolverError::BadTarget {
                t: self.t(),
                target: t_end,
            });
        }
        let mut g = sys.events(self.t(), self.y());
        while self.t() < t_end {
            if let Some((index, t)) = self.step_events(sys, t_end, &mut g)? {
                return Ok(Outcome::Event { index, t });
            }
        }
        Ok(Outcome::Reached)
    }
}
