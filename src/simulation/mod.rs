//! The launch as an initial-value problem: the model's phases integrated by the solver,
//! with the thrust law's breakpoints as hard stops and the phase events located on the way.

mod checkpoint;
mod deferred;
pub mod summary;
pub mod thrust;
pub mod watch;

pub use checkpoint::{
    check_magnitude, Checkpoint, ExitRecord, SolverRecord, RTOL_RANGE, STATE_BOUND, TIME_BOUND,
};

use crate::model::phase::EVENTS;
use crate::model::{
    ExitValues, Inputs, Instant, Model, Outputs, ParamError, Params, Phase, Piece, State,
    Transition, STATES,
};
use crate::solver::extrema::Point;
use crate::solver::{
    Direction, EventFunctions, OdeSystem, SolverError, Stats, StepView, Tolerances, Tsit5,
};
use deferred::Deferred;
use watch::{functionals, Functionals, Settle, Settled, StepKey, Summary};
pub use watch::{Quantities, StepBounds};

/// The most solver steps one `advance_to` may take (a bound on its loop: at the default step
/// cap a default launch needs a few hundred per simulated second).
pub const MAX_STEPS_PER_CALL: u64 = 10_000_000;

/// The first thrust breakpoint after `t` (+inf if none).
fn next_breakpoint(model: &Model, t: f64) -> f64 {
    model
        .schedule
        .breakpoints()
        .into_iter()
        .filter(|&b| b > t)
        .fold(f64::INFINITY, f64::min)
}

/// The model in one phase over one segment between thrust breakpoints, as the solver sees it.
struct Segment<'a> {
    model: &'a Model,
    phase: Phase,
    inputs: &'a Inputs,
    /// The thrust-law piece of the segment: at the breakpoint that closes the segment its
    /// formula gives the left limit of the law.
    piece: Piece,
}

/// The segment the solver integrates on: the phase, the inputs and the thrust-law piece.
fn segment<'a>(model: &'a Model, phase: Phase, inputs: &'a Inputs, piece: Piece) -> Segment<'a> {
    Segment {
        model,
        phase,
        inputs,
        piece,
    }
}

impl OdeSystem<STATES> for Segment<'_> {
    fn rhs(&self, t: f64, y: &State) -> State {
        self.model
            .derivative(Instant::new(t, self.piece), y, self.phase, self.inputs)
    }
}

impl EventFunctions<STATES, EVENTS> for Segment<'_> {
    fn events(&self, t: f64, y: &State) -> [f64; EVENTS] {
        self.model
            .event_functions(Instant::new(t, self.piece), y, self.phase, self.inputs)
    }
    fn directions(&self) -> [Direction; EVENTS] {
        [Direction::Falling; EVENTS]
    }
}

/// A launch in progress: the model, the integrator, the phase, and what happened so far.
/// Its serialized form is a [`Checkpoint`], checked field by field on the way back in.
#[derive(Debug)]
pub struct Simulator {
    model: Model,
    solver: Tsit5<STATES>,
    phase: Phase,
    inputs: Inputs,
    t: f64,
    /// The state at `t`, unless `x_lazy`: then the state is the last step's dense output at
    /// `t`, made only when something asks for it (a communication point inside a step that
    /// nothing reads costs no interpolation).
    x: State,
    x_lazy: bool,
    release_time: Option<f64>,
    exit: Option<ExitValues>,
    needs_restart: bool,
    /// The event functions at the solver's current point.
    g: [f64; EVENTS],
    /// An event (index) or a breakpoint (None) at a time the solver has reached but the
    /// communication has not.
    pending: Option<(Option<usize>, f64)>,
    /// Restart with the step size reached so far (after an input change only).
    keep_step: bool,
    /// The thrust-law piece in force [eq:thrust-piece]: a discrete state that changes only
    /// where events are handled (`settle`), so that up to a breakpoint, and at it until its
    /// event is handled, the thrust and the mass flow are the left limits.
    piece: Piece,
    /// The summary outputs [eq:summary-outputs] taken in so far (up to `summary.until`, a
    /// whole solver step at a time; `summary()` brings them up to now), and the watched
    /// quantities under the present inputs.
    summary: Summary,
    /// The version of the records: a number no other version of any simulator's records
    /// has ([`fresh_id`]), new whenever they change, so that a reader's figures made from
    /// them are known to hold while it stands ([`StepBounds`]).
    records_id: u64,
    /// The bounds of the watched quantities over the last step, made by the first read of
    /// the summary inside it, with the figures the last read left ([`StepBounds`]); the
    /// stretch that takes the step in then skips the quantities they settle.
    reads: StepBounds,
    watched: Functionals,
    /// What the summary is still to take in, in order: the stretches of steps the solver
    /// has left and the points it restarted from (the records are those up to
    /// `summary.until` and these). Kept while there is room ([`Simulator::defer_summary`];
    /// none by default), and taken in as soon as anything asks for the summary or changes
    /// the quantities watched, so that a run whose summary nobody reads takes in none.
    deferred: Deferred,
    /// Whether the summary was asked for since the solver last left a step: if so, the
    /// next step is taken in as the solver leaves it (the summary is read at every
    /// communication point, and deferring would only move the work).
    summary_asked: bool,
    /// Whether the last read of the summary moved only settling times (the common read,
    /// [`Simulator::read_summary`]).
    settles_only: bool,
}

