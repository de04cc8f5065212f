"""The main job's command line (target/release/shorad-launch, built by the test command) and the
presets of presets/: every preset is a valid SSV that fmpy reads; fmpy runs of each preset give
the CLI's launch; the class presets exit at the speed their header assumes; bad input exits 2
with one line and no file; the figure is an SVG/PNG of the stated size whose curves are the
run's; solve-thrust gives back the default plateau."""
import csv
import pathlib
import re
import struct
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.ssp.ssd import read_ssv

from conftest import ROOT

CLI = ROOT / "target" / "release" / "shorad-launch"
PRESETS = sorted((ROOT / "presets").glob("*.ssv"))
NAMES = [p.stem for p in PRESETS]


def run(*args, check=True):
    assert CLI.is_file(), f"{CLI} missing: run `cargo run --release` first"
    r = subprocess.run([str(CLI), *args], capture_output=True, text=True, timeout=300)
    if check:
        assert r.returncode == 0, r.stderr
    return r


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    data = np.array(rows[1:], dtype=float)
    return {n: data[:, i] for i, n in enumerate(rows[0])}


def test_five_presets_all_valid_ssv():
    assert sorted(NAMES) == sorted(["mistral-class", "piorun-class", "rbs70", "rbs70-closed-tube", "stinger-class"])
    for p in PRESETS:
        ps = read_ssv(str(p), validate=True)
        assert len(ps.parameters) == 27, p
        text = p.read_text()
        assert "Source" in text or "source" in text or "assumed" in text, p


@pytest.mark.parametrize("name", NAMES)
def test_fmpy_with_the_preset_gives_the_clis_launch(fmu_path, name, tmp_path):
    out = tmp_path / "cli.csv"
    run("--preset", name, "--step", "0.001", "--tolerance", "1e-10", "--csv", str(out), "--quiet")
    cli = read_csv(out)
    values = {p.name: float(p.value) for p in read_ssv(str(ROOT / "presets" / f"{name}.ssv")).parameters}
    names = [n for n in cli if n not in ("time", "missile.travelled")]
    r = simulate_fmu(fmu_path, stop_time=3.0, output_interval=1e-3, relative_tolerance=1e-10,
                     start_values=values, output=names)
    assert len(r) == len(cli["time"])
    worst = max(np.max(np.abs(r[n] - cli[n])) / max(np.max(np.abs(cli[n])), 1e-300) for n in names)
    assert worst <= 1e-9, (name, worst)


@pytest.mark.parametrize("name", [n for n in NAMES if n.endswith("-class")])
def test_a_class_preset_exits_at_its_assumed_speed(name, tmp_path):
    text = (ROOT / "presets" / f"{name}.ssv").read_text()
    speed = float(re.search(r"assumed exit speed: ([\d.]+) m/s", text).group(1))
    travel = float(re.search(r'name="missile.travel">\s*<ssv:Real value="([\d.]+)"', text).group(1))
    out = tmp_path / "cli.csv"
    run("--preset", name, "--csv", str(out), "--quiet")
    c = read_csv(out)
    assert abs(c["missile.vExit"][-1] - speed) <= 1e-6 * speed, c["missile.vExit"][-1]
    assert abs(c["missile.travelled"][-1] - travel) <= 1e-9


def test_solve_thrust_gives_back_the_default_plateau(tmp_path):
    r = run("--json", "--quiet", "--csv", str(tmp_path / "default.csv"))
    import json
    rows = {row["name"]: row["value"] for row in json.loads(r.stdout)["rows"]}
    speed = rows["exit speed"]
    r = run("solve-thrust", "--set", "motor.F=9000", "--exit-speed", repr(speed))
    f = float(re.search(r"motor.F = ([\d.]+) N", r.stdout).group(1))
    assert abs(f - 17896.0) <= 1e-6 * 17896.0, r.stdout


BAD = [
    (["--preset", "nope"], "unknown preset"),
    (["--set", "stand.m=-1"], "outside its range"),
    (["--set", "nothing=1"], "not a variable"),
    (["--set", "stand.m"], "expected NAME=VALUE"),
    (["--set", "stand.y=0"], "not a parameter"),
    (["--set", "motor.tRise=2"], "relation motor.tRise <= motor.tBurn does not hold"),
    (["--preset", "/nonexistent/x.ssv"], "cannot read"),
    (["--tolerance", "2"], "--tolerance"),
    (["--stop", "0"], "--stop"),
    (["--step", "10"], "--step"),
    (["--fmi", "4"], "4 is not in 2..=3"),
    (["--plot", "{dir}/figure.jpg"], ".svg or .png"),
    (["solve-thrust", "--exit-speed", "1000"], "no thrust plateau"),
]


