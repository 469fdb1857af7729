#!/usr/bin/env bash
# Fresh machine -> installs the dependencies, builds, and runs `nhmd demo` in the folder it was
# called from (the demo writes ./nhmd-demo there unless -o DIR is given; arguments go to it).
set -euo pipefail
here="$PWD"
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
scripts/install-deps.sh
scripts/build.sh -DNHMD_BUILD_TESTS=OFF
cd "$here"
bdir="${NHMD_BUILD_DIR:-build}"
case "$bdir" in /*) ;; *) bdir="$root/$bdir" ;; esac
exec "$bdir/src/cli/nhmd" demo "$@"
