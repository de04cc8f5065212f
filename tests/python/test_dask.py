"""examples/dispersion_dask.py (item 4 of the analysis issue): the Rust study's samples rerun on
a dask.distributed LocalCluster with 2 workers through fmpy, one FMU instance per worker reset
between samples; every summary output of every sample agrees with the Rust run to 1e-9
relative."""
import csv
import json
import subprocess
import sys

from conftest import CLI, ROOT


def test_the_dask_study_matches_the_rust_study_sample_by_sample(tmp_path):
    out = tmp_path / "study"
    subprocess.run([str(CLI), "dispersion", "--samples", "200", "--seed", "21", "--out", str(out), "--quiet"],
                   check=True, capture_output=True, timeout=300)
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "dispersion_dask.py"), str(out), "--workers", "2"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    assert "200 samples on 2 workers" in r.stdout, r.stdout
    meta = json.loads((out / "study.json").read_text())
    with open(out / "samples.csv", newline="") as f:
        rust = {row["sample"]: row for row in csv.DictReader(f)}
    with open(out / "dask.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["sample"] for r in rows] == list(rust), "every sample, in order"
    worst = 0.0
    for row in rows:
        for n in meta["outputs"]:
            a, b = float(rust[row["sample"]][n]), float(row[n])
            worst = max(worst, abs(a - b) / max(abs(a), 1e-300))
    assert worst <= 1e-9, worst
