//! The outputs [eq:outputs]: accelerations, leg reactions, motor state, exit values.

use nalgebra::Vector4;

use super::dynamics::split;
use super::kinematics::{PHI_P, PHI_V, X_R, Y_P};
use super::{Inputs, Instant, Model, MotorState, Phase, State};

/// Values frozen at the tube exit instant (taken just before the missile leaves)
/// [eq:exit-values].
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ExitValues {
    pub time: f64,
    pub x: f64,
    pub speed: f64,
    pub accel: f64,
    pub mass: f64,
    pub inertia: f64,
    pub thrust: f64,
    pub sight_phi: f64,
    pub sight_w: f64,
}

impl ExitValues {
    /// The motor's state as frozen at the exit (thrust, mass and inertia after it).
    pub fn motor(&self) -> MotorState {
        MotorState {
            thrust: self.thrust,
            mass: self.mass,
            inertia: self.inertia,
        }
    }
}

/// Every output at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    pub stand_y: f64,
    pub stand_v: f64,
    pub stand_a: f64,
    pub stand_phi: f64,
    pub stand_w: f64,
    pub stand_alpha: f64,
    pub sight_phi: f64,
    pub sight_w: f64,
    pub sight_alpha: f64,
    pub missile_x: f64,
    pub missile_v: f64,
    pub missile_a: f64,
    pub missile_m: f64,
    pub missile_j: f64,
    pub thrust: f64,
    pub leg_f1: f64,
    pub leg_f2: f64,
    /// The virtual accelerometer's reading along and across the stand [eq:accelerometer].
    pub sensor_along: f64,
    pub sensor_across: f64,
    /// Time derivatives of the missile's two states (zero while they are frozen).
    pub der_missile_x: f64,
    pub der_missile_v: f64,
    pub phase: Phase,
    /// When the missile left its stop (zero until then; set by the simulation).
    pub release_time: f64,
    /// Zero until the exit.
    pub exit: ExitValues,
}

/// How many quantities the summary outputs watch.
pub const SUMMARY_QUANTITIES: usize = 10;

