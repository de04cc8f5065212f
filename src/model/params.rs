//! Model parameters: the one table of names, units, ranges, defaults and descriptions,
//! the relations between parameters, and their validation into a typed error.
//!
//! Defaults are the "RBS-70 (paper-calibrated)" set [eq:defaults]; ranges and relations
//! [eq:ranges]. Every range is a closed interval [min, max] (an end may be unbounded): the
//! same two numbers are what `fmi2SetReal` accepts and what the model description declares,
//! so a tool that sets a parameter to its declared min or max is accepted.

use std::f64::consts::FRAC_PI_2;
use std::fmt;

/// The closed interval a parameter must lie in: `min <= v <= max`, `v` finite. An unbounded
/// end is ±∞ (no `min` or `max` in the model description).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
}

impl Range {
    /// Any finite value.
    pub const ANY: Range = Range {
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
    };

    /// [min, max].
    pub const fn closed(min: f64, max: f64) -> Range {
        Range { min, max }
    }

    /// [min, ∞).
    pub const fn at_least(min: f64) -> Range {
        Range {
            min,
            max: f64::INFINITY,
        }
    }

    pub fn contains(self, v: f64) -> bool {
        v.is_finite() && self.min <= v && v <= self.max
    }

    /// The bounds a model description declares (None for an unbounded end).
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        (
            Some(self.min).filter(|v| v.is_finite()),
            Some(self.max).filter(|v| v.is_finite()),
        )
    }
}

/// `[min, max]` with the numbers exactly as the model description prints them (Rust's
/// shortest round-trip form); an unbounded end is written `-inf` or `inf` with an open bracket.
impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.bounds() {
            (Some(lo), Some(hi)) => write!(f, "[{lo}, {hi}]"),
            (Some(lo), None) => write!(f, "[{lo}, inf)"),
            (None, Some(hi)) => write!(f, "(-inf, {hi}]"),
            (None, None) => f.write_str("(-inf, inf)"),
        }
    }
}

/// A relation between parameters that no single range can express, checked when the
/// simulation is built (at `fmi2ExitInitializationMode`).
#[derive(Debug)]
pub struct Relation {
    /// The relation in parameter names, as the error message and the descriptions name it.
    pub formula: &'static str,
    /// What it means.
    pub meaning: &'static str,
    /// The parameters it involves (each one's description names the relation).
    pub params: &'static [&'static str],
    /// The values that break it, in words; None while it holds.
    broken: fn(&Params) -> Option<String>,
}

impl Relation {
    /// The values that break the relation, in words; None while it holds.
    pub fn broken(&self, p: &Params) -> Option<String> {
        (self.broken)(p)
    }
}

/// Propellant burnt over the whole burn [kg]: motor.F (motor.tBurn - motor.tRise/2) / motor.ve.
pub fn propellant(p: &Params) -> f64 {
    p.motor_f * (p.motor_t_burn - 0.5 * p.motor_t_rise) / p.motor_ve
}

/// The relations checked after the ranges, in this order [eq:ranges].
pub const RELATIONS: &[Relation] = &[
    Relation {
        formula: "motor.tRise <= motor.tBurn",
        meaning: "the thrust reaches its plateau before burn-out",
        params: &["motor.tRise", "motor.tBurn"],
        broken: |p| {
            (p.motor_t_rise > p.motor_t_burn).then(|| {
                format!(
                    "motor.tRise = {} > motor.tBurn = {}",
                    p.motor_t_rise, p.motor_t_burn
                )
            })
        },
    },
    Relation {
        formula: "motor.F*(motor.tBurn - motor.tRise/2)/motor.ve < missile.m0",
        meaning:
            "the propellant burnt over the whole burn is less than the missile's mass at ignition",
        params: &[
            "motor.F",
            "motor.tBurn",
            "motor.tRise",
            "motor.ve",
            "missile.m0",
        ],
        broken: |p| {
            let burnt = propellant(p);
            (burnt >= p.missile_m0).then(|| {
                format!(
                    "propellant burnt = {burnt} kg >= missile.m0 = {} kg",
                    p.missile_m0
                )
            })
        },
    },
];

