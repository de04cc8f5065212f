//! The FMU states of an instance: copies by value, kept in its registry under handles that
//! are only ever compared, and their serialized form.

use crate::instance::{Instance, Result};
use crate::model::Model;
use crate::registry::Handle;

impl<M: Model> Instance<M> {
    /// A copy of the instance's state (for GetFMUState).
    pub fn snapshot(&self) -> crate::Snapshot<M> {
        crate::Snapshot {
            interface: self.interface,
            state: self.state,
            experiment: self.experiment,
            time: self.time,
            model: self.model.clone(),
        }
    }

    /// Restores a copy made by `snapshot`.
    pub fn restore(&mut self, s: &crate::Snapshot<M>) -> Result<()> {
        if s.interface != self.interface {
            return Err(format!(
                "the FMU state was taken from a {:?} instance, this one is {:?}",
                s.interface, self.interface
            )
            .into());
        }
        self.state = s.state;
        self.experiment = s.experiment;
        self.time = s.time;
        // Into the instance's own model (which may keep its buffers).
        self.model.clone_from(&s.model);
        Ok(())
    }

    // The FMU-state functions on handles: a handle from the importer is only compared with
    // the registry's, never dereferenced.

    pub fn get_fmu_state(&mut self, slot: Handle) -> Result<Handle> {
        self.model.before_snapshot();
        let snap = self.snapshot();
        self.states.store(slot, snap)
    }

    pub fn set_fmu_state(&mut self, h: Handle) -> Result<()> {
        let snap = self.states.get(h)?.clone();
        self.restore(&snap)
    }

    pub fn free_fmu_state(&mut self, h: Handle) -> Result<()> {
        if !h.is_null() {
            self.states.free(h)?;
        }
        Ok(())
    }

    pub fn serialize_fmu_state(&self, h: Handle) -> Result<Vec<u8>> {
        crate::snapshot::encode(self.rules.magic, self.states.get(h)?)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], slot: Handle) -> Result<Handle> {
        let snap = crate::snapshot::decode::<M>(self.rules, bytes)?;
        self.states.store(slot, snap)
    }
}
