#!/usr/bin/env bash
# Installs what is missing, builds, runs the default campaign (the four APR 20 robot cases
# against every solver) into out/default (or $GFO_OUT) and writes its HTML report. Arguments go
# to `gfobench run` (for example --jobs 1). Rerunning resumes an interrupted campaign.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
gfobench=build/bench/cli/gfobench
out=${GFO_OUT:-out/default}
"$gfobench" run --out "$out" "$@"
"$gfobench" report "$out" --out "$out/report"
echo
echo "Results: $out/results.json and $out/summary.csv"
echo "Report:  $out/report/index.html"