impl Clone for Simulator {
    /// The same launch with the deferred steps taken in (the copy's summary is the same and
    /// it defers none; a copy into a simulator that defers keeps that one's room,
    /// `clone_from`).
    fn clone(&self) -> Self {
        Self {
            summary: self.summary_taken_in(),
            records_id: fresh_id(),
            deferred: Deferred::default(),
            ..*self
        }
    }
    fn clone_from(&mut self, source: &Self) {
        let mut room = std::mem::take(&mut self.deferred);
        room.clear();
        *self = source.clone();
        self.deferred = room;
    }
}

impl Simulator {
    /// Starts at `t0` in the loaded static equilibrium, missile held, relative tolerance `rtol`.
    pub fn new(params: Params, rtol: f64, t0: f64) -> Result<Self, ParamError> {
        let model = Model::new(params)?;
        let x = model.initial_state();
        let mut solver = Tsit5::new(Tolerances::relative(rtol), t0, x);
        solver.set_scale(State::from(crate::model::STATE_SCALES));
        // Explicit Runge-Kutta steps stay well inside the stability region of the stiffest
        // mode (h ω = 1; the region reaches about 3.3 on the imaginary axis), so that a
        // launcher at rest is not excited by steps at the stability limit.
        let omega = model.fastest_mode();
        if omega.is_finite() && omega > 0.0 {
            solver.set_max_step(1.0 / omega);
        }
        let inputs = Inputs::default();
        let watched = functionals(&model, &inputs);
        let piece = model.schedule.piece_at(t0);
        let dx = model.derivative(Instant::new(t0, piece), &x, Phase::Held, &inputs);
        let summary = Summary::start(
            &watched,
            &Point {
                t: t0,
                y: &x,
                dy: &dx,
            },
        );
        Ok(Self {
            model,
            solver,
            phase: Phase::Held,
            inputs: Inputs::default(),
            t: t0,
            x,
            x_lazy: false,
            release_time: None,
            exit: None,
            needs_restart: true,
            g: [1.0; EVENTS],
            pending: None,
            keep_step: false,
            piece,
            summary,
            records_id: fresh_id(),
            reads: StepBounds::default(),
            watched,
            deferred: Deferred::default(),
            summary_asked: false,
            settles_only: false,
        })
    }

    /// Defers the summary's stretches of up to `steps` whole steps (room made now: none is
    /// made while stepping), to be taken in when the summary is asked for. With no room
    /// left, a step is taken in when the solver leaves it, as without deferral.
    pub fn defer_summary(&mut self, steps: usize) {
        self.take_in();
        self.deferred = Deferred::with_room(steps);
    }

    /// Takes the deferred steps into the summary, in order, for a read of the summary (the
    /// next step the solver leaves is taken in then, not deferred).
    #[inline]
    pub fn take_in_deferred(&mut self) {
        self.summary_asked = true;
        self.take_in();
    }

    #[inline]
    fn take_in(&mut self) {
        if !self.deferred.is_empty() {
            self.records_id = fresh_id();
            let (m, i, w) = (&self.model, &self.inputs, &self.watched);
            self.deferred.take_into(&mut self.summary, m, i, w);
            self.deferred.clear();
        }
    }

    /// The summary with the deferred steps taken in (a copy).
    fn summary_taken_in(&self) -> Summary {
        let mut summary = self.summary;
        let (m, i, w) = (&self.model, &self.inputs, &self.watched);
        self.deferred.take_into(&mut summary, m, i, w);
        summary
    }

