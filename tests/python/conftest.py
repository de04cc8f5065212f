"""Shared fixtures: the packaged FMU, the reference data, and helpers."""
import csv
import json
import os
import pathlib

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SHARED = pathlib.Path(os.environ.get("SHORAD_SHARED", ROOT.parent / "shared"))
FMU = ROOT / "target" / "fmu" / "ShoradLaunch.fmu"


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU.is_file(), f"{FMU} missing: run `cargo run --release` first"
    return str(FMU)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    import fmpy
    return fmpy.read_model_description(fmu_path)


@pytest.fixture(scope="session")
def reference():
    """The reference trajectory as a dict of numpy arrays, and its JSON metadata."""
    path = SHARED / "reference" / "rbs70_default.csv"
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header = rows[0]
    data = np.array(rows[1:], dtype=float)
    columns = {name: data[:, i] for i, name in enumerate(header)}
    meta = json.loads((SHARED / "reference" / "rbs70_default.json").read_text())
    return columns, meta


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
