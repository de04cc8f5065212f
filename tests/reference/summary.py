#!/usr/bin/env python3
"""Summary outputs, virtual accelerometer and dominant frequency of docs/physics.md §9-§10,
on top of the independent reference implementation (reference.py, which is imported and not
changed).

- `summary(overrides, t_end)`: the summary outputs of [eq:summary-outputs] (peaks of the
  watched quantities and their first times, the legs' signed maxima, the 5 % settling times)
  over [0, t_end], found on the continuous solution: the dense output of every integration
  piece, with both one-sided limits at the release, the exit and every segment boundary.
- `sensor_columns(overrides, t_end)`: `sensor.aAlong`, `sensor.aAcross` of [eq:accelerometer]
  at the 1 ms samples (values after any event at a sample time, as in data/*.csv).
- `dominant_frequency(t, a, t_exit)`: the dominant frequency of [eq:summary] from samples.

Extrema: on each piece a grid (every solver step of the dense output cut into N_SUB parts)
carries the quantity's time derivative; each sign change is refined with brentq. The time
derivative of an acceleration (the jerk) or of a leg force is taken from the model's
equations at the dense-output state by a complex step along the flow (state rates from the
model, and the rates of the missile's mass, inertia and thrust), never by differentiating
the interpolant. Values of the accelerations are reference.accelerations at sol(t).
"""
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
from scipy.optimize import brentq, minimize_scalar

sys.path.insert(0, str(Path(__file__).resolve().parent))
import reference as ref  # noqa: E402

# New parameters of [eq:accelerometer]; they change only the sensor.* outputs, so they are
# handled here and not passed to reference.make_params (whose parameter list is unchanged).
SENSOR_PARAMETERS = {"sensor.along": 0.0, "sensor.across": 0.0}

# Watched quantities of [eq:summary-outputs]: FMI prefix, index in `point_values`, kind
# ("abs": peak of |f|; "max": signed maximum), whether a 5 % settling time is output.
WATCHED = [
    ("stand.y", 0, "abs", False),
    ("stand.phi", 1, "abs", True),
    ("stand.w", 2, "abs", False),
    ("stand.alpha", 3, "abs", False),
    ("stand.a", 4, "abs", True),
    ("sight.phi", 5, "abs", True),
    ("sight.w", 6, "abs", False),
    ("sight.alpha", 7, "abs", False),
    ("legs.F1", 8, "max", False),
    ("legs.F2", 9, "max", False),
]
N_Q = 10
N_SUB = 8            # grid points per solver step for the sign-change search
MIN_PIECE = 64       # and at least this many intervals per piece
H_CS = 1e-30         # complex step
SETTLE_FRACTION = 0.05
ORDER = {"start": 0, "root": 1, "end": 2}
XTOL, RTOL_T = 1e-15, 4 * np.finfo(float).eps


def split_overrides(overrides):
    """(model overrides for reference.make_params, sensor position (xi, eta))."""
    model, sensor = {}, dict(SENSOR_PARAMETERS)
    for k, v in (overrides or {}).items():
        if k in SENSOR_PARAMETERS:
            sensor[k] = float(v)
        else:
            model[k] = v
    return model, (sensor["sensor.along"], sensor["sensor.across"])


def run(overrides=None, t_end=3.0, rtol=ref.RTOL, atol=ref.ATOL, schedule=()):
    model, _ = split_overrides(overrides)
    p = ref.make_params(model)
    return ref.simulate(p, schedule, t_end=t_end, rtol=rtol, atol=atol)


# ---------------------------------------------------------------- point evaluation
def _rates_of_mass_and_thrust(p, t, pc):
    """m_r, I_r, P_r and their time derivatives inside the piece (thrust formula of the
    segment's piece, [eq:thrust-law], [eq:mass-law]: mass flow P_r / c_e)."""
    mr, Ir = ref.mass_law(p, t)
    Pr = ref.thrust_law(p, t, pc.seg.piece)
    mdot = -Pr / p.ce
    Idot = p.Ir0 * mdot / p.mr0
    Pdot = p.Pmax / p.trise if pc.seg.piece == 1 else 0.0
    return mr, Ir, Pr, mdot, Idot, Pdot


