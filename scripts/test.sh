#!/usr/bin/env bash
# The project's test command (README): check format and lints, package the FMUs, check the committed model
# descriptions, run every Rust test, compile the benchmarks, and validate the packaged FMUs with FMPy.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh

cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings

cargo xtask dist
cargo xtask model-descriptions --check
cargo test --workspace
# xtask links both FMU crates, whose exported fmi2* symbols clash under the bench profile's LTO; it has no benches.
cargo bench --workspace --exclude xtask --no-run

venv="${VENV:-.venv}"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "fmpy==0.3.32" "pytest==9.2.0" "numpy<3"
fi
"$venv/bin/python" -m pytest -q tests/python
