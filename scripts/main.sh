#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
gfobench=build/bench/cli/gfobench
"$gfobench" list problems
echo
echo "Case 1 at the design of the paper's Table 2 (the paper prints fav = 3.15 N):"
"$gfobench" eval robot-apr20-case1 64957.72 0.3595802 -0.04250812 0.2047589 0.2047383 \
  23157.98 0.299869 -0.01765858 0.08741526 3.331267
