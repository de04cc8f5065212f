//! The summary outputs [eq:summary-outputs]: the running peaks of the watched quantities, the
//! first time of each, and the 5 % settling times, taken in along the integration from the
//! solver's steps and dense output (the solver's extremum records), so that one step to the
//! stop time gives a launch's whole summary.

use crate::model::kinematics::{PHI_P, PHI_V, Y_P};
use crate::model::{Inputs, Model, State, STATES};
use crate::solver::extrema::{
    Along, Dense, Figure, Known, Linear, Measure, Point, Record, Roots, Spread, Track,
    SETTLING_SHARE,
};

/// The watched quantities, in the order of the summary table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Watched {
    StandY,
    StandPhi,
    StandW,
    StandAlpha,
    StandA,
    SightPhi,
    SightW,
    SightAlpha,
    LegF1,
    LegF2,
}

pub const WATCHED: usize = crate::model::outputs::SUMMARY_QUANTITIES;

impl Watched {
    pub const ALL: [Watched; WATCHED] = [
        Watched::StandY,
        Watched::StandPhi,
        Watched::StandW,
        Watched::StandAlpha,
        Watched::StandA,
        Watched::SightPhi,
        Watched::SightW,
        Watched::SightAlpha,
        Watched::LegF1,
        Watched::LegF2,
    ];

    /// The largest |f|, but the largest F for a leg (its peak load).
    pub const fn measure(self) -> Measure {
        match self {
            Watched::LegF1 | Watched::LegF2 => Measure::Max,
            _ => Measure::Abs,
        }
    }

    /// Whether the quantity's 5 % settling time is tracked: only where an output carries it
    /// (fmu/variables.rs holds its table to this), so that no crossing of a band is located
    /// that nothing reads.
    pub const fn settles(self) -> bool {
        matches!(
            self,
            Watched::StandPhi | Watched::SightPhi | Watched::StandA
        )
    }

    /// What the quantity's record keeps.
    pub const fn track(self) -> Track {
        Track {
            measure: self.measure(),
            settling: self.settles(),
        }
    }
}

/// The watched quantities as linear functions of the state and its rate (indexed by
/// [`Watched`]), with the components of the state whose second derivative their slopes need
/// (those of y' they use).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Functionals {
    linear: [Linear<STATES>; WATCHED],
    curved: [bool; STATES],
}

impl Functionals {
    fn new(linear: [Linear<STATES>; WATCHED]) -> Self {
        let mut curved = [false; STATES];
        for k in linear.iter().flat_map(|w| w.rates()) {
            curved[k] = true;
        }
        Self { linear, curved }
    }
    pub fn iter(&self) -> impl Iterator<Item = &Linear<STATES>> {
        self.linear.iter()
    }
    pub fn curved(&self) -> &[bool; STATES] {
        &self.curved
    }
}

impl std::ops::Index<usize> for Functionals {
    type Output = Linear<STATES>;
    fn index(&self, k: usize) -> &Linear<STATES> {
        &self.linear[k]
    }
}

/// The quantities as linear functions of the state and its rate under `inputs`.
pub fn functionals(model: &Model, inputs: &Inputs) -> Functionals {
    let legs = model.leg_reactions_linear(inputs);
    let leg = |(a, c): (State, f64)| Linear::new(a, State::zeros(), c);
    Functionals::new(Watched::ALL.map(|w| match w {
        Watched::StandY => Linear::state(Y_P),
        Watched::StandPhi => Linear::state(PHI_P),
        Watched::StandW => Linear::state(4 + PHI_P),
        Watched::StandAlpha => Linear::rate(4 + PHI_P),
        Watched::StandA => Linear::rate(4 + Y_P),
        Watched::SightPhi => Linear::state(PHI_V),
        Watched::SightW => Linear::state(4 + PHI_V),
        Watched::SightAlpha => Linear::rate(4 + PHI_V),
        Watched::LegF1 => leg(legs[0]),
        Watched::LegF2 => leg(legs[1]),
    }))
}

/// The records of every watched quantity, and the time up to which they hold.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Summary {
    pub records: [Record; WATCHED],
    pub until: f64,
}

impl Summary {
    /// The records of a run that starts at `p`.
    pub fn start(f: &Functionals, p: &Point<STATES>) -> Self {
        let mut records = [Record::default(); WATCHED];
        for (k, w) in Watched::ALL.iter().enumerate() {
            records[k] = Record::start(&f[k], w.track(), p);
        }
        Self {
            records,
            until: p.t,
        }
    }

