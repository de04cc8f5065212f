"""`shorad-launch dispersion` (item 3 of the analysis issue). Oracles that are not the code
under test: numpy's statistics of the written samples, scipy's distributions (Kolmogorov-Smirnov
against the truncated normal, log-normal and uniform the spec names), fmpy running the same
samples through the FMU, the parameter ranges and relations of the model description and
docs/physics.md, and bytes of a second run on another number of threads."""
import csv
import json
import struct
import subprocess

import numpy as np
import pytest
from fmpy import simulate_fmu
from scipy import stats

from conftest import CLI, FMU

FILES = ["samples.csv", "skipped.csv", "statistics.csv", "study.toml", "study.json", "dispersion.png"]


def study(tmp_path, *args, name="study", check=True):
    assert CLI.is_file(), f"{CLI} missing: run `cargo run --release` first"
    out = tmp_path / name
    r = subprocess.run([str(CLI), "dispersion", "--out", str(out), *args], capture_output=True,
                       text=True, timeout=600)
    if check:
        assert r.returncode == 0, r.stderr
    return out, r


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def columns(path):
    header, rows = read(path)
    return {n: np.array([float(r[i]) for r in rows]) for i, n in enumerate(header)}


@pytest.fixture(scope="module")
def default_study(tmp_path_factory):
    out, r = study(tmp_path_factory.mktemp("d"), "--samples", "400", "--seed", "3")
    return out, r.stdout


def test_the_default_study_writes_every_file(default_study):
    out, stdout = default_study
    for f in FILES:
        assert (out / f).is_file(), f
    meta = json.loads((out / "study.json").read_text())
    assert meta["samples"] == 400 and meta["ran"] == 400 and meta["skipped"] == 0
    # The default study: thrust, masses, stiffness, damping and elevation.
    assert set(meta["varied"]) == {"motor.F", "missile.m0", "stand.m", "sight.m", "legs.k1", "legs.k2",
                                   "legs.c1", "legs.c2", "sight.k", "sight.c", "launch.elevation"}
    header, rows = read(out / "samples.csv")
    assert header == ["sample"] + meta["inputs"] + meta["outputs"]
    assert [int(r[0]) for r in rows] == list(range(400))
    assert "launches/s" in stdout and "sight.phiExit" in stdout
    png = (out / "dispersion.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", png[16:24]) == (1800, 1100)


def test_the_statistics_are_numpys(default_study):
    out, _ = default_study
    c = columns(out / "samples.csv")
    header, rows = read(out / "statistics.csv")
    assert header == ["quantity", "n", "mean", "sd", "P5", "P50", "P95", "min", "max"]
    meta = json.loads((out / "study.json").read_text())
    assert [r[0] for r in rows] == meta["varied"] + meta["outputs"]
    for r in rows:
        v = c[r[0]]
        want = [v.mean(), v.std(ddof=1), *np.percentile(v, [5, 50, 95]), v.min(), v.max()]
        assert int(r[1]) == len(v)
        for got, w in zip(map(float, r[2:]), want):
            assert abs(got - w) <= 1e-12 * max(abs(w), np.abs(v).max()), (r[0], got, w)


def test_the_samples_are_the_fmus_launches(default_study):
    """fmpy sets each sample's values on the FMU and steps once to 3 s: the same outputs."""
    out, _ = default_study
    meta = json.loads((out / "study.json").read_text())
    header, rows = read(out / "samples.csv")
    for r in rows[::97]:
        values = dict(zip(header, r))
        start = {n: float(values[n]) for n in meta["inputs"]}
        res = simulate_fmu(str(FMU), stop_time=meta["stop"], output_interval=meta["stop"],
                           relative_tolerance=meta["tolerance"], start_values=start, output=meta["outputs"])
        for n in meta["outputs"]:
            got, want = float(values[n]), float(res[n][-1])
            assert abs(got - want) <= 1e-12 * max(abs(want), 1e-300), (r[0], n, got, want)


def test_the_same_seed_gives_the_same_bytes_on_one_and_two_threads(tmp_path):
    one, _ = study(tmp_path, "--samples", "1000", "--seed", "9", "--threads", "1", name="one")
    two, _ = study(tmp_path, "--samples", "1000", "--seed", "9", "--threads", "2", name="two")
    for f in ["samples.csv", "skipped.csv", "statistics.csv", "study.toml"]:
        assert (one / f).read_bytes() == (two / f).read_bytes(), f
    # Sample i draws from its own stream: a smaller study is the start of a larger one.
    small, _ = study(tmp_path, "--samples", "100", "--seed", "9", name="small")
    assert read(small / "samples.csv")[1] == read(one / "samples.csv")[1][:100]
    other, _ = study(tmp_path, "--samples", "100", "--seed", "10", name="other")
    assert read(other / "samples.csv")[1] != read(small / "samples.csv")[1]


SPEC = """
[parameters."legs.k1"]
distribution = "normal"
mean = 3600
sd = 400
min = 3000
max = 4400

[parameters."legs.c2"]
distribution = "log-normal"
mean = 135
cv = 0.3

[parameters."launch.elevation"]
distribution = "uniform"
min = 0.8
max = 1.2

[ground."ground.y1"]
distribution = "normal"
mean = 0.001
sd = 0.002
"""


