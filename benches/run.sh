#!/usr/bin/env bash
# The performance figures: the Rust library, the packaged FMU through its C API (latency
# distributions), fmpy's two ways of running it, the scipy baseline of docs/physics.md, and
# the dispersion study's launches per second.
set -euo pipefail
cd "$(dirname "$0")/.."
source tests/venv.sh
cargo run --release >/dev/null
cargo bench --bench launch 2>/dev/null
.venv/bin/python benches/baseline.py
# A dispersion study of the default preset: 10,000 full launches (0-3 s, the FMU's default
# tolerance) on every core, three times; its first line gives the launches per second.
for run in 1 2 3; do
  target/release/shorad-launch dispersion --samples 10000 --seed "$run" --out target/bench-dispersion \
    | head -n 1
done
# The work inside the FMU's binary (instantiate to free), in instructions: callgrind counts
# them exactly and repeatably, where wall times drift. Workloads of examples/work.rs on
# the packaged binary: 3000 x fmi2DoStep(1 ms) at rtol 1e-6; the same with fmi2GetReal of
# every Real output after each step; the same with every Real output but the summary outputs;
# the same with the summary outputs read once at the end; one dispersion sample (one
# fmi2DoStep 0-3 s). Then where reading the summary outputs at every point costs: every Real
# output read only at points 1-200 (where the peaks are set, most quantities may set a new
# one at every point), then only at points 201-3000 (which takes in the steps before it
# first), the others but the summary outputs elsewhere; less the `signals` count.
cargo build -q --release --example work
so=target/fmu/unpacked/binaries/linux64/ShoradLaunch.so
for mode in launch outputs signals summary sample window:1:201 window:201:3001; do
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
    --toggle-collect='fmi2*' target/release/examples/work "$so" "$mode" 2>&1 \
    | awk -v m="$mode" '/refs:/ { gsub(",", "", $4); printf "%-15s %6.2f million instructions in the FMU (valgrind --tool=callgrind --collect-atstart=no --toggle-collect=fmi2* target/release/examples/work %s)\n", m, $4 / 1e6, m }'
done
# Of the launch with the summary read at the end, the part spent making the summary (the
# running peaks, their times and the settling times, taken in from every solver step when a
# summary output is read; added after the issue's baseline, which had no summary outputs):
# callgrind counting only inside shorad_launch::simulation::watch.
valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
  --toggle-collect='shorad_launch::simulation::watch' target/release/examples/work "$so" summary 2>&1 \
  | awk '/refs:/ { gsub(",", "", $4); printf "%-15s %6.2f million of them making the summary (the same, --toggle-collect=shorad_launch::simulation::watch)\n", "summary", $4 / 1e6 }'
