//! The values of one communication point, made in parts, each part only when a Get asks for
//! one of its variables and at most once a point: the state (interpolated on the last step's
//! dense output), the outputs (one evaluation of the model there; those that hold still once
//! the missile has left the tube, made at the first read after the exit, are kept while
//! steps go on) and the summary outputs (brought up to the point). A Get of many variables
//! finds the parts it needs, makes those not yet made, and copies each value from one flat
//! table by value reference; a Get of the same references as one of the last two (a
//! master's call at every point) skips the checks (its plan).

use fmi::{FmiError, FmiResult};

use super::variables::{Access, STATE_OF, VARIABLES};
use super::Launcher;
use crate::model::{Inputs, Outputs, Phase, State};
use crate::simulation::watch::Summary;
use crate::simulation::Simulator;
use crate::solver::extrema::Figure;

/// The part of a point's values a Float64 variable belongs to (a bit of a mask).
const SETUP: u8 = 1;
const STATE: u8 = 2;
const OUTPUTS: u8 = 4;
const SUMMARY: u8 = 8;
/// The outputs that hold still once the missile has left ([`Access::Held`]), and the Int32
/// outputs.
const HELD: u8 = 16;

const COUNT: usize = VARIABLES.len();

/// Each variable's part, from the table (Int32 variables belong to none: a Float64 read
/// refuses them; their values are made with the held outputs, [`INTEGER_VRS`]).
static PART: [u8; COUNT] = {
    let mut part = [0; COUNT];
    let mut i = 0;
    while i < COUNT {
        part[i] = match VARIABLES[i].access {
            Access::Param(..) | Access::Input(..) => SETUP,
            Access::Real(_) | Access::Held(_) if STATE_OF[i].is_some() => STATE,
            Access::Real(_) => OUTPUTS,
            Access::Held(_) => HELD,
            Access::Summary(..) => SUMMARY,
            Access::Integer(_) => 0,
        };
        i += 1;
    }
    part
};

/// The value references a read's fast path indexes: the table's, rounded up to a power of
/// two, so that a reference masked to `SPAN - 1` indexes [`PART_OF`] and the point's values
/// with no bounds check, and four references lie inside the span exactly when their bitwise
/// or does.
const SPAN: usize = COUNT.next_power_of_two();

/// A part no point ever makes: the mark of a reference that is not a Float64 variable.
const NONE: u8 = 0x80;

/// [`PART`] over the span, [`NONE`] for a reference of no Float64 part (an Int32 variable,
/// or one past the table): "made" is then one test of the parts' bitwise or.
static PART_OF: [u8; SPAN] = {
    let mut part = [NONE; SPAN];
    let mut i = 0;
    while i < COUNT {
        if PART[i] != 0 {
            part[i] = PART[i];
        }
        i += 1;
    }
    part
};

/// How many variables belong to `part`.
const fn count(part: u8) -> usize {
    let (mut n, mut i) = (0, 0);
    while i < COUNT {
        if PART[i] == part {
            n += 1;
        }
        i += 1;
    }
    n
}

/// The value references of the variables of `part`, in table order.
const fn members<const N: usize>(part: u8) -> [usize; N] {
    let mut out = [0; N];
    let (mut n, mut i) = (0, 0);
    while i < COUNT {
        if PART[i] == part {
            out[n] = i;
            n += 1;
        }
        i += 1;
    }
    out
}

static SETUP_VRS: [usize; count(SETUP)] = members(SETUP);
static OUTPUT_VRS: [usize; count(OUTPUTS)] = members(OUTPUTS);
static HELD_VRS: [usize; count(HELD)] = members(HELD);

/// How many Int32 variables the table has.
const INTEGERS: usize = {
    let (mut n, mut i) = (0, 0);
    while i < COUNT {
        if let Access::Integer(_) = VARIABLES[i].access {
            n += 1;
        }
        i += 1;
    }
    n
};