@pytest.mark.parametrize("args,message", BAD, ids=[" ".join(a) for a, _ in BAD])
def test_bad_input_exits_2_with_its_reason_and_writes_nothing(args, message, tmp_path):
    args = [a.replace("{dir}", str(tmp_path)) for a in args]
    r = run(*args, "--csv", str(tmp_path / "out.csv"), check=False) if args[0] != "solve-thrust" \
        else run(*args, check=False)
    assert r.returncode == 2, (r.returncode, r.stderr)
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert message in lines[0], r.stderr
    # One line; a usage error of the option parser adds its hint "try '--help'".
    assert len(lines) == 1 or (len(lines) == 2 and "--help" in lines[1]), r.stderr
    assert list(tmp_path.iterdir()) == [], list(tmp_path.iterdir())


def test_an_invalid_ssv_file_is_refused(tmp_path):
    bad = tmp_path / "bad.ssv"
    text = (ROOT / "presets" / "rbs70.ssv").read_text()
    for broken, message in [(text.replace('unit="kg"', 'unit="g"', 1), "is in kg, not g"),
                            (text.replace('value="107.0"', 'value="heavy"'), "not a number"),
                            (text.replace('version="1.0"', 'version="2.0"'), 'version="1.0"'),
                            (text[:200], "not well-formed")]:
        bad.write_text(broken)
        r = run("--preset", str(bad), "--csv", str(tmp_path / "out.csv"), check=False)
        assert r.returncode == 2 and message in r.stderr, (message, r.stderr)
        assert not (tmp_path / "out.csv").exists()


def test_the_figure_is_of_the_stated_size_and_its_curves_are_the_run(tmp_path):
    svg, png, out = tmp_path / "f.svg", tmp_path / "f.png", tmp_path / "f.csv"
    run("--preset", "rbs70", "--plot", str(svg), "--csv", str(out), "--step", "0.001", "--quiet")
    run("--preset", "rbs70", "--plot", str(png), "--quiet")
    head = png.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and struct.unpack(">II", head[16:24]) == (1600, 1900)
    root = ET.parse(svg).getroot()
    assert (root.get("width"), root.get("height")) == ("1600", "1900")
    lines = [[tuple(map(float, p.split(","))) for p in e.get("points").split()]
             for e in root.iter() if e.tag.endswith("polyline") and len(e.get("points").split()) > 2]
    c = read_csv(out)
    # The zoom on the missile speed (first 0.1 s, every sample drawn): its pixels are an affine
    # image of the run's (time, missile.v); no other curve is.
    first = c["time"] <= 0.1 + 1e-12
    t, v = c["time"][first], c["missile.v"][first]

    def residual(data, px):
        a = np.vstack([data, np.ones_like(data)]).T
        coef, *_ = np.linalg.lstsq(a, px, rcond=None)
        return np.max(np.abs(a @ coef - px))

    fits = sorted(max(residual(t, np.array(p)[:, 0]), residual(v, np.array(p)[:, 1]))
                  for p in lines if len(p) == len(t))
    # plotters draws on whole pixels: up to half a pixel of rounding on each axis.
    assert len(fits) >= 7 and fits[0] < 1.0 and fits[1] > 5, fits[:3]


def test_the_fmi3_fmu_gives_the_same_launch(tmp_path):
    two, three = tmp_path / "2.csv", tmp_path / "3.csv"
    run("--preset", "piorun-class", "--csv", str(two), "--quiet")
    run("--preset", "piorun-class", "--fmi", "3", "--csv", str(three), "--quiet")
    a, b = read_csv(two), read_csv(three)
    assert all(np.array_equal(a[n], b[n]) for n in a)


def test_a_closed_pipe_is_not_a_failure():
    r = subprocess.run(f"{CLI} --preset rbs70 --stop 0.1 | head -1", shell=True, capture_output=True,
                       text=True, timeout=300)
    assert "panicked" not in r.stderr, r.stderr
