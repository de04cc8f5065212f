//! Get and Set of an instance: each value reference checked against the table (type, the
//! version's rules for the state, the declared range, finiteness), then the model's value.
//! FMI 3.0's extra variables (time and the event indicators) are answered here.

use crate::instance::{finite, Instance, Result};
use crate::model::{FmiError, Model};
use crate::variable::{VarInfo, VarKind};

impl<M: Model> Instance<M> {
    fn variable(&self, vr: u32, kind: VarKind) -> Result<VarInfo> {
        let info = M::variables()
            .get(vr as usize)
            .ok_or_else(|| format!("unknown value reference {vr}"))?
            .info();
        if info.kind != kind {
            return Err(format!(
                "value reference {vr} ({}) is of type {}, not {}",
                info.name,
                (self.rules.type_name)(info.kind),
                (self.rules.type_name)(kind)
            )
            .into());
        }
        Ok(info)
    }

    /// Whether `vr` is a variable of type `kind`: the check of every Get, without building its
    /// description (only an error does).
    fn check_kind(&self, vr: u32, kind: VarKind) -> Result<()> {
        match M::variables().get(vr as usize) {
            Some(v) if v.kind == kind => Ok(()),
            _ => self.variable(vr, kind).map(|_| ()),
        }
    }

    /// May the variable be set in the current state?
    fn settable(&self, vr: u32, kind: VarKind) -> Result<VarInfo> {
        let v = self.variable(vr, kind)?;
        if (self.rules.settable)(self.state, &v) {
            Ok(v)
        } else {
            Err(format!(
                "{} (value reference {vr}, causality {}, variability {}) cannot be set in state {}",
                v.name,
                v.causality.as_str(),
                v.variability.as_str(),
                self.state
            )
            .into())
        }
    }

    /// The value reference of the independent variable, if it is a variable.
    pub fn time_reference(&self) -> Option<u32> {
        self.rules
            .extra_variables
            .then(|| M::variables().len() as u32)
    }

    /// The index of the event indicator with value reference `vr`, if they are variables.
    pub fn indicator_reference(&self, vr: u32) -> Option<usize> {
        let first = self.time_reference()? as usize + 1;
        (vr as usize)
            .checked_sub(first)
            .filter(|i| *i < M::INFO.event_indicators.len())
    }

    #[inline(always)] // into the entry point: a read of the table's variables is one call
    pub fn get_float64(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        if !self.rules.extra_variables {
            // Every reference is one of the table's: read in one go, each checked by the
            // model on the way; a refusal is explained here.
            if let Err(e) = self.model.get_float64s(vrs, values) {
                return self.refused(vrs, e);
            }
            if M::CHECKS_READS {
                return Ok(());
            }
            return finite("value", values);
        }
        self.get_float64_with_extra(vrs, values)
    }

    /// Why a read of the table's variables was refused: the first reference that is not a
    /// Float64 variable, else the model's reason.
    #[cold]
    #[inline(never)]
    fn refused(&self, vrs: &[u32], e: FmiError) -> Result<()> {
        for vr in vrs {
            self.check_kind(*vr, VarKind::Float64)?;
        }
        Err(e)
    }

    /// [`Instance::get_float64`] where the time and the event indicators are variables too.
    #[inline(never)]
    fn get_float64_with_extra(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        let time = self.time_reference();
        // The event indicators, evaluated at most once a call, on the stack for up to
        // INDICATORS_ON_STACK of them (a heap buffer only beyond).
        const INDICATORS_ON_STACK: usize = 32;
        let n = M::INFO.event_indicators.len();
        let mut stack = [0.0; INDICATORS_ON_STACK];
        let mut heap = Vec::new();
        let mut evaluated = false;
        for (vr, out) in vrs.iter().zip(values.iter_mut()) {
            if Some(*vr) == time {
                *out = self.model.time().unwrap_or(self.time);
            } else if let Some(i) = self.indicator_reference(*vr) {
                if n > INDICATORS_ON_STACK && heap.is_empty() {
                    heap.resize(n, 0.0);
                }
                let z: &mut [f64] = if n <= INDICATORS_ON_STACK {
                    &mut stack[..n]
                } else {
                    &mut heap
                };
                if !evaluated {
                    self.model.event_indicators(z)?;
                    evaluated = true;
                }
                *out = z[i];
            } else {
                self.check_kind(*vr, VarKind::Float64)?;
                *out = self.model.get_float64(*vr)?;
            }
        }
        finite("value", values)
    }

    /// Get or Set of a type no variable of the model has: every reference is refused, with
    /// what it is instead.
    pub fn no_variables_of(&self, type_name: &str, vrs: &[u32]) -> Result<()> {
        match vrs.first() {
            None => Ok(()),
            Some(vr)
                if Some(*vr) == self.time_reference()
                    || self.indicator_reference(*vr).is_some() =>
            {
                Err(format!(
                    "value reference {vr} (time or an event indicator) is of type Float64, not {type_name}"
                )
                .into())
            }
            Some(vr) => match M::variables().get(*vr as usize) {
                Some(v) => Err(format!(
                    "value reference {vr} ({}) is of type {}, not {type_name}",
                    v.name,
                    (self.rules.type_name)(v.kind)
                )
                .into()),
                None => Err(format!("unknown value reference {vr}").into()),
            },
        }
    }

    /// Each value finite and inside the variable's declared range, or the call fails.
    pub fn set_float64(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        for (vr, v) in vrs.iter().zip(values) {
            if Some(*vr) == self.time_reference() || self.indicator_reference(*vr).is_some() {
                return Err(format!(
                    "value reference {vr} is time or an event indicator: it cannot be set"
                )
                .into());
            }
            let info = self.settable(*vr, VarKind::Float64)?;
            if !v.is_finite() {
                return Err(format!("value {v} for {} is not finite", info.name).into());
            }
            let row = &M::variables()[*vr as usize];
            if !row.admits(*v) {
                return Err(format!(
                    "{} {} = {v} is outside its range [{}, {}]",
                    info.causality.as_str(),
                    info.name,
                    row.min.unwrap_or(f64::NEG_INFINITY),
                    row.max.unwrap_or(f64::INFINITY)
                )
                .into());
            }
            self.model.set_float64(*vr, *v)?;
        }
        Ok(())
    }

    pub fn get_int32(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        for (vr, out) in vrs.iter().zip(values) {
            self.check_kind(*vr, VarKind::Int32)?;
            *out = self.model.get_int32(*vr)?;
        }
        Ok(())
    }

    pub fn set_int32(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        for (vr, v) in vrs.iter().zip(values) {
            let info = self.settable(*vr, VarKind::Int32)?;
            if !M::variables()[*vr as usize].admits(f64::from(*v)) {
                return Err(format!("{} = {v} is outside its declared range", info.name).into());
            }
            self.model.set_int32(*vr, *v)?;
        }
        Ok(())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<()> {
        for (vr, out) in vrs.iter().zip(values) {
            self.check_kind(*vr, VarKind::Boolean)?;
            *out = self.model.get_boolean(*vr)?;
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<()> {
        for (vr, v) in vrs.iter().zip(values) {
            self.settable(*vr, VarKind::Boolean)?;
            self.model.set_boolean(*vr, *v)?;
        }
        Ok(())
    }

    /// Checks string value references (no model here has String variables).
    pub fn check_strings(&self, vrs: &[u32]) -> Result<()> {
        for vr in vrs {
            self.check_kind(*vr, VarKind::String)?;
        }
        Err("this model has no String variables".into())
    }
}