/// The value references of the Int32 variables (outputs, made with the held outputs part and
/// kept in the point's table as exact f64 values: the phase, 2 once the missile has left).
static INTEGER_VRS: [usize; INTEGERS] = {
    let mut out = [0; INTEGERS];
    let (mut n, mut i) = (0, 0);
    while i < COUNT {
        if let Access::Integer(_) = VARIABLES[i].access {
            out[n] = i;
            n += 1;
        }
        i += 1;
    }
    out
};
/// Each summary output's value reference and its place among the summary's figures.
const SUMMARY_SLOTS: [(usize, usize); count(SUMMARY)] = {
    let vrs: [usize; count(SUMMARY)] = members(SUMMARY);
    let mut slots = [(0, 0); count(SUMMARY)];
    let mut k = 0;
    while k < vrs.len() {
        if let Access::Summary(w, figure) = VARIABLES[vrs[k]].access {
            slots[k] = (vrs[k], Summary::slot(w, figure));
        }
        k += 1;
    }
    slots
};

/// Whether the summary outputs `k` and `k + 1` are neighbours both as value references and
/// among the figures (a peak and its time): copied as one pair.
const fn pairs_at(k: usize) -> bool {
    let n = SUMMARY_SLOTS.len();
    k + 1 < n
        && SUMMARY_SLOTS[k + 1].0 == SUMMARY_SLOTS[k].0 + 1
        && SUMMARY_SLOTS[k + 1].1 == SUMMARY_SLOTS[k].1 + 1
}

/// [`SUMMARY_SLOTS`] walked in order as pairs ([`pairs_at`]) and singles: how many of each,
/// and, into `out` if given, (value reference, place among the figures) of the first of each
/// pair (pairs first, then the singles).
const fn walk(mut out: Option<&mut [(usize, usize)]>, pairs: usize) -> (usize, usize) {
    let (mut p, mut q, mut k) = (0, 0, 0);
    while k < SUMMARY_SLOTS.len() {
        let pair = pairs_at(k);
        let at = if pair { p } else { pairs + q };
        if let Some(out) = &mut out {
            out[at] = SUMMARY_SLOTS[k];
        }
        if pair {
            p += 1;
            k += 2;
        } else {
            q += 1;
            k += 1;
        }
    }
    (p, q)
}
const PAIRS: usize = walk(None, 0).0;

const SUMMARY_COPIES_LEN: usize = PAIRS + walk(None, 0).1;

/// [`SUMMARY_SLOTS`] as pairs (each copied as two neighbours), then singles.
static SUMMARY_COPIES: [(usize, usize); SUMMARY_COPIES_LEN] = {
    let mut out = [(0, 0); SUMMARY_COPIES_LEN];
    walk(Some(&mut out), PAIRS);
    out
};

// The pairs are each a peak and its time, the singles the settling times: a read that moves
// only settling times copies the singles alone (`make_from`).
const _: () = {
    let mut k = 0;
    while k < SUMMARY_COPIES_LEN {
        let figure = match VARIABLES[SUMMARY_COPIES[k].0].access {
            Access::Summary(_, figure) => figure as usize,
            _ => panic!("a summary copy is of a summary output"),
        };
        let expected = if k < PAIRS {
            Figure::Peak
        } else {
            Figure::Settle
        };
        assert!(
            figure == expected as usize,
            "pairs of peaks and times, then settling times"
        );
        k += 1;
    }
};

/// The most references a read plan holds (a read of more is checked each time).
const PLAN_MAX: usize = 128;

/// The references of a read that passed the checks (each a Float64 variable of the table),
/// and the parts they need: a read of the same references again (what a master does at
/// every communication point) copies their values with no check but the comparison of the
/// references.
#[derive(Clone, Debug)]
struct Plan {
    len: usize,
    vrs: [u32; PLAN_MAX],
    parts: u8,
    /// The references as runs of consecutive ones (a master's list in the model
    /// description's order is a few): (first reference, its place in the list, length), each
    /// copied as one block; none if the list has more than [`RUNS_MAX`] (read one by one).
    runs: [(u8, u8, u8); RUNS_MAX],
    nruns: usize,
}

/// The most runs of consecutive references a plan copies as blocks.
const RUNS_MAX: usize = 8;

// A reference and a place in a plan's list fit a byte.
const _: () = assert!(SPAN <= 256 && PLAN_MAX <= 255);

impl Plan {
    const EMPTY: Plan = Plan {
        len: 0,
        vrs: [0; PLAN_MAX],
        parts: 0,
        runs: [(0, 0, 0); RUNS_MAX],
        nruns: 0,
    };