impl Outputs {
    /// Whether every number is finite.
    pub fn is_finite(&self) -> bool {
        let e = &self.exit;
        [
            self.stand_y,
            self.stand_v,
            self.stand_a,
            self.stand_phi,
            self.stand_w,
            self.stand_alpha,
            self.sight_phi,
            self.sight_w,
            self.sight_alpha,
            self.missile_x,
            self.missile_v,
            self.missile_a,
            self.missile_m,
            self.missile_j,
            self.thrust,
            self.leg_f1,
            self.leg_f2,
            self.sensor_along,
            self.sensor_across,
            self.der_missile_x,
            self.der_missile_v,
            self.release_time,
            e.time,
            e.x,
            e.speed,
            e.accel,
            e.mass,
            e.inertia,
            e.thrust,
            e.sight_phi,
            e.sight_w,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

impl Model {
    /// The outputs at (t, x) in `phase`; `exit` holds the exit values once the missile has left.
    #[inline(always)]
    pub fn outputs(
        &self,
        t: impl Into<Instant>,
        x: &State,
        phase: Phase,
        inp: &Inputs,
        exit: Option<&ExitValues>,
    ) -> Outputs {
        // The equations in closed form in each phase; the sine and cosine of the stand's pitch
        // once, for them and the accelerometer.
        let t: Instant = t.into();
        let trig = super::kinematics::sin_cos(x[PHI_P]);
        let values = exit.copied().unwrap_or_default();
        let found = if phase == Phase::Exited {
            self.exited_dynamics_inlined(x, inp, trig)
                .map(|(qdd, [s1, s2, _])| (qdd, [s1, s2], values.motor()))
        } else {
            let motor = self.schedule.motor(t);
            let (eq, [s1, s2, _]) = self.tube_equations(x, inp, motor, trig);
            eq.solve(phase.frozen()).map(|qdd| (qdd, [s1, s2], motor))
        };
        match found {
            Some((qdd, [s1, s2], motor)) => {
                self.assemble(x, &qdd, [-s1, -s2], motor, phase, values, trig)
            }
            None => self.outputs_assembled(t, x, phase, inp, exit),
        }
    }

    /// The outputs from the general assembly of the equations (the closed forms above give
    /// the same numbers, tests/physics.rs).
    pub fn outputs_assembled(
        &self,
        t: impl Into<Instant>,
        x: &State,
        phase: Phase,
        inp: &Inputs,
        exit: Option<&ExitValues>,
    ) -> Outputs {
        let c = self.configuration(t, x, phase, inp);
        let qdd = self
            .equations_of(&c, x)
            .solve(phase.frozen())
            .unwrap_or_else(|| nalgebra::Vector4::repeat(f64::NAN));
        let (q, qd) = split(x);
        let leg = |i: usize| -c.elements[i].force(&q, &qd);
        let exit = exit.copied().unwrap_or_default();
        let motor = if phase == Phase::Exited {
            exit.motor()
        } else {
            c.motor
        };
        let trig = super::kinematics::sin_cos(q[PHI_P]);
        self.assemble(x, &qdd, [leg(0), leg(1)], motor, phase, exit, trig)
    }

    /// The outputs from the state, its accelerations, the legs' reactions and the motor
    /// (`trig` the sine and cosine of φ_p).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the parts of an instant the outputs are made of
    fn assemble(
        &self,
        x: &State,
        qdd: &Vector4<f64>,
        legs: [f64; 2],
        motor: MotorState,
        phase: Phase,
        exit: ExitValues,
        trig: (f64, f64),
    ) -> Outputs {
        let (q, qd) = split(x);
        let missile = if phase == Phase::Exited {
            // The frozen states are the exit position and speed.
            [q[X_R], qd[X_R], exit.accel]
        } else {
            [q[X_R], qd[X_R], qdd[X_R]]
        };
        let [sensor_along, sensor_across] = self.accelerometer(&qd, qdd, trig);
        Outputs {
            stand_y: q[Y_P],
            stand_v: qd[Y_P],
            stand_a: qdd[Y_P],
            stand_phi: q[PHI_P],
            stand_w: qd[PHI_P],
            stand_alpha: qdd[PHI_P],
            sight_phi: q[PHI_V],
            sight_w: qd[PHI_V],
            sight_alpha: qdd[PHI_V],
            missile_x: missile[0],
            missile_v: missile[1],
            missile_a: missile[2],
            missile_m: motor.mass,
            missile_j: motor.inertia,
            thrust: motor.thrust,
            leg_f1: legs[0],
            leg_f2: legs[1],
            sensor_along,
            sensor_across,
            der_missile_x: if phase == Phase::InTube { qd[X_R] } else { 0.0 },
            der_missile_v: if phase == Phase::InTube {
                qdd[X_R]
            } else {
                0.0
            },
            phase,
            release_time: 0.0,
            exit,
        }
    }

    /// The virtual accelerometer's reading [eq:accelerometer]: the specific force at the sensor
    /// along the stand's x and up axes, less its value at rest, (0, g).
    fn accelerometer(&self, qd: &Vector4<f64>, qdd: &Vector4<f64>, (s, c): (f64, f64)) -> [f64; 2] {
        let p = &self.params;
        let (xi, eta) = (p.sensor_along, p.sensor_across);
        let (alpha, w2) = (qdd[PHI_P], qd[PHI_P] * qd[PHI_P]);
        let lift = qdd[Y_P] + p.g;
        [
            lift * s - eta * alpha - xi * w2,
            lift * c - p.g + xi * alpha - eta * w2,
        ]
    }

    /// The ground reactions F1, F2 (`legs.F1`, `legs.F2`) as linear functions of the state
    /// under inputs `inp`: (a, c) with F = a·x + c.
    pub fn leg_reactions_linear(&self, inp: &Inputs) -> [(State, f64); 2] {
        let c = self.configuration(0.0, &self.initial_state(), Phase::Held, inp);
        [0, 1].map(|i| {
            let e = &c.elements[i];
            let mut a = State::zeros();
            for j in 0..4 {
                a[j] = -e.k * e.grad[j];
                a[4 + j] = -e.c * e.grad[j];
            }
            (a, -(e.k * (e.lambda0 - e.offset) - e.c * e.offset_rate))
        })
    }

    /// The exit values at the exit instant (t, x), evaluated in the in-tube phase.
    pub fn exit_values(&self, t: impl Into<Instant>, x: &State, inp: &Inputs) -> ExitValues {
        let t = t.into();
        let o = self.outputs(t, x, Phase::InTube, inp, None);
        ExitValues {
            time: t.t,
            x: o.missile_x,
            speed: o.missile_v,
            accel: o.missile_a,
            mass: o.missile_m,
            inertia: o.missile_j,
            thrust: o.thrust,
            sight_phi: o.sight_phi,
            sight_w: o.sight_w,
        }
    }
}
