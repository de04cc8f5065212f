//! A seeded random driver over sequences of FMI calls, through the exported `fmi2*` symbols,
//! with random and often invalid arguments, checked against a shadow model.
//!
//! The shadow model keeps, per instance, its interface, its state in the standard's state
//! machine (the transitions of FMI 2.0.4 §3.2 and §4.2, the legal calls of the tables
//! transcribed in `tests/common/fmi2_tables.rs`), the experiment, the parameters and inputs
//! set, and the time. From it each call gets the status it must return:
//! - fmi2Error for a call its state does not allow, for a function whose capability the FMU
//!   does not declare, and for an argument the FMU documents as refused (NULL arrays, unknown
//!   or mistyped value references, a variable the state's footnote does not allow to set, a
//!   non-finite or out-of-range value, a step that does not start where the last ended or that
//!   passes the stop time, wrong vector lengths, unknown log categories, parameters breaking
//!   the relations of docs/physics.md §15);
//! - the answer of a status query (§4.2.3);
//! - otherwise fmi2OK, where the launch is tame (every parameter within a factor 4 of its
//!   default, moderate inputs and states); where it is not, the numerics decide and the shadow
//!   allows the numerical failure as well (fmi2Discard from a step, fmi2Error from
//!   derivatives), counted apart.
//!
//! Every value a call returns with fmi2OK must be finite: parameters, inputs, states, state
//! derivatives, nominals and times always; computed outputs, event indicators and directional
//! derivatives where the launch is tame (a launch driven with finite but absurd values such as
//! 1e300 may overflow: those values are counted, and the non-finite ones shown). No call may
//! take longer than SHORAD_FUZZ_CALL_LIMIT_MS (default 1000 ms, a hang detector). The
//! coverage (calls per function and per status; fmi2Instantiate's NULL counted as Error) is
//! printed at the end.
//!
//! SHORAD_FUZZ_CALLS sets the number of calls (default 1,000,000; tests/long.sh runs
//! 10,000,000); SHORAD_FUZZ_SEED the seed (default 2026).

mod api;
mod common;

use std::collections::BTreeMap;
use std::ffi::{c_char, CString};
use std::time::{Duration, Instant};

use api::exported::{fmi2, Fmi2};
use api::{guid, Log};
use common::fmi2_tables::{self as tables, Iface, S};
use common::Rng;
use fmi::fmi2::types::fmi2Status::*;
use fmi::fmi2::types::*;
use fmi::{Causality, Variability};
use shorad_launch::fmu::variables::{Access, Variable, VARIABLES};
use shorad_launch::model::PARAMS;

fn pick<T: Copy>(rng: &mut Rng, xs: &[T]) -> T {
    xs[(rng.next_u64() % xs.len() as u64) as usize]
}

fn value(rng: &mut Rng) -> f64 {
    match rng.next_u64() % 8 {
        0 => pick(
            rng,
            &[
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                -0.0,
                1e300,
                -1e300,
                5e-324,
            ],
        ),
        1 => 0.0,
        2 => rng.uniform(-2.0, 2.0),
        3 => rng.uniform(0.0, 1e5),
        4 => -rng.uniform(0.0, 10.0),
        _ => {
            PARAMS[(rng.next_u64() % PARAMS.len() as u64) as usize].default * rng.uniform(0.5, 1.5)
        }
    }
}

fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Mutates serialized bytes; half the time repairs the trailing checksum so that the decoder
/// behind it runs.
fn mutate(rng: &mut Rng, good: &[u8]) -> Vec<u8> {
    let mut b = good.to_vec();
    for _ in 0..1 + rng.next_u64() % 4 {
        if b.is_empty() {
            break;
        }
        let i = (rng.next_u64() % b.len() as u64) as usize;
        match rng.next_u64() % 4 {
            0 => b[i] ^= 1 << (rng.next_u64() % 8),
            1 => b[i] = rng.next_u64() as u8,
            2 => b.truncate(i),
            _ => b.insert(i, rng.next_u64() as u8),
        }
    }
    if rng.next_u64() % 2 == 0 && b.len() > 8 {
        let n = b.len() - 8;
        let sum = checksum(&b[..n]);
        b[n..].copy_from_slice(&sum.to_le_bytes());
    }
    b
}

// ------------------------------------------------------------------------------------------
// The shadow model
// ------------------------------------------------------------------------------------------

/// What the shadow knows of one instance (or of an FMU state taken from one).
#[derive(Clone, Debug)]
struct Shadow {
    iface: Iface,
    state: S,
    /// The FMU's time; None after a discarded step (the FMU says where it stopped).
    time: Option<f64>,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
    /// Parameter values, in the order of PARAMS.
    params: Vec<f64>,
    inputs: [f64; 4],
    /// Initialization has ended since the instance was made or reset.
    initialized: bool,
    /// Model Exchange: the continuous states set by the importer are moderate.
    states_tame: bool,
}

impl Shadow {
    fn new(iface: Iface) -> Self {
        Shadow {
            iface,
            state: S::Instantiated,
            time: Some(0.0),
            tolerance: None,
            start: 0.0,
            stop: None,
            params: PARAMS.iter().map(|p| p.default).collect(),
            inputs: [0.0; 4],
            initialized: false,
            states_tame: true,
        }
    }

    fn param(&self, name: &str) -> f64 {
        self.params[PARAMS
            .iter()
            .position(|p| p.name == name)
            .expect("parameter")]
    }

    /// The relations between parameters of docs/physics.md §15.
    fn relations_hold(&self) -> bool {
        let (t_rise, t_burn) = (self.param("motor.tRise"), self.param("motor.tBurn"));
        let burnt = self.param("motor.F") * (t_burn - 0.5 * t_rise) / self.param("motor.ve");
        t_rise <= t_burn && burnt < self.param("missile.m0")
    }

    /// Whether the launch is tame enough that the numerics cannot fail: parameters within a
    /// factor 4 of their defaults (or the default 0), moderate inputs, moderate ME states.
    fn tame(&self) -> bool {
        let params = PARAMS.iter().zip(&self.params).all(|(p, v)| {
            if p.default == 0.0 {
                v.abs() <= 1.0
            } else {
                let r = v / p.default;
                (0.25..=4.0).contains(&r)
            }
        });
        params
            && self.relations_hold()
            && self.inputs.iter().all(|v| v.abs() <= 10.0)
            && self.states_tame
            && self.time.is_none_or(|t| t.abs() <= 100.0)
            && self.param("launch.elevation").abs() < 1.5
    }
}