def _accel_complex(p, pre, q, qd, phase, seg, mr, Ir, Pr):
    """qdd[:3] of the phase from the section-5 equations, complex-safe (the reference's
    held/exited store into real arrays). Exited: m_r = I_r = P_r = 0 ([eq:exited] is that
    limit of section 5; check_reference.py verifies it)."""
    if phase == ref.EXITED:
        mr, Ir, Pr = 0.0, 0.0, 0.0
    M = ref.mass_matrix(p, q, mr, Ir)
    f = ref.rhs(p, pre, q, qd, mr, Pr, seg.ground)
    if phase == ref.IN_TUBE:
        return np.linalg.solve(M, f)[:3]
    return np.linalg.solve(M[:3, :3], f[:3])


def point_values(sim, pc, t):
    """Values and time derivatives of the 10 watched quantities at t on piece pc:
    [y_p, phi_p, w_p, alpha_p, a_p (= ydd_p), phi_v, w_v, alpha_v, F1, F2]."""
    p, pre = sim.p, sim.pre
    y = pc.sol(t)
    qdd, _ = ref.accelerations(p, pre, t, y, pc.phase, pc.seg)
    q, qd = ref.unpack(p, y)
    S11, S12, _ = ref.element_forces(p, pre, q, qd, pc.seg.ground)
    vals = np.array([y[0], y[1], y[5], qdd[1], qdd[0], y[2], y[6], qdd[2], -S11, -S12])
    # complex step along the flow: y + i h ydot(model), m, I, P + i h (their rates)
    ydot = ref.derivative(t, y, p, pre, pc.phase, pc.seg)
    yc = y + 1j * H_CS * ydot
    mr, Ir, Pr, mdot, Idot, Pdot = _rates_of_mass_and_thrust(p, t, pc)
    qc, qdc = ref.unpack(p, yc)
    jerk = _accel_complex(p, pre, qc, qdc, pc.phase, pc.seg, mr + 1j * H_CS * mdot,
                          Ir + 1j * H_CS * Idot, Pr + 1j * H_CS * Pdot).imag / H_CS
    # the leg forces: d/dt S = k lamdot + c laddot; the rates of qd are the model's qdd
    qdc2 = qd + 1j * H_CS * np.array([qdd[0], qdd[1], qdd[2], ydot[7]])
    qc2 = q + 1j * H_CS * qd
    Sc = ref.element_forces(p, pre, qc2, qdc2, pc.seg.ground)
    ders = np.array([y[4], y[5], qdd[1], jerk[1], jerk[0], y[6], qdd[2], jerk[2],
                     -Sc[0].imag / H_CS, -Sc[1].imag / H_CS])
    return vals, ders


def sensor_values(p, sensor, ydd, phi, w, alpha):
    """[eq:accelerometer]: the zeroed specific force along the stand's axes u, n at the body
    coordinates (xi, eta) = sensor."""
    xi, eta = sensor
    a_along = (ydd + p.g) * np.sin(phi) - eta * alpha - xi * w ** 2
    a_across = (ydd + p.g) * np.cos(phi) - p.g + xi * alpha - eta * w ** 2
    return a_along, a_across


