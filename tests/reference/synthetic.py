#!/usr/bin/env python3
"""Synthetic measured traces for a calibration test: a reference launch plus white noise.

    trace(overrides, signal="stand.a", seed=0, noise=0.02, rate=1000.0, t_end=3.0)
        -> (t, clean, noisy)

`clean` is the reference's sampled output `signal` at t_k = k / rate (right limits at
events, as data/*.csv), any column of reference.COLUMNS or `sensor.aAlong`,
`sensor.aAcross` (position from `sensor.along`, `sensor.across` in the overrides).
`noisy = clean + N(0, (noise * max|clean|)^2)` drawn with numpy.random.default_rng(seed).

CLI (from the repository root):
    .venv/bin/python tests/reference/synthetic.py --set legs.k1=4700 --set legs.c2=170 \\
        --signal stand.a --seed 3 --out trace.csv
writes `time,<signal>` (the noisy trace; `--clean` for the noise-free one), repr precision.
"""
import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import reference as ref  # noqa: E402
import summary as S  # noqa: E402

SIGNALS = ref.COLUMNS[1:] + ["sensor.aAlong", "sensor.aAcross"]


def trace(overrides=None, signal="stand.a", seed=0, noise=0.02, rate=1000.0, t_end=3.0):
    if signal not in SIGNALS:
        raise KeyError(f"unknown signal {signal}; one of {', '.join(SIGNALS)}")
    _, sensor = S.split_overrides(overrides)
    sim = S.run(overrides, t_end)
    rows = S.sampled(sim, rate)
    t = rows[:, 0]
    if signal.startswith("sensor."):
        along, across = S.sensor_from_rows(sim.p, rows, sensor)
        clean = along if signal == "sensor.aAlong" else across
    else:
        clean = rows[:, ref.COLUMNS.index(signal)]
    rng = np.random.default_rng(seed)
    sigma = noise * np.max(np.abs(clean))
    noisy = clean + rng.normal(0.0, sigma, size=clean.shape)
    return t, clean, noisy


def parse_set(items):
    out = {}
    for item in items or []:
        k, _, v = item.partition("=")
        if not _:
            raise SystemExit(f"--set expects NAME=VALUE, got {item!r}")
        out[k.strip()] = float(v)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", action="append", metavar="NAME=VALUE", help="parameter override")
    ap.add_argument("--signal", default="stand.a", choices=SIGNALS)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--noise", type=float, default=0.02,
                    help="noise standard deviation as a fraction of max|clean|")
    ap.add_argument("--rate", type=float, default=1000.0, help="samples per second")
    ap.add_argument("--t-end", type=float, default=3.0)
    ap.add_argument("--clean", action="store_true", help="write the noise-free trace")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args()
    t, clean, noisy = trace(parse_set(args.set), args.signal, args.seed, args.noise, args.rate,
                            args.t_end)
    x = clean if args.clean else noisy
    with open(args.out, "w") as fh:
        fh.write(f"time,{args.signal}\n")
        for tk, xk in zip(t, x):
            fh.write(f"{float(tk)!r},{float(xk)!r}\n")


if __name__ == "__main__":
    main()
