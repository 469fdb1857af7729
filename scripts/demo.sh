#!/usr/bin/env bash
# Fresh machine -> installs the dependencies, builds, and runs `nhmd demo`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DNHMD_BUILD_TESTS=OFF
./build/src/cli/nhmd demo "$@"
