//! The model against docs/physics.md: test vector, mass-matrix properties, energy, equilibrium, ranges.
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix notation

mod common;

use common::Rng;
use nalgebra::{Matrix4, Vector4};
use shorad_launch::model::{Inputs, Model, Params, Phase, State, PARAMS};
use shorad_launch::simulation::Simulator;
use shorad_launch::solver::{OdeSystem, Tolerances, Tsit5};

fn state(q: [f64; 4], qd: [f64; 4]) -> State {
    let mut x = State::zeros();
    for i in 0..4 {
        x[i] = q[i];
        x[4 + i] = qd[i];
    }
    x
}

/// A random state after the exit: coordinates and rates of the launcher, the missile's at
/// their exit values.
/// Random ground offsets and rates, as large as a rough site gives.
fn ground_inputs(rng: &mut Rng) -> Inputs {
    Inputs {
        y1: rng.uniform(-0.01, 0.01),
        y2: rng.uniform(-0.01, 0.01),
        v1: rng.uniform(-0.1, 0.1),
        v2: rng.uniform(-0.1, 0.1),
    }
}

/// A random state with the missile on the tube: anywhere along it, moving either way.
fn tube_state(rng: &mut Rng) -> ([f64; 4], [f64; 4]) {
    let q = [
        rng.uniform(-0.2, 0.2),
        rng.uniform(-0.5, 0.5),
        rng.uniform(-0.5, 0.5),
        rng.uniform(0.0, 1.5),
    ];
    let qd = [
        rng.uniform(-2.0, 2.0),
        rng.uniform(-4.0, 4.0),
        rng.uniform(-10.0, 10.0),
        rng.uniform(-5.0, 60.0),
    ];
    (q, qd)
}

fn exited_state(rng: &mut Rng) -> ([f64; 4], [f64; 4]) {
    let q = [
        rng.uniform(-0.2, 0.2),
        rng.uniform(-0.5, 0.5),
        rng.uniform(-0.5, 0.5),
        1.1,
    ];
    let qd = [
        rng.uniform(-2.0, 2.0),
        rng.uniform(-4.0, 4.0),
        rng.uniform(-10.0, 10.0),
        49.0,
    ];
    (q, qd)
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-3)
}

#[test]
fn test_vector_of_model_md() {
    let model = Model::new(Params::default()).unwrap();
    let x = state([0.01, 0.05, -0.1, 0.3], [0.5, 2.0, -4.0, 30.0]);
    let t = 0.02;
    let motor = model.schedule.at(t);
    assert!(close(motor.thrust, 17896.0, 1e-9));
    assert!(close(motor.mass, 16.868106, 1e-7), "{}", motor.mass);
    assert!(close(motor.inertia, 5.830411, 1e-6), "{}", motor.inertia);

    let eq = model.equations(t, &x, Phase::InTube, &Inputs::default());
    let m_ref = Matrix4::new(
        164.868106, -1.735320, 1.873505, 15.669485, -1.735320, 24.768518, 2.760801, -4.212216,
        1.873505, 2.760801, 10.420541, 0.0, 15.669485, -4.212216, 0.0, 16.868106,
    );
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (eq.mass[(i, j)] - m_ref[(i, j)]).abs() < 2e-6,
                "M[{i},{j}] = {} != {}",
                eq.mass[(i, j)],
                m_ref[(i, j)]
            );
        }
    }
    let f_ref = [12350.8113, -1594.79256, 1684.17924, 17860.0599];
    for i in 0..4 {
        assert!(
            close(eq.force[i], f_ref[i], 1e-8),
            "f[{i}] = {}",
            eq.force[i]
        );
    }
    let a = model
        .accelerations(t, &x, Phase::InTube, &Inputs::default())
        .unwrap();
    let qdd_ref = [-31.49681, 107.54208, 138.79187, 1114.92000];
    for i in 0..4 {
        assert!(close(a.qdd[i], qdd_ref[i], 1e-6), "qdd[{i}] = {}", a.qdd[i]);
    }
    let a2 = model
        .accelerations(t, &x, Phase::Exited, &Inputs::default())
        .unwrap();
    let qdd2_ref = [3.568414, -54.186639, 157.226563, 0.0];
    for i in 0..4 {
        assert!(
            close(a2.qdd[i], qdd2_ref[i], 1e-6),
            "exited qdd[{i}] = {}",
            a2.qdd[i]
        );
    }
}

