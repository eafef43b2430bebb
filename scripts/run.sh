#!/usr/bin/env bash
# The main job (README): package the FMUs and run the embedded default case with the master; extra arguments go to
# `master single` (e.g. --output out/other.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh
cargo xtask dist
cargo run --release -p master -- single "$@"
