#!/usr/bin/env bash
# The project's test command (README): check format and lints, package the FMUs, check the committed model
# descriptions, run every Rust test, compile the benchmarks, and validate the packaged FMUs with FMPy.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/setup.sh

cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings

# One build of the workspace in the dev profile — libraries, FMUs, tests, benchmarks (they only compile here:
# `cargo bench` builds them optimised) and examples — whose FMU libraries are then packaged as they are: a separate
# build of the FMU packages alone would resolve other dependency features and compile them again (and a release
# build of them with LTO cost CI nine minutes). The README's main job packages the release build.
cargo build --workspace --all-targets
cargo xtask dist --profile dev --no-build
cargo xtask model-descriptions --check
cargo test --workspace

venv="${VENV:-.venv}"
if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet "fmpy==0.3.32" "pytest==9.2.0" "numpy<3" "pythonfmu==0.6.5"
fi
# The third-party FMU tests build FMUs with pythonfmu, whose libraries need the Python runtime library in the host.
"$venv/bin/python" -c 'import pythonfmu' 2>/dev/null || "$venv/bin/pip" install --quiet "pythonfmu==0.6.5"
libpython="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_config_var("INSTSONAME"))')"
if ! ldconfig -p 2>/dev/null | grep -q "$libpython" && command -v apt-get >/dev/null 2>&1; then
    echo "test: installing ${libpython%%.so*} (the Python runtime library pythonfmu FMUs need) with apt-get" >&2
    sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get install -y -qq "${libpython%%.so*}" >/dev/null
fi
"$venv/bin/python" -m pytest -q tests/python
