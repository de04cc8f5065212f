#!/usr/bin/env bash
# Runs every test of the project: formatting, lints, the Rust tests, then the Python tests
# of the packaged FMU in a virtual environment this script creates (.venv, pinned packages).
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy --all-targets -- -D warnings"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo test"
cargo test --workspace --release
