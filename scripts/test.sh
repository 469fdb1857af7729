#!/usr/bin/env bash
# Fresh machine -> installs the dependencies, builds everything, and runs all tests with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DNHMD_BUILD_TESTS=ON
cd "${NHMD_BUILD_DIR:-build}"
ctest --output-on-failure -j "$(nproc)" "$@"
