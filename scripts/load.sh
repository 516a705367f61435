#!/usr/bin/env bash
# Background load for timing experiments: N busy processes (each a shell loop that keeps one core
# busy) for SECONDS seconds, then they end by themselves.
#   scripts/load.sh N SECONDS
# Ctrl-C (or the end of the calling script) stops them too.
set -euo pipefail
busy=${1:?usage: scripts/load.sh N SECONDS}
seconds=${2:?usage: scripts/load.sh N SECONDS}
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true' EXIT INT TERM
for ((i = 0; i < busy; ++i)); do
  timeout "$seconds" bash -c 'while :; do :; done' &
  pids+=($!)
done
wait