    /// The summary outputs as of the current time: the records taken in so far, brought up
    /// to now on the last step's dense output (a copy: the records themselves advance a whole
    /// solver step at a time, so that stepping without reading costs one stretch per step).
    pub fn summary(&self) -> Summary {
        let mut summary = self.summary_taken_in();
        self.watch(&mut summary, self.t);
        summary
    }

    /// The figures of `summary()` ([`Summary::figures_into`]) into [`Simulator::summary_figures`],
    /// with the bounds (made by the first read inside the last step) of the watched
    /// quantities over the last step and their polynomials along it: a quantity the bounds
    /// settle costs a comparison or two, and the others are taken in on their polynomials
    /// (the same dense output, evaluated there rather than through the state: the figures
    /// agree with `summary()`'s to rounding). For reads at many points inside one step (the
    /// deferred steps taken in first, as for a read: `take_in_deferred`). Returns the
    /// quantities whose figures were written (at a later point inside the same step, from
    /// the same records, only those the bounds leave to the point: the others' figures stay
    /// as the last read left them), and whether every figure is finite (checked where
    /// written; after figures that are not, the next read writes all of them again).
    #[inline]
    pub fn read_summary(&mut self) -> (Quantities, bool) {
        // The common read: inside the same step, from the same records as the last read,
        // nothing open (the deferred steps are none: the last read took them in, and a
        // step left since is a new key).
        if self.deferred.is_empty() {
            if let Some(key) = self.inside_step() {
                match self.reads.settle_at(key, self.t) {
                    Settle::Done(written) => {
                        self.summary_asked = true;
                        self.settles_only = true;
                        return (written, self.t.is_finite());
                    }
                    Settle::Open => {
                        self.summary_asked = true;
                        return self.read_summary_open();
                    }
                    Settle::Other => {}
                }
            }
        }
        self.read_summary_made()
    }

    /// The key of the last step and records if the current time lies strictly inside the
    /// step (at its end the state and rate are the equations', which the dense output's
    /// bounds do not cover exactly) and the records stand inside it, before the time.
    #[inline]
    fn inside_step(&self) -> Option<StepKey> {
        let (t0, t1) = self.solver.last_step();
        let until = self.summary.until;
        let inside = t1 > t0 && self.t > until && until >= t0 && self.t < self.solver.t();
        inside.then(|| (t0, t1, self.solver.stats().accepted, self.records_id))
    }

    /// [`Simulator::read_summary`] past the common read.
    #[inline(never)]
    fn read_summary_made(&mut self) -> (Quantities, bool) {
        self.take_in_deferred();
        if let Some(key) = self.inside_step() {
            // Not the common read (tried first, and taking in deferred steps makes new
            // records).
            let bounds = &mut self.reads;
            bounds.for_step(key, &self.watched, &self.solver, &self.summary);
            return self.read_summary_open();
        }
        self.settles_only = false;
        let all = self.summary();
        self.reads.set_figures(&all);
        (Quantities::ALL, self.reads.figures_finite())
    }

    /// A read inside the step whose bounds are made for the records, by the bounds and on
    /// the polynomials of the quantities they leave open.
    #[inline(never)]
    fn read_summary_open(&mut self) -> (Quantities, bool) {
        let (summary, bounds) = (&self.summary, &mut self.reads);
        let (written, open) = summary.figures_by_bounds(bounds, self.t);
        let mut open_finite = true;
        if !open.is_empty() {
            let seg = segment(&self.model, self.phase, &self.inputs, self.piece);
            let mut exact = |t: f64, y: &State| seg.rhs(t, y);
            let (f, dense) = (&self.watched, &self.solver);
            open_finite = summary.figures_along(f, dense, bounds, self.t, &mut exact, open);
        }
        // Written: all of them, or the read's time (a settling time) and the figures of
        // the quantities taken in on their polynomials.
        let finite = if written == Quantities::ALL {
            bounds.figures_finite()
        } else {
            self.t.is_finite() && open_finite
        };
        // Only settling times moved if no quantity was taken in on its polynomial.
        self.settles_only = written != Quantities::ALL && open.is_empty();
        if !finite {
            bounds.forget_figures();
        }
        (written, finite)
    }

    /// Whether the last read ([`Simulator::read_summary`]) moved no figure but settling
    /// times (of the quantities it returned as written).
    #[inline]
    pub fn summary_settles_only(&self) -> bool {
        self.settles_only
    }

