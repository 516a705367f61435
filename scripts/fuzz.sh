#!/usr/bin/env bash
# Builds the libFuzzer targets with clang, AddressSanitizer and UndefinedBehaviorSanitizer in
# build-fuzz/, and runs each for GFO_FUZZ_SECONDS (default 60) on a copy of its corpus in
# tests/fuzz/corpus/. Exits non-zero when a fuzzer finds a crash (the input is kept in
# build-fuzz/crashes/). The corpus folder of each target is tests/fuzz/corpus/TARGET.
# A unit counts as hung after 120 s: the largest valid problems are slow to build under the
# sanitizers (a robot on a 2000 x 2000 grid evaluates its best designs there, about 8 s, and
# the campaign harness reads each input twice), and a campaign may name a few.
set -euo pipefail
cd "$(dirname "$0")/.."
GFO_WITH_CHECKS=1 scripts/install-deps.sh
# ccache when the machine has it (a clean CI machine does not: the build is then a full one).
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
seconds=${GFO_FUZZ_SECONDS:-60}
sanitizers="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DGFO_NATIVE=OFF "${launcher[@]}" -DGFO_BUILD_FUZZERS=ON \
  -DGFO_BUILD_TESTS=OFF -DGFO_BUILD_BENCHMARKS=OFF -DGFO_BUILD_PROGRAM=OFF -DGFO_INSTALL=OFF \
  -DCMAKE_CXX_FLAGS="$sanitizers -fsanitize=fuzzer-no-link" >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target campaign_file_fuzzer results_fuzzer
rm -rf build-fuzz/crashes && mkdir -p build-fuzz/crashes
status=0
for target in campaign_file results; do
  work=build-fuzz/corpus-$target
  rm -rf "$work" && mkdir -p "$work"
  cp tests/fuzz/corpus/$target/* "$work/"
  echo "fuzzing $target for $seconds s"
  if ! build-fuzz/tests/fuzz/${target}_fuzzer "$work" -max_total_time="$seconds" \
      -max_len=65536 -timeout=120 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix=build-fuzz/crashes/$target- 2>build-fuzz/$target.log; then
    tail -60 build-fuzz/$target.log
    echo "fuzz: $target: a crash; the input is in build-fuzz/crashes/" >&2
    status=1
  else
    grep -E "^stat::number_of_executed_units|^Done" build-fuzz/$target.log || true
  fi
done
exit $status
