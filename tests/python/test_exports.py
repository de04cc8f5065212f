"""Every FMI 2.0 function is exported by the packaged binary under its standard name, and
each one that takes an instance answers a NULL instance with fmi2Error."""
import ctypes
import shutil

import fmpy
import pytest

COMMON = ["GetTypesPlatform", "GetVersion", "SetDebugLogging", "Instantiate", "FreeInstance",
          "SetupExperiment", "EnterInitializationMode", "ExitInitializationMode", "Terminate",
          "Reset", "GetReal", "GetInteger", "GetBoolean", "GetString", "SetReal", "SetInteger",
          "SetBoolean", "SetString", "GetFMUstate", "SetFMUstate", "FreeFMUstate",
          "SerializedFMUstateSize", "SerializeFMUstate", "DeSerializeFMUstate",
          "GetDirectionalDerivative"]
ME = ["EnterEventMode", "NewDiscreteStates", "EnterContinuousTimeMode",
      "CompletedIntegratorStep", "SetTime", "SetContinuousStates", "GetDerivatives",
      "GetEventIndicators", "GetContinuousStates", "GetNominalsOfContinuousStates"]
CS = ["SetRealInputDerivatives", "GetRealOutputDerivatives", "DoStep", "CancelStep",
      "GetStatus", "GetRealStatus", "GetIntegerStatus", "GetBooleanStatus", "GetStringStatus"]


@pytest.fixture(scope="module")
def lib(fmu_path):
    d = fmpy.extract(fmu_path)
    yield ctypes.CDLL(f"{d}/binaries/linux64/ShoradLaunch.so")
    shutil.rmtree(d, ignore_errors=True)


def test_all_functions_exported(lib):
    names = ["fmi2" + n for n in COMMON + ME + CS]
    assert len(names) == 44
    missing = [n for n in names if not hasattr(lib, n)]
    assert missing == []


def test_null_instance_is_an_error_everywhere(lib):
    lib.fmi2GetVersion.restype = ctypes.c_char_p
    lib.fmi2GetTypesPlatform.restype = ctypes.c_char_p
    assert lib.fmi2GetVersion() == b"2.0"
    assert lib.fmi2GetTypesPlatform() == b"default"
    lib.fmi2FreeInstance(None)  # a no-op
    zeros = [None] * 7
    for n in COMMON + ME + CS:
        if n in ("GetTypesPlatform", "GetVersion", "Instantiate", "FreeInstance"):
            continue
        f = getattr(lib, "fmi2" + n)
        f.restype = ctypes.c_int
        assert f(*zeros) == 3, n
    lib.fmi2Instantiate.restype = ctypes.c_void_p
    assert lib.fmi2Instantiate(*zeros) is None