def test_the_draws_follow_the_distributions_of_the_spec(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    out, _ = study(tmp_path, "--spec", str(spec), "--samples", "3000", "--seed", "4", "--stop", "0.06")
    c = columns(out / "samples.csv")
    assert len(c["sample"]) == 3000
    k1 = c["legs.k1"]
    assert k1.min() >= 3000 and k1.max() <= 4400
    a, b = (3000 - 3600) / 400, (4400 - 3600) / 400
    s2 = np.log(1 + 0.3 ** 2)
    for name, dist in [("legs.k1", stats.truncnorm(a, b, loc=3600, scale=400)),
                       ("legs.c2", stats.lognorm(np.sqrt(s2), scale=np.exp(np.log(135) - s2 / 2))),
                       ("launch.elevation", stats.uniform(0.8, 0.4)),
                       ("ground.y1", stats.norm(0.001, 0.002))]:
        p = stats.kstest(c[name], dist.cdf).pvalue
        assert p > 1e-3, (name, p)
    # The log-normal's mean and standard deviation are those asked for.
    assert abs(c["legs.c2"].mean() / 135 - 1) < 0.03 and abs(c["legs.c2"].std() / (0.3 * 135) - 1) < 0.08
    # Nothing else varies; the ground's rates stay zero.
    assert np.ptp(c["stand.m"]) == 0 and np.ptp(c["ground.v1"]) == 0 and np.ptp(c["ground.y2"]) == 0
    resolved = (out / "study.toml").read_text()
    assert 'mean = 135.0' in resolved and "sd = 40.5" in resolved


def test_samples_that_break_a_range_or_relation_are_reported_and_skipped(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text('[parameters."legs.k1"]\ndistribution = "normal"\nsd = 2000\n\n'
                    '[parameters."motor.tRise"]\ndistribution = "uniform"\nmin = 0.005\nmax = 1.5\n')
    out, r = study(tmp_path, "--spec", str(spec), "--samples", "300", "--seed", "1", "--stop", "0.1")
    c = columns(out / "samples.csv")
    header, skipped = read(out / "skipped.csv")
    assert header == ["sample", "reason"]
    ran = set(c["sample"].astype(int))
    gone = {int(s[0]) for s in skipped}
    assert ran | gone == set(range(300)) and not ran & gone
    # Every run sample is admissible (legs.k1's range, motor.tRise <= motor.tBurn = 1 s) ...
    assert c["legs.k1"].min() >= 0.001 and c["motor.tRise"].max() <= 1.0
    # ... and each skipped one says why; none was clipped into range.
    reasons = [s[1] for s in skipped]
    assert any("legs.k1 = -" in w and "outside its range" in w for w in reasons)
    assert any("motor.tRise <= motor.tBurn does not hold" in w for w in reasons)
    assert all("outside its range" in w or "does not hold" in w for w in reasons)
    assert f"{len(gone)} skipped" in r.stdout
    meta = json.loads((out / "study.json").read_text())
    assert meta["skipped"] == len(gone) and meta["ran"] == len(ran)


BAD = [
    ('[parameters."nothing"]\ndistribution = "normal"\nsd = 1\n', "not a variable"),
    ('[parameters."legs.k1"]\ndistribution = "gamma"\nsd = 1\n', "unknown variant"),
    ('[parameters."legs.k1"]\ndistribution = "normal"\n', "one of sd and cv"),
    ('[parameters."legs.k1"]\ndistribution = "uniform"\nmin = 5\nmax = 1\n', "not below"),
    ('[parameters."legs.k1"]\ndistribution = "normal"\nsd = 1\nmin = 1e9\n', "draws in a row fell outside"),
    ('[ground."ground.v1"]\ndistribution = "normal"\nsd = 1\n', "[ground] takes"),
    ("this is not toml", "study spec"),
]


@pytest.mark.parametrize("text,why", BAD, ids=[b[1] for b in BAD])
def test_a_bad_spec_exits_2_with_its_reason_and_writes_nothing(tmp_path, text, why):
    spec = tmp_path / "spec.toml"
    spec.write_text(text)
    out, r = study(tmp_path, "--spec", str(spec), "--samples", "10", check=False)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert why in r.stderr and r.stderr.count("\n") == 1, r.stderr
    assert not out.exists() or not any(out.iterdir())


@pytest.mark.parametrize("args,why", [(["--samples", "0"], "--samples 0"),
                                      (["--threads", "0"], "--threads 0"),
                                      (["--tolerance", "2"], "--tolerance"),
                                      (["--spec", "/nonexistent.toml"], "cannot read the study spec"),
                                      (["--preset", "nope"], "unknown preset")])
def test_bad_options_exit_2(tmp_path, args, why):
    out, r = study(tmp_path, *args, check=False)
    assert r.returncode == 2 and why in r.stderr, r.stderr
    assert not out.exists() or not any(out.iterdir())