    /// Every figure of every record into `out`, at the places [`Summary::slot`] gives.
    pub fn figures_into(&self, out: &mut [f64; 3 * WATCHED]) {
        for (k, r) in self.records.iter().enumerate() {
            out[3 * k..3 * k + 3].copy_from_slice(&r.figures());
        }
    }

    /// The place of `figure` of quantity `w` among the figures ([`Summary::figures_into`]).
    pub const fn slot(w: Watched, figure: Figure) -> usize {
        3 * w as usize + figure as usize
    }

    /// Takes in one point (an event's limit, a completed Model Exchange step).
    pub fn point(&mut self, f: &Functionals, p: &Point<STATES>) {
        for (k, w) in Watched::ALL.iter().enumerate() {
            self.records[k].point(&f[k], w.track(), p);
        }
        self.until = self.until.max(p.t);
    }

    /// Takes in a restart's point: the records end there (what lay beyond it, on a step left
    /// at a failed one, is integrated again from it) and take it in.
    pub fn restart(&mut self, f: &Functionals, p: &Point<STATES>) {
        self.until = p.t;
        self.point(f, p);
    }

    /// Takes in a stretch of a step whose dense output is `dense`, given (t, y, y', y'') at
    /// both ends, y' the one to count there (the equations' where known: at the step's ends
    /// and at an event, the left limit); `exact` evaluates the state's rate from the
    /// equations. Of the quantities, `settled` says which the step's bounds settle for these
    /// records ([`Settled`]): those the stretch leaves as they are are skipped, and those at
    /// or above the band throughout have the stretch's end as their settling time, which is
    /// what the stretch would give them.
    pub fn stretch(
        &mut self,
        f: &Functionals,
        dense: &dyn Dense<STATES>,
        ends: [(f64, &State, &State, &State); 2],
        exact: &mut dyn FnMut(f64, &State) -> State,
        settled: Settled,
    ) {
        let end = ends[1].0;
        self.settle_to(settled, end);
        let take_in = settled.take_in;
        for (k, w) in Watched::ALL.iter().enumerate() {
            if !take_in.contains(k) {
                continue;
            }
            let [a, b] = ends.map(|(t, x, dx, ddx)| {
                let (v, s) = f[k].value_slope(x, dx, ddx);
                (t, v, s)
            });
            self.records[k].step(&f[k], w.track(), [a, b], dense, Known::default(), exact);
        }
    }

    /// The records at `end` of the quantities `settled` settles by the bounds (those at or
    /// above the band throughout settle there; the others not taken in stay): the end of
    /// the stretch.
    pub fn settle_to(&mut self, settled: Settled, end: f64) {
        for k in settled.above.iter() {
            self.records[k].last_above = end;
        }
        self.until = end;
    }

    /// The figures at `t` inside a step whose bounds of each |f| are `bounds`, from the
    /// records at the step's start (these; `bounds` classified for them,
    /// [`StepBounds::for_step`]), for the quantities whose records the bounds settle:
    /// below 0.99 of its peak throughout, a quantity neither sets a peak nor (a uses-rate one)
    /// calls for the exact rate (and one whose settling is not tracked keeps its records);
    /// inside the band throughout, a settling time stays; outside it throughout, the settling
    /// time (or, with its value at the end at or above the band, whatever the turns) is the
    /// stretch's end. These are the figures the stretch would give, written into the
    /// bounds' figures ([`StepBounds::figures`]); returns the quantities whose figures it
    /// wrote (all of them, unless the figures held are of a read of the same records under
    /// the same classification: then only those the bounds leave to the point, whose
    /// figures are the only ones that move from point to point) and the quantities the
    /// bounds leave open, to be taken in by `figures_along` on their polynomials along the
    /// step (`bounds.along`), the ends the polynomials' values and slopes (a read inside a
    /// step needs no state or rate there). The records stay as they are.
    #[inline(always)] // into the read: a call for a few tests at most points
    pub fn figures_by_bounds(&self, bounds: &mut StepBounds, t: f64) -> (Quantities, Quantities) {
        let moving = bounds.above.union(bounds.above_if).union(bounds.open);
        let written = if bounds.figures_whole {
            moving
        } else {
            self.figures_into(&mut bounds.figures);
            bounds.figures_whole = true;
            Quantities::ALL
        };
        let settle = |k: usize| Self::slot(Watched::ALL[k], Figure::Settle);
        let mut open = bounds.open;
        bounds.settle_above(t);
        for k in bounds.above_if.iter() {
            // Above the band at t by the value there, less its margin; open otherwise.
            if bounds.along[k].value(t).abs() - MARGIN * bounds.abs[k].1 >= bounds.band[k] {
                bounds.figures[settle(k)] = t;
            } else {
                open.insert(k);
            }
        }
        (written, open)
    }

