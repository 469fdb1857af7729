#!/usr/bin/env bash
# Fetches the original surfaces the optional tests read (libigl/libigl-tutorial-data at the
# pinned commit c1f9ede; see data/README.md for why they are not in the repository), then
# prints the CMake option that points the tests at them. Needs git and internet.
#   scripts/fetch-test-data.sh [DIR]    (default: test-data/libigl-tutorial-data, git-ignored)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-test-data/libigl-tutorial-data}
commit=c1f9ede
if [ ! -d "$dir/.git" ]; then
  git clone --quiet https://github.com/libigl/libigl-tutorial-data "$dir"
fi
git -C "$dir" fetch --quiet origin || true
git -C "$dir" checkout --quiet "$commit"
missing=0
for f in 3holes.off bumpy.off screwdriver.off decimated-max.obj sphere.obj cube.off cylinder.obj \
         camelhead.off lion.off halftunnel.off; do
  [ -f "$dir/$f" ] || { echo "fetch-test-data: $dir/$f is missing at $commit" >&2; missing=1; }
done
[ "$missing" = 0 ] || exit 1
abs=$(cd "$dir" && pwd)
echo "fetch-test-data: libigl-tutorial-data $commit in $abs"
echo "configure with: scripts/build.sh -DNHMD_BUILD_TESTS=ON -DNHMD_TEST_DATA=$abs"
