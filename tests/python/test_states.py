"""FMU states: save and restore, serialization into a fresh instance of another process, and
independent instances in one process."""
import json
import shutil
import subprocess
import sys

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave


@pytest.fixture
def unzipdir(fmu_path):
    d = fmpy.extract(fmu_path)
    yield d
    shutil.rmtree(d, ignore_errors=True)


def make(model_description, unzipdir, name):
    fmu = FMU2Slave(guid=model_description.guid, unzipDirectory=unzipdir,
                    modelIdentifier="ShoradLaunch", instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0, stopTime=3.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu


def vrs(model_description):
    return [v.valueReference for v in model_description.modelVariables
            if v.causality == "output" and v.type == "Real"]


def run(fmu, refs, t0, t1, h=1e-3):
    out = []
    n0, n1 = round(t0 / h), round(t1 / h)
    for k in range(n0, n1):
        fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        out.append(fmu.getReal(refs))
    return np.array(out)


def test_get_set_state_continues_identically(model_description, unzipdir):
    refs = vrs(model_description)
    fmu = make(model_description, unzipdir, "a")
    run(fmu, refs, 0.0, 0.03)  # inside the tube
    state = fmu.getFMUstate()
    first = run(fmu, refs, 0.03, 0.3)
    fmu.setFMUstate(state)
    second = run(fmu, refs, 0.03, 0.3)
    assert np.array_equal(first, second)
    fmu.freeFMUstate(state)
    fmu.terminate()
    fmu.freeInstance()


SCRIPT = r"""
import json, sys
import numpy as np
from fmpy.fmi2 import FMU2Slave
guid, unzipdir, path, refs = sys.argv[1], sys.argv[2], sys.argv[3], json.loads(sys.argv[4])
fmu = FMU2Slave(guid=guid, unzipDirectory=unzipdir, modelIdentifier="ShoradLaunch", instanceName="b")
fmu.instantiate()
state = fmu.deSerializeFMUstate(open(path, "rb").read())
fmu.setFMUstate(state)
out = []
for k in range(30, 300):
    fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
    out.append(fmu.getReal(refs))
print(json.dumps(np.array(out).tolist()))
"""


def test_serialized_state_continues_bit_for_bit_in_another_process(model_description, unzipdir, tmp_path):
    refs = vrs(model_description)
    fmu = make(model_description, unzipdir, "a")
    run(fmu, refs, 0.0, 0.03)
    state = fmu.getFMUstate()
    blob = fmu.serializeFMUstate(state)
    path = tmp_path / "state.bin"
    path.write_bytes(bytes(blob))
    here = run(fmu, refs, 0.03, 0.3)
    fmu.freeFMUstate(state)
    fmu.terminate()
    fmu.freeInstance()
    r = subprocess.run([sys.executable, "-c", SCRIPT, model_description.guid, unzipdir, str(path),
                        json.dumps(refs)], capture_output=True, text=True, check=True)
    there = np.array(json.loads(r.stdout))
    # JSON round-trips doubles exactly (repr), so this is a bit-for-bit comparison.
    assert np.array_equal(here, there)


def test_two_instances_in_one_process_are_independent(model_description, unzipdir):
    refs = vrs(model_description)
    a = make(model_description, unzipdir, "a")
    b = make(model_description, unzipdir, "b")
    ra, rb = [], []
    for k in range(0, 500):
        a.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        ra.append(a.getReal(refs))
        b.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        rb.append(b.getReal(refs))
    assert np.array_equal(np.array(ra), np.array(rb))
    for f in (a, b):
        f.terminate()
        f.freeInstance()