/// The variable of a value reference, if any.
/// A continuous state: one of the model's states, by name.
fn is_state(v: &Variable) -> bool {
    shorad_launch::fmu::variables::STATES
        .iter()
        .any(|(s, _)| *s == v.name)
}

fn var(vr: u32) -> Option<&'static Variable> {
    VARIABLES.get(vr as usize)
}

fn is_real(v: &Variable) -> bool {
    !matches!(v.access, Access::Integer(_))
}

/// Whether `v` is made from the model at a point: a Real output or local (moving or held),
/// or a summary output.
fn is_computed(v: &Variable) -> bool {
    v.access.output().is_some() || matches!(v.access, Access::Summary(..))
}

fn input_index(v: &Variable) -> Option<usize> {
    ["ground.y1", "ground.y2", "ground.v1", "ground.v2"]
        .iter()
        .position(|n| *n == v.name)
}

/// May `v` be set in `state`? The footnotes of the tables: 1 (instantiated: initial = "exact"
/// or "approx"; the FMU also takes inputs there, whose start values importers set), 3
/// (initialization mode: initial = "exact", or an input), 4 and 6 (event mode, stepComplete:
/// an input, or a tunable parameter), 5 (continuous-time mode: a continuous input). This FMU's
/// parameters are fixed with initial = "exact"; its outputs can never be set.
fn settable(state: S, v: &Variable) -> bool {
    let input = v.causality == Causality::Input;
    let exact = v.causality == Causality::Parameter; // initial = "exact"
    let tunable = exact && v.variability == Variability::Tunable;
    match state {
        S::Instantiated | S::InitializationMode => input || exact,
        S::StepComplete | S::EventMode => input || tunable,
        S::ContinuousTimeMode => input && v.variability == Variability::Continuous,
        _ => false,
    }
}

/// The status a call must get: one, or (where the numerics decide) one of two.
#[derive(Clone, Copy, Debug)]
enum Expect {
    Exactly(fmi2Status),
    Numeric(fmi2Status, fmi2Status),
}

impl Expect {
    fn admits(self, s: fmi2Status) -> bool {
        match self {
            Expect::Exactly(e) => s == e,
            Expect::Numeric(a, b) => s == a || s == b,
        }
    }
}

use Expect::Exactly;

/// OK if `ok`, else fmi2Error.
fn ok_if(ok: bool) -> Expect {
    Exactly(if ok { fmi2OK } else { fmi2Error })
}

// ------------------------------------------------------------------------------------------
// The driver
// ------------------------------------------------------------------------------------------

struct Slot {
    c: fmi2Component,
    sh: Shadow,
}

/// An FMU state and the shadow of what it holds.
struct Saved {
    owner: fmi2Component,
    s: fmi2FMUstate,
    sh: Shadow,
}

#[derive(Default)]
struct Coverage {
    per_function: BTreeMap<&'static str, [u64; 6]>,
    /// Calls made and checked.
    calls: u64,
    exact: u64,
    numeric: u64,
    numeric_failures: u64,
    mutants_accepted: u64,
    finite_checked: u64,
    wild_values: u64,
    wild_nonfinite: u64,
    slowest: (Duration, &'static str),
}

const STATUS_NAMES: [&str; 6] = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"];

impl Coverage {
    fn count(&mut self, function: &'static str, s: fmi2Status) {
        self.per_function.entry(function).or_default()[s as usize] += 1;
        self.calls += 1;
    }
}

struct Fuzz<'a> {
    f: &'a Fmi2,
    rng: Rng,
    log: &'a Log,
    pool: Vec<Slot>,
    saved: Vec<Saved>,
    /// Serialized bytes of a state and the shadow of that state.
    good: Option<(Vec<u8>, Shadow)>,
    cov: Coverage,
    limit: Duration,
    n: u64,
}

