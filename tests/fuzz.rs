//! A seeded random driver over sequences of FMI calls with random arguments, and over the
//! FMU-state deserializer. SHORAD_FUZZ_CALLS sets the number of calls (default 1,000,000);
//! SHORAD_FUZZ_SEED the seed. Every call must return a valid status; nothing may crash.

mod api;
mod common;

use std::ffi::{c_char, CString};

use api::*;
use common::Rng;
use fmi2Status::*;

fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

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
            shorad_launch::model::PARAMS[(rng.next_u64() % 25) as usize].default
                * rng.uniform(0.5, 1.5)
        }
    }
}

struct Slot {
    c: fmi2Component,
    t: f64,
}

/// Mutates serialized bytes; with `fix`, repairs the checksum so the decoder behind it runs.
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

#[test]
fn random_call_sequences_never_crash() {
    let calls: u64 = std::env::var("SHORAD_FUZZ_CALLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let seed: u64 = std::env::var("SHORAD_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(2026);
    let mut rng = Rng::new(seed);
    let log = Log::new();
    let mut pool: Vec<Slot> = Vec::new();
    let mut states: Vec<(fmi2Component, fmi2FMUstate)> = Vec::new();
    let good_guid = CString::new(guid()).unwrap();
    let mut good_bytes: Vec<u8> = Vec::new();
    let mut counts = [0u64; 6];
    let nvars = shorad_launch::fmu::variables::VARIABLES.len() as u64;
    for n in 0..calls {
        if (pool.is_empty() || rng.next_u64() % 200 == 0) && pool.len() < 4 {
            let c = log.instantiate(pick(&mut rng, &["a", "%s%n", "b\u{e9}"]));
            assert!(!c.is_null());
            pool.push(Slot { c, t: 0.0 });
        }
        let k = (rng.next_u64() % pool.len() as u64) as usize;
        let c = pool[k].c;
        let t = pool[k].t;
        let vr_len = (rng.next_u64() % 4) as usize;
        let vrs: Vec<u32> = (0..vr_len)
            .map(|_| (rng.next_u64() % (nvars + 3)) as u32)
            .collect();
        let null_arrays = rng.next_u64() % 10 == 0;
        let vp: *const u32 = if null_arrays {
            std::ptr::null()
        } else {
            vrs.as_ptr()
        };
        let mut reals = vec![0.0; vr_len];
        let mut ints = vec![0i32; vr_len];
        let vals: Vec<f64> = (0..vr_len).map(|_| value(&mut rng)).collect();
        // SAFETY: every non-NULL pointer is valid for the length passed; instances and states
        // come from the pools of live ones.
        let status = unsafe {
            match rng.next_u64() % 22 {
                0 => {
                    let (tol, v, stop) = (value(&mut rng), value(&mut rng), value(&mut rng));
                    let start = pick(&mut rng, &[0.0, t, v]);
                    ffi::setup_experiment::<L>(
                        c,
                        (rng.next_u64() % 2) as i32,
                        tol,
                        start,
                        (rng.next_u64() % 2) as i32,
                        stop,
                    )
                }
                1 => ffi::enter_initialization_mode::<L>(c),
                2 => ffi::exit_initialization_mode::<L>(c),
                3..=5 => {
                    let u = rng.uniform(0.0, 0.05);
                    let h = pick(
                        &mut rng,
                        &[1e-3, 1e-3, 1e-2, 0.1, 0.5, -1e-3, 0.0, f64::NAN, u],
                    );
                    let at = if rng.next_u64() % 8 == 0 {
                        value(&mut rng)
                    } else {
                        t
                    };
                    let r = ffi::do_step::<L>(c, at, h, 1);
                    if r == fmi2OK {
                        pool[k].t = at + h;
                    }
                    r
                }
                6 => ffi::get_real::<L>(
                    c,
                    vp,
                    vr_len,
                    if null_arrays {
                        std::ptr::null_mut()
                    } else {
                        reals.as_mut_ptr()
                    },
                ),
                7 | 8 => ffi::set_real::<L>(
                    c,
                    vp,
                    vr_len,
                    if null_arrays {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    },
                ),
                9 => ffi::get_integer::<L>(c, vp, vr_len, ints.as_mut_ptr()),
                10 => ffi::set_integer::<L>(c, vp, vr_len, ints.as_ptr()),
                11 => {
                    let mut b = vec![0i32; vr_len];
                    if rng.next_u64() % 2 == 0 {
                        ffi::get_boolean::<L>(c, vp, vr_len, b.as_mut_ptr())
                    } else {
                        ffi::set_boolean::<L>(c, vp, vr_len, b.as_ptr())
                    }
                }
                12 => {
                    let mut s: Vec<fmi2String> = vec![std::ptr::null(); vr_len];
                    ffi::get_string::<L>(c, vp, vr_len, s.as_mut_ptr())
                }
                13 => {
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let r = ffi::get_fmu_state::<L>(c, &mut s);
                    if r == fmi2OK {
                        states.push((c, s));
                    }
                    r
                }
                14 if !states.is_empty() => {
                    let (_, s) = states[(rng.next_u64() % states.len() as u64) as usize];
                    ffi::set_fmu_state::<L>(c, s)
                }
                15 if !states.is_empty() => {
                    let i = (rng.next_u64() % states.len() as u64) as usize;
                    let (_, mut s) = states.swap_remove(i);
                    ffi::free_fmu_state::<L>(c, &mut s)
                }
                16 if !states.is_empty() => {
                    let (_, s) = states[(rng.next_u64() % states.len() as u64) as usize];
                    let mut size = 0;
                    let r = ffi::serialized_fmu_state_size::<L>(c, s, &mut size);
                    if r == fmi2OK {
                        let mut b = vec![0u8; size];
                        let r = ffi::serialize_fmu_state::<L>(
                            c,
                            s,
                            b.as_mut_ptr() as *mut c_char,
                            size,
                        );
                        if r == fmi2OK {
                            good_bytes = b;
                        }
                        r
                    } else {
                        r
                    }
                }
                17 | 18 => {
                    let bytes = if good_bytes.is_empty() {
                        vec![1, 2, 3]
                    } else {
                        mutate(&mut rng, &good_bytes)
                    };
                    let mut s: fmi2FMUstate = std::ptr::null_mut();
                    let r = ffi::deserialize_fmu_state::<L>(
                        c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut s,
                    );
                    if r == fmi2OK {
                        states.push((c, s));
                    }
                    r
                }
                19 => {
                    let cats = [
                        c"logEvents".as_ptr(),
                        c"logCalls".as_ptr(),
                        c"bogus".as_ptr(),
                    ];
                    let n = (rng.next_u64() % 4) as usize;
                    let start = (rng.next_u64() % 2) as usize;
                    ffi::set_debug_logging::<L>(
                        c,
                        (rng.next_u64() % 2) as i32,
                        n.min(3 - start),
                        cats[start..].as_ptr(),
                    )
                }
                20 => {
                    let kind = (rng.next_u64() % 6) as i32 - 1;
                    let mut r = 0.0;
                    let mut b = 0;
                    if rng.next_u64() % 2 == 0 {
                        ffi::get_real_status::<L>(c, kind, &mut r)
                    } else {
                        ffi::get_boolean_status::<L>(c, kind, &mut b)
                    }
                }
                _ => match rng.next_u64() % 4 {
                    0 => ffi::reset::<L>(c),
                    1 => ffi::terminate::<L>(c),
                    2 => {
                        // Free an instance (and its states) and make a new one later.
                        states.retain(|(owner, s)| {
                            if *owner == c {
                                let mut s = *s;
                                ffi::free_fmu_state::<L>(c, &mut s);
                                false
                            } else {
                                true
                            }
                        });
                        let bad = ffi::instantiate::<L>(
                            c"x".as_ptr(),
                            (rng.next_u64() % 3) as i32,
                            if rng.next_u64() % 2 == 0 {
                                c"{bad}".as_ptr()
                            } else {
                                good_guid.as_ptr()
                            },
                            std::ptr::null(),
                            &log.callbacks(),
                            0,
                            0,
                        );
                        free(bad);
                        free(c);
                        pool.swap_remove(k);
                        fmi2OK
                    }
                    _ => ffi::unsupported::<L>(
                        c,
                        &fmi2::Call::GET_DIRECTIONAL_DERIVATIVE,
                        "not provided",
                    ),
                },
            }
        };
        match status {
            fmi2OK => counts[0] += 1,
            fmi2Warning => counts[1] += 1,
            fmi2Discard => counts[2] += 1,
            fmi2Error => counts[3] += 1,
            s => panic!("call {n}: status {s:?} is never returned by this FMU"),
        }
        if !pool.is_empty() && rng.next_u64() % 50 == 0 {
            // Re-arm an instance so that the sequence keeps reaching the stepping states.
            let c = pool[k.min(pool.len() - 1)].c;
            let k = k.min(pool.len() - 1);
            reset(c);
            setup(c, None);
            enter_init(c);
            exit_init(c);
            pool[k].t = 0.0;
        }
        if n % 1024 == 0 {
            log.take();
        }
        counts[5] += 1;
    }
    for (c, mut s) in states {
        // SAFETY: c is live (states of freed instances were freed with them).
        unsafe { ffi::free_fmu_state::<L>(c, &mut s) };
    }
    for s in pool {
        free(s.c);
    }
    println!(
        "fuzz seed {seed}: {} calls: {} OK, {} warning, {} discard, {} error; no crash",
        counts[5], counts[0], counts[1], counts[2], counts[3]
    );
}
