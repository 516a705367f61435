#!/usr/bin/env bash
# Builds gfobench with AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/ and runs
# the test suite there (benchmark smoke runs included). Any sanitizer report fails the test.
# Built without MPI (GFO_WITH_MPI=OFF): Open MPI's own allocations would fail the leak check,
# and the run checks gfobench as built where MPI is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
GFO_WITH_CHECKS=1 scripts/install-deps.sh
# ccache when the machine has it (a clean CI machine does not: the build is then a full one).
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFO_NATIVE=OFF "${launcher[@]}" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" -DGFO_WITH_MPI=OFF >/dev/null
cmake --build build-asan -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Not under the sanitizers: the Python tests (an instrumented module cannot be loaded into an
# uninstrumented python3), the install test (it builds an outside project without them) and the
# instruction counts (valgrind cannot run a program built with AddressSanitizer).
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" \
  -E '^(python_gfobench|python_example_scipy|install_and_use_package|cost_same_counts)$'
