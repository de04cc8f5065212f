//! Embedded adaptive Runge-Kutta integration with dense output and event location.
//! Generic over a fixed-size state; knows nothing of the model it integrates.

mod dense;
mod events;
pub mod extrema;
pub mod polynomial;
mod tsit5;

pub use dense::{DenseStep, StepView};
pub use events::{find_root, Direction, Outcome};
pub use tsit5::{controller, StepRecord, Tsit5};

/// The most rejections of one step before the solver gives up. Each rejection shrinks the
/// step by at least 5 % (and a non-finite trial by 90 %), so the underflow bound is met
/// long before this in any honest run.
pub const MAX_REJECTIONS: u32 = 10_000;

use nalgebra::SVector;
use std::fmt;

/// A system of ODEs y' = f(t, y).
pub trait OdeSystem<const N: usize> {
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
}

/// Event functions g(t, y); an event is where one of them crosses zero in its direction.
pub trait EventFunctions<const N: usize, const NE: usize> {
    fn events(&self, t: f64, y: &SVector<f64, N>) -> [f64; NE];
    fn directions(&self) -> [Direction; NE];
}

/// Error weights: a component's error is measured against atol + rtol |y|.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
}

impl Tolerances {
    /// The tolerances used for a relative tolerance alone: atol = rtol, to be scaled by each
    /// component's nominal magnitude (see `Tsit5::set_scale`).
    pub fn relative(rtol: f64) -> Self {
        Self {
            rtol,
            atol: rtol * 1.0,
        }
    }
}

/// Work counters.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Stats {
    pub rhs_evals: u64,
    pub accepted: u64,
    pub rejected: u64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SolverError {
    /// The state or its derivative is not finite at time t, and smaller steps do not help.
    NonFinite { t: f64 },
    /// The step size needed fell below what time can resolve at t.
    StepSizeUnderflow { t: f64, h: f64 },
    /// The target time lies before the current time, or is not finite.
    BadTarget { t: f64, target: f64 },
    /// A step was rejected more often than any real problem needs (a bound on the loop).
    TooManyRejections { t: f64 },
    /// An integration needed more steps than the bound set for one call.
    TooManySteps { t: f64, steps: u64 },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::NonFinite { t } => write!(f, "state became non-finite at t = {t}"),
            SolverError::StepSizeUnderflow { t, h } => {
                write!(f, "step size underflow at t = {t} (h = {h:e})")
            }
            SolverError::BadTarget { t, target } => {
                write!(f, "cannot integrate from t = {t} to t = {target}")
            }
            SolverError::TooManyRejections { t } => {
                write!(
                    f,
                    "step rejected {MAX_REJECTIONS} times in a row at t = {t}"
                )
            }
            SolverError::TooManySteps { t, steps } => {
                write!(
                    f,
                    "{steps} steps in one call without reaching the target (at t = {t})"
                )
            }
        }
    }
}

impl std::error::Error for SolverError {}
