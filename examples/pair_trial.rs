//! The trial of issue 14's build item 3: would Verner's efficient 6(5) pair (Verner 2013,
//! "Explicit Runge-Kutta pairs with lower stage-order", Numer. Algorithms 65; the pair
//! RKV65 IIIXb and its order-5 interpolant, as published on his site) need fewer evaluations
//! of the model than the Tsitouras 5(4) pair of `src/solver` for the same accuracy on the
//! default launch?
//!
//! Both integrate the same problem in the same way: the launch from rest to 3 s, cut at the
//! thrust law's breakpoints and at the release and exit times of a reference run (rtol 1e-12
//! of the library's simulator), restarted after each cut as the simulator restarts after an
//! event. Tsit5 is the library's own integrator; Verner's pair is stepped below with the same
//! error norm, PI controller, step cap and starting step, its exponents for its order. The
//! accuracy is the largest error of the eight states at every millisecond against the
//! reference, each state over its nominal magnitude (`STATE_SCALES`).
//!
//! `cargo run --release --example pair_trial`

use shorad_launch::model::{Inputs, Instant, Model, Params, Phase, Piece, State, STATES};
use shorad_launch::model::{Transition, STATE_SCALES};
use shorad_launch::simulation::Simulator;
use shorad_launch::solver::controller::{BETA, ERR_OLD_START, FAC_MAX, FAC_MIN, SAFETY};
use shorad_launch::solver::{OdeSystem, Tolerances, Tsit5};

const T_END: f64 = 3.0;
const GRID: usize = 3000;

/// The model in one phase on one stretch between cuts.
struct Stretch<'a> {
    model: &'a Model,
    phase: Phase,
    piece: Piece,
    inputs: &'a Inputs,
}

impl OdeSystem<STATES> for Stretch<'_> {
    fn rhs(&self, t: f64, y: &State) -> State {
        self.model
            .derivative(Instant::new(t, self.piece), y, self.phase, self.inputs)
    }
}

/// What the launch is driven with: a restart at a cut, a step toward a cut, and the dense
/// output of the last step (which may cost evaluations: `dense_evals`).
trait Integrator {
    fn restart(&mut self, sys: &Stretch, t: f64, y: State);
    fn step(&mut self, sys: &Stretch, t_stop: f64);
    fn t(&self) -> f64;
    fn y(&self) -> State;
    fn last_step(&self) -> (f64, f64);
    fn interpolate(&mut self, sys: &Stretch, t: f64) -> State;
    /// Evaluations of the model by steps and restarts, and by the dense output.
    fn evals(&self) -> (u64, u64);
    fn steps(&self) -> u64;
}

struct Library(Tsit5<STATES>);

impl Integrator for Library {
    fn restart(&mut self, sys: &Stretch, t: f64, y: State) {
        self.0.restart(sys, t, y);
    }
    fn step(&mut self, sys: &Stretch, t_stop: f64) {
        self.0.step(sys, t_stop).expect("Tsit5 step");
    }
    fn t(&self) -> f64 {
        self.0.t()
    }
    fn y(&self) -> State {
        *self.0.y()
    }
    fn last_step(&self) -> (f64, f64) {
        self.0.last_step()
    }
    fn interpolate(&mut self, _: &Stretch, t: f64) -> State {
        self.0.interpolate(t)
    }
    fn evals(&self) -> (u64, u64) {
        (self.0.stats().rhs_evals, 0)
    }
    fn steps(&self) -> u64 {
        self.0.stats().accepted + self.0.stats().rejected
    }
}

