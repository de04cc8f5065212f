//! The physics of the stand / sight / missile launch (docs/physics.md). Knows nothing of FMI.
//!
//! Each block names the equation of docs/physics.md it implements by its tag (such as
//! [eq:held]).

pub mod dynamics;
pub mod kinematics;
pub mod outputs;
pub mod params;
pub mod phase;
pub mod schedule;

pub use dynamics::{Accelerations, Equations};
pub use outputs::{ExitValues, Outputs};
pub use params::{ParamError, ParamSpec, Params, Range, Relation, PARAMS, RELATIONS};
pub use phase::{Phase, Transition};
pub use schedule::{Instant, MotorState, Piece, Schedule};

use nalgebra::SVector;

/// State x = [y_p, φ_p, φ_v, x_r, ẏ_p, φ̇_p, φ̇_v, ẋ_r] [eq:coordinates].
pub const STATES: usize = 8;
pub type State = SVector<f64, STATES>;

/// Typical magnitudes of the state components in a launch (nominal values, [eq:numerics]): displacements
/// 0.1 m and angles 0.1 rad, the missile's travel 1 m; rates 1 m/s and 1 rad/s for the stand,
/// 10 rad/s for the sight, 10 m/s for the missile.
pub const STATE_SCALES: [f64; STATES] = [0.1, 0.1, 0.1, 1.0, 1.0, 1.0, 10.0, 10.0];

/// Ground displacements and rates under the front (1) and rear (2) legs [eq:ground]: four
/// independent inputs (the rates are not derived from the displacements).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Inputs {
    pub y1: f64,
    pub y2: f64,
    pub v1: f64,
    pub v2: f64,
}

/// The largest ground displacement under a leg [m] and the largest rate [m/s] the model
/// accepts: far beyond a launch site's ground motion, and well inside what the linear legs
/// (front leg compressed 0.18 m at rest) and the equations can make sense of.
pub const GROUND_DISPLACEMENT_MAX: f64 = 1.0;
pub const GROUND_RATE_MAX: f64 = 10.0;

impl Inputs {
    pub fn is_finite(&self) -> bool {
        [self.y1, self.y2, self.v1, self.v2]
            .iter()
            .all(|v| v.is_finite())
    }

    /// The bound of an input: `GROUND_DISPLACEMENT_MAX` for y1, y2, `GROUND_RATE_MAX` for
    /// v1, v2 (the range is [-bound, bound]).
    pub fn bound(rate: bool) -> f64 {
        if rate {
            GROUND_RATE_MAX
        } else {
            GROUND_DISPLACEMENT_MAX
        }
    }

    /// Every input inside its range, or which is not.
    pub fn check(&self) -> Result<(), String> {
        for (name, v, rate) in [
            ("ground.y1", self.y1, false),
            ("ground.y2", self.y2, false),
            ("ground.v1", self.v1, true),
            ("ground.v2", self.v2, true),
        ] {
            let b = Self::bound(rate);
            if v.is_nan() || v.abs() > b {
                return Err(format!(
                    "input {name} = {v} is outside its range [-{b}, {b}]"
                ));
            }
        }
        Ok(())
    }
}

/// Static pre-deflections of the springs, which make q = 0 the loaded equilibrium [eq:preload].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Preload {
    pub lambda11: f64,
    pub lambda12: f64,
    pub lambda31: f64,
    /// Front and rear static leg loads F1, F2 [N].
    pub leg_loads: [f64; 2],
    /// Static reaction of the stop on the missile [N].
    pub stop_reaction: f64,
}

impl Preload {
    pub fn new(p: &Params) -> Self {
        let w = (p.stand_m + p.sight_m + p.missile_m0) * p.g;
        let moment = p.missile_m0 * p.g * p.missile_x0 * p.elevation.cos();
        let span = p.legs_l1 + p.legs_l2;
        let f1 = (w * p.legs_l2 + moment) / span;
        let f2 = (w * p.legs_l1 - moment) / span;
        Self {
            lambda11: -f1 / p.legs_k1,
            lambda12: -f2 / p.legs_k2,
            lambda31: -moment / p.sight_k,
            leg_loads: [f1, f2],
            stop_reaction: p.missile_m0 * p.g * p.elevation.sin(),
        }
    }
}

/// The parameter products the closed form after the exit uses at every evaluation
/// ([`Model::exited_dynamics`]), made once, each as the equations write it (the same
/// operations in the same order: the same numbers as made in place).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Lumped {
    /// m_p + m_v, the mass the stand's heave moves.
    pub mass: f64,
    /// (m_p + m_v)·g.
    pub weight: f64,
    /// m_v·h, the sight's static moment about the hinge.
    pub sight_moment: f64,
    /// m_v·g·h.
    pub sight_moment_g: f64,
    /// J_p + m_v·h·h, the stand's pitch inertia with the sight.
    pub pitch_inertia: f64,
    /// (m_p + m_v)·(J_p + m_v·h·h), the determinant's constant part.
    pub product: f64,
}

impl Lumped {
    pub fn new(p: &Params) -> Self {
        let mass = p.stand_m + p.sight_m;
        let sight_moment = p.sight_m * p.sight_h;
        let pitch_inertia = p.stand_j + sight_moment * p.sight_h;
        Self {
            mass,
            weight: mass * p.g,
            sight_moment,
            sight_moment_g: p.sight_m * p.g * p.sight_h,
            pitch_inertia,
            product: mass * pitch_inertia,
        }
    }
}

/// A validated parameter set with what follows from it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Model {
    pub params: Params,
    pub schedule: Schedule,
    pub preload: Preload,
    pub lumped: Lumped,
}

impl Model {
    pub fn new(params: Params) -> Result<Self, ParamError> {
        params.validate()?;
        Ok(Self {
            params,
            schedule: Schedule::new(&params),
            preload: Preload::new(&params),
            lumped: Lumped::new(&params),
        })
    }

    /// The loaded static equilibrium: q = 0, q̇ = 0, with the missile on its stop at x_r0.
    pub fn initial_state(&self) -> State {
        let mut x = State::zeros();
        x[kinematics::X_R] = self.params.missile_x0;
        x
    }
}
