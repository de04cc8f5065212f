#!/usr/bin/env python3
"""Write summary/summary.json (summary outputs, dominant frequencies) and summary/sensor.csv.

Usage (from the repository root):
    .venv/bin/python tests/reference/make_summary.py [--out DIR] [--no-convergence]

Each case: {"name", "overrides", "summary" (summary.summary, [eq:summary-outputs]),
"dominant_frequency" ([eq:summary], stand.a sampled at 1 ms), "dominant_frequency_linear"
(damped natural frequency of the linearised [eq:exited] mode that contributes most to
stand.a, see summary.linear_modes), "linear_modes" (all three, by weight)}.
The solver error is estimated against runs at rtol 1e-13 (atol 1e-15) and printed.
"""
import argparse
import json
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import reference as ref  # noqa: E402
import summary as S  # noqa: E402


def preset(name):
    """All parameter values of presets/NAME.ssv."""
    path = HERE.parent.parent / "presets" / f"{name}.ssv"
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    root = ET.parse(path).getroot()
    return {par.get("name"): float(par.find("ssv:Real", ns).get("value"))
            for par in root.iterfind(".//ssv:Parameter", ns)}


CASES = [
    ("default", {}),
    ("closed-tube", {"launch.recoil": 1.0}),
    ("stinger-class", preset("stinger-class")),
    ("sensor", {"sensor.along": 0.5, "sensor.across": 0.3}),
    ("stiff-legs", {"legs.k1": 5000.0, "legs.k2": 50000.0, "legs.c1": 90.0, "legs.c2": 180.0}),
]
SENSOR_COLUMNS = ["time", "sensor.aAlong", "sensor.aAcross"]


def case_result(name, overrides, rtol=ref.RTOL, atol=ref.ATOL):
    sim = S.run(overrides, 3.0, rtol, atol)
    summ = S.summary_of_sim(sim)
    rows = ref.sample(sim)
    a = rows[:, ref.COLUMNS.index("stand.a")]
    fdom = S.dominant_frequency(rows[:, 0], a, sim.exit["time"])
    modes = S.linear_modes(sim)
    return sim, rows, {"name": name, "overrides": overrides, "summary": summ,
                       "dominant_frequency": fdom,
                       "dominant_frequency_linear": modes[0]["frequency_damped"],
                       "linear_modes": modes}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=HERE / "summary")
    ap.add_argument("--no-convergence", action="store_true",
                    help="skip the rtol 1e-13 reruns")
    args = ap.parse_args()
    t_all = time.perf_counter()
    results, worst = [], {"peak": (0.0, ""), "time": (0.0, ""), "settle": (0.0, ""),
                          "fdom": (0.0, ""), "exit": (0.0, "")}
    for name, overrides in CASES:
        t0 = time.perf_counter()
        sim, rows, res = case_result(name, overrides)
        el = time.perf_counter() - t0
        results.append(res)
        if name == "sensor":
            sc = S.sensor_columns(overrides, sim=sim, rows=rows)
            table = np.column_stack([sc[c] for c in SENSOR_COLUMNS])
            args.out.mkdir(parents=True, exist_ok=True)
            np.savetxt(args.out / "sensor.csv", table, fmt="%.15e", delimiter=",",
                       header=",".join(SENSOR_COLUMNS), comments="")
        s = res["summary"]
        print(f"{name:14s} aMax {s['stand.aMax']:.9g} at {s['stand.aMaxTime']:.9g} s, "
              f"settle phi/phi_v/a {s['stand.phiSettle']:.6f}/{s['sight.phiSettle']:.6f}/"
              f"{s['stand.aSettle']:.6f} s; f_dom {res['dominant_frequency']:.6f} Hz, linear "
              f"{res['dominant_frequency_linear']:.6f} Hz ({el:.2f} s)", flush=True)
        if args.no_convergence:
            continue
        _, _, fine = case_result(name, overrides, rtol=1e-13, atol=1e-15)
        for k, v in s.items():
            w = fine["summary"][k]
            if k.endswith("Max"):
                kind, d = "peak", abs(v - w) / abs(w)
            elif k.endswith("MaxTime"):
                kind, d = "time", abs(v - w)
            elif k.endswith("Settle"):
                kind, d = "settle", abs(v - w)
            else:
                kind, d = "exit", abs(v - w) / max(abs(w), 1e-300)
            if d > worst[kind][0]:
                worst[kind] = (d, f"{name} {k}")
        d = abs(res["dominant_frequency"] - fine["dominant_frequency"])
        if d > worst["fdom"][0]:
            worst["fdom"] = (d, name)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "summary.json").write_text(json.dumps(results, indent=2) + "\n")
    if not args.no_convergence:
        print("solver error, rtol 1e-12 against 1e-13:")
        print(f"  peaks: max relative change {worst['peak'][0]:.1e} ({worst['peak'][1]})")
        print(f"  peak times: max change {worst['time'][0]:.1e} s ({worst['time'][1]})")
        print(f"  settling times: max change {worst['settle'][0]:.1e} s ({worst['settle'][1]})")
        print(f"  exit values: max relative change {worst['exit'][0]:.1e} ({worst['exit'][1]})")
        print(f"  dominant frequency: max change {worst['fdom'][0]:.1e} Hz ({worst['fdom'][1]})")
    print(f"wrote {args.out / 'summary.json'} and {args.out / 'sensor.csv'} "
          f"({time.perf_counter() - t_all:.1f} s)")


if __name__ == "__main__":
    main()