/// Verner's pair: nodes, coupling coefficients (stage 10 is the interpolant's), the order-6
/// weights and the differences to the order-5 ones; stage 9 is the step's end (FSAL).
mod vern65 {
    pub const C: [f64; 10] = [
        0.0,
        0.06,
        0.095_933_333_333_333_33,
        0.1439,
        0.4973,
        0.9725,
        0.9995,
        1.0,
        1.0,
        0.5,
    ];
    pub const A: [[f64; 9]; 10] = [
        [0.0; 9],
        [0.06, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            0.019_239_962_962_962_963,
            0.076_693_370_370_370_37,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [0.035975, 0.0, 0.107925, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [
            1.318_683_415_233_148_3,
            0.0,
            -5.042_058_063_628_562,
            4.220_674_648_395_414,
            0.0,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            -41.872_591_664_327_515,
            0.0,
            159.432_562_163_137_49,
            -122.119_213_565_010_03,
            5.531_743_066_200_054,
            0.0,
            0.0,
            0.0,
            0.0,
        ],
        [
            -54.430_156_935_316_504,
            0.0,
            207.067_251_365_018_46,
            -158.610_813_784_59,
            6.991_816_585_950_242,
            -0.018_597_231_062_203_234,
            0.0,
            0.0,
            0.0,
        ],
        [
            -54.663_741_787_281_98,
            0.0,
            207.952_806_255_389_37,
            -159.288_957_474_499_5,
            7.018_743_740_796_944,
            -0.018_338_785_905_045_723,
            -0.000_511_948_499_788_209_9,
            0.0,
            0.0,
        ],
        [
            0.034_389_578_683_570_36,
            0.0,
            0.0,
            0.258_262_455_563_350_3,
            0.420_937_118_967_353_7,
            4.405_396_469_669_31,
            -176.483_119_024_298_66,
            172.364_133_401_415_07,
            0.0,
        ],
        [
            0.016_524_159_013_572_807,
            0.0,
            0.0,
            0.305_312_818_751_417_9,
            0.207_120_093_820_197_9,
            -1.293_879_140_655_123,
            57.119_884_115_881_49,
            -55.879_792_075_109_32,
            0.024_830_028_297_766_013,
        ],
    ];
    /// The order-6 weights (the last row of stage 9's coupling).
    pub const B: [f64; 9] = A[8];
    /// Order-5 minus order-6 weights.
    pub const D: [f64; 9] = [
        0.014_710_097_800_254_537,
        0.0,
        0.0,
        -0.033_151_232_611_697_925,
        0.048_531_106_335_602_49,
        -3.598_817_244_670_423_4,
        176.483_119_024_298_66,
        -172.971_252_890_592_87,
        0.056_861_139_440_475_69,
    ];
    /// The order-5 interpolant: weight i at θ is Σⱼ P[i][j] θʲ⁺¹ (stages 1..10).
    pub const P: [[f64; 6]; 10] = [
        [
            1.0,
            -5.308_169_607_103_576,
            10.181_680_448_958_68,
            -7.520_036_991_611_715,
            0.934_048_536_863_116,
            0.746_867_191_577_065,
        ],
        [0.0; 6],
        [0.0; 6],
        [
            0.0,
            6.272_050_253_212_501,
            -16.026_181_474_677_46,
            12.844_356_324_519_617,
            -1.148_794_504_476_759,
            -1.683_168_143_014_549_7,
        ],
        [
            0.0,
            6.876_491_702_846_305,
            -24.635_767_260_846_333,
            33.210_786_483_797_17,
            -17.494_615_282_636_44,
            2.464_041_475_806_649_7,
        ],
        [
            0.0,
            -35.544_451_710_599_6,
            165.701_617_019_024_2,
            -385.463_539_549_114_3,
            442.432_413_701_570_2,
            -182.720_642_991_211_2,
        ],
        [
            0.0,
            1_918.654_856_698_011_4,
            -9_268.121_508_966_043,
            20_858.337_028_772_55,
            -22_645.827_671_584_81,
            8_960.474_176_055_993,
        ],
        [
            0.0,
            -1_883.069_802_132_718_3,
            9_101.025_187_200_634,
            -20_473.188_551_959_536,
            22_209.765_551_256_534,
            -8_782.168_250_963_5,
        ],
        [
            0.0,
            0.119_024_796_351_236_44,
            -0.125_026_967_050_393_75,
            1.779_956_919_394_999,
            -4.660_932_123_043_763,
            2.886_977_374_347_921,
        ],
        [0.0, -8.0, 32.0, -40.0, 16.0, 0.0],
    ];
}

/// Verner's pair under the library's controller (its constants, the exponent 1/6 for an
/// error of order 6).
struct Verner {
    tol: Tolerances,
    scale: State,
    h_max: f64,
    t: f64,
    y: State,
    h: f64,
    err_old: f64,
    /// The last step: start, length, start state and its nine stages, and whether its
    /// interpolant's stage is made.
    t_prev: f64,
    h_prev: f64,
    y_prev: State,
    stages: [State; 10],
    tenth: bool,
    /// The interpolant's coefficients (made with the tenth stage).
    coefficients: [State; 6],
    /// y' at `t` (the next step's first stage).
    f: State,
    evals: u64,
    dense_evals: u64,
    steps: u64,
}

impl Verner {
    fn new(tol: Tolerances, h_max: f64) -> Self {
        Self {
            tol,
            scale: State::from(STATE_SCALES),
            h_max,
            t: 0.0,
            y: State::zeros(),
            h: 0.0,
            err_old: ERR_OLD_START,
            t_prev: 0.0,
            h_prev: 0.0,
            y_prev: State::zeros(),
            stages: [State::zeros(); 10],
            coefficients: [State::zeros(); 6],
            f: State::zeros(),
            tenth: false,
            evals: 0,
            dense_evals: 0,
            steps: 0,
        }
    }

    fn weight(&self, i: usize, a: f64, b: f64) -> f64 {
        self.tol.atol * self.scale[i] + self.tol.rtol * a.abs().max(b.abs())
    }

    fn rms(&self, v: &State, a: &State, b: &State) -> f64 {
        let s: f64 = (0..STATES)
            .map(|i| (v[i] / self.weight(i, a[i], b[i])).powi(2))
            .sum();
        (s / STATES as f64).sqrt()
    }

    /// The stage of node `i` from the stages before it.
    fn stage(&self, sys: &Stretch, i: usize, k: &[State; 10], t: f64, y: &State, h: f64) -> State {
        let mut arg = *y;
        for (j, kj) in k.iter().enumerate().take(i) {
            if vern65::A[i][j] != 0.0 {
                arg += (h * vern65::A[i][j]) * kj;
            }
        }
        sys.rhs(t + vern65::C[i] * h, &arg)
    }
}

impl Integrator for Verner {
    fn restart(&mut self, sys: &Stretch, t: f64, y: State) {
        // As the library's restart: y' and the starting step of Hairer's heuristic, with
        // the exponent of this pair's order.
        (self.t, self.y) = (t, y);
        self.f = sys.rhs(t, &y);
        self.evals += 1;
        let f = self.f;
        let d0 = self.rms(&y, &y, &y);
        let d1 = self.rms(&f, &y, &y);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let f1 = sys.rhs(t + h0, &(y + h0 * f));
        self.evals += 1;
        let d2 = self.rms(&(f1 - f), &y, &y) / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / 6.0)
        };
        self.h = (100.0 * h0).min(h1).min(self.h_max);
        self.err_old = ERR_OLD_START;
        (self.t_prev, self.h_prev, self.y_prev) = (t, 0.0, y);
    }

