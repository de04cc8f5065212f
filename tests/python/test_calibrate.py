"""`shorad-launch calibrate` (item 5 of the analysis issue) on synthetic traces made by the
independent reference implementation (tests/reference/synthetic.py: DOP853 on docs/physics.md,
white noise of 2 % of the peak, 1 kHz, 3 s). Oracles: the true parameters the traces were made
with, the known noise level, fmpy's SSV reader and fmpy running the fitted set."""
import csv
import json
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssv

from conftest import CLI, FMU, ROOT

sys.path.insert(0, str(ROOT / "tests" / "reference"))
import synthetic  # noqa: E402

DEFAULT = {"legs.k1": 3600.0, "legs.k2": 38000.0, "legs.c1": 70.0, "legs.c2": 135.0}


def write_trace(path, t, x, signal="stand.a"):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time", signal])
        w.writerows((repr(float(a)), repr(float(b))) for a, b in zip(t, x))


def calibrate(*args, check=True):
    r = subprocess.run([str(CLI), "calibrate", *args], capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, r.stderr
    return r


def truths(n, seed=2026):
    """Leg stiffness and damping 20 to 40 % away from the defaults, either way."""
    rng = np.random.default_rng(seed)
    return [{k: v * (1 + rng.choice([-1, 1]) * rng.uniform(0.2, 0.4)) for k, v in DEFAULT.items()}
            for _ in range(n)]


@pytest.fixture(scope="module")
def fits(tmp_path_factory):
    out = []
    for seed, truth in enumerate(truths(10)):
        d = tmp_path_factory.mktemp(f"fit{seed}")
        t, clean, noisy = synthetic.trace(truth, "stand.a", seed)
        write_trace(d / "trace.csv", t, noisy)
        r = calibrate("--measured", str(d / "trace.csv"), "--signal", "stand.a", "--fit", ",".join(DEFAULT),
                      "--out", str(d / "fit.ssv"), "--json")
        out.append((truth, json.loads(r.stdout), d, np.max(np.abs(clean))))
    return out


def test_ten_synthetic_traces_give_back_the_legs(fits):
    good, inside = 0, 0
    for truth, res, _, _ in fits:
        ok = True
        for p in res["parameters"]:
            v, tv = p["value"], truth[p["name"]]
            lo, hi = p["ci95_joint"]
            ok &= abs(v / tv - 1) <= 0.03 and lo <= tv <= hi
            inside += p["ci95"][0] <= tv <= p["ci95"][1]
        good += ok
    # Every fitted parameter within 3 % of the truth and inside the 95 % interval of the set.
    assert good >= 9, [(t, r["parameters"]) for t, r, _, _ in fits]
    # The single-parameter 95 % intervals hold the truth about 95 % of the time: 40 draws, at
    # least 34 (the binomial(40, 0.95) falls below that with probability 0.3 %).
    assert inside >= 34, inside


def test_the_residual_is_the_noise(fits):
    for truth, res, _, peak in fits:
        sigma = 0.02 * peak
        assert abs(res["rms"] / sigma - 1) < 0.05, (res["rms"], sigma)
        assert res["rms_start"] > 3 * res["rms"]
        # The fitted model's spectral peak is the measured one's.
        assert abs(res["spectrum_peak"]["model"][0] - res["spectrum_peak"]["measured"][0]) < 0.01


def test_the_fitted_set_is_a_preset_fmpy_reads_and_runs(fits):
    truth, res, d, _ = fits[0]
    ps = read_ssv(str(d / "fit.ssv"), validate=True)
    values = {p.name: float(p.value) for p in ps.parameters}
    assert len(values) == 27
    for p in res["parameters"]:
        assert values[p["name"]] == p["value"]
    assert values["stand.m"] == 107.0 and values["motor.F"] == 17896.0
    # fmpy with the fitted set reproduces the clean trace to far below the noise.
    r = simulate_fmu(str(FMU), stop_time=3.0, output_interval=1e-3, relative_tolerance=1e-10,
                     start_values=values, output=["stand.a"])
    t, clean, _ = synthetic.trace(truth, "stand.a", 0)
    assert np.max(np.abs(r["stand.a"] - clean)) < 0.01 * np.max(np.abs(clean))
    png = (d / "fit.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_window_and_the_accelerometer(tmp_path):
    truth = {"legs.k1": 4600.0, "legs.k2": 27000.0, "sensor.along": 0.4, "sensor.across": 0.2}
    t, _, noisy = synthetic.trace(truth, "sensor.aAlong", 5)
    write_trace(tmp_path / "trace.csv", t, noisy, "sensor.aAlong")
    r = calibrate("--measured", str(tmp_path / "trace.csv"), "--signal", "sensor.aAlong",
                  "--fit", "legs.k1,legs.k2", "--set", "sensor.along=0.4", "--set", "sensor.across=0.2",
                  "--window", "0.2:3", "--out", str(tmp_path / "fit.ssv"), "--json")
    res = json.loads(r.stdout)
    assert res["samples"] == 2801 and res["window"] == [0.2, 3.0]
    for p in res["parameters"]:
        assert abs(p["value"] / truth[p["name"]] - 1) < 0.03, p


def bad_traces(d):
    t = np.arange(3001) * 1e-3
    x = np.sin(2 * np.pi * 4 * t)
    cases = {}
    def put(name, header, rows):
        p = d / f"{name}.csv"
        with open(p, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows(rows)
        cases[name] = p
    put("no-column", ["time", "stand.v"], zip(t, x))
    put("no-time", ["t", "stand.a"], zip(t, x))
    put("duplicate", ["time", "stand.a"], [(0.0, 1.0), (0.001, 1.0), (0.001, 2.0)] + list(zip(t[3:], x[3:])))
    put("backwards", ["time", "stand.a"], [(0.0, 1.0), (0.002, 1.0), (0.001, 2.0)] + list(zip(t[3:], x[3:])))
    put("nan", ["time", "stand.a"], list(zip(t[:10], x[:10])) + [(0.01, "nan")] + list(zip(t[11:], x[11:])))
    put("text", ["time", "stand.a"], list(zip(t[:10], x[:10])) + [(0.01, "high")])
    put("short", ["time", "stand.a"], zip(t[:800], x[:800]))
    put("sparse", ["time", "stand.a"], zip(t[::50], x[::50]))
    put("empty", [], [])
    return cases


@pytest.mark.parametrize("case,why", [
    ("no-column", 'no column "stand.a"'), ("no-time", 'no column "time"'),
    ("duplicate", "appears twice"), ("backwards", "must increase"), ("nan", "not a finite number"),
    ("text", "is not a number"), ("short", "too short for the launcher's slowest mode"),
    ("sparse", "gap"), ("empty", "empty file"),
])
def test_a_bad_trace_exits_2_and_writes_nothing(tmp_path, case, why):
    trace = bad_traces(tmp_path)[case]
    out = tmp_path / "fit.ssv"
    r = calibrate("--measured", str(trace), "--signal", "stand.a", "--fit", "legs.k1,legs.c1",
                  "--out", str(out), check=False)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert why in r.stderr and r.stderr.count("\n") == 1, r.stderr
    assert not out.exists() and not out.with_suffix(".png").exists()


@pytest.mark.parametrize("args,why", [
    (["--fit", "stand.y"], "not a parameter"), (["--fit", "legs.k1,legs.k1"], "given twice"),
    (["--fit", "nope"], "not a variable"), (["--signal", "legs.k1"], "not a Real output"),
    (["--window", "2:1"], "--window 2:1"), (["--out", "fit.txt"], ".ssv"),
])
def test_bad_options_exit_2(tmp_path, args, why):
    t = np.arange(3001) * 1e-3
    write_trace(tmp_path / "trace.csv", t, np.sin(t))
    base = {"--measured": str(tmp_path / "trace.csv"), "--signal": "stand.a", "--fit": "legs.k1",
            "--out": str(tmp_path / "fit.ssv")}
    for k, v in zip(args[::2], args[1::2]):
        base[k] = v if k != "--out" else str(tmp_path / v)
    r = calibrate(*[x for kv in base.items() for x in kv], check=False)
    assert r.returncode == 2 and why in r.stderr, r.stderr