impl Fuzz<'_> {
    /// Times one call of `function`; fails past the limit.
    fn timed<T>(&mut self, function: &'static str, call: impl FnOnce() -> T) -> T {
        let t0 = Instant::now();
        let r = call();
        let dt = t0.elapsed();
        assert!(
            dt <= self.limit,
            "iteration {}: {function} took {dt:?}, more than the limit {:?}",
            self.n,
            self.limit
        );
        if dt > self.cov.slowest.0 {
            self.cov.slowest = (dt, function);
        }
        r
    }

    fn finite(&mut self, function: &str, values: &[f64]) {
        assert!(
            values.iter().all(|v| v.is_finite()),
            "iteration {}: {function} returned fmi2OK with non-finite values {values:?}",
            self.n
        );
        self.cov.finite_checked += values.len() as u64;
    }

    /// Values of an fmi2OK call on a launch the shadow does not call tame: their statuses
    /// depend on the numbers, but no fmi2OK gives a value that is not finite.
    fn wild(&mut self, what: &str, values: &[f64]) {
        self.cov.wild_values += values.len() as u64;
        let bad = values.iter().filter(|v| !v.is_finite()).count() as u64;
        self.cov.wild_nonfinite += bad;
        assert!(
            bad == 0,
            "iteration {}: {what} returned fmi2OK with non-finite values {values:?}",
            self.n
        );
    }

    fn check(&mut self, function: &'static str, k: usize, expect: Expect, got: fmi2Status) {
        assert!(
            expect.admits(got),
            "iteration {} (seed in SHORAD_FUZZ_SEED): {function} in {:?} ({:?}) returned {got:?}, the shadow model expects {expect:?}; shadow {:?}; last message {:?}",
            self.n,
            self.pool[k].sh.state,
            self.pool[k].sh.iface,
            self.pool[k].sh,
            self.log.last()
        );
        match expect {
            Expect::Exactly(_) => self.cov.exact += 1,
            Expect::Numeric(a, _) => {
                self.cov.numeric += 1;
                if got != a {
                    self.cov.numeric_failures += 1;
                }
            }
        }
        self.cov.count(function, got);
        if got == fmi2Error {
            self.pool[k].sh.state = S::Error;
        }
    }

    fn instantiate(&mut self) {
        let iface = if self.rng.next_u64() % 2 == 0 {
            Iface::CoSimulation
        } else {
            Iface::ModelExchange
        };
        let name = pick(&mut self.rng, &["a", "%s%n", "b\u{e9}"]);
        let (f, log) = (self.f, self.log);
        let c = self.timed("fmi2Instantiate", || {
            f.instantiate_with(log, name, iface.fmu_type())
        });
        assert!(!c.is_null(), "fmi2Instantiate with the right GUID and type");
        self.cov.count("fmi2Instantiate", fmi2OK);
        self.pool.push(Slot {
            c,
            sh: Shadow::new(iface),
        });
    }

    /// fmi2Instantiate with a wrong GUID or type must give NULL; with both right an instance.
    fn instantiate_maybe_bad(&mut self) {
        let ty = (self.rng.next_u64() % 3) as i32;
        let right_guid = self.rng.next_u64() % 2 == 0;
        let g = CString::new(if right_guid { guid() } else { "{bad}".into() }).unwrap();
        let cb = self.log.callbacks();
        let f = self.f;
        // SAFETY: valid strings and callbacks.
        let c = self.timed("fmi2Instantiate", || unsafe {
            (f.instantiate)(c"x".as_ptr(), ty, g.as_ptr(), c"".as_ptr(), &cb, 0, 0)
        });
        let should = right_guid && ty <= 1;
        assert_eq!(
            !c.is_null(),
            should,
            "fmi2Instantiate(type {ty}, right GUID {right_guid})"
        );
        self.cov
            .count("fmi2Instantiate", if should { fmi2OK } else { fmi2Error });
        f.free(c);
    }

    fn free_instance(&mut self, k: usize) {
        let c = self.pool[k].c;
        let f = self.f;
        // Its FMU states go with it (fmi2FreeInstance frees them).
        self.saved.retain(|s| s.owner != c);
        self.timed("fmi2FreeInstance", || f.free(c));
        self.cov.count("fmi2FreeInstance", fmi2OK);
        self.pool.swap_remove(k);
    }

    /// One random call of `function` on instance k, checked against the shadow.
    fn call(&mut self, k: usize, function: &'static str) {
        let c = self.pool[k].c;
        let sh = self.pool[k].sh.clone();
        let f = self.f;
        let nvars = VARIABLES.len() as u64;
        let legal = tables::cell(sh.iface, function, sh.state).legal();
        let provided = !tables::not_provided(function);
        let allowed = legal && provided;
        // Random arguments.
        let n_vr = (self.rng.next_u64() % 4) as usize;
        // Half the time among the parameters and inputs (the settable ones), else any
        // reference, unknown ones included.
        let settable_only = self.rng.next_u64() % 2 == 0;
        let vrs: Vec<u32> = (0..n_vr)
            .map(|_| {
                if settable_only {
                    (self.rng.next_u64() % (PARAMS.len() as u64 + 4)) as u32
                } else {
                    (self.rng.next_u64() % (nvars + 3)) as u32
                }
            })
            .collect();
        let null = self.rng.next_u64() % 20 == 0;
        let vp: *const u32 = if null { std::ptr::null() } else { vrs.as_ptr() };
        let null_ok = !null || n_vr == 0; // NULL arrays are refused unless empty
        let vals: Vec<f64> = vrs
            .iter()
            .map(
                |vr| match (self.rng.next_u64() % 3, PARAMS.get(*vr as usize)) {
                    (0, _) => value(&mut self.rng),
                    (_, Some(p)) => p.default * self.rng.uniform(0.8, 1.25),
                    (_, None) => self.rng.uniform(-0.01, 0.01),
                },
            )
            .collect();
        let mut reals = vec![0.0; n_vr];
        let mut ints = vec![0i32; n_vr];
        let mut next = sh.clone();
        let rng = &mut self.rng;

        let (expect, got): (Expect, fmi2Status) =
        // SAFETY: (the whole match) every non-NULL pointer is valid for the length passed
        // with it; c is live; the FMU states passed are states of this FMU or made up.
        unsafe {
            match function {
                "fmi2SetDebugLogging" => {
                    let cats = [
                        c"logEvents".as_ptr(),
                        c"logCalls".as_ptr(),
                        c"bogus".as_ptr(),
                    ];
                    let start = (rng.next_u64() % 2) as usize;
                    let n = ((rng.next_u64() % 4) as usize).min(3 - start);
                    let p = if null {
                        std::ptr::null()
                    } else {
                        cats[start..].as_ptr()
                    };
                    let bogus = start + n == 3;
                    // A NULL array or an unknown category is refused, unless nothing is passed.
                    let e = ok_if(allowed && (n == 0 || !(null || bogus)));
                    let on = (rng.next_u64() % 2) as i32;
                    (
                        e,
                        self.timed(function, || (f.set_debug_logging)(c, on, n, p)),
                    )
                }
                "fmi2SetupExperiment" => {
                    let (td, tol) = ((rng.next_u64() % 2) as i32, value(rng));
                    let v = value(rng);
                    let start = pick(rng, &[0.0, 0.0, 0.5, v]);
                    let v = value(rng);
                    let (sd, stop) = ((rng.next_u64() % 2) as i32, pick(rng, &[3.0, v]));
                    let ok = allowed
                        && (td == 0 || (tol.is_finite() && tol > 0.0 && tol < 1.0))
                        && start.is_finite()
                        && (sd == 0 || (stop.is_finite() && stop >= start));
                    if ok {
                        next.tolerance = (td != 0).then_some(tol);
                        next.start = start;
                        next.stop = (sd != 0).then_some(stop);
                    }
                    (
                        ok_if(ok),
                        self.timed(function, || {
                            (f.setup_experiment)(c, td, tol, start, sd, stop)
                        }),
                    )
                }
                "fmi2EnterInitializationMode" => {
                    if allowed {
                        next.state = S::InitializationMode;
                        next.time = Some(sh.start);
                    }
                    (
                        ok_if(allowed),
                        self.timed(function, || (f.enter_initialization_mode)(c)),
                    )
                }
                "fmi2ExitInitializationMode" => {
                    // The start time must lie within ±1e9 s, the model's time domain.
                    let ok = allowed && sh.relations_hold() && sh.start.abs() <= 1e9;
                    if ok {
                        next.initialized = true;
                        next.state = match sh.iface {
                            Iface::CoSimulation => S::StepComplete,
                            Iface::ModelExchange => S::EventMode,
                        };
                    }
                    (
                        ok_if(ok),
                        self.timed(function, || (f.exit_initialization_mode)(c)),
                    )
                }
                "fmi2Terminate" => {
                    if allowed {
                        next.state = S::Terminated;
                    }
                    (ok_if(allowed), self.timed(function, || (f.terminate)(c)))
                }
                "fmi2Reset" => {
                    if allowed {
                        next = Shadow::new(sh.iface);
                    }
                    (ok_if(allowed), self.timed(function, || (f.reset)(c)))
                }
                "fmi2GetReal" => {
                    let out = if null {
                        std::ptr::null_mut()
                    } else {
                        reals.as_mut_ptr()
                    };
                    // Outputs before initialization ends are those of the static equilibrium
                    // of the parameters set: they need the relations to hold.
                    let ok = allowed
                        && null_ok
                        && vrs.iter().all(|v| {
                            var(*v).is_some_and(|v| {
                                is_real(v)
                                    && (sh.initialized
                                        || !is_computed(v)
                                        || sh.relations_hold())
                            })
                        });
                    let got = self.timed(function, || (f.get_real)(c, vp, n_vr, out));
                    if got == fmi2OK && !null {
                        // Parameters, inputs and states are finite always (non-finite values
                        // are refused when set); computed outputs where the launch is tame.
                        for (vr, v) in vrs.iter().zip(&reals) {
                            let var = var(*vr).expect("checked by the status");
                            let computed =
                                is_computed(var) && !is_state(var);
                            if !computed || sh.tame() {
                                self.finite(var.name, &[*v]);
                            } else {
                                self.wild(var.name, &[*v]);
                            }
                        }
                    }
                    // A computed output that is not finite (a wild state, or a time far past an
                    // unhandled time event in Model Exchange) is discarded, never returned.
                    let computed = vrs.iter().any(|v| {
                        var(*v).is_some_and(|v| is_computed(v) && !is_state(v))
                    });
                    let e = if ok && computed && sh.initialized {
                        Expect::Numeric(fmi2OK, fmi2Discard)
                    } else {
                        ok_if(ok)
                    };
                    (e, got)
                }
                "fmi2GetInteger" => {
                    let out = if null {
                        std::ptr::null_mut()
                    } else {
                        ints.as_mut_ptr()
                    };
                    let ok = allowed
                        && null_ok
                        && vrs.iter().all(|v| {
                            var(*v).is_some_and(|v| {
                                !is_real(v) && (sh.initialized || sh.relations_hold())
                            })
                        });
                    let got = self.timed(function, || (f.get_integer)(c, vp, n_vr, out));
                    if got == fmi2OK {
                        assert!(
                            ints.iter().all(|p| (0..=2).contains(p)),
                            "missile.phase {ints:?}"
                        );
                    }
                    (ok_if(ok), got)
                }
                "fmi2GetBoolean" => {
                    // This FMU has no Boolean variable: only the empty call succeeds.
                    let out = if null {
                        std::ptr::null_mut()
                    } else {
                        ints.as_mut_ptr()
                    };
                    (
                        ok_if(allowed && n_vr == 0),
                        self.timed(function, || (f.get_boolean)(c, vp, n_vr, out)),
                    )
                }
                "fmi2GetString" => {
                    let mut s: Vec<fmi2String> = vec![std::ptr::null(); n_vr];
                    (
                        ok_if(allowed && n_vr == 0),
                        self.timed(function, || (f.get_string)(c, vp, n_vr, s.as_mut_ptr())),
                    )
                }
                "fmi2SetReal" => {
                    let vp2 = if null {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    // Applied one by one until the first refused.
                    let mut ok = allowed && null_ok;
                    if ok {
                        for (vr, v) in vrs.iter().zip(&vals) {
                            let Some(var) = var(*vr) else {
                                ok = false;
                                break;
                            };
                            if !is_real(var) || !settable(sh.state, var) || !v.is_finite() {
                                ok = false;
                                break;
                            }
                            // The declared min and max (those of the model description).
                            if var.min.is_some_and(|lo| *v < lo) || var.max.is_some_and(|hi| *v > hi) {
                                ok = false;
                                break;
                            }
                            if let Some(i) = PARAMS.iter().position(|p| p.name == var.name) {
                                next.params[i] = *v;
                            } else if let Some(i) = input_index(var) {
                                next.inputs[i] = *v;
                            }
                        }
                    }
                    (
                        ok_if(ok),
                        self.timed(function, || (f.set_real)(c, vp, n_vr, vp2)),
                    )
                }
                "fmi2SetInteger" => {
                    // The one Integer variable is an output: only the empty call succeeds.
                    (
                        ok_if(allowed && n_vr == 0),
                        self.timed(function, || (f.set_integer)(c, vp, n_vr, ints.as_ptr())),
                    )
                }
                "fmi2SetBoolean" => (
                    ok_if(allowed && n_vr == 0),
                    self.timed(function, || (f.set_boolean)(c, vp, n_vr, ints.as_ptr())),
                ),
                "fmi2SetString" => {
                    let s: Vec<fmi2String> = vec![c"x".as_ptr(); n_vr];
                    (
                        ok_if(allowed && n_vr == 0),
                        self.timed(function, || (f.set_string)(c, vp, n_vr, s.as_ptr())),
                    )
                }
                "fmi2GetFMUstate" => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let got = self.timed(function, || (f.get_fmu_state)(c, &mut s));
                    if got == fmi2OK {
                        self.saved.push(Saved {
                            owner: c,
                            s,
                            sh: sh.clone(),
                        });
                    }
                    (ok_if(allowed), got)
                }
                "fmi2SetFMUstate"
                | "fmi2FreeFMUstate"
                | "fmi2SerializedFMUstateSize"
                | "fmi2SerializeFMUstate"
                    if !self.saved.is_empty() =>
                {
                    let i = (rng.next_u64() % self.saved.len() as u64) as usize;
                    let s = self.saved[i].s;
                    // A state belongs to the instance that made it: any other instance
                    // refuses its handle (without reading it).
                    let mine = self.saved[i].owner == c;
                    match function {
                        "fmi2SetFMUstate" => {
                            let same = mine && self.saved[i].sh.iface == sh.iface;
                            if allowed && same {
                                next = self.saved[i].sh.clone();
                            }
                            (
                                ok_if(allowed && same),
                                self.timed(function, || (f.set_fmu_state)(c, s)),
                            )
                        }
                        "fmi2FreeFMUstate" => {
                            let mut s2 = s;
                            let got = self.timed(function, || (f.free_fmu_state)(c, &mut s2));
                            if got == fmi2OK {
                                assert!(s2.is_null(), "fmi2FreeFMUstate clears the pointer");
                                self.saved.swap_remove(i);
                            }
                            (ok_if(allowed && mine), got)
                        }
                        "fmi2SerializedFMUstateSize" => {
                            let mut size = 0usize;
                            let got = self
                                .timed(function, || (f.serialized_fmu_state_size)(c, s, &mut size));
                            (ok_if(allowed && mine), got)
                        }
                        _ if !mine => {
                            let mut b = vec![0u8; 64];
                            let got = self.timed(function, || {
                                (f.serialize_fmu_state)(c, s, b.as_mut_ptr() as *mut c_char, 64)
                            });
                            (ok_if(false), got)
                        }
                        _ => {
                            let mut size = 0usize;
                            // Legal in every state of both tables: a helper, not a call checked.
                            assert_eq!((f.serialized_fmu_state_size)(c, s, &mut size), fmi2OK);
                            let short = size > 0 && rng.next_u64() % 8 == 0;
                            let len = if short { size - 1 } else { size.max(1) };
                            let mut b = vec![0u8; len];
                            let got = self.timed(function, || {
                                (f.serialize_fmu_state)(c, s, b.as_mut_ptr() as *mut c_char, len)
                            });
                            if got == fmi2OK {
                                self.good = Some((b, self.saved[i].sh.clone()));
                            }
                            (ok_if(allowed && size > 0 && !short), got)
                        }
                    }
                }
                "fmi2DeSerializeFMUstate" => {
                    let mutant = self.good.is_none() || rng.next_u64() % 4 != 0;
                    let (bytes, of) = match &self.good {
                        Some((g, of)) if !mutant => (g.clone(), Some(of.clone())),
                        Some((g, _)) => (mutate(rng, g), None),
                        None => (vec![1, 2, 3], None),
                    };
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let got = self.timed(function, || {
                        (f.deserialize_fmu_state)(
                            c,
                            bytes.as_ptr() as *const c_char,
                            bytes.len(),
                            &mut s,
                        )
                    });
                    let e = match of {
                        Some(_) => ok_if(allowed),
                        // A mutant is refused unless the mutation left it decodable: either
                        // status, and an accepted mutant (its content unknown) is freed.
                        None if allowed => Expect::Numeric(fmi2Error, fmi2OK),
                        None => Exactly(fmi2Error),
                    };
                    if got == fmi2OK {
                        match of {
                            Some(sh_of) => self.saved.push(Saved {
                                owner: c,
                                s,
                                sh: sh_of,
                            }),
                            None => {
                                self.cov.mutants_accepted += 1;
                                let _ = (f.free_fmu_state)(c, &mut s);
                            }
                        }
                    }
                    (e, got)
                }
                "fmi2GetDirectionalDerivative" => {
                    let nk = (rng.next_u64() % 3) as usize;
                    let knowns: Vec<u32> = (0..nk)
                        .map(|_| match rng.next_u64() % 3 {
                            0 => (rng.next_u64() % (nvars + 3)) as u32,
                            _ => pick(rng, &[29, 30, 31, 32, 33, 34, 35, 36, 25, 26, 27, 28]),
                        })
                        .collect();
                    let dv: Vec<f64> = (0..nk)
                        .map(|_| {
                            if rng.next_u64() % 4 == 0 {
                                value(rng)
                            } else {
                                rng.uniform(-2.0, 2.0)
                            }
                        })
                        .collect();
                    let out = if null {
                        std::ptr::null_mut()
                    } else {
                        reals.as_mut_ptr()
                    };
                    let known_ok = |vr: &u32| {
                        var(*vr).is_some_and(|v| is_state(v) || input_index(v).is_some())
                    };
                    let unknown_ok =
                        |vr: &u32| var(*vr).is_some_and(is_computed);
                    let args_ok = null_ok
                        && knowns.iter().all(known_ok)
                        && vrs.iter().all(unknown_ok)
                        && dv.iter().all(|v| v.is_finite());
                    // Before initialization ends the derivatives are those of the static
                    // equilibrium of the parameters set: the relations must hold.
                    let ok = allowed && args_ok && (sh.initialized || sh.relations_hold());
                    let got = self.timed(function, || {
                        (f.get_directional_derivative)(
                            c,
                            vp,
                            n_vr,
                            knowns.as_ptr(),
                            nk,
                            dv.as_ptr(),
                            out,
                        )
                    });
                    // Directions of 1e300 or outputs of a wild launch may overflow: required
                    // finite where the launch is tame and the direction moderate, counted
                    // elsewhere.
                    let moderate = dv.iter().all(|v| v.abs() <= 1e3);
                    if got == fmi2OK && !null {
                        if sh.tame() && moderate {
                            self.finite(function, &reals);
                        } else {
                            self.wild(function, &reals);
                        }
                    }
                    // A non-finite derivative (a wild launch, a huge direction, a time far past
                    // an unhandled time event in Model Exchange) is discarded, never returned.
                    let e = if ok && sh.initialized {
                        Expect::Numeric(fmi2OK, fmi2Discard)
                    } else {
                        ok_if(ok)
                    };
                    (e, got)
                }
                "fmi2SetRealInputDerivatives" => {
                    let orders = vec![1; n_vr];
                    (
                        Exactly(fmi2Error),
                        self.timed(function, || {
                            (f.set_real_input_derivatives)(
                                c,
                                vp,
                                n_vr,
                                orders.as_ptr(),
                                vals.as_ptr(),
                            )
                        }),
                    )
                }
                "fmi2GetRealOutputDerivatives" => {
                    let orders = vec![1; n_vr];
                    (
                        Exactly(fmi2Error),
                        self.timed(function, || {
                            (f.get_real_output_derivatives)(
                                c,
                                vp,
                                n_vr,
                                orders.as_ptr(),
                                reals.as_mut_ptr(),
                            )
                        }),
                    )
                }
                "fmi2CancelStep" => (
                    Exactly(fmi2Error),
                    self.timed(function, || (f.cancel_step)(c)),
                ),
                "fmi2DoStep" => {
                    let u = rng.uniform(0.0, 0.05);
                    let h = pick(
                        rng,
                        &[1e-3, 1e-3, 1e-3, 1e-2, 0.1, 0.5, u, u, -1e-3, 0.0, f64::NAN],
                    );
                    let now = sh.time.unwrap_or(f64::NAN);
                    let at = if rng.next_u64() % 16 == 0 {
                        value(rng)
                    } else {
                        now
                    };
                    let end = at + h;
                    let ok_args = at.is_finite()
                        && h.is_finite()
                        && h > 0.0
                        && (at - now).abs() <= 1e-12 * now.abs().max(1.0)
                        && sh.stop.is_none_or(|s| end <= s + 1e-12 * s.abs().max(1.0));
                    let e = if !(allowed && ok_args) {
                        Exactly(fmi2Error)
                    } else if sh.tame() {
                        Exactly(fmi2OK)
                    } else {
                        Expect::Numeric(fmi2OK, fmi2Discard)
                    };
                    let got = self.timed(function, || (f.do_step)(c, at, h, 1));
                    match got {
                        fmi2OK => next.time = Some(end),
                        fmi2Discard => {
                            next.state = S::StepFailed;
                            next.time = None;
                        }
                        _ => {}
                    }
                    (e, got)
                }
                "fmi2GetStatus"
                | "fmi2GetRealStatus"
                | "fmi2GetIntegerStatus"
                | "fmi2GetBooleanStatus"
                | "fmi2GetStringStatus" => {
                    let kind = (rng.next_u64() % 6) as i32 - 1;
                    let null_out = rng.next_u64() % 16 == 0;
                    // §4.2.3: fmi2LastSuccessfulTime is a Real status, fmi2Terminated a
                    // Boolean one; the kinds about asynchronous steps have nothing to say in
                    // a synchronous FMU (fmi2Discard), nor have the other getters.
                    let answers = match function {
                        "fmi2GetRealStatus" => kind == fmi2LastSuccessfulTime,
                        "fmi2GetBooleanStatus" => kind == fmi2Terminated,
                        _ => false,
                    };
                    // fmi2StatusKind has the values 0 to 3 (fmi2DoStepStatus to fmi2Terminated);
                    // any other is not a status kind and is refused.
                    let valid_kind = (0..=3).contains(&kind);
                    let e = if !allowed || null_out || !valid_kind {
                        Exactly(fmi2Error)
                    } else if answers {
                        Exactly(fmi2OK)
                    } else {
                        Exactly(fmi2Discard)
                    };
                    let mut r = 0.0;
                    let mut i = 0i32;
                    let mut st = fmi2OK;
                    let mut s: fmi2String = std::ptr::null();
                    let got = match function {
                        "fmi2GetStatus" => self.timed(function, || {
                            (f.get_status)(
                                c,
                                kind,
                                if null_out {
                                    std::ptr::null_mut()
                                } else {
                                    &mut st
                                },
                            )
                        }),
                        "fmi2GetRealStatus" => self.timed(function, || {
                            (f.get_real_status)(
                                c,
                                kind,
                                if null_out {
                                    std::ptr::null_mut()
                                } else {
                                    &mut r
                                },
                            )
                        }),
                        "fmi2GetIntegerStatus" => self.timed(function, || {
                            (f.get_integer_status)(
                                c,
                                kind,
                                if null_out {
                                    std::ptr::null_mut()
                                } else {
                                    &mut i
                                },
                            )
                        }),
                        "fmi2GetBooleanStatus" => self.timed(function, || {
                            (f.get_boolean_status)(
                                c,
                                kind,
                                if null_out {
                                    std::ptr::null_mut()
                                } else {
                                    &mut i
                                },
                            )
                        }),
                        _ => self.timed(function, || {
                            (f.get_string_status)(
                                c,
                                kind,
                                if null_out {
                                    std::ptr::null_mut()
                                } else {
                                    &mut s
                                },
                            )
                        }),
                    };
                    if got == fmi2OK && function == "fmi2GetRealStatus" {
                        self.finite(function, &[r]);
                        if let Some(t) = sh.time {
                            assert_eq!(r, t, "fmi2LastSuccessfulTime");
                        }
                    }
                    if got == fmi2OK && function == "fmi2GetBooleanStatus" {
                        assert!(i == 0 || i == 1, "a Boolean: {i}");
                    }
                    (e, got)
                }
                "fmi2EnterEventMode" => {
                    if allowed {
                        next.state = S::EventMode;
                    }
                    (
                        ok_if(allowed),
                        self.timed(function, || (f.enter_event_mode)(c)),
                    )
                }
                "fmi2NewDiscreteStates" => {
                    let mut info = fmi2EventInfo::default();
                    let p = if null {
                        std::ptr::null_mut()
                    } else {
                        &mut info as *mut _
                    };
                    let got = self.timed(function, || (f.new_discrete_states)(c, p));
                    if got == fmi2OK && info.nextEventTimeDefined != 0 {
                        self.finite(function, &[info.nextEventTime]);
                    }
                    (ok_if(allowed && !null), got)
                }
                "fmi2EnterContinuousTimeMode" => {
                    if allowed {
                        next.state = S::ContinuousTimeMode;
                    }
                    (
                        ok_if(allowed),
                        self.timed(function, || (f.enter_continuous_time_mode)(c)),
                    )
                }
                "fmi2CompletedIntegratorStep" => {
                    let (mut e, mut t) = (7, 7);
                    let pe = if null {
                        std::ptr::null_mut()
                    } else {
                        &mut e as *mut i32
                    };
                    let got =
                        self.timed(function, || (f.completed_integrator_step)(c, 1, pe, &mut t));
                    if got == fmi2OK {
                        assert_eq!((e, t), (0, 0), "no step events, no termination");
                    }
                    (ok_if(allowed && !null), got)
                }
                "fmi2SetTime" => {
                    let t = match rng.next_u64() % 4 {
                        0 => value(rng),
                        _ => sh.time.unwrap_or(0.0) + rng.uniform(0.0, 1e-3),
                    };
                    // A time beyond ±1e9 s is outside the model's domain and refused.
                    let ok = allowed && t.is_finite() && t.abs() <= 1e9;
                    if ok {
                        next.time = Some(t);
                    }
                    (ok_if(ok), self.timed(function, || (f.set_time)(c, t)))
                }
                "fmi2SetContinuousStates" => {
                    let nx = pick(rng, &[8usize, 8, 8, 7, 0]);
                    let x: Vec<f64> = (0..8)
                        .map(|_| {
                            if rng.next_u64() % 4 == 0 {
                                value(rng)
                            } else {
                                rng.uniform(-0.1, 0.1)
                            }
                        })
                        .collect();
                    let p = if null { std::ptr::null() } else { x.as_ptr() };
                    let ok =
                        allowed && (!null || nx == 0) && nx == 8 && x.iter().all(|v| v.is_finite());
                    // Beyond 1000 times its nominal a state is outside the model's domain:
                    // discarded (not taken), so that the integrator may retry.
                    let nominal = shorad_launch::model::STATE_SCALES;
                    let inside = x.iter().zip(nominal).all(|(v, n)| v.abs() <= 1e3 * n);
                    if ok && inside {
                        next.states_tame = x.iter().all(|v| v.abs() <= 10.0);
                    }
                    (
                        if ok && !inside {
                            Exactly(fmi2Discard)
                        } else {
                            ok_if(ok)
                        },
                        self.timed(function, || (f.set_continuous_states)(c, p, nx)),
                    )
                }
                "fmi2GetDerivatives"
                | "fmi2GetEventIndicators"
                | "fmi2GetContinuousStates"
                | "fmi2GetNominalsOfContinuousStates" => {
                    let right = if function == "fmi2GetEventIndicators" {
                        2
                    } else {
                        8
                    };
                    let n = pick(rng, &[right, right, right, right + 1, 0]);
                    let mut x = vec![0.0; n.max(1)];
                    let p = if null {
                        std::ptr::null_mut()
                    } else {
                        x.as_mut_ptr()
                    };
                    let args = (!null || n == 0) && n == right;
                    let uses_model = function != "fmi2GetNominalsOfContinuousStates";
                    // Before initialization ends the model is the static equilibrium of the
                    // parameters set: the relations must hold.
                    let no_model = uses_model && !sh.initialized && !sh.relations_hold();
                    let e = if !(allowed && args) || no_model {
                        Exactly(fmi2Error)
                    } else if matches!(function, "fmi2GetDerivatives" | "fmi2GetEventIndicators") {
                        // Non-finite values are discarded, never returned: wild states do it,
                        // and so does a time set far past a time event the importer has not
                        // handled (the thrust law's piece stays that of the last event).
                        Expect::Numeric(fmi2OK, fmi2Discard)
                    } else {
                        Exactly(fmi2OK)
                    };
                    let got = match function {
                        "fmi2GetDerivatives" => {
                            self.timed(function, || (f.get_derivatives)(c, p, n))
                        }
                        "fmi2GetEventIndicators" => {
                            self.timed(function, || (f.get_event_indicators)(c, p, n))
                        }
                        "fmi2GetContinuousStates" => {
                            self.timed(function, || (f.get_continuous_states)(c, p, n))
                        }
                        _ => {
                            self.timed(function, || (f.get_nominals_of_continuous_states)(c, p, n))
                        }
                    };
                    if got == fmi2OK && n > 0 {
                        if sh.tame() || function != "fmi2GetEventIndicators" {
                            self.finite(function, &x[..n]);
                        } else {
                            self.wild(function, &x[..n]);
                        }
                    }
                    if got == fmi2OK && function == "fmi2GetNominalsOfContinuousStates" {
                        assert!(x.iter().all(|v| *v > 0.0), "nominals are positive: {x:?}");
                    }
                    (e, got)
                }
                // A function needing an FMU state when none is saved: take one instead.
                "fmi2SetFMUstate"
                | "fmi2FreeFMUstate"
                | "fmi2SerializedFMUstateSize"
                | "fmi2SerializeFMUstate" => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let got = self.timed("fmi2GetFMUstate", || (f.get_fmu_state)(c, &mut s));
                    if got == fmi2OK {
                        self.saved.push(Saved {
                            owner: c,
                            s,
                            sh: sh.clone(),
                        });
                    }
                    let legal = tables::cell(sh.iface, "fmi2GetFMUstate", sh.state).legal();
                    self.check("fmi2GetFMUstate", k, ok_if(legal), got);
                    if got == fmi2OK {
                        self.pool[k].sh = next;
                    }
                    return;
                }
                other => panic!("the fuzzer makes no call of {other}"),
            }
        };
        self.check(function, k, expect, got);
        if got == fmi2Error {
            // fmi2SetReal applies its values one by one until the first refused.
            self.pool[k].sh.params = next.params;
            self.pool[k].sh.inputs = next.inputs;
        } else {
            self.pool[k].sh = next;
        }
    }

    /// Brings instance k to a running state with valid calls (checked like any other).
    fn rearm(&mut self, k: usize) {
        let f = self.f;
        let c = self.pool[k].c;
        let iface = self.pool[k].sh.iface;
        type Call = fn(&Fmi2, fmi2Component) -> fmi2Status;
        let steps: &[(&'static str, Call)] = &[
            // SAFETY: c is live.
            ("fmi2Reset", |f, c| unsafe { (f.reset)(c) }),
            // SAFETY: c is live.
            ("fmi2SetupExperiment", |f, c| unsafe {
                (f.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0)
            }),
            // SAFETY: c is live.
            ("fmi2EnterInitializationMode", |f, c| unsafe {
                (f.enter_initialization_mode)(c)
            }),
            // SAFETY: c is live.
            ("fmi2ExitInitializationMode", |f, c| unsafe {
                (f.exit_initialization_mode)(c)
            }),
        ];
        for &(function, call) in steps {
            let legal = tables::cell(iface, function, self.pool[k].sh.state).legal();
            let got = self.timed(function, || call(f, c));
            let mut next = self.pool[k].sh.clone();
            match function {
                "fmi2Reset" => next = Shadow::new(iface),
                "fmi2SetupExperiment" => {
                    next.tolerance = None;
                    next.start = 0.0;
                    next.stop = None;
                }
                "fmi2EnterInitializationMode" => {
                    next.state = S::InitializationMode;
                    next.time = Some(0.0);
                }
                _ => {
                    next.initialized = true;
                    next.state = match iface {
                        Iface::CoSimulation => S::StepComplete,
                        Iface::ModelExchange => S::EventMode,
                    };
                }
            }
            let ok = legal && (function != "fmi2ExitInitializationMode" || next.relations_hold());
            self.check(function, k, ok_if(ok), got);
            if got == fmi2OK {
                self.pool[k].sh = next;
            } else {
                return;
            }
        }
        if iface == Iface::ModelExchange && self.rng.next_u64() % 2 == 0 {
            self.call(k, "fmi2NewDiscreteStates");
            self.call(k, "fmi2EnterContinuousTimeMode");
        }
    }
}

