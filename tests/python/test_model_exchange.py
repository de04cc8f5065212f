"""Model Exchange with fmpy's CVode against the reference and the Co-Simulation result,
directional derivatives against finite differences, exact dependencies, and the cross-check
files."""
import ctypes
import os
import shutil

import fmpy
import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave

from conftest import FMU
from test_simulation import OUTPUTS


def on_grid(result, t_grid):
    """The rows of a result with event rows at the grid times (the last row at each time)."""
    t = result["time"]
    idx = np.searchsorted(t, t_grid + 1e-12, side="right") - 1
    assert np.all(np.abs(t[idx] - t_grid) < 1e-9)
    return result[idx]


@pytest.fixture(scope="module")
def me_result(fmu_path):
    return simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=3.0, output_interval=1e-3,
                        relative_tolerance=1e-10, output=OUTPUTS + ["missile.tExit", "missile.tRelease"])


def test_me_with_cvode_matches_reference_and_cs(fmu_path, reference, me_result):
    columns, meta = reference
    me = on_grid(me_result, columns["time"])
    cs = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=3.0, output_interval=1e-3,
                      relative_tolerance=1e-10, output=OUTPUTS)
    worst_ref, worst_cs = {}, {}
    for name in OUTPUTS:
        peak = np.max(np.abs(columns[name]))
        worst_ref[name] = np.max(np.abs(me[name] - columns[name])) / peak
        worst_cs[name] = np.max(np.abs(me[name] - cs[name])) / peak
    w1, w2 = max(worst_ref, key=worst_ref.get), max(worst_cs, key=worst_cs.get)
    print(f"ME vs reference: worst {w1} {worst_ref[w1]:.2e}; ME vs CS: worst {w2} {worst_cs[w2]:.2e} of peak")
    assert worst_ref[w1] < 1e-6, worst_ref
    assert worst_cs[w2] < 1e-6, worst_cs
    t_exit = me_result["missile.tExit"][-1]
    print(f"ME exit at {t_exit:.12f}, reference {meta['events']['exit_time']:.12f}")
    assert abs(t_exit - meta["events"]["exit_time"]) < 1e-7
    assert abs(me_result["missile.tRelease"][-1] - meta["events"]["release_time"]) < 1e-7


def richardson(f, h):
    """Central differences at h and h/2, extrapolated (error O(h^4))."""
    d1 = (f(h) - f(-h)) / (2 * h)
    d2 = (f(h / 2) - f(-h / 2)) / h
    return (4 * d2 - d1) / 3


def set_x(fmu, x):
    fmu.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))


def derivatives(fmu, n=8):
    dx = (ctypes.c_double * n)()
    fmu.getDerivatives(dx, n)
    return np.array(dx[:])


def in_tube_model(model_description, unzipdir, rng):
    """An ME instance released at t = 0.02 s, then put at a random state in the tube."""
    fmu = FMU2Model(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier="ShoradLaunch", instanceName="dd")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    fmu.setTime(0.02)
    fmu.enterEventMode()
    fmu.newDiscreteStates()  # the thrust now exceeds the stop reaction: released
    fmu.enterContinuousTimeMode()
    x = np.array([rng.uniform(-0.05, 0.05), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2),
                  rng.uniform(0.1, 1.0), rng.uniform(-1, 1), rng.uniform(-3, 3),
                  rng.uniform(-5, 5), rng.uniform(5, 40)])
    set_x(fmu, x)
    return fmu, x


@pytest.fixture(scope="module")
def unzipdir(fmu_path):
    d = fmpy.extract(fmu_path)
    yield d
    shutil.rmtree(d, ignore_errors=True)