    /// The figures at `t` inside the step of the quantities in `which` (those the bounds
    /// leave open, [`Summary::figures_by_bounds`]), into the bounds' figures; whether all
    /// of them are finite.
    #[inline(always)]
    #[allow(clippy::eq_op)] // v − v: NaN for inf and NaN, 0 for a finite v
    pub fn figures_along(
        &self,
        f: &Functionals,
        dense: &dyn Dense<STATES>,
        bounds: &mut StepBounds,
        t: f64,
        exact: &mut dyn FnMut(f64, &State) -> State,
        which: Quantities,
    ) -> bool {
        // v − v is 0 for a finite v and NaN otherwise (as `fmi::all_finite`).
        let mut probe = 0.0;
        for k in which.iter() {
            let a = &bounds.along[k];
            // The start is the same for every read from these records (made once).
            if !bounds.start_made.contains(k) {
                let u = self.until;
                let (v, d) = a.value_slope(u);
                bounds.start[k] = (u, v, d);
                bounds.start_made.insert(k);
            }
            let (v, d) = a.value_slope(t);
            let ends = [bounds.start[k], (t, v, d)];
            // The roots located on this step's polynomial (none yet for a new step).
            if !bounds.roots_made.contains(k) {
                bounds.roots[k] = Roots::default();
                bounds.roots_made.insert(k);
            }
            let known = Known {
                along: Some(a),
                roots: Some(&mut bounds.roots[k]),
            };
            let mut record = self.records[k];
            record.step(&f[k], Watched::ALL[k].track(), ends, dense, known, exact);
            let figures = record.figures();
            bounds.figures[3 * k..3 * k + 3].copy_from_slice(&figures);
            probe += (figures[0] - figures[0]) + (figures[1] - figures[1]);
            probe += figures[2] - figures[2];
        }
        probe == 0.0
    }

    /// Whether the records are possible ones: each valid up to `until`, which lies within
    /// ±`bound`.
    pub fn is_valid(&self, bound: f64) -> bool {
        self.until.abs() <= bound
            && Watched::ALL
                .iter()
                .zip(&self.records)
                .all(|(w, r)| r.is_valid(w.track(), self.until) && r.time >= -bound)
    }
}

/// What [`StepBounds::settle_at`] made of a read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Settle {
    /// Written: the figures of these quantities moved (settling times only).
    Done(Quantities),
    /// Nothing written: the read is of the step and records of the last one, whose
    /// figures the bounds hold, but some quantity is left to the point.
    Open,
    /// Nothing written: another step or other records, or figures not held.
    Other,
}

/// What a stretch inside one step must do with each quantity: take it in on the dense output
/// (`take_in`), or give it the stretch's end as its settling time (`above`: at or above the
/// band throughout); the others keep their records.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Settled {
    pub take_in: Quantities,
    pub above: Quantities,
}

impl Settled {
    /// Every quantity taken in (nothing known of the step).
    pub const NOTHING: Settled = Settled {
        take_in: Quantities::ALL,
        above: Quantities(0),
    };
}

/// The margin for the rounding of the dense output where a stretch evaluates it.
const MARGIN: f64 = 1e-9;

/// A set of watched quantities (bit k for quantity k).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Quantities(u16);

impl Quantities {
    /// Every watched quantity.
    pub const ALL: Quantities = Quantities((1 << WATCHED) - 1);
    pub fn insert(&mut self, k: usize) {
        self.0 |= 1 << k;
    }
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
    pub fn contains(self, k: usize) -> bool {
        self.0 & (1 << k) != 0
    }
    pub fn union(self, other: Quantities) -> Quantities {
        Quantities(self.0 | other.0)
    }
    /// The quantities in the set, in order.
    pub fn iter(self) -> QuantitiesIter {
        QuantitiesIter(self.0)
    }
}

/// The quantities of a set, in order ([`Quantities::iter`]).
pub struct QuantitiesIter(u16);