    /// The plan of `vrs`, each a Float64 variable of the table, 2 to [`PLAN_MAX`] of them.
    fn new(vrs: &[u32]) -> Self {
        let mut plan = Plan::EMPTY;
        plan.len = vrs.len();
        plan.vrs[..vrs.len()].copy_from_slice(vrs);
        plan.parts = vrs.iter().fold(0, |m, vr| m | PART[*vr as usize]);
        let mut start = 0;
        for i in 1..=vrs.len() {
            if i < vrs.len() && vrs[i] == vrs[i - 1].wrapping_add(1) {
                continue;
            }
            if plan.nruns == RUNS_MAX {
                plan.nruns = 0;
                break;
            }
            plan.runs[plan.nruns] = (vrs[start] as u8, start as u8, (i - start) as u8);
            plan.nruns += 1;
            start = i;
        }
        plan
    }

    /// Whether this plan is for the references `vrs` (none is for fewer than two).
    fn is_for(&self, vrs: &[u32]) -> bool {
        self.len >= 2 && vrs == &self.vrs[..self.len]
    }

    /// The values of the plan's references from a point's `table` (by value reference) into
    /// `out` (as many as both have: the layer gives one value a reference).
    #[inline(always)]
    fn copy(&self, table: &[f64; SPAN], out: &mut [f64]) {
        // One run (every Real output in table order, say): one block.
        if self.nruns == 1 {
            let (vr, _, n) = self.runs[0];
            let (vr, n) = (vr as usize, n as usize);
            if let (Some(from), true) = (table.get(vr..vr + n), out.len() == n) {
                out.copy_from_slice(from);
                return;
            }
        }
        if self.nruns == 0 || out.len() != self.len {
            for (out, vr) in out.iter_mut().zip(&self.vrs[..self.len]) {
                *out = table[*vr as usize & (SPAN - 1)];
            }
            return;
        }
        for &(vr, at, n) in &self.runs[..self.nruns] {
            let (vr, at, n) = (vr as usize, at as usize, n as usize);
            out[at..at + n].copy_from_slice(&table[vr..vr + n]);
        }
    }
}

/// `values` (of the references `vrs`) if every one is finite, else the refusal naming the
/// first that is not.
#[cold]
fn only_finite(vrs: &[u32], values: &[f64]) -> FmiResult<()> {
    let Some(i) = values.iter().position(|v| !v.is_finite()) else {
        return Ok(());
    };
    let vr = vrs[i];
    let name = VARIABLES.get(vr as usize).map_or("?", |v| v.name);
    Err(FmiError::Discard(format!(
        "{name} (value reference {vr}) = {} is not finite here",
        values[i]
    )))
}

/// What was made for the current point.
#[derive(Clone, Debug)]
pub(super) struct Point {
    /// The parts made (a mask of the constants above).
    made: u8,
    /// The parts made with a value that is not finite (checked once, where a part is made;
    /// a Float64 read of one of them checks its own values, and refuses them if one is).
    bad: u8,
    /// The parts a step leaves made ([`Point::moved`]): the held outputs if they were made
    /// after the exit, all finite; else none.
    kept: u8,
    /// Every Float64 value of the parts made, by value reference (over the span the fast
    /// read indexes; those past the table stay 0).
    values: [f64; SPAN],
    /// The plans of the last two reads of different references, the newer first (kept
    /// across points and instances' states: the table they were checked against is fixed).
    plans: [Plan; 2],
}

impl Default for Point {
    fn default() -> Self {
        Self {
            made: 0,
            bad: 0,
            kept: 0,
            values: [0.0; SPAN],
            plans: [Plan::EMPTY, Plan::EMPTY],
        }
    }
}

impl Point {
    /// Forgets every part (something the point depends on was set).
    pub(super) fn clear(&mut self) {
        self.made = 0;
        self.bad = 0;
        self.kept = 0;
    }

    /// Forgets every part but the held outputs made after the exit (a step moved the point:
    /// once the missile has left, no step moves them).
    pub(super) fn moved(&mut self) {
        self.made = self.kept;
        self.bad = 0;
    }
}