def test_directional_derivatives_match_finite_differences(model_description, unzipdir):
    rng = np.random.default_rng(5)
    by_name = {v.name: v for v in model_description.modelVariables}
    ders = [d.variable.valueReference for d in model_description.derivatives]
    states = [d.variable.derivative.valueReference for d in model_description.derivatives]
    inputs = [by_name[n].valueReference for n in ("ground.y1", "ground.y2", "ground.v1", "ground.v2")]
    outs = [by_name[n].valueReference for n in ("legs.F1", "stand.a", "missile.a", "sight.alpha")]
    nominal = np.array([0.1, 0.1, 0.1, 1, 1, 1, 10, 10])
    worst = 0.0
    for _ in range(10):
        fmu, x = in_tube_model(model_description, unzipdir, rng)
        for j in range(8):
            dd = np.array(fmu.getDirectionalDerivative(ders, [states[j]], [1.0]))

            def f(e):
                xp = x.copy()
                xp[j] += e
                set_x(fmu, xp)
                return derivatives(fmu)
            fd = richardson(f, 2e-4 * nominal[j])
            set_x(fmu, x)
            worst = max(worst, np.max(np.abs(dd - fd)) / np.max(np.abs(fd)))
        for u in inputs:
            dd = np.array(fmu.getDirectionalDerivative(outs, [u], [1.0]))

            def g(e):
                fmu.setReal([u], [e])
                return np.array(fmu.getReal(outs))
            fd = richardson(g, 2e-4)
            fmu.setReal([u], [0.0])
            worst = max(worst, np.max(np.abs(dd - fd)) / np.max(np.abs(fd)))
        fmu.terminate()
        fmu.freeInstance()
    print(f"directional derivatives vs Richardson-extrapolated central differences: worst "
          f"difference {worst:.2e} of the Jacobian column's largest entry")
    assert worst < 1e-7


def test_declared_dependencies_are_exact(model_description, unzipdir):
    """An unknown's derivative w.r.t. a known not in its dependencies is exactly zero, and
    every declared dependency is non-zero somewhere in the tube."""
    rng = np.random.default_rng(11)
    knowns = [d.variable.derivative for d in model_description.derivatives] + \
             [v for v in model_description.modelVariables if v.causality == "input"]
    unknowns = list(model_description.derivatives) + \
        [u for u in model_description.outputs if u.variable.type == "Real"
         and u.variable.variability == "continuous"]
    seen_nonzero = set()
    checked = 0
    for _ in range(5):
        fmu, _ = in_tube_model(model_description, unzipdir, rng)
        for u in unknowns:
            declared = {v.name for v in u.dependencies}
            for k in knowns:
                d = fmu.getDirectionalDerivative([u.variable.valueReference], [k.valueReference], [1.0])[0]
                if k.name not in declared:
                    assert d == 0.0, f"d {u.variable.name} / d {k.name} = {d}, not declared"
                elif abs(d) > 0:
                    seen_nonzero.add((u.variable.name, k.name))
                checked += 1
        fmu.terminate()
        fmu.freeInstance()
    declared_pairs = {(u.variable.name, v.name) for u in unknowns for v in u.dependencies}
    missing = declared_pairs - seen_nonzero
    print(f"{checked} Jacobian entries checked; {len(declared_pairs)} declared dependencies, "
          f"{len(missing)} never non-zero in the tube: {sorted(missing)}")
    assert not missing


def test_cross_check_files(fmu_path, tmp_path):
    from fmpy.cross_check import validate_result
    from fmpy.cross_check.validate_vendor_repo import read_csv, validate_test_fmu
    from fmpy.util import read_ref_opt_file

    src = os.path.dirname(fmu_path)
    model_dir = tmp_path / "2.0" / "cs" / "linux64" / "ShoradLaunch" / "0.1.0" / "ShoradLaunch"
    model_dir.mkdir(parents=True)
    for f in ("ShoradLaunch.fmu", "ShoradLaunch_ref.csv", "ShoradLaunch_ref.opt", "ShoradLaunch_in.csv"):
        shutil.copy(os.path.join(src, f), model_dir / f)
    assert validate_test_fmu(str(model_dir)) == []
    opts = read_ref_opt_file(str(model_dir / "ShoradLaunch_ref.opt"))
    ref = read_csv(str(model_dir / "ShoradLaunch_ref.csv"))
    inp = read_csv(str(model_dir / "ShoradLaunch_in.csv"))
    assert len(ref.dtype.names) == 11 and ref["time"][-1] == 3.0
    result = simulate_fmu(fmu_path, fmi_type="CoSimulation", start_time=opts["StartTime"],
                          stop_time=opts["StopTime"], output_interval=opts["StepSize"],
                          relative_tolerance=opts["RelTol"], input=inp, output=list(ref.dtype.names[1:]))
    assert validate_result(result, ref, opts["StartTime"], opts["StopTime"]) is None
    # The input acts: the front leg reaction follows the ground heave.
    assert np.max(np.abs(ref["legs.F1"] - ref["legs.F1"][0])) > 1.0
    peak = np.max(np.abs(ref["stand.a"]))
    assert np.max(np.abs(result["stand.a"] - ref["stand.a"])) < 1e-6 * peak
