//! The variable table of the FMU: written once, here, one line per variable. Value
//! references are positions in it; the model descriptions (FMI 2.0 and 3.0), the GUID and
//! instantiation token, the Get/Set dispatch, the continuous states of Model Exchange and the
//! directional derivatives all read it. Which variable is whose derivative is said once, by
//! `.der(state)`; the states are [`STATES`], in the order of the model's state vector.

use fmi::{Causality, VarKind, Variability};

use crate::model::{Inputs, Outputs, ParamSpec, Params, PARAMS, STATE_SCALES};
use crate::simulation::watch::Watched as W;
use crate::solver::extrema::Figure::{self, Peak, PeakTime, Settle};

/// How a variable's value is reached.
#[derive(Clone, Copy, Debug)]
pub enum Access {
    Param(fn(&Params) -> f64, fn(&mut Params, f64)),
    Input(fn(&Inputs) -> f64, fn(&mut Inputs, f64)),
    Real(fn(&Outputs) -> f64),
    /// A Real output that holds still once the missile has left the tube (an exit or release
    /// value, the motor frozen at the exit, a rate of a frozen state): after the exit, made
    /// at the first read and kept while steps go on ([`held`]).
    Held(fn(&Outputs) -> f64),
    /// A summary output [eq:summary-outputs]: a figure of a watched quantity's record, made
    /// only when one is read.
    Summary(W, Figure),
    Integer(fn(&Outputs) -> i32),
}

impl Access {
    /// The getter of a Real output or local (of one that moves or one that is held).
    pub const fn output(&self) -> Option<fn(&Outputs) -> f64> {
        match *self {
            Access::Real(get) | Access::Held(get) => Some(get),
            _ => None,
        }
    }
}

pub type Variable = fmi::Variable<Access>;

/// The continuous states, in the order of the model's state vector [q, q̇], with their
/// nominal magnitudes.
pub const STATES: [(&str, f64); 8] = [
    ("stand.y", STATE_SCALES[0]),
    ("stand.phi", STATE_SCALES[1]),
    ("sight.phi", STATE_SCALES[2]),
    ("missile.x", STATE_SCALES[3]),
    ("stand.v", STATE_SCALES[4]),
    ("stand.w", STATE_SCALES[5]),
    ("sight.w", STATE_SCALES[6]),
    ("missile.v", STATE_SCALES[7]),
];

/// Everything an acceleration depends on: every state and every input.
const ALL: &[&str] = &[
    "stand.y",
    "stand.phi",
    "sight.phi",
    "missile.x",
    "stand.v",
    "stand.w",
    "sight.w",
    "missile.v",
    "ground.y1",
    "ground.y2",
    "ground.v1",
    "ground.v2",
];
const LEG1: &[&str] = &[
    "stand.y",
    "stand.phi",
    "stand.v",
    "stand.w",
    "ground.y1",
    "ground.v1",
];
const LEG2: &[&str] = &[
    "stand.y",
    "stand.phi",
    "stand.v",
    "stand.w",
    "ground.y2",
    "ground.v2",
];

const fn row(
    causality: Causality,
    variability: Variability,
    unit: &'static str,
    access: Access,
    name: &'static str,
    desc: &'static str,
) -> Variable {
    let kind = match access {
        Access::Integer(_) => VarKind::Int32,
        _ => VarKind::Float64,
    };
    fmi::Variable::new(name, kind, causality, variability, access, desc).unit(unit)
}
const fn input(
    name: &'static str,
    unit: &'static str,
    bound: f64,
    get: fn(&Inputs) -> f64,
    set: fn(&mut Inputs, f64),
    desc: &'static str,
) -> Variable {
    row(
        Causality::Input,
        Variability::Continuous,
        unit,
        Access::Input(get, set),
        name,
        desc,
    )
    .start(0.0)
    .range(-bound, bound)
}
/// A continuous output.
const fn out(
    name: &'static str,
    unit: &'static str,
    get: fn(&Outputs) -> f64,
    desc: &'static str,
) -> Variable {
    row(
        Causality::Output,
        Variability::Continuous,
        unit,
        Access::Real(get),
        name,
        desc,
    )
}
/// A discrete output: an event value, set at the release or the exit and held after the exit.
const fn event(
    name: &'static str,
    unit: &'static str,
    get: fn(&Outputs) -> f64,
    desc: &'static str,
) -> Variable {
    row(
        Causality::Output,
        Variability::Discrete,
        unit,
        Access::Held(get),
        name,
        desc,
    )
}
/// A summary output: a running peak, its time or a settling time (continuous: it changes
/// between events, but depends on no state or input directly).
const fn watch(
    name: &'static str,
    unit: &'static str,
    quantity: W,
    figure: Figure,
    desc: &'static str,
) -> Variable {
    row(
        Causality::Output,
        Variability::Continuous,
        unit,
        Access::Summary(quantity, figure),
        name,
        desc,
    )
    .on(&[])
}
/// `v`, a Real output or local that holds still once the missile has left the tube
/// ([`Access::Held`]).
const fn held(mut v: Variable) -> Variable {
    match v.access {
        Access::Real(get) => v.access = Access::Held(get),
        _ => panic!("held(...) marks a Real output or local"),
    }
    v
}
/// A continuous local.
const fn local(
    name: &'static str,
    unit: &'static str,
    get: fn(&Outputs) -> f64,
    desc: &'static str,
) -> Variable {
    row(
        Causality::Local,
        Variability::Continuous,
        unit,
        Access::Real(get),
        name,
        desc,
    )
}