#[test]
fn random_call_sequences_get_the_status_the_shadow_model_expects() {
    let calls: u64 = std::env::var("SHORAD_FUZZ_CALLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let seed: u64 = std::env::var("SHORAD_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2026);
    let limit_ms: u64 = std::env::var("SHORAD_FUZZ_CALL_LIMIT_MS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000);
    let log = Log::new();
    let functions = tables::instance_functions();
    let mut z = Fuzz {
        f: fmi2(),
        rng: Rng::new(seed),
        log: &log,
        pool: Vec::new(),
        saved: Vec::new(),
        good: None,
        cov: Coverage::default(),
        limit: Duration::from_millis(limit_ms),
        n: 0,
    };
    let t0 = Instant::now();
    while z.cov.calls < calls {
        if (z.pool.is_empty() || z.rng.next_u64() % 200 == 0) && z.pool.len() < 4 {
            z.instantiate();
        }
        let k = (z.rng.next_u64() % z.pool.len() as u64) as usize;
        match z.rng.next_u64() % 100 {
            0 => z.instantiate_maybe_bad(),
            1 if z.pool.len() > 1 => z.free_instance(k),
            2 | 3 => z.rearm(k),
            // Steps, and the Model Exchange integrator's loop, more often than the rest.
            4..=27 => {
                let function = match z.pool[k].sh.iface {
                    Iface::CoSimulation => "fmi2DoStep",
                    Iface::ModelExchange => pick(
                        &mut z.rng,
                        &[
                            "fmi2SetTime",
                            "fmi2SetContinuousStates",
                            "fmi2GetDerivatives",
                            "fmi2GetEventIndicators",
                            "fmi2CompletedIntegratorStep",
                            "fmi2EnterEventMode",
                            "fmi2NewDiscreteStates",
                            "fmi2EnterContinuousTimeMode",
                        ],
                    ),
                };
                z.call(k, function);
            }
            // An instance in the error state is mostly reset.
            28..=40 if z.pool[k].sh.state == S::Error => z.rearm(k),
            // Two thirds of the rest: a function its state allows (from the transcribed
            // tables); the others: any function.
            _ => {
                let sh = &z.pool[k].sh;
                let allowed: Vec<&'static str> = functions
                    .iter()
                    .copied()
                    .filter(|f| {
                        tables::cell(sh.iface, f, sh.state).legal() && !tables::not_provided(f)
                    })
                    .collect();
                let function = if z.rng.next_u64() % 3 != 0 && !allowed.is_empty() {
                    pick(&mut z.rng, &allowed)
                } else {
                    pick(&mut z.rng, &functions)
                };
                z.call(k, function);
            }
        }
        if z.n % 1024 == 0 {
            log.take();
        }
        z.n += 1;
    }
    let elapsed = t0.elapsed();
    for s in std::mem::take(&mut z.saved) {
        let mut st = s.s;
        // SAFETY: each saved state's owner is live (states are freed with their owner).
        unsafe { (z.f.free_fmu_state)(s.owner, &mut st) };
    }
    for s in std::mem::take(&mut z.pool) {
        z.f.free(s.c);
    }
    let cov = &z.cov;
    let mut totals = [0u64; 6];
    println!(
        "fuzz seed {seed}: {} calls ({} iterations) in {elapsed:.1?}, per function and status:",
        z.cov.calls, z.n
    );
    println!(
        "  {:<36} {:>9} {:>9} {:>9} {:>9}",
        "function", "OK", "Warning", "Discard", "Error"
    );
    for (function, n) in &cov.per_function {
        println!(
            "  {function:<36} {:>9} {:>9} {:>9} {:>9}",
            n[0], n[1], n[2], n[3]
        );
        for (t, v) in totals.iter_mut().zip(n) {
            *t += v;
        }
    }
    println!(
        "  {:<36} {:>9} {:>9} {:>9} {:>9}",
        "all", totals[0], totals[1], totals[2], totals[3]
    );
    for (i, name) in STATUS_NAMES.iter().enumerate().skip(4) {
        assert_eq!(totals[i], 0, "this FMU never returns {name}");
    }
    println!(
        "  statuses predicted exactly: {}; value-dependent: {} (of which {} took the failure branch: {} discarded steps or non-finite derivatives of wild launches, {} decodable mutants accepted); finite values checked after fmi2OK: {}; values of wild launches: {} ({} non-finite); slowest call {:?} ({}), limit {limit_ms} ms",
        cov.exact, cov.numeric, cov.numeric_failures, cov.numeric_failures - cov.mutants_accepted, cov.mutants_accepted, cov.finite_checked, cov.wild_values, cov.wild_nonfinite, cov.slowest.0, cov.slowest.1
    );
    // Every function of both interfaces was called, and each got fmi2OK somewhere, except
    // those this FMU never answers with fmi2OK.
    for function in &functions {
        let n = cov.per_function.get(function).copied().unwrap_or_default();
        assert!(n.iter().sum::<u64>() > 0, "{function} was never called");
        let never_ok = tables::not_provided(function)
            || matches!(
                *function,
                "fmi2GetStatus" | "fmi2GetIntegerStatus" | "fmi2GetStringStatus"
            );
        if !never_ok && calls >= 100_000 {
            assert!(n[0] > 0, "{function} never returned fmi2OK");
        }
    }
}
