#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UBSan (leak checks on, any UB report fatal):
# installs the dependencies, builds everything with -DNHMD_SANITIZE=ON into ./build-asan
# (RelWithDebInfo; override with NHMD_BUILD_DIR), runs CTest. Extra arguments go to CTest.
# Known third-party reports are suppressed only through the documented files in scripts/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
export NHMD_BUILD_DIR="${NHMD_BUILD_DIR:-build-asan}"
scripts/build.sh -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNHMD_SANITIZE=ON -DNHMD_BUILD_TESTS=ON
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
if [[ -f scripts/lsan.supp ]]; then export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp}"; fi
cd "$NHMD_BUILD_DIR"
ctest --output-on-failure -j "$(nproc)" "$@"