#[test]
fn exited_equations_match_the_separately_derived_three_dof_form() {
    // docs/physics.md [eq:exited]: the phase-2 equations written out, at random states.
    let p = Params::default();
    let model = Model::new(p).unwrap();
    let mut rng = Rng::new(7);
    for _ in 0..200 {
        let (q, qd) = exited_state(&mut rng);
        let x = state(q, qd);
        let inp = Inputs::default();
        let eq = model.equations(1.0, &x, Phase::Exited, &inp);
        let (sp, cp) = q[1].sin_cos();
        let l11 = model.preload.lambda11 + q[0] + p.legs_l1 * q[1];
        let l12 = model.preload.lambda12 + q[0] - p.legs_l2 * q[1];
        let l31 = model.preload.lambda31 + q[2] - q[1];
        let s11 = p.legs_k1 * l11 + p.legs_c1 * (qd[0] + p.legs_l1 * qd[1]);
        let s12 = p.legs_k2 * l12 + p.legs_c2 * (qd[0] - p.legs_l2 * qd[1]);
        let s31 = p.sight_k * l31 + p.sight_c * (qd[2] - qd[1]);
        let (mp, mv, h, g) = (p.stand_m, p.sight_m, p.sight_h, p.g);
        let m = [
            [mp + mv, -mv * h * sp, 0.0],
            [-mv * h * sp, p.stand_j + mv * h * h, 0.0],
            [0.0, 0.0, p.sight_j],
        ];
        let f = [
            -(mp + mv) * g + mv * h * cp * qd[1] * qd[1] - s11 - s12,
            mv * g * h * sp - p.legs_l1 * s11 + p.legs_l2 * s12 + s31,
            -s31,
        ];
        for i in 0..3 {
            for j in 0..3 {
                assert!((eq.mass[(i, j)] - m[i][j]).abs() < 1e-12 * (1.0 + m[i][j].abs()));
            }
            assert!(
                (eq.force[i] - f[i]).abs() < 1e-9 * (1.0 + f[i].abs()),
                "f{i}"
            );
        }
    }
}

/// Parameter set `set` of a closed-form test: the defaults first, then the masses, inertias,
/// hinge height, every spring and damper, the recoil share and the elevation drawn around them.
fn varied_params(rng: &mut Rng, set: usize) -> Params {
    let mut p = Params::default();
    if set > 0 {
        p.stand_m *= rng.uniform(0.5, 2.0);
        p.sight_m *= rng.uniform(0.5, 2.0);
        p.sight_h *= rng.uniform(0.2, 2.0);
        p.stand_j *= rng.uniform(0.5, 2.0);
        p.sight_j *= rng.uniform(0.5, 2.0);
        p.legs_k1 *= rng.uniform(0.3, 3.0);
        p.legs_k2 *= rng.uniform(0.3, 3.0);
        p.legs_c1 *= rng.uniform(0.3, 3.0);
        p.legs_c2 *= rng.uniform(0.3, 3.0);
        p.sight_k *= rng.uniform(0.3, 3.0);
        p.sight_c *= rng.uniform(0.3, 3.0);
        p.recoil = rng.uniform(0.0, 1.0);
        p.elevation = rng.uniform(0.2, 1.5);
    }
    p
}

#[test]
fn the_closed_form_after_exit_is_the_general_assembly_solved() {
    // Model::exited_accelerations (the fast path of the derivative after the exit) against
    // the general assembly of equations_of solved with x_r frozen, at random states, ground
    // inputs and parameter sets.
    let mut rng = Rng::new(11);
    for set in 0..20 {
        let model = Model::new(varied_params(&mut rng, set)).unwrap();
        for _ in 0..50 {
            let (q, qd) = exited_state(&mut rng);
            let x = state(q, qd);
            let inp = ground_inputs(&mut rng);
            let general = model
                .equations(1.0, &x, Phase::Exited, &inp)
                .solve(Phase::Exited.frozen())
                .unwrap();
            let fast = model.exited_accelerations(&x, &inp).unwrap();
            for i in 0..4 {
                assert!(
                    (fast[i] - general[i]).abs() <= 1e-12 * (1.0 + general.amax()),
                    "set {set}, q̈[{i}]: {} vs {}",
                    fast[i],
                    general[i]
                );
            }
        }
    }
}