/// A parameter set the model refuses.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamError {
    /// A value outside its range.
    Range {
        /// The parameter's name, as in the variable table.
        name: &'static str,
        value: f64,
        range: Range,
    },
    /// A relation between parameters that does not hold.
    Relation {
        formula: &'static str,
        meaning: &'static str,
        /// The values that break it.
        detail: String,
    },
}

impl ParamError {
    /// The parameter out of range, or the formula of the broken relation.
    pub fn subject(&self) -> &'static str {
        match self {
            ParamError::Range { name, .. } => name,
            ParamError::Relation { formula, .. } => formula,
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamError::Range { name, value, range } => {
                write!(f, "parameter {name} = {value} is outside its range {range}")
            }
            ParamError::Relation {
                formula,
                meaning,
                detail,
            } => write!(f, "relation {formula} does not hold ({meaning}): {detail}"),
        }
    }
}

impl std::error::Error for ParamError {}

/// Description of one parameter: everything but its value.
#[derive(Clone, Copy)]
pub struct ParamSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub range: Range,
    pub default: f64,
    pub description: &'static str,
    pub get: fn(&Params) -> f64,
    pub set: fn(&mut Params, f64),
}

impl ParamSpec {
    /// Checks `value` against this parameter's range.
    pub fn check(&self, value: f64) -> Result<(), ParamError> {
        if self.range.contains(value) {
            Ok(())
        } else {
            Err(ParamError::Range {
                name: self.name,
                value,
                range: self.range,
            })
        }
    }

    /// The relations that involve this parameter.
    pub fn relations(&self) -> impl Iterator<Item = &'static Relation> + '_ {
        RELATIONS.iter().filter(|r| r.params.contains(&self.name))
    }
}