# ---------------------------------------------------------------- candidates on the dense output
def piece_grid(pc):
    """Solver step boundaries inside the piece, each step cut into N_SUB parts (more if the
    piece has few steps, so that it has at least MIN_PIECE intervals)."""
    ts = np.asarray(pc.sol.ts)
    ts = ts[(ts > pc.t0) & (ts < pc.t1)]
    knots = np.concatenate([[pc.t0], ts, [pc.t1]])
    n_sub = max(N_SUB, -(-MIN_PIECE // (len(knots) - 1)))
    grid = [knots[0]]
    for a, b in zip(knots[:-1], knots[1:]):
        grid.extend(a + (b - a) * np.arange(1, n_sub + 1) / n_sub)
    grid[-1] = pc.t1
    return np.array(grid)


def candidates(sim):
    """For each watched quantity, the sorted list of (t, value, piece index, kind) of every
    point where an extremum can lie: both ends of every piece (kinds 'start', 'end'; at an event or a
    segment boundary the left and the right limit) and every interior zero of the time
    derivative (kind 'root'). Between two consecutive candidates a quantity is monotone."""
    cands = [[] for _ in range(N_Q)]
    grids = []
    for ip, pc in enumerate(sim.pieces):
        grid = piece_grid(pc)
        V, D = np.empty((len(grid), N_Q)), np.empty((len(grid), N_Q))
        for j, t in enumerate(grid):
            V[j], D[j] = point_values(sim, pc, t)
        grids.append((grid, V, D))
        for iq in range(N_Q):
            cands[iq].append((pc.t0, V[0, iq], ip, "start"))
            for j in range(1, len(grid) - 1):
                if D[j, iq] == 0.0 and D[j - 1, iq] != 0.0:
                    cands[iq].append((grid[j], V[j, iq], ip, "root"))
            for j in range(len(grid) - 1):
                da, db = D[j, iq], D[j + 1, iq]
                if da * db < 0.0:
                    fn = lambda s, iq=iq, pc=pc: point_values(sim, pc, s)[1][iq]
                    tr = brentq(fn, grid[j], grid[j + 1], xtol=XTOL, rtol=RTOL_T, maxiter=200)
                    cands[iq].append((tr, point_values(sim, pc, tr)[0][iq], ip, "root"))
            cands[iq].append((pc.t1, V[-1, iq], ip, "end"))
    for iq in range(N_Q):
        cands[iq].sort(key=lambda c: (c[0], c[2], ORDER[c[3]]))
    return cands, grids


def peak_of(cands, kind):
    """Peak (|f| or signed max) and the first time it occurs."""
    key = (lambda c: abs(c[1])) if kind == "abs" else (lambda c: c[1])
    best = max(key(c) for c in cands)
    first = next(c for c in cands if key(c) == best)
    return best, first[0]


def settling_time(sim, cands, iq, peak, t_end):
    """Last time |f| >= 5 % of the (final) peak: the last downward crossing of that level,
    or t_end while |f| is still at or above it."""
    level = SETTLE_FRACTION * peak
    above = [i for i, c in enumerate(cands) if abs(c[1]) >= level]
    if not above:
        return 0.0
    i = above[-1]
    c = cands[i]
    if i == len(cands) - 1:
        return t_end if c[0] >= t_end else c[0]
    n = cands[i + 1]
    if n[2] != c[2] or n[0] == c[0] or abs(c[1]) == level:
        return c[0]  # a jump down at an event/boundary (or exactly at the level)
    pc = sim.pieces[c[2]]
    fn = lambda s: abs(point_values(sim, pc, s)[0][iq]) - level
    return brentq(fn, c[0], n[0], xtol=XTOL, rtol=RTOL_T, maxiter=200)


def summary_of_sim(sim):
    cands, _ = candidates(sim)
    out = {}
    for name, iq, kind, settle in WATCHED:
        pk, tpk = peak_of(cands[iq], kind)
        out[f"{name}Max"] = float(pk)
        out[f"{name}MaxTime"] = float(tpk)
        if settle:
            out[f"{name}Settle"] = float(settling_time(sim, cands[iq], iq, pk, sim.t_end))
    ex = sim.exit
    out["missile.tExit"] = float(ex["time"]) if ex else 0.0
    out["missile.vExit"] = float(ex["v"]) if ex else 0.0
    out["sight.phiExit"] = float(ex["phi"]) if ex else 0.0
    out["sight.wExit"] = float(ex["w"]) if ex else 0.0
    rel = [e["time"] for e in sim.events if e["kind"] == "release"]
    out["missile.tRelease"] = float(rel[-1]) if rel else 0.0
    return out


def summary(params_overrides=None, t_end=3.0, rtol=ref.RTOL, atol=ref.ATOL, schedule=()):
    """The summary outputs of [eq:summary-outputs] over [0, t_end], keyed by FMU names
    (stand.yMax, stand.yMaxTime, ..., legs.F2MaxTime, stand.phiSettle, sight.phiSettle,
    stand.aSettle) plus missile.tExit, missile.vExit, sight.phiExit, sight.wExit,
    missile.tRelease (the most recent release)."""
    return summary_of_sim(run(params_overrides, t_end, rtol, atol, schedule))


# ---------------------------------------------------------------- sampled outputs
def sampled(sim, rate=1000.0):
    """Reference output rows at t_k = k / rate (reference.sample for rate 1000)."""
    n = int(np.floor(sim.t_end * rate * (1 + 1e-12)))
    ts = [min(k / rate, sim.t_end) for k in range(n + 1)]
    return np.array([ref.outputs(sim, t) for t in ts])


def sensor_from_rows(p, rows, sensor):
    c = {n: rows[:, i] for i, n in enumerate(ref.COLUMNS)}
    return sensor_values(p, sensor, c["stand.a"], c["stand.phi"], c["stand.w"],
                         c["stand.alpha"])


def sensor_columns(params_overrides=None, t_end=3.0, along=None, across=None, sim=None,
                   rows=None):
    """`sensor.aAlong`, `sensor.aAcross` at t_k = k/1000 (right limits at events). The
    position comes from `sensor.along`/`sensor.across` in the overrides (default 0, 0),
    or from `along`/`across`. Returns {"time", "sensor.aAlong", "sensor.aAcross"}."""
    model, (xi, eta) = split_overrides(params_overrides)
    xi = xi if along is None else float(along)
    eta = eta if across is None else float(across)
    if sim is None:
        sim = run(params_overrides, t_end)
    if rows is None:
        rows = ref.sample(sim)
    a_al, a_ac = sensor_from_rows(sim.p, rows, (xi, eta))
    return {"time": rows[:, 0], "sensor.aAlong": a_al, "sensor.aAcross": a_ac}


# ---------------------------------------------------------------- dominant frequency [eq:summary]
def dominant_frequency(t, a, t_exit, f_min=0.3, pad=16, ftol=1e-6, details=False):
    """[eq:summary]: samples with t_k >= t_exit, symmetric Hann window over the N samples
    used, w_k = 0.5 - 0.5 cos(2 pi k/(N-1)); best bin above f_min of the pad-times
    zero-padded DFT; then max |X(f)| of the DTFT X(f) = sum w_k a_k exp(-2 pi i f t_k) as a
    continuous function of f within one bin either side of it (bounded Brent, to ftol)."""
    t, a = np.asarray(t, float), np.asarray(a, float)
    sel = t >= t_exit
    ts, xs = t[sel], a[sel]
    N = len(xs)
    k = np.arange(N)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * k / (N - 1))
    dt = (ts[-1] - ts[0]) / (N - 1)
    n = pad * N
    spec = np.abs(np.fft.rfft(w * xs, n))
    freq = np.arange(len(spec)) / (n * dt)
    ok = np.nonzero(freq > f_min)[0]
    jb = ok[int(np.argmax(spec[ok]))]
    df = 1.0 / (n * dt)
    wx = w * xs

    def mag(f):
        return abs(np.sum(wx * np.exp(-2j * np.pi * f * ts)))

    lo, hi = max(freq[jb] - df, 0.0), freq[jb] + df
    res = minimize_scalar(lambda f: -mag(f), bounds=(lo, hi), method="bounded",
                          options={"xatol": ftol / 10})
    f = float(res.x)
    if details:
        return f, SimpleNamespace(bin=float(freq[jb]), df=df, N=N, mag=mag(f),
                                  bin_mag=float(spec[jb]))
    return f


# ---------------------------------------------------------------- linearised exited phase
def after_exit_equilibrium(p, pre):
    """q_e (3) with the [eq:exited] accelerations zero at rest (Newton, complex-step
    Jacobian)."""
    seg = ref.Segment(3, ref.NO_GROUND)
    qe = np.zeros(3)
    for _ in range(50):
        J = np.empty((3, 3))
        for kk in range(3):
            e = np.zeros(3, complex)
            e[kk] = 1j * H_CS
            qc = np.concatenate([qe + e, [p.xr0]])
            J[:, kk] = _accel_complex(p, pre, qc, np.zeros(4), ref.EXITED, seg, 0, 0, 0).imag / H_CS
        r = ref.exited(p, pre, np.concatenate([qe, [p.xr0]]), np.zeros(4), ref.NO_GROUND)[:3]
        dq = np.linalg.solve(J, -r)
        qe = qe + dq
        if np.max(np.abs(dq)) < 1e-16:
            break
    return qe


def linear_modes(sim):
    """Linearise [eq:exited] about its equilibrium (complex-step state matrix A, 6x6), and
    weigh each mode by what it contributes to stand.a over [t_exit, t_end]: the exit state's
    deviation from the equilibrium, x0 = sum_j c_j v_j, gives stand.a(t) = sum_j r_j
    exp(lambda_j (t - t_exit)) with r_j = c_j (A v_j)_4 (row 4 of A is ydd_p); the weight
    of a conjugate pair is 2 |r_j| times the Hann-weighted mean of exp(sigma_j (t - t_exit))
    over [t_exit, t_end], i.e. the height of the mode's peak in the windowed spectrum
    (per unit window sum). Returns modes sorted by weight, largest first."""
    p, pre = sim.p, sim.pre
    seg = ref.Segment(3, ref.NO_GROUND)
    qe = after_exit_equilibrium(p, pre)
    xe = np.concatenate([qe, np.zeros(3)])
    A = np.zeros((6, 6))
    A[:3, 3:] = np.eye(3)
    for kk in range(6):
        e = np.zeros(6, complex)
        e[kk] = 1j * H_CS
        x = xe + e
        qc = np.concatenate([x[:3], [p.xr0]])
        qdc = np.concatenate([x[3:], [0.0]])
        A[3:, kk] = _accel_complex(p, pre, qc, qdc, ref.EXITED, seg, 0, 0, 0).imag / H_CS
    lam, V = np.linalg.eig(A)
    ex = sim.exit
    if ex is None:
        return []
    pc = next(pc for pc in sim.pieces if pc.phase == ref.EXITED)
    y0 = pc.sol(pc.t0)
    x0 = np.concatenate([y0[:3], y0[4:7]]) - xe
    c = np.linalg.solve(V, x0)
    r = c * (A @ V)[3]
    T = sim.t_end - ex["time"]
    s = np.linspace(0.0, T, 20001)
    w = 0.5 - 0.5 * np.cos(2 * np.pi * s / T)
    modes = []
    for j in np.nonzero(lam.imag > 0)[0]:
        sig, om = lam[j].real, lam[j].imag
        decay = np.sum(w * np.exp(sig * s)) / np.sum(w)
        modes.append({"frequency_damped": om / (2 * np.pi),
                      "frequency_natural": abs(lam[j]) / (2 * np.pi),
                      "damping_ratio": -sig / abs(lam[j]),
                      "amplitude_at_exit": 2 * abs(r[j]),
                      "weight": 2 * abs(r[j]) * decay})
    modes.sort(key=lambda m: -m["weight"])
    return modes


def dominant_frequency_linear(sim):
    modes = linear_modes(sim)
    return modes[0]["frequency_damped"] if modes else None


if __name__ == "__main__":
    import json
    print(json.dumps(summary(), indent=2))
