#!/usr/bin/env bash
# Installs what a fresh Debian/Ubuntu machine with only the Rust toolchain lacks for this workspace: libclang, which the
# `fmi` crate's bindgen needs to build the master (the FMUs themselves need nothing). Sourced by run.sh and test.sh.
set -euo pipefail
if [ -n "${LIBCLANG_PATH:-}" ]; then
    return 0 2>/dev/null || exit 0
fi
if command -v dpkg >/dev/null 2>&1 && dpkg -s libclang-dev >/dev/null 2>&1; then
    return 0 2>/dev/null || exit 0
fi
if ! command -v apt-get >/dev/null 2>&1; then
    echo "setup: libclang is needed to build the master (the fmi crate's bindgen): install your system's libclang" \
        "development package (e.g. clang-devel) or set LIBCLANG_PATH to the directory holding libclang.so" >&2
    exit 1
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then
    if ! command -v sudo >/dev/null 2>&1; then
        echo "setup: libclang-dev is missing and installing it needs root: run 'apt-get install libclang-dev' as root" >&2
        exit 1
    fi
    sudo="sudo"
fi
echo "setup: installing libclang-dev (needed by the fmi crate's bindgen) with apt-get" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq libclang-dev >/dev/null