macro_rules! parameters {
    ($( $field:ident : $name:literal, $unit:literal, $range:expr, $default:expr, $desc:literal; )*) => {
        /// All model parameters (SI units).
        #[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
        pub struct Params { $( #[doc = $desc] pub $field: f64, )* }

        impl Default for Params {
            fn default() -> Self { Self { $( $field: $default, )* } }
        }

        /// The parameter table, in declaration order.
        pub const PARAMS: &[ParamSpec] = &[ $( ParamSpec {
            name: $name, unit: $unit, range: $range, default: $default, description: $desc,
            get: |p| p.$field, set: |p, v| p.$field = v,
        }, )* ];
    };
}

/// Smallest mass [kg] of a body: a body of zero mass is no body (and the stand and the sight
/// both without mass would leave M singular after the exit). 1 g.
const MIN_MASS: f64 = 1e-3;
/// Smallest pitch inertia [kg.m2]: 1 g at 3 cm. A body of finite size has a positive inertia,
/// and zero leaves M singular where nothing else carries the rotation (the sight's after the
/// exit; the stand's with `sight.h` = 0).
const MIN_INERTIA: f64 = 1e-6;
/// Smallest length [m] of a lever arm or of the travel: 1 mm. A leg on the centre of mass
/// (`legs.l1` or `legs.l2` = 0) would, with the other there too, leave a span l1 + l2 = 0
/// and the static leg loads undefined; a travel of 0 is a missile that never moves.
const MIN_LENGTH: f64 = 1e-3;
/// Smallest stiffness [N/m, N.m/rad]: the static pre-deflection is load / stiffness, so zero
/// divides by zero (and an unloaded hinge gives 0/0). Below 1e-3 only the pre-deflection grows
/// (650 km for the front leg at 1e-3 N/m); the launch runs at this value.
const MIN_STIFFNESS: f64 = 1e-3;
/// Smallest effective exhaust velocity [m/s]: the mass flow is thrust / ve, so zero divides
/// by zero. 1 m/s; a real booster has 1500-3000 m/s, and low values are refused by the
/// propellant relation anyway unless the thrust or the burn is small.
const MIN_EXHAUST_VELOCITY: f64 = 1.0;

// Upper bounds: every parameter has one, far beyond any shoulder-, stand- or vehicle-mounted
// launcher, and low enough that the launch stays computable at the bound (a stiffer leg or a
// heavier body only makes the integrator's steps shorter: at these bounds a launch takes at
// most about a second of computing). A value beyond them is no launcher this model describes.
/// [kg]: 10 t, a vehicle with its launcher.
const MAX_MASS: f64 = 1e4;
/// [kg.m2]
const MAX_INERTIA: f64 = 1e4;
/// [m]: lever arms, hinge height, travel and loaded position.
const MAX_LENGTH: f64 = 10.0;
/// [N/m, N.m/rad]: a practically rigid leg or hinge.
const MAX_STIFFNESS: f64 = 1e7;
/// [N.s/m, N.m.s/rad]
const MAX_DAMPING: f64 = 1e5;
/// [N]: a large booster.
const MAX_THRUST: f64 = 1e6;
/// [s]: rise and burn times.
const MAX_DURATION: f64 = 1e3;
/// [m/s]: beyond any rocket propellant.
const MAX_EXHAUST_VELOCITY: f64 = 1e5;
/// [s]: a late ignition in a long co-simulation.
const MAX_IGNITION: f64 = 1e4;
/// [m/s2]: ten times the Earth's gravity.
const MAX_GRAVITY: f64 = 100.0;

parameters! {
    stand_m: "stand.m", "kg", Range::closed(MIN_MASS, MAX_MASS), 107.0, "stand mass, seated operator included";
    stand_j: "stand.J", "kg.m2", Range::closed(MIN_INERTIA, MAX_INERTIA), 3.936, "stand pitch inertia about its centre of mass S_p";
    legs_l1: "legs.l1", "m", Range::closed(MIN_LENGTH, MAX_LENGTH), 0.74, "front leg distance ahead of S_p";
    legs_l2: "legs.l2", "m", Range::closed(MIN_LENGTH, MAX_LENGTH), 0.50, "rear leg distance behind S_p";
    legs_k1: "legs.k1", "N/m", Range::closed(MIN_STIFFNESS, MAX_STIFFNESS), 3600.0, "front leg stiffness";
    legs_k2: "legs.k2", "N/m", Range::closed(MIN_STIFFNESS, MAX_STIFFNESS), 38000.0, "rear leg stiffness";
    // Dampings: zero is an undamped element (the energy check of docs/physics.md §13).
    legs_c1: "legs.c1", "N.s/m", Range::closed(0.0, MAX_DAMPING), 70.0, "front leg damping";
    legs_c2: "legs.c2", "N.s/m", Range::closed(0.0, MAX_DAMPING), 135.0, "rear leg damping";
    sight_m: "sight.m", "kg", Range::closed(MIN_MASS, MAX_MASS), 41.0, "sight and launch tube mass (centre of mass at the hinge S_v)";
    sight_j: "sight.J", "kg.m2", Range::closed(MIN_INERTIA, MAX_INERTIA), 3.072, "sight pitch inertia about S_v";
    // Zero is meaningful: the hinge at the stand's centre of mass (nothing divides by h_v).
    sight_h: "sight.h", "m", Range::closed(0.0, MAX_LENGTH), 0.60, "hinge S_v height above S_p along the stand axis";
    sight_k: "sight.k", "N.m/rad", Range::closed(MIN_STIFFNESS, MAX_STIFFNESS), 3200.0, "hinge torsion stiffness";
    sight_c: "sight.c", "N.m.s/rad", Range::closed(0.0, MAX_DAMPING), 0.5, "hinge torsion damping";
    // Bounded below by the propellant relation too.
    missile_m0: "missile.m0", "kg", Range::closed(MIN_MASS, MAX_MASS), 17.0, "missile mass at ignition";
    missile_j0: "missile.J0", "kg.m2", Range::closed(MIN_INERTIA, MAX_INERTIA), 5.876, "missile transverse inertia at ignition (scales with mass)";
    // Ahead of or behind the hinge.
    missile_x0: "missile.x0", "m", Range::closed(-MAX_LENGTH, MAX_LENGTH), 0.0, "missile centre of mass along the tube from S_v when loaded";
    missile_travel: "missile.travel", "m", Range::closed(MIN_LENGTH, MAX_LENGTH), 1.10, "travel of the missile centre of mass until it leaves the tube";
    // Zero is no thrust: the missile stays on its stop.
    motor_f: "motor.F", "N", Range::closed(0.0, MAX_THRUST), 17896.0, "booster thrust plateau";
    // Zero is a thrust step at ignition; bounded above by motor.tBurn (a relation).
    motor_t_rise: "motor.tRise", "s", Range::closed(0.0, MAX_DURATION), 0.01052, "linear thrust rise time";
    // Zero is a motor that does not burn, as motor.F = 0 (nothing divides by it).
    motor_t_burn: "motor.tBurn", "s", Range::closed(0.0, MAX_DURATION), 1.0, "booster burn time";
    motor_ve: "motor.ve", "m/s", Range::closed(MIN_EXHAUST_VELOCITY, MAX_EXHAUST_VELOCITY), 2000.0, "effective exhaust velocity; mass flow is thrust / ve";
    // Closed at both ends: the equations hold at ±90° (the tube vertical; nothing divides by
    // the cosine or the sine of the elevation). The elevation is measured from the forward
    // horizontal: beyond ±90° the tube would point backwards, which the mirrored launcher
    // (front and rear legs swapped) describes with an elevation inside the range.
    elevation: "launch.elevation", "rad", Range::closed(-FRAC_PI_2, FRAC_PI_2), 1.2915436464758039, "static elevation of the tube axis";
    // A share of the reaction: 0 recoilless, 1 closed tube.
    recoil: "launch.recoil", "1", Range::closed(0.0, 1.0), 0.38, "share of the thrust reaction taken by the launcher: 1 closed tube, 0 recoilless";
    // Ignition at or after the start of the launch at rest (a late ignition leaves the
    // launcher at rest until then).
    t_fire: "launch.tFire", "s", Range::closed(0.0, MAX_IGNITION), 0.0, "ignition time; every thrust and mass schedule is shifted by it";
    // Zero is weightlessness (the missile is then released at once). Above about 330 m/s2
    // the default launcher on its legs is no longer stable at rest (the sight on the stand
    // is an inverted pendulum).
    g: "g", "m/s2", Range::closed(0.0, MAX_GRAVITY), 9.81, "gravity";
    // The virtual accelerometer [eq:accelerometer]: anywhere on a stand of launcher size; it
    // changes only the sensor outputs.
    sensor_along: "sensor.along", "m", Range::closed(-MAX_LENGTH, MAX_LENGTH), 0.0, "accelerometer position along the stand's x axis from S_p, positive forward";
    sensor_across: "sensor.across", "m", Range::closed(-MAX_LENGTH, MAX_LENGTH), 0.0, "accelerometer position along the stand's up axis from S_p";
}

impl Params {
    /// The spec of the parameter called `name`.
    pub fn spec(name: &str) -> Option<&'static ParamSpec> {
        PARAMS.iter().find(|s| s.name == name)
    }

    /// Every parameter inside its range (the relations between them are not checked: an
    /// instance in initialization mode may hold parameters that break one).
    pub fn check_ranges(&self) -> Result<(), ParamError> {
        for s in PARAMS {
            s.check((s.get)(self))?;
        }
        Ok(())
    }

    /// Checks every parameter against its range, then the relations between them.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.check_ranges()?;
        for r in RELATIONS {
            if let Some(detail) = r.broken(self) {
                return Err(ParamError::Relation {
                    formula: r.formula,
                    meaning: r.meaning,
                    detail,
                });
            }
        }
        Ok(())
    }
}
