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
# them exactly and repeatably, where wall times drift. Five workloads of examples/work.rs on
# the packaged binary: 3000 x fmi2DoStep(1 ms) at rtol 1e-6; the same with fmi2GetReal of
# every Real output after each step; the same with every Real output but the summary outputs;
# the same with the summary outputs read once at the end; one dispersion sample (one
# fmi2DoStep 0-3 s).
cargo build -q --release --example work
so=target/fmu/unpacked/binaries/linux64/ShoradLaunch.so
for mode in launch outputs signals summary sample; do
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
    --toggle-collect='fmi2*' target/release/examples/work "$so" "$mode" 2>&1 \
    | awk -v m="$mode" '/refs:/ { gsub(",", "", $4); printf "%-8s %6.2f million instructions in the FMU (valgrind --tool=callgrind --collect-atstart=no --toggle-collect=fmi2* target/release/examples/work %s)\n", m, $4 / 1e6, m }'
done
# Of the launch with the summary read at the end, the part spent making the summary (the
# running peaks, their times and the settling times, taken in from every solver step when a
# summary output is read; added after the issue's baseline, which had no summary outputs):
# callgrind counting only inside shorad_launch::simulation::watch.
valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
  --toggle-collect='shorad_launch::simulation::watch' target/release/examples/work "$so" summary 2>&1 \
  | awk '/refs:/ { gsub(",", "", $4); printf "summary  %6.2f million of them making the summary (the same, --toggle-collect=shorad_launch::simulation::watch)\n", $4 / 1e6 }'
# Where reading the summary outputs at every point costs: all 47 Real outputs read only in a
# stretch of points (the signals at the others), less the `signals` count above; the first
# 200 points are the peak-setting part of the launch, where most quantities may set a new
# peak at every point (the stretch after it includes taking in the steps before it).
for window in 1:201 201:3001; do
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --collect-atstart=no \
    --toggle-collect='fmi2*' target/release/examples/work "$so" "window:$window" 2>&1 \
    | awk -v w="$window" '/refs:/ { gsub(",", "", $4); printf "window   %6.2f million with every Real output read at points %s only (work ... window:%s)\n", $4 / 1e6, w, w }'
done
