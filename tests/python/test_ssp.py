"""target/fmu/ShoradLaunch.ssp (the FMI 2.0 FMU, every preset, an SSD binding one): valid
against the SSP 1.0 schemas fmpy bundles, and libcosim's run of it with each preset bound gives
the command line's launch with that preset to 1e-9 of each output's peak."""
import pathlib
import zipfile

import numpy as np
import pytest
from fmpy.ssp.ssd import read_ssd

from conftest import ROOT, cli_launch

SSP = ROOT / "target" / "fmu" / "ShoradLaunch.ssp"
NAMES = sorted(p.stem for p in (ROOT / "presets").glob("*.ssv"))
SIGNALS = ["stand.a", "stand.phi", "sight.phi", "missile.v", "legs.F1", "legs.F2"]


def test_the_ssp_validates_and_binds_the_default_preset():
    assert SSP.is_file(), f"{SSP} missing: run `cargo run --release` first"
    ssd = read_ssd(str(SSP), validate=True)
    (component,) = ssd.system.elements
    assert component.source == "resources/ShoradLaunch.fmu"
    assert [b.source for b in component.parameterBindings] == ["resources/rbs70.ssv"]
    with zipfile.ZipFile(SSP) as z:
        names = set(z.namelist())
    assert {f"resources/{n}.ssv" for n in NAMES} | {"SystemStructure.ssd", "resources/ShoradLaunch.fmu"} <= names


@pytest.mark.parametrize("name", NAMES)
def test_libcosim_with_each_preset_bound_gives_the_clis_launch(name, tmp_path):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver

    folder = tmp_path / "ssp"
    with zipfile.ZipFile(SSP) as z:
        z.extractall(folder)
    ssd = folder / "SystemStructure.ssd"
    ssd.write_text(ssd.read_text().replace("resources/rbs70.ssv", f"resources/{name}.ssv"))
    execution = CosimExecution.from_ssp_file(str(folder), step_size=int(1e6))
    slave = execution.slave_infos()[0].index
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    rows = []
    for _ in range(1000):
        assert execution.step()
        rows.append(observer.last_real_values(slave, [refs[n] for n in SIGNALS]))
    ours = np.array(rows)
    # libcosim sets no tolerance: the FMU's default, 1e-6.
    cli = cli_launch(name, tmp_path, tolerance=1e-6, stop=1)
    for i, n in enumerate(SIGNALS):
        peak = np.max(np.abs(cli[n]))
        err = np.max(np.abs(ours[:, i] - cli[n][1:1001]))
        assert err <= 1e-9 * peak, (name, n, err, peak)
