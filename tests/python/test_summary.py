"""The summary outputs and the virtual accelerometer (docs/physics.md §9) against the reference
implementation (tests/reference/summary.py: peaks, their times and the settling times found on
scipy's DOP853 dense output, written without the Rust code; committed in
tests/reference/summary/). Every summary output of the FMU, both FMI versions, agrees to 1e-6
relative (times to 1e-6 of the run), whatever the communication grid; the accelerometer's
samples to 1e-9 of their peak."""
import csv
import subprocess
import json

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import FMU, ROOT

DATA = ROOT / "tests" / "reference" / "summary"
CASES = json.loads((DATA / "summary.json").read_text())
FMU3 = ROOT / "target" / "fmu" / "ShoradLaunch-fmi3.fmu"
SENSOR = {"sensor.along", "sensor.across"}


def run(fmu, case, interval):
    keys = [k for k in case["summary"] if k in NAMES]
    r = simulate_fmu(str(fmu), stop_time=3.0, output_interval=interval, relative_tolerance=1e-10,
                     start_values=case["overrides"], output=keys)
    return {k: float(r[k][-1]) for k in keys}


NAMES = {"stand.yMax", "stand.yMaxTime", "stand.phiMax", "stand.phiMaxTime", "stand.phiSettle",
         "stand.wMax", "stand.wMaxTime", "stand.alphaMax", "stand.alphaMaxTime", "stand.aMax",
         "stand.aMaxTime", "stand.aSettle", "sight.phiMax", "sight.phiMaxTime", "sight.phiSettle",
         "sight.wMax", "sight.wMaxTime", "sight.alphaMax", "sight.alphaMaxTime", "legs.F1Max",
         "legs.F1MaxTime", "legs.F2Max", "legs.F2MaxTime", "missile.tExit", "missile.vExit",
         "sight.phiExit", "sight.wExit", "missile.tRelease"}


def test_the_reference_gives_every_summary_output():
    for case in CASES:
        assert NAMES <= set(case["summary"]), (case["name"], NAMES - set(case["summary"]))


@pytest.mark.parametrize("fmu,interval", [(FMU, 1e-3), (FMU, 3.0), (FMU3, 0.01)],
                         ids=["fmi2-1ms", "fmi2-one-step", "fmi3-10ms"])
@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_summary_outputs_match_the_reference_on_its_dense_output(fmu, interval, case):
    ours = run(fmu, case, interval)
    ref = case["summary"]
    worst = {}
    for k, v in ours.items():
        scale = 3.0 if k.endswith(("Time", "Settle")) or k.startswith("missile.t") else abs(ref[k])
        worst[k] = abs(v - ref[k]) / max(scale, 1e-300)
    bad = {k: (ours[k], ref[k], e) for k, e in worst.items() if e > 1e-6}
    assert not bad, bad
    assert max(worst.values()) < 1e-6


def test_the_accelerometer_matches_the_reference():
    case = next(c for c in CASES if c["name"] == "sensor")
    with open(DATA / "sensor.csv", newline="") as f:
        rows = list(csv.reader(f))
    ref = {n: np.array([float(r[i]) for r in rows[1:]]) for i, n in enumerate(rows[0])}
    r = simulate_fmu(str(FMU), stop_time=3.0, output_interval=1e-3, relative_tolerance=1e-10,
                     start_values=case["overrides"], output=["sensor.aAlong", "sensor.aAcross"])
    assert len(r) == len(ref["time"])
    for n in ("sensor.aAlong", "sensor.aAcross"):
        err = np.max(np.abs(r[n] - ref[n])) / np.max(np.abs(ref[n]))
        assert err < 1e-9, (n, err)


# The main job's printed summary (--json): its rows are the FMU's summary outputs, and its
# dominant frequency is the windowed-DTFT maximum of [eq:summary] from the 1 ms samples.
ROWS = {"release time": "missile.tRelease", "exit time": "missile.tExit", "exit speed": "missile.vExit",
        "sight.phi at exit": "sight.phiExit", "sight.w at exit": "sight.wExit",
        "max |stand.phi|": "stand.phiMax", "max |stand.w|": "stand.wMax",
        "max |stand.alpha|": "stand.alphaMax", "max |sight.phi|": "sight.phiMax",
        "max |sight.w|": "sight.wMax", "max |sight.alpha|": "sight.alphaMax",
        "max |stand.a|": "stand.aMax", "max |stand.y|": "stand.yMax", "max legs.F1": "legs.F1Max",
        "max legs.F2": "legs.F2Max", "5% settling of stand.phi": "stand.phiSettle",
        "5% settling of sight.phi": "sight.phiSettle", "5% settling of stand.a": "stand.aSettle"}


@pytest.mark.parametrize("case", [c for c in CASES if c["name"] in ("default", "stiff-legs", "stinger-class")],
                         ids=lambda c: c["name"])
@pytest.mark.parametrize("fmi,step", [("2", "1e-4"), ("3", "1e-3")])
def test_the_main_jobs_summary_is_the_reference_summary(case, fmi, step):
    from conftest import CLI
    args = [str(CLI), "--json", "--quiet", "--fmi", fmi, "--step", step]
    for k, v in case["overrides"].items():
        args += ["--set", f"{k}={v!r}"]
    r = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    rows = {row["name"]: row for row in json.loads(r.stdout)["rows"]}
    ref = case["summary"]
    assert set(ROWS) <= set(rows), set(ROWS) - set(rows)
    for name, key in ROWS.items():
        v, want = rows[name]["value"], ref[key]
        scale = 3.0 if key.endswith(("Time", "Settle")) or key.startswith("missile.t") else abs(want)
        assert abs(v - want) <= 1e-6 * scale, (name, v, want)
        if rows[name]["at"] is not None:
            assert abs(rows[name]["at"] - ref[key + "Time"]) <= 1e-6 * 3.0, (name, rows[name]["at"])
    f = rows["f(stand.a) after exit"]["value"]
    # Same estimator as the reference's (scipy's bounded Brent on the same samples) ...
    assert abs(f - case["dominant_frequency"]) <= 1e-5, (f, case["dominant_frequency"])
    # ... and within 0.01 Hz of the damped frequency of the linearised dominant mode.
    assert abs(f - case["dominant_frequency_linear"]) < 0.01, (f, case["dominant_frequency_linear"])
