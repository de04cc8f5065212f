//! The variable table of the FMU: written once, here. Value references are positions in it;
//! the model description, the GUID and the Get/Set dispatch all read it.

use fmi2::{Causality, Initial, VarInfo, VarKind, Variability};

use crate::model::{Inputs, Outputs, ParamSpec, Params, Range, PARAMS};

/// How a variable's value is reached.
#[derive(Clone, Copy)]
pub enum Access {
    Param(fn(&Params) -> f64, fn(&mut Params, f64)),
    Input(fn(&Inputs) -> f64, fn(&mut Inputs, f64)),
    Real(fn(&Outputs) -> f64),
    Integer(fn(&Outputs) -> i32),
}

/// One scalar variable.
#[derive(Clone, Copy)]
pub struct Variable {
    pub name: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: &'static str,
    pub description: &'static str,
    /// Start value (parameters and inputs).
    pub start: Option<f64>,
    pub range: Option<Range>,
    /// The inputs this output depends on directly (feed-through).
    pub feedthrough: &'static [&'static str],
    pub access: Access,
}

impl Variable {
    pub fn kind(&self) -> VarKind {
        match self.access {
            Access::Integer(_) => VarKind::Integer,
            _ => VarKind::Real,
        }
    }
    pub fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output => Some(Initial::Calculated),
            _ => None,
        }
    }
    pub fn info(&self) -> VarInfo {
        VarInfo {
            name: self.name,
            kind: self.kind(),
            causality: self.causality,
            variability: self.variability,
            initial: self.initial(),
        }
    }
}

const GROUND: &[&str] = &["ground.y1", "ground.y2", "ground.v1", "ground.v2"];

macro_rules! input {
    ($name:literal, $unit:literal, $field:ident, $desc:literal) => {
        Variable {
            name: $name,
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit: $unit,
            description: $desc,
            start: Some(0.0),
            range: None,
            feedthrough: &[],
            access: Access::Input(|i| i.$field, |i, v| i.$field = v),
        }
    };
}

macro_rules! output {
    ($name:literal, $var:ident, $unit:literal, $feed:expr, $get:expr, $desc:literal) => {
        Variable {
            name: $name,
            causality: Causality::Output,
            variability: Variability::$var,
            unit: $unit,
            description: $desc,
            start: None,
            range: None,
            feedthrough: $feed,
            access: Access::Real($get),
        }
    };
}

const INPUTS: &[Variable] = &[
    input!(
        "ground.y1",
        "m",
        y1,
        "vertical ground displacement under the front leg"
    ),
    input!(
        "ground.y2",
        "m",
        y2,
        "vertical ground displacement under the rear leg"
    ),
    input!(
        "ground.v1",
        "m/s",
        v1,
        "rate of ground.y1 (used by the front leg damper)"
    ),
    input!(
        "ground.v2",
        "m/s",
        v2,
        "rate of ground.y2 (used by the rear leg damper)"
    ),
];