impl Launcher {
    /// The Float64 values of `vrs`: by the plan of an earlier Get of the same references if
    /// one is kept, else each checked to be a Float64 variable of the table on the way (one
    /// pass, [`Launcher::read_checked`]), which keeps a plan of them.
    ///
    /// No read gives a value that is not finite (a wild state set in Model Exchange makes
    /// such outputs): it is refused with Discard, naming the variable. The layer leaves this
    /// check to the model (`CHECKS_READS`): each part is checked once, where it is made, and
    /// only a read of a part made with such a value checks its own values.
    pub(super) fn read(&mut self, vrs: &[u32], values: &mut [f64]) -> FmiResult<()> {
        if let Some(k) = self.point.plans.iter().position(|p| p.is_for(vrs)) {
            let parts = self.point.plans[k].parts;
            self.make(parts)?;
            self.point.plans[k].copy(&self.point.values, values);
            if parts & self.point.bad != 0 {
                return only_finite(vrs, values);
            }
            return Ok(());
        }
        self.read_checked(vrs, values)?;
        if self.point.bad != 0 {
            only_finite(vrs, values)?;
        }
        if (2..=PLAN_MAX).contains(&vrs.len()) {
            self.point.plans.swap(0, 1);
            self.point.plans[0] = Plan::new(vrs);
        }
        Ok(())
    }

    /// [`Launcher::read`] with each reference checked (the first read of these references).
    fn read_checked(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), String> {
        // Four at a time while all four lie inside the span and are Float64 variables: one
        // test of the references' bitwise or, one of their parts' (the parts not yet made
        // are made first); from a chunk that is not, one at a time (which explains a
        // refusal).
        let mut chunks = vrs.chunks_exact(4);
        let mut outs = values.chunks_exact_mut(4);
        let mut done = 0;
        for (c, o) in (&mut chunks).zip(&mut outs) {
            if (c[0] | c[1] | c[2] | c[3]) as usize >= SPAN {
                break;
            }
            let i = [c[0], c[1], c[2], c[3]].map(|vr| vr as usize & (SPAN - 1));
            let parts = PART_OF[i[0]] | PART_OF[i[1]] | PART_OF[i[2]] | PART_OF[i[3]];
            if parts & !self.point.made != 0 {
                if parts & NONE != 0 {
                    break;
                }
                self.make(parts)?;
            }
            for (out, i) in o.iter_mut().zip(i) {
                *out = self.point.values[i];
            }
            done += 4;
        }
        for (vr, out) in vrs[done..].iter().zip(values[done..].iter_mut()) {
            let i = *vr as usize;
            *out = match PART.get(i) {
                Some(&part) if self.point.made & part != 0 => self.point.values[i],
                _ => self.read_one(*vr)?,
            };
        }
        Ok(())
    }

    /// The value of `vr` whose part is not made yet (or which is not a Float64 variable).
    #[cold]
    fn read_one(&mut self, vr: u32) -> Result<f64, String> {
        match PART.get(vr as usize) {
            Some(&part) if part != 0 => {
                self.make(part)?;
                Ok(self.point.values[vr as usize])
            }
            _ => Err(format!("value reference {vr} is not a Float64")),
        }
    }

    /// The value of the Int32 variable `vr`, from the outputs part.
    pub(super) fn read_int32(&mut self, vr: u32) -> Result<i32, String> {
        if !INTEGER_VRS.contains(&(vr as usize)) {
            return Err(format!("value reference {vr} is not an Int32"));
        }
        self.make(HELD)?;
        Ok(self.point.values[vr as usize] as i32)
    }

    /// Makes the parts of `need` not yet made.
    #[inline(always)] // into the cold path of a read: one call a part
    fn make(&mut self, need: u8) -> Result<(), String> {
        let missing = need & !self.point.made;
        if missing == 0 {
            return Ok(());
        }
        if missing & SETUP != 0 {
            let mut finite = true;
            for &i in &SETUP_VRS {
                let v = match VARIABLES[i].access {
                    Access::Param(get, _) => get(&self.params),
                    Access::Input(get, _) => get(&self.inputs),
                    _ => unreachable!("a setup variable is a parameter or an input"),
                };
                self.point.values[i] = v;
                finite &= v.is_finite();
            }
            if !finite {
                self.point.bad |= SETUP;
            }
        }
        if missing & SETUP == missing {
            self.point.made |= missing;
            return Ok(());
        }
        match &mut self.sim {
            Some(sim) => make_from(sim, &self.inputs, &mut self.point, missing),
            None => self.make_before_initialization(missing)?,
        }
        Ok(())
    }