use crate::model::{GROUND_DISPLACEMENT_MAX as Y_MAX, GROUND_RATE_MAX as V_MAX};

#[rustfmt::skip]
const INPUTS: &[Variable] = &[
    input("ground.y1", "m",   Y_MAX, |i| i.y1, |i, v| i.y1 = v, "vertical ground displacement under the front leg"),
    input("ground.y2", "m",   Y_MAX, |i| i.y2, |i, v| i.y2 = v, "vertical ground displacement under the rear leg"),
    input("ground.v1", "m/s", V_MAX, |i| i.v1, |i, v| i.v1 = v, "rate of ground.y1 (used by the front leg damper)"),
    input("ground.v2", "m/s", V_MAX, |i| i.v2, |i, v| i.v2 = v, "rate of ground.y2 (used by the rear leg damper)"),
];

#[rustfmt::skip]
const OUTPUTS: &[Variable] = &[
    out("stand.y",      "m",      |o| o.stand_y,     "vertical displacement of the stand centre of mass S_p from static equilibrium").on(&["stand.y"]),
    out("stand.v",      "m/s",    |o| o.stand_v,     "vertical velocity of S_p").on(&["stand.v"]).der("stand.y"),
    out("stand.a",      "m/s2",   |o| o.stand_a,     "absolute vertical acceleration of S_p (the accelerometer signal)").on(ALL).der("stand.v"),
    out("stand.phi",    "rad",    |o| o.stand_phi,   "stand pitch angle, positive nose-up").on(&["stand.phi"]),
    out("stand.w",      "rad/s",  |o| o.stand_w,     "stand pitch rate").on(&["stand.w"]).der("stand.phi"),
    out("stand.alpha",  "rad/s2", |o| o.stand_alpha, "stand pitch acceleration").on(ALL).der("stand.w"),
    out("sight.phi",    "rad",    |o| o.sight_phi,   "sight pitch angle from its static attitude").on(&["sight.phi"]),
    out("sight.w",      "rad/s",  |o| o.sight_w,     "sight pitch rate").on(&["sight.w"]).der("sight.phi"),
    out("sight.alpha",  "rad/s2", |o| o.sight_alpha, "sight pitch acceleration").on(ALL).der("sight.w"),
    out("missile.x",    "m",      |o| o.missile_x,   "missile centre of mass along the tube from the hinge (held at its exit value after exit)").on(&["missile.x"]),
    out("missile.v",    "m/s",    |o| o.missile_v,   "missile velocity along the tube (held at the exit speed after exit)").on(&["missile.v"]),
    held(out("missile.a",    "m/s2",   |o| o.missile_a,   "missile acceleration along the tube (held at its exit value after exit)").on(ALL)),
    held(out("missile.m",    "kg",     |o| o.missile_m,   "current missile mass")),
    held(out("missile.J",    "kg.m2",  |o| o.missile_j,   "current missile transverse inertia")),
    held(out("motor.thrust", "N",      |o| o.thrust,      "current booster thrust")),
    out("legs.F1",      "N",      |o| o.leg_f1,      "ground reaction under the front leg, positive up, static load included").on(LEG1),
    out("legs.F2",      "N",      |o| o.leg_f2,      "ground reaction under the rear leg, positive up, static load included").on(LEG2),
    event("missile.tRelease", "s",     |o| o.release_time,   "time the missile left its stop (0 until then)"),
    event("missile.tExit",    "s",     |o| o.exit.time,      "exit time from the tube (0 until exit)"),
    event("missile.vExit",    "m/s",   |o| o.exit.speed,     "exit speed along the tube (0 until exit)"),
    event("sight.phiExit",    "rad",   |o| o.exit.sight_phi, "sight angle at the exit instant, the launch disturbance (0 until exit)"),
    event("sight.wExit",      "rad/s", |o| o.exit.sight_w,   "sight rate at the exit instant (0 until exit)"),
    out("sensor.aAlong",  "m/s2", |o| o.sensor_along,  "virtual accelerometer at (sensor.along, sensor.across) on the stand: specific force along the stand's x axis, zeroed at rest").on(ALL),
    out("sensor.aAcross", "m/s2", |o| o.sensor_across, "virtual accelerometer: specific force along the stand's up axis, zeroed at rest").on(ALL),
    watch("stand.yMax", "m", W::StandY, Peak, "largest |stand.y| so far, on the continuous trajectory"),
    watch("stand.yMaxTime", "s", W::StandY, PeakTime, "first time stand.yMax was reached"),
    watch("stand.phiMax", "rad", W::StandPhi, Peak, "largest |stand.phi| so far, on the continuous trajectory"),
    watch("stand.phiMaxTime", "s", W::StandPhi, PeakTime, "first time stand.phiMax was reached"),
    watch("stand.wMax", "rad/s", W::StandW, Peak, "largest |stand.w| so far, on the continuous trajectory"),
    watch("stand.wMaxTime", "s", W::StandW, PeakTime, "first time stand.wMax was reached"),
    watch("stand.alphaMax", "rad/s2", W::StandAlpha, Peak, "largest |stand.alpha| so far, on the continuous trajectory"),
    watch("stand.alphaMaxTime", "s", W::StandAlpha, PeakTime, "first time stand.alphaMax was reached"),
    watch("stand.aMax", "m/s2", W::StandA, Peak, "largest |stand.a| so far, on the continuous trajectory"),
    watch("stand.aMaxTime", "s", W::StandA, PeakTime, "first time stand.aMax was reached"),
    watch("sight.phiMax", "rad", W::SightPhi, Peak, "largest |sight.phi| so far, on the continuous trajectory"),
    watch("sight.phiMaxTime", "s", W::SightPhi, PeakTime, "first time sight.phiMax was reached"),
    watch("sight.wMax", "rad/s", W::SightW, Peak, "largest |sight.w| so far, on the continuous trajectory"),
    watch("sight.wMaxTime", "s", W::SightW, PeakTime, "first time sight.wMax was reached"),
    watch("sight.alphaMax", "rad/s2", W::SightAlpha, Peak, "largest |sight.alpha| so far, on the continuous trajectory"),
    watch("sight.alphaMaxTime", "s", W::SightAlpha, PeakTime, "first time sight.alphaMax was reached"),
    watch("legs.F1Max", "N", W::LegF1, Peak, "largest legs.F1 so far (the front leg's peak load), on the continuous trajectory"),
    watch("legs.F1MaxTime", "s", W::LegF1, PeakTime, "first time legs.F1Max was reached"),
    watch("legs.F2Max", "N", W::LegF2, Peak, "largest legs.F2 so far (the rear leg's peak load), on the continuous trajectory"),
    watch("legs.F2MaxTime", "s", W::LegF2, PeakTime, "first time legs.F2Max was reached"),
    watch("stand.phiSettle", "s", W::StandPhi, Settle, "5 % settling time of stand.phi: the last time |stand.phi| was at or above 5 % of its peak (the current time while it still is)"),
    watch("sight.phiSettle", "s", W::SightPhi, Settle, "5 % settling time of sight.phi: the last time |sight.phi| was at or above 5 % of its peak (the current time while it still is)"),
    watch("stand.aSettle", "s", W::StandA, Settle, "5 % settling time of stand.a: the last time |stand.a| was at or above 5 % of its peak (the current time while it still is)"),
    // Last, the Int32 output and the locals: the Real outputs are one block of value
    // references, which a read of all of them copies in one piece.
    row(Causality::Output, Variability::Discrete, "", Access::Integer(|o| o.phase as i32), "missile.phase", "0 held on the stop, 1 moving in the tube, 2 left the tube").range(0.0, 2.0),
    held(local("der(missile.x)", "m/s",  |o| o.der_missile_x, "time derivative of the state missile.x (zero while held and after exit)").on(&["missile.v"]).der("missile.x")),
    held(local("der(missile.v)", "m/s2", |o| o.der_missile_v, "time derivative of the state missile.v (zero while held and after exit)").on(ALL).der("missile.v")),
];

