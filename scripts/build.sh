#!/usr/bin/env bash
# Configures and builds nhmd in ./build (Release with debug info, Ninja). Extra arguments go
# to CMake, e.g. scripts/build.sh -DNHMD_SANITIZE=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B "${NHMD_BUILD_DIR:-build}" -G Ninja "$@" >/dev/null
cmake --build "${NHMD_BUILD_DIR:-build}" -j "$(nproc)"
