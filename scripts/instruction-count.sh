#!/usr/bin/env bash
# Instructions executed per evaluation, counted by valgrind's callgrind: runs
# BUILD_DIR/bench/instruction_count (default: build) under callgrind and writes the counts of
# its workloads as JSON (to FILE, or standard output). docs/instruction-counts.md explains them.
#
# usage: scripts/instruction-count.sh [BUILD_DIR] [--out FILE.json]
#
# The counts are the same on every run of one binary. What could move them is kept out: the
# environment (its size moves the stack, and with it which paths memcpy and friends take) is
# replaced by a fixed one, address randomisation is turned off where the kernel lets us, and
# LD_BIND_NOW=1 resolves every symbol at start-up rather than on its first call, which may fall
# inside a workload.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build_dir=
out=
while (($#)); do
  case "$1" in
    --out) [[ $# -ge 2 ]] || { echo "instruction-count.sh: --out needs a file" >&2; exit 2; }
      out=$2; shift 2 ;;
    --out=*) out=${1#--out=}; shift ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "instruction-count.sh: unknown option $1" >&2; exit 2 ;;
    *) [[ -z "$build_dir" ]] || { echo "instruction-count.sh: one build folder only" >&2; exit 2; }
      build_dir=$1; shift ;;
  esac
done
build_dir=${build_dir:-$here/../build}
binary=$build_dir/bench/instruction_count
if [[ ! -x "$binary" ]]; then
  echo "instruction-count.sh: no program $binary (build the target instruction_count)" >&2
  exit 2
fi
binary=$(realpath "$binary")
valgrind=$(command -v valgrind) || {
  echo "instruction-count.sh: valgrind not found (scripts/install-deps.sh installs it)" >&2
  exit 2
}
python=${PYTHON:-python3}

dumps=$(mktemp -d "${TMPDIR:-/tmp}/gfo-instructions.XXXXXX")
trap 'rm -rf "$dumps"' EXIT

no_aslr=()
if setarch=$(command -v setarch) && "$setarch" "$(uname -m)" -R true 2> /dev/null; then
  no_aslr=("$setarch" "$(uname -m)" -R)
fi
# --collect-atstart=no: only what the program brackets with its client requests is counted.
if ! env -i PATH=/usr/bin:/bin LD_BIND_NOW=1 "${no_aslr[@]}" \
    "$valgrind" --tool=callgrind --collect-atstart=no --callgrind-out-file="$dumps/callgrind.out" \
    --log-file="$dumps/valgrind.log" "$binary" > "$dumps/workloads.txt"; then
  echo "instruction-count.sh: $binary failed under callgrind; its log:" >&2
  cat "$dumps/valgrind.log" >&2
  exit 2
fi
"$python" "$here/instruction_count.py" parse "$dumps" --binary "$binary" \
  --valgrind "$("$valgrind" --version)" ${out:+--out "$out"}