const fn parameter(p: &ParamSpec) -> Variable {
    let v = row(
        Causality::Parameter,
        Variability::Fixed,
        p.unit,
        Access::Param(p.get, p.set),
        p.name,
        p.description,
    )
    .start(p.default);
    v.range(p.range.min, p.range.max)
}

// The settling times among the outputs are exactly those the watch tracks
// (`Watched::settles`): one for each quantity it tracks them for, none for another (whose
// crossings of the band it does not locate).
const _: () = {
    let mut k = 0;
    while k < W::ALL.len() {
        let (mut outputs, mut i) = (0, 0);
        while i < OUTPUTS.len() {
            if let Access::Summary(w, Settle) = OUTPUTS[i].access {
                if w as usize == W::ALL[k] as usize {
                    outputs += 1;
                }
            }
            i += 1;
        }
        assert!(
            outputs == W::ALL[k].settles() as usize,
            "a settling-time output for each quantity whose settling the watch tracks, and for no other"
        );
        k += 1;
    }
};

const COUNT: usize = PARAMS.len() + INPUTS.len() + OUTPUTS.len();

/// Every variable, in value-reference order: parameters, inputs, outputs. Built at compile
/// time (no heap: nothing is left behind when the library is unloaded).
pub static VARIABLES: [Variable; COUNT] = {
    let mut all = [parameter(&PARAMS[0]); COUNT];
    let mut i = 0;
    while i < COUNT {
        all[i] = if i < PARAMS.len() {
            parameter(&PARAMS[i])
        } else if i < PARAMS.len() + INPUTS.len() {
            INPUTS[i - PARAMS.len()]
        } else {
            OUTPUTS[i - PARAMS.len() - INPUTS.len()]
        };
        i += 1;
    }
    all
};