#[test]
fn the_closed_form_on_the_tube_is_the_general_assembly() {
    // Model::tube_equations (M and f while the missile is on its stop or in the tube, the
    // path of the derivative there) against the general assembly of equations_of, every entry,
    // at random states (the missile anywhere along the tube, moving either way), times through
    // the thrust law, ground inputs and parameter sets, in both phases.
    let mut rng = Rng::new(13);
    for set in 0..20 {
        let model = Model::new(varied_params(&mut rng, set)).unwrap();
        for _ in 0..50 {
            let (q, qd) = tube_state(&mut rng);
            let x = state(q, qd);
            let inp = ground_inputs(&mut rng);
            let t = rng.uniform(0.0, 1.2);
            for phase in [Phase::Held, Phase::InTube] {
                let general = model.equations(t, &x, phase, &inp);
                let motor = model.schedule.motor(t);
                let trig = (q[1].sin(), q[1].cos());
                let (fast, _) = model.tube_equations(&x, &inp, motor, trig);
                let (m, f) = (general.mass.amax(), general.force.amax());
                for i in 0..4 {
                    for j in 0..4 {
                        assert!(
                            (fast.mass[(i, j)] - general.mass[(i, j)]).abs() <= 1e-13 * m,
                            "set {set}, M[{i}][{j}]: {} vs {}",
                            fast.mass[(i, j)],
                            general.mass[(i, j)]
                        );
                    }
                    assert!(
                        (fast.force[i] - general.force[i]).abs() <= 1e-12 * f,
                        "set {set}, f[{i}]: {} vs {}",
                        fast.force[i],
                        general.force[i]
                    );
                }
            }
        }
    }
}

#[test]
fn the_outputs_in_closed_form_are_those_of_the_general_assembly() {
    // Model::outputs (closed-form accelerations and leg forces in every phase) against
    // Model::outputs_assembled (configuration, assembly, solve), every field, at random
    // states (on the tube at random times, or after the exit), ground inputs and parameter
    // sets.
    let mut rng = Rng::new(12);
    let exit = shorad_launch::model::ExitValues {
        time: 0.05,
        x: 1.1,
        speed: 49.0,
        accel: 900.0,
        mass: 16.6,
        inertia: 5.7,
        thrust: 17896.0,
        sight_phi: -2e-4,
        sight_w: 0.05,
    };
    for set in 0..20 {
        let mut p = varied_params(&mut rng, set);
        if set > 0 {
            p.sensor_along = rng.uniform(-0.5, 0.5);
        }
        let model = Model::new(p).unwrap();
        for draw in 0..150 {
            let phase = [Phase::Held, Phase::InTube, Phase::Exited][draw % 3];
            let (q, qd) = if phase == Phase::Exited {
                exited_state(&mut rng)
            } else {
                tube_state(&mut rng)
            };
            let x = state(q, qd);
            let inp = ground_inputs(&mut rng);
            let (t, exit) = match phase {
                Phase::Exited => (1.0, Some(&exit)),
                _ => (rng.uniform(0.0, 1.2), None),
            };
            let fast = model.outputs(t, &x, phase, &inp, exit);
            let general = model.outputs_assembled(t, &x, phase, &inp, exit);
            let pairs = [
                ("stand.a", fast.stand_a, general.stand_a),
                ("stand.alpha", fast.stand_alpha, general.stand_alpha),
                ("sight.alpha", fast.sight_alpha, general.sight_alpha),
                ("legs.F1", fast.leg_f1, general.leg_f1),
                ("legs.F2", fast.leg_f2, general.leg_f2),
                ("sensor.aAlong", fast.sensor_along, general.sensor_along),
                ("sensor.aAcross", fast.sensor_across, general.sensor_across),
                ("missile.a", fast.missile_a, general.missile_a),
                ("motor.thrust", fast.thrust, general.thrust),
                ("missile.m", fast.missile_m, general.missile_m),
                ("missile.j", fast.missile_j, general.missile_j),
                ("der(missile.v)", fast.der_missile_v, general.der_missile_v),
            ];
            for (name, a, b) in pairs {
                assert!(
                    (a - b).abs() <= 1e-12 * (1.0 + b.abs()),
                    "set {set}, {phase:?}, {name}: {a} vs {b}"
                );
            }
            assert_eq!(
                (fast.stand_y, fast.sight_w, fast.missile_x, fast.phase),
                (
                    general.stand_y,
                    general.sight_w,
                    general.missile_x,
                    general.phase
                )
            );
            assert_eq!(
                (fast.der_missile_x, fast.exit),
                (general.der_missile_x, general.exit)
            );
        }
    }
}

