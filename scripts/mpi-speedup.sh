#!/usr/bin/env bash
# The speed-up of gfobench run across MPI ranks: campaigns/mpi-speedup.toml (72 trials of unequal
# cost) under mpirun -np 1 and -np 2, one thread per rank, REPEATS times each, alternating.
# Prints each run's wall time (the whole mpirun command, start-up included) with the load
# average before it, then the medians and their ratio. Timings need idle cores: check the load.
#
# usage: scripts/mpi-speedup.sh [GFOBENCH [REPEATS]]   (default: build/cli/gfobench, 3)
set -euo pipefail
cd "$(dirname "$0")/.."
gfobench=$(realpath "${1:-build/cli/gfobench}")
repeats=${2:-3}
campaign=$(realpath campaigns/mpi-speedup.toml)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mpirun=(mpirun --oversubscribe)
if [[ $(id -u) == 0 ]]; then mpirun+=(--allow-run-as-root); fi

declare -A times
for ((repeat = 1; repeat <= repeats; repeat++)); do
  for ranks in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    out="$scratch/run-$ranks-$repeat"
    start=$(date +%s.%N)
    "${mpirun[@]}" -np "$ranks" "$gfobench" run "$campaign" --out "$out" --jobs 1 \
      >/dev/null 2>"$scratch/log"
    end=$(date +%s.%N)
    seconds=$(python3 -c "print($end - $start)")
    times[$ranks]+="$seconds "
    printf 'N=%d  run %d: %7.2f s  (load average before: %s)\n' "$ranks" "$repeat" "$seconds" "$load"
  done
  python3 tests/determinism/same_trials.py "$scratch/run-1-$repeat/results.json" \
    "$scratch/run-2-$repeat/results.json" >/dev/null
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
one=$(echo "${times[1]}" | median)
two=$(echo "${times[2]}" | median)
printf 'median N=1: %.2f s, N=2: %.2f s, speed-up %.2fx (same trials in every run)\n' \
  "$one" "$two" "$(python3 -c "print($one / $two)")"
