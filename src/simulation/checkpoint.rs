//! A launch in progress as plain numbers that can leave the process (a serialized FMU state)
//! and come back as input: every field is checked, and what follows from the others is not
//! stored but derived on restore (the model from the parameters, the solver's stages and
//! dense output by replaying its last step, the pending event by locating it again, the
//! state at the communication point from the dense output, most exit values from the frozen
//! state and the thrust law). A restored launch continues bit for bit like the original.

use serde::{Deserialize, Serialize};

use super::watch::Summary;
use super::{segment, Simulator};
use crate::model::kinematics::X_R;
use crate::model::{ExitValues, Inputs, Model, Params, Phase, Piece, State, STATES, STATE_SCALES};
use crate::solver::{EventFunctions, Stats, StepRecord};

/// The most a state component may be, in units of its nominal value: far beyond any launch,
/// near enough that the equations stay well inside the range of doubles.
pub const STATE_BOUND: f64 = 1e3;
/// The largest time a launch may stand at [s].
pub const TIME_BOUND: f64 = 1e9;
/// The relative tolerances a simulator accepts.
pub const RTOL_RANGE: (f64, f64) = (1e-14, 0.1);

/// The exit values that cannot be derived after the exit (position and speed follow from
/// the frozen missile coordinates).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExitRecord {
    pub time: f64,
    pub accel: f64,
    pub mass: f64,
    pub inertia: f64,
    pub thrust: f64,
    pub sight_phi: f64,
    pub sight_w: f64,
}

/// Where the integrator stands.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum SolverRecord {
    /// Its last step, from which it is rebuilt; the state at the communication point is
    /// the dense output there.
    Step(StepRecord<STATES>),
    /// A restart is due (the state or the time was set from outside): the state, and what
    /// the restart keeps.
    Restart {
        x: State,
        /// The thrust-law piece in force (in Model Exchange it changes only when events are
        /// handled, so it cannot be told from the time).
        piece: Piece,
        keep_step: bool,
        rtol: f64,
        h_next: f64,
        stats: Stats,
    },
}

/// The serialized form of a [`Simulator`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Checkpoint {
    pub params: Params,
    pub inputs: Inputs,
    pub t: f64,
    pub phase: Phase,
    pub release_time: Option<f64>,
    pub exit: Option<ExitRecord>,
    pub solver: SolverRecord,
    /// The summary outputs so far.
    pub summary: Summary,
}

fn finite(v: f64, what: &str) -> Result<f64, String> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{what} = {v} is not finite"))
    }
}

/// A state of plausible size: every component within `STATE_BOUND` times its nominal.
pub fn check_magnitude(x: &State, what: &str) -> Result<(), String> {
    for (i, (v, nominal)) in x.iter().zip(STATE_SCALES).enumerate() {
        if v.is_nan() || v.abs() > STATE_BOUND * nominal {
            return Err(format!(
                "{what}: component {i} = {v} is not within ±{} (its nominal {nominal} times {STATE_BOUND})",
                STATE_BOUND * nominal
            ));
        }
    }
    Ok(())
}

/// A state of plausible size whose frozen coordinates are what the phase says.
fn check_state(x: &State, phase: Phase, x0: f64, what: &str) -> Result<(), String> {
    check_magnitude(x, what)?;
    if phase == Phase::Held && (x[X_R] != x0 || x[4 + X_R] != 0.0) {
        return Err(format!(
            "{what}: the missile is held but stands at x = {} with speed {} (must be x0 = {x0} at rest)",
            x[X_R],
            x[4 + X_R]
        ));
    }
    Ok(())
}

fn check_rtol(rtol: f64) -> Result<(), String> {
    if !(RTOL_RANGE.0..=RTOL_RANGE.1).contains(&rtol) {
        return Err(format!(
            "solver tolerance {rtol} is outside [{}, {}]",
            RTOL_RANGE.0, RTOL_RANGE.1
        ));
    }
    Ok(())
}

impl Simulator {
    /// The launch as a checkpoint.
    pub fn checkpoint(&self) -> Checkpoint {
        let solver = if self.needs_restart {
            SolverRecord::Restart {
                x: self.state(),
                piece: self.piece,
                keep_step: self.keep_step,
                rtol: self.solver.tolerances().rtol,
                h_next: self.solver.record().h_next,
                stats: self.solver.stats(),
            }
        } else {
            SolverRecord::Step(self.solver.record())
        };
        Checkpoint {
            params: self.model.params,
            inputs: self.inputs,
            t: self.t,
            phase: self.phase,
            release_time: self.release_time,
            exit: self.exit.map(|e| ExitRecord {
                time: e.time,
                accel: e.accel,
                mass: e.mass,
                inertia: e.inertia,
                thrust: e.thrust,
                sight_phi: e.sight_phi,
                sight_w: e.sight_w,
            }),
            solver,
            summary: self.summary_taken_in(),
        }
    }

