#!/usr/bin/env bash
# Checks gfobench's timing verdicts under changing background load (README, "Regression
# tracking"). Load cycles through none, one busy core and two busy cores (scripts/load.sh).
#   A/A: the default campaign, RUNS times, each run compared with the committed baseline and
#        with the run before it: `gfobench compare` must never exit 1 (0 or 3).
#   A/B: `gfobench compare-builds` of this build against one built with
#        GFO_EXTRA_OBJECTIVE_EVERY=20 (every 20th evaluation calls the objective once more: 5 %
#        more objective work) on campaigns/timing.toml, RUNS times: it must find the objective
#        slowdown (exit 1) and report an interval for it.
# usage: scripts/timing-check.sh [aa|ab|both] [RUNS]   (default: both 10; results in
# out/timing-check/, a summary line per run on standard output)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-both}
runs=${2:-10}
out=out/timing-check
mkdir -p "$out"
gfobench=build/cli/gfobench
[[ -x $gfobench ]] || scripts/build.sh

loads=(0 1 2)
load_pid=
start_load() {
  load_pid=
  if (($1 > 0)); then
    scripts/load.sh "$1" 3600 &
    load_pid=$!
    sleep 1
  fi
}
stop_load() {
  if [[ -n $load_pid ]]; then kill "$load_pid" 2>/dev/null || true; wait "$load_pid" 2>/dev/null || true; fi
  load_pid=
}
trap stop_load EXIT

# The figure of a conditions summary in a results.json.
conditions() {
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1])).get("conditions", {}).get("summary", {})
print("calibration %.1f ms, other CPU %.2f cores, steal %.2f, load %.1f" % (
    1000 * (s.get("calibration_seconds") or 0), s.get("other_cpu") or 0, s.get("steal") or 0,
    s.get("load_average") or 0))' "$1"
}

if [[ $what == aa || $what == both ]]; then
  previous=
  for ((i = 1; i <= runs; ++i)); do
    busy=${loads[$(((i - 1) % 3))]}
    start_load "$busy"
    rm -rf "$out/aa-$i"
    "$gfobench" run --out "$out/aa-$i" > "$out/aa-$i.log" 2>&1
    stop_load
    status_base=0
    "$gfobench" compare results/baseline-default "$out/aa-$i" > "$out/aa-$i-vs-baseline.txt" ||
      status_base=$?
    status_previous=-
    if [[ -n $previous ]]; then
      status_previous=0
      "$gfobench" compare "$previous" "$out/aa-$i" > "$out/aa-$i-vs-previous.txt" ||
        status_previous=$?
    fi
    echo "A/A run $i: $busy busy cores ($(conditions "$out/aa-$i/results.json")): compare with" \
      "the baseline exits $status_base, with the run before $status_previous"
    previous=$out/aa-$i
  done
fi

if [[ $what == ab || $what == both ]]; then
  cmake -S . -B build-slow -G Ninja -DCMAKE_BUILD_TYPE=Release -DGFO_EXTRA_OBJECTIVE_EVERY=20 \
    -DGFO_BUILD_TESTS=OFF -DGFO_BUILD_BENCHMARKS=OFF -DGFO_BUILD_PYTHON=OFF -DGFO_INSTALL=OFF \
    $(command -v ccache >/dev/null && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache) >/dev/null
  cmake --build build-slow -j "$(nproc)" --target gfobench >/dev/null
  for ((i = 1; i <= runs; ++i)); do
    busy=${loads[$(((i - 1) % 3))]}
    start_load "$busy"
    status=0
    "$gfobench" compare-builds "$gfobench" build-slow/cli/gfobench campaigns/timing.toml \
      --out "$out/ab-$i" --format json > "$out/ab-$i.json" 2> "$out/ab-$i.log" || status=$?
    stop_load
    python3 -c 'import json, sys
c = json.load(open(sys.argv[1]))
o = {m["measure"]: m for m in c["overall"]}["objective_seconds"]
w = {m["measure"]: m for m in c["overall"]}["wall_seconds"]
print("A/B run %s: %s busy cores: exit %s; objective x%.4f [%.4f, %.4f] p %.2g; wall x%.4f [%.4f, %.4f]; %d of %d trials identical" % (
    sys.argv[2], sys.argv[3], sys.argv[4], o["ratio"], o["lower"], o["upper"], o["p_holm"],
    w["ratio"], w["lower"], w["upper"], c["identical_trials"], c["trials"]))' \
      "$out/ab-$i.json" "$i" "$busy" "$status"
  done
fi
