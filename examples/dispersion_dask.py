"""Re-run a `shorad-launch dispersion` study on a Dask cluster with FMPy.

    python examples/dispersion_dask.py STUDY_DIR [--fmu PATH] [--scheduler ADDRESS]
        [--workers N] [--out FILE] [--limit N]

STUDY_DIR is what `shorad-launch dispersion --out STUDY_DIR` wrote: samples.csv
(one row per sample: its index, the "inputs" and the "outputs" columns) and
study.json (FMU path, tolerance, stop time, the "inputs" and "outputs" names).
Each sample is one launch: set every input, fmi2SetupExperiment, initialize,
ONE fmi2DoStep from 0 to the stop time, then read the summary outputs (the FMU
tracks the maxima, settle values and exit state itself during the step). The
results go to FILE (default STUDY_DIR/dask.csv) as `sample,<outputs...>`, in
sample order, with floats written by repr() so that they round-trip exactly.

Design:
* One FMU instance per worker, reused for every sample the worker gets, with
  fmi2Reset before each sample. A launch takes about a millisecond; loading
  the shared library and instantiating take as long again, and unzipping the
  FMU far longer. fmi2Reset gives each sample the same fresh state as a new
  instance, in microseconds, and also recovers an instance whose previous
  sample failed.
* The script ships the FMU itself. The workers may run on other machines
  (dask-jobqueue, Kubernetes) that do not have the file, so the client reads
  its bytes and registers them in a WorkerPlugin. The scheduler hands that
  plugin to every worker, including ones that join later. On each worker,
  setup() unzips the FMU into a temporary directory under the worker's local
  directory and instantiates it once. teardown() frees the instance and
  deletes the directory when the run unregisters the plugin.
* The plugin's name holds the FMU's content hash and a run id, so it is the
  worker-local cache key. Runs that share a cluster never share an instance.
* Samples go out in contiguous chunks, several per worker, so that a slow
  worker does not hold up the end of the run. A lock serializes the samples
  of a worker that has more than one thread, because an FMU instance is not
  thread-safe. Start workers with one thread each to use every core.
* A failing FMI call, or an output that is not finite, raises an error naming
  the sample index and the FMU's log messages. No NaN is ever written.
"""
import argparse
import contextlib
import csv
import ctypes
import hashlib
import io
import json
import math
import shutil
import tempfile
import threading
import time
import uuid
from pathlib import Path

import fmpy
import fmpy.fmi1
import fmpy.fmi2
import fmpy.logging
from distributed import Client, LocalCluster, WorkerPlugin, get_worker

CHUNKS_PER_WORKER = 4
LOG_LABELS = ("OK", "WARNING", "DISCARD", "ERROR", "FATAL", "PENDING")


class FmuInstance(WorkerPlugin):
    """A worker's FMU: unzipped and instantiated in setup(), freed in teardown()."""

    def __init__(self, fmu_bytes):
        self.fmu_bytes = fmu_bytes

    def setup(self, worker):
        self.lock = threading.Lock()
        self.messages = []
        self.unzipdir = tempfile.mkdtemp(prefix="shorad-fmu-", dir=worker.local_directory)
        fmpy.extract(io.BytesIO(self.fmu_bytes), self.unzipdir)
        md = fmpy.read_model_description(self.unzipdir)
        # The FMU's log goes to self.messages; the proxy formats printf-style messages.
        # fmpy's ctypes objects are named through their modules: this class is in
        # __main__, so cloudpickle ships it by value, with any global it names.
        self.callbacks = fmpy.fmi2.fmi2CallbackFunctions()
        self.callbacks.logger = fmpy.fmi2.fmi2CallbackLoggerTYPE(self._log)
        self.callbacks.allocateMemory = fmpy.fmi2.defaultCallbacks.allocateMemory
        self.callbacks.freeMemory = fmpy.fmi2.defaultCallbacks.freeMemory
        fmpy.logging.addLoggerProxy(ctypes.byref(self.callbacks))
        self.fmu = fmpy.fmi2.FMU2Slave(
            guid=md.guid, unzipDirectory=self.unzipdir, instanceName=f"shorad-{worker.name}",
            modelIdentifier=md.coSimulation.modelIdentifier)
        self.fmu.instantiate(callbacks=self.callbacks)

    def teardown(self, worker):
        with self.lock:  # a task may still be running when a failed run unregisters
            self.fmu.freeInstance()
            self.fmu = None
        shutil.rmtree(self.unzipdir, ignore_errors=True)

    def _log(self, component, instance_name, status, category, message):
        self.messages.append(f"[{LOG_LABELS[status]}] {message.decode('utf-8', 'replace')}")

    def run(self, sample, in_vrs, values, out_vrs, tolerance, stop):
        """Reset the instance, run one launch and return its outputs."""
        with self.lock:
            if self.fmu is None:
                raise RuntimeError(f"sample {sample}: the run was cancelled")
            self.messages.clear()
            try:
                self.fmu.reset()
                self.fmu.setReal(in_vrs, values)
                self.fmu.setupExperiment(tolerance=tolerance, startTime=0.0, stopTime=stop)
                self.fmu.enterInitializationMode()
                self.fmu.exitInitializationMode()
                self.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=stop)
                outputs = self.fmu.getReal(out_vrs)
            except fmpy.fmi1.FMICallException as e:
                raise RuntimeError(f"sample {sample}: {e} {' '.join(self.messages)}") from None
        if not all(map(math.isfinite, outputs)):
            raise RuntimeError(f"sample {sample}: non-finite outputs {outputs} "
                               f"{' '.join(self.messages)}")
        return outputs


