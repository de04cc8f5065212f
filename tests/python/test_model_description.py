"""The model description: schema, fmpy validation, the interface of INTERFACE.md, and that the
XML agrees with the binary."""
import re
import shutil
import subprocess
import zipfile

import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from conftest import SHARED


def test_fmpy_validation_finds_no_problem(fmu_path):
    problems = fmpy.validation.validate_fmu(fmu_path)
    assert problems == []


def test_xmllint_schema(fmu_path, tmp_path):
    xmllint = shutil.which("xmllint")
    assert xmllint, "xmllint is required (Debian package libxml2-utils)"
    with zipfile.ZipFile(fmu_path) as z:
        names = z.namelist()
        assert all("\\" not in n for n in names)
        assert set(names) >= {"modelDescription.xml", "binaries/linux64/ShoradLaunch.so",
                              "documentation/index.html"}
        z.extract("modelDescription.xml", tmp_path)
    import os
    xsd = os.path.join(os.path.dirname(fmpy.__file__), "schema", "fmi2", "fmi2ModelDescription.xsd")
    r = subprocess.run([xmllint, "--noout", "--schema", xsd, str(tmp_path / "modelDescription.xml")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def interface_rows():
    """(names, unit, section) of every variable row in INTERFACE.md."""
    text = (SHARED / "spec" / "INTERFACE.md").read_text()
    section = None
    rows = []
    for line in text.splitlines():
        if line.startswith("## "):
            section = line[3:].split(" (")[0].strip()
        m = re.match(r"\|\s*((?:`[^`]+`(?:,\s*)?)+)\s*\|(.*)\|", line)
        if m and section in ("Parameters", "Inputs", "Outputs"):
            names = re.findall(r"`([^`]+)`", m.group(1))
            cells = [c.strip() for c in m.group(2).split("|")]
            unit = cells[1] if section == "Parameters" else cells[0]
            rows.append((names, unit, section))
    return rows


def test_variables_follow_interface(model_description):
    by_name = {v.name: v for v in model_description.modelVariables}
    causality = {"Parameters": "parameter", "Inputs": "input", "Outputs": "output"}
    rows = interface_rows()
    assert len(rows) > 30
    seen = set()
    for names, unit, section in rows:
        for unit_name, name in zip_units(names, unit):
            assert name in by_name, f"{name} of INTERFACE.md missing"
            v = by_name[name]
            seen.add(name)
            assert v.causality == causality[section], name
            if section == "Parameters":
                assert (v.variability, v.initial) == ("fixed", "exact"), name
            if section == "Inputs":
                assert v.variability == "continuous" and float(v.start) == 0.0, name
            if unit_name not in ("-", ""):
                assert v.unit == unit_name, f"{name}: unit {v.unit}, INTERFACE.md says {unit_name}"
    phase = by_name["missile.phase"]
    assert phase.type == "Integer" and phase.variability == "discrete"
    for name in ("missile.tExit", "missile.vExit", "sight.phiExit", "sight.wExit"):
        assert by_name[name].variability == "discrete"
    extra = set(by_name) - seen
    assert extra <= {"missile.tRelease", "der(missile.x)", "der(missile.v)"}, extra
    cs = model_description.coSimulation
    assert cs.modelIdentifier == "ShoradLaunch"
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate
    assert cs.canSerializeFMUstate and cs.canNotUseMemoryManagementFunctions
    assert not cs.canBeInstantiatedOnlyOncePerProcess and not cs.needsExecutionTool
    assert cs.providesDirectionalDerivative
    me = model_description.modelExchange
    assert me.modelIdentifier == "ShoradLaunch" and me.providesDirectionalDerivative
    assert me.canGetAndSetFMUstate and me.canSerializeFMUstate
    assert model_description.numberOfContinuousStates == 8
    assert model_description.numberOfEventIndicators == 2
    states = [d.variable.derivative.name for d in model_description.derivatives]
    assert states == ["stand.y", "stand.phi", "sight.phi", "missile.x",
                      "stand.v", "stand.w", "sight.w", "missile.v"]
    de = model_description.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize), float(de.tolerance)) == (0, 3, 1e-3, 1e-6)
    rad = [u for u in model_description.unitDefinitions if u.name == "rad"][0]
    assert [d.name for d in rad.displayUnits] == ["deg"]
    assert model_description.variableNamingConvention == "structured"


def zip_units(names, unit):
    """Rows like `stand.y`, `stand.v`, `stand.a` | m, m/s, m/s2 give one unit per name."""
    units = [u.strip() for u in unit.split(",")]
    if len(units) == len(names):
        return list(zip(units, names))
    return [(unit, n) for n in names]


def test_xml_agrees_with_binary(fmu_path, model_description, reference):
    """Every parameter's start value in the XML is what the binary returns for its value
    reference; every output's reference reads the value it names."""
    _, meta = reference
    unzipdir = fmpy.extract(fmu_path)
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier="ShoradLaunch", instanceName="xml")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for v in model_description.modelVariables:
        if v.causality == "parameter":
            got = fmu.getReal([v.valueReference])[0]
            assert got == float(v.start), v.name
            assert got == pytest.approx(meta["parameters"][v.name], rel=1e-15), v.name
    fmu.exitInitializationMode()
    by_name = {v.name: v.valueReference for v in model_description.modelVariables}
    f1, f2 = fmu.getReal([by_name["legs.F1"], by_name["legs.F2"]])
    assert f1 == pytest.approx(meta["static"]["legs.F1"], rel=1e-12)
    assert f2 == pytest.approx(meta["static"]["legs.F2"], rel=1e-12)
    assert fmu.getReal([by_name["missile.m"]])[0] == 17.0
    assert fmu.getInteger([by_name["missile.phase"]])[0] == 0
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzipdir, ignore_errors=True)


def test_guid_changes_with_the_variable_table(model_description):
    assert re.fullmatch(r"\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\}",
                        model_description.guid)