    fn step(&mut self, sys: &Stretch, t_stop: f64) {
        let expo = 1.0 / 6.0 - 0.75 * BETA;
        let (t, y) = (self.t, self.y);
        let mut k = [State::zeros(); 10];
        k[0] = self.f;
        for _ in 0..shorad_launch::solver::MAX_REJECTIONS {
            let last = self.h >= t_stop - t;
            let h = if last { t_stop - t } else { self.h };
            let t_new = if last { t_stop } else { t + h };
            for i in 1..8 {
                k[i] = self.stage(sys, i, &k, t, &y, h);
            }
            let mut y_new = y;
            for (kj, b) in k.iter().zip(vern65::B) {
                y_new += (h * b) * kj;
            }
            k[8] = sys.rhs(t_new, &y_new);
            self.evals += 8;
            self.steps += 1;
            let mut e = State::zeros();
            for (kj, d) in k.iter().zip(vern65::D) {
                e += (h * d) * kj;
            }
            let err = self.rms(&e, &y, &y_new);
            assert!(err.is_finite(), "Verner step not finite at t = {t}");
            if err <= 1.0 {
                let fac = (err.powf(expo) / self.err_old.powf(BETA) / SAFETY)
                    .clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                self.err_old = err.max(ERR_OLD_START);
                (self.t_prev, self.h_prev, self.y_prev) = (t, t_new - t, y);
                let h_next = h / fac;
                self.h = if last { h_next.max(self.h) } else { h_next }.min(self.h_max);
                (self.t, self.y) = (t_new, y_new);
                self.tenth = false;
                self.stages = k;
                // FSAL: the next step starts with the rate at this one's end.
                self.f = k[8];
                return;
            }
            let fac = (err.powf(expo) / SAFETY).min(1.0 / FAC_MIN);
            self.h = h / fac;
        }
        panic!("Verner step rejected too often at t = {t}");
    }

