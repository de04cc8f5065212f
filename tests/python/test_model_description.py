"""The model description: schema, fmpy validation, the public interface (INTERFACE below), and that the
XML agrees with the binary."""
import re
import shutil
import subprocess
import zipfile

import fmpy
import fmpy.validation
import pytest
from fmpy.fmi2 import FMU2Slave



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


# The public interface that importers rely on: (names, unit, section). This is the contract of
# the FMU's first release, transcribed here so that the model description is checked against
# the promise and not against itself.
INTERFACE = [
    (["stand.m"], "kg", "Parameters"), (["stand.J"], "kg.m2", "Parameters"),
    (["legs.l1"], "m", "Parameters"), (["legs.l2"], "m", "Parameters"),
    (["legs.k1", "legs.k2"], "N/m", "Parameters"), (["legs.c1", "legs.c2"], "N.s/m", "Parameters"),
    (["sight.m"], "kg", "Parameters"), (["sight.J"], "kg.m2", "Parameters"),
    (["sight.h"], "m", "Parameters"), (["sight.k"], "N.m/rad", "Parameters"),
    (["sight.c"], "N.m.s/rad", "Parameters"), (["missile.m0"], "kg", "Parameters"),
    (["missile.J0"], "kg.m2", "Parameters"), (["missile.x0"], "m", "Parameters"),
    (["missile.travel"], "m", "Parameters"), (["motor.F"], "N", "Parameters"),
    (["motor.tRise"], "s", "Parameters"), (["motor.tBurn"], "s", "Parameters"),
    (["motor.ve"], "m/s", "Parameters"), (["launch.elevation"], "rad", "Parameters"),
    (["launch.recoil"], "1", "Parameters"), (["launch.tFire"], "s", "Parameters"),
    (["g"], "m/s2", "Parameters"),
    # Issue 13: the virtual accelerometer and the summary outputs (docs/physics.md §9).
    (["sensor.along", "sensor.across"], "m", "Parameters"),
    (["sensor.aAlong", "sensor.aAcross"], "m/s2", "Outputs"),
    (["stand.yMax", "stand.phiMax", "stand.wMax", "stand.alphaMax", "stand.aMax"],
     "m, rad, rad/s, rad/s2, m/s2", "Outputs"),
    (["sight.phiMax", "sight.wMax", "sight.alphaMax"], "rad, rad/s, rad/s2", "Outputs"),
    (["legs.F1Max", "legs.F2Max"], "N", "Outputs"),
    ([f"{n}Time" for n in ("stand.yMax", "stand.phiMax", "stand.wMax", "stand.alphaMax", "stand.aMax",
                          "sight.phiMax", "sight.wMax", "sight.alphaMax", "legs.F1Max", "legs.F2Max")],
     "s", "Outputs"),
    (["stand.phiSettle", "sight.phiSettle", "stand.aSettle"], "s", "Outputs"),
    (["ground.y1", "ground.y2"], "m", "Inputs"), (["ground.v1", "ground.v2"], "m/s", "Inputs"),
    (["stand.y", "stand.v", "stand.a"], "m, m/s, m/s2", "Outputs"),
    (["stand.phi", "stand.w", "stand.alpha"], "rad, rad/s, rad/s2", "Outputs"),
    (["sight.phi", "sight.w", "sight.alpha"], "rad, rad/s, rad/s2", "Outputs"),
    (["missile.x", "missile.v", "missile.a"], "m, m/s, m/s2", "Outputs"),
    (["missile.m", "missile.J"], "kg, kg.m2", "Outputs"), (["motor.thrust"], "N", "Outputs"),
    (["legs.F1", "legs.F2"], "N", "Outputs"), (["missile.phase"], "-", "Outputs"),
    (["missile.tExit", "missile.vExit"], "s, m/s", "Outputs"),
    (["sight.phiExit", "sight.wExit"], "rad, rad/s", "Outputs"),
]


def interface_rows():
    return INTERFACE


def test_variables_follow_interface(model_description):
    by_name = {v.name: v for v in model_description.modelVariables}
    causality = {"Parameters": "parameter", "Inputs": "input", "Outputs": "output"}
    rows = interface_rows()
    assert len(rows) > 30
    seen = set()
    for names, unit, section in rows:
        for unit_name, name in zip_units(names, unit):
            assert name in by_name, f"{name} of the interface missing"
            v = by_name[name]
            seen.add(name)
            assert v.causality == causality[section], name
            if section == "Parameters":
                assert (v.variability, v.initial) == ("fixed", "exact"), name
            if section == "Inputs":
                assert v.variability == "continuous" and float(v.start) == 0.0, name
            if unit_name not in ("-", ""):
                assert v.unit == unit_name, f"{name}: unit {v.unit}, the interface says {unit_name}"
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
            # The reference data predate the accelerometer, whose position defaults to S_p.
            expected = meta["parameters"].get(v.name, 0.0 if v.name.startswith("sensor.") else None)
            assert got == pytest.approx(expected, rel=1e-15), v.name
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


def test_guid_has_the_form_of_a_uuid(model_description):
    # That the GUID changes with the variable table is tests/guid.rs.
    assert re.fullmatch(r"\{[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}\}",
                        model_description.guid)