#[test]
fn mass_matrix_symmetric_positive_definite_in_every_phase() {
    let model = Model::new(Params::default()).unwrap();
    let mut rng = Rng::new(2026);
    let mut checked = 0;
    for phase in [Phase::Held, Phase::InTube, Phase::Exited] {
        for _ in 0..1000 {
            let q = [
                rng.uniform(-0.3, 0.3),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-3.0, 3.0),
            ];
            let qd = [0.0; 4].map(|_| rng.uniform(-50.0, 50.0));
            let t = rng.uniform(0.0, 1.2);
            let eq = model.equations(t, &state(q, qd), phase, &Inputs::default());
            let m = eq.mass;
            assert_eq!(m, m.transpose(), "M not exactly symmetric");
            // Positive definite on the coordinates that are free in this phase.
            let active = if phase == Phase::InTube { 4 } else { 3 };
            let block = m.view((0, 0), (active, active)).into_owned();
            let eig = block.symmetric_eigenvalues();
            let min = eig.iter().cloned().fold(f64::INFINITY, f64::min);
            assert!(min > 1e-3, "phase {phase:?}: min eigenvalue {min}");
            checked += 1;
        }
    }
    assert_eq!(checked, 3000);
}

struct Free<'a> {
    model: &'a Model,
}

impl OdeSystem<8> for Free<'_> {
    fn rhs(&self, t: f64, y: &State) -> State {
        self.model
            .derivative(t, y, Phase::InTube, &Inputs::default())
    }
}

fn conservative() -> Params {
    Params {
        legs_c1: 0.0,
        legs_c2: 0.0,
        sight_c: 0.0,
        motor_f: 0.0,
        ..Params::default()
    }
}

#[test]
fn energy_is_conserved_without_damping_and_thrust() {
    for (elevation, x0) in [
        (Params::default().elevation, 0.0),
        (35f64.to_radians(), 0.2),
    ] {
        let model = Model::new(Params {
            elevation,
            missile_x0: x0,
            ..conservative()
        })
        .unwrap();
        let sys = Free { model: &model };
        let x0s = state([0.02, -0.05, 0.1, x0], [0.3, 1.0, -3.0, 12.0]);
        let mut s = Tsit5::new(
            Tolerances {
                rtol: 1e-10,
                atol: 1e-12,
            },
            0.0,
            x0s,
        );
        s.restart(&sys, 0.0, x0s);
        let e0 = model.energy(0.0, &x0s, Phase::InTube, &Inputs::default());
        let mut worst: f64 = 0.0;
        for k in 1..=300 {
            while s.t() < k as f64 * 0.01 {
                s.step(&sys, k as f64 * 0.01).unwrap();
            }
            let e = model.energy(s.t(), s.y(), Phase::InTube, &Inputs::default());
            worst = worst.max(((e - e0) / e0).abs());
        }
        println!("elevation {elevation:.3} x0 {x0}: max |E-E0|/|E0| = {worst:.2e}");
        assert!(worst < 1e-8, "energy drift {worst:e}");
    }
}

#[test]
fn energy_is_conserved_after_exit() {
    let model = Model::new(conservative()).unwrap();
    let mut sim = Simulator::new(conservative(), 1e-10, 0.0).unwrap();
    let x0 = state([0.03, 0.1, -0.2, 1.1], [0.5, -2.0, 5.0, 0.0]);
    sim.set_state(Phase::Exited, x0);
    let e0 = model.energy(0.0, &x0, Phase::Exited, &Inputs::default());
    let mut worst: f64 = 0.0;
    for k in 1..=300 {
        sim.advance_to(k as f64 * 0.01).unwrap();
        let e = model.energy(sim.time(), &sim.state(), Phase::Exited, &Inputs::default());
        worst = worst.max(((e - e0) / e0).abs());
    }
    println!("3-DOF: max |E-E0|/|E0| = {worst:.2e}");
    assert!(worst < 1e-8);
}

#[test]
fn static_equilibrium_stays_at_rest_without_thrust() {
    for recoil in [0.0, 0.38, 1.0] {
        let p = Params {
            motor_f: 0.0,
            recoil,
            ..Params::default()
        };
        let mut sim = Simulator::new(p, 1e-10, 0.0).unwrap();
        let mut worst: f64 = 0.0;
        for k in 1..=3000 {
            sim.advance_to(k as f64 * 1e-3).unwrap();
            let x = sim.state();
            let dev = [
                x[0],
                x[1],
                x[2],
                x[3] - p.missile_x0,
                x[4],
                x[5],
                x[6],
                x[7],
            ];
            worst = dev.iter().fold(worst, |w, v| w.max(v.abs()));
        }
        assert_eq!(sim.phase(), Phase::Held);
        println!("recoil {recoil}: max |x - x_static| = {worst:.2e}");
        assert!(worst < 1e-12, "equilibrium drifted by {worst:e}");
    }
}

