//! What the summary outputs take in later: the stretches of the steps the solver has left
//! and the points it restarted from, kept in order in room made once (none is made while
//! stepping) and taken in when the summary is asked for, so that a launch whose summary
//! nobody reads takes in none.

use super::watch::{Functionals, Settled, Summary};
use super::{segment, watch};
use crate::model::{Inputs, Model, Phase, Piece, State, STATES};
use crate::solver::extrema::Point;
use crate::solver::{DenseStep, StepView};

/// One thing the summary takes in later, under the inputs in force when it is taken in
/// (those it was kept under: a change of the inputs takes in what is kept first).
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // in a room made once: boxing would allocate a step
pub(super) enum Entry {
    /// The stretch of a step up to the solver's point in it, and the segment the step was
    /// taken on.
    Stretch {
        step: DenseStep<STATES>,
        phase: Phase,
        piece: Piece,
    },
    /// A restart's point (t, x, x'): the records end there, and take it in.
    Restart { t: f64, x: State, dx: State },
}

/// The entries kept, in order, in a fixed room.
#[derive(Clone, Debug, Default)]
pub(super) struct Deferred {
    slots: Vec<Entry>,
    len: usize,
}

impl Deferred {
    /// Room for `n` entries (none by default: each is taken in at once).
    pub fn with_room(n: usize) -> Self {
        let empty = Entry::Stretch {
            step: DenseStep::default(),
            phase: Phase::default(),
            piece: Piece::default(),
        };
        Self {
            slots: vec![empty; n],
            len: 0,
        }
    }

    pub fn has_room(&self) -> bool {
        self.len < self.slots.len()
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Keeps a restart's point (where there is room, [`Deferred::has_room`]; else it is
    /// dropped).
    pub fn push_restart(&mut self, t: f64, x: State, dx: State) {
        if let Some(slot) = self.slots.get_mut(self.len) {
            *slot = Entry::Restart { t, x, dx };
            self.len += 1;
        }
    }

    /// Keeps the stretch of the step `view` (where there is room; else it is dropped),
    /// copied in place where the slot held a stretch before.
    #[inline(always)]
    pub fn push_stretch(&mut self, view: &StepView<'_, STATES>, phase: Phase, piece: Piece) {
        let Some(slot) = self.slots.get_mut(self.len) else {
            return;
        };
        match slot {
            Entry::Stretch {
                step,
                phase: p,
                piece: q,
            } => {
                step.copy_from(view);
                (*p, *q) = (phase, piece);
            }
            Entry::Restart { .. } => {
                let mut step = DenseStep::default();
                step.copy_from(view);
                *slot = Entry::Stretch { step, phase, piece };
            }
        }
        self.len += 1;
    }

    /// Forgets the entries (the room stays).
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Takes the entries, in order, into `summary` of the quantities `watched` of `model`
    /// under `inputs`.
    pub fn take_into(
        &self,
        summary: &mut Summary,
        model: &Model,
        inputs: &Inputs,
        watched: &Functionals,
    ) {
        for entry in &self.slots[..self.len] {
            match entry {
                Entry::Stretch { step, phase, piece } => {
                    let seg = segment(model, *phase, inputs, *piece);
                    let step = step.view();
                    watch(
                        summary,
                        step,
                        watched,
                        &seg,
                        step.point().0,
                        Settled::NOTHING,
                    );
                }
                Entry::Restart { t, x, dx } => {
                    let p = Point {
                        t: *t,
                        y: x,
                        dy: dx,
                    };
                    summary.restart(watched, &p);
                }
            }
        }
    }
}
