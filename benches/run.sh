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
# The work of one dispersion sample (reset, set, initialize, one step to 3 s, read the summary)
# in instructions, repeatable where wall times are not.
cargo build -q --profile profiling --lib --example sample_profile
valgrind --tool=callgrind --callgrind-out-file=/dev/null target/profiling/examples/sample_profile 20 2>&1 \
  | awk '/refs:/ { gsub(",", "", $4); printf "dispersion sample: %.2f million instructions (callgrind, mean of 20)\n", $4 / 20e6 }'
