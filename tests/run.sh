#!/usr/bin/env bash
# Runs every test of the project: formatting, lints, the Rust tests, then the Python tests of
# the packaged FMU (fmpy, libcosimpy) in a virtual environment this script creates itself.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo test"
cargo test --workspace --release
echo "== cargo test --features fault-injection (the FMI boundary under faults)"
cargo test --release --features fault-injection --test fmi_boundary

echo "== tools: xmllint and the Python environment"
if ! command -v xmllint >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update -qq >/dev/null
  $SUDO apt-get install -y -qq libxml2-utils >/dev/null
fi
if [ ! -x .venv/bin/python ] || ! cmp -s tests/requirements.txt .venv/requirements.txt; then
  rm -rf .venv
  python3 -m venv .venv
  .venv/bin/pip install -q --disable-pip-version-check -r tests/requirements.txt
  cp tests/requirements.txt .venv/requirements.txt
fi

echo "== build the FMU (the main job)"
cargo run --release >/dev/null

echo "== pytest"
.venv/bin/python -m pytest tests/python -q -rs -p no:cacheprovider
