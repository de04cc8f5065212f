//! Model Exchange and directional derivatives of the launcher: the importer's integrator
//! sets time and state; derivatives, event indicators and event updates come from the
//! simulation's model.

use fmi::{EventLog, EventUpdate};

use super::variables::{variable, Access, STATES, STATE_OF};
use super::Launcher;
use crate::model::{Inputs, State};
use crate::simulation::Simulator;

/// Perturbation scale of an input in the directional derivatives [m or m/s].
const INPUT_SCALE: f64 = 0.01;
/// Relative perturbation of the central differences.
const STEP: f64 = 1e-3;

impl Launcher {
    pub(super) fn sim_mut(&mut self) -> Result<&mut Simulator, String> {
        self.point.clear();
        self.sim
            .as_deref_mut()
            .ok_or_else(|| "not initialized".to_string())
    }

    /// The importer completed a step: its point counts in the summary outputs.
    pub(super) fn me_completed_step(&mut self) -> Result<(), String> {
        self.sim_mut()?.watch_point();
        Ok(())
    }

    pub(super) fn me_set_time(&mut self, t: f64) -> Result<(), String> {
        let bound = crate::simulation::TIME_BOUND;
        if t.abs() > bound {
            return Err(format!(
                "time {t} is outside the model's time domain ±{bound} s"
            ));
        }
        self.sim_mut()?.set_time(t);
        Ok(())
    }

    pub(super) fn me_states(&mut self, x: &mut [f64]) -> Result<(), String> {
        let state = self.with_current(|sim| sim.state())?;
        x.copy_from_slice(state.as_slice());
        Ok(())
    }

    /// A state outside the model's domain (beyond `STATE_BOUND` times its nominal, far from
    /// any launch) is discarded, not taken: the importer's integrator can retry with a smaller
    /// step, and no FMU state is ever made of a state that could not be restored.
    pub(super) fn me_set_states(&mut self, x: &[f64]) -> fmi::FmiResult<()> {
        let x = State::from_column_slice(x);
        crate::simulation::check_magnitude(&x, "state").map_err(fmi::FmiError::Discard)?;
        self.sim_mut()?.set_continuous_state(x);
        Ok(())
    }

    /// A non-finite derivative is discarded (the importer may retry with a smaller step),
    /// never returned.
    pub(super) fn me_derivatives(&mut self, dx: &mut [f64]) -> fmi::FmiResult<()> {
        let d = self.with_current(Simulator::derivative)?;
        if let Some(i) = d.iter().position(|v| !v.is_finite()) {
            return Err(fmi::FmiError::Discard(format!(
                "derivative {i} is not finite at this state"
            )));
        }
        dx.copy_from_slice(d.as_slice());
        Ok(())
    }

    pub(super) fn me_event_indicators(&mut self, z: &mut [f64]) -> Result<(), String> {
        z.copy_from_slice(&self.with_current(Simulator::event_indicators)?);
        Ok(())
    }

    pub(super) fn me_update(&mut self, log: &dyn EventLog) -> Result<EventUpdate, String> {
        let sim = self.sim_mut()?;
        let before = sim.phase();
        // Both one-sided limits of the event count in the summary [eq:summary-outputs].
        sim.watch_point();
        let (_, values_changed) = sim.settle();
        sim.watch_point();
        super::log_transitions(sim, before, log);
        Ok(EventUpdate {
            values_changed,
            next_event_time: sim.next_time_event(),
            ..EventUpdate::default()
        })
    }

    /// J·dv, column by column: each column J e_j by central differences with one Richardson
    /// extrapolation (error O(h⁴)), the known perturbed by 1e-3 of its scale (a state's
    /// nominal, 0.01 for an input), the phase held; then J·dv = Σ_j dv_j J e_j, which is
    /// exactly linear in dv (so that the adjoint built from the columns is its transpose).
    /// Knowns: inputs and continuous states; unknowns: outputs, derivatives and locals.
    pub(super) fn directional(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<(), String> {
        self.with_current(|sim| jacobian_product(sim, unknowns, knowns, dv_known, dv_unknown))?
    }
}

/// The perturbation of one known: a state direction or an input direction, and its scale.
fn direction(vr: u32) -> Result<(State, Inputs, f64), String> {
    let v = variable(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
    let (mut dx, mut du) = (State::zeros(), Inputs::default());
    match (STATE_OF[vr as usize], v.access) {
        (Some(i), _) => {
            dx[i] = 1.0;
            Ok((dx, du, STATES[i].1))
        }
        (None, Access::Input(_, set)) => {
            set(&mut du, 1.0);
            Ok((dx, du, INPUT_SCALE))
        }
        _ => Err(format!("known {} ({vr}) is no input or state", v.name)),
    }
}

fn jacobian_product(
    sim: &Simulator,
    unknowns: &[u32],
    knowns: &[u32],
    dv_known: &[f64],
    dv_unknown: &mut [f64],
) -> Result<(), String> {
    let mut getters = Vec::with_capacity(unknowns.len());
    for vr in unknowns {
        let v = variable(*vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        match (v.access.output(), v.access) {
            (Some(get), _) => getters.push(get),
            // A summary output depends on no state or input directly.
            (None, Access::Summary(..)) => getters.push(|_| 0.0),
            _ => return Err(format!("unknown {} ({vr}) is no Real output", v.name)),
        }
    }
    let directions = knowns
        .iter()
        .map(|vr| direction(*vr))
        .collect::<Result<Vec<_>, _>>()?;
    dv_unknown.fill(0.0);
    let (x0, u0) = (sim.state(), *sim.inputs());
    for ((dx, du, scale), dv) in directions.iter().zip(dv_known) {
        if *dv == 0.0 {
            continue;
        }
        let h = STEP * scale;
        let at = |e: f64| {
            let mut u = u0;
            u.y1 += e * du.y1;
            u.y2 += e * du.y2;
            u.v1 += e * du.v1;
            u.v2 += e * du.v2;
            sim.outputs_with(&(x0 + e * dx), &u)
        };
        let (p1, m1, p2, m2) = (at(h), at(-h), at(0.5 * h), at(-0.5 * h));
        for (out, get) in dv_unknown.iter_mut().zip(&getters) {
            let d1 = (get(&p1) - get(&m1)) / (2.0 * h);
            let d2 = (get(&p2) - get(&m2)) / h;
            *out += dv * (4.0 * d2 - d1) / 3.0;
        }
    }
    Ok(())
}