#[test]
fn static_preloads_of_model_md() {
    let m = Model::new(Params::default()).unwrap();
    assert!((m.preload.leg_loads[0] - 652.6814516129033).abs() < 1e-9);
    assert!((m.preload.leg_loads[1] - 965.9685483870969).abs() < 1e-9);
    assert!((m.preload.stop_reaction - 160.30961303163346).abs() < 1e-9);
    assert!((m.preload.lambda11 + 0.1813).abs() < 1e-4);
    assert!((m.preload.lambda12 + 0.0254).abs() < 1e-4);
    // q = 0 is an equilibrium: zero acceleration while held, positive stop reaction.
    let a = m
        .accelerations(0.0, &m.initial_state(), Phase::Held, &Inputs::default())
        .unwrap();
    assert!(a.qdd.norm() < 1e-12, "{:?}", a.qdd);
    assert!((a.stop_reaction - 160.30961303163346).abs() < 1e-9);
}

#[test]
fn every_parameter_out_of_range_is_named() {
    assert!(Params::default().validate().is_ok());
    for spec in PARAMS {
        for bad in [f64::NAN, f64::INFINITY, -1.0, 2.0] {
            let mut p = Params::default();
            (spec.set)(&mut p, bad);
            if spec.range.contains(bad) && bad.is_finite() {
                continue;
            }
            let err = Model::new(p).expect_err(spec.name);
            assert_eq!(err.subject(), spec.name);
            assert!(err.to_string().contains(spec.name), "{err}");
            assert!(err.to_string().contains(&format!("{bad}")), "{err}");
        }
    }
    let err = Params {
        motor_t_rise: 2.0,
        ..Params::default()
    }
    .validate()
    .unwrap_err();
    assert_eq!(err.subject(), "motor.tRise <= motor.tBurn");
    let err = Params {
        motor_ve: 10.0,
        ..Params::default()
    }
    .validate()
    .unwrap_err();
    assert_eq!(
        err.subject(),
        "motor.F*(motor.tBurn - motor.tRise/2)/motor.ve < missile.m0"
    );
}

#[test]
fn ground_inputs_move_the_leg_reactions() {
    let mut sim = Simulator::new(
        Params {
            motor_f: 0.0,
            ..Params::default()
        },
        1e-8,
        0.0,
    )
    .unwrap();
    let f0 = sim.outputs();
    sim.set_inputs(Inputs {
        y1: 0.01,
        ..Inputs::default()
    });
    let f1 = sim.outputs();
    // Raising the ground under the front leg compresses it by 1 cm at once.
    assert!((f1.leg_f1 - f0.leg_f1 - 0.01 * 3600.0).abs() < 1e-9);
    sim.advance_to(0.5).unwrap();
    assert!(sim.state()[0].abs() > 1e-4, "the stand must move");
    let _ = Vector4::<f64>::zeros();
}

#[test]
fn transitions_fire_at_their_event_to_within_a_tolerance() {
    use shorad_launch::model::Transition;
    let model = Model::new(Params::default()).unwrap();
    let inp = Inputs::default();
    let at = |travel: f64, v: f64| state([0.0, 0.0, 0.0, travel], [0.0, 0.0, 0.0, v]);
    // An importer's root finder may stop a hair short of the exit: it still exits.
    let due = |x: State| model.due_transition(0.04, &x, Phase::InTube, &inp);
    assert_eq!(due(at(1.1 - 1e-12, 49.0)), Some(Transition::Exit));
    assert_eq!(due(at(1.1 - 1e-6, 49.0)), None);
    // On the stop at rest (just released): no return; moving back through it: return.
    assert_eq!(due(at(0.0, 0.0)), None);
    assert_eq!(due(at(-1e-12, -0.1)), Some(Transition::Return));
    // Held with the thrust still below the weight component: no release.
    let held = model.initial_state();
    assert_eq!(model.due_transition(0.0, &held, Phase::Held, &inp), None);
    assert_eq!(
        model.due_transition(0.02, &held, Phase::Held, &inp),
        Some(Transition::Release)
    );
}