def run_chunk(plugin_name, rows, in_vrs, out_vrs, tolerance, stop):
    """Dask task: run rows of (sample, input values) on this worker's FMU instance."""
    worker = get_worker()
    instance = worker.plugins.get(plugin_name)
    if instance is None:
        raise RuntimeError(f"worker {worker.name} has no FMU instance; see its log")
    return [(sample, instance.run(sample, in_vrs, values, out_vrs, tolerance, stop))
            for sample, values in rows]


def value_references(md, names):
    """The value references of the Real variables with these names, in order."""
    variables = {v.name: v for v in md.modelVariables}
    missing = [n for n in names if n not in variables or variables[n].type != "Real"]
    if missing:
        raise SystemExit(f"not Real variables of {md.modelName}: {', '.join(missing)}")
    return [variables[n].valueReference for n in names]


def read_samples(path, inputs, limit):
    """The rows of samples.csv as (sample index, [input values])."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [n for n in ["sample", *inputs] if n not in reader.fieldnames]
        if missing:
            raise SystemExit(f"{path} lacks the columns {', '.join(missing)}")
        rows = [(int(r["sample"]), [float(r[n]) for n in inputs]) for r in reader]
    return rows if limit is None else rows[:limit]


def chunked(rows, n_chunks):
    size = max(1, math.ceil(len(rows) / n_chunks))
    return [rows[i:i + size] for i in range(0, len(rows), size)]


def run_study(client, fmu_bytes, rows, in_vrs, out_vrs, tolerance, stop):
    """Run every row on the cluster and return (sample, outputs) pairs in sample order."""
    digest = hashlib.sha256(fmu_bytes).hexdigest()[:16]
    plugin_name = f"shorad-fmu-{digest}-{uuid.uuid4().hex[:8]}"
    client.register_plugin(FmuInstance(fmu_bytes), name=plugin_name)
    futures = []
    try:
        chunks = chunked(rows, CHUNKS_PER_WORKER * len(client.nthreads()))
        futures = [client.submit(run_chunk, plugin_name, chunk, in_vrs, out_vrs,
                                 tolerance, stop, pure=False) for chunk in chunks]
        results = [pair for chunk in client.gather(futures) for pair in chunk]
    finally:
        client.cancel(futures)  # after a failure, do not start the remaining chunks
        client.unregister_worker_plugin(plugin_name)
    return sorted(results)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study_dir", type=Path, help="directory with samples.csv and study.json")
    parser.add_argument("--fmu", type=Path, metavar="PATH",
                        help="FMI 2.0 FMU (default: study.json's \"fmu\")")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="address of a running Dask scheduler, e.g. tcp://host:8786 "
                        "(default: start a LocalCluster)")
    parser.add_argument("--workers", type=int, metavar="N",
                        help="LocalCluster workers (default 2); with --scheduler, "
                        "wait until this many workers have joined")
    parser.add_argument("--out", type=Path, metavar="FILE",
                        help="result CSV (default: STUDY_DIR/dask.csv)")
    parser.add_argument("--limit", type=int, metavar="N", help="run only the first N samples")
    args = parser.parse_args()

    study = json.loads((args.study_dir / "study.json").read_text())
    fmu_path = args.fmu or Path(study["fmu"])
    out_path = args.out or args.study_dir / "dask.csv"
    inputs, outputs = study["inputs"], study["outputs"]
    md = fmpy.read_model_description(str(fmu_path))
    if md.fmiVersion != "2.0" or md.coSimulation is None:
        raise SystemExit(f"{fmu_path} is not an FMI 2.0 Co-Simulation FMU")
    in_vrs, out_vrs = value_references(md, inputs), value_references(md, outputs)
    rows = read_samples(args.study_dir / "samples.csv", inputs, args.limit)

    with contextlib.ExitStack() as stack:
        cluster = args.scheduler or stack.enter_context(LocalCluster(
            n_workers=args.workers or 2, threads_per_worker=1, processes=True,
            dashboard_address=None))
        client = stack.enter_context(Client(cluster))
        client.wait_for_workers(args.workers or (1 if args.scheduler else 2))
        start = time.perf_counter()
        results = run_study(client, fmu_path.read_bytes(), rows, in_vrs, out_vrs,
                            float(study["tolerance"]), float(study["stop"]))
        wall = time.perf_counter() - start
        n_workers = len(client.nthreads())

    with open(out_path, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(["sample", *outputs])
        writer.writerows([sample, *map(repr, values)] for sample, values in results)
    print(f"{len(results)} samples on {n_workers} workers in {wall:.2f} s "
          f"({len(results) / wall:.0f} samples/s) -> {out_path}")


if __name__ == "__main__":
    main()