    /// The figures of the last read ([`Simulator::read_summary`]), each at its place
    /// ([`Summary::slot`]).
    pub fn summary_figures(&self) -> &[f64; 3 * watch::WATCHED] {
        self.reads.figures()
    }

    /// Brings the records up to `t` inside the solver's last step (before it steps on, or at
    /// an event), in place, the deferred steps first.
    fn watch_to(&mut self, t: f64) {
        self.take_in();
        // What the reads' bounds of this step settle for these records (nothing unless
        // they are this step's; `watch` takes them only for a stretch whose end is the
        // dense output's).
        let (t0, t1) = self.solver.last_step();
        let key = (t0, t1, self.solver.stats().accepted, self.records_id);
        let settled = self.reads.settled(key);
        self.records_id = fresh_id();
        let seg = segment(&self.model, self.phase, &self.inputs, self.piece);
        let view = self.solver.view();
        watch(&mut self.summary, view, &self.watched, &seg, t, settled);
    }

    /// The rest of the last step, as the solver leaves it: deferred where there is room,
    /// else taken in (a step of no length has nothing to take in).
    fn watch_leaving_step(&mut self) {
        let (t0, t1) = self.solver.last_step();
        if t1 <= t0 {
            return;
        }
        if self.deferred.has_room() && !std::mem::take(&mut self.summary_asked) {
            let view = self.solver.view();
            self.deferred.push_stretch(&view, self.phase, self.piece);
        } else {
            self.watch_to(self.solver.t());
        }
    }

    /// Brings `summary` (the deferred steps taken in) up to `t`, inside the solver's last
    /// step, from its dense output.
    fn watch(&self, summary: &mut Summary, t: f64) {
        let seg = segment(&self.model, self.phase, &self.inputs, self.piece);
        watch(
            summary,
            self.solver.view(),
            &self.watched,
            &seg,
            t,
            Settled::NOTHING,
        );
    }

    /// Takes the current point into the summary (after a restart: the right limit of an
    /// event, or the point a Model Exchange importer completed).
    pub fn watch_point(&mut self) {
        self.materialize();
        let dx = self.derivative();
        self.take_point(&dx);
    }

    /// Takes the current point, where the state's rate is `dx`, into the summary (the
    /// deferred steps first).
    fn take_point(&mut self, dx: &State) {
        self.take_in();
        self.records_id = fresh_id();
        self.summary.point(
            &self.watched,
            &Point {
                t: self.t,
                y: &self.x,
                dy: dx,
            },
        );
    }

    pub fn time(&self) -> f64 {
        self.t
    }
    /// The state now.
    pub fn state(&self) -> State {
        if self.x_lazy {
            self.solver.interpolate(self.t)
        } else {
            self.x
        }
    }

    /// The state at `t`, inside the step the solver kept when it stepped on from it (or
    /// inside its last step, if it took none since it was asked to keep one).
    #[cold]
    fn kept_state(&self) -> State {
        self.solver
            .interpolate_kept(self.t)
            .unwrap_or_else(|| self.solver.interpolate(self.t))
    }

    /// Makes the state at `t` if it was left to the dense output.
    fn materialize(&mut self) {
        if self.x_lazy {
            self.x = self.solver.interpolate(self.t);
            self.x_lazy = false;
        }
    }