    /// The launch a checkpoint describes, after checking every field of it, or why not.
    pub fn from_checkpoint(c: &Checkpoint) -> Result<Simulator, String> {
        let model = Model::new(c.params).map_err(|e| e.to_string())?;
        let p = &model.params;
        let t = finite(c.t, "time")?;
        if t.abs() > TIME_BOUND {
            return Err(format!("time {t} is beyond ±{TIME_BOUND} s"));
        }
        let inputs = c.inputs;
        inputs.check()?;
        // The history the phase implies.
        let release = c
            .release_time
            .map(|r| finite(r, "release time"))
            .transpose()?;
        match (c.phase, release, c.exit.is_some()) {
            (Phase::Held, _, false) | (Phase::InTube, Some(_), false) => {}
            (Phase::Exited, Some(_), true) => {}
            (phase, r, e) => {
                return Err(format!(
                    "phase {phase:?} does not go with a release time {r:?} and exit values {}",
                    if e { "present" } else { "absent" }
                ))
            }
        }
        if let Some(r) = release {
            if r > t {
                return Err(format!("release time {r} lies after the time {t}"));
            }
        }
        let rtol = match c.solver {
            SolverRecord::Step(r) => r.rtol,
            SolverRecord::Restart { rtol, .. } => rtol,
        };
        check_rtol(rtol)?;
        let mut sim = Simulator::new(c.params, rtol, t).map_err(|e| e.to_string())?;
        sim.inputs = inputs;
        sim.watched = super::watch::functionals(&model, &inputs);
        sim.phase = c.phase;
        sim.release_time = release;
        let h_max = sim.solver.max_step();
        let check_h = |h: f64, what: &str| {
            if h > 0.0 && h <= h_max {
                Ok(())
            } else {
                Err(format!("{what} {h} is not in (0, {h_max}]"))
            }
        };
        match c.solver {
            SolverRecord::Restart {
                x,
                piece,
                keep_step,
                h_next,
                stats,
                ..
            } => {
                sim.piece = piece;
                // Set from outside (Model Exchange may move even a frozen coordinate, e.g. in
                // a finite-difference Jacobian): its size only.
                check_magnitude(&x, "state")?;
                // Zero before the first restart (the restart then chooses one).
                if h_next != 0.0 {
                    check_h(h_next, "proposed step size")?;
                    let floor = 16.0 * f64::EPSILON * t.abs().max(1.0);
                    if h_next < floor {
                        return Err(format!("proposed step size {h_next} is below {floor}"));
                    }
                }
                sim.x = x;
                sim.solver
                    .replay(
                        &segment(&model, c.phase, &inputs, piece),
                        &StepRecord {
                            rtol,
                            t_prev: t,
                            y_prev: x,
                            h_used: 0.0,
                            t_new: t,
                            h_next,
                            err_old: 1e-4,
                            stats,
                        },
                    )
                    .map_err(|e| e.to_string())?;
                sim.needs_restart = true;
                sim.keep_step = keep_step;
            }
            SolverRecord::Step(r) => {
                let t_prev = finite(r.t_prev, "solver step start")?;
                let t_new = finite(r.t_new, "solver step end")?;
                check_state(&r.y_prev, c.phase, p.missile_x0, "solver state")?;
                check_h(r.h_next, "proposed step size")?;
                if r.h_used == 0.0 {
                    if t_new != t_prev {
                        return Err(
                            "solver restart record with a step of zero length that ends elsewhere"
                                .into(),
                        );
                    }
                } else {
                    check_h(r.h_used, "step size")?;
                    if t_prev + r.h_used != t_new && t_new - t_prev != r.h_used {
                        return Err(format!(
                            "solver step from {t_prev} of size {} cannot end at {t_new}",
                            r.h_used
                        ));
                    }
                }
                // The controller changes the step by a factor of 0.2 to 10 at a time, and
                // no step is shorter than time can resolve.
                let floor =
                    (0.2 * r.h_used * (1.0 - 1e-9)).max(16.0 * f64::EPSILON * t_new.abs().max(1.0));
                if r.h_next < floor {
                    return Err(format!(
                        "proposed step size {} is below {floor}, less than the controller can have chosen after a step of {}",
                        r.h_next, r.h_used
                    ));
                }
                if !(1e-4..=1.0).contains(&r.err_old) {
                    return Err(format!(
                        "solver error memory {} is not in [1e-4, 1]",
                        r.err_old
                    ));
                }
                if !(t_prev..=t_new).contains(&t) {
                    return Err(format!(
                        "time {t} lies outside the solver's last step [{t_prev}, {t_new}]"
                    ));
                }
                // The piece is the one taken at the step's start (steps stop at breakpoints).
                sim.piece = model.schedule.piece_at(t_prev);
                let seg = segment(&model, c.phase, &inputs, sim.piece);
                sim.solver.replay(&seg, &r).map_err(|e| e.to_string())?;
                check_state(
                    sim.solver.y(),
                    c.phase,
                    p.missile_x0,
                    "solver state at step end",
                )?;
                // The events of that step, found again exactly as the step found them.
                let g_start = seg.events(t_prev, &r.y_prev);
                let g_end = seg.events(t_new, sim.solver.y());
                sim.g = g_end;
                sim.pending = if r.h_used == 0.0 {
                    None
                } else if let Some((i, te)) = sim.solver.locate_events(&seg, &g_start, &g_end) {
                    Some((Some(i), te))
                } else if t_new == super::next_breakpoint(&model, t_prev) {
                    Some((None, t_new))
                } else {
                    None
                };
                if let Some((_, te)) = sim.pending {
                    if te <= t {
                        return Err(format!(
                            "an event at {te} in the solver's last step lies before the time {t}, so it would have been taken"
                        ));
                    }
                    let y = if te == t_new {
                        *sim.solver.y()
                    } else {
                        sim.solver.interpolate(te)
                    };
                    sim.solver.truncate_at(&seg, te, y);
                }
                sim.x = if t == sim.solver.t() {
                    *sim.solver.y()
                } else {
                    sim.solver.interpolate(t)
                };
                check_state(&sim.x, c.phase, p.missile_x0, "state")?;
                sim.needs_restart = false;
                sim.keep_step = false;
            }
        }
        if let Some(e) = c.exit {
            let time = finite(e.time, "exit time")?;
            if !(release.is_some_and(|r| r <= time) && time <= t) {
                return Err(format!(
                    "exit time {time} does not lie between the release {release:?} and the time {t}"
                ));
            }
            let accel = finite(e.accel, "exit acceleration")?;
            let sight_phi = finite(e.sight_phi, "sight angle at exit")?;
            let sight_w = finite(e.sight_w, "sight rate at exit")?;
            // What the motor can have had at the exit: thrust up to its plateau, mass and
            // inertia down from their values at ignition but not to zero.
            let p = &model.params;
            let within = |v: f64, lo: f64, hi: f64, what: &str| {
                if v.is_finite() && v >= lo && v <= hi {
                    Ok(v)
                } else {
                    Err(format!("{what} at exit {v} is not in [{lo}, {hi}]"))
                }
            };
            let thrust = within(e.thrust, 0.0, p.motor_f, "thrust")?;
            let mass = within(e.mass, f64::MIN_POSITIVE, p.missile_m0, "missile mass")?;
            let inertia = within(
                e.inertia,
                f64::MIN_POSITIVE,
                p.missile_j0,
                "missile inertia",
            )?;
            sim.exit = Some(ExitValues {
                time,
                x: sim.x[X_R],
                speed: sim.x[4 + X_R],
                accel,
                mass,
                inertia,
                thrust,
                sight_phi,
                sight_w,
            });
        }
        // The summary: possible records. (Whether a peak is at least the value now is
        // not checked: inside a step the records take the dense output's rates, which differ
        // from the equations' within the solver's error.)
        if !c.summary.is_valid(TIME_BOUND) {
            return Err("summary records are not finite, negative, or later than their end".into());
        }
        // They are taken in a whole solver step at a time: in a stepping launch they reach
        // from the last step's start to the time now (the rest is read off that step).
        if let SolverRecord::Step(r) = &c.solver {
            if !(c.summary.until >= r.t_prev && c.summary.until <= t) {
                return Err(format!(
                    "summary records end at {}, outside the last step [{}, {t}]",
                    c.summary.until, r.t_prev
                ));
            }
        }
        sim.summary = c.summary;
        sim.records_id = super::fresh_id();
        // The equations must be finite where a stepping launch stands. (A state set from
        // outside, as in Model Exchange, may legitimately not be: a time set past a time
        // event the importer has not handled keeps the old piece of the thrust law; every
        // evaluation there is discarded, never returned, and a step from it is discarded.)
        if matches!(c.solver, SolverRecord::Restart { .. }) {
            return Ok(sim);
        }
        let seg = segment(&model, c.phase, &inputs, sim.piece);
        let dx = crate::solver::OdeSystem::rhs(&seg, t, &sim.x);
        let g = seg.events(t, &sim.x);
        if !dx.iter().chain(g.iter()).all(|v| v.is_finite()) {
            return Err("the equations are not finite at the restored state".into());
        }
        let o = sim.outputs();
        if !o.is_finite() {
            return Err("the outputs are not finite at the restored state".into());
        }
        Ok(sim)
    }
}
