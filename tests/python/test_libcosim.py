"""A second importer: DNV's libcosim (libcosimpy) loads the FMU and steps it like fmpy."""
import numpy as np
from fmpy import simulate_fmu


def test_libcosim_steps_like_fmpy(fmu_path, model_description):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    names = ["stand.a", "stand.phi", "sight.w", "missile.v", "legs.F1"]
    by_name = {v.name: v.valueReference for v in model_description.modelVariables}
    h = 1e-3
    execution = CosimExecution.from_step_size(step_size=int(h * 1e9))
    local = CosimLocalSlave(fmu_path=fmu_path, instance_name="launcher")
    slave = execution.add_local_slave(local_slave=local)
    assert slave >= 0
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    values = []
    for _ in range(1000):
        assert execution.step()
        values.append(observer.last_real_values(slave, [by_name[n] for n in names]))
    ours = np.array(values)
    ref = simulate_fmu(fmu_path, stop_time=1.0, output_interval=h, output=names)
    for i, n in enumerate(names):
        peak = np.max(np.abs(ref[n]))
        err = np.max(np.abs(ours[:, i] - ref[n][1:1001]))
        assert err < 1e-9 * peak, (n, err, peak)