    /// Before initialization ends, from the simulation the settings would start (built once
    /// for every part it makes).
    #[cold]
    #[inline(never)]
    fn make_before_initialization(&mut self, missing: u8) -> Result<(), String> {
        let mut sim = self.setup_simulator()?;
        make_from(&mut sim, &self.inputs, &mut self.point, missing);
        Ok(())
    }
}

/// Makes the parts `missing` (state, outputs, held outputs, summary) of the point of `sim`,
/// and marks those made with a value that is not finite. An evaluation of the model that
/// makes the held outputs makes the others too if they are not made (once a point).
#[inline(always)]
fn make_from(sim: &mut Simulator, inputs: &Inputs, point: &mut Point, missing: u8) {
    if missing & (STATE | OUTPUTS | HELD) != 0 {
        let x = if point.made & STATE != 0 {
            State::from_fn(|i, _| point.values[STATE_VR[i]])
        } else {
            let x = sim.state();
            for (i, vr) in STATE_VR.iter().enumerate() {
                point.values[*vr] = x[i];
            }
            if !fmi::all_finite(x.as_slice()) {
                point.bad |= STATE;
            }
            x
        };
        if missing & (OUTPUTS | HELD) != 0 {
            // Two calls of the evaluation, one where the held outputs are kept (whose values
            // that call then need not make): each inlined with only what it writes.
            if missing & HELD == 0 {
                make_outputs(&sim.outputs_with(&x, inputs), point);
            } else {
                make_with_held(sim, &x, inputs, point);
            }
        }
    }
    if missing & SUMMARY != 0 {
        // The figures the bounds hold moved only for the quantities written; the others'
        // values are those the last read copied (only this copies them).
        let (written, finite) = sim.read_summary();
        if !finite {
            point.bad |= SUMMARY;
        }
        if !written.is_empty() {
            let figures = sim.summary_figures();
            let (pairs, singles) = SUMMARY_COPIES.split_at(PAIRS);
            // The pairs are peaks and their times: the common read moves none.
            if !sim.summary_settles_only() {
                for &(vr, slot) in pairs {
                    point.values[vr..vr + 2].copy_from_slice(&figures[slot..slot + 2]);
                }
            }
            for &(vr, slot) in singles {
                point.values[vr] = figures[slot];
            }
        }
    }
    point.made |= missing;
}

/// Makes the outputs (those that move) from the outputs `o`.
#[inline(always)]
fn make_outputs(o: &Outputs, point: &mut Point) {
    if !fill(&OUTPUT_VRS, o, point) {
        point.bad |= OUTPUTS;
    }
}

/// The values of the Real outputs `vrs` from the outputs `o`, into the point's table;
/// whether all are finite.
#[inline(always)]
fn fill<const N: usize>(vrs: &[usize; N], o: &Outputs, point: &mut Point) -> bool {
    let mut made = [0.0; N];
    for (&i, v) in vrs.iter().zip(&mut made) {
        if let Some(get) = VARIABLES[i].access.output() {
            *v = get(o);
            point.values[i] = *v;
        }
    }
    fmi::all_finite(&made)
}

/// Makes the held outputs, and the outputs if not made yet, from one evaluation at `x`
/// (marked made).
#[inline(never)]
fn make_with_held(sim: &Simulator, x: &State, inputs: &Inputs, point: &mut Point) {
    let o = sim.outputs_with(x, inputs);
    if point.made & OUTPUTS == 0 {
        make_outputs(&o, point);
    }
    make_held(&o, point, sim.phase() == Phase::Exited);
    point.made |= OUTPUTS | HELD;
}

/// Makes the held outputs (and the Int32 outputs) from the outputs `o`; they are kept while
/// steps go on if made `exited` (after the exit) and all finite.
#[inline(always)]
fn make_held(o: &Outputs, point: &mut Point, exited: bool) {
    let finite = fill(&HELD_VRS, o, point);
    if !finite {
        point.bad |= HELD;
    }
    for &i in &INTEGER_VRS {
        if let Access::Integer(get) = VARIABLES[i].access {
            point.values[i] = f64::from(get(o));
        }
    }
    point.kept = if exited && finite { HELD } else { 0 };
}

/// The value reference of each state, in the order of the state vector.
static STATE_VR: [usize; crate::model::STATES] = {
    let mut vr = [0; crate::model::STATES];
    let mut i = 0;
    while i < COUNT {
        if let Some(k) = STATE_OF[i] {
            vr[k] = i;
        }
        i += 1;
    }
    vr
};