    /// Moves to `t` inside the last step, leaving the state to the dense output (or taking
    /// the solver's point itself when `t` is it).
    fn move_inside_step(&mut self, t: f64) {
        self.t = t;
        if t == self.solver.t() {
            self.x = *self.solver.y();
            self.x_lazy = false;
        } else {
            self.x_lazy = true;
        }
    }
    pub fn phase(&self) -> Phase {
        self.phase
    }
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }
    pub fn release_time(&self) -> Option<f64> {
        self.release_time
    }
    pub fn exit(&self) -> Option<&ExitValues> {
        self.exit.as_ref()
    }
    pub fn stats(&self) -> Stats {
        self.solver.stats()
    }

    /// The current time with the piece in force, at which the model is evaluated.
    fn now(&self) -> Instant {
        Instant::new(self.t, self.piece)
    }

    /// Changes the ground inputs; the integrator restarts from the current point.
    pub fn set_inputs(&mut self, inputs: Inputs) {
        if inputs != self.inputs {
            // The records up to now, under the inputs before (the deferred steps first): the
            // restart takes them on from here.
            self.watch_to(self.t);
            self.inputs = inputs;
            self.watched = functionals(&self.model, &inputs);
            self.restart_here();
            // The dynamics are unchanged but for the forcing: keep the step size.
            self.keep_step = true;
        }
    }

    /// Starts in a given phase and state (for tests and studies of the equations).
    pub fn set_state(&mut self, phase: Phase, x: State) {
        self.phase = phase;
        self.x = x;
        self.x_lazy = false;
        self.restart_here();
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> Outputs {
        self.outputs_with(&self.state(), &self.inputs)
    }

    /// The outputs at the current time and phase for another state and other inputs.
    #[inline(always)]
    pub fn outputs_with(&self, x: &State, inputs: &Inputs) -> Outputs {
        let mut o = self
            .model
            .outputs(self.now(), x, self.phase, inputs, self.exit.as_ref());
        o.release_time = self.release_time.unwrap_or(0.0);
        o
    }

    /// Model Exchange: the importer integrates and sets time and state directly. The
    /// thrust-law piece stays until the next event is handled (`settle`).
    pub fn set_time(&mut self, t: f64) {
        self.materialize();
        self.t = t;
        self.restart_here();
    }

    pub fn set_continuous_state(&mut self, x: State) {
        self.x = x;
        self.x_lazy = false;
        self.restart_here();
    }

    /// Drops what the solver computed beyond the current point: the next advance restarts
    /// from (t, x).
    fn restart_here(&mut self) {
        self.materialize();
        self.pending = None;
        self.needs_restart = true;
        self.keep_step = false;
    }

    /// dx/dt now.
    pub fn derivative(&self) -> State {
        self.model
            .derivative(self.now(), &self.state(), self.phase, &self.inputs)
    }

    /// The phase's event indicators now (an event where one falls through zero).
    pub fn event_indicators(&self) -> [f64; EVENTS] {
        self.model
            .event_functions(self.now(), &self.state(), self.phase, &self.inputs)
    }

    /// The next thrust breakpoint after now, if any (a time event).
    pub fn next_time_event(&self) -> Option<f64> {
        Some(self.next_breakpoint()).filter(|t| t.is_finite())
    }

    /// Handles the events due now: takes the thrust-law piece of the current time (the
    /// right limit at a breakpoint), then applies the transitions due (at most one per phase
    /// change). Returns whether a transition was applied and whether it changed the state's
    /// values.
    pub fn settle(&mut self) -> (bool, bool) {
        self.materialize();
        self.piece = self.model.schedule.piece_at(self.t);
        let (mut any, mut changed) = (false, false);
        for _ in 0..3 {
            match self
                .model
                .due_transition(self.now(), &self.x, self.phase, &self.inputs)
            {
                Some(tr) => {
                    let before = self.x;
                    self.apply(tr);
                    any = true;
                    changed |= before != self.x;
                    self.needs_restart = true;
                }
                None => break,
            }
        }
        (any, changed)
    }

    fn next_breakpoint(&self) -> f64 {
        self.next_breakpoint_after(self.t)
    }

    fn next_breakpoint_after(&self, t: f64) -> f64 {
        next_breakpoint(&self.model, t)
    }

    fn apply(&mut self, tr: Transition) {
        match tr {
            Transition::Release => self.release_time = Some(self.t),
            Transition::Exit => {
                self.exit = Some(self.model.exit_values(self.now(), &self.x, &self.inputs))
            }
            Transition::Return => {}
        }
        self.x = self.model.apply(tr, self.now(), &self.x, &self.inputs);
        self.phase = tr.target();
    }

    /// Integrates to exactly `t_out`, through any breakpoints and phase changes on the way.
    pub fn advance_to(&mut self, t_out: f64) -> Result<(), SolverError> {
        self.advance(t_out, false, &mut |_| None).map(|_| ())
    }

    /// Integrates toward `t_out`. With `stop_at_events` it stops at the first phase event on
    /// the way, before handling it (the state is its left limit; `settle` handles it, and so
    /// does the next advance). `on_step` is told the time reached after every accepted step
    /// and may ask to stop early at a time between the current time and that one.
    #[inline]
    pub fn advance(
        &mut self,
        t_out: f64,
        stop_at_events: bool,
        on_step: &mut dyn FnMut(f64) -> Option<f64>,
    ) -> Result<Advance, SolverError> {
        // The common case, served from the last step's interpolant: no event or breakpoint
        // waiting and no restart due (what the loop below does first, without its set-up).
        if self.pending.is_none()
            && !self.needs_restart
            && t_out >= self.t
            && t_out <= self.solver.t()
        {
            self.move_inside_step(t_out);
            return Ok(Advance::Reached);
        }
        self.advance_by_steps(t_out, stop_at_events, on_step)
    }

    /// [`Simulator::advance`] where it may step.
    fn advance_by_steps(
        &mut self,
        t_out: f64,
        stop_at_events: bool,
        on_step: &mut dyn FnMut(f64) -> Option<f64>,
    ) -> Result<Advance, SolverError> {
        if !(t_out.is_finite() && t_out >= self.t) {
            return Err(SolverError::BadTarget {
                t: self.t,
                target: t_out,
            });
        }
        let mut t_out = t_out;
        let mut reached = Advance::Reached;
        // The state at the communication point, left to the dense output of a step the
        // solver has since left: the step it kept (see below).
        let mut on_kept = false;
        for _ in 0..MAX_STEPS_PER_CALL {
            // A breakpoint or an event the solver has reached: take it once we are there.
            if let Some((index, te)) = self.pending {
                if te > t_out {
                    self.move_inside_step(t_out);
                    return Ok(reached);
                }
                self.t = te;
                self.x = *self.solver.y();
                self.x_lazy = false;
                on_kept = false;
                // The solver stands at te (the step's end, or the event it was cut at).
                debug_assert_eq!(te, self.solver.t());
                self.watch_leaving_step();
                self.pending = None;
                self.needs_restart = true;
                match index.and_then(|i| self.phase.transition(i)) {
                    Some(_) if stop_at_events => return Ok(Advance::Event(te)),
                    Some(tr) => self.apply(tr),
                    None => {}
                }
            }
            if self.needs_restart {
                // The piece of the thrust law from here, and transitions already due here.
                self.settle();
                let seg = segment(&self.model, self.phase, &self.inputs, self.piece);
                if self.keep_step {
                    self.solver.resume(&seg, self.t, self.x);
                } else {
                    self.solver.restart(&seg, self.t, self.x);
                }
                self.keep_step = false;
                self.g = seg.events(self.t, &self.x);
                self.needs_restart = false;
                // The records end here, and take the point in (where there is room, later).
                let dx = *self.solver.derivative();
                if self.deferred.has_room() {
                    self.deferred.push_restart(self.t, self.x, dx);
                } else {
                    self.take_in();
                    self.records_id = fresh_id();
                    let p = Point {
                        t: self.t,
                        y: &self.x,
                        dy: &dx,
                    };
                    self.summary.restart(&self.watched, &p);
                }
            }
            // Served from the last step's interpolant when it covers t_out.
            if t_out <= self.solver.t() {
                self.move_inside_step(t_out);
                return Ok(reached);
            }
            // The state at the communication point stays if the step fails: left to the
            // dense output, it is made only if needed (from the same step: the step kept,
            // once the solver has left it; a failed step leaves the last one in place), and
            // before anything else may fail.
            if on_kept {
                self.x = self.kept_state();
                on_kept = false;
            }
            // The rest of the last step lies before t_out: take it in before the next step
            // (or defer it).
            self.watch_leaving_step();
            if self.x_lazy {
                self.solver.keep_previous();
            }
            let hard = self.next_breakpoint_after(self.solver.t());
            let seg = segment(&self.model, self.phase, &self.inputs, self.piece);
            let mut g = self.g;
            match self.solver.step_events(&seg, hard, &mut g) {
                Ok(Some((index, te))) => self.pending = Some((Some(index), te)),
                Ok(None) if self.solver.t() == hard => self.pending = Some((None, hard)),
                Ok(None) => {}
                Err(e) => {
                    // The state at the last communication point stays; restart from it.
                    self.materialize();
                    self.needs_restart = true;
                    return Err(e);
                }
            }
            if self.x_lazy {
                (self.x_lazy, on_kept) = (false, true);
            }
            self.g = g;
            if reached == Advance::Reached {
                let now = self.solver.t().min(t_out);
                if let Some(at) = on_step(now) {
                    // Inside the step just taken (whose dense output stands): the steps
                    // before it were offered and passed.
                    let earliest = self.t.max(self.solver.last_step().0);
                    t_out = if at.is_nan() {
                        now
                    } else {
                        at.clamp(earliest, now)
                    };
                    reached = Advance::Requested(t_out);
                }
            }
        }
        if on_kept {
            self.x = self.kept_state();
        }
        self.needs_restart = true;
        Err(SolverError::TooManySteps {
            t: self.solver.t(),
            steps: MAX_STEPS_PER_CALL,
        })
    }
}

