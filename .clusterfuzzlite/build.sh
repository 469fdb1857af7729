#!/bin/bash -eu
# Builds nhmd's fuzz targets as OSS-Fuzz / ClusterFuzzLite expect: with $CC, $CXX, $CFLAGS,
# $CXXFLAGS (sanitizer and coverage flags) and $LIB_FUZZING_ENGINE from the environment, the
# programs, their dictionaries and zipped seed corpora into $OUT. Runs as it is outside a
# container too, e.g. (fuzz/README.md):
#   CC=clang CXX=clang++ CFLAGS="-fsanitize=address,undefined,fuzzer-no-link" \
#   CXXFLAGS="$CFLAGS" LIB_FUZZING_ENGINE=-fsanitize=fuzzer OUT=/tmp/out bash .clusterfuzzlite/build.sh
root="$(cd "$(dirname "$0")/.." && pwd)"
work="${WORK:-$(mktemp -d)}/nhmd-fuzz-build"
: "${OUT:?set OUT}" "${CXX:?set CXX}" "${LIB_FUZZING_ENGINE:?set LIB_FUZZING_ENGINE}"
mkdir -p "$OUT"
cmake -S "$root" -B "$work" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="${CXXFLAGS:-}" \
  -DNHMD_BUILD_FUZZERS=ON -DNHMD_FUZZ_FLAGS_FROM_ENV=ON \
  -DNHMD_BUILD_TESTS=OFF -DNHMD_BUILD_REFERENCE=OFF
targets=$(cd "$root/fuzz" && ls *_fuzzer.cpp | sed 's/\.cpp$//')
# shellcheck disable=SC2086
ninja -C "$work" ${NINJA_FLAGS:-} $targets
for t in $targets; do
  name=${t%_fuzzer}
  cp "$work/fuzz/$t" "$OUT/"
  cp "$root/fuzz/$t.dict" "$OUT/"
  rm -f "$OUT/${t}_seed_corpus.zip"
  (cd "$root/fuzz/seeds/$name" && zip -q -j "$OUT/${t}_seed_corpus.zip" ./*)
done
echo "build.sh: built $(echo $targets | wc -w) fuzz targets into $OUT"
