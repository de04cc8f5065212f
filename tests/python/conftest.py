"""Shared fixtures: the packaged FMU, the reference data, and helpers."""
import csv
import json
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "reference" / "data"
FMU = ROOT / "target" / "fmu" / "ShoradLaunch.fmu"
CLI = ROOT / "target" / "release" / "shorad-launch"


def cli_launch(preset, tmp_path, tolerance, stop):
    """The command line's launch with `preset` at 1 ms outputs: its CSV as numpy columns."""
    import subprocess
    assert CLI.is_file(), f"{CLI} missing: run `cargo run --release` first"
    out = tmp_path / "cli.csv"
    subprocess.run([str(CLI), "--preset", preset, "--step", "0.001", "--tolerance", str(tolerance),
                    "--stop", str(stop), "--csv", str(out), "--quiet"],
                   check=True, capture_output=True, timeout=300)
    with open(out, newline="") as f:
        table = list(csv.reader(f))
    return {n: np.array([float(r[i]) for r in table[1:]]) for i, n in enumerate(table[0])}


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.is_file(), f"{FMU} missing: run `cargo run --release` first"
    return str(FMU)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    import fmpy
    return fmpy.read_model_description(fmu_path)


def load_reference(case):
    """A committed reference set of tests/reference (the independent implementation of
    docs/physics.md): its columns as numpy arrays, and its JSON with the event and exit
    times gathered under "events" and the static loads under "static"."""
    with open(REFERENCE / f"{case}.csv", newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array(rows[1:], dtype=float)
    columns = {name: data[:, i] for i, name in enumerate(header)}
    meta = json.loads((REFERENCE / f"{case}.json").read_text())
    first = {}
    for e in meta["events"]:
        first.setdefault(e["kind"], e["time"])
    exit_ = meta["exit"] or {}
    meta["events"] = {"release_time": first.get("release"), "exit_time": first.get("exit"),
                      "exit_speed": exit_.get("speed"), "sight.phiExit": exit_.get("sight.phiExit"),
                      "sight.wExit": exit_.get("sight.wExit"), "list": meta["events"]}
    static = meta["static"]
    meta["static"] = {"legs.F1": static["F1"], "legs.F2": static["F2"], "stop_reaction": static["R0"]}
    return columns, meta


@pytest.fixture(scope="session")
def reference():
    """The default launch of the reference implementation."""
    return load_reference("default")


def max_error_relative_to_peak(result, reference_columns, names):
    """For each name: max |ours - reference| / max |reference| on the common time grid."""
    t_ref = reference_columns["time"]
    assert len(result["time"]) == len(t_ref), (len(result["time"]), len(t_ref))
    assert np.allclose(result["time"], t_ref, atol=1e-9)
    errors = {}
    for name in names:
        ref = reference_columns[name]
        peak = np.max(np.abs(ref))
        errors[name] = float(np.max(np.abs(result[name] - ref)) / peak)
    return errors