/// Brings `summary` of the quantities `watched` up to `t`, inside the step `step` (the
/// solver's last, or one it has left), from its dense output; `seg` gives the equations'
/// rate where a quantity needs it.
fn watch(
    summary: &mut Summary,
    step: StepView<'_, STATES>,
    watched: &Functionals,
    seg: &Segment,
    t: f64,
    settled: Settled,
) {
    let from = summary.until;
    let (t0, t1) = step.last_step();
    let (t_point, y_point, dy_point) = step.point();
    if !(t > from && from >= t0 && t <= t1.max(t_point)) {
        return;
    }
    // The bounds are the dense output's over the step: they settle a stretch whose end is
    // inside the step or the step's end (where the dense output meets the equations' state
    // and rate), not one that ends at an event that cut the step short, where the rate
    // counted is the equations' there and the dense output's slope is not (found by a cold
    // review: stand.a's differ by up to 3e-2 of its band there).
    let settled = if ends_on_dense(t, t_point, t1) {
        settled
    } else {
        Settled::NOTHING
    };
    if settled.take_in.is_empty() {
        // The ends' jets are for the quantities taken in: with none, the settled ones alone.
        summary.settle_to(settled, t);
        return;
    }
    // The ends: at the step's start and at the solver's point (its end, or an event that
    // cut it short) the state and the equations' rate there; inside the step the
    // interpolant's.
    let (ts, ys, dys) = step.step_start();
    let curved = watched.curved();
    let start = if from == ts {
        [*ys, dys, step.curvature(ts, curved)]
    } else {
        step.interpolate_jet(from)
    };
    let end = if t == t_point {
        [*y_point, *dy_point, step.curvature(t, curved)]
    } else {
        step.interpolate_jet(t)
    };
    let mut exact = |t: f64, y: &State| seg.rhs(t, y);
    summary.stretch(
        watched,
        &step,
        [
            (from, &start[0], &start[1], &start[2]),
            (t, &end[0], &end[1], &end[2]),
        ],
        &mut exact,
        settled,
    );
}

