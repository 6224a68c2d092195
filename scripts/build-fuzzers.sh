#!/bin/sh
# Builds the libFuzzer targets (fuzz/targets/fuzz_*.cpp) with clang++-14 and
# -fsanitize=fuzzer,address,undefined into their own build directory (default
# build/libfuzzer), apart from the normal build. Run one with, for example,
#   build/libfuzzer/fuzz/fuzz_faces -max_total_time=600 fuzz/corpus/fuzz_faces
# (docs/fuzzing.md).
set -eu
cd "$(dirname "$0")/.."
build=${1:-build/libfuzzer}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DNVIS_LIBFUZZER=ON -DNVIS_BUILD_BENCH=OFF >"$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
targets=$(for f in fuzz/targets/fuzz_*.cpp; do basename "$f" .cpp; done)
# shellcheck disable=SC2086 # one word per target
cmake --build "$build" -j"${JOBS:-2}" --target $targets
for t in $targets; do echo "$build/fuzz/$t"; done
