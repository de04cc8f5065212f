//! Model Exchange and the partial derivatives of an instance: lengths and finiteness checked
//! around the model's continuous-time view; the adjoint built from the directional
//! derivatives.

use crate::instance::{finite, Events, Instance, Result};
use crate::model::{EventUpdate, Model};
use crate::state::State;

impl<M: Model> Instance<M> {
    fn length(what: &str, n: usize, expected: usize) -> Result<()> {
        if n == expected {
            Ok(())
        } else {
            Err(format!("{what} = {n}, but this model has {expected}").into())
        }
    }

    pub fn set_time(&mut self, t: f64) -> Result<()> {
        if !t.is_finite() {
            return Err(format!("time {t} is not finite").into());
        }
        self.model.set_time(t)?;
        self.time = t;
        Ok(())
    }

    pub fn completed_integrator_step(&mut self) -> Result<()> {
        self.model.completed_integrator_step()
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        Self::length("nx", x.len(), M::states().len())?;
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!("x[{i}] = {} is not finite", x[i]).into());
        }
        self.model.set_continuous_states(x)
    }

    pub fn continuous_states(&mut self, x: &mut [f64]) -> Result<()> {
        Self::length("nx", x.len(), M::states().len())?;
        self.model.continuous_states(x)?;
        finite("x", x)
    }

    pub fn derivatives(&mut self, dx: &mut [f64]) -> Result<()> {
        Self::length("nx", dx.len(), M::states().len())?;
        self.model.derivatives(dx)?;
        finite("derivatives", dx)
    }

    pub fn event_indicators(&mut self, z: &mut [f64]) -> Result<()> {
        Self::length("ni", z.len(), M::INFO.event_indicators.len())?;
        self.model.event_indicators(z)?;
        finite("eventIndicators", z)
    }

    /// The states' nominals, from the model's list of states.
    pub fn nominals(&mut self, x: &mut [f64]) -> Result<()> {
        Self::length("nx", x.len(), M::states().len())?;
        for (out, (_, nominal)) in x.iter_mut().zip(M::states()) {
            *out = *nominal;
        }
        Ok(())
    }

    pub fn enter_event_mode(&mut self) -> Result<()> {
        self.state = State::EventMode;
        Ok(())
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<()> {
        self.state = State::ContinuousTimeMode;
        Ok(())
    }

    pub fn update_discrete_states(&mut self) -> Result<EventUpdate> {
        let events = Events(&self.logger);
        self.model.update_discrete_states(&events)
    }

    fn check_references(unknowns: &[u32], knowns: &[u32]) -> Result<()> {
        for vr in unknowns.iter().chain(knowns) {
            if M::variables().get(*vr as usize).is_none() {
                return Err(format!("unknown value reference {vr}").into());
            }
        }
        Ok(())
    }

    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<()> {
        Self::check_references(unknowns, knowns)?;
        if let Some(i) = dv_known.iter().position(|v| !v.is_finite()) {
            return Err(format!("seed[{i}] = {} is not finite", dv_known[i]).into());
        }
        self.model
            .directional_derivative(unknowns, knowns, dv_known, dv_unknown)?;
        finite("sensitivity", dv_unknown)
    }

    /// The adjoint derivative vᵀJ, column by column from the directional derivatives (which
    /// are linear in their seed): (Jᵀ v)_j = v · (J e_j).
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        v: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        Self::check_references(unknowns, knowns)?;
        if let Some(i) = v.iter().position(|v| !v.is_finite()) {
            return Err(format!("seed[{i}] = {} is not finite", v[i]).into());
        }
        let mut column = vec![0.0; unknowns.len()];
        for (j, known) in knowns.iter().enumerate() {
            self.model
                .directional_derivative(unknowns, &[*known], &[1.0], &mut column)?;
            out[j] = column.iter().zip(v).map(|(c, v)| c * v).sum();
        }
        finite("sensitivity", out)
    }
}