/// Whether a stretch to `t` of a step that ends at `t1`, the solver standing at `t_point`,
/// ends where the dense output is what counts: inside the step (interpolated there), or at
/// the step's own end; not at an event the step was cut short to (t = t_point < t1), nor
/// beyond the step.
fn ends_on_dense(t: f64, t_point: f64, t1: f64) -> bool {
    t < t_point.min(t1) || (t == t1 && t_point == t1)
}

/// A number that no earlier call returned, in this process: the version of a simulator's
/// records (`Simulator::records_id`).
fn fresh_id() -> u64 {
    use std::sync::atomic::{AtomicU64, Ordering};
    static NEXT: AtomicU64 = AtomicU64::new(0);
    NEXT.fetch_add(1, Ordering::Relaxed)
}

/// Where an advance ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Advance {
    /// At the time asked for.
    Reached,
    /// At a phase event, not yet handled (only when asked to stop at events).
    Event(f64),
    /// Where `on_step` asked to stop.
    Requested(f64),
}

#[cfg(test)]
mod tests {
    use super::ends_on_dense;

    /// The bounds settle stretches that end inside the step or at its end, not one that
    /// ends at an event the step was cut short to, nor one past the step.
    #[test]
    fn a_stretch_ends_on_the_dense_output_inside_the_step_or_at_its_end() {
        let (t1, te) = (0.01, 0.006);
        assert!(
            ends_on_dense(0.004, t1, t1),
            "inside, the solver at the end"
        );
        assert!(ends_on_dense(t1, t1, t1), "at the step's end");
        assert!(ends_on_dense(0.004, te, t1), "inside, before an event");
        assert!(
            !ends_on_dense(te, te, t1),
            "at the event that cut the step short"
        );
        assert!(!ends_on_dense(0.012, 0.012, t1), "past the step");
        assert!(
            !ends_on_dense(0.012, t1, t1),
            "past the step, the solver at its end"
        );
    }
}