/// For each variable, its index in the state vector if it is a state (derived from
/// [`STATES`]); checked at compile time: every state has exactly one derivative.
pub static STATE_OF: [Option<usize>; COUNT] = {
    let _ = fmi::variable::derivative_refs(&VARIABLES, &STATES);
    let mut out = [None; COUNT];
    let mut i = 0;
    while i < COUNT {
        out[i] = fmi::variable::state_index(&STATES, VARIABLES[i].name);
        i += 1;
    }
    out
};

pub fn variable(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// The Real outputs: (value reference, variable), in table order.
pub fn real_outputs() -> impl Iterator<Item = (u32, &'static Variable)> {
    VARIABLES
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output && v.kind == VarKind::Float64)
        .map(|(i, v)| (i as u32, v))
}

/// The outputs whose final values sum up a launch: the event values (the discrete Real
/// outputs: release, exit time, speed and disturbance) and the summary outputs
/// [eq:summary-outputs] (peaks, their times, settling times), in table order.
pub fn summary_outputs() -> impl Iterator<Item = (u32, &'static Variable)> {
    real_outputs().filter(|(_, v)| {
        v.variability == Variability::Discrete || matches!(v.access, Access::Summary(..))
    })
}

/// The Real outputs but the summary watch's (peaks, their times, settling times): the
/// signals of the launch, in table order.
pub fn signal_outputs() -> impl Iterator<Item = (u32, &'static Variable)> {
    real_outputs().filter(|(_, v)| !matches!(v.access, Access::Summary(..)))
}

/// The value reference of the variable called `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    fmi::variable::position(&VARIABLES, name).map(|i| i as u32)
}

const TOKEN_BYTES: [u8; 38] = fmi::token_bytes(super::MODEL_IDENTIFIER, &VARIABLES);

/// The GUID (FMI 2.0) and instantiation token (FMI 3.0): a hash of the variable table,
/// fixed at compile time.
pub const GUID: &str = fmi::token_str(&TOKEN_BYTES);