const OUTPUTS: &[Variable] = &[
    output!(
        "stand.y",
        Continuous,
        "m",
        &[],
        |o| o.stand_y,
        "vertical displacement of the stand centre of mass S_p from static equilibrium"
    ),
    output!(
        "stand.v",
        Continuous,
        "m/s",
        &[],
        |o| o.stand_v,
        "vertical velocity of S_p"
    ),
    output!(
        "stand.a",
        Continuous,
        "m/s2",
        GROUND,
        |o| o.stand_a,
        "absolute vertical acceleration of S_p (the accelerometer signal)"
    ),
    output!(
        "stand.phi",
        Continuous,
        "rad",
        &[],
        |o| o.stand_phi,
        "stand pitch angle, positive nose-up"
    ),
    output!(
        "stand.w",
        Continuous,
        "rad/s",
        &[],
        |o| o.stand_w,
        "stand pitch rate"
    ),
    output!(
        "stand.alpha",
        Continuous,
        "rad/s2",
        GROUND,
        |o| o.stand_alpha,
        "stand pitch acceleration"
    ),
    output!(
        "sight.phi",
        Continuous,
        "rad",
        &[],
        |o| o.sight_phi,
        "sight pitch angle from its static attitude"
    ),
    output!(
        "sight.w",
        Continuous,
        "rad/s",
        &[],
        |o| o.sight_w,
        "sight pitch rate"
    ),
    output!(
        "sight.alpha",
        Continuous,
        "rad/s2",
        GROUND,
        |o| o.sight_alpha,
        "sight pitch acceleration"
    ),
    output!(
        "missile.x",
        Continuous,
        "m",
        &[],
        |o| o.missile_x,
        "missile centre of mass along the tube from the hinge (held at its exit value after exit)"
    ),
    output!(
        "missile.v",
        Continuous,
        "m/s",
        &[],
        |o| o.missile_v,
        "missile velocity along the tube"
    ),
    output!(
        "missile.a",
        Continuous,
        "m/s2",
        GROUND,
        |o| o.missile_a,
        "missile acceleration along the tube"
    ),
    output!(
        "missile.m",
        Continuous,
        "kg",
        &[],
        |o| o.missile_m,
        "current missile mass"
    ),
    output!(
        "missile.J",
        Continuous,
        "kg.m2",
        &[],
        |o| o.missile_j,
        "current missile transverse inertia"
    ),
    output!(
        "motor.thrust",
        Continuous,
        "N",
        &[],
        |o| o.thrust,
        "current booster thrust"
    ),
    output!(
        "legs.F1",
        Continuous,
        "N",
        &["ground.y1", "ground.v1"],
        |o| o.leg_f1,
        "ground reaction under the front leg, positive up, static load included"
    ),
    output!(
        "legs.F2",
        Continuous,
        "N",
        &["ground.y2", "ground.v2"],
        |o| o.leg_f2,
        "ground reaction under the rear leg, positive up, static load included"
    ),
    Variable {
        name: "missile.phase",
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit: "",
        description: "0 held on the stop, 1 moving in the tube, 2 left the tube",
        start: None,
        range: None,
        feedthrough: &[],
        access: Access::Integer(|o| o.phase as i32),
    },
    output!(
        "missile.tRelease",
        Discrete,
        "s",
        &[],
        |o| o.release_time,
        "time the missile left its stop (0 until then)"
    ),
    output!(
        "missile.tExit",
        Discrete,
        "s",
        &[],
        |o| o.exit.time,
        "exit time from the tube (0 until exit)"
    ),
    output!(
        "missile.vExit",
        Discrete,
        "m/s",
        &[],
        |o| o.exit.speed,
        "exit speed along the tube (0 until exit)"
    ),
    output!(
        "sight.phiExit",
        Discrete,
        "rad",
        &[],
        |o| o.exit.sight_phi,
        "sight angle at the exit instant, the launch disturbance (0 until exit)"
    ),
    output!(
        "sight.wExit",
        Discrete,
        "rad/s",
        &[],
        |o| o.exit.sight_w,
        "sight rate at the exit instant (0 until exit)"
    ),
];

const fn parameter(p: &ParamSpec) -> Variable {
    Variable {
        name: p.name,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        unit: p.unit,
        description: p.description,
        start: Some(p.default),
        range: Some(p.range),
        feedthrough: &[],
        access: Access::Param(p.get, p.set),
    }
}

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

pub fn variable(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

/// The value reference of the variable called `name`.
pub fn value_reference(name: &str) -> Option<u32> {
    VARIABLES
        .iter()
        .position(|v| v.name == name)
        .map(|i| i as u32)
}

const fn fnv(mut h: u64, bytes: &[u8]) -> u64 {
    let mut i = 0;
    while i < bytes.len() {
        h = (h ^ bytes[i] as u64).wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

/// FNV-1a over everything in the table an importer relies on: names, references, types,
/// causalities, variabilities and units, with separators.
const fn table_hash(seed: u64) -> u64 {
    let mut h = fnv(seed, super::MODEL_IDENTIFIER.as_bytes());
    let mut i = 0;
    while i < COUNT {
        let v = &VARIABLES[i];
        h = fnv(h, b"\n");
        h = fnv(h, v.name.as_bytes());
        h = fnv(h, &(i as u32).to_le_bytes());
        h = fnv(
            h,
            if matches!(v.access, Access::Integer(_)) {
                b"Integer"
            } else {
                b"Real"
            },
        );
        h = fnv(h, v.causality.as_str().as_bytes());
        h = fnv(h, v.variability.as_str().as_bytes());
        h = fnv(h, b"|");
        h = fnv(h, v.unit.as_bytes());
        i += 1;
    }
    h
}

const GUID_BYTES: [u8; 38] = {
    let a = table_hash(0xcbf2_9ce4_8422_2325);
    let b = table_hash(0x8422_2325_cbf2_9ce4);
    let hex = b"0123456789abcdef";
    let mut out = [b'-'; 38];
    out[0] = b'{';
    out[37] = b'}';
    // 32 hex digits of a then b, with dashes after 8, 12, 16 and 20 digits.
    let mut digit = 0;
    let mut pos = 1;
    while digit < 32 {
        if digit == 8 || digit == 12 || digit == 16 || digit == 20 {
            pos += 1;
        }
        let word = if digit < 16 { a } else { b };
        let nibble = (word >> (60 - 4 * (digit % 16))) & 0xf;
        out[pos] = hex[nibble as usize];
        digit += 1;
        pos += 1;
    }
    out
};

/// The GUID: a hash of the variable table, fixed at compile time.
pub static GUID: &str = match std::str::from_utf8(&GUID_BYTES) {
    Ok(s) => s,
    Err(_) => panic!("GUID is ASCII"),
};