impl Iterator for QuantitiesIter {
    type Item = usize;
    #[inline]
    fn next(&mut self) -> Option<usize> {
        if self.0 == 0 {
            return None;
        }
        let k = self.0.trailing_zeros() as usize;
        self.0 &= self.0 - 1;
        Some(k)
    }
}

/// What a step's bounds are made for: the step (start, end, accepted steps so far) and the
/// version of the records at its start, which is new whenever the inputs, and with them the
/// functionals the quantities' polynomials are made of, change (`Simulator::set_inputs`
/// brings the records up to the change).
pub type StepKey = (f64, f64, u64, u64);

/// Bounds of each watched |f| over one solver step, from its dense output: (lower, upper).
/// Made once a step, when the summary is first read inside it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepBounds {
    /// What they were made for.
    key: Option<StepKey>,
    /// The Bernstein bounds (lower, upper), made by the classification only for the
    /// quantities the coarse bounds ([`Linear::spread_bounds`]) leave open.
    abs: [(f64, f64); WATCHED],
    /// Each quantity along the step (made only for those the coarse bounds leave open:
    /// those in `above_if` or `open` among them), and the roots reads have located on it.
    pub along: [Along; WATCHED],
    roots: [Roots; WATCHED],
    /// The quantities whose roots are this step's (the others' are cleared when first used).
    roots_made: Quantities,
    /// What the bounds settle of the records at a read inside the step, for records with the
    /// peaks at the step's start, once made for a key (all it depends on; the peak, and so the
    /// band, stays below 0.99 of the peak): a quantity in none of the sets keeps its records
    /// (it settles and lies inside the band throughout, or it does not settle,
    /// [`Watched::settles`]); `above`, at or above the band throughout (the settling
    /// time is the read's time); `above_if`, above it at the read's time if |f| there, less
    /// the margin, reaches `band` (the band with its margin), else open; `open`, left to the
    /// stretch on the quantity's polynomial.
    above: Quantities,
    above_if: Quantities,
    open: Quantities,
    band: [f64; WATCHED],
    /// The figures the last read left ([`Summary::figures_by_bounds`]), and whether all of
    /// them were made under the present classification (not once the bounds are made or
    /// classified again, nor after a read outside a step or of figures not all finite).
    figures: [f64; 3 * WATCHED],
    figures_whole: bool,
    /// Each open quantity's (t, f, f') where the records end, for the quantities in
    /// `start_made` (made by the first read that takes one in, for the classification's
    /// records).
    start: [(f64, f64, f64); WATCHED],
    start_made: Quantities,
}

impl StepBounds {
    /// A read at `t` inside the step `key` (its records included) after a read of the same
    /// step and records, where the bounds leave no quantity open, not even at some point
    /// (none in `above_if` or `open`): the settling times of those at or above the band
    /// throughout become `t`, the other figures stay; returns those quantities (the figures
    /// written). Nothing written otherwise: [`Settle::Open`] for a read of the same step and
    /// records that leaves some quantity to the point, [`Settle::Other`] for any other.
    #[inline]
    pub fn settle_at(&mut self, key: StepKey, t: f64) -> Settle {
        if self.key != Some(key) || !self.figures_whole {
            return Settle::Other;
        }
        if !self.above_if.union(self.open).is_empty() {
            return Settle::Open;
        }
        self.settle_above(t);
        Settle::Done(self.above)
    }

    /// The settling times of the quantities at or above the band throughout become `t`.
    fn settle_above(&mut self, t: f64) {
        for k in self.above.iter() {
            self.figures[Summary::slot(Watched::ALL[k], Figure::Settle)] = t;
        }
    }

    /// The bounds for the step `key` of `dense` under functionals `f`, classified for reads
    /// inside the step from the records `start` at its start ([`Summary::figures_by_bounds`]),
    /// made if not held (for the step and records of their key).
    #[inline]
    pub fn for_step(
        &mut self,
        key: StepKey,
        f: &Functionals,
        dense: &dyn Dense<STATES>,
        start: &Summary,
    ) {
        if self.key != Some(key) {
            self.make(key, f, dense, start);
        }
    }