    fn t(&self) -> f64 {
        self.t
    }
    fn y(&self) -> State {
        self.y
    }
    fn last_step(&self) -> (f64, f64) {
        (self.t_prev, self.t_prev + self.h_prev)
    }

    fn interpolate(&mut self, sys: &Stretch, t: f64) -> State {
        if self.h_prev == 0.0 {
            return self.y_prev;
        }
        let (h, k) = (self.h_prev, &mut self.stages);
        if !self.tenth {
            let mut arg = self.y_prev;
            for (kj, a) in k.iter().zip(vern65::A[9]) {
                arg += (h * a) * kj;
            }
            k[9] = sys.rhs(self.t_prev + vern65::C[9] * h, &arg);
            self.dense_evals += 1;
            self.tenth = true;
            // The polynomial's coefficients, made once a step: cⱼ = h Σᵢ P[i][j] kᵢ.
            for j in 0..6 {
                let mut cj = State::zeros();
                for (kj, p) in k.iter().zip(vern65::P) {
                    if p[j] != 0.0 {
                        cj += (h * p[j]) * kj;
                    }
                }
                self.coefficients[j] = cj;
            }
        }
        let th = (t - self.t_prev) / h;
        // y(θ) = y + θ (c₁ + θ (c₂ + … + θ c₆)) by Horner's rule.
        let c = &self.coefficients;
        let acc = c[..5].iter().rev().fold(c[5], |acc, cj| acc * th + cj);
        self.y_prev + acc * th
    }

    fn evals(&self) -> (u64, u64) {
        (self.evals, self.dense_evals)
    }
    fn steps(&self) -> u64 {
        self.steps
    }
}

/// The reference: the library's simulator at rtol 1e-12, the state at every millisecond and
/// the release and exit times.
fn reference(params: Params) -> (Vec<State>, f64, f64) {
    let mut sim = Simulator::new(params, 1e-12, 0.0).expect("default parameters");
    let mut states = vec![sim.state()];
    for i in 1..=GRID {
        sim.advance_to(T_END * i as f64 / GRID as f64)
            .expect("reference run");
        states.push(sim.state());
    }
    let release = sim.release_time().expect("the missile is released");
    let exit = sim.exit().expect("the missile leaves the tube").time;
    (states, release, exit)
}

struct Run {
    evals: u64,
    dense_evals: u64,
    steps: u64,
    error: f64,
}

/// The launch driven by `int`, cut at the breakpoints and the reference's event times; the
/// largest scaled error at the grid points against `reference`.
fn launch(
    model: &Model,
    int: &mut dyn Integrator,
    reference: &[State],
    release: f64,
    exit: f64,
) -> Run {
    let inputs = Inputs::default();
    let mut cuts: Vec<f64> = model.schedule.breakpoints().to_vec();
    cuts.extend([release, exit, T_END]);
    cuts.retain(|&c| c > 0.0 && c <= T_END);
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    let (mut t, mut y, mut phase) = (0.0, model.initial_state(), Phase::Held);
    // TRIAL_NO_DENSE=1: no grid points (the error is then not measured).
    let mut next_point = if std::env::var("TRIAL_NO_DENSE").is_ok_and(|v| v == "1") {
        GRID + 1
    } else {
        1
    };
    let mut error: f64 = 0.0;
    for &cut in &cuts {
        let sys = Stretch {
            model,
            phase,
            piece: model.schedule.piece_at(t),
            inputs: &inputs,
        };
        int.restart(&sys, t, y);
        while int.t() < cut {
            int.step(&sys, cut);
            let (_, end) = int.last_step();
            while next_point <= GRID {
                let tp = T_END * next_point as f64 / GRID as f64;
                if tp > end {
                    break;
                }
                let yp = int.interpolate(&sys, tp);
                let e = (0..STATES)
                    .map(|i| ((yp[i] - reference[next_point][i]) / STATE_SCALES[i]).abs())
                    .fold(0.0, f64::max);
                error = error.max(e);
                next_point += 1;
            }
        }
        (t, y) = (int.t(), int.y());
        let tr = if cut == release {
            Some(Transition::Release)
        } else if cut == exit {
            Some(Transition::Exit)
        } else {
            None
        };
        if let Some(tr) = tr {
            y = model.apply(tr, Instant::new(t, model.schedule.piece_at(t)), &y, &inputs);
            phase = tr.target();
        }
    }
    let (evals, dense_evals) = int.evals();
    Run {
        evals,
        dense_evals,
        steps: int.steps(),
        error,
    }
}

