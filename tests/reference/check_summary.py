#!/usr/bin/env python3
"""Self-checks of summary.py and synthetic.py (from the repository root):
    .venv/bin/python tests/reference/check_summary.py
Exits non-zero if a check fails."""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import reference as ref  # noqa: E402
import summary as S  # noqa: E402
import synthetic as SY  # noqa: E402

FAILED = []


def check(name, ok, detail):
    print(f"[{'ok' if ok else 'FAIL'}] {name}: {detail}")
    if not ok:
        FAILED.append(name)


def derivatives(sim):
    """Complex-step time derivatives against Richardson central differences of the values."""
    worst = 0.0
    for pc in sim.pieces:
        D, F = [], []
        for t in np.linspace(pc.t0, pc.t1, 21)[1:-1]:
            _, d = S.point_values(sim, pc, t)
            h = min(1e-6, 1e-3 * (pc.t1 - pc.t0))
            r = [(S.point_values(sim, pc, t + s)[0] - S.point_values(sim, pc, t - s)[0]) / (2 * s)
                 for s in (h, h / 2)]
            D.append(d)
            F.append((4 * r[1] - r[0]) / 3)
        D, F = np.array(D), np.array(F)
        if pc.phase != ref.HELD:  # held: values at rounding level
            worst = max(worst, np.max(np.max(np.abs(D - F), axis=0) / np.max(np.abs(D), axis=0)))
    check("time derivatives (jerk, leg-force rates) by complex step", worst < 1e-7,
          f"largest gap to finite differences / piece max {worst:.1e}")


def peaks_and_settling(name, over):
    sim = S.run(over)
    out = S.summary_of_sim(sim)
    best = {}
    for pc in sim.pieces:
        for t in np.linspace(pc.t0, pc.t1, max(3, int((pc.t1 - pc.t0) / 1e-4))):
            v, _ = S.point_values(sim, pc, t)
            for q, iq, kind, _s in S.WATCHED:
                val = abs(v[iq]) if kind == "abs" else v[iq]
                best[q] = max(best.get(q, -np.inf), val)
    gaps = {q: (out[q + "Max"] - best[q]) / abs(out[q + "Max"]) for q in best}
    worst = max(gaps.values())
    check(f"{name}: peaks >= a 0.1 ms scan, and close", min(gaps.values()) >= -1e-14
          and worst < 1e-5, f"largest (peak - scan)/peak {worst:.1e}")
    S.N_SUB = 32
    fine = S.summary_of_sim(sim)
    S.N_SUB = 8
    d = max(abs(out[k] - fine[k]) / max(abs(fine[k]), 1.0) for k in out)
    check(f"{name}: 4x finer sign-change grid", d < 1e-13, f"largest change {d:.1e}")
    for q, iq, kind, settle in S.WATCHED:
        if not settle:
            continue
        ts, level = out[q + "Settle"], S.SETTLE_FRACTION * out[q + "Max"]
        if ts >= sim.t_end:
            pc = sim.pieces[-1]
            ok = abs(S.point_values(sim, pc, pc.t1)[0][iq]) >= level
            check(f"{name}: {q}Settle", ok, f"t_end, still above 5 % at the end")
            continue
        later = [abs(S.point_values(sim, pc, t)[0][iq]) for pc in sim.pieces if pc.t1 > ts
                 for t in np.linspace(max(pc.t0, ts + 1e-9), pc.t1, 3000)]
        pc = [pc for pc in sim.pieces if pc.t0 <= ts <= pc.t1][-1]
        at = abs(S.point_values(sim, pc, ts)[0][iq])
        check(f"{name}: {q}Settle", abs(at - level) < 1e-12 * level and max(later) < level,
              f"{ts:.9f} s: |f| - level there {at - level:.1e}, after it at most "
              f"{max(later) - level:.2e}")


def sensor():
    over = {"sensor.along": 0.5, "sensor.across": 0.3}
    sim = S.run(over)
    sc = S.sensor_columns(over, sim=sim)
    xi, eta = 0.5, 0.3
    worst = 0.0
    for k in (3, 20, 72, 150, 400, 1500, 2999):
        t, h = k / 1000, 1e-4

        def rs(s):
            pc = [pc for pc in sim.pieces if pc.t0 < s < pc.t1][0]
            y = pc.sol(s)
            u, n = np.array([np.cos(y[1]), np.sin(y[1])]), np.array([-np.sin(y[1]), np.cos(y[1])])
            return np.array([0.0, y[0]]) + xi * u + eta * n, u, n
        acc = (rs(t + h)[0] - 2 * rs(t)[0] + rs(t - h)[0]) / h ** 2
        _, u, n = rs(t)
        sf = acc + np.array([0.0, sim.p.g])
        worst = max(worst, abs(sf @ u - sc["sensor.aAlong"][k]),
                    abs(sf @ n - sim.p.g - sc["sensor.aAcross"][k]))
    rest = max(abs(sc["sensor.aAlong"][0]), abs(sc["sensor.aAcross"][0]))
    check("accelerometer = specific force of r_s (second differences of its position)",
          worst < 1e-3 and rest < 1e-12,
          f"largest gap {worst:.1e} m/s^2 (difference step 0.1 ms); at t = 0: {rest:.1e}")


def frequency():
    sim = S.run({})
    rows = ref.sample(sim)
    t, a = rows[:, 0], rows[:, 3]
    f, d = S.dominant_frequency(t, a, sim.exit["time"], details=True)
    sel = t >= sim.exit["time"]
    ts, wx = t[sel], np.hanning(sel.sum()) * a[sel]
    fs = np.linspace(f - 2 * d.df, f + 2 * d.df, 8001)
    m = np.array([abs(np.sum(wx * np.exp(-2j * np.pi * x * ts))) for x in fs])
    check("dominant frequency = max of |DTFT| near the best bin", abs(fs[np.argmax(m)] - f) < 1e-5
          and d.mag >= m.max() * (1 - 1e-12),
          f"{f:.7f} Hz (best bin {d.bin:.7f} Hz, bin width {d.df:.5f} Hz); scan max at "
          f"{fs[np.argmax(m)]:.7f} Hz")


def synthetic():
    over = {"legs.k1": 4700.0, "legs.c2": 170.0}
    t, clean, noisy = SY.trace(over, "stand.a", seed=3)
    rows = ref.sample(ref.simulate(ref.make_params(over)))
    rel = np.std(noisy - clean) / np.max(np.abs(clean))
    t2, _, noisy2 = SY.trace(over, "stand.a", seed=3)
    check("synthetic trace", np.array_equal(t, rows[:, 0]) and np.array_equal(clean, rows[:, 3])
          and abs(rel - 0.02) < 0.002 and np.array_equal(noisy, noisy2),
          f"clean = reference samples; noise std / max|clean| = {rel:.4f} (0.02); reproducible")


if __name__ == "__main__":
    derivatives(S.run({}))
    for name, over in [("default", {}), ("closed-tube", {"launch.recoil": 1.0}),
                       ("late-step", {"launch.tFire": 0.3, "motor.tRise": 0.0})]:
        peaks_and_settling(name, over)
    sensor()
    frequency()
    synthetic()
    print("all checks passed" if not FAILED else f"FAILED: {FAILED}")
    sys.exit(1 if FAILED else 0)