    /// Classifies each quantity: by the coarse bounds of how far the components it uses
    /// spread along the step ([`Linear::spread_bounds`]) where they settle it (below 0.99 of
    /// the peak, and for one that settles, inside the band or at or above it throughout), as
    /// its Bernstein bounds would; else its polynomial along the step is made (from the
    /// step's coefficient rows; from the components one by one where the step has none) and
    /// its Bernstein bounds classify it.
    #[inline(never)]
    fn make(&mut self, key: StepKey, f: &Functionals, dense: &dyn Dense<STATES>, start: &Summary) {
        (self.above, self.above_if, self.open) = Default::default();
        if let Some((t0, h, d)) = dense.coefficients() {
            let spread = Spread::of(h, d);
            for (k, w) in f.iter().enumerate() {
                let coarse = w.spread_bounds(&spread);
                if !self.settled_by(k, &start.records[k], coarse) {
                    self.along[k] = w.along_coefficients(t0, h, d);
                    self.classify_along(k, &start.records[k]);
                }
            }
        } else {
            for (k, w) in f.iter().enumerate() {
                self.along[k] = w.along_on(dense);
                self.classify_along(k, &start.records[k]);
            }
        }
        self.key = Some(key);
        self.roots_made = Quantities::default();
        self.figures_whole = false;
        self.start_made = Quantities::default();
    }

    /// Whether the coarse bounds (lower, upper) of |f| settle quantity `k` from the record
    /// `r` (it is then in `above` or in none of the sets).
    #[inline(always)]
    fn settled_by(&mut self, k: usize, r: &Record, (lo, hi): (f64, f64)) -> bool {
        let below_peak = hi <= 0.99 * r.peak; // not for a bound that is NaN
        if !below_peak {
            return false;
        }
        if !Watched::ALL[k].settles() {
            return true;
        }
        let band = SETTLING_SHARE * r.peak.abs();
        if hi * (1.0 + MARGIN) < band {
            return true;
        }
        if lo >= band * (1.0 + MARGIN) {
            self.above.insert(k);
            return true;
        }
        false
    }

    /// Classifies quantity `k` from the record `r` by the Bernstein bounds of its
    /// polynomial along the step.
    fn classify_along(&mut self, k: usize, r: &Record) {
        let band = SETTLING_SHARE * r.peak.abs();
        let settles = Watched::ALL[k].settles();
        self.abs[k] = self.along[k].poly.bounds();
        let (lo, hi) = self.abs[k];
        if hi.is_nan() || hi > 0.99 * r.peak {
            self.open.insert(k);
        } else if !settles || hi * (1.0 + MARGIN) < band {
        } else if lo >= band * (1.0 + MARGIN) {
            self.above.insert(k);
        } else {
            self.above_if.insert(k);
            self.band[k] = band * (1.0 + MARGIN);
        }
    }

    /// The figures of the last read (each at its place, [`Summary::slot`]).
    pub fn figures(&self) -> &[f64; 3 * WATCHED] {
        &self.figures
    }

    /// Whether every figure held is finite.
    pub fn figures_finite(&self) -> bool {
        fmi::all_finite(&self.figures)
    }

    /// What the bounds settle of a stretch from where the records stand to a time inside the
    /// step `key` (its records included; the bounds cover the whole step, so any stretch of it):
    /// the quantities in none of the classification's sets keep their records, those at or
    /// above the band throughout get the stretch's end as their settling time, and the
    /// others are taken in ([`Summary::stretch`]). Nothing, unless the bounds are this step's
    /// classified for these records.
    pub fn settled(&self, key: StepKey) -> Settled {
        if self.key != Some(key) {
            return Settled::NOTHING;
        }
        Settled {
            take_in: self.above_if.union(self.open),
            above: self.above,
        }
    }

    /// Forgets which records the figures were made from: the next read writes all of them.
    pub fn forget_figures(&mut self) {
        self.figures_whole = false;
    }

    /// The figures `summary` gives, whole (a read outside a step).
    pub fn set_figures(&mut self, summary: &Summary) {
        summary.figures_into(&mut self.figures);
        self.figures_whole = false;
    }
}

impl Default for StepBounds {
    fn default() -> Self {
        Self {
            key: None,
            abs: [(0.0, 0.0); WATCHED],
            along: [Along::constant(0.0, 0.0); WATCHED],
            roots: [Roots::default(); WATCHED],
            roots_made: Quantities::default(),
            above: Quantities::default(),
            above_if: Quantities::default(),
            open: Quantities::default(),
            band: [0.0; WATCHED],
            figures: [0.0; 3 * WATCHED],
            figures_whole: false,
            start: [(0.0, 0.0, 0.0); WATCHED],
            start_made: Quantities::default(),
        }
    }
}