/// The transcription checked against the conditions the pair is built on: each row of the
/// coupling sums to its node; the order-6 weights integrate θᵏ exactly for k ≤ 5 and the
/// order-5 ones for k ≤ 4; the interpolant's weights at θ = 1 are the order-6 weights.
fn check_tableau() {
    for (i, row) in vern65::A.iter().enumerate() {
        let sum: f64 = row.iter().sum();
        assert!((sum - vern65::C[i]).abs() < 1e-12, "row {i} sums to {sum}");
    }
    for k in 0..6 {
        let exact = 1.0 / (k as f64 + 1.0);
        let high: f64 = (0..9).map(|i| vern65::B[i] * vern65::C[i].powi(k)).sum();
        assert!(
            (high - exact).abs() < 1e-12,
            "order-6 weights, c^{k}: {high}"
        );
        if k < 5 {
            let low: f64 = (0..9)
                .map(|i| (vern65::B[i] + vern65::D[i]) * vern65::C[i].powi(k))
                .sum();
            assert!((low - exact).abs() < 1e-12, "order-5 weights, c^{k}: {low}");
        }
    }
    for i in 0..9 {
        let at_one: f64 = vern65::P[i].iter().sum();
        assert!(
            (at_one - vern65::B[i]).abs() < 1e-11,
            "interpolant weight {i}: {at_one}"
        );
    }
}

fn main() {
    check_tableau();
    let params = Params::default();
    let model = Model::new(params).expect("default parameters");
    let (reference, release, exit) = reference(params);
    let h_max = 1.0 / model.fastest_mode();
    println!(
        "default launch 0-3 s, cut at the breakpoints, release {release:.6} s, exit {exit:.6} s"
    );
    println!("error: the largest |y - y_ref| / nominal of the 8 states at the 3000 points");
    println!("pair     rtol     steps  evals  + dense  = all   error");
    // Arguments: relative tolerances for both pairs, or `tsit5:RTOL` / `vern6:RTOL` for one
    // (to count one pair's instructions: callgrind --toggle-collect='*launch*').
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs: Vec<(String, f64)> = if args.is_empty() {
        [1e-5, 3e-6, 1e-6, 3e-7, 1e-7, 1e-8, 1e-9]
            .iter()
            .flat_map(|&r| [("tsit5".to_string(), r), ("vern6".to_string(), r)])
            .collect()
    } else {
        args.iter()
            .flat_map(|a| match a.split_once(':') {
                Some((pair, r)) => vec![(pair.to_string(), r.parse().expect("an rtol"))],
                None => {
                    let r: f64 = a.parse().expect("a relative tolerance");
                    vec![("tsit5".to_string(), r), ("vern6".to_string(), r)]
                }
            })
            .collect()
    };
    for (name, rtol) in runs {
        let tol = Tolerances::relative(rtol);
        let r = match name.as_str() {
            "tsit5" => {
                let mut lib = Tsit5::new(tol, 0.0, model.initial_state());
                lib.set_scale(State::from(STATE_SCALES));
                lib.set_max_step(h_max);
                launch(&model, &mut Library(lib), &reference, release, exit)
            }
            "vern6" => launch(
                &model,
                &mut Verner::new(tol, h_max),
                &reference,
                release,
                exit,
            ),
            other => panic!("no pair {other}: tsit5 or vern6"),
        };
        {
            println!(
                "{name:6} {rtol:8.0e} {:7} {:6} {:8} {:6}  {:.2e}",
                r.steps,
                r.evals,
                r.dense_evals,
                r.evals + r.dense_evals,
                r.error
            );
        }
    }
}
