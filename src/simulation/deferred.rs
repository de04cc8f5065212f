//! What the summary outputs take in later: the stretches of the steps the solver has left
//! and the points it restarted from, kept in order in room reserved once (nothing is
//! allocated while stepping) and taken in when the summary is asked for, so that a launch
//! whose summary nobody reads takes in none.

use super::watch::{Functionals, Settled, Summary};
use super::{segment, watch};
use crate::model::{Inputs, Model, Phase, Piece, State, STATES};
use crate::solver::extrema::Point;
use crate::solver::{DenseStep, StepView};

/// What one slot of the room holds (with its step).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Entry {
    /// The stretch of the slot's step up to the solver's point in it, and the segment the
    /// step was taken on.
    Stretch { phase: Phase, piece: Piece },
    /// A restart's point (t, x, x'), the slot's step of no length ([`DenseStep::point`]):
    /// the records end there, and take it in.
    Restart,
}

/// The entries kept, in order, in a fixed room: its memory reserved once, each slot written
/// when it is first used and reused after [`Deferred::clear`], so that keeping an entry
/// never allocates. Each is taken in under the inputs in force when it is taken in (those
/// it was kept under: a change of the inputs takes in what is kept first).
#[derive(Debug, Default)]
pub(super) struct Deferred {
    /// The steps of the slots used so far (the capacity is the room).
    steps: Vec<DenseStep<STATES>>,
    /// What the slots used so far hold (the capacity is the room).
    entries: Vec<Entry>,
    /// How many entries there is room for.
    room: usize,
    /// How many of the slots hold entries.
    len: usize,
}

impl Deferred {
    /// Room for `n` entries (none by default: each is taken in at once).
    pub fn with_room(n: usize) -> Self {
        Self {
            steps: Vec::with_capacity(n),
            entries: Vec::with_capacity(n),
            room: n,
            len: 0,
        }
    }

    pub fn has_room(&self) -> bool {
        self.len < self.room
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Keeps `entry` in the next slot, its step written by `write`, where there is room
    /// ([`Deferred::has_room`]; else it is dropped): a slot used before, or a new one inside
    /// the capacity reserved with the room (no allocation).
    #[inline(always)]
    fn push(&mut self, entry: Entry, write: impl FnOnce(&mut DenseStep<STATES>)) {
        if !self.has_room() {
            return;
        }
        if self.len == self.steps.len() {
            self.steps.resize_with(self.len + 1, DenseStep::default);
            self.entries.push(entry);
        }
        if let (Some(step), Some(e)) =
            (self.steps.get_mut(self.len), self.entries.get_mut(self.len))
        {
            write(step);
            *e = entry;
            self.len += 1;
        }
    }

    /// Keeps a restart's point (where there is room, [`Deferred::has_room`]; else it is
    /// dropped).
    pub fn push_restart(&mut self, t: f64, x: State, dx: State) {
        self.push(Entry::Restart, |step| *step = DenseStep::point(t, x, dx));
    }

    /// Keeps the stretch of the step `view` (where there is room; else it is dropped),
    /// copied in place.
    #[inline(always)]
    pub fn push_stretch(&mut self, view: &StepView<'_, STATES>, phase: Phase, piece: Piece) {
        let entry = Entry::Stretch { phase, piece };
        self.push(entry, |step| step.copy_from(view));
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
        for (entry, step) in self.entries[..self.len].iter().zip(&self.steps) {
            match entry {
                Entry::Stretch { phase, piece } => {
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
                Entry::Restart => {
                    let (t, y, dy) = step.at();
                    let p = Point { t, y, dy };
                    summary.restart(watched, &p);
                }
            }
        }
    }
}
